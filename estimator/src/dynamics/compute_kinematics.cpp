// Stage 1 of docs/model.md sec. 15: poses (Table 0, eq. (1)), partial velocities, velocities and
// residual accelerations of the four bodies, in closed form. The chain is V (x, y, psi) -> rear
// body (phi about x_V through the roll point K = p_OV + r_c,r z_O, docs/model.md sec. 3; K = V for
// thin discs) -> front assembly (delta about k_s through H) -> wheel spins, so
//   d p / d psi = z_O x (p - p_OK),  d p / d phi = x_V x (p - p_OK),  d p / d delta = k_s x (p - p_OH)
// (z_O x (p - p_OK) = z_O x (p - p_OV): K is above V). The Data fields p_VBcm_O, p_VH_O hold p - p_OK;
// K moves as V does (its height is constant), so a_V below is K's acceleration too.
// and the partial angular velocities are the joint axes (docs/model.md sec. 15.2). Residual
// accelerations follow from a point fixed in a body: a = a_o + alpha x r + w x (w x r).
#include "moto/estimator/dynamics/algorithms.hpp"

#include <cmath>

#include "moto/estimator/dynamics/cross.hpp"
#include "moto/estimator/dynamics/h_workspace.hpp"

namespace moto {

namespace {

/// z_O x r without the multiplications by zero.
template <class T> Vec3<T> z_cross(const Vec3<T>& r) { return Vec3<T>(-r(1), r(0), T(0.0)); }

/// Residual acceleration of a point at r from a point o of the same body: a_o + alpha x r + w x (w x r).
template <class T> Vec3<T> point_bias(const Vec3<T>& a_o, const Vec3<T>& alpha, const Vec3<T>& w, const Vec3<T>& r) {
  return a_o + cross(alpha, r) + cross(w, cross(w, r));
}

/// J_O = R I R^T (3x3, kg m^2) for a central inertia I in body axes: the symmetric result from its
/// lower triangle, and R I by columns when I is diagonal (the usual principal-axes data).
template <class T> void inertia_in_O(const Eigen::Matrix3d& I, const Mat3<T>& R, Mat3<T>& J) {
  Mat3<T> RI;
  if (I.isDiagonal(0.0)) {
    for (int k = 0; k < 3; ++k) RI.col(k) = R.col(k) * I(k, k);
  } else {
    RI = R * I;
  }
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j <= i; ++j) {
      J(i, j) = RI(i, 0) * R(j, 0) + RI(i, 1) * R(j, 1) + RI(i, 2) * R(j, 2);
      J(j, i) = J(i, j);
    }
}

/// Orientations, positions and joint axes (eq. (1), Table 0).
template <class T> void poses(const Model& m, Data<T>& d, const Vec7<T>& q) {
  using std::cos; using std::sin;
  using namespace detail;
  const ModelGeometry& g = m.geometry;
  const T cpsi = cos(q(iq::psi)), spsi = sin(q(iq::psi));
  const T cphi = cos(q(iq::phi)), sphi = sin(q(iq::phi));
  const T cdel = cos(q(iq::delta)), sdel = sin(q(iq::delta));
  // Same products in the same association as body_poses (kinematics.hpp), so poses agree bitwise.
  const Mat3<T> R_VH = rot_x_times_const(cphi, sphi, g.R_VH0);
  const Mat3<T> R_Or = rot_z_times(cpsi, spsi, rot_x_times_const(cphi, sphi, Eigen::Matrix3d::Identity()));
  const Mat3<T> R_OH = rot_z_times(cpsi, spsi, R_VH);
  const Mat3<T> R_Of = rot_z_times(cpsi, spsi, times_rot_z(R_VH, cdel, sdel));
  const Vec3<T> p_OK_O(q(iq::x), q(iq::y), T(g.z_K));  // roll point K = p_OV + z_K z_O (docs/model.md sec. 3)
  d.x_V_O = Vec3<T>(cpsi, spsi, T(0.0));
  d.y_V_O = Vec3<T>(-spsi, cpsi, T(0.0));
  d.p_VH_O = head_from_roll_point(R_OH, R_Or, g.a, g.z_K);
  d.p_OH_O = p_OK_O + d.p_VH_O;
  d.k_s_O = R_OH.col(2);
  auto& b = d.body;
  b[kRearBody].p_VBcm_O = times_xz(R_Or, 0.0, g.h - g.z_K);
  b[kRearWheel].p_VBcm_O = times_xz(R_Or, g.x_Cr, g.z_Cr - g.z_K);
  const Vec3<T> p_HGf_O = times_xz(R_Of, g.e, g.f), p_HCf_O = times_xz(R_Of, g.c, -g.s);
  b[kFrontAssembly].p_VBcm_O = d.p_VH_O + p_HGf_O;
  b[kFrontWheel].p_VBcm_O = d.p_VH_O + p_HCf_O;
  b[kRearBody].p_OBcm_O = p_OK_O + b[kRearBody].p_VBcm_O;
  b[kRearWheel].p_OBcm_O = p_OK_O + b[kRearWheel].p_VBcm_O;
  b[kFrontAssembly].p_OBcm_O = d.p_OH_O + p_HGf_O;
  b[kFrontWheel].p_OBcm_O = d.p_OH_O + p_HCf_O;
  b[kRearBody].R_OB = R_Or;
  b[kRearWheel].R_OB = times_rot_y(R_Or, T(cos(q(iq::thr))), T(sin(q(iq::thr))));
  b[kFrontAssembly].R_OB = R_Of;
  b[kFrontWheel].R_OB = times_rot_y(R_Of, T(cos(q(iq::thf))), T(sin(q(iq::thf))));
  for (int i = 0; i < kNumBodies; ++i) inertia_in_O(m.I_Bcm_B[i], b[i].R_OB, b[i].J_O);
}

/// Partial velocities P_v, P_w (3x7 each) of every body; Tq mixes only the (x, y) columns.
template <class T> void partial_velocities(const Model& m, Data<T>& d) {
  const bool body_speeds = m.cfg.formulation == Formulation::body;
  const Vec3<T> e_x(T(1.0), T(0.0), T(0.0)), e_y(T(0.0), T(1.0), T(0.0)), z(T(0.0), T(0.0), T(1.0));
  for (int i = 0; i < kNumBodies; ++i) {
    BodyKinematics<T>& b = d.body[i];
    const bool front = i == kFrontAssembly || i == kFrontWheel;
    const Vec3<T>& r = b.p_VBcm_O;
    b.P_v.setZero();
    b.P_w.setZero();
    b.P_v.col(iq::x) = body_speeds ? d.x_V_O : e_x;
    b.P_v.col(iq::y) = body_speeds ? d.y_V_O : e_y;
    b.P_v.col(iq::psi) = z_cross(r);
    b.P_v.col(iq::phi) = cross(d.x_V_O, r);
    b.P_w.col(iq::psi) = z;
    b.P_w.col(iq::phi) = d.x_V_O;
    if (front) {
      b.P_v.col(iq::delta) = cross(d.k_s_O, Vec3<T>(b.p_VBcm_O - d.p_VH_O));
      b.P_w.col(iq::delta) = d.k_s_O;
    }
  }
  d.body[kFrontWheel].P_w.col(iq::thf) = d.body[kFrontAssembly].R_OB.col(1);  // spin about the own axle
  d.body[kRearWheel].P_w.col(iq::thr) = d.body[kRearBody].R_OB.col(1);
}

/// Velocities P v and residual accelerations at v_dot = 0 (the d/dt Tq v term included).
template <class T> void rates(const Model& m, Data<T>& d) {
  const Vec7<T>& qd = d.q_dot;
  for (BodyKinematics<T>& b : d.body) {
    b.v_OBcm_O = columns_times(b.P_v, 0, kPvCols, d.v);
    b.w_OB_O = columns_times(b.P_w, kPwFirst, kPwCols, d.v);
  }
  Vec3<T> a_V(T(0.0), T(0.0), T(0.0));  // d/dt(Tq) v: only the (x, y) block depends on psi
  if (m.cfg.formulation == Formulation::body) a_V = Vec3<T>(-qd(iq::psi) * qd(iq::y), qd(iq::psi) * qd(iq::x), T(0.0));
  auto& b = d.body;
  const Vec3<T>& w_r = b[kRearBody].w_OB_O;
  const Vec3<T>& w_f = b[kFrontAssembly].w_OB_O;
  // alpha: x_V turns with psi_dot z, k_s and the rear axle with w_r, the front axle with w_f.
  const Vec3<T> g_r = d.y_V_O * T(qd(iq::phi) * qd(iq::psi));
  const Vec3<T> g_f = g_r + cross(w_r, d.k_s_O) * qd(iq::delta);
  b[kRearBody].g_R_O = g_r;
  b[kFrontAssembly].g_R_O = g_f;
  b[kRearWheel].g_R_O = g_r + cross(w_r, Vec3<T>(b[kRearBody].R_OB.col(1))) * qd(iq::thr);
  b[kFrontWheel].g_R_O = g_f + cross(w_f, Vec3<T>(b[kFrontAssembly].R_OB.col(1))) * qd(iq::thf);
  // V and H are points of the rear body, H also of the front assembly; wheel centres sit on the axles.
  const Vec3<T> a_H = point_bias(a_V, g_r, w_r, d.p_VH_O);
  b[kRearBody].a_R_O = point_bias(a_V, g_r, w_r, b[kRearBody].p_VBcm_O);
  b[kRearWheel].a_R_O = point_bias(a_V, g_r, w_r, b[kRearWheel].p_VBcm_O);
  b[kFrontAssembly].a_R_O = point_bias(a_H, g_f, w_f, Vec3<T>(b[kFrontAssembly].p_VBcm_O - d.p_VH_O));
  b[kFrontWheel].a_R_O = point_bias(a_H, g_f, w_f, Vec3<T>(b[kFrontWheel].p_VBcm_O - d.p_VH_O));
}

}  // namespace

