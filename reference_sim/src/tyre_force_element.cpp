// Tyre contact, slips, steady-state law and relaxation on Simbody body states (spec 5).
#include "moto/reference_sim/tyre_force_element.hpp"

#include "simtk_support.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "moto/estimator/tyre.hpp"

namespace moto::sim {

using SimTK::MobilizedBody;
using SimTK::State;
using SimTK::Vec3;
using SimTK::Vec4;

namespace {
constexpr int kFrontTyre = 0, kRearTyre = 1;  // X order: F_fx, F_rx, F_fy, F_ry
}

TyreForceElement::TyreForceElement(const SimTK::GeneralForceSubsystem& forces,
                                   const SimTK::SimbodyMatterSubsystem& matter, const PlantBodies& bodies,
                                   const VehicleParams& p, const ModelConfig& cfg,
                                   std::shared_ptr<const PlantStaticLoads> loads)
    : forces_(&forces), matter_(&matter), bodies_(bodies), wheel_{p.front_wheel, p.rear_wheel}, cfg_(cfg),
      loads_(std::move(loads)) {
  if (!loads_) throw std::invalid_argument("TyreForceElement: null static-load record");
}

void TyreForceElement::realizeTopology(State& s) const {
  // spec 9: extra continuous states owned by a custom force, indexed through its subsystem.
  z0_ = forces_->allocateZ(s, SimTK::Vector(4, 0.0));
}

Vec4 TyreForceElement::getRelaxedForces(const State& s) const { return detail::get_z4(*forces_, s, z0_); }

void TyreForceElement::setRelaxedForces(State& s, const Vec4& F) const { detail::set_z4(*forces_, s, z0_, F); }

Vec4 TyreForceElement::getRelaxedForceRates(const State& s) const { return detail::get_zdot4(*forces_, s, z0_); }

ContactSample TyreForceElement::evaluate_one(const State& s, int k, const Vec4& F) const {
  const MobilizedBody& wheel =
      matter_->getMobilizedBody(k == kFrontTyre ? bodies_.front_wheel : bodies_.rear_wheel);
  const MobilizedBody& carrier =
      matter_->getMobilizedBody(k == kFrontTyre ? bodies_.front_assembly : bodies_.rear_body);
  const WheelParams& w = wheel_[k];
  const Vec3 z(0, 0, 1);  // ground up (spec 1)

  ContactSample c;
  // spec 5.1 exact: lowest point of a thin disc, centre C (wheel body origin), axle k_w (body y).
  const Vec3& C = wheel.getBodyOriginLocation(s);
  c.k_w = Vec3(wheel.getBodyRotation(s).y());
  const double kz = SimTK::dot(z, c.k_w);
  const Vec3 d_raw = z - kz * c.k_w;
  const Vec3 d = d_raw / d_raw.norm();
  c.P = C - w.radius * d;
  // spec 5.2 contact frame.
  const Vec3 t_raw = SimTK::cross(c.k_w, z);
  c.t = t_raw / t_raw.norm();
  c.n = SimTK::cross(z, c.t);
  // spec 5.3 slips: P as a point fixed in the carrier; spin relative to the carrier = the wheel
  // Pin's generalized speed (its axis is the carrier's axle, spin about +y positive).
  const Vec3 P_carrier = carrier.findStationAtGroundPoint(s, c.P);
  c.V_c = carrier.findStationVelocityInGround(s, P_carrier);
  c.V_cx = SimTK::dot(c.V_c, c.t);
  c.V_cy = SimTK::dot(c.V_c, c.n);
  c.Omega = wheel.getOneU(s, 0);
  c.V_ref = std::max(std::abs(c.V_cx), cfg_.v_min);
  c.kappa = (c.Omega * w.radius - c.V_cx) / c.V_ref;
  c.beta = -c.V_cy / c.V_ref;
  c.gamma = -std::asin(kz);
  // spec 4: static load; spec 5.4: the shared law.
  c.Fz = k == kFrontTyre ? loads_->F_fz : loads_->F_rz;
  const TyreForce<double> ss =
      steady_state_force<double>(w, cfg_.tyre_law, cfg_.combined_slip, c.Fz, c.kappa, c.beta, c.gamma);
  c.Fx_ss = ss.Fx;
  c.Fy_ss = ss.Fy;
  // spec 5.5 relaxation of the Z states.
  c.Fx = F[k];
  c.Fy = F[2 + k];
  c.Fx_dot = c.V_ref / w.sigma_x * (c.Fx_ss - c.Fx);
  c.Fy_dot = c.V_ref / w.sigma_y * (c.Fy_ss - c.Fy);
  c.force = c.Fx * c.t + c.Fy * c.n + c.Fz * z;
  return c;
}

std::array<ContactSample, 2> TyreForceElement::evaluate(const State& s) const {
  const Vec4 F = getRelaxedForces(s);
  return {evaluate_one(s, kFrontTyre, F), evaluate_one(s, kRearTyre, F)};
}

void TyreForceElement::calcForce(const State& s, SimTK::Vector_<SimTK::SpatialVec>& body_forces,
                                 SimTK::Vector_<Vec3>& /*particle_forces*/,
                                 SimTK::Vector& /*mobility_forces*/) const {
  const std::array<ContactSample, 2> c = evaluate(s);
  for (int k = 0; k < 2; ++k) {
    // Force at the wheel's material point coincident with P (spec 3 `corrected`).
    const MobilizedBody& wheel =
        matter_->getMobilizedBody(k == kFrontTyre ? bodies_.front_wheel : bodies_.rear_wheel);
    wheel.applyForceToBodyPoint(s, wheel.findStationAtGroundPoint(s, c[k].P), c[k].force, body_forces);
  }
}

void TyreForceElement::realizeDynamics(const State& s) const {
  const std::array<ContactSample, 2> c = evaluate(s);
  SimTK::Vector& zd = forces_->updZDot(s);
  zd[z0_ + 0] = c[kFrontTyre].Fx_dot;
  zd[z0_ + 1] = c[kRearTyre].Fx_dot;
  zd[z0_ + 2] = c[kFrontTyre].Fy_dot;
  zd[z0_ + 3] = c[kRearTyre].Fy_dot;
}

}  // namespace moto::sim
