// Discrete extended Kalman filter (ekf.hpp; docs/observer.md section "Kalman filters").
#include "moto/estimator/observer/ekf.hpp"

#include <Eigen/Cholesky>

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
}

void ExtendedKalmanFilter::reset(const Eigen::VectorXd& x0, const Eigen::MatrixXd& P0) {
  P_ = detail::checked_prior(*model_, x0, P0, kWho);
  x_ = x0;
  P_prior_ = P_;
  clock_.have_prev = false;
  have_lin_ = false;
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
  P_prior_ = detail::symmetric_pd(lin_.Phi * P_ * lin_.Phi.transpose() + lin_.Qd, kWho, "prediction");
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
  const Eigen::MatrixXd PCt = P_prior_ * C.transpose();                    // n x m
  const Eigen::MatrixXd S = detail::symmetric_pd(C * PCt + Rd, kWho, "innovation covariance");
  K_ = S.llt().solve(PCt.transpose()).transpose();                             // P C^T S^-1
  x_ += K_ * nu_;
  Eigen::MatrixXd IKC = -K_ * C;
  IKC.diagonal().array() += 1.0;
  const Eigen::MatrixXd P = IKC * P_prior_ * IKC.transpose() + K_ * Rd * K_.transpose();  // Joseph form
  P_ = detail::symmetric_pd(P, kWho, "measurement update");
}

double nees(const Eigen::VectorXd& x_hat, const Eigen::VectorXd& x_true, const Eigen::MatrixXd& P) {
  const Eigen::VectorXd e = x_hat - x_true;
  const Eigen::LLT<Eigen::MatrixXd> llt(P);
  if (llt.info() != Eigen::Success) throw std::runtime_error("nees: covariance is not positive definite");
  return e.dot(llt.solve(e));
}

}  // namespace moto::obs
