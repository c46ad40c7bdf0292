// Table 0 kinematics: positions and orientations of the four bodies as functions of q
// (docs/model.md sec. 1; eq. (1)). Written once, templated on the scalar so that partial velocities and
// residual accelerations come from forward-mode AD (dual.hpp) rather than hand derivation.
#pragma once

#include <array>
#include <cmath>

#include "moto/estimator/state.hpp"
#include "moto/estimator/vehicle_params.hpp"

namespace moto {

/// The four bodies, in the order used by every array below.
enum BodyIndex : int { kRearBody = 0, kRearWheel = 1, kFrontAssembly = 2, kFrontWheel = 3 };
constexpr int kNumBodies = 4;
extern const std::array<const char*, kNumBodies> kBodyNames;  ///< "G_r", "R_r", "G_f", "R_f"

/// Elementary rotations exactly as printed under eq. (1).
/// R1: about x by +phi.
template <class S> Mat3<S> R1(const S& phi) {
  using std::cos; using std::sin;
  const S c = cos(phi), s = sin(phi);
  Mat3<S> R;
  R << S(1.0), S(0.0), S(0.0), S(0.0), c, -s, S(0.0), s, c;
  return R;
}
/// R2: about y by -eps (its z-axis is (-sin eps, 0, cos eps): the steering axis leans back), docs/model.md sec. 1.
inline Eigen::Matrix3d R2(double eps) {
  const double c = std::cos(eps), s = std::sin(eps);
  Eigen::Matrix3d R;
  R << c, 0.0, -s, 0.0, 1.0, 0.0, s, 0.0, c;
  return R;
}
/// R3: about z by +delta.
template <class S> Mat3<S> R3(const S& delta) {
  using std::cos; using std::sin;
  const S c = cos(delta), s = sin(delta);
  Mat3<S> R;
  R << c, -s, S(0.0), s, c, S(0.0), S(0.0), S(0.0), S(1.0);
  return R;
}
/// Rz: about z by +psi (R_OV of eq. (1)); same matrix as R3.
template <class S> Mat3<S> Rz(const S& psi) { return R3(psi); }
/// Ry: about y by +theta (wheel spin: positive theta rolls forward, docs/model.md sec. 1).
template <class S> Mat3<S> Ry(const S& theta) {
  using std::cos; using std::sin;
  const S c = cos(theta), s = sin(theta);
  Mat3<S> R;
  R << c, S(0.0), s, S(0.0), S(1.0), S(0.0), -s, S(0.0), c;
  return R;
}

/// Pose of every body for coordinates q (7). Wheels include their spin angle, so R_OB is the
/// material orientation; a wheel's carrier orientation is R_OB * Ry(-theta).
template <class S> struct BodyPoses {
  std::array<Vec3<S>, kNumBodies> p_OBcm_O;  ///< [m] centre of mass from O, in O
  std::array<Mat3<S>, kNumBodies> R_OB;      ///< [-] body axes to O axes
};

namespace detail {
// Products with elementary rotations, touching only the rows/columns they mix (the hot path of
// every model evaluation runs these on AD scalars). Each equals the dense product with R1/R3/Ry/Rz.
template <class S> Mat3<S> rot_z_times(const S& c, const S& s, const Mat3<S>& M) {  // Rz * M
  Mat3<S> R = M;
  for (int j = 0; j < 3; ++j) {
    R(0, j) = c * M(0, j) - s * M(1, j);
    R(1, j) = s * M(0, j) + c * M(1, j);
  }
  return R;
}
template <class S> Mat3<S> times_rot_z(const Mat3<S>& M, const S& c, const S& s) {  // M * R3
  Mat3<S> R = M;
  for (int i = 0; i < 3; ++i) {
    R(i, 0) = M(i, 0) * c + M(i, 1) * s;
    R(i, 1) = M(i, 1) * c - M(i, 0) * s;
  }
  return R;
}
template <class S> Mat3<S> times_rot_y(const Mat3<S>& M, const S& c, const S& s) {  // M * Ry
  Mat3<S> R = M;
  for (int i = 0; i < 3; ++i) {
    R(i, 0) = M(i, 0) * c - M(i, 2) * s;
    R(i, 2) = M(i, 0) * s + M(i, 2) * c;
  }
  return R;
}
/// R1(phi) * K for a constant K.
template <class S> Mat3<S> rot_x_times_const(const S& c, const S& s, const Eigen::Matrix3d& K) {
  Mat3<S> R;
  for (int j = 0; j < 3; ++j) {
    R(0, j) = S(K(0, j));
    R(1, j) = c * K(1, j) - s * K(2, j);
    R(2, j) = s * K(1, j) + c * K(2, j);
  }
  return R;
}
/// M * [x, 0, z]^T for constants x, z.
template <class S> Vec3<S> times_xz(const Mat3<S>& M, double x, double z) {
  return Vec3<S>(M(0, 0) * x + M(0, 2) * z, M(1, 0) * x + M(1, 2) * z, M(2, 0) * x + M(2, 2) * z);
}
/// Head point H from the roll point K [m, O axes]: R_OH (a, 0, 0) - z_K R_Or e_z (docs/model.md
/// sec. 3); the subtraction is skipped at z_K = 0 so that thin discs keep their exact operations.
template <class S> Vec3<S> head_from_roll_point(const Mat3<S>& R_OH, const Mat3<S>& R_Or, double a, double z_K) {
  Vec3<S> r = times_xz(R_OH, a, 0.0);
  if (z_K != 0.0) r -= Vec3<S>(R_Or.col(2)) * S(z_K);
  return r;
}
}  // namespace detail

/// Table 0 + eq. (1). q = [x, y, psi, phi, delta, theta_f, theta_r] [m, m, rad x5].
template <class S> BodyPoses<S> body_poses(const VehicleParams& p, const Vec7<S>& q) {
  using std::cos; using std::sin;
  using namespace detail;
  const S cpsi = cos(q(iq::psi)), spsi = sin(q(iq::psi));
  const S cphi = cos(q(iq::phi)), sphi = sin(q(iq::phi));
  const S cdel = cos(q(iq::delta)), sdel = sin(q(iq::delta));
  const Mat3<S> R_Vr = rot_x_times_const(cphi, sphi, Eigen::Matrix3d::Identity());  // R1(phi): rear body, rear carrier
  const Mat3<S> R_VH = rot_x_times_const(cphi, sphi, R2(p.eps));                    // R1 R2: steering-head frame H (z = steering axis)
  const Mat3<S> R_Vf = times_rot_z(R_VH, cdel, sdel);                                // R1 R2 R3: front assembly
  const Mat3<S> R_Or = rot_z_times(cpsi, spsi, R_Vr);                                // R_OV R_Vi, eq. (1)
  const Mat3<S> R_OH = rot_z_times(cpsi, spsi, R_VH);
  const Mat3<S> R_Of = rot_z_times(cpsi, spsi, R_Vf);
  // The rear body rolls about its roll line through K = p_OV + z_K z_O (z_K = r_c,r; K = V for thin
  // discs): a rear-body point r (in V at upright) is at p_OK + R_Or (r - z_K e_z), docs/model.md sec. 3.
  const double z_K = p.rear_wheel.crown_radius;
  const Vec3<S> p_OK_O(q(iq::x), q(iq::y), S(z_K));

  // Table 0, r_Vi^V; the steering axis passes through the head point H = R1 R2 [a, 0, 0].
  const Vec3<S> p_OH_O = p_OK_O + head_from_roll_point(R_OH, R_Or, p.a, z_K);
  BodyPoses<S> out;
  out.p_OBcm_O[kRearBody] = p_OK_O + times_xz(R_Or, 0.0, p.h - z_K);
  out.p_OBcm_O[kRearWheel] = p_OK_O + times_xz(R_Or, -p.l_r, p.rear_wheel.radius - z_K);
  out.p_OBcm_O[kFrontAssembly] = p_OH_O + times_xz(R_Of, p.e, p.f);
  out.p_OBcm_O[kFrontWheel] = p_OH_O + times_xz(R_Of, p.c, -p.s);
  out.R_OB[kRearBody] = R_Or;
  out.R_OB[kRearWheel] = times_rot_y(R_Or, S(cos(q(iq::thr))), S(sin(q(iq::thr))));
  out.R_OB[kFrontAssembly] = R_Of;
  out.R_OB[kFrontWheel] = times_rot_y(R_Of, S(cos(q(iq::thf))), S(sin(q(iq::thf))));
  return out;
}

/// Derived geometry at upright, delta = 0 (docs/model.md sec. 1 consequences), exact contact geometry.
struct UprightGeometry {
  Eigen::Vector3d p_VCf_V;  ///< [m] front wheel centre
  Eigen::Vector3d p_VCr_V;  ///< [m] rear wheel centre
  double wheelbase = 0.0;   ///< [m] between the two contact points
  double trail = 0.0;       ///< [m] steering axis ground point ahead of the front contact
};
UprightGeometry upright_geometry(const VehicleParams& p);

}  // namespace moto
