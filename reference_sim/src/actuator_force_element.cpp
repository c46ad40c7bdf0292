// docs/model.md sec. 6 `corrected`: torques as equal-and-opposite mobility forces, drag at G_r along x_V.
#include "actuator_force_element.hpp"

#include <cmath>

namespace moto::sim {

using SimTK::MobilizedBody;
using SimTK::State;
using SimTK::Vec3;
using SimTK::Vec4;

ActuatorForceElement::ActuatorForceElement(const SimTK::GeneralForceSubsystem& forces,
                                           const SimTK::SimbodyMatterSubsystem& matter,
                                           const PlantBodies& bodies, const VehicleParams& p,
                                           const ModelConfig& cfg)
    : InputActuatorElement(forces, matter), bodies_(bodies), h_(p.h), drag_coef_(0.5 * p.rho_air * p.C_d * p.A_v),
      K_delta_(p.K_delta), sign_speed_(cfg.brake_sign_speed) {}

ActuatorSample ActuatorForceElement::evaluate(const State& s) const {
  const Vec4& u = getInputs(s);  // [tau, tau_D, tau_Bf, tau_Br]
  ActuatorSample a;
  const double Omega_f = speed(s, bodies_.front_wheel), Omega_r = speed(s, bodies_.rear_wheel);  // relative to carrier
  a.steer_torque = detail::steer_torque(u[0], K_delta_, speed(s, bodies_.front_assembly));
  a.rear_torque = u[1] + detail::brake_torque(u[3], Omega_r, sign_speed_);  // drive and brake between R_r and G_r
  a.front_torque = detail::brake_torque(u[2], Omega_f, sign_speed_);
  const MobilizedBody& V = body(bodies_.carriage);
  const Vec3 x_V(V.getBodyRotation(s).x());
  a.v_x = SimTK::dot(V.getBodyOriginVelocity(s), x_V);
  a.F_drag_O = -drag_coef_ * a.v_x * std::abs(a.v_x) * x_V;
  return a;
}

void ActuatorForceElement::applyForces(const State& s, SimTK::Vector_<SimTK::SpatialVec>& body_forces,
                                       SimTK::Vector& mobility_forces) const {
  const ActuatorSample a = evaluate(s);
  // A Pin mobility force is a torque about the joint axis on the child and its reaction on the parent.
  add_mobility_force(bodies_.front_assembly, a.steer_torque, mobility_forces);
  add_mobility_force(bodies_.rear_wheel, a.rear_torque, mobility_forces);
  add_mobility_force(bodies_.front_wheel, a.front_torque, mobility_forces);
  // Drag at G_r = [0, 0, h] in the rear-body frame (docs/model.md sec. 6).
  body(bodies_.rear_body).applyForceToBodyPoint(s, Vec3(0, 0, h_), a.F_drag_O, body_forces);
}

}  // namespace moto::sim
