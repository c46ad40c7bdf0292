// Uniform gravity g along -z on every body of a plant (private to reference_sim; docs/model.md
// sec. 1), as a custom force element in place of SimTK::Force::Gravity. The same arithmetic as
// Simbody 3.7's Force::Gravity (force m g at the mass centre, torque p_BoCb_G x m g, potential
// energy -m g.p_GCb, so the trajectories are the same to the last bit), without its per-realization
// overhead: Force::Gravity fills a force cache of every body through checked (dynamic_cast)
// accessors and adds it as a whole vector, ~3 % of a realistic-plant realization
// (docs/simbody.md, "Cost of a realization").
#pragma once

#include <vector>

#include <Simbody.h>

#include "body_table.hpp"

namespace moto::sim::detail {

class GravityElement : public SimTK::Force::Custom::Implementation {
 public:
  /// g [m/s^2] > 0 along -z. `matter` must have all its bodies (BodyTable) and outlive the element.
  GravityElement(const SimTK::SimbodyMatterSubsystem& matter, double g);

  /// Reads every body's mass and mass centre (Instance stage, as Force::Gravity does).
  void realizeInstance(const SimTK::State& s) const override;
  void calcForce(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>& body_forces,
                 SimTK::Vector_<SimTK::Vec3>& particle_forces, SimTK::Vector& mobility_forces) const override;
  SimTK::Real calcPotentialEnergy(const SimTK::State& s) const override;  ///< [J], zero at z = 0

 private:
  BodyTable bodies_;
  SimTK::Vec3 gravity_;  ///< [m/s^2] g (0, 0, -1), formed as Force::Gravity forms it (g times the direction)
  mutable std::vector<SimTK::Real> mass_;       ///< [kg] by MobilizedBodyIndex
  mutable std::vector<SimTK::Vec3> p_BoCb_B_;  ///< [m] mass centre in the body frame
};

}  // namespace moto::sim::detail
