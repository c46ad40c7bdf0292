// The realistic plant's facade (realistic_simulation.hpp): forwards to sim::RealisticPlant and
// sim::RealisticSimulator.
#include "moto/reference_sim/realistic_simulation.hpp"

#include "moto/simbody/plant_sensors.hpp"
#include "moto/simbody/realistic_plant.hpp"
#include "moto/simbody/realistic_simulator.hpp"
#include "moto/simbody/realistic_start.hpp"
#include "plant_with_simulator.hpp"

namespace moto::sim {

struct RealisticSimulation::Impl : detail::PlantWithSimulator<RealisticPlant, RealisticSimulator> {
  using PlantWithSimulator::PlantWithSimulator;
  /// measure's state: make_state's on the first call, then the same state with set_state and
  /// set_inputs, which write every variable make_state sets (the rest keep the model state's
  /// values, as in a fresh copy), so that a sample costs no copy of the whole State (its cache
  /// and per-subsystem tables: ~4 % of a danger run, docs/benchmarks.md "The danger library's
  /// cost"); the values measured are the same to the last bit.
  SimTK::State measured;
  bool have_measured = false;
};

RealisticSimulation::RealisticSimulation(const RealisticParams& p, const RealisticConfig& cfg,
                                         const SimulatorOptions& opt)
    : impl_(std::make_unique<Impl>(p, cfg, opt)) {}
RealisticSimulation::~RealisticSimulation() = default;

RealisticStart RealisticSimulation::straight_start(double V) const { return realistic_straight_start(impl_->plant, V); }

void RealisticSimulation::initialize(const FullState& Z0, const Input& u0, const RealisticPose& pose, double t0) {
  impl_->simulator.initialize(Z0, u0, pose, t0);
}

RealisticRun RealisticSimulation::run(double t_end, const Rider& rider) { return impl_->simulator.run(t_end, rider); }

double RealisticSimulation::time() const { return impl_->simulator.time(); }

IntegratorStats RealisticSimulation::stats() const { return impl_->simulator.stats(); }

void RealisticSimulation::switch_integration(double accuracy, double max_step) {
  impl_->simulator.switch_integration(accuracy, max_step);
}

RealisticPose RealisticSimulation::pose() const { return impl_->plant.get_pose(impl_->simulator.state()); }

Eigen::VectorXd RealisticSimulation::measure(const State& X, const Input& u, const RealisticPose& pose,
                                             const SensorSet& set) {
  Impl& m = *impl_;
  if (!m.have_measured) {
    m.measured = m.plant.make_state(X, u, pose);
    m.have_measured = true;
  } else {
    m.plant.set_state(m.measured, X, pose);
    m.plant.set_inputs(m.measured, u);
  }
  return sim::measure(m.plant, m.measured, set);
}

}  // namespace moto::sim
