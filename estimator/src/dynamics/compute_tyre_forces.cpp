// Stage 5 of docs/model.md sec. 15: tyres (docs/model.md sec. 8). Contact point (thin disc or
// toroidal tyre of crown radius r_c, sec. 8.1) and frame, slips of the contact point fixed in the
// carrier (lever R_P), steady-state force, relaxation rates of eq. (9) as
// corrected, the generalized force of the relaxed force applied at the wheel's material point and
// of the rolling-resistance moment on the wheel (sec. 8.6, rolling resistance).
#include "moto/estimator/dynamics/algorithms.hpp"

#include <cmath>
#include <cstring>
#include <type_traits>

#include "moto/estimator/dynamics/cross.hpp"
#include "moto/estimator/dynamics/h_workspace.hpp"
#include "moto/estimator/dynamics/load_transfer.hpp"
#include "moto/estimator/tyre.hpp"

namespace moto {

namespace {

/// Generalized force of a force f_O applied at the point r_CP from the CoM of a body with partial
/// velocities P_v, P_w: (P_v - [r]x P_w)^T f = P_v^T f + P_w^T (r x f) (7).
template <class T>
Vec7<T> generalized_force(const BodyKinematics<T>& b, const Vec3<T>& r_CP, const Vec3<T>& f_O) {
  Vec7<T> Q = Vec7<T>::Zero();
  add_transpose_times(b.P_v, 0, kPvCols, f_O, Q);
  add_transpose_times(b.P_w, kPwFirst, kPwCols, cross(r_CP, f_O), Q);
  return Q;
}

/// Generalized force of a moment M_O [N m] (O axes) on a body with partial angular velocities
/// P_w, its reaction on the ground: P_w^T M (7).
template <class T> Vec7<T> generalized_moment(const BodyKinematics<T>& b, const Vec3<T>& M_O) {
  Vec7<T> Q = Vec7<T>::Zero();
  add_transpose_times(b.P_w, kPwFirst, kPwCols, M_O, Q);
  return Q;
}

/// Contact point, contact frame and slips of tyre w (writes d.tyre[w] but the forces).
template <class T> void contact(const Model& m, Data<T>& d, int w) {
  using std::abs; using std::asin; using std::sqrt;
  const TyreConstants& tc = m.tyre[w];
  const BodyKinematics<T>& wb = d.body[tc.wheel_body];
  const Vec3<T> z_O(T(0.0), T(0.0), T(1.0));
  const double R = tc.wheel.radius, r_c = tc.wheel.crown_radius;
  TyreState<T>& ts = d.tyre[w];
  const Vec3<T>& C = wb.p_OBcm_O;
  const Vec3<T> k_w = wb.R_OB.col(1);
  if (m.cfg.contact == ContactGeometry::exact) {  // lowest point of the disc (of the torus)
    const Vec3<T> d_raw = z_O - k_w * k_w(2);
    const T n_d = sqrt(d_raw.squaredNorm());  // [-] cos(gamma)
    if (r_c == 0.0) {
      ts.p_CP_O = -d_raw * T(R / n_d);
      ts.R_P = T(R);
    } else {  // P = C - (R - r_c) d - r_c z_O, lever (R - r_c) + r_c cos(gamma) (docs/model.md sec. 8.1)
      ts.p_CP_O = -d_raw * T((R - r_c) / n_d) - z_O * r_c;
      ts.R_P = (R - r_c) + r_c * n_d;
    }
  } else {  // `paper`: R_OV R1(phi) [R3(delta)] (0, 0, -R); R3 leaves z fixed, so both use R_Or z
    const Vec3<T> d_r = d.body[kRearBody].R_OB.col(2);
    if (r_c == 0.0) {
      ts.p_CP_O = -d_r * R;
      ts.R_P = T(R);
    } else {  // the same torus rule with d = R_Or z, its lever the normal component to k_w
      ts.p_CP_O = -d_r * (R - r_c) - z_O * r_c;
      ts.R_P = sqrt(T(ts.p_CP_O.squaredNorm()) - ts.p_CP_O.dot(k_w) * ts.p_CP_O.dot(k_w));
    }
  }
  ts.p_OP_O = C + ts.p_CP_O;
  const Vec3<T> t_raw(k_w(1), -k_w(0), T(0.0));  // k_w x z_O
  ts.t_O = t_raw / sqrt(t_raw.squaredNorm());
  ts.n_O = Vec3<T>(-ts.t_O(1), ts.t_O(0), T(0.0));  // z_O x t
  ts.V_c_O = wb.v_OBcm_O + cross(d.body[tc.carrier_body].w_OB_O, ts.p_CP_O);  // P fixed in the carrier
  ts.Omega = d.v(tc.spin);
  const T V_cx = ts.V_c_O.dot(ts.t_O), V_cy = ts.V_c_O.dot(ts.n_O);
  ts.V_ref = max_of(T(abs(V_cx)), T(m.cfg.v_min));
  ts.kappa = (r_c == 0.0 ? T(ts.Omega * R) : T(ts.Omega * ts.R_P)) - V_cx;  // R_P = R for thin discs
  ts.kappa = ts.kappa / ts.V_ref;
  ts.beta = -V_cy / ts.V_ref;
  ts.gamma = -asin(k_w(2));
  ts.Fz = T(tc.Fz);
  // docs/model.md sec. 8.6, rolling resistance: a moment about k_w opposing the spin, lever R (the
  // wheel's radius; kappa's rolling radius is R_P, equal to R for a thin disc only, sec. 14), smooth
  // sign through zero; the three models' law.
  ts.M_roll = rolling_resistance_moment<T>(tc.wheel, ts.Fz, ts.Omega);
}

/// Whether this pass writes the load-transfer terms of the fast Jacobian (model_data.hpp): the double
/// pass that writes G_F; the AD passes differentiate through the loads themselves.
template <class T> bool load_chain(const Model& m, const Data<T>& d) {
  return std::is_same<T, double>::value && m.cfg.load_transfer && d.want_force_directions;
}

/// cfg.load_transfer (docs/observer.md sec. 12.1): the loads of both tyres from the state's
/// longitudinal balance (load_transfer.hpp), replacing eq. (10)'s that contact() wrote, with the
/// rolling-resistance moment, linear in F_z, scaled to them. The ground forces along the road are the
/// relaxed forces F_fx + F_rx and the drag at G_r (height h); the rolling-resistance moments are a
/// couple on the machine, taken at eq. (10)'s loads (the transfer moves load between two tyres of the
/// same coefficient: second order).
template <class T> void transfer_loads(const Model& m, Data<T>& d, const TyreForces4<T>& F) {
  using std::cos;
  const T a_x = (F(0) + F(1) + d.F_drag) / m.loads.m;
  const T couple = d.tyre[kFront].M_roll + d.tyre[kRear].M_roll;  // [N m] about k_w (upright: +y_V)
  const TransferredLoads<T> L = transferred_loads<T>(m.loads, m.g, m.l_r, m.wheelbase, a_x, T(cos(d.q(iq::phi))),
                                                     T(-d.F_drag), m.geometry.h, couple);
  for (int w = 0; w < 2; ++w) {
    TyreState<T>& ts = d.tyre[w];
    ts.M_roll = ts.M_roll * (L.F_z[w] / m.tyre[w].Fz);  // -f_r F_z R tanh(Omega R / v_s) at the new load
    ts.Fz = L.F_z[w];
  }
  if (!load_chain(m, d)) return;
  d.dFz_dFx(kFront) = L.dFf_dax / m.loads.m;  // a_x = (F_fx + F_rx + ...) / m
  d.dFz_dFx(kRear) = -d.dFz_dFx(kFront);
}

/// The fast Jacobian's terms of tyre w at its load (load_chain): d Q_a / d F_z (the load z_O F_z at P
/// and the rolling-resistance moment k_w M_roll on the wheel, both linear in F_z) and d F_dot / d F_z
/// (the tyre law's load derivative by one forward-mode direction).
template <class T> void load_derivatives(const Model& m, Data<T>& d, int w) {
  using D1 = Dual<double, 1>;
  const TyreConstants& tc = m.tyre[w];
  const TyreState<T>& ts = d.tyre[w];
  const Vec3<T> z_O(T(0.0), T(0.0), T(1.0));
  const BodyKinematics<T>& wb = d.body[tc.wheel_body];
  d.G_Fz.col(w) = generalized_force(wb, ts.p_CP_O, z_O) + generalized_moment(wb, Vec3<T>(wb.R_OB.col(1) * (ts.M_roll / ts.Fz)));
  const TyreForce<D1> ss = steady_state_force<D1>(tc.wheel, m.cfg.tyre_law, m.cfg.combined_slip, D1::variable(value_of(ts.Fz), 0),
                                                  D1(value_of(ts.kappa)), D1(value_of(ts.beta)), D1(value_of(ts.gamma)));
  d.dFdot_dFz(w) = d.relax(w) * ss.Fx.d[0];
  d.dFdot_dFz(2 + w) = d.relax(2 + w) * ss.Fy.d[0];
}

}  // namespace

template <class T> void compute_contacts(const Model& m, Data<T>& d) {
  for (int w = 0; w < 2; ++w) contact(m, d, w);
}

template <class T> void compute_tyre_forces(const Model& m, Data<T>& d, const TyreForces4<T>& F) {
  compute_contacts(m, d);
  compute_tyre_forces_at_contacts(m, d, F, nullptr);
}

template <class T>
void compute_tyre_forces_at_contacts(const Model& m, Data<T>& d, const TyreForces4<T>& F, TyreLawMemo* memo) {
  const Vec3<T> z_O(T(0.0), T(0.0), T(1.0));
  if (m.cfg.load_transfer) transfer_loads(m, d, F);
  for (int w = 0; w < 2; ++w) {
    const TyreConstants& tc = m.tyre[w];
    TyreState<T>& ts = d.tyre[w];
    TyreForce<T> ss;
    if constexpr (std::is_same<T, double>::value) {
      if (memo != nullptr && memo->valid[w] && std::memcmp(&memo->Fz[w], &ts.Fz, sizeof(double)) == 0) {
        ss = {memo->Fx_ss[w], memo->Fy_ss[w]};  // the law at these contacts and this load, bit for bit
        ++memo->reused;
      } else {
        ss = steady_state_force<T>(tc.wheel, m.cfg.tyre_law, m.cfg.combined_slip, ts.Fz, ts.kappa, ts.beta, ts.gamma);
        if (memo != nullptr) {
          memo->valid[w] = true;
          memo->Fz[w] = ts.Fz;
          memo->Fx_ss[w] = ss.Fx;
          memo->Fy_ss[w] = ss.Fy;
        }
      }
    } else {
      ss = steady_state_force<T>(tc.wheel, m.cfg.tyre_law, m.cfg.combined_slip, ts.Fz, ts.kappa, ts.beta, ts.gamma);
    }
    ts.Fx_ss = ss.Fx;
    ts.Fy_ss = ss.Fy;
    const int ix_ = w, iy_ = 2 + w;  // F_fx, F_rx, F_fy, F_ry
    d.relax(ix_) = ts.V_ref / tc.wheel.sigma_x;  // eq. (9) as corrected
    d.relax(iy_) = ts.V_ref / tc.wheel.sigma_y;
    if (load_chain(m, d)) load_derivatives(m, d, w);
    d.F_dot(ix_) = d.relax(ix_) * (ss.Fx - F(ix_));
    d.F_dot(iy_) = d.relax(iy_) * (ss.Fy - F(iy_));
    const bool corrected = m.cfg.profile == ForceProfile::corrected;  // paper (Table 01): V axes
    const BodyKinematics<T>& wb = d.body[tc.wheel_body];
    const Vec3<T>& r_CP = ts.p_CP_O;
    const Vec3<T>& e_x = corrected ? ts.t_O : d.x_V_O;  // directions of the relaxed forces
    const Vec3<T>& e_y = corrected ? ts.n_O : d.y_V_O;
    // Relaxed forces and the load at P; rolling-resistance moment about the axle k_w (sec. 8.6, in
    // both profiles), its reaction on the ground.
    d.Q_a += generalized_force(wb, r_CP, Vec3<T>(e_x * F(ix_) + e_y * F(iy_) + z_O * ts.Fz));
    const Vec7<T> G_M = generalized_moment(wb, Vec3<T>(wb.R_OB.col(1)));
    d.Q_a += G_M * ts.M_roll;
    if (!d.want_force_directions) continue;
    d.G_F.col(ix_) = generalized_force(wb, r_CP, e_x);
    d.G_F.col(iy_) = generalized_force(wb, r_CP, e_y);
    d.G_M.col(w) = G_M;
  }
}

template void compute_tyre_forces<double>(const Model&, Data<double>&, const TyreForces4<double>&);
template void compute_contacts<double>(const Model&, Data<double>&);
template void compute_tyre_forces_at_contacts<double>(const Model&, Data<double>&, const TyreForces4<double>&,
                                                      TyreLawMemo*);
template void compute_tyre_forces<LinScalar>(const Model&, Data<LinScalar>&, const TyreForces4<LinScalar>&);
template void compute_tyre_forces<JacScalar>(const Model&, Data<JacScalar>&, const TyreForces4<JacScalar>&);

}  // namespace moto
