// Inputs, damper, drive, brakes, drag and lift of the realistic plant; laws in
// moto/reference_sim/realistic_actuator_element.hpp.
#include "realistic_actuator_element.hpp"

#include <cmath>

#include "simtk_convert.hpp"

namespace moto::sim {

using SimTK::State;
using SimTK::Vec3;
using SimTK::Vec4;

RealisticActuatorElement::RealisticActuatorElement(const SimTK::GeneralForceSubsystem& forces,
                                                   const SimTK::SimbodyMatterSubsystem& matter,
                                                   const RealisticBodies& bodies, const RealisticParams& p,
                                                   const RealisticConfig& cfg)
    : InputActuatorElement(forces, matter), bodies_(bodies), p_GroCp_Gr_(detail::to_vec3(p.p_GroCp_Gr)),
      drag_coef_(cfg.aero ? 0.5 * p.vehicle.rho_air * p.vehicle.C_d * p.vehicle.A_v : 0.0),
      lift_coef_(cfg.aero ? 0.5 * p.vehicle.rho_air * p.C_L * p.vehicle.A_v : 0.0),
      K_delta_(cfg.damping ? p.vehicle.K_delta : 0.0), sign_speed_(cfg.model.brake_sign_speed) {}

RealisticActuatorSample RealisticActuatorElement::evaluate(const State& s) const {
  return evaluate_on(s, body(bodies_.rear_body).getBodyRotation(s));
}

RealisticActuatorSample RealisticActuatorElement::evaluate_on(const State& s, const SimTK::Rotation& R_OGr) const {
  const Vec4& u = getInputs(s);  // [tau, tau_D, tau_Bf, tau_Br]
  RealisticActuatorSample a;
  const double Omega_f = speed(s, bodies_.front_wheel), Omega_r = speed(s, bodies_.rear_wheel);  // relative to carrier
  a.steer_torque = detail::steer_torque(u[0], K_delta_, speed(s, bodies_.front_assembly));
  a.drive_torque = u[1];
  a.rear_brake_torque = detail::brake_torque(u[3], Omega_r, sign_speed_);
  a.front_brake_torque = detail::brake_torque(u[2], Omega_f, sign_speed_);
  // Heading axis x_h = unit horizontal projection of the rear-body x axis; V moves with Gro.
  const Vec3 x_Gr(R_OGr.x());
  const Vec3 x_h = Vec3(x_Gr[0], x_Gr[1], 0).normalize();
  a.v_x = SimTK::dot(body(bodies_.rear_body).getBodyOriginVelocity(s), x_h);  // v_OGro_O . x_h
  a.F_drag_O = -drag_coef_ * a.v_x * std::abs(a.v_x) * x_h;
  a.F_lift_O = Vec3(0, 0, lift_coef_ * a.v_x * a.v_x);
  return a;
}

void RealisticActuatorElement::applyForces(const State& s, SimTK::Vector_<SimTK::SpatialVec>& body_forces,
                                           SimTK::Vector& mobility_forces) const {
  const SimTK::Rotation& R_OGr = body(bodies_.rear_body).getBodyRotation(s);
  const RealisticActuatorSample a = evaluate_on(s, R_OGr);
  add_mobility_force(bodies_.front_assembly, a.steer_torque, mobility_forces);
  add_mobility_force(bodies_.front_wheel, a.front_brake_torque, mobility_forces);
  add_mobility_force(bodies_.rear_wheel, a.rear_brake_torque, mobility_forces);
  // MobilizedBody::applyBodyTorque and applyForceToBodyPoint without their look-ups (docs/simbody.md sec. 6).
  const Vec3 k_r(body(bodies_.rear_wheel).getBodyRotation(s).y());
  detail::add_body_torque(bodies_.rear_wheel, a.drive_torque * k_r, body_forces);
  detail::add_body_torque(bodies_.rear_body, -a.drive_torque * k_r, body_forces);
  detail::add_force_at_station(bodies_.rear_body, R_OGr, p_GroCp_Gr_,
                               a.F_drag_O + a.F_lift_O, body_forces);
}

}  // namespace moto::sim
