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
  const MobilizedBody& w_body = wheel(k);
  const WheelParams& w = wheel_params_[k];
  const Vec3 z(0, 0, 1);  // ground up

  ContactSample c;
  // Contact point `exact` (docs/model.md sec. 8.1): lowest point of the wheel, centre C (wheel body
  // origin), axle k_w (body y), in the contact frame t, n, z. Thin disc: P = C - R d, lever R. Toroidal
  // tyre of crown radius r_c: P = C - (R - r_c) d - r_c z on the crown, lever R_P = (R - r_c) + r_c
  // cos(gamma) (|d_raw| = cos(gamma)), the slip's rolling radius at the wheel's material point at P.
  detail::contact_frame(s, w_body, c);
  const Vec3& C = w_body.getBodyOriginLocation(s);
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
  detail::contact_slips(s, w_body, carrier(k), c.R_P, cfg_.v_min, c);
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
    const MobilizedBody& w_body = wheel(k);
    w_body.applyForceToBodyPoint(s, w_body.findStationAtGroundPoint(s, c[k].p_OP_O), c[k].F_O, body_forces);
    w_body.applyBodyTorque(s, c[k].M_roll * c[k].k_w_O, body_forces);  // reaction on the ground
  }
}

}  // namespace moto::sim
