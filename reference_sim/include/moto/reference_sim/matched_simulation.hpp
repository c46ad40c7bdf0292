// The `matched` plant and its simulator behind a facade free of Simbody types (pimpl), for the
// layers above reference_sim (moto::runs): they compile without Simbody headers and without the
// -UNDEBUG those need (docs/architecture.md, "NDEBUG boundary"). It forwards to the private
// sim::Plant and sim::Simulator (moto/simbody/plant.hpp, simulator.hpp; docs/reference_sim.md).
#pragma once

#include <Eigen/Core>
#include <array>
#include <memory>
#include <vector>

#include "moto/estimator/model_config.hpp"
#include "moto/estimator/sensors.hpp"
#include "moto/estimator/state.hpp"
#include "moto/estimator/vehicle_params.hpp"
#include "moto/reference_sim/sim_types.hpp"

namespace moto::sim {

/// What the plant reports at one state (X, u, pose): the contact summaries and the clean
/// measurements.
struct PlantProbe {
  std::array<ContactSummary, 2> contacts;  ///< front, rear (Velocity stage: independent of u)
  Eigen::VectorXd y;                       ///< measure(plant, state, set) (size set.size()); empty without a set
};

class MatchedSimulation {
 public:
  /// Builds the plant (sim::Plant(p, cfg): throws what it throws) and its simulator with `opt`.
  MatchedSimulation(const VehicleParams& p, const ModelConfig& cfg, const SimulatorOptions& opt);
  ~MatchedSimulation();
  MatchedSimulation(const MatchedSimulation&) = delete;
  MatchedSimulation& operator=(const MatchedSimulation&) = delete;

  /// Simulator::initialize: Z0 = [X; x; y], inputs u0, wheel angles from `pose`.
  void initialize(const FullState& Z0, const Input& u0, double t0 = 0.0, const PlantPose& pose = {});
  /// Simulator::run: integrates to t_end [s], the rider at the control instants.
  std::vector<Sample> run(double t_end, const Rider& rider = Rider{});
  double time() const;  ///< [s]
  IntegratorStats stats() const;

  /// One Simbody state at (X, u, pose) (Plant::make_state), its contacts (Plant::contacts) and,
  /// when set is not null, measure(plant, state, *set) (moto/simbody/plant_sensors.hpp).
  PlantProbe probe(const State& X, const Input& u, const PlantPose& pose, const SensorSet* set) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace moto::sim
