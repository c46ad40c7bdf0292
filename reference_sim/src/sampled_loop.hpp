// The stepping loop shared by Simulator and RealisticSimulator (private to reference_sim): an
// integrator from SimulatorOptions, the control grid t0 + k Tc and the sample grid t0 + k Ts
// (integer k: no drift), control instants as scheduled events (the integrator lands on them
// exactly, the inputs change in the advanced state, the integrator is reinitialized) and sample
// instants as report times (interpolated). docs/reference_sim.md, Support layer: the first stepTo after initialize may return
// without stepping, so everything is driven by a loop on the time reached.
#pragma once

#include <functional>
#include <memory>

#include <Simbody.h>

#include "moto/simbody/simulator.hpp"  // SimulatorOptions, IntegratorStats
#include "run_budget.hpp"

namespace moto::sim::detail {

/// The integrator of opt.integrator on `system` with opt.accuracy and opt.max_step. Throws
/// std::invalid_argument when a period or the accuracy is not positive.
std::unique_ptr<SimTK::Integrator> make_integrator(const SimTK::MultibodySystem& system, const SimulatorOptions& opt);

/// Statistics of an integrator, plus the caller's count of re-initializations.
IntegratorStats integrator_stats(const SimTK::Integrator& integ, long reinitializations);

/// What a plant's simulator does at the instants of the loop.
struct LoopHooks {
  /// Rider at a control instant t [s] on the advanced state (inputs of the plant stored in it):
  /// returns true when it changed the inputs. Empty: no rider, the inputs stay constant.
  std::function<bool(double t, SimTK::State& advanced)> control;
  /// Called with the (possibly interpolated) state at every sample instant.
  std::function<void(const SimTK::State& s)> sample;
  /// Checked after every pass (after the sample, before the next step): true ends the run.
  /// Empty: never.
  std::function<bool(const SimTK::State& s)> stop;
};

/// How SampledLoop::run ended.
enum class LoopEnd { reached_t_end, stopped, integrator_ended };

class SampledLoop {
 public:
  /// `system` must outlive the loop. every_internal_step: return to the loop (and so to
  /// hooks.stop) after every internal step instead of only at report and scheduled times.
  SampledLoop(const SimTK::MultibodySystem& system, const SimulatorOptions& opt, bool every_internal_step);

  /// Starts at s (its time is t0 [s]): resets the grids, the statistics and the reinit count.
  void initialize(const SimTK::State& s);
  /// Integrates to t_end [s] (never beyond, so runs can be chained): the control hook at every
  /// control instant in [t_now, t_end), the sample hook at every sample instant in [t_now, t_end]
  /// not recorded yet. integrator_ended: the integrator reported the end of the simulation.
  /// The budgets of opt (run_budget.hpp) are checked at every return of the integrator (every
  /// internal step with every_internal_step, else at least every kStepsPerReturn steps and at every
  /// sample and control instant); exceeding one throws BudgetExceeded.
  LoopEnd run(double t_end, const LoopHooks& hooks);
  /// Goes on from the current time with the integrator of `opt` (its integrator, accuracy and
  /// max_step; the grids and budgets stay the loop's): a new integrator initialized on the
  /// advanced state, which is the state at the time reached when the last run ended on a control
  /// instant or t_end (run never steps past either). The step size restarts from Simbody's initial
  /// guess, as at initialize(); the statistics go on counting from the old integrator's.
  void switch_integrator(const SimulatorOptions& opt);

  /// Internal steps after which the integrator returns to the loop at the latest (so that the
  /// budgets are checked inside a long sample interval); a normal interval takes a few steps.
  static constexpr int kStepsPerReturn = 1000;

  const SimTK::Integrator& integrator() const { return *integ_; }
  IntegratorStats stats() const;
  const SimulatorOptions& options() const { return opt_; }

 private:
  double sample_time(long k) const { return t0_ + static_cast<double>(k) * opt_.sample_period; }
  double control_time(long k) const { return t0_ + static_cast<double>(k) * opt_.control_period; }
  void skip_passed_instants(double t_start);
  /// Realizations since initialize(), over every integrator of the run [-].
  long realizations() const { return carried_.realizations + integ_->getNumRealizations(); }

  const SimTK::MultibodySystem* system_;
  bool every_internal_step_;
  SimulatorOptions opt_;
  std::unique_ptr<SimTK::Integrator> integ_;
  RunBudget budget_;
  double t0_ = 0.0;
  long next_sample_ = 0;   ///< index k of the next sample instant t0 + k Ts
  long next_control_ = 0;  ///< index k of the next control instant t0 + k Tc
  long reinits_ = 0;
  IntegratorStats carried_;  ///< counts of the integrators replaced by switch_integrator since initialize()
};

}  // namespace moto::sim::detail
