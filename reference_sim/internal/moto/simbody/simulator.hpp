// Time integration of the Simbody plant with a sampled-data rider (private to reference_sim: the
// layers above use moto/reference_sim/matched_simulation.hpp).
// The rider is called every control_period (default 100 Hz) with the current state and returns
// the inputs held constant until the next call (zero-order hold). Output is sampled every
// sample_period. Both grids are t0 + k * period (integer k: no drift); the integrator is stopped
// exactly at control instants (scheduled events) and interpolates to sample instants.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "moto/reference_sim/sim_types.hpp"  // SimulatorOptions, IntegratorStats, Sample, Rider
#include "moto/simbody/plant.hpp"

namespace moto::sim {

class Simulator {
 public:
  /// `plant` must outlive the simulator.
  explicit Simulator(const Plant& plant, const SimulatorOptions& opt = SimulatorOptions{});
  ~Simulator();
  Simulator(const Simulator&) = delete;
  Simulator& operator=(const Simulator&) = delete;

  /// Starts at t0 from Z0 = [X; x; y] with inputs u0 and wheel angles from `pose` (pose.x, pose.y
  /// are ignored: Z0 carries them). Resets the statistics and the sampling/control grids.
  void initialize(const FullState& Z0, const Input& u0, double t0 = 0.0, const PlantPose& pose = {});

  /// Integrates to t_end. Calls `rider` at every control instant in [t_now, t_end) (including
  /// the initial one on the first run), records a sample at every sample instant in
  /// [t_now, t_end] not recorded yet. Without a rider the inputs stay constant. The integrator
  /// stops exactly at t_end (never steps beyond), so runs can be chained.
  std::vector<Sample> run(double t_end, const Rider& rider = Rider{});

  double time() const;
  const SimTK::State& state() const;  ///< integrator's current state
  IntegratorStats stats() const;
  const SimulatorOptions& options() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace moto::sim
