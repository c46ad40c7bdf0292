// The workspace half of the Model/Data split: Data<T> holds every intermediate of one evaluation
// of eq. (5), written by the stages of dynamics/algorithms.hpp (each says what it overwrites).
// Templated on the scalar: double for h, Dual types for the Jacobians.
#pragma once

#include <array>

#include "moto/estimator/dual.hpp"
#include "moto/estimator/kinematics.hpp"
#include "moto/estimator/state.hpp"

namespace moto {

/// AD scalar of the reference linearization: derivatives along the 14 states and 4 inputs.
using LinScalar = Dual<double, ix::n + iu::n>;
/// AD scalar of the fast Jacobian (dynamics/jacobian.hpp): derivatives along the 10 state entries
/// that enter h nonlinearly, (psi, phi, delta) then the 7 speeds; F and u enter affinely.
constexpr int kJacDirections = 10;
using JacScalar = Dual<double, kJacDirections>;

template <class T> using Mat37 = Eigen::Matrix<T, 3, 7>;
template <class T> using Mat74 = Eigen::Matrix<T, 7, 4>;
/// Tyre forces in X order: [F_fx, F_rx, F_fy, F_ry] [N].
template <class T> using TyreForces4 = Eigen::Matrix<T, 4, 1>;

/// Contact kinematics and steady-state force of one tyre (docs/model.md sec. 8), all in O axes.
template <class T> struct TyreState {
  Vec3<T> p_OP_O;   ///< [m] contact point
  Vec3<T> p_CP_O;   ///< [m] contact point from the wheel centre C
  Vec3<T> t_O;      ///< [-] contact frame forward unit vector
  Vec3<T> n_O;      ///< [-] contact frame lateral (left) unit vector
  Vec3<T> V_c_O;    ///< [m/s] velocity of P as a point fixed in the wheel's carrier
  T Omega;          ///< [rad/s] wheel spin relative to carrier
  T V_ref;          ///< [m/s] max(|V_cx|, v_min)
  T R_P;            ///< [m] slip lever: r_CP's component normal to the axle, (R - r_c) + r_c cos(gamma) (docs/model.md sec. 8.1)
  T kappa;          ///< [-] longitudinal slip
  T beta;           ///< [rad] lateral slip
  T gamma;          ///< [rad] camber
  T Fz;             ///< [N] vertical load (static, eq. (10); with cfg.load_transfer load_transfer.hpp)
  T Fx_ss, Fy_ss;   ///< [N] steady-state forces
  T M_roll;         ///< [N m] rolling-resistance moment on the wheel about k_w (reaction on the ground),
                    ///< -f_r Fz R tanh(Omega R / v_s) (docs/model.md sec. 8.6, rolling resistance)
};

/// Column sparsity of the partial velocities: P_v is zero in the spin columns (wheel spins move no
/// centre of mass), P_w in the x, y columns (translations turn nothing). Products use these blocks.
constexpr int kPvCols = 5;     ///< P_v columns x, y, psi, phi, delta: leftCols<kPvCols>()
constexpr int kPwCols = 5;     ///< P_w columns psi, phi, delta, theta_f, theta_r: rightCols<kPwCols>()
constexpr int kPwFirst = 2;    ///< first P_w column (iq::psi)

/// Motion of one body at (q, v), written by compute_kinematics.
template <class T> struct BodyKinematics {
  Vec3<T> p_OBcm_O;  ///< [m] centre of mass
  Vec3<T> p_VBcm_O;  ///< [m] centre of mass from the roll point K (= V for thin discs; docs/model.md sec. 3), formed without subtracting p_OK: no cancellation far from O
  Mat3<T> R_OB;      ///< [-] material axes to O (wheels include their spin angle)
  Mat3<T> J_O;       ///< [kg m^2] central inertia in O axes, R_OB I_Bcm_B R_OB^T (J~_i of eq. (5))
  Mat37<T> P_v;      ///< [-, m] partial velocities d v_OBcm_O / d v, 3x7
  Mat37<T> P_w;      ///< [-, 1/m] partial angular velocities d w_OB_O / d v, 3x7
  Vec3<T> v_OBcm_O;  ///< [m/s] CoM velocity
  Vec3<T> w_OB_O;    ///< [rad/s] angular velocity
  Vec3<T> a_R_O;     ///< [m/s^2] residual CoM acceleration (v_dot = 0)
  Vec3<T> g_R_O;     ///< [rad/s^2] residual angular acceleration (v_dot = 0)
};

template <class T> struct Data {
  /// Whether compute_tyre_forces writes G_F (the Jacobian's tangent pass does not need it).
  bool want_force_directions = true;
  // compute_kinematics
  Vec7<T> q, v;                 ///< [m, rad] coordinates, [m/s, rad/s] speeds (7 each)
  Vec7<T> q_dot;                ///< dq/dt = Tq(psi) v
  Vec3<T> x_V_O, y_V_O;         ///< [-] heading axes of V
  Vec3<T> p_OH_O;               ///< [m] steering-head point H
  Vec3<T> p_VH_O;               ///< [m] H from the roll point K (= V for thin discs)
  Vec3<T> k_s_O;                ///< [-] steering axis (z of H and of G_f)
  std::array<BodyKinematics<T>, kNumBodies> body;  ///< BodyIndex order
  // compute_mass_matrix
  Mat7<T> M;                    ///< eq. (5a), units of v (kg, kg m, kg m^2)
  // compute_velocity_terms
  Vec7<T> Q_r;                  ///< eq. (5c) [N, N m]
  // compute_applied_forces (overwrites Q_a) and compute_tyre_forces (adds to it)
  Vec7<T> Q_a;                  ///< eq. (5b) [N, N m]
  Mat74<T> G_u;                 ///< d Q_a / d u, 7x4 [N m per N m = -, or N per N m = 1/m]
  Mat74<T> G_F;                 ///< d Q_a / d F, 7x4, F in X order [-, m]
  Eigen::Matrix<T, 7, 2> G_M;   ///< d Q_a / d M per wheel (TyreIndex order) [-, 1/m]: a moment M [N m] on the
                                ///< wheel about k_w with its reaction on the ground (written with G_F)
  T F_drag;                     ///< [N] aerodynamic drag along x_V (negative when moving forward), compute_applied_forces
  // compute_tyre_forces with cfg.load_transfer, T = double and want_force_directions (the fast
  // Jacobian's chain rule through the loads, dynamics/jacobian.hpp); untouched otherwise
  Eigen::Matrix<T, 7, 2> G_Fz;       ///< d Q_a / d F_z per tyre [-, m]: the load at P and its rolling-resistance moment
  Eigen::Matrix<T, 4, 1> dFdot_dFz;  ///< [1/s] d F_dot / d F_z of each force's own tyre, X order
  Eigen::Matrix<T, 2, 1> dFz_dFx;    ///< [-] d F_z / d F_fx (= d F_z / d F_rx) per tyre
  std::array<TyreState<T>, 2> tyre;  ///< TyreIndex order
  Eigen::Matrix<T, 4, 1> relax;      ///< [1/s] V_ref / sigma per force in X order (eq. (9) as corrected)
  Eigen::Matrix<T, 4, 1> F_dot;      ///< [N/s] relax (F_ss - F)
  // solve_accelerations
  Mat7<T> L;                    ///< lower Cholesky factor of M
  Vec7<T> v_dot;                ///< M^-1 (Q_a - Q_r), units of v per second
  T kinetic_energy;             ///< [J] 0.5 v^T M v
  // h
  StateT<T> X_dot;              ///< eq. (40c)
};

}  // namespace moto
