// Actuator forces of the matched plant at one state (docs/model.md sec. 6, profile `corrected`): rider steering
// torque with the steering damper, drive, brakes and aerodynamic drag, as Plant::actuators reports
// them. The force element that applies them (and owns the inputs u) is private to reference_sim
// (src/actuator_force_element.hpp).
#pragma once

#include "Simbody.h"

namespace moto::sim {

/// Generalized actuator forces at one state (for power balances and reports).
struct ActuatorSample {
  double steer_torque = 0;  ///< [N m] tau - K_delta delta_dot, front assembly vs rear body
  double rear_torque = 0;   ///< [N m] tau_D - tau_Br tanh(Omega_r/w_s), rear wheel vs rear body
  double front_torque = 0;  ///< [N m] -tau_Bf tanh(Omega_f/w_s), front wheel vs front assembly
  double v_x = 0;           ///< [m/s] forward speed of V
  SimTK::Vec3 F_drag_O;     ///< [N] drag force -0.5 rho C_d A_v v_x |v_x| x_V, in O, at G_r
};

}  // namespace moto::sim
