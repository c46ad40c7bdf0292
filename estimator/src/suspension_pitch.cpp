// Quasi-static suspension pitch (suspension_pitch.hpp, docs/observer.md sec. 12.2).
#include "moto/estimator/suspension_pitch.hpp"

#include <cmath>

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

/// Rolling resistance of both tyres at the eq. (10) loads with V_cx = v [N] and its slope d/dv [N s/m]
/// (docs/model.md sec. 8.1: -f_r F_z tanh(V_cx / v_s) per tyre).
template <class T> void rolling(const VehicleParams& p, const StaticLoads& s, const T& v, T& F, T& dF_dv) {
  using std::tanh;
  F = T(0.0);
  dF_dv = T(0.0);
  const double Fz[2] = {s.F_fz, s.F_rz};
  const WheelParams* wheel[2] = {&p.front_wheel, &p.rear_wheel};
  for (int w = 0; w < 2; ++w) {
    const double c = wheel[w]->rolling_resistance * Fz[w], vs = wheel[w]->rolling_sign_speed;
    const T t = tanh(v / vs);
    F = F - c * t;
    dF_dv = dF_dv - (c / vs) * (T(1.0) - t * t);
  }
}
}  // namespace

template <class T>
SuspensionPitch<T> suspension_pitch(const VehicleParams& p, const ModelConfig& cfg, const StateT<T>& X,
                                    const StateT<T>& X_dot) {
  using std::abs; using std::cos; using std::sin;
  const StaticLoads s = static_loads(p);  // m, h_m, F_fz^s, F_rz^s of eq. (10)
  const double w = p.l_f + p.l_r;         // [m] wheelbase, as static_loads
  const double c_d = 0.5 * p.rho_air * p.C_d * p.A_v;  // [kg/m] drag coefficient, as the model's
  const double c_theta = cfg.pitch_compliance;
  T v, v_dot, F_roll, dFroll_dv;
  forward_speed(cfg, X, X_dot, v, v_dot);
  rolling(p, s, v, F_roll, dFroll_dv);
  const T F_drag = -c_d * v * abs(v), dFdrag_dv = -2.0 * c_d * abs(v);  // docs/model.md sec. 6, backwards < 0
  // Moment of the header about the rear contact point: N = (F_fx + F_rx + F_roll) h_m + F_drag (h_m - h).
  const T N = (X(ix::F_fx) + X(ix::F_rx) + F_roll) * s.h_m + F_drag * (s.h_m - p.h);
  const T N_dot = (X_dot(ix::F_fx) + X_dot(ix::F_rx) + dFroll_dv * v_dot) * s.h_m + dFdrag_dv * v_dot * (s.h_m - p.h);
  const T c_phi = cos(X(ix::phi)), s_phi = sin(X(ix::phi));
  const T raw = -N * c_phi / w;                                      // dF_z, load_transfer.hpp
  const T raw_dot = -(N_dot * c_phi - N * s_phi * X(ix::phi_dot)) / w;
  // The model's clamp (transferred_loads): F_fz^s + dF_z in [floor_f, F_fz^s + F_rz^s - floor_r].
  const double lo = (kLoadFloorFraction - 1.0) * s.F_fz, hi = (1.0 - kLoadFloorFraction) * s.F_rz;
  const bool free = value_of(raw) > lo && value_of(raw) < hi;
  SuspensionPitch<T> r;
  r.dF_z = min_of(max_of(raw, T(lo)), T(hi));
  r.theta = c_theta * r.dF_z;
  r.theta_dot = free ? T(c_theta * raw_dot) : T(0.0);
  return r;
}

template SuspensionPitch<double> suspension_pitch<double>(const VehicleParams&, const ModelConfig&, const State&,
                                                          const State&);
template SuspensionPitch<LinScalar> suspension_pitch<LinScalar>(const VehicleParams&, const ModelConfig&,
                                                                const StateT<LinScalar>&, const StateT<LinScalar>&);

}  // namespace moto
