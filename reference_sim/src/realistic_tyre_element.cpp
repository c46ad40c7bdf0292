// Toroidal compliant tyre (issue 6): see realistic_tyre_element.hpp for the geometry.
#include "moto/reference_sim/realistic_tyre_element.hpp"

#include "simtk_support.hpp"

#include <algorithm>
#include <cmath>

#include "moto/estimator/tyre.hpp"

namespace moto::sim {

using SimTK::MobilizedBody;
using SimTK::State;
using SimTK::Vec3;
using SimTK::Vec4;

namespace {
constexpr int kFront = 0, kRear = 1;
}

RealisticTyreElement::RealisticTyreElement(const SimTK::GeneralForceSubsystem& forces,
                                           const SimTK::SimbodyMatterSubsystem& matter,
                                           const RealisticBodies& bodies, const RealisticParams& p,
                                           const RealisticConfig& cfg, double F_fz_static, double F_rz_static)
    : forces_(&forces), matter_(&matter), bodies_(bodies), wheel_{p.vehicle.front_wheel, p.vehicle.rear_wheel},
      carcass_{p.front_tyre, p.rear_tyre}, roll_sign_speed_(p.rolling_sign_speed), F_static_{F_fz_static, F_rz_static},
      cfg_(cfg) {}

void RealisticTyreElement::realizeTopology(State& s) const { z0_ = forces_->allocateZ(s, SimTK::Vector(4, 0.0)); }

Vec4 RealisticTyreElement::getRelaxedForces(const State& s) const { return detail::get_z4(*forces_, s, z0_); }

void RealisticTyreElement::setRelaxedForces(State& s, const Vec4& F) const { detail::set_z4(*forces_, s, z0_, F); }

Vec4 RealisticTyreElement::getRelaxedForceRates(const State& s) const { return detail::get_zdot4(*forces_, s, z0_); }

RealisticContact RealisticTyreElement::evaluate_one(const State& s, int k, const Vec4& F) const {
  const MobilizedBody& wheel = matter_->getMobilizedBody(k == kFront ? bodies_.front_wheel : bodies_.rear_wheel);
  const MobilizedBody& carrier = matter_->getMobilizedBody(k == kFront ? bodies_.lower_fork : bodies_.swing_arm);
  const WheelParams& w = wheel_[k];
  const TyreCarcassParams& tc = carcass_[k];
  const Vec3 z(0, 0, 1);
  RealisticContact c;

  const Vec3& C = wheel.getBodyOriginLocation(s);
  const Vec3& Cdot = wheel.getBodyOriginVelocity(s);
  const Vec3& omega = wheel.getBodyAngularVelocity(s);
  c.k_w = Vec3(wheel.getBodyRotation(s).y());
  const double kz = c.k_w[2];
  const double dz = std::sqrt(std::max(1.0 - kz * kz, 1e-12));  // = |z - kz k_w| = cos(camber)
  const Vec3 d = (z - kz * c.k_w) / dz;
  const double R_c = w.radius - tc.crown_radius;  // carcass centre-circle radius
  const Vec3 Q = C - R_c * d;
  c.P = Q - tc.crown_radius * z;
  c.penetration = -c.P[2];
  // d/dt P_z = C_z' - R_c d/dt(dz), dz = sqrt(1 - kz^2), kz' = z.(omega x k_w).
  const double kz_dot = SimTK::cross(omega, c.k_w)[2];
  c.penetration_rate = -(Cdot[2] + R_c * kz * kz_dot / dz);
  if (c.penetration > 0.0) {
    const double damping = cfg_.damping ? tc.radial_damping : 0.0;
    c.Fz = std::max(0.0, tc.radial_stiffness * c.penetration + damping * c.penetration_rate);
    c.spring_energy = 0.5 * tc.radial_stiffness * c.penetration * c.penetration;
  }
  // spec 5.2 contact frame, spec 5.3 slips at P.
  const Vec3 t_raw = SimTK::cross(c.k_w, z);
  c.t = t_raw / t_raw.norm();
  c.n = SimTK::cross(z, c.t);
  c.V_c = carrier.findStationVelocityInGround(s, carrier.findStationAtGroundPoint(s, c.P));
  c.V_cx = SimTK::dot(c.V_c, c.t);
  c.V_cy = SimTK::dot(c.V_c, c.n);
  c.Omega = wheel.getOneU(s, 0);
  c.V_ref = std::max(std::abs(c.V_cx), cfg_.model.v_min);
  c.kappa = (c.Omega * w.radius - c.V_cx) / c.V_ref;
  c.beta = -c.V_cy / c.V_ref;
  c.gamma = -std::asin(std::clamp(kz, -1.0, 1.0));
  const double Fz_in = cfg_.static_law_loads ? F_static_[k] : c.Fz;
  if (cfg_.slip_forces && Fz_in > 0.0) {
    // Dynamic load into the law; below law_min_load the law is scaled down linearly to zero.
    const double Fz_law = std::max(Fz_in, cfg_.law_min_load);
    const TyreForce<double> ss =
        steady_state_force<double>(w, cfg_.model.tyre_law, cfg_.model.combined_slip, Fz_law, c.kappa, c.beta, c.gamma);
    const double scale = Fz_in / Fz_law;
    c.Fx_ss = ss.Fx * scale;
    c.Fy_ss = ss.Fy * scale;
  }
  c.Fx = F[k];
  c.Fy = F[2 + k];
  c.Fx_dot = c.V_ref / w.sigma_x * (c.Fx_ss - c.Fx);
  c.Fy_dot = c.V_ref / w.sigma_y * (c.Fy_ss - c.Fy);
  if (cfg_.slip_forces && cfg_.rolling_resistance)
    c.F_roll = -tc.rolling_resistance * c.Fz * std::tanh(c.V_cx / roll_sign_speed_);
  const double Fx_applied = cfg_.slip_forces ? c.Fx + c.F_roll : 0.0;
  const double Fy_applied = cfg_.slip_forces ? c.Fy : 0.0;
  c.force = Fx_applied * c.t + Fy_applied * c.n + c.Fz * z;
  return c;
}

std::array<RealisticContact, 2> RealisticTyreElement::evaluate(const State& s) const {
  const Vec4 F = getRelaxedForces(s);
  return {evaluate_one(s, kFront, F), evaluate_one(s, kRear, F)};
}

void RealisticTyreElement::calcForce(const State& s, SimTK::Vector_<SimTK::SpatialVec>& body_forces,
                                     SimTK::Vector_<Vec3>&, SimTK::Vector&) const {
  const std::array<RealisticContact, 2> c = evaluate(s);
  for (int k = 0; k < 2; ++k) {
    const MobilizedBody& wheel = matter_->getMobilizedBody(k == kFront ? bodies_.front_wheel : bodies_.rear_wheel);
    // At the wheel's material point on the road surface below P (the centre of the contact patch):
    // the normal force is along z, so moving its point along z changes nothing; the slip forces act
    // at road level, as in a real tyre, not at the penetrated crown point P.
    const Vec3 P_road(c[k].P[0], c[k].P[1], 0.0);
    wheel.applyForceToBodyPoint(s, wheel.findStationAtGroundPoint(s, P_road), c[k].force, body_forces);
  }
}

void RealisticTyreElement::realizeDynamics(const State& s) const {
  const std::array<RealisticContact, 2> c = evaluate(s);
  SimTK::Vector& zd = forces_->updZDot(s);
  zd[z0_ + 0] = c[kFront].Fx_dot;
  zd[z0_ + 1] = c[kRear].Fx_dot;
  zd[z0_ + 2] = c[kFront].Fy_dot;
  zd[z0_ + 3] = c[kRear].Fy_dot;
}

SimTK::Real RealisticTyreElement::calcPotentialEnergy(const State& s) const {
  const std::array<RealisticContact, 2> c = evaluate(s);
  return c[0].spring_energy + c[1].spring_energy;
}

}  // namespace moto::sim
