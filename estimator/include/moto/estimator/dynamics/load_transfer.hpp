// Quasi-static longitudinal load transfer (docs/observer.md sec. 12): the one formula of the front
// normal load from the machine's longitudinal force balance, shared by the normal-load estimates
// of an observer (observer/normal_loads.hpp) and the tyre law's load of the Jourdain model with
// ModelConfig::load_transfer (compute_tyre_forces, docs/observer.md sec. 12.1). Templated on the
// scalar so that the model's exact Jacobians differentiate through it.
//
// The machine is one rigid body of mass m with its centre of mass at (l_m, h_m) of eq. (10),
// pitch-free (no suspension travel, no pitch angle): the sum of moments about the rear contact
// point with the d'Alembert force -m a_x at the centre of mass, gravity, the drag D at height
// h_D, a lift L at x_L ahead of V and a couple M_y of the ground on the wheels about their axles
// (the rolling-resistance moments, docs/model.md sec. 8.6; positive about the left axle y, i.e.
// nose down) gives
//
//   F_fz w = m g (l_r + l_m) - L (l_r + x_L) - (D h_D + m a_x h_m - M_y) cos(phi),
//
// w = l_f + l_r; the heights and the axles' lateral component shrink by cos(phi) when the machine
// leans (they are measured in the machine's plane). At a_x = 0, D = 0, L = 0, M_y = 0 this is
// eq. (10) bitwise (the same operations; x - 0 = x exactly).
#pragma once

#include <cmath>

#include "moto/estimator/dynamics/model.hpp"
#include "moto/estimator/scalar.hpp"

namespace moto {

/// Front normal load [N] of the balance above. s: eq. (10)'s m [kg], l_m, h_m [m]; g [m/s^2];
/// l_r, wheelbase [m]; a_x [m/s^2] longitudinal acceleration; c_phi = cos(phi) [-]; drag [N]
/// (backwards positive) acting at h_drag [m]; lift [N] (up positive) acting at x_lift [m] ahead of V;
/// couple [N m] the ground's moment on the wheels about their axles (M_y above; negative for rolling resistance).
template <class T>
T quasi_static_front_load(const StaticLoads& s, double g, double l_r, double wheelbase, const T& a_x, const T& c_phi,
                          const T& drag, double h_drag, double lift, double x_lift, const T& couple) {
  return (s.m * g * (l_r + s.l_m) - lift * (l_r + x_lift) - (drag * h_drag + s.m * a_x * s.h_m - couple) * c_phi) /
         wheelbase;
}

/// Rolling-resistance moment of one wheel about its axle [N m] (docs/model.md sec. 8.6, rolling
/// resistance): -f_r F_z R tanh(Omega R / v_s), F_z [N] its load, Omega [rad/s] its spin rate. The
/// Jourdain model's law (compute_tyre_forces) and the couple M_y above.
template <class T> T rolling_resistance_moment(const WheelParams& wheel, const T& F_z, const T& Omega) {
  using std::tanh;
  return -wheel.rolling_resistance * F_z * wheel.radius * tanh(Omega * wheel.radius / wheel.rolling_sign_speed);
}

/// M_y above of the model [N m]: both wheels' rolling-resistance moments at eq. (10)'s loads s.F_fz,
/// s.F_rz (as compute_tyre_forces' transfer), Omega_f, Omega_r [rad/s] the spin rates (thf_dot, thr_dot).
template <class T>
T static_rolling_couple(const VehicleParams& p, const StaticLoads& s, const T& Omega_f, const T& Omega_r) {
  return rolling_resistance_moment<T>(p.front_wheel, T(s.F_fz), Omega_f) +
         rolling_resistance_moment<T>(p.rear_wheel, T(s.F_rz), Omega_r);
}

/// Floor of a tyre's load in the model [N], as a fraction of its static eq. (10) load. The MF-MC law
/// needs F_z > 0: its shape factors B = K / (C D) are 0 / 0 at F_z = 0 (K and D are both
/// proportional to F_z). At 1 % of the static load the tyre carries about 8..15 N (force capacity
/// ~1 % of its static one): a lifted wheel to the force balances of interest (10^2..10^3 N), while
/// B, independent of the scale of F_z, stays that of the law's lightest load.
constexpr double kLoadFloorFraction = 0.01;

/// Normal loads of both tyres [N] (TyreIndex order) in the model with load transfer: eq. (10) plus
/// the transfer dF = F_fz^s - F_fz of the balance above (no lift in the model), the front clamped
/// to [floor_f, F_fz^s + F_rz^s - floor_r] so that neither load falls below its floor and their
/// sum stays the weight (a wheel lifts: the other carries m g). s: eq. (10); a_x [m/s^2]; c_phi [-];
/// drag [N] (backwards positive) at h_drag [m]; couple [N m] the rolling-resistance moments (M_y above).
template <class T> struct TransferredLoads {
  T F_z[2];            ///< [N] front, rear
  T dFf_dax;           ///< [kg] d F_fz / d a_x at the point (the rear's is its negative; 0 when clamped)
};
template <class T>
TransferredLoads<T> transferred_loads(const StaticLoads& s, double g, double l_r, double wheelbase, const T& a_x,
                                      const T& c_phi, const T& drag, double h_drag, const T& couple) {
  const T raw = quasi_static_front_load<T>(s, g, l_r, wheelbase, a_x, c_phi, drag, h_drag, 0.0, 0.0, couple);
  const T lo(kLoadFloorFraction * s.F_fz), hi((1.0 - kLoadFloorFraction) * s.F_rz + s.F_fz);
  TransferredLoads<T> L;
  L.F_z[0] = min_of(max_of(raw, lo), hi);
  L.F_z[1] = s.F_rz + (s.F_fz - L.F_z[0]);  // eq. (10) rear less the transfer: exactly F_rz^s at no transfer
  const bool free = value_of(raw) > value_of(lo) && value_of(raw) < value_of(hi);
  L.dFf_dax = free ? -s.m * s.h_m * c_phi / wheelbase : T(0.0);
  return L;
}

}  // namespace moto
