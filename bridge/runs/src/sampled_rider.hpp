// The rider side of the two Simbody runs (matched_plant.cpp, realistic_plant.cpp), internal to
// moto::runs. The simulators record a sample at t_k before the rider acts there (the rider is
// called at the start of the next chunk), so a sample is complete only when the rider's input
// u_k = policy(t_k, Z_k) is known: SampledRider holds the recorded sample as pending and hands u_k
// to the plant's completion (input, measurements at (X_k, u_k)) when the simulator asks the rider
// at t_k. Nothing is shifted afterwards. One policy serves the whole run: it is asked once at t_0
// for the simulator's initial input, and the simulator's own call at t_0 gets the same input
// (the rider recomputes only at a new sample index, rider.hpp; a replay is a function of t).
#pragma once

#include <algorithm>
#include <cmath>
#include <functional>
#include <stdexcept>
#include <string>

#include "moto/reference_sim/sim_types.hpp"  // Rider, SimulatorOptions
#include "moto/rider/scenario.hpp"
#include "moto/runs/plant.hpp"  // RunOptions
#include "moto/runs/run_record.hpp"

namespace moto::runs::detail {

class SampledRider {
 public:
  /// complete(u): completes the pending sample with the input applied from its instant on.
  using Complete = std::function<void(const Input& u)>;

  SampledRider(const rider::Scenario& s, const ModelConfig& design_cfg, const FullState& Z0, Complete complete)
      : policy_(rider::make_policy(s, design_cfg)), u0_(policy_(0.0, Z0)), complete_(std::move(complete)) {}

  const Input& u0() const { return u0_; }

  /// The simulators' rider: asks the policy at t and completes the sample pending at t.
  sim::Rider rider() {
    return [this](double t, const FullState& Z, const Input&) {
      const Input u = policy_(t, Z);
      if (pending_) {
        if (std::abs(t - t_pending_) > 1e-9 * std::max(1.0, std::abs(t)))
          throw std::logic_error("SampledRider: the rider is asked at t = " + std::to_string(t) +
                                 " s with the sample of t = " + std::to_string(t_pending_) + " s pending");
        pending_ = false;
        complete_(u);
      }
      return u;
    };
  }

  /// A sample was recorded at t_sim (simulator clock) with state Z; it waits for its input.
  void expect(double t_sim, const FullState& Z) {
    pending_ = true;
    t_pending_ = t_sim;
    Z_pending_ = Z;
  }

  /// End of the run: the pending sample (the last) gets the policy's input at its instant when the
  /// run completed, else the input in force at the end (`u_in_force`).
  void finish(SimStatus status, const Input& u_in_force) {
    if (!pending_) return;
    pending_ = false;
    complete_(status == SimStatus::completed ? policy_(t_pending_, Z_pending_) : u_in_force);
  }

 private:
  InputPolicy policy_;
  Input u0_;
  Complete complete_;
  bool pending_ = false;
  double t_pending_ = 0.0;
  FullState Z_pending_ = FullState::Zero();
};

/// The simulator grids of a scenario (control and sample period 1 / f_s) and the run's budgets.
/// Throws std::invalid_argument for an integrator choice (RunOptions::integrator: jourdain only).
inline sim::SimulatorOptions simulator_options(const rider::Scenario& s, double accuracy, const RunOptions& opt) {
  if (opt.integrator != Integrator::rk45)
    throw std::invalid_argument(std::string("integrator ") + to_string(opt.integrator) +
                                ": a choice of the jourdain plant only (the Simbody plants use Simbody's)");
  const RunBudgets& b = opt.budgets;
  sim::SimulatorOptions so;
  so.accuracy = accuracy;
  so.max_evaluations_per_second = b.max_evaluations_per_second;
  so.max_evaluations = b.max_evaluations;
  so.max_wall_seconds = b.max_wall_seconds;
  so.sample_period = 1.0 / s.sample_rate;
  so.control_period = 1.0 / s.sample_rate;
  return so;
}

/// Sample count and end time of the status from the samples (t_end: the last sample's time, or
/// t_reached when there is none).
inline void finish_status(RunRecord& r, double t_reached) {
  r.status.samples = r.samples.size();
  r.status.t_end = r.samples.empty() ? t_reached : r.samples.back().t;
}

}  // namespace moto::runs::detail
