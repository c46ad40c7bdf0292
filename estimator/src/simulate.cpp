#include "moto/estimator/simulate.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <sstream>
#include <boost/numeric/odeint.hpp>

namespace moto {

namespace {
// Thrown from the right-hand side when a budget is exceeded, caught in simulate (never escapes).
struct BudgetExceeded {
  std::string message;
};

// Budget bookkeeping of one run (SimOptions, "Budgets").
struct Budget {
  const SimOptions& opt;
  std::chrono::steady_clock::time_point start = std::chrono::steady_clock::now();
  double last_progress = 0.0;  // [s] wall time of the last progress call

  double wall() const { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(); }
  // Evaluations allowed in one sample interval.
  long interval_limit() const {
    return std::max(kMinIntervalEvaluations, static_cast<long>(opt.max_evaluations_per_second * opt.sample_dt));
  }
  // Checked at every model evaluation (the wall clock every 256 of them).
  void check(long in_interval, long total, double t) {
    // Cheap test first (every evaluation): the message is only composed when a budget is exceeded.
    const bool stiff = in_interval > interval_limit(), steps = total > opt.max_evaluations;
    const bool late = (total & 255) == 0 && wall() > opt.max_wall_seconds;
    if (!stiff && !steps && !late) return;
    std::ostringstream os;
    if (stiff)
      os << "stiff at t = " << t << " s: the integrator needed more than " << interval_limit()
         << " model evaluations for one " << opt.sample_dt << " s sample interval (max_evaluations_per_second "
         << opt.max_evaluations_per_second << "); the step size collapsed, e.g. a very large steering damper "
         << "K_delta, input torque or a tiny wheel radius; raise the budget (--max-evals-per-second) to insist";
    else if (steps)
      os << "step budget exceeded at t = " << t << " s: " << total << " model evaluations (--max-evals " << opt.max_evaluations << ")";
    else
      os << "wall-clock budget exceeded at t = " << t << " s: " << wall() << " s (--max-wall-seconds " << opt.max_wall_seconds << ")";
    throw BudgetExceeded{os.str()};
  }
  void report(double t, long total) {
    if (!opt.progress) return;
    const double w = wall();
    if (w - last_progress < opt.progress_interval) return;
    last_progress = w;
    opt.progress(t, total, w);
  }
};
}  // namespace

const char* to_string(SimStatus s) {
  switch (s) {
    case SimStatus::completed: return "completed";
    case SimStatus::fall: return "fall";
    default: return "integrator_failure";
  }
}

Trajectory simulate(const VehicleParams& p, const ModelConfig& cfg, const FullState& Z0, const InputPolicy& input,
                    const SimOptions& opt) {
  namespace odeint = boost::numeric::odeint;
  using Arr = std::array<double, ifull::n>;
  validate(cfg);
  Trajectory tr;
  Arr z;
  for (int i = 0; i < ifull::n; ++i) z[i] = Z0(i);
  const long n_steps = std::lround(opt.duration / opt.sample_dt);
  auto stepper = odeint::make_controlled<odeint::runge_kutta_dopri5<Arr>>(opt.abs_tol, opt.rel_tol);
  Budget budget{opt};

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
    budget.report(t, tr.rhs_evaluations);
    const long at_interval_start = tr.rhs_evaluations;
    auto rhs = [&](const Arr& zz, Arr& dz, double tt) {
      ++tr.rhs_evaluations;
      budget.check(tr.rhs_evaluations - at_interval_start, tr.rhs_evaluations, tt);
      const FullState dZ = full_derivative(p, cfg, Eigen::Map<const FullState>(zz.data()), u);
      for (int i = 0; i < ifull::n; ++i) dz[i] = dZ(i);
    };
    try {
      odeint::integrate_adaptive(stepper, rhs, z, t, t + opt.sample_dt, opt.sample_dt / 4.0);
    } catch (const BudgetExceeded& e) {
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
  return tr;
}

}  // namespace moto
