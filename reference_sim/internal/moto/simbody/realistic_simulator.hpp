// Time integration of the realistic plant with the sampled-data rider of `Simulator`:
// same grids (control and sample instants t0 + k period, integrator stopped exactly at control
// instants), plus the end conditions of large motions: a run ends with status `fall` when
// |phi| > params().fall_roll or a ground-touch point reaches the ground, and with
// `integrator_failure` when Simbody throws or the state becomes non-finite. The samples up to the
// end (including the final state) are kept; a fall's final state is the state at the first instant
// of its step at which the fall condition holds, to within 1e-6 s (docs/simbody.md sec. 5), and
// RealisticRun::t_end is that instant, and so are time() and state() after it (a pose or a measurement
// read from state() is the final sample's). psi is unwrapped (continuous) in the samples. The
// internal step is at most control_period / 3 unless SimulatorOptions::max_step is set
// (sim::realistic_integrator_options, moto/reference_sim/realistic_integration.hpp).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "moto/reference_sim/realistic_types.hpp"  // RealisticSample, RealisticRun
#include "moto/simbody/realistic_plant.hpp"
#include "moto/simbody/simulator.hpp"  // SimulatorOptions, IntegratorStats, Rider

namespace moto::sim {

class RealisticSimulator {
 public:
  explicit RealisticSimulator(const RealisticPlant& plant, const SimulatorOptions& opt = SimulatorOptions{});
  ~RealisticSimulator();
  RealisticSimulator(const RealisticSimulator&) = delete;
  RealisticSimulator& operator=(const RealisticSimulator&) = delete;

  /// Starts at t0 from X (Z0 = [X; x; y]) with the given pose (x, y taken from Z0) and inputs.
  void initialize(const FullState& Z0, const Input& u0, const RealisticPose& pose, double t0 = 0.0);
  /// Integrates to t_end (see Simulator::run). After a fall or a failure further runs return at once.
  RealisticRun run(double t_end, const Rider& rider = Rider{});

  double time() const;
  const SimTK::State& state() const;
  IntegratorStats stats() const;
  /// Goes on from the time reached (a control instant: the end of the last run) integrating at
  /// `accuracy` [-] with the step cap of realistic_integrator_options(max_step [s], 0: the rule):
  /// SampledLoop::switch_integrator, a new integrator initialized on the current state.
  void switch_integration(double accuracy, double max_step);
  /// Disable the fall checks (energy tests in which the machine may pass through the ground).
  void set_fall_checks(bool on);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace moto::sim
