// Z states of the relaxed tyre forces (relaxed_tyre_element.hpp).
#include "relaxed_tyre_element.hpp"

namespace moto::sim::detail {

RelaxedTyreElement::RelaxedTyreElement(const SimTK::GeneralForceSubsystem& forces,
                                       const SimTK::SimbodyMatterSubsystem& matter,
                                       SimTK::MobilizedBodyIndex front_wheel, SimTK::MobilizedBodyIndex rear_wheel,
                                       SimTK::MobilizedBodyIndex front_carrier, SimTK::MobilizedBodyIndex rear_carrier)
    : forces_(&forces), matter_(&matter), body_table_(matter), wheel_{front_wheel, rear_wheel}, carrier_{front_carrier, rear_carrier} {}

void RelaxedTyreElement::realizeTopology(SimTK::State& s) const { z0_ = forces_->allocateZ(s, SimTK::Vector(4, 0.0)); }

SimTK::Vec4 RelaxedTyreElement::getRelaxedForces(const SimTK::State& s) const {
  const SimTK::Vector& z = forces_->getZ(s);
  return SimTK::Vec4(z[z0_], z[z0_ + 1], z[z0_ + 2], z[z0_ + 3]);
}

void RelaxedTyreElement::setRelaxedForces(SimTK::State& s, const SimTK::Vec4& F) const {
  SimTK::Vector& z = forces_->updZ(s);
  for (int i = 0; i < 4; ++i) z[z0_ + i] = F[i];
}

SimTK::Vec4 RelaxedTyreElement::getRelaxedForceRates(const SimTK::State& s) const {
  const SimTK::Vector& zd = forces_->getZDot(s);
  return SimTK::Vec4(zd[z0_], zd[z0_ + 1], zd[z0_ + 2], zd[z0_ + 3]);
}

void RelaxedTyreElement::realizeDynamics(const SimTK::State& s) const {
  const SimTK::Vec4 r = relaxedForceRatesOf(s);
  SimTK::Vector& zd = forces_->updZDot(s);
  for (int i = 0; i < 4; ++i) zd[z0_ + i] = r[i];
}

}  // namespace moto::sim::detail
