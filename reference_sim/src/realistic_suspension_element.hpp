// Suspension force element of the realistic plant, private to reference_sim; laws in
// moto/reference_sim/realistic_suspension_element.hpp.
#pragma once

#include "body_table.hpp"
#include "moto/simbody/realistic_bodies.hpp"
#include "moto/reference_sim/realistic_params.hpp"
#include "moto/simbody/realistic_suspension_element.hpp"  // SuspensionSample

namespace moto::sim {

class RealisticSuspensionElement : public SimTK::Force::Custom::Implementation {
 public:
  RealisticSuspensionElement(const SimTK::SimbodyMatterSubsystem& matter, const RealisticBodies& bodies,
                             const RealisticParams& p, const RealisticConfig& cfg, const SuspensionGeometry& geo);
  void calcForce(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>& body_forces,
                 SimTK::Vector_<SimTK::Vec3>& particle_forces, SimTK::Vector& mobility_forces) const override;
  SimTK::Real calcPotentialEnergy(const SimTK::State& s) const override;
  void realizeModel(SimTK::State& s) const override { body_table_.index_coordinates(s); }
  /// At state s (Velocity stage). Zero travel/rates when the suspension is locked.
  SuspensionSample evaluate(const SimTK::State& s) const;

 private:
  detail::BodyTable body_table_;
  RealisticBodies bodies_;
  ForkParams fork_;
  SwingArmParams arm_;
  SuspensionGeometry geo_;
  bool active_, damping_;
};

}  // namespace moto::sim
