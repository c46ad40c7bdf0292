// Toroidal compliant tyre of the realistic plant: geometry in
// moto/reference_sim/realistic_tyre_element.hpp, slips and relaxation of docs/model.md sec. 8.
#include "realistic_tyre_element.hpp"

#include <algorithm>
#include <cmath>

#include "moto/estimator/tyre.hpp"

namespace moto::sim {

using detail::kFrontTyre;
using detail::kRearTyre;
using SimTK::MobilizedBody;
using SimTK::State;
using SimTK::Vec3;
using SimTK::Vec4;

RealisticTyreElement::RealisticTyreElement(const SimTK::GeneralForceSubsystem& forces,
                                           const SimTK::SimbodyMatterSubsystem& matter,
                                           const RealisticBodies& bodies, const RealisticParams& p,
                                           const RealisticConfig& cfg, double F_fz_static, double F_rz_static)
    : RelaxedTyreElement(forces, matter, bodies.front_wheel, bodies.rear_wheel, bodies.lower_fork, bodies.swing_arm),
      wheel_params_{p.vehicle.front_wheel, p.vehicle.rear_wheel}, carcass_{p.front_tyre, p.rear_tyre},
      roll_sign_speed_(p.rolling_sign_speed), F_static_{F_fz_static, F_rz_static}, cfg_(cfg) {}

void RealisticTyreElement::carcass_contact(const Vec3& C, const SimTK::SpatialVec& V_OW, int k,
                                           RealisticContact& c) const {
  const TyreCarcassParams& tc = carcass_[k];
  const Vec3 z(0, 0, 1);
  const Vec3& C_dot = V_OW[1];   // [m/s] wheel centre, ground
  const Vec3& w_OW_O = V_OW[0];  // [rad/s] wheel, ground axes
  const double kz = c.k_w_O[2];
  const double dz = std::sqrt(std::max(1.0 - kz * kz, 1e-12));  // = |z - kz k_w| = cos(camber)
  const Vec3 d = (z - kz * c.k_w_O) / dz;
  const double R_c = wheel_params_[k].radius - tc.crown_radius;  // carcass centre-circle radius
  const Vec3 Q = C - R_c * d;
  c.p_OP_O = Q - tc.crown_radius * z;
  // Lever of P about the axle: k_w x d = t and k_w x z = dz t, so k_w x (P - C) = -(R_c + r_c dz) t.
  c.rolling_radius = R_c + tc.crown_radius * dz;
  c.penetration = -c.p_OP_O[2];
  // d/dt P_z = C_z' - R_c d/dt(dz), dz = sqrt(1 - kz^2), kz' = z.(omega x k_w).
  const double kz_dot = SimTK::cross(w_OW_O, c.k_w_O)[2];
  c.penetration_rate = -(C_dot[2] + R_c * kz * kz_dot / dz);
  if (c.penetration > 0.0) {
    const double damping = cfg_.damping ? tc.radial_damping : 0.0;
    c.Fz = std::max(0.0, tc.radial_stiffness * c.penetration + damping * c.penetration_rate);
    c.spring_energy = 0.5 * tc.radial_stiffness * c.penetration * c.penetration;
  }
}

void RealisticTyreElement::slip_forces(int k, RealisticContact& c) const {
  const double Fz_in = cfg_.static_law_loads ? F_static_[k] : c.Fz;
  if (!(cfg_.slip_forces && Fz_in > 0.0)) return;
  // Dynamic load into the law; below law_min_load the law is scaled down linearly to zero.
  const double Fz_law = std::max(Fz_in, cfg_.law_min_load);
  // Road friction under P: the law's peak factors scaled by lambda_mu (road_friction.hpp).
  c.road_factor = cfg_.road.factor_at(c.p_OP_O[0], c.p_OP_O[1]);
  const WheelParams w = c.road_factor == 1.0 ? wheel_params_[k] : with_road_friction(wheel_params_[k], c.road_factor);
  const TyreForce<double> ss = steady_state_force<double>(w, cfg_.model.tyre_law, cfg_.model.combined_slip, Fz_law,
                                                          c.kappa, c.beta, c.gamma);
  const double scale = Fz_in / Fz_law;
  c.Fx_ss = ss.Fx * scale;
  c.Fy_ss = ss.Fy * scale;
}

void RealisticTyreElement::realizeTopology(State& s) const {
  RelaxedTyreElement::realizeTopology(s);
  kinematics_.allocate(*forces_, s);
}

RealisticContact RealisticTyreElement::contact_kinematics(const State& s, const SimTK::Transform& X_OW, int k) const {
  // Each body's pose and velocity looked up once: every look-up is a checked cast with -UNDEBUG (docs/simbody.md sec. 6).
  // The wheel centre C = X_OW.p(), ground.
  const SimTK::SpatialVec& V_OW = wheel(k).getBodyVelocity(s);
  const MobilizedBody& carrier_body = carrier(k);
  RealisticContact c;
  detail::contact_frame(X_OW.R(), c);
  carcass_contact(X_OW.p(), V_OW, k, c);
  // At P on the crown with its own lever: the slip velocity of the material point the force acts at.
  detail::contact_slips(carrier_body.getBodyTransform(s), carrier_body.getBodyVelocity(s), wheel_speed(s, k),
                        c.rolling_radius, cfg_.model.v_min, c);
  c.gamma = -std::asin(std::clamp(c.k_w_O[2], -1.0, 1.0));
  slip_forces(k, c);
  return c;
}

void RealisticTyreElement::apply_relaxed(const Vec4& F, int k, RealisticContact& c) const {
  const Vec3 z(0, 0, 1);
  detail::relax(wheel_params_[k], F, k, c);
  // docs/model.md sec. 8.6: a moment about the axle on P's lever, reaction on the ground.
  if (cfg_.slip_forces && cfg_.rolling_resistance)
    c.M_roll = -carcass_[k].rolling_resistance * c.Fz * c.rolling_radius *
               std::tanh(c.Omega * c.rolling_radius / roll_sign_speed_);
  const double Fx_applied = cfg_.slip_forces ? c.Fx : 0.0;
  const double Fy_applied = cfg_.slip_forces ? c.Fy : 0.0;
  c.F_O = Fx_applied * c.t_O + Fy_applied * c.n_O + c.Fz * z;
}

const RealisticTyreElement::Kinematics& RealisticTyreElement::kinematics(const State& s) const {
  return kinematics_.get(s, [&](Kinematics& kin) {
    for (int k = 0; k < 2; ++k) {
      kin.X_OW[k] = wheel(k).getBodyTransform(s);
      kin.contact[k] = contact_kinematics(s, kin.X_OW[k], k);
    }
  });
}

std::array<RealisticContact, 2> RealisticTyreElement::relaxed(const State& s, const Kinematics& kin) const {
  std::array<RealisticContact, 2> c = kin.contact;
  const Vec4 F = getRelaxedForces(s);  // Z states: Stage::Dynamics, so not in the cache
  for (int k = 0; k < 2; ++k) apply_relaxed(F, k, c[k]);
  return c;
}

std::array<RealisticContact, 2> RealisticTyreElement::evaluate(const State& s) const { return relaxed(s, kinematics(s)); }

Vec4 RealisticTyreElement::relaxedForceRatesOf(const State& s) const {
  const std::array<RealisticContact, 2> c = evaluate(s);
  return detail::rates_of(c[kFrontTyre], c[kRearTyre]);
}

void RealisticTyreElement::applyContactForces(const State& s, SimTK::Vector_<SimTK::SpatialVec>& body_forces) const {
  const Kinematics& kin = kinematics(s);
  const std::array<RealisticContact, 2> c = relaxed(s, kin);
  for (int k = 0; k < 2; ++k) {
    // At the wheel's material point P on the crown, the point whose velocity the slips are
    // (docs/realistic_plant.md, "Tyre contact point"): the contact force does the slip's work and no more.
    // MobilizedBody::applyForceToBodyPoint at findStationAtGroundPoint, and applyBodyTorque, on the pose the
    // kinematics looked up (the same q, so the same bits).
    const SimTK::Transform& X_OW = kin.X_OW[k];
    detail::add_force_at_station(wheel_index(k), X_OW.R(), ~X_OW * c[k].p_OP_O, c[k].F_O, body_forces);
    detail::add_body_torque(wheel_index(k), c[k].M_roll * c[k].k_w_O, body_forces);  // rolling resistance, reaction on the ground
  }
}

SimTK::Real RealisticTyreElement::calcPotentialEnergy(const State& s) const {
  const std::array<RealisticContact, 2> c = evaluate(s);
  return c[0].spring_energy + c[1].spring_energy;
}

}  // namespace moto::sim