template <class T> void compute_configuration(const Model& m, Data<T>& d, const Vec7<T>& q) {
  d.q = q;
  poses(m, d, q);
  partial_velocities(m, d);
}

template <class T> void compute_rates(const Model& m, Data<T>& d, const Vec7<T>& v) {
  using std::cos; using std::sin;
  d.v = v;
  d.q_dot = v;  // dq/dt = Tq(psi) v, docs/model.md sec. 2
  if (m.cfg.formulation == Formulation::body) {
    const T c = cos(d.q(iq::psi)), s = sin(d.q(iq::psi));
    d.q_dot(iq::x) = c * v(0) - s * v(1);
    d.q_dot(iq::y) = s * v(0) + c * v(1);
  }
  rates(m, d);
}

template <class T> void compute_kinematics(const Model& m, Data<T>& d, const Vec7<T>& q, const Vec7<T>& v) {
  compute_configuration(m, d, q);  // q alone (h_workspace.hpp keeps it across equal q)
  compute_rates(m, d, v);
}

#define MOTO_INSTANTIATE_KINEMATICS(T)                                                  \
  template void compute_configuration<T>(const Model&, Data<T>&, const Vec7<T>&);       \
  template void compute_rates<T>(const Model&, Data<T>&, const Vec7<T>&);               \
  template void compute_kinematics<T>(const Model&, Data<T>&, const Vec7<T>&, const Vec7<T>&);
MOTO_INSTANTIATE_KINEMATICS(double)
MOTO_INSTANTIATE_KINEMATICS(LinScalar)
MOTO_INSTANTIATE_KINEMATICS(JacScalar)
#undef MOTO_INSTANTIATE_KINEMATICS

}  // namespace moto
