// The part of the two tyre force elements that is the same (private to reference_sim): the four
// relaxed tyre forces [F_fx, F_rx, F_fy, F_ry] [N] (X order, docs/model.md sec. 1) as Z states of the force
// subsystem (docs/reference_sim.md, Support layer: extra continuous states owned by a custom force, indexed through its
// subsystem), their rates written at Dynamics stage (docs/model.md sec. 8), and the slip kinematics of docs/model.md
// sec. 8.3 at a given contact point. Each plant's element adds its contact geometry and normal load
// (matched: thin disc or torus, eq. (10) loads; realistic: toroidal compliant carcass).
#pragma once

#include <algorithm>
#include <cmath>

#include <Simbody.h>

#include "body_table.hpp"

#include "moto/estimator/vehicle_params.hpp"  // WheelParams

namespace moto::sim::detail {

/// Tyre index k of the contact pairs, front 0 and rear 1; in the Z block F_x of tyre k is z0 + k
/// and F_y is z0 + 2 + k (X order F_fx, F_rx, F_fy, F_ry).
constexpr int kFrontTyre = 0, kRearTyre = 1;

class RelaxedTyreElement : public SimTK::Force::Custom::Implementation {
 public:
  /// `forces` and `matter` must outlive the element; wheels and carriers: mobilized bodies of
  /// the front and rear wheel and of the bodies carrying their axles (slips use the carrier);
  /// every body of `matter` must exist (BodyTable).
  RelaxedTyreElement(const SimTK::GeneralForceSubsystem& forces, const SimTK::SimbodyMatterSubsystem& matter,
                     SimTK::MobilizedBodyIndex front_wheel, SimTK::MobilizedBodyIndex rear_wheel,
                     SimTK::MobilizedBodyIndex front_carrier, SimTK::MobilizedBodyIndex rear_carrier);

  void realizeTopology(SimTK::State& s) const override;         ///< allocateZ(4), zero forces
  /// The wheels' speed indices (BodyTable::index_coordinates).
  void realizeModel(SimTK::State& s) const override { body_table_.index_coordinates(s); }
  void realizeDynamics(const SimTK::State& s) const override;  ///< zdot = relaxedForceRatesOf(s)
  /// Simbody's hook: tyres apply body forces only (applyContactForces).
  void calcForce(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>& body_forces, SimTK::Vector_<SimTK::Vec3>&,
                 SimTK::Vector&) const final {
    applyContactForces(s, body_forces);
  }

  /// Relaxed forces [F_fx, F_rx, F_fy, F_ry] [N] read from / written to the Z states.
  SimTK::Vec4 getRelaxedForces(const SimTK::State& s) const;
  void setRelaxedForces(SimTK::State& s, const SimTK::Vec4& F) const;
  /// Their derivatives [N/s] (realized to Dynamics at least).
  SimTK::Vec4 getRelaxedForceRates(const SimTK::State& s) const;

 protected:
  /// Adds the two contact forces at state s (Velocity stage) to the wheels' body forces.
  virtual void applyContactForces(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>& body_forces) const = 0;
  /// [N/s] d/dt [F_fx, F_rx, F_fy, F_ry] at state s (Velocity stage), docs/model.md sec. 8.
  virtual SimTK::Vec4 relaxedForceRatesOf(const SimTK::State& s) const = 0;

  const SimTK::MobilizedBody& wheel(int k) const { return body_table_[wheel_[k]]; }
  const SimTK::MobilizedBody& carrier(int k) const { return body_table_[carrier_[k]]; }
  SimTK::MobilizedBodyIndex wheel_index(int k) const { return wheel_[k]; }
  /// [rad/s] Wheel k's Pin speed (relative to its carrier), MobilizedBody::getOneU(s, 0) without its look-up.
  double wheel_speed(const SimTK::State& s, int k) const { return body_table_.u(s, wheel_[k]); }

  const SimTK::GeneralForceSubsystem* forces_;
  const SimTK::SimbodyMatterSubsystem* matter_;

