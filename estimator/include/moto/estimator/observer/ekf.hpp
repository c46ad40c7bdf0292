// Discrete extended Kalman filter on a KalmanModel (kalman_model.hpp), e.g. the Jourdain model
// eq. (40c) on the 14 states of eq. (3e). Details: docs/observer.md, section "Kalman filters".
//
// Recursion, per sample k (t_k = t_0 + k dt):
//
//   prediction (k >= 1), with u_{k-1} the input held over [t_{k-1}, t_k):
//     (f, Phi, Qd, C) = KalmanModel::linearize at (x_{k-1|k-1}, u_{k-1})   (one Jacobian evaluation)
//     x_{k|k-1} = f(x_{k-1|k-1}, u_{k-1})
//     P_{k|k-1} = Phi P_{k-1|k-1} Phi^T + Qd
//   measurement update, y_k read at t_k with the input u_k that starts there:
//     y0 = g(x_{k|k-1}, u_k) (exact);  nu = y_k - y0
//     C  = dg/dx from the prediction's evaluation, at (x_{k-1|k-1}, u_{k-1}) (at k = 0: at the
//          prior (x_{0|-1}, u_0)); exact for a linear g, otherwise off by the motion over one
//          sample (docs/observer.md sec. 10.6)
//     S = C P_{k|k-1} C^T + Rd,   K = P_{k|k-1} C^T S^-1
//     x_{k|k}   = x_{k|k-1} + K nu
//     P_{k|k}   = (I - K C) P_{k|k-1} (I - K C)^T + K Rd K^T          (Joseph form)
//   At k = 0 the prior (x_{0|-1}, P_{0|-1}) is the initial estimate and there is no prediction.
//   After each covariance step P is symmetrised ((P + P^T) / 2) and checked finite with a positive
//   diagonal; S and P_{k|k} are checked positive definite by their LLT (that of S is the one the
//   gain needs; P_{k|k-1} = Phi P_{k-1|k-1} Phi^T + Qd is PD whenever P_{k-1|k-1} is, e^{A dt}
//   being invertible and Qd PSD). A failure throws std::runtime_error naming the filter and the step.
//   Every workspace is a member sized at the first step: no allocation afterwards beyond the model's.
//
// Inputs of step(): u_k (p entries, model input units), y_k (m entries, output units).
// Output: x_{k|k} (n entries); covariance(): P_{k|k}; prior_covariance(): P_{k|k-1}; gain(): K.
// Timing: u_k is the input applied from t_k on; y_k is the sample at t_k and is modelled with u_k
//   (the right limit: acceleration channels have D != 0). The previous input is kept by the filter.
// Copy semantics: the filter holds a shared_ptr to its (constant) model, so copies share the model
//   and own their estimate; copying a filter forks the estimate.
#pragma once

#include <memory>

#include <Eigen/Cholesky>
#include <Eigen/Core>

#include "moto/estimator/observer/kalman_model.hpp"

namespace moto::obs {

class ExtendedKalmanFilter {
 public:
  /// x0: n [state units], P0: n x n symmetric positive definite [state unit^2]: the prior at t_0.
  /// Throws std::invalid_argument on a null model or wrong sizes, std::runtime_error if P0 is not PD.
  ExtendedKalmanFilter(std::shared_ptr<const KalmanModel> model, const Eigen::VectorXd& x0,
                       const Eigen::MatrixXd& P0);

  /// One sample: prediction from t_{k-1} (skipped at k = 0), then the update with y_k.
  /// Returns x_{k|k} (valid until the next call).
  const Eigen::VectorXd& step(const Eigen::VectorXd& u, const Eigen::VectorXd& y);

  /// Resets to a prior at the next sample (no prediction before the next update).
  void reset(const Eigen::VectorXd& x0, const Eigen::MatrixXd& P0);

  const Eigen::VectorXd& estimate() const { return x_; }             ///< x_{k|k}
  const Eigen::MatrixXd& covariance() const { return P_; }           ///< P_{k|k}
  const Eigen::MatrixXd& prior_covariance() const { return P_prior_; }  ///< P_{k|k-1}
  const Eigen::MatrixXd& gain() const { return K_; }                 ///< K_k, n x m
  const Eigen::VectorXd& innovation() const { return nu_; }          ///< nu_k, m
  /// e_k = nu_k^T S_k^-1 nu_k [-] of the last update (nis_health.hpp; 0 before the first)
  double nis() const { return nis_; }
  long samples() const { return clock_.k; }                                ///< updates done
  const KalmanModel& model() const { return *model_; }

 private:
  void predict();
  void update(const Eigen::VectorXd& u, const Eigen::VectorXd& y);

  std::shared_ptr<const KalmanModel> model_;
  Eigen::VectorXd x_;        ///< n, x_{k|k} (or the prior before the first update)
  Eigen::MatrixXd P_;        ///< n x n, P_{k|k}
  Eigen::MatrixXd P_prior_;  ///< n x n, P_{k|k-1}
  Eigen::MatrixXd K_;        ///< n x m
  Eigen::VectorXd nu_;       ///< m
  detail::SampleClock clock_;  ///< u_{k-1}, sample count
  KalmanLinearization lin_;    ///< the last prediction's evaluation (its C serves the update)
  Eigen::MatrixXd S_;          ///< m x m, innovation covariance C P C^T + Rd
  Eigen::MatrixXd PCt_;        ///< n x m, P_{k|k-1} C^T
  Eigen::MatrixXd Kt_;         ///< m x n, K^T
  Eigen::MatrixXd IKC_;        ///< n x n, I - K C
  Eigen::MatrixXd KR_;         ///< n x m, K Rd
  Eigen::MatrixXd Ct_;         ///< n x m, C^T
  Eigen::MatrixXd work_;       ///< n x n, Phi P or (I - K C) P_{k|k-1}
  Eigen::MatrixXd workT_;      ///< n x n, (Phi P)^T or (I - K C)^T
  Eigen::LLT<Eigen::MatrixXd> llt_S_, llt_P_;  ///< factors of S (gain) and of P_{k|k} (PD check)
  bool have_lin_ = false;      ///< lin_ is from a prediction of this estimate (not before the first)
  Eigen::VectorXd w_;          ///< m, L^-1 nu with S = L L^T
  double nis_ = 0.0;           ///< e_k
};

/// Normalised estimation error squared e^T P^-1 e, e = x_hat - x_true (n), P n x n PD.
double nees(const Eigen::VectorXd& x_hat, const Eigen::VectorXd& x_true, const Eigen::MatrixXd& P);

}  // namespace moto::obs
