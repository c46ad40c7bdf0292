// Runtimes of augmented observers (docs/observer.md sec. 11). See augmented_observer.hpp.
#include "moto/estimator/observer/augmented_observer.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "moto/estimator/linear/discretize.hpp"

namespace moto::obs {

namespace {

void check_sizes(Eigen::Index y, Eigen::Index want, double dt) {
  if (y != want)
    throw std::invalid_argument("augmented observer step: y has " + std::to_string(y) + " entries, the design has " +
                                std::to_string(want) + " outputs");
  if (!(dt > 0.0) || !std::isfinite(dt)) throw std::invalid_argument("augmented observer step: dt must be finite and > 0");
}

void check_dt(double dt, double want) {
  if (!(std::abs(dt - want) <= 1e-9 * want))
    throw std::invalid_argument("augmented observer step: dt = " + std::to_string(dt) + " s, the design's sample time is " +
                                std::to_string(want) + " s");
}

/// M = (I - L C) A_d and N = (I - L C) B_d - L D of a discrete augmented design.
void precompose(const AugmentedDesign& d, Eigen::MatrixXd& M, Eigen::MatrixXd& N) {
  if (d.L.size() == 0) throw std::invalid_argument("augmented observer: the design has no discrete part (rate 0)");
  const Eigen::MatrixXd ILC = Eigen::MatrixXd::Identity(d.states(), d.states()) - d.L * d.model.C;
  M = ILC * d.Ad;
  N = ILC * d.Bd - d.L * d.model.D;
}

}  // namespace

// ---------------------------------------------------------------- discrete

AugmentedDiscreteObserver::AugmentedDiscreteObserver(const AugmentedDesign& d)
    : speed_(d.base.speed), dt_(d.dt), X_star_(d.base.X_star), u_star_(d.base.u_star), y_star_(d.base.y_star) {
  precompose(d, M_, N_);
  L_ = d.L;
  z_ = Eigen::VectorXd::Zero(d.states());
  tmp_ = z_;
  X_hat_ = X_star_;
}

const State& AugmentedDiscreteObserver::step(const Input& u, const Eigen::Ref<const Eigen::VectorXd>& y, double dt) {
  check_sizes(y.size(), y_star_.size(), dt);
  check_dt(dt, dt_);
  tmp_.noalias() = M_ * z_;
  tmp_.noalias() += N_ * (u - u_star_);
  tmp_.noalias() += L_ * (y - y_star_);
  z_.swap(tmp_);
  X_hat_ = X_star_ + z_.head<ix::n>();
  return X_hat_;
}

void AugmentedDiscreteObserver::set_estimate(const State& X_hat) {
  X_hat_ = X_hat;
  z_.head<ix::n>() = X_hat - X_star_;
}

// ---------------------------------------------------------------- continuous

AugmentedLinearObserver::AugmentedLinearObserver(const AugmentedDesign& d)
    : speed_(d.base.speed), X_star_(d.base.X_star), u_star_(d.base.u_star), y_star_(d.base.y_star) {
  const int n = d.states(), m = d.base.outputs();
  F_ = d.model.A - d.G * d.model.C;
  Bw_.resize(n, iu::n + m);
  Bw_ << d.model.B - d.G * d.model.D, d.G;
  z_ = Eigen::VectorXd::Zero(n);
  w_.resize(iu::n + m);
  X_hat_ = X_star_;
}

const State& AugmentedLinearObserver::step(const Input& u, const Eigen::Ref<const Eigen::VectorXd>& y, double dt) {
  check_sizes(y.size(), y_star_.size(), dt);
  if (dt != dt_cached_) {
    const linear::ZohResult z = linear::zoh(F_, Bw_, dt);  // exact for u, y held over the step
    Phi_ = z.Ad;
    Gamma_ = z.Bd;
    dt_cached_ = dt;
  }
  w_.head<iu::n>() = u - u_star_;
  w_.tail(y_star_.size()) = y - y_star_;
  z_ = (Phi_ * z_ + Gamma_ * w_).eval();
  X_hat_ = X_star_ + z_.head<ix::n>();
  return X_hat_;
}

void AugmentedLinearObserver::set_estimate(const State& X_hat) {
  X_hat_ = X_hat;
  z_.head<ix::n>() = X_hat - X_star_;
}

// ---------------------------------------------------------------- scheduled

AugmentedScheduledObserver::AugmentedScheduledObserver(const std::vector<AugmentedDesign>& designs) {
  if (designs.empty()) throw std::invalid_argument("augmented schedule: no designs");
  dt_ = designs.front().dt;
  aug_ = designs.front().augmentation;
  for (const AugmentedDesign& d : designs) {
    Point p{d.base.speed, d.base.X_star, d.base.u_star, d.base.y_star, {}, {}, d.L};
    precompose(d, p.M, p.N);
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

const State& AugmentedScheduledObserver::step(const Input& u, const Eigen::Ref<const Eigen::VectorXd>& y, double dt) {
  check_sizes(y.size(), outputs(), dt);
  check_dt(dt, dt_);
  // Bracket of the estimated forward speed, clamped to the grid; weight w of the upper point.
  speed_ = std::clamp(X_hat_(ix::v_x), points_.front().speed, points_.back().speed);
  std::size_t i = 0;
  while (i + 2 < points_.size() && speed_ > points_[i + 1].speed) ++i;
  const Point& a = points_[i];
  const Point& b = points_.size() > 1 ? points_[i + 1] : a;
  const double w = b.speed > a.speed ? (speed_ - a.speed) / (b.speed - a.speed) : 0.0;
  auto lerp = [w](const auto& p, const auto& q) { return ((1.0 - w) * p + w * q).eval(); };
  const State X_star = lerp(a.X_star, b.X_star);
  Eigen::VectorXd z(a.M.rows());
  z << X_hat_ - X_star, d_;
  const Eigen::VectorXd zn = lerp(a.M, b.M) * z + lerp(a.N, b.N) * (u - lerp(a.u_star, b.u_star)) +
                             lerp(a.L, b.L) * (y - lerp(a.y_star, b.y_star));
  X_hat_ = X_star + zn.head<ix::n>();
  d_ = zn.tail(d_.size());
  return X_hat_;
}

}  // namespace moto::obs
