// Suspension springs, dampers, preload and stops; laws in the header.
#include "realistic_suspension_element.hpp"

namespace moto::sim {

namespace {
/// Spring + stops force [N] and energy [J] at travel x of a stroke [0, travel].
void spring(double x, double preload, double k, double travel, double k_stop, double& F, double& E) {
  F = preload + k * x;
  E = preload * x + 0.5 * k * x * x;
  if (x < 0.0) {
    F += k_stop * x;
    E += 0.5 * k_stop * x * x;
  } else if (x > travel) {
    F += k_stop * (x - travel);
    E += 0.5 * k_stop * (x - travel) * (x - travel);
  }
}
}  // namespace

RealisticSuspensionElement::RealisticSuspensionElement(const SimTK::SimbodyMatterSubsystem& matter,
                                                       const RealisticBodies& bodies, const RealisticParams& p,
                                                       const RealisticConfig& cfg, const SuspensionGeometry& geo)
    : body_table_(matter), bodies_(bodies), fork_(p.fork), arm_(p.swing_arm), geo_(geo), active_(cfg.suspension),
      damping_(cfg.damping) {}

SuspensionSample RealisticSuspensionElement::evaluate(const SimTK::State& s) const {
  SuspensionSample r;
  if (!active_) {
    r.fork_travel = geo_.fork_sag;
    r.arm_travel = geo_.arm_sag;
    r.fork_force = geo_.fork_static_force;
    r.arm_force = geo_.arm_static_force;
    return r;
  }
  r.fork_travel = body_table_.q(s, bodies_.lower_fork) + geo_.fork_sag;
  r.fork_rate = body_table_.u(s, bodies_.lower_fork);
  r.arm_travel = arm_.length * body_table_.q(s, bodies_.swing_arm) + geo_.arm_sag;
  r.arm_rate = arm_.length * body_table_.u(s, bodies_.swing_arm);
  double Ef = 0, Ea = 0;
  spring(r.fork_travel, fork_.preload, fork_.stiffness, fork_.travel, fork_.stop_stiffness, r.fork_force, Ef);
  spring(r.arm_travel, arm_.preload, arm_.stiffness, arm_.travel, arm_.stop_stiffness, r.arm_force, Ea);
  if (damping_) {
    r.fork_force += fork_.damping * r.fork_rate;
    r.arm_force += arm_.damping * r.arm_rate;
  }
  r.spring_energy = Ef + Ea;
  return r;
}

void RealisticSuspensionElement::calcForce(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>&,
                                           SimTK::Vector_<SimTK::Vec3>&, SimTK::Vector& mobility_forces) const {
  if (!active_) return;
  const SuspensionSample r = evaluate(s);
  body_table_.add_mobility_force(bodies_.lower_fork, -r.fork_force, mobility_forces);
  body_table_.add_mobility_force(bodies_.swing_arm, -r.arm_force * arm_.length, mobility_forces);
}

SimTK::Real RealisticSuspensionElement::calcPotentialEnergy(const SimTK::State& s) const {
  return active_ ? evaluate(s).spring_energy : 0.0;
}

}  // namespace moto::sim
