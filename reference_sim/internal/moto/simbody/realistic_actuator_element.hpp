// Actuator forces of the realistic plant at one state, as RealisticPlant::actuators
// reports them; profile `corrected` (docs/model.md sec. 6) with these differences (docs/realistic_plant.md):
//   * drive tau_D: torque +tau_D k_r on the rear wheel and -tau_D k_r on the rear body (the chain
//     reaction goes to the frame, not to the swing arm; k_r = rear axle unit vector);
//   * rear brake: between rear wheel and swing arm (caliper on the arm), front brake: between
//     front wheel and lower fork; magnitudes with the smooth sign tanh(Omega / w_s) of docs/model.md sec. 6;
//   * drag -0.5 rho C_d A_v v_x |v_x| x_h and lift +0.5 rho C_L A_v v_x^2 z at the centre of
//     pressure (a rear-body point), v_x = forward speed of V in heading axes x_h.
// The force element that applies them (and owns the inputs u) is private to reference_sim
// (src/realistic_actuator_element.hpp).
#pragma once

#include "Simbody.h"

namespace moto::sim {

struct RealisticActuatorSample {
  double steer_torque = 0;       ///< [N m] tau - K_delta delta_dot
  double drive_torque = 0;       ///< [N m] tau_D, rear wheel vs rear body
  double rear_brake_torque = 0;  ///< [N m] -tau_Br tanh(Omega_r/w_s), rear wheel vs swing arm
  double front_brake_torque = 0; ///< [N m] -tau_Bf tanh(Omega_f/w_s), front wheel vs lower fork
  double v_x = 0;                ///< [m/s]
  SimTK::Vec3 F_drag_O, F_lift_O;  ///< [N] drag and lift forces, in O, at the centre of pressure Cp
};

}  // namespace moto::sim
