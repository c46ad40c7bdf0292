// Budgets of a Simbody run (run_budget.hpp).
#include "run_budget.hpp"

#include <algorithm>
#include <sstream>

namespace moto::sim::detail {

namespace {
/// A stiff-free interval is never refused: the floor of the per-interval budget (as the Jourdain
/// engine's), ~40x what a realistic-plant interval of 10 ms needs (~27 realizations).
constexpr long kMinIntervalRealizations = 1000;
}  // namespace

RunBudget::RunBudget(const SimulatorOptions& opt)
    : opt_(opt),
      interval_limit_(std::max(kMinIntervalRealizations,
                               static_cast<long>(opt.max_evaluations_per_second * opt.sample_period))) {
  if (!(opt.max_evaluations_per_second > 0.0) || !(opt.max_evaluations > 0) || !(opt.max_wall_seconds > 0.0))
    throw std::invalid_argument(
        "SimulatorOptions: max_evaluations_per_second, max_evaluations and max_wall_seconds must be positive");
}

void RunBudget::start() {
  interval_start_ = 0;
  t0_ = std::chrono::steady_clock::now();
}

double RunBudget::wall_seconds() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count();
}

void RunBudget::check(double t, long realizations) const {
  const bool stiff = realizations - interval_start_ > interval_limit_;
  const bool steps = realizations > opt_.max_evaluations;
  const double wall = wall_seconds();
  const bool late = wall > opt_.max_wall_seconds;
  if (!(stiff || steps || late)) return;
  std::ostringstream os;
  if (stiff)
    os << "stiff at t = " << t << " s: the Simbody integrator needed more than " << interval_limit_
       << " realizations for one " << opt_.sample_period << " s sample interval (max_evaluations_per_second "
       << opt_.max_evaluations_per_second << "); the step size collapsed, e.g. a very stiff tyre or damper or a "
       << "huge input torque; raise the budget (--max-evals-per-second) to insist";
  else if (steps)
    os << "step budget exceeded at t = " << t << " s: " << realizations
       << " realizations of the Simbody integrator (--max-evals " << opt_.max_evaluations << ")";
  else
    os << "wall-clock budget exceeded at t = " << t << " s: " << wall << " s (--max-wall-seconds "
       << opt_.max_wall_seconds << ")";
  throw BudgetExceeded(os.str());
}

}  // namespace moto::sim::detail