 private:
  BodyTable body_table_;
  SimTK::MobilizedBodyIndex wheel_[2], carrier_[2];  ///< front, rear
  mutable SimTK::ZIndex z0_;                         ///< first of our 4 Z slots in the force subsystem
};

/// Axle k_w [-] and contact frame (docs/model.md sec. 8) of a contact record c: sets c.k_w_O from the wheel's
/// body y axis (R_OW: the wheel body's rotation, body to ground axes), c.t_O = unit(k_w x z) forward, c.n_O = z x t
/// left. The callers look each body's pose and velocity up once per evaluation (docs/simbody.md sec. 6).
template <class Contact>
void contact_frame(const SimTK::Rotation& R_OW, Contact& c) {
  const SimTK::Vec3 z(0, 0, 1);  // ground up (docs/model.md sec. 1)
  c.k_w_O = SimTK::Vec3(R_OW.y());
  const SimTK::Vec3 t_raw = SimTK::cross(c.k_w_O, z);
  c.t_O = t_raw / t_raw.norm();
  c.n_O = SimTK::cross(z, c.t_O);
}

/// Slips of docs/model.md sec. 8 at the contact point c.p_OP_O [m] (ground) of a record whose contact frame is set:
/// P as a point fixed in the carrier gives V_c [m/s] and its components V_cx = V_c.t, V_cy = V_c.n;
/// Omega [rad/s] is the wheel Pin's speed (spin relative to the carrier, about +y); V_ref =
/// max(|V_cx|, v_min); kappa = (Omega R - V_cx)/V_ref, beta = -V_cy/V_ref. R [m] the rolling radius,
/// P's lever about the axle (k_w x (P - C) = -R t): Omega R - V_cx is then minus the forward slip velocity
/// of the wheel's material point at P, where the force must act (the disc: R; the torus: R_P).
/// X_OC, V_OC: the carrier's pose [m] and spatial velocity [rad/s, m/s] in ground (MobilizedBody::getBodyTransform,
/// getBodyVelocity); V_c is MobilizedBody::findStationVelocityInGround of findStationAtGroundPoint, the same
/// arithmetic on the pose the caller holds.
template <class Contact>
void contact_slips(const SimTK::Transform& X_OC, const SimTK::SpatialVec& V_OC, double Omega, double R, double v_min,
                   Contact& c) {
  const SimTK::Vec3 p_CP_C = ~X_OC * c.p_OP_O;  // [m] P as a station of the carrier
  const SimTK::Vec3 p_CP_O = X_OC.R() * p_CP_C;  // [m] the same, ground axes
  c.V_c_O = V_OC[1] + V_OC[0] % p_CP_O;
  c.V_cx = SimTK::dot(c.V_c_O, c.t_O);
  c.V_cy = SimTK::dot(c.V_c_O, c.n_O);
  c.Omega = Omega;
  c.V_ref = std::max(std::abs(c.V_cx), v_min);
  c.kappa = (c.Omega * R - c.V_cx) / c.V_ref;
  c.beta = -c.V_cy / c.V_ref;
}

/// Relaxation of docs/model.md sec. 8 for tyre k of a record with V_ref and the steady-state forces set:
/// F [N] the Z states (X order), Fx_dot = (V_ref/sigma_x)(Fx_ss - Fx), likewise y.
template <class Contact>
void relax(const WheelParams& w, const SimTK::Vec4& F, int k, Contact& c) {
  c.Fx = F[k];
  c.Fy = F[2 + k];
  c.Fx_dot = c.V_ref / w.sigma_x * (c.Fx_ss - c.Fx);
  c.Fy_dot = c.V_ref / w.sigma_y * (c.Fy_ss - c.Fy);
}

/// The rates of a front/rear pair of records in X order [F_fx, F_rx, F_fy, F_ry] [N/s].
template <class Contact>
SimTK::Vec4 rates_of(const Contact& front, const Contact& rear) {
  return SimTK::Vec4(front.Fx_dot, rear.Fx_dot, front.Fy_dot, rear.Fy_dot);
}

}  // namespace moto::sim::detail
