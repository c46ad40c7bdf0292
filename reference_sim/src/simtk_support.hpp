// Small pieces shared by the matched and realistic plants (private to reference_sim): the eq. (10)
// static loads from Simbody's mass centre and the energy queries. Conversions are in
// simtk_convert.hpp, the stepping loop in sampled_loop.hpp, the inputs in input_actuator.hpp and
// the relaxed tyre forces in relaxed_tyre_element.hpp.
#pragma once

#include <utility>

#include <Simbody.h>

#include "moto/estimator/vehicle_params.hpp"
#include "moto/simbody/tyre_force_element.hpp"  // PlantStaticLoads

namespace moto::sim::detail {

/// The Simbody system of a plant: matter and one general force subsystem, in this order.
struct SimbodySystem {
  SimTK::MultibodySystem system;
  SimTK::SimbodyMatterSubsystem matter;
  SimTK::GeneralForceSubsystem forces;

  SimbodySystem() : system(), matter(system), forces(system) {
    forces.setNumberOfThreads(1);  // a few cheap custom forces: no thread pool
  }
  /// Realizes the topology and returns the default state realized to Model.
  SimTK::State model_state() {
    system.realizeTopology();
    SimTK::State s = system.getDefaultState();
    system.realizeModel(s);
    return s;
  }
};

/// Adds a custom force element (constructed from args) to `forces`, which owns it; returns it.
template <class Element, class... Args>
const Element* add_force(SimTK::GeneralForceSubsystem& forces, Args&&... args) {
  auto* e = new Element(std::forward<Args>(args)...);
  SimTK::Force::Custom(forces, e);
  return e;
}

/// Eq. (10) (docs/model.md sec. 7) with l_m, h_m from the machine's mass centre at state s0 (the nominal upright
/// pose, all q = 0; s0 is realized to Position here). p: Table 1 data (l_r, l_f, g).
inline PlantStaticLoads eq10_loads(const SimTK::MultibodySystem& system, const SimTK::SimbodyMatterSubsystem& matter,
                                   SimTK::State s0, const VehicleParams& p) {
  system.realize(s0, SimTK::Stage::Position);
  const SimTK::Vec3 com = matter.calcSystemMassCenterLocationInGround(s0);  // [m] ground
  PlantStaticLoads loads;
  loads.m = matter.calcSystemMass(s0);
  loads.l_m = com[0];
  loads.h_m = com[2];
  const double L = p.l_r + p.l_f;  // [m] wheelbase
  loads.F_fz = loads.m * p.g * (p.l_r + loads.l_m) / L;
  loads.F_rz = loads.m * p.g * (p.l_f - loads.l_m) / L;
  return loads;
}

/// [J] kinetic energy of the whole machine (realizes s to Velocity).
inline double kinetic_energy(const SimTK::MultibodySystem& system, const SimTK::SimbodyMatterSubsystem& matter,
                             const SimTK::State& s) {
  system.realize(s, SimTK::Stage::Velocity);
  return matter.calcKineticEnergy(s);
}

/// [J] potential energy of every force element (gravity zero at z = 0; realizes s to Dynamics).
inline double potential_energy(const SimTK::MultibodySystem& system, const SimTK::State& s) {
  system.realize(s, SimTK::Stage::Dynamics);
  return system.calcPotentialEnergy(s);
}

}  // namespace moto::sim::detail
