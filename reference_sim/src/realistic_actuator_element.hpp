// Rider inputs, steering damper, drive, brakes, drag and lift of the realistic plant,
// private to reference_sim; laws in moto/reference_sim/realistic_actuator_element.hpp. The inputs
// are the discrete variable of InputActuatorElement (input_actuator.hpp).
#pragma once

#include "input_actuator.hpp"
#include "moto/simbody/realistic_actuator_element.hpp"  // RealisticActuatorSample
#include "moto/simbody/realistic_bodies.hpp"
#include "moto/reference_sim/realistic_params.hpp"

namespace moto::sim {

/// Drive reaction on the rear body, brakes on the wheel carriers, drag and lift at the centre of
/// pressure (the laws of the public header).
class RealisticActuatorElement : public detail::InputActuatorElement {
 public:
  RealisticActuatorElement(const SimTK::GeneralForceSubsystem& forces, const SimTK::SimbodyMatterSubsystem& matter,
                           const RealisticBodies& bodies, const RealisticParams& p, const RealisticConfig& cfg);
  RealisticActuatorSample evaluate(const SimTK::State& s) const;  ///< Velocity stage

 private:
  /// evaluate on the rear body's rotation R_OGr (getBodyRotation), which applyForces uses again: one
  /// look-up per realization instead of two (a checked cast each: docs/simbody.md sec. 6).
  RealisticActuatorSample evaluate_on(const SimTK::State& s, const SimTK::Rotation& R_OGr) const;
  /// Steer torque and brakes as Pin mobility forces, the drive as a torque pair between rear wheel
  /// and rear body, drag and lift at the centre of pressure.
  void applyForces(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>& body_forces,
                   SimTK::Vector& mobility_forces) const override;

  RealisticBodies bodies_;
  SimTK::Vec3 p_GroCp_Gr_;  ///< [m] centre of pressure from the rear-body frame origin Gro, rear-body axes
  double drag_coef_;        ///< [kg/m] 0.5 rho C_d A_v (0 without cfg.aero)
  double lift_coef_;        ///< [kg/m] 0.5 rho C_L A_v (0 without cfg.aero)
  double K_delta_;          ///< [N m s/rad] steering damper (0 without cfg.damping)
  double sign_speed_;       ///< [rad/s] ModelConfig::brake_sign_speed
};

}  // namespace moto::sim
