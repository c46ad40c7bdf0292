// Gravity on every body (gravity_element.hpp). Not declared position-only
// (dependsOnlyOnPositions): GeneralForceSubsystem would then sum it apart from the other forces,
// which changes the order of the additions and the last bits of the trajectory.
#include "gravity_element.hpp"

namespace moto::sim::detail {

GravityElement::GravityElement(const SimTK::SimbodyMatterSubsystem& matter, double g)
    : bodies_(matter), gravity_(g * SimTK::UnitVec3(-SimTK::ZAxis)) {}

void GravityElement::realizeInstance(const SimTK::State& s) const {
  mass_.assign(bodies_.size(), 0.0);
  p_BoCb_B_.assign(bodies_.size(), SimTK::Vec3(0));
  for (int i = 1; i < bodies_.size(); ++i) {  // Ground is immune
    const SimTK::MassProperties& mp = bodies_[SimTK::MobilizedBodyIndex(i)].getBodyMassProperties(s);
    mass_[i] = mp.getMass();
    p_BoCb_B_[i] = mp.getMassCenter();
  }
}

void GravityElement::calcForce(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>& body_forces,
                               SimTK::Vector_<SimTK::Vec3>&, SimTK::Vector&) const {
  for (int i = 1; i < bodies_.size(); ++i) {
    const SimTK::MobilizedBodyIndex b(i);
    const SimTK::Vec3 p_BoCb_G = bodies_[b].getBodyTransform(s).R() * p_BoCb_B_[i];  // [m]
    const SimTK::Vec3 F_G = mass_[i] * gravity_;                                      // [N] at the mass centre
    body_forces[b] += SimTK::SpatialVec(p_BoCb_G % F_G, F_G);
  }
}

SimTK::Real GravityElement::calcPotentialEnergy(const SimTK::State& s) const {
  SimTK::Real pe = 0;
  for (int i = 1; i < bodies_.size(); ++i) {
    const SimTK::Transform& X_GB = bodies_[SimTK::MobilizedBodyIndex(i)].getBodyTransform(s);
    const SimTK::Vec3 p_GCb = X_GB.p() + X_GB.R() * p_BoCb_B_[i];  // [m] mass centre from the ground origin
    pe -= mass_[i] * (~gravity_ * p_GCb + 0.0);                     // zero height at z = 0
  }
  return pe;
}

}  // namespace moto::sim::detail
