// Tyre contact, slips, steady-state law and relaxation of the matched plant on Simbody body states
// (docs/model.md sec. 8).
#include "tyre_force_element.hpp"

#include <cmath>
#include <stdexcept>

#include "moto/estimator/tyre.hpp"

namespace moto::sim {

using detail::kFrontTyre;
using detail::kRearTyre;
using SimTK::MobilizedBody;
using SimTK::State;
using SimTK::Vec3;
using SimTK::Vec4;

TyreForceElement::TyreForceElement(const SimTK::GeneralForceSubsystem& forces,
                                   const SimTK::SimbodyMatterSubsystem& matter, const PlantBodies& bodies,
                                   const VehicleParams& p, const ModelConfig& cfg,
                                   std::shared_ptr<const PlantStaticLoads> loads)
    : RelaxedTyreElement(forces, matter, bodies.front_wheel, bodies.rear_wheel, bodies.front_assembly,
                         bodies.rear_body),
      wheel_params_{p.front_wheel, p.rear_wheel}, cfg_(cfg), loads_(std::move(loads)) {
  if (!loads_) throw std::invalid_argument("TyreForceElement: null static-load record");
}

ContactSample TyreForceElement::evaluate_one(const State& s, int k, const Vec4& F) const {
  const WheelParams& w = wheel_params_[k];
  const Vec3 z(0, 0, 1);  // ground up

  ContactSample c;
  // Contact point `exact` (docs/model.md sec. 8.1): lowest point of the wheel, centre C (wheel body
  // origin), axle k_w (body y), in the contact frame t, n, z. Thin disc: P = C - R d, lever R. Toroidal
  // tyre of crown radius r_c: P = C - (R - r_c) d - r_c z on the crown, lever R_P = (R - r_c) + r_c
  // cos(gamma) (|d_raw| = cos(gamma)), the slip's rolling radius at the wheel's material point at P.
  // Each body's pose and velocity looked up once: every look-up is a checked cast with -UNDEBUG (docs/simbody.md sec. 6).
  const SimTK::Transform& X_OW = wheel(k).getBodyTransform(s);
  detail::contact_frame(X_OW.R(), c);
  const Vec3& C = X_OW.p();
  const double kz = SimTK::dot(z, c.k_w_O);
  const Vec3 d_raw = z - kz * c.k_w_O;
  const double cos_gamma = d_raw.norm();
  const Vec3 d = d_raw / cos_gamma;
  const double r_c = w.crown_radius;
  if (r_c == 0.0) {
    c.p_OP_O = C - w.radius * d;
    c.R_P = w.radius;
  } else {
    c.p_OP_O = C - (w.radius - r_c) * d - r_c * z;
    c.R_P = (w.radius - r_c) + r_c * cos_gamma;
  }
  const MobilizedBody& carrier_body = carrier(k);
  detail::contact_slips(carrier_body.getBodyTransform(s), carrier_body.getBodyVelocity(s), wheel_speed(s, k), c.R_P,
                        cfg_.v_min, c);
  c.gamma = -std::asin(kz);
  // eq. (10) static load, then the shared steady-state law (tyre.hpp).
  c.Fz = k == kFrontTyre ? loads_->F_fz : loads_->F_rz;
  const TyreForce<double> ss =
      steady_state_force<double>(w, cfg_.tyre_law, cfg_.combined_slip, c.Fz, c.kappa, c.beta, c.gamma);
  c.Fx_ss = ss.Fx;
  c.Fy_ss = ss.Fy;
  detail::relax(w, F, k, c);
  c.F_O = c.Fx * c.t_O + c.Fy * c.n_O + c.Fz * z;
  // Rolling resistance: a moment about the axle, lever R (not R_P; docs/model.md sec. 8.6), the model's law.
  c.M_roll = -w.rolling_resistance * c.Fz * w.radius * std::tanh(c.Omega * w.radius / w.rolling_sign_speed);
  return c;
}

std::array<ContactSample, 2> TyreForceElement::evaluate(const State& s) const {
  const Vec4 F = getRelaxedForces(s);
  return {evaluate_one(s, kFrontTyre, F), evaluate_one(s, kRearTyre, F)};
}

Vec4 TyreForceElement::relaxedForceRatesOf(const State& s) const {
  const std::array<ContactSample, 2> c = evaluate(s);
  return detail::rates_of(c[kFrontTyre], c[kRearTyre]);
}

void TyreForceElement::applyContactForces(const State& s, SimTK::Vector_<SimTK::SpatialVec>& body_forces) const {
  const std::array<ContactSample, 2> c = evaluate(s);
  for (int k = 0; k < 2; ++k) {
    // MobilizedBody::applyForceToBodyPoint at findStationAtGroundPoint, and applyBodyTorque, on one pose look-up.
    const SimTK::Transform& X_OW = wheel(k).getBodyTransform(s);
    detail::add_force_at_station(wheel_index(k), X_OW.R(), ~X_OW * c[k].p_OP_O, c[k].F_O, body_forces);
    detail::add_body_torque(wheel_index(k), c[k].M_roll * c[k].k_w_O, body_forces);  // reaction on the ground
  }
}

}  // namespace moto::sim
