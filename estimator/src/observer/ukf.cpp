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

void lower_factor(const Eigen::MatrixXd& M, Eigen::HouseholderQR<Eigen::MatrixXd>& qr, Eigen::MatrixXd& L) {
  const Eigen::Index n = M.rows();
  qr.compute(M.transpose());  // M^T = Q R, so M M^T = R^T R
  L = qr.matrixQR().topRows(n).triangularView<Eigen::Upper>().transpose();
  for (Eigen::Index j = 0; j < n; ++j)
    if (L(j, j) < 0.0) L.col(j) = -L.col(j);  // column sign flips leave L L^T unchanged
}

Eigen::MatrixXd lower_factor(const Eigen::MatrixXd& M) {
  Eigen::HouseholderQR<Eigen::MatrixXd> qr;
  Eigen::MatrixXd L;
  lower_factor(M, qr, L);
  return L;
}

bool cholesky_rank1(Eigen::MatrixXd& L, Eigen::VectorXd v, double sign) { return cholesky_rank1_in_place(L, v, sign); }

bool cholesky_rank1_in_place(Eigen::MatrixXd& L, Eigen::VectorXd& v, double sign) {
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

void psd_factor(const Eigen::MatrixXd& M, PsdFactorWork& w, Eigen::MatrixXd& F) {
  w.ldlt.compute(0.5 * (M + M.transpose()));  // M = P^T L D L^T P
  w.d = w.ldlt.vectorD().cwiseMax(0.0).cwiseSqrt();
  w.L = w.ldlt.matrixL();
  w.LD = w.L * w.d.asDiagonal();
  F = w.ldlt.transpositionsP().transpose() * w.LD;
}

Eigen::MatrixXd psd_factor(const Eigen::MatrixXd& M) {
  PsdFactorWork w;
  Eigen::MatrixXd F;
  psd_factor(M, w, F);
  return F;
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
  // Eigen's LDLT leaves its status words unset until the first compute(), and copying a filter
  // copies them (undefined, as ekf.cpp's LLTs): factor an identity once so the workspace is defined.
  work_.psd.ldlt.compute(Eigen::MatrixXd::Identity(model_->states(), model_->states()));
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

void UnscentedKalmanFilter::sigma_points(const Eigen::VectorXd& x, const Eigen::MatrixXd& S, Eigen::MatrixXd& X) const {
  const Eigen::Index n = x.size();
  X.resize(n, 2 * n + 1);
  X.col(0) = x;
  X.middleCols(1, n) = (gamma_ * S).colwise() + x;
  X.middleCols(n + 1, n) = (-gamma_ * S).colwise() + x;
}

void UnscentedKalmanFilter::weighted_mean(const Eigen::MatrixXd& Y, Eigen::VectorXd& mean) const {
  const Eigen::Index N = Y.cols() - 1;
  mean = Wm0_ * Y.col(0) + Wi_ * Y.rightCols(N).rowwise().sum();
}

/// L: lower factor of sum_i Wc_i (Y_i - mean)(Y_i - mean)^T + F F^T (F = sqrt_noise), on the workspace.
void UnscentedKalmanFilter::sqrt_sum(const Eigen::MatrixXd& Y, const Eigen::VectorXd& mean,
                                     const Eigen::MatrixXd& sqrt_noise, const char* step, Eigen::MatrixXd& L) {
  const Eigen::Index r = Y.rows(), N = Y.cols() - 1;
  UkfWork& w = work_;
  w.M.resize(r, N + sqrt_noise.cols());
  w.M.leftCols(N) = std::sqrt(Wi_) * (Y.rightCols(N).colwise() - mean);
  w.M.rightCols(sqrt_noise.cols()) = sqrt_noise;
  detail::lower_factor(w.M, w.qr, L);
  if (Wc0_ != 0.0) {
    w.v = std::sqrt(std::abs(Wc0_)) * (Y.col(0) - mean);
    if (!detail::cholesky_rank1_in_place(L, w.v, Wc0_ > 0.0 ? 1.0 : -1.0))
      throw std::runtime_error(std::string(kWho) + ": " + step + ": rank-1 update of the centre point failed");
  }
  check_factor(L, step);
}

void UnscentedKalmanFilter::predict() {
  UkfWork& w = work_;
  sigma_points(x_, S_, w.X);
  model_->propagate_points(w.X, x_, clock_.u_prev, w.Y, w.Qd);  // Y_i = f(chi_i, u_{k-1}), Qd at x_{k-1|k-1}
  detail::psd_factor(w.Qd, w.psd, w.sqrt_Qd);
  weighted_mean(w.Y, x_);
  sqrt_sum(w.Y, x_, w.sqrt_Qd, "prediction", S_prior_);
}

void UnscentedKalmanFilter::update(const Eigen::VectorXd& u, const Eigen::VectorXd& y) {
  UkfWork& w = work_;
  sigma_points(x_, S_prior_, w.X);
  model_->measure_points(w.X, u, w.Z);  // Z_i = g(chi_i, u_k)
  weighted_mean(w.Z, w.z);
  sqrt_sum(w.Z, w.z, sqrt_Rd_, "innovation covariance", w.Sy);
  w.dX = w.X.colwise() - x_;
  w.dZ = w.Z.colwise() - w.z;
  const Eigen::Index N = w.X.cols() - 1;
  w.Pxz.noalias() = Wc0_ * w.dX.col(0) * w.dZ.col(0).transpose() +
                    Wi_ * w.dX.rightCols(N) * w.dZ.rightCols(N).transpose();  // n x m
  // K = Pxz (Sy Sy^T)^-1: two triangular solves on K^T.
  w.Kt = w.Pxz.transpose();
  w.Sy.triangularView<Eigen::Lower>().solveInPlace(w.Kt);
  w.Sy.transpose().triangularView<Eigen::Upper>().solveInPlace(w.Kt);
  K_ = w.Kt.transpose();
  w.nu = y - w.z;
  w.e = w.nu;
  w.Sy.triangularView<Eigen::Lower>().solveInPlace(w.e);
  nis_ = w.e.squaredNorm();  // e_k = |S_y^-1 nu|^2 (ukf.hpp)
  x_ += K_ * w.nu;
  S_ = S_prior_;
  w.U.noalias() = K_ * w.Sy;  // P_{k|k} = P_{k|k-1} - U U^T
  for (Eigen::Index j = 0; j < w.U.cols(); ++j) {
    w.v = w.U.col(j);
    if (!detail::cholesky_rank1_in_place(S_, w.v, -1.0))
      throw std::runtime_error(std::string(kWho) + ": measurement update: Cholesky downdate failed "
                                                   "(covariance is not positive definite)");
  }
  check_factor(S_, "measurement update");
}

}  // namespace moto::obs
