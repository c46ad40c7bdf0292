// Square-root unscented Kalman filter on a KalmanModel (kalman_model.hpp): same model, noise and
// sample timing as the EKF (ekf.hpp). Details: docs/observer.md, section "Kalman filters".
//
// Scaled sigma points (Julier 2002; Wan & van der Merwe 2000), n states, P = S S^T (S lower):
//   lambda = alpha^2 (n + kappa) - n,  gamma = sqrt(n + lambda)
//   chi_0 = x,  chi_i = x + gamma S_i,  chi_{n+i} = x - gamma S_i       (S_i: column i of S)
//   Wm_0 = lambda / (n + lambda),  Wc_0 = Wm_0 + 1 - alpha^2 + beta,  Wm_i = Wc_i = 1 / (2 (n + lambda))
// Recursion per sample k (timing as the EKF: u_{k-1} held over [t_{k-1}, t_k), y_k with u_k):
//   prediction (k >= 1): Y_i = f(chi_i(x_{k-1|k-1}, S_{k-1|k-1}), u_{k-1}) by
//     KalmanModel::propagate_points (Jourdain: one h per point with the mean's Gamma, kalman_model.hpp),
//     x_{k|k-1} = sum Wm_i Y_i,
//     S_{k|k-1} = qr([sqrt(W_1) (Y_{1..2n} - x_{k|k-1}), sqrt(Qd)]) then a rank-1 Cholesky update with
//     sqrt(|Wc_0|) (Y_0 - x_{k|k-1}) (sign of Wc_0); Qd at (x_{k-1|k-1}, u_{k-1});
//   update: sigma points redrawn from (x_{k|k-1}, S_{k|k-1}), Z_i = g(chi_i, u_k), z = sum Wm_i Z_i,
//     S_y = qr([sqrt(W_1) (Z_{1..2n} - z), sqrt(Rd)]) (+ rank-1 update with Z_0),
//     P_xz = sum Wc_i (chi_i - x_{k|k-1}) (Z_i - z)^T,  K = P_xz (S_y S_y^T)^-1,
//     x_{k|k} = x_{k|k-1} + K (y_k - z),  S_{k|k} = S_{k|k-1} downdated by each column of K S_y.
// qr(M) is the lower-triangular L with L L^T = M M^T (Householder QR of M^T, diagonal made >= 0).
// A failed downdate, a non-positive or non-finite diagonal of S throws std::runtime_error naming
// the step (P = S S^T is symmetric by construction; S with positive diagonal is its Cholesky factor).
// For a linear model the sigma-point sums are exact: the filter equals the Kalman filter.
// Copy semantics as the EKF (shared constant model, own estimate).
#pragma once

#include <memory>

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <Eigen/QR>

#include "moto/estimator/observer/kalman_model.hpp"

namespace moto::obs {

/// Sigma-point scaling. Defaults for n = 14: alpha = 1, kappa = 0 give lambda = 0, so Wm_0 = 0 and
/// every other weight is 1 / (2 n) > 0: no negative weight (a small alpha gives Wm_0 = 1 - n /
/// (alpha^2 n), e.g. -1e6 at alpha = 1e-3, whose cancellation costs ~6 digits and can make the
/// covariance indefinite), and the square-root form needs no downdate in the prediction.
/// beta = 2 is optimal for a Gaussian prior (it adds the fourth-order term on Wc_0). The price:
/// the points sit at gamma = sqrt(14) = 3.74 standard deviations.
struct UkfOptions {
  double alpha = 1.0;
  double beta = 2.0;
  double kappa = 0.0;
};

namespace detail {
/// (S S^T + (S S^T)^T) / 2 for a factor S (n x n).
Eigen::MatrixXd gram(const Eigen::MatrixXd& S);
/// Workspace of psd_factor (below): the LDLT, sqrt(max(D, 0)), its unit-lower L and L sqrt(D).
struct PsdFactorWork {
  Eigen::LDLT<Eigen::MatrixXd> ldlt;
  Eigen::VectorXd d;
  Eigen::MatrixXd L, LD;
};
}  // namespace detail

class UnscentedKalmanFilter {
 public:
  /// x0: n, P0: n x n PD (the prior at t_0). Throws std::invalid_argument on a null model, wrong
  /// sizes or n + lambda <= 0; std::runtime_error if P0 is not PD.
  UnscentedKalmanFilter(std::shared_ptr<const KalmanModel> model, const Eigen::VectorXd& x0,
                        const Eigen::MatrixXd& P0, const UkfOptions& opt = {});

  /// One sample, as ExtendedKalmanFilter::step. Returns x_{k|k}.
  const Eigen::VectorXd& step(const Eigen::VectorXd& u, const Eigen::VectorXd& y);
  void reset(const Eigen::VectorXd& x0, const Eigen::MatrixXd& P0);

