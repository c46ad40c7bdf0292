// Discrete extended Kalman filter (ekf.hpp; docs/observer.md section "Kalman filters").
#include "moto/estimator/observer/ekf.hpp"

#include <Eigen/Cholesky>

#include "small_product.hpp"

#include <stdexcept>
#include <utility>

namespace moto::obs {

namespace {
constexpr const char* kWho = "ExtendedKalmanFilter";
}

ExtendedKalmanFilter::ExtendedKalmanFilter(std::shared_ptr<const KalmanModel> model, const Eigen::VectorXd& x0,
                                           const Eigen::MatrixXd& P0)
    : model_(std::move(model)) {
  if (!model_) throw std::invalid_argument("ExtendedKalmanFilter: null model");
  reset(x0, P0);
  // Eigen's LLT leaves its status word unset until the first compute(), and copying or moving a
  // filter copies it (undefined: UBSan reports an invalid enum load). Factor identities once so
  // both factors are defined, and sized, from construction on.
  const Eigen::Index n = x_.size(), m = model_->measurement_covariance().rows();
  llt_S_.compute(Eigen::MatrixXd::Identity(m, m));
  llt_P_.compute(Eigen::MatrixXd::Identity(n, n));
}

void ExtendedKalmanFilter::reset(const Eigen::VectorXd& x0, const Eigen::MatrixXd& P0) {
  P_ = detail::checked_prior(*model_, x0, P0, kWho);
  x_ = x0;
  P_prior_ = P_;
  clock_.have_prev = false;
  have_lin_ = false;
  nis_ = 0.0;  // no update since the reset (ekf.hpp/ukf.hpp: 0 before the first)
}

const Eigen::VectorXd& ExtendedKalmanFilter::step(const Eigen::VectorXd& u, const Eigen::VectorXd& y) {
  if (clock_.begin(*model_, u, y, kWho)) predict();
  update(u, y);
  clock_.end(u);
  return x_;
}

void ExtendedKalmanFilter::predict() {
  model_->linearize(x_, clock_.u_prev, lin_);  // f, Phi, Qd (and C for the update) at (x_{k-1|k-1}, u_{k-1})
  x_ = lin_.x_next;                            // x_{k|k-1} = f(x_{k-1|k-1}, u_{k-1})
  detail::multiply(lin_.Phi, P_, work_);       // n x n, Phi P
  workT_ = work_.transpose();                  // P Phi^T (P symmetric)
  detail::multiply(lin_.Phi, workT_, P_prior_);
  P_prior_ += lin_.Qd;                         // Phi P Phi^T + Qd
  detail::symmetrize_checked(P_prior_, kWho, "prediction");  // PD checked on S and P_{k|k} (ekf.hpp)
  have_lin_ = true;
}

void ExtendedKalmanFilter::update(const Eigen::VectorXd& u, const Eigen::VectorXd& y) {
  // g exactly at (x_{k|k-1}, u_k); C from the prediction's Jacobian evaluation (ekf.hpp), or at
  // the prior itself on the first sample.
  if (have_lin_) {
    nu_ = y - model_->measure(x_, u);
  } else {
    KalmanOutput out = model_->output(x_, u);
    nu_ = y - out.y0;
    lin_.C = std::move(out.C);
  }
  const Eigen::MatrixXd& C = lin_.C;
  const Eigen::MatrixXd& Rd = model_->measurement_covariance();
  Ct_ = C.transpose();
  detail::multiply(P_prior_, Ct_, PCt_);  // n x m, P_{k|k-1} C^T
  detail::multiply(C, PCt_, S_);
  S_ += Rd;  // m x m, C P C^T + Rd
  detail::symmetrize_checked(S_, kWho, "innovation covariance");
  detail::factor_pd(S_, llt_S_, kWho, "innovation covariance");  // the factor the gain needs
  Kt_ = PCt_.transpose();
  llt_S_.solveInPlace(Kt_);  // S^-1 C P (m x n)
  K_ = Kt_.transpose();      // P C^T S^-1
  w_ = nu_;
  llt_S_.matrixL().solveInPlace(w_);
  nis_ = w_.squaredNorm();  // e_k = nu^T S^-1 nu (ekf.hpp)
  x_.noalias() += K_ * nu_;
  detail::multiply(K_, C, IKC_);
  IKC_ = -IKC_;
  IKC_.diagonal().array() += 1.0;  // I - K C
  detail::multiply(IKC_, P_prior_, work_);
  workT_ = IKC_.transpose();
  detail::multiply(work_, workT_, P_);  // (I - K C) P_{k|k-1} (I - K C)^T
  detail::multiply(K_, Rd, KR_);
  detail::multiply(KR_, Kt_, P_, true);  // + K Rd K^T: Joseph form
  detail::symmetrize_checked(P_, kWho, "measurement update");
  detail::factor_pd(P_, llt_P_, kWho, "measurement update");
}

double nees(const Eigen::VectorXd& x_hat, const Eigen::VectorXd& x_true, const Eigen::MatrixXd& P) {
  const Eigen::VectorXd e = x_hat - x_true;
  const Eigen::LLT<Eigen::MatrixXd> llt(P);
  if (llt.info() != Eigen::Success) throw std::runtime_error("nees: covariance is not positive definite");
  return e.dot(llt.solve(e));
}

}  // namespace moto::obs
