// Runtimes of augmented observers (docs/observer.md sec. 11). See augmented_observer.hpp.
#include "moto/estimator/observer/augmented_observer.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>


namespace moto::obs {

namespace {

/// A discrete form is valid at its own sample time only (as DiscreteObserver, rel_jitter 1e-9).
void check_dt(double dt, double want) {
  if (!(std::abs(dt - want) <= 1e-9 * want))
    throw std::invalid_argument("augmented observer update: t_k - t_{k-1} = " + std::to_string(dt) +
                                " s, the design's sample time is " + std::to_string(want) + " s");
}

/// Precomposed matrices of a discrete augmented design (n = 14 + k states, m outputs).
struct Precomposed {
  Eigen::MatrixXd ILC;  ///< n x n, I - L C_a
  Eigen::MatrixXd M;    ///< n x n, (I - L C_a) A_d
  Eigen::MatrixXd Nb;   ///< n x 4, (I - L C_a) B_d
  Eigen::MatrixXd LD;   ///< n x 4, L D
};
Precomposed precompose(const AugmentedDesign& d) {
  if (d.L.size() == 0) throw std::invalid_argument("augmented observer: the design has no discrete part (rate 0)");
  Precomposed p;
  p.ILC = Eigen::MatrixXd::Identity(d.states(), d.states()) - d.L * d.model.C;
  p.M = p.ILC * d.Ad;
  p.Nb = p.ILC * d.Bd;
  p.LD = d.L * d.model.D;
  return p;
}

}  // namespace

// ---------------------------------------------------------------- discrete

AugmentedDiscreteObserver::AugmentedDiscreteObserver(const AugmentedDesign& d)
    : speed_(d.base.speed), dt_(d.dt), X_star_(d.base.X_star), u_star_(d.base.u_star), y_star_(d.base.y_star) {
  Precomposed p = precompose(d);
  M_ = std::move(p.M);
  ILC_ = std::move(p.ILC);
  Nb_ = std::move(p.Nb);
  LD_ = std::move(p.LD);
  L_ = d.L;
  z_ = Eigen::VectorXd::Zero(d.states());
  tmp_ = z_;
  X_hat_ = X_star_;
}

void AugmentedDiscreteObserver::start(const SensorSample& s) {
  // z_{0|0} = z_{0|-1} + L (dy_0 - C_a z_{0|-1} - D du_0): the update without a prediction.
  tmp_.noalias() = ILC_ * z_;
  tmp_.noalias() += L_ * (s.y - y_star_);
  tmp_.noalias() -= LD_ * (s.u - u_star_);
  z_.swap(tmp_);
  X_hat_ = X_star_ + z_.head<ix::n>();
}

void AugmentedDiscreteObserver::advance(const SensorSample& prev, const SensorSample& s, double dt) {
  check_dt(dt, dt_);
  tmp_.noalias() = M_ * z_;
  tmp_.noalias() += Nb_ * (prev.u - u_star_);  // u_{k-1} held over [t_{k-1}, t_k)
  tmp_.noalias() += L_ * (s.y - y_star_);      // y_k with u_k (sample.hpp)
  tmp_.noalias() -= LD_ * (s.u - u_star_);
  z_.swap(tmp_);
  X_hat_ = X_star_ + z_.head<ix::n>();
}

void AugmentedDiscreteObserver::restart(const State& X_hat_0) {
  X_hat_ = X_hat_0;
  z_.head<ix::n>() = X_hat_0 - X_star_;
}

// ---------------------------------------------------------------- continuous

AugmentedLinearObserver::AugmentedLinearObserver(const AugmentedDesign& d)
    : speed_(d.base.speed), X_star_(d.base.X_star), u_star_(d.base.u_star), y_star_(d.base.y_star),
      step_(d.model.A, d.model.B, d.model.C, d.model.D, d.G) {
  z_ = Eigen::VectorXd::Zero(d.states());
  X_hat_ = X_star_;
}

void AugmentedLinearObserver::advance(const SensorSample& prev, const SensorSample&, double dt) {
  step_.advance(z_, prev.u - u_star_, prev.y - y_star_, dt);  // u_{k-1}, y_{k-1} held over [t_{k-1}, t_k]
  X_hat_ = X_star_ + z_.head<ix::n>();
}

void AugmentedLinearObserver::restart(const State& X_hat_0) {
  X_hat_ = X_hat_0;
  z_.head<ix::n>() = X_hat_0 - X_star_;
}

// ---------------------------------------------------------------- scheduled

AugmentedScheduledObserver::AugmentedScheduledObserver(const std::vector<AugmentedDesign>& designs) {
  if (designs.empty()) throw std::invalid_argument("augmented schedule: no designs");
  dt_ = designs.front().dt;
  aug_ = designs.front().augmentation;
  for (const AugmentedDesign& d : designs) {
    Precomposed c = precompose(d);
    Point p{d.base.speed, d.base.X_star, d.base.u_star, d.base.y_star, std::move(c.M), std::move(c.ILC),
            std::move(c.Nb), std::move(c.LD), d.L};
    if (!points_.empty() && !(p.speed > points_.back().speed))
      throw std::invalid_argument("augmented schedule: speeds must ascend");
    if (std::abs(d.dt - dt_) > 1e-12 * dt_ || p.M.rows() != designs.front().states() ||
        p.L.cols() != designs.front().L.cols())
      throw std::invalid_argument("augmented schedule: all designs need the same sample time, states and outputs");
    points_.push_back(std::move(p));
  }
  d_ = Eigen::VectorXd::Zero(designs.front().states() - ix::n);
  X_hat_ = points_.front().X_star;
  speed_ = points_.front().speed;
}

void AugmentedScheduledObserver::set_disturbances(const Eigen::VectorXd& d) {
  if (d.size() != d_.size()) throw std::invalid_argument("augmented schedule: set_disturbances needs one value per disturbance state");
  d_ = d;
}

void AugmentedScheduledObserver::start(const SensorSample& s) { step(nullptr, s); }

void AugmentedScheduledObserver::advance(const SensorSample& prev, const SensorSample& s, double dt) {
  check_dt(dt, dt_);
  step(&prev, s);
}

void AugmentedScheduledObserver::step(const SensorSample* prev, const SensorSample& s) {
  // Bracket of the estimated forward speed of X_hat_{k-1}, clamped to the grid; weight w of the upper point.
  speed_ = std::clamp(X_hat_(ix::v_x), points_.front().speed, points_.back().speed);
  std::size_t i = 0;
  while (i + 2 < points_.size() && speed_ > points_[i + 1].speed) ++i;
  const Point& a = points_[i];
  const Point& b = points_.size() > 1 ? points_[i + 1] : a;
  const double w = b.speed > a.speed ? (speed_ - a.speed) / (b.speed - a.speed) : 0.0;
  auto lerp = [w](const auto& p, const auto& q) { return ((1.0 - w) * p + w * q).eval(); };
  const State X_star = lerp(a.X_star, b.X_star);
  const Input u_star = lerp(a.u_star, b.u_star);
  Eigen::VectorXd z(a.M.rows());
  z << X_hat_ - X_star, d_;
  Eigen::VectorXd zn = lerp(a.L, b.L) * (s.y - lerp(a.y_star, b.y_star)) - lerp(a.LD, b.LD) * (s.u - u_star);
  if (prev)  // z_{k|k} = M z_{k-1|k-1} + Nb du_{k-1} + L dy_k - LD du_k
    zn += lerp(a.M, b.M) * z + lerp(a.Nb, b.Nb) * (prev->u - u_star);
  else  // sample 0: z_{0|0} = (I - L C_a) z_{0|-1} + L dy_0 - LD du_0
    zn += lerp(a.ILC, b.ILC) * z;
  X_hat_ = X_star + zn.head<ix::n>();
  d_ = zn.tail(d_.size());
}

}  // namespace moto::obs
