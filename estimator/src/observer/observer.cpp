// Runtime observers, eq. (50a). See observer.hpp and docs/observer.md sec. 5.
#include "moto/estimator/observer/observer.hpp"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>


namespace moto::obs {

namespace {

/// Spectral radius of A - G C [1/s].
double spectral_radius(const Eigen::MatrixXd& A, const Eigen::MatrixXd& G, const Eigen::MatrixXd& C) {
  const Eigen::MatrixXd F = A - G * C;
  return Eigen::EigenSolver<Eigen::MatrixXd>(F, false).eigenvalues().cwiseAbs().maxCoeff();
}

/// RK4's real-axis stability limit is h |lambda| < 2.785; 2 leaves a margin for the nonlinear
/// model's Jacobian away from the design point.
constexpr double kRk4StepFactor = 2.0;

/// Classical RK4 over dt in n = ceil(dt / h_max) substeps with the right-hand side f(X).
template <class F>
void rk4(State& X, double dt, double h_max, const F& f) {
  const int n = std::max(1, static_cast<int>(std::ceil(dt / h_max - 1e-12)));
  const double h = dt / n;
  for (int i = 0; i < n; ++i) {
    const State k1 = f(X);
    const State k2 = f((X + 0.5 * h * k1).eval());
    const State k3 = f((X + 0.5 * h * k2).eval());
    const State k4 = f((X + h * k3).eval());
    X += (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
  }
}

}  // namespace

const char* to_string(SampleUse u) { return u == SampleUse::held ? "held" : "current"; }

// ---------------------------------------------------------------- Observer (the sample clock)

const State& Observer::update(const SensorSample& s) {
  if (s.y.size() != outputs())
    throw std::invalid_argument("observer update: y has " + std::to_string(s.y.size()) + " entries, the observer has " +
                                std::to_string(outputs()) + " outputs");
  if (!std::isfinite(s.t)) throw std::invalid_argument("observer update: non-finite sample time");
  if (k_ == 0) {
    start(s);
  } else {
    const double dt = s.t - prev_.t;
    if (!(dt > 0.0))
      throw std::invalid_argument("observer update: sample time " + std::to_string(s.t) +
                                  " s does not follow the previous " + std::to_string(prev_.t) + " s");
    advance(prev_, s, dt);
  }
  prev_ = s;
  ++k_;
  return estimate();
}

void Observer::reset(const State& X_hat_0) {
  restart(X_hat_0);
  k_ = 0;
}

// ---------------------------------------------------------------- LinearObserver (continuous)

LinearObserver::LinearObserver(const ObserverDesign& d)
    : speed_(d.speed), X_star_(d.X_star), u_star_(d.u_star), y_star_(d.y_star), step_(d.A, d.B, d.C, d.D, d.G),
      X_hat_(d.X_star) {}

void LinearObserver::advance(const SensorSample& prev, const SensorSample&, double dt) {
  State x = X_hat_ - X_star_;
  step_.advance(x, prev.u - u_star_, prev.y - y_star_, dt);  // u_{k-1}, y_{k-1} held over [t_{k-1}, t_k]
  X_hat_ = X_star_ + x;
}

// ---------------------------------------------------------------- DiscreteObserver

template <int M>
DiscreteObserver<M>::DiscreteObserver(const ObserverDesign& d, double rel_jitter)
    : speed_(d.speed), rel_jitter_(rel_jitter), X_star_(d.X_star), u_star_(d.u_star) {
  if (!d.discrete) throw std::invalid_argument("discrete observer: the design has no discrete part (rate 0)");
  if (M != Eigen::Dynamic && d.outputs() != M)
    throw std::invalid_argument("discrete observer: design has " + std::to_string(d.outputs()) +
                                " outputs, this instance is for " + std::to_string(M));
  if (!(rel_jitter >= 0.0 && rel_jitter < 0.5))
    throw std::invalid_argument("discrete observer: the sample-time tolerance must be in [0, 0.5)");
  const DiscreteDesign& dd = *d.discrete;
  dt_ = dd.dt;
  y_star_ = d.y_star;
  ILC_ = MatX::Identity() - dd.L * d.C;
  Mx_ = ILC_ * dd.Ad;  // (I - L C) Ad
  Nb_ = ILC_ * dd.Bd;  // (I - L C) Bd
  LD_ = dd.L * d.D;    // L D
  L_ = dd.L;
  x_.setZero();
  X_hat_ = X_star_;
}

template <int M>
void DiscreteObserver<M>::start(const SensorSample& s) {
  // x_{0|0} = x_{0|-1} + L (dy_0 - C x_{0|-1} - D du_0): the update without a prediction.
  State x;
  x.noalias() = ILC_ * x_;
  x.noalias() += L_ * (s.y - y_star_);
  x.noalias() -= LD_ * (s.u - u_star_);
  x_ = x;
  X_hat_ = X_star_ + x_;
}

template <int M>
void DiscreteObserver<M>::advance(const SensorSample& prev, const SensorSample& s, double dt) {
  if (!(std::abs(dt - dt_) <= rel_jitter_ * dt_))
    throw std::invalid_argument("discrete observer update: t_k - t_{k-1} = " + std::to_string(dt) +
                                " s, the design's sample time is " + std::to_string(dt_) + " s");
  step_fixed(prev.u, s.u, s.y);
}

template class DiscreteObserver<4>;
template class DiscreteObserver<8>;
template class DiscreteObserver<Eigen::Dynamic>;

std::unique_ptr<Observer> make_discrete_observer(const ObserverDesign& d, double rel_jitter) {
  if (!d.discrete) throw std::invalid_argument("discrete observer: the design has no discrete part (rate 0)");
  switch (d.outputs()) {
    case 4: return std::make_unique<DiscreteObserver<4>>(d, rel_jitter);
    case 8: return std::make_unique<DiscreteObserver<8>>(d, rel_jitter);
    default: return std::make_unique<DiscreteObserver<Eigen::Dynamic>>(d, rel_jitter);
  }
}

// ---------------------------------------------------------------- ExtendedObserver

ExtendedObserver::ExtendedObserver(const VehicleParams& p, const ModelConfig& cfg, const ObserverDesign& d)
    : p_(p), cfg_(cfg), set_(d.sensors), speed_(d.speed), G_(d.G), X_hat_(d.X_star) {
  h_max_ = kRk4StepFactor / spectral_radius(d.A, d.G, d.C);
}

State ExtendedObserver::rhs(const State& X, const Input& u, const Eigen::VectorXd& y) const {
  const State Xd = h<double>(p_, cfg_, X, u);
  const Eigen::VectorXd g = output_map<double>(p_, cfg_, set_, X, Xd);  // g(X, h(X, u), u)
  return Xd + G_ * (y - g);
}

void ExtendedObserver::advance(const SensorSample& prev, const SensorSample&, double dt) {
  rk4(X_hat_, dt, h_max_, [&](const State& X) { return rhs(X, prev.u, prev.y); });  // u_{k-1}, y_{k-1} held
}

// ---------------------------------------------------------------- ScheduledObserver

ScheduledObserver::ScheduledObserver(const VehicleParams& p, const ModelConfig& cfg, GainSchedule schedule, Model model)
    : p_(p), cfg_(cfg), schedule_(std::move(schedule)), model_(model) {
  schedule_.validate();
  double rho = 0.0;
  for (const ObserverDesign& d : schedule_.designs) rho = std::max(rho, spectral_radius(d.A, d.G, d.C));
  h_max_ = kRk4StepFactor / rho;
  const ObserverDesign& d0 = schedule_.designs.front();
  interpolate_into(schedule_, d0.speed, point_);
  X_hat_ = d0.X_star;
}

State ScheduledObserver::rhs(const State& X, const Input& u, const Eigen::VectorXd& y) const {
  const ScheduledPoint& s = point_;
  if (model_ == Model::linear) {
    const State x = X - s.X_star;
    const Input du = u - s.u_star;
    const Eigen::VectorXd innov = (y - s.y_star) - s.C * x - s.D * du;
    return s.A * x + s.B * du + s.G * innov;
  }
  const SensorSet& set = schedule_.designs.front().sensors;
  const State Xd = h<double>(p_, cfg_, X, u);
  return Xd + s.G * (y - output_map<double>(p_, cfg_, set, X, Xd));
}

void ScheduledObserver::advance(const SensorSample& prev, const SensorSample&, double dt) {
  interpolate_into(schedule_, X_hat_(ix::v_x), point_);  // gain held over [t_{k-1}, t_k]
  rk4(X_hat_, dt, h_max_, [&](const State& X) { return rhs(X, prev.u, prev.y); });  // u_{k-1}, y_{k-1} held
}

}  // namespace moto::obs
