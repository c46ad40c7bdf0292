// Quasi-static suspension pitch (suspension_pitch.hpp, docs/observer.md sec. 12.2).
#include "moto/estimator/suspension_pitch.hpp"

#include <cmath>

#include "moto/estimator/dual.hpp"
#include "moto/estimator/dynamics/load_transfer.hpp"
#include "moto/estimator/dynamics/model.hpp"
#include "moto/estimator/dynamics/model_data.hpp"

namespace moto {

namespace {
/// Forward speed of V [m/s] and its rate [m/s^2] along X_dot: v_x in `body`; the projection of
/// (x_dot, y_dot) on the heading (cos psi, sin psi) in `inertial` (docs/model.md sec. 2).
template <class T> void forward_speed(const ModelConfig& cfg, const StateT<T>& X, const StateT<T>& Xd, T& v, T& v_dot) {
  using std::cos; using std::sin;
  if (cfg.formulation == Formulation::body) {
    v = X(ix::v_x);
    v_dot = Xd(ix::v_x);
    return;
  }
  const T c = cos(X(ix::psi)), s = sin(X(ix::psi));
  v = c * X(ix::v_x) + s * X(ix::v_y);
  v_dot = c * Xd(ix::v_x) + s * Xd(ix::v_y) + X(ix::psi_dot) * (c * X(ix::v_y) - s * X(ix::v_x));
}

/// M_y of load_transfer.hpp at X [N m] (static_rolling_couple: the model's couple, eq. (10) loads,
/// Omega = thf_dot, thr_dot) and its rate along X_dot [N m/s]: the same law differentiated in one
/// forward-mode direction (Omega_f', Omega_r'), so the rate cannot drift from the law.
template <class T>
void rolling_couple(const VehicleParams& p, const StaticLoads& s, const StateT<T>& X, const StateT<T>& Xd, T& M, T& M_dot) {
  using D = Dual<T, 1>;
  D Omega_f(X(ix::thf_dot)), Omega_r(X(ix::thr_dot));
  Omega_f.d[0] = Xd(ix::thf_dot);
  Omega_r.d[0] = Xd(ix::thr_dot);
  const D couple = static_rolling_couple<D>(p, s, Omega_f, Omega_r);
  M = couple.v;
  M_dot = couple.d[0];
}
}  // namespace

template <class T>
SuspensionPitch<T> suspension_pitch(const VehicleParams& p, const ModelConfig& cfg, const StateT<T>& X,
                                    const StateT<T>& X_dot) {
  return suspension_pitch<T>(p, static_loads(p), cfg, X, X_dot);  // m, h_m, F_fz^s, F_rz^s of eq. (10)
}

template <class T>
SuspensionPitch<T> suspension_pitch(const VehicleParams& p, const StaticLoads& s, const ModelConfig& cfg,
                                    const StateT<T>& X, const StateT<T>& X_dot) {
  using std::abs; using std::cos; using std::sin;
  const double w = p.l_f + p.l_r;         // [m] wheelbase, as static_loads
  const double c_d = 0.5 * p.rho_air * p.C_d * p.A_v;  // [kg/m] drag coefficient, as the model's
  T v, v_dot, M, M_dot;
  forward_speed(cfg, X, X_dot, v, v_dot);
  rolling_couple(p, s, X, X_dot, M, M_dot);
  const T F_drag = -c_d * v * abs(v), dFdrag_dv = -2.0 * c_d * abs(v);  // docs/model.md sec. 6, backwards < 0
  // The model's balance (compute_tyre_forces' transfer_loads): m a_x = F_fx + F_rx + F_drag, the drag
  // at G_r (height h), the couple M_y; its loads clamped as the model's (transferred_loads).
  const T a_x = (X(ix::F_fx) + X(ix::F_rx) + F_drag) / s.m;
  const T a_x_dot = (X_dot(ix::F_fx) + X_dot(ix::F_rx) + dFdrag_dv * v_dot) / s.m;
  const T c_phi = cos(X(ix::phi)), c_phi_dot = -sin(X(ix::phi)) * X(ix::phi_dot);
  const TransferredLoads<T> L = transferred_loads<T>(s, p.g, p.l_r, w, a_x, c_phi, T(-F_drag), p.h, M);
  // Rate of the unclamped front load: quasi_static_front_load is m g (l_r + l_m) / w (constant) less
  // B c_phi / w, B linear in (a_x, drag, couple); so its rate is the same function at g = 0 (no
  // constant) with the rates of (a_x, drag, couple) at c_phi, plus it with c_phi' at (a_x, drag, couple).
  const T raw_dot =
      quasi_static_front_load<T>(s, 0.0, p.l_r, w, a_x_dot, c_phi, T(-dFdrag_dv * v_dot), p.h, 0.0, 0.0, M_dot) +
      quasi_static_front_load<T>(s, 0.0, p.l_r, w, a_x, c_phi_dot, T(-F_drag), p.h, 0.0, 0.0, M);
  const bool free = value_of(L.dFf_dax) != 0.0;  // transferred_loads: 0 on a clamp
  SuspensionPitch<T> r;
  r.dF_z = L.F_z[0] - s.F_fz;
  r.theta = cfg.pitch_compliance * r.dF_z;
  r.theta_dot = free ? T(cfg.pitch_compliance * raw_dot) : T(0.0);
  return r;
}

template SuspensionPitch<double> suspension_pitch<double>(const VehicleParams&, const ModelConfig&, const State&,
                                                          const State&);
template SuspensionPitch<LinScalar> suspension_pitch<LinScalar>(const VehicleParams&, const ModelConfig&,
                                                                const StateT<LinScalar>&, const StateT<LinScalar>&);
template SuspensionPitch<double> suspension_pitch<double>(const VehicleParams&, const StaticLoads&, const ModelConfig&,
                                                          const State&, const State&);
template SuspensionPitch<LinScalar> suspension_pitch<LinScalar>(const VehicleParams&, const StaticLoads&,
                                                                const ModelConfig&, const StateT<LinScalar>&,
                                                                const StateT<LinScalar>&);

}  // namespace moto
