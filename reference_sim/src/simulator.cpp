// Time integration of the matched plant with a sampled-data rider (simulator.hpp): the shared
// stepping loop of sampled_loop.hpp with the plant's state maps.
#include "moto/simbody/simulator.hpp"

#include <stdexcept>

#include "sampled_loop.hpp"

namespace moto::sim {

const char* to_string(IntegratorKind k) {
  switch (k) {
    case IntegratorKind::runge_kutta_merson: return "rk_merson";
    case IntegratorKind::runge_kutta_feldberg: return "rk_feldberg";
    case IntegratorKind::runge_kutta_3: return "rk3";
    case IntegratorKind::cpodes: return "cpodes";
  }
  return "?";
}

IntegratorKind parse_integrator_kind(const std::string& s) {
  for (IntegratorKind k : {IntegratorKind::runge_kutta_merson, IntegratorKind::runge_kutta_feldberg,
                           IntegratorKind::runge_kutta_3, IntegratorKind::cpodes})
    if (s == to_string(k)) return k;
  throw std::invalid_argument("unknown integrator '" + s + "' (allowed: rk_merson, rk_feldberg, rk3, cpodes)");
}

struct Simulator::Impl {
  const Plant* plant;
  detail::SampledLoop loop;
  bool initialized = false;

  Impl(const Plant& p, const SimulatorOptions& o) : plant(&p), loop(p.system(), o, false) {}
};

Simulator::Simulator(const Plant& plant, const SimulatorOptions& opt) : impl_(std::make_unique<Impl>(plant, opt)) {}
Simulator::~Simulator() = default;

void Simulator::initialize(const FullState& Z0, const Input& u0, double t0, const PlantPose& pose) {
  PlantPose p = pose;
  p.x = Z0[ifull::x];
  p.y = Z0[ifull::y];
  SimTK::State s = impl_->plant->make_state(Z0.head<ix::n>(), u0, p);
  s.setTime(t0);
  impl_->loop.initialize(s);
  impl_->initialized = true;
}

std::vector<Sample> Simulator::run(double t_end, const Rider& rider) {
  Impl& m = *impl_;
  if (!m.initialized) throw std::logic_error("Simulator::run before initialize");
  const Plant& plant = *m.plant;
  std::vector<Sample> out;
  detail::LoopHooks hooks;
  if (rider)
    hooks.control = [&](double t, SimTK::State& s) {
      const Input u_now = plant.get_inputs(s);
      const Input u_new = rider(t, plant.get_full(s), u_now);
      if (u_new == u_now) return false;
      plant.set_inputs(s, u_new);
      return true;
    };
  hooks.sample = [&](const SimTK::State& s) {
    out.push_back({s.getTime(), plant.get_full(s), plant.get_inputs(s), plant.get_pose(s)});
  };
  m.loop.run(t_end, hooks);  // no stop hook, no final time set: the loop always reaches t_end
  return out;
}

double Simulator::time() const { return impl_->loop.integrator().getTime(); }
const SimTK::State& Simulator::state() const { return impl_->loop.integrator().getState(); }
const SimulatorOptions& Simulator::options() const { return impl_->loop.options(); }
IntegratorStats Simulator::stats() const { return impl_->loop.stats(); }

}  // namespace moto::sim
