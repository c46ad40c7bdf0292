// The budgets of one Simbody run (private to reference_sim; docs/reliability.md sec. 2): the
// stiffness guard (realizations per sample interval), the step budget (realizations of the run)
// and the wall clock, as SimulatorOptions gives them. SampledLoop checks them after every return
// of the integrator; exceeding one throws BudgetExceeded with a message naming the budget and the
// `moto simulate` option that raises it (the messages of the Jourdain engine, estimator/simulate.hpp).
#pragma once

#include <chrono>
#include <stdexcept>
#include <string>

#include "moto/reference_sim/sim_types.hpp"  // SimulatorOptions

namespace moto::sim::detail {

/// A run stopped by one of its budgets; what() is the one-line reason.
class BudgetExceeded : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class RunBudget {
 public:
  /// Throws std::invalid_argument for a budget that is not positive.
  explicit RunBudget(const SimulatorOptions& opt);
  /// Starts the clock and the counts (realizations counted from 0 by the integrator).
  void start();
  /// A new sample interval starts with `realizations` done so far.
  void next_interval(long realizations) { interval_start_ = realizations; }
  /// Throws BudgetExceeded when a budget is exceeded at time t [s] after `realizations` in all.
  void check(double t, long realizations) const;
  /// Realizations allowed in one sample interval: max(1000, rate x sample_period).
  long interval_limit() const { return interval_limit_; }

 private:
  double wall_seconds() const;

  SimulatorOptions opt_;
  long interval_limit_;
  long interval_start_ = 0;
  std::chrono::steady_clock::time_point t0_;
};

}  // namespace moto::sim::detail
