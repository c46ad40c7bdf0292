// The matched plant's facade (matched_simulation.hpp): forwards to sim::Plant and sim::Simulator.
#include "moto/reference_sim/matched_simulation.hpp"

#include "contact_summary.hpp"
#include "moto/simbody/plant.hpp"
#include "moto/simbody/plant_sensors.hpp"
#include "moto/simbody/simulator.hpp"
#include "plant_with_simulator.hpp"

namespace moto::sim {

struct MatchedSimulation::Impl : detail::PlantWithSimulator<Plant, Simulator> {
  using PlantWithSimulator::PlantWithSimulator;
};

MatchedSimulation::MatchedSimulation(const VehicleParams& p, const ModelConfig& cfg, const SimulatorOptions& opt)
    : impl_(std::make_unique<Impl>(p, cfg, opt)) {}
MatchedSimulation::~MatchedSimulation() = default;

void MatchedSimulation::initialize(const FullState& Z0, const Input& u0, double t0, const PlantPose& pose) {
  impl_->simulator.initialize(Z0, u0, t0, pose);
}

std::vector<Sample> MatchedSimulation::run(double t_end, const Rider& rider) { return impl_->simulator.run(t_end, rider); }

double MatchedSimulation::time() const { return impl_->simulator.time(); }

IntegratorStats MatchedSimulation::stats() const { return impl_->simulator.stats(); }

PlantProbe MatchedSimulation::probe(const State& X, const Input& u, const PlantPose& pose, const SensorSet* set) const {
  const SimTK::State st = impl_->plant.make_state(X, u, pose);
  const std::array<ContactSample, 2> c = impl_->plant.contacts(st);  // Velocity stage: independent of u
  PlantProbe r;
  for (int w = 0; w < 2; ++w) r.contacts[w] = detail::summary_of(c[w]);  // front, rear
  if (set) r.y = measure(impl_->plant, st, *set);
  return r;
}

}  // namespace moto::sim
