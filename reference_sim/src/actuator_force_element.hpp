// Rider inputs, steering damper, drive, brakes and aerodynamic drag of the matched plant (docs/model.md sec. 6,
// profile `corrected`), private to reference_sim. The inputs u = [tau, tau_D, tau_Bf, tau_Br]
// [N m] are the discrete variable of InputActuatorElement (input_actuator.hpp).
#pragma once

#include "input_actuator.hpp"
#include "moto/estimator/model_config.hpp"
#include "moto/estimator/vehicle_params.hpp"
#include "moto/simbody/actuator_force_element.hpp"  // ActuatorSample
#include "moto/simbody/tyre_force_element.hpp"      // PlantBodies

namespace moto::sim {

/// Torques between the bodies a Pin joins (steer, drive, brakes) and the drag at G_r.
class ActuatorForceElement : public detail::InputActuatorElement {
 public:
  ActuatorForceElement(const SimTK::GeneralForceSubsystem& forces, const SimTK::SimbodyMatterSubsystem& matter,
                       const PlantBodies& bodies, const VehicleParams& p, const ModelConfig& cfg);

  /// Actuator forces at state s (realized to Velocity at least).
  ActuatorSample evaluate(const SimTK::State& s) const;

 private:
  /// Pin torques (steer, rear drive and brake, front brake) and the drag at G_r.
  void applyForces(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>& body_forces,
                   SimTK::Vector& mobility_forces) const override;

  PlantBodies bodies_;
  double h_;           ///< [m] G_r height in the rear-body frame
  double drag_coef_;   ///< [kg/m] 0.5 rho C_d A_v
  double K_delta_;     ///< [N m s/rad]
  double sign_speed_;  ///< [rad/s] ModelConfig::brake_sign_speed
};

}  // namespace moto::sim
