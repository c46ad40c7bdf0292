#include "moto/estimator/simulate.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <boost/numeric/odeint.hpp>

#include "simulate_interval.hpp"

namespace moto {

namespace detail {

long EvaluationCounter::interval_limit() const {
  return std::max(kMinIntervalEvaluations, static_cast<long>(opt_.max_evaluations_per_second * opt_.sample_dt));
}

// Checked at every model evaluation (the wall clock every 256 of them).
void EvaluationCounter::count(double t) {
  ++total_;
  // Cheap test first (every evaluation): the message is only composed when a budget is exceeded.
  const bool stiff = total_ - interval_start_ > interval_limit(), steps = total_ > opt_.max_evaluations;
  const bool late = (total_ & 255) == 0 && wall() > opt_.max_wall_seconds;
  if (stiff || steps || late) exceeded(stiff, steps, t);
}

void EvaluationCounter::exceeded(bool stiff, bool steps, double t) const {
  std::ostringstream os;
  if (stiff) {
    os << "stiff at t = " << t << " s: the integrator needed more than " << interval_limit()
       << " model evaluations for one " << opt_.sample_dt << " s sample interval (max_evaluations_per_second "
       << opt_.max_evaluations_per_second << "); the step size collapsed, e.g. a very large steering damper "
       << "K_delta, input torque or a tiny wheel radius; ";
    if (opt_.integrator == Integrator::rk45)
      os << "integrate it with the stiff integrator (--integrator rosenbrock), or raise the budget "
         << "(--max-evals-per-second) to insist";
    else
      os << "raise the budget (--max-evals-per-second) to insist";
  } else if (steps) {
    os << "step budget exceeded at t = " << t << " s: " << total_ << " model evaluations (--max-evals "
       << opt_.max_evaluations << ")";
  } else {
    os << "wall-clock budget exceeded at t = " << t << " s: " << wall() << " s (--max-wall-seconds "
       << opt_.max_wall_seconds << ")";
  }
  throw BudgetExceeded{os.str()};
}

void EvaluationCounter::report(double t) {
  if (!opt_.progress) return;
  const double w = wall();
  if (w - last_progress_ < opt_.progress_interval) return;
  last_progress_ = w;
  opt_.progress(t, total_, w);
}

namespace {
/// Dormand-Prince 5(4), Odeint's default error checker (max norm, atol + rtol (|z| + dt |z_dot|)).
class Rk45 final : public IntervalIntegrator {
 public:
  Rk45(const VehicleParams& p, const ModelConfig& cfg, const SimOptions& opt, EvaluationCounter& counter)
      : p_(p), cfg_(cfg), counter_(counter),
        stepper_(boost::numeric::odeint::make_controlled<Dopri5>(opt.abs_tol, opt.rel_tol)) {}
  void advance(SimArray& z, double t0, double dt, const Input& u) override {
    auto rhs = [&](const SimArray& zz, SimArray& dz, double tt) {
      counter_.count(tt);
      const FullState dZ = full_derivative(p_, cfg_, Eigen::Map<const FullState>(zz.data()), u);
      for (int i = 0; i < ifull::n; ++i) dz[i] = dZ(i);
    };
    boost::numeric::odeint::integrate_adaptive(stepper_, rhs, z, t0, t0 + dt, dt / 4.0);
  }

 private:
  using Dopri5 = boost::numeric::odeint::runge_kutta_dopri5<SimArray>;
  const VehicleParams& p_;
  const ModelConfig& cfg_;
  EvaluationCounter& counter_;
  decltype(boost::numeric::odeint::make_controlled<Dopri5>(1.0, 1.0)) stepper_;
};
}  // namespace

std::unique_ptr<IntervalIntegrator> make_rk45(const VehicleParams& p, const ModelConfig& cfg, const SimOptions& opt,
                                              EvaluationCounter& counter) {
  return std::make_unique<Rk45>(p, cfg, opt, counter);
}

}  // namespace detail

const char* to_string(SimStatus s) {
  switch (s) {
    case SimStatus::completed: return "completed";
    case SimStatus::fall: return "fall";
    default: return "integrator_failure";
  }
}

const char* to_string(Integrator i) { return i == Integrator::rosenbrock ? "rosenbrock" : "rk45"; }

Integrator parse_integrator(const std::string& name) {
  if (name == "rk45") return Integrator::rk45;
  if (name == "rosenbrock") return Integrator::rosenbrock;
  throw std::invalid_argument("integrator '" + name + "': expected rk45 or rosenbrock");
}

Trajectory simulate(const VehicleParams& p, const ModelConfig& cfg, const FullState& Z0, const InputPolicy& input,
                    const SimOptions& opt) {
  validate(cfg);
  Trajectory tr;
  detail::SimArray z;
  for (int i = 0; i < ifull::n; ++i) z[i] = Z0(i);
  const long n_steps = std::lround(opt.duration / opt.sample_dt);
  detail::EvaluationCounter counter(opt);
  const std::unique_ptr<detail::IntervalIntegrator> integrator = opt.integrator == Integrator::rosenbrock
                                                                     ? detail::make_rosenbrock(p, cfg, opt, counter)
                                                                     : detail::make_rk45(p, cfg, opt, counter);
  for (long k = 0;; ++k) {
    const double t = k * opt.sample_dt;
    FullState Z = Eigen::Map<const FullState>(z.data());
    if (!Z.allFinite()) {
      tr.status = SimStatus::integrator_failure;
      tr.message = "non-finite state at t = " + std::to_string(t) + " s";
      break;
    }
    const Input u = input(t, Z);
    tr.t.push_back(t);
    tr.Z.push_back(Z);
    tr.u.push_back(u);
    if (std::abs(Z(ix::phi)) > opt.fall_roll) {
      tr.status = SimStatus::fall;
      tr.message = "fall: |phi| exceeded the limit at t = " + std::to_string(t) + " s";
      break;
    }
    if (k >= n_steps) break;
    counter.report(t);
    counter.start_interval();
    try {
      integrator->advance(z, t, opt.sample_dt, u);
    } catch (const detail::BudgetExceeded& e) {
      tr.status = SimStatus::integrator_failure;
      tr.message = e.message;
      tr.budget_exceeded = true;
      break;
    } catch (const std::exception& e) {
      tr.status = SimStatus::integrator_failure;
      tr.message = std::string("integrator failure at t = ") + std::to_string(t) + " s: " + e.what();
      break;
    }
  }
  tr.rhs_evaluations = counter.total();
  tr.jacobian_evaluations = integrator->jacobians;
  return tr;
}

}  // namespace moto
