// The `realistic` plant and its simulator behind a facade free of Simbody types (pimpl), for the
// layers above reference_sim (moto::runs): they compile without Simbody headers and without the
// -UNDEBUG those need (docs/architecture.md, "NDEBUG boundary"). It forwards to the private
// sim::RealisticPlant and sim::RealisticSimulator (moto/simbody/realistic_plant.hpp,
// realistic_simulator.hpp; docs/realistic_plant.md).
#pragma once

#include <Eigen/Core>
#include <memory>

#include "moto/estimator/sensors.hpp"
#include "moto/estimator/state.hpp"
#include "moto/reference_sim/realistic_config.hpp"
#include "moto/reference_sim/realistic_params.hpp"
#include "moto/reference_sim/realistic_types.hpp"
#include "moto/reference_sim/sim_types.hpp"

namespace moto::sim {

class RealisticSimulation {
 public:
  /// Builds the plant (sim::RealisticPlant(p, cfg): throws what it throws) and its simulator.
  RealisticSimulation(const RealisticParams& p, const RealisticConfig& cfg, const SimulatorOptions& opt);
  ~RealisticSimulation();
  RealisticSimulation(const RealisticSimulation&) = delete;
  RealisticSimulation& operator=(const RealisticSimulation&) = delete;

  /// realistic_straight_start(plant, V): the matched equilibrium at V [m/s] on the settled pose.
  RealisticStart straight_start(double V) const;
  /// RealisticSimulator::initialize: from Z0 = [X; x; y] with `pose` and inputs u0 at t0 [s].
  void initialize(const FullState& Z0, const Input& u0, const RealisticPose& pose, double t0 = 0.0);
  /// RealisticSimulator::run: integrates to t_end [s] with the simulator's end conditions.
  RealisticRun run(double t_end, const Rider& rider = Rider{});
  double time() const;  ///< [s]
  IntegratorStats stats() const;
  /// RealisticSimulator::switch_integration: from the time reached on, integrates at `accuracy` [-]
  /// with the step cap max_step [s] (0: realistic_integrator_options' rule).
  void switch_integration(double accuracy, double max_step);
  /// The pose of the simulator's current state (RealisticPlant::get_pose).
  RealisticPose pose() const;
  /// measure(plant, make_state(X, u, pose), set) (moto/simbody/plant_sensors.hpp): size set.size().
  /// Non-const: it reuses one scratch State of this object, so not for concurrent calls on it.
  Eigen::VectorXd measure(const State& X, const Input& u, const RealisticPose& pose, const SensorSet& set);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace moto::sim