  const Eigen::VectorXd& estimate() const { return x_; }         ///< x_{k|k}
  /// P_{k|k} = S S^T, symmetrised (the product is symmetric only to rounding).
  Eigen::MatrixXd covariance() const { return detail::gram(S_); }
  Eigen::MatrixXd prior_covariance() const { return detail::gram(S_prior_); }  ///< P_{k|k-1}
  const Eigen::MatrixXd& sqrt_covariance() const { return S_; }  ///< S_{k|k}, lower
  const Eigen::MatrixXd& gain() const { return K_; }             ///< n x m
  /// e_k = nu_k^T (S_y S_y^T)^-1 nu_k [-] of the last update, nu_k = y_k - z_k (nis_health.hpp; 0 before the first)
  double nis() const { return nis_; }
  double gamma() const { return gamma_; }
  long samples() const { return clock_.k; }
  const KalmanModel& model() const { return *model_; }

 private:
  /// X (n x (2 n + 1)) <- the sigma points of (x, S) (header).
  void sigma_points(const Eigen::VectorXd& x, const Eigen::MatrixXd& S, Eigen::MatrixXd& X) const;
  /// mean <- sum_i Wm_i Y_i (Y: r x (2 n + 1)).
  void weighted_mean(const Eigen::MatrixXd& Y, Eigen::VectorXd& mean) const;
  /// L (r x r lower) <- qr([sqrt(W_1) (Y_{1..2n} - mean), sqrt_noise]) with the rank-1 update of the
  /// centre point (header); throws naming `step`. Uses work_.M, work_.qr, work_.v.
  void sqrt_sum(const Eigen::MatrixXd& Y, const Eigen::VectorXd& mean, const Eigen::MatrixXd& sqrt_noise,
                const char* step, Eigen::MatrixXd& L);
  void predict();
  void update(const Eigen::VectorXd& u, const Eigen::VectorXd& y);

  std::shared_ptr<const KalmanModel> model_;
  double gamma_, Wm0_, Wc0_, Wi_;  ///< scaling and weights (header)
  Eigen::MatrixXd sqrt_Rd_;        ///< m x m lower, Rd = sqrt_Rd sqrt_Rd^T
  Eigen::VectorXd x_;              ///< n
  Eigen::MatrixXd S_, S_prior_;    ///< n x n lower
  Eigen::MatrixXd K_;              ///< n x m
  detail::SampleClock clock_;      ///< u_{k-1}, sample count
  double nis_ = 0.0;               ///< e_k
  /// Scratch of one step (n states, m outputs, N = 2 n + 1 points), sized at the first step and
  /// reused, not reallocated (the model's passes keep their own temporaries). Nothing in it carries
  /// over between steps (each step overwrites what it reads), so copies and resets need not clear it.
  struct UkfWork {
    Eigen::MatrixXd X, Y, Z;            ///< n x N sigma points, n x N and m x N their images
    Eigen::MatrixXd Qd, sqrt_Qd;        ///< n x n, Qd and its factor
    detail::PsdFactorWork psd;          ///< psd_factor of Qd
    Eigen::MatrixXd M;                  ///< r x (N - 1 + r) compound matrix of sqrt_sum
    Eigen::HouseholderQR<Eigen::MatrixXd> qr;  ///< its QR
    Eigen::VectorXd v;                  ///< r, the rank-1 update's (or downdate's) vector
    Eigen::VectorXd z, nu, e;           ///< m: predicted output, innovation, S_y^-1 nu
    Eigen::MatrixXd Sy;                 ///< m x m lower
    Eigen::MatrixXd dX, dZ;             ///< n x N, m x N deviations from the means
    Eigen::MatrixXd Pxz, Kt, U;         ///< n x m, m x n, n x m
  } work_;
};

namespace detail {
/// Lower-triangular L, diagonal >= 0, with L L^T = M M^T (M: n x N, N >= n), by Householder QR of M^T.
Eigen::MatrixXd lower_factor(const Eigen::MatrixXd& M);
/// The same into L (n x n) on the workspace qr (the same operations: bitwise the same L).
void lower_factor(const Eigen::MatrixXd& M, Eigen::HouseholderQR<Eigen::MatrixXd>& qr, Eigen::MatrixXd& L);
/// Rank-1 Cholesky update (sign = +1) or downdate (-1) in place: L L^T <- L L^T + sign v v^T.
/// Returns false if a downdate would leave the matrix not positive definite.
bool cholesky_rank1(Eigen::MatrixXd& L, Eigen::VectorXd v, double sign);
/// The same with v (n) used as scratch (overwritten): no copy of v.
bool cholesky_rank1_in_place(Eigen::MatrixXd& L, Eigen::VectorXd& v, double sign);
/// Factor F with F F^T = M for a symmetric PSD M (LDLT with the pivots; negative pivots clamped to 0).
Eigen::MatrixXd psd_factor(const Eigen::MatrixXd& M);
/// The same into F (n x n) on the workspace w (the same operations: bitwise the same F).
void psd_factor(const Eigen::MatrixXd& M, PsdFactorWork& w, Eigen::MatrixXd& F);
}  // namespace detail

}  // namespace moto::obs
