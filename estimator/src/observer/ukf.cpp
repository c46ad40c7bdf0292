// Square-root unscented Kalman filter (ukf.hpp; docs/observer.md section "Kalman filters").
#include "moto/estimator/observer/ukf.hpp"

#include <Eigen/Cholesky>
#include <Eigen/QR>

#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

namespace moto::obs {

namespace {
constexpr const char* kWho = "UnscentedKalmanFilter";

/// Throws unless S is lower triangular with a positive finite diagonal (then S S^T is PD).
void check_factor(const Eigen::MatrixXd& S, const char* step) {
  if (!S.allFinite() || !(S.diagonal().minCoeff() > 0.0))
    throw std::runtime_error(std::string(kWho) + ": " + step +
                             ": covariance is not positive definite (square-root factor has a non-positive or "
                             "non-finite diagonal)");
}
}  // namespace

namespace detail {
Eigen::MatrixXd gram(const Eigen::MatrixXd& S) {
  const Eigen::MatrixXd P = S * S.transpose();
  return 0.5 * (P + P.transpose());
}

Eigen::MatrixXd lower_factor(const Eigen::MatrixXd& M) {
  const Eigen::Index n = M.rows();
  const Eigen::HouseholderQR<Eigen::MatrixXd> qr(M.transpose());  // M^T = Q R, so M M^T = R^T R
  Eigen::MatrixXd L = qr.matrixQR().topRows(n).triangularView<Eigen::Upper>().transpose();
  for (Eigen::Index j = 0; j < n; ++j)
    if (L(j, j) < 0.0) L.col(j) = -L.col(j);  // column sign flips leave L L^T unchanged
  return L;
}

bool cholesky_rank1(Eigen::MatrixXd& L, Eigen::VectorXd v, double sign) {
  const Eigen::Index n = L.rows();
  for (Eigen::Index k = 0; k < n; ++k) {  // Givens-type rank-1 modification of a Cholesky factor
    const double r2 = L(k, k) * L(k, k) + sign * v(k) * v(k);
    if (!(r2 > 0.0) || !(L(k, k) > 0.0)) return false;
    const double r = std::sqrt(r2), c = r / L(k, k), s = v(k) / L(k, k);
    L(k, k) = r;
    for (Eigen::Index i = k + 1; i < n; ++i) {
      L(i, k) = (L(i, k) + sign * s * v(i)) / c;
      v(i) = c * v(i) - s * L(i, k);
    }
  }
  return true;
}

Eigen::MatrixXd psd_factor(const Eigen::MatrixXd& M) {
  const Eigen::LDLT<Eigen::MatrixXd> ldlt(0.5 * (M + M.transpose()));  // M = P^T L D L^T P
  const Eigen::VectorXd d = ldlt.vectorD().cwiseMax(0.0).cwiseSqrt();
  const Eigen::MatrixXd LD = Eigen::MatrixXd(ldlt.matrixL()) * d.asDiagonal();
  return ldlt.transpositionsP().transpose() * LD;
}
}  // namespace detail

UnscentedKalmanFilter::UnscentedKalmanFilter(std::shared_ptr<const KalmanModel> model, const Eigen::VectorXd& x0,
                                             const Eigen::MatrixXd& P0, const UkfOptions& opt)
    : model_(std::move(model)) {
  if (!model_) throw std::invalid_argument("UnscentedKalmanFilter: null model");
  const double n = model_->states();
  const double lambda = opt.alpha * opt.alpha * (n + opt.kappa) - n;
  if (!(n + lambda > 0.0)) throw std::invalid_argument("UnscentedKalmanFilter: n + lambda must be > 0");
  gamma_ = std::sqrt(n + lambda);
  Wm0_ = lambda / (n + lambda);
  Wc0_ = Wm0_ + 1.0 - opt.alpha * opt.alpha + opt.beta;
  Wi_ = 0.5 / (n + lambda);
  const Eigen::LLT<Eigen::MatrixXd> llt(model_->measurement_covariance());
  if (llt.info() != Eigen::Success) throw std::runtime_error("UnscentedKalmanFilter: Rd is not positive definite");
  sqrt_Rd_ = llt.matrixL();
  reset(x0, P0);
}

void UnscentedKalmanFilter::reset(const Eigen::VectorXd& x0, const Eigen::MatrixXd& P0) {
  S_ = Eigen::MatrixXd(detail::checked_prior(*model_, x0, P0, kWho).llt().matrixL());
  x_ = x0;
  S_prior_ = S_;
  clock_.have_prev = false;
  nis_ = 0.0;  // no update since the reset (ekf.hpp/ukf.hpp: 0 before the first)
}

const Eigen::VectorXd& UnscentedKalmanFilter::step(const Eigen::VectorXd& u, const Eigen::VectorXd& y) {
  if (clock_.begin(*model_, u, y, kWho)) predict();
  update(u, y);
  clock_.end(u);
  return x_;
}

Eigen::MatrixXd UnscentedKalmanFilter::sigma_points(const Eigen::VectorXd& x, const Eigen::MatrixXd& S) const {
  const Eigen::Index n = x.size();
  Eigen::MatrixXd X(n, 2 * n + 1);
  X.col(0) = x;
  X.middleCols(1, n) = (gamma_ * S).colwise() + x;
  X.middleCols(n + 1, n) = (-gamma_ * S).colwise() + x;
  return X;
}

Eigen::VectorXd UnscentedKalmanFilter::weighted_mean(const Eigen::MatrixXd& Y) const {
  const Eigen::Index N = Y.cols() - 1;
  return Wm0_ * Y.col(0) + Wi_ * Y.rightCols(N).rowwise().sum();
}

/// Lower factor of sum_i Wc_i (Y_i - mean)(Y_i - mean)^T + F F^T (F = sqrt_noise).
Eigen::MatrixXd UnscentedKalmanFilter::sqrt_sum(const Eigen::MatrixXd& Y, const Eigen::VectorXd& mean,
                                                const Eigen::MatrixXd& sqrt_noise, const char* step) const {
  const Eigen::Index r = Y.rows(), N = Y.cols() - 1;
  Eigen::MatrixXd M(r, N + sqrt_noise.cols());
  M.leftCols(N) = std::sqrt(Wi_) * (Y.rightCols(N).colwise() - mean);
  M.rightCols(sqrt_noise.cols()) = sqrt_noise;
  Eigen::MatrixXd L = detail::lower_factor(M);
  if (Wc0_ != 0.0 &&
      !detail::cholesky_rank1(L, std::sqrt(std::abs(Wc0_)) * (Y.col(0) - mean), Wc0_ > 0.0 ? 1.0 : -1.0))
    throw std::runtime_error(std::string(kWho) + ": " + step + ": rank-1 update of the centre point failed");
  check_factor(L, step);
  return L;
}

void UnscentedKalmanFilter::predict() {
  const Eigen::MatrixXd X = sigma_points(x_, S_);
  Eigen::MatrixXd Y, Qd;
  model_->propagate_points(X, x_, clock_.u_prev, Y, Qd);  // Y_i = f(chi_i, u_{k-1}), Qd at x_{k-1|k-1}
  const Eigen::MatrixXd sqrt_Qd = detail::psd_factor(Qd);
  x_ = weighted_mean(Y);
  S_prior_ = sqrt_sum(Y, x_, sqrt_Qd, "prediction");
}

void UnscentedKalmanFilter::update(const Eigen::VectorXd& u, const Eigen::VectorXd& y) {
  const Eigen::MatrixXd X = sigma_points(x_, S_prior_);
  Eigen::MatrixXd Z;
  model_->measure_points(X, u, Z);  // Z_i = g(chi_i, u_k)
  const Eigen::VectorXd z = weighted_mean(Z);
  const Eigen::MatrixXd Sy = sqrt_sum(Z, z, sqrt_Rd_, "innovation covariance");
  const Eigen::MatrixXd dX = X.colwise() - x_, dZ = Z.colwise() - z;
  const Eigen::Index N = X.cols() - 1;
  const Eigen::MatrixXd Pxz = Wc0_ * dX.col(0) * dZ.col(0).transpose() +
                              Wi_ * dX.rightCols(N) * dZ.rightCols(N).transpose();  // n x m
  // K = Pxz (Sy Sy^T)^-1: two triangular solves on K^T.
  const Eigen::MatrixXd Kt = Sy.transpose().triangularView<Eigen::Upper>().solve(
      Sy.triangularView<Eigen::Lower>().solve(Pxz.transpose()));
  K_ = Kt.transpose();
  nis_ = Sy.triangularView<Eigen::Lower>().solve(y - z).squaredNorm();  // e_k = |S_y^-1 nu|^2 (ukf.hpp)
  x_ += K_ * (y - z);
  S_ = S_prior_;
  const Eigen::MatrixXd U = K_ * Sy;  // P_{k|k} = P_{k|k-1} - U U^T
  for (Eigen::Index j = 0; j < U.cols(); ++j)
    if (!detail::cholesky_rank1(S_, U.col(j), -1.0))
      throw std::runtime_error(std::string(kWho) + ": measurement update: Cholesky downdate failed "
                                                   "(covariance is not positive definite)");
  check_factor(S_, "measurement update");
}

}  // namespace moto::obs
