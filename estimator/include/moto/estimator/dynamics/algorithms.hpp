// The evaluation of eq. (5) split into named stages over (const Model&, Data<T>&), in this order:
//   compute_kinematics -> compute_mass_matrix -> compute_velocity_terms -> compute_applied_forces
//   -> compute_tyre_forces -> solve_accelerations,
// and the state-space model h of eq. (40c) on top. Each stage reads what the earlier ones wrote
// and overwrites only the Data members it names. docs/model.md sec. 15.
// Instantiated for double, LinScalar and JacScalar.
#pragma once

#include "moto/estimator/dynamics/model.hpp"
#include "moto/estimator/dynamics/model_data.hpp"

namespace moto {

/// Table 0 + eq. (1) and their rates at coordinates q (7) [m, rad] and speeds v (7, per
/// cfg.formulation) [m/s, rad/s]. Overwrites d.q, d.v, d.q_dot, d.x_V_O, d.y_V_O, d.p_OH_O, d.k_s_O
/// and every d.body[b] (pose, J_O, partial velocities, velocities, residual accelerations).
template <class T> void compute_kinematics(const Model& m, Data<T>& d, const Vec7<T>& q, const Vec7<T>& v);

/// eq. (5a): d.M = sum_i m_i P_v,i^T P_v,i + P_w,i^T J_i P_w,i (7x7). Overwrites d.M.
template <class T> void compute_mass_matrix(const Model& m, Data<T>& d);

/// Generalized inertia forces of eq. (5) at speed derivatives a (7, units of v per s):
/// sum_i P_v,i^T m_i (a_R,i + P_v,i a) + P_w,i^T (J_i (g_R,i + P_w,i a) + w_i x J_i w_i) [N, N m].
/// Equals M a + Q_r; reads d.body only. `A` is double or T.
template <class T, class A> Vec7<T> inverse_dynamics(const Model& m, const Data<T>& d, const Vec7<A>& a);

/// eq. (5c): d.Q_r = inverse_dynamics at a = 0 (velocity-product terms). Overwrites d.Q_r.
template <class T> void compute_velocity_terms(const Model& m, Data<T>& d);

/// eq. (5b) without the tyres: gravity, drag, steering damper and the four input torques
/// u (4) [N m] (docs/model.md sec. 6). Overwrites d.Q_a, d.G_u (d Q_a / d u, 7x4) and d.F_drag
/// [N] (read by compute_tyre_forces when the model has load transfer).
template <class T> void compute_applied_forces(const Model& m, Data<T>& d, const InputT<T>& u);

/// Tyres (docs/model.md sec. 8): contact points, slips, steady-state forces, relaxation rates of
/// the relaxed forces F (4, X order) [N], and their generalized forces. Overwrites d.tyre,
/// d.relax, d.F_dot and, if d.want_force_directions, d.G_F (d Q_a / d F, 7x4); adds the tyre
/// forces to d.Q_a. With load transfer (ModelConfig::load_transfer, docs/observer.md sec. 12.1)
/// it reads d.F_drag, so compute_applied_forces must have run first, and also overwrites d.G_Fz,
/// d.dFdot_dFz and d.dFz_dFx (the load chain of the exact Jacobian).
template <class T> void compute_tyre_forces(const Model& m, Data<T>& d, const TyreForces4<T>& F);

/// The first step of compute_tyre_forces alone (docs/model.md sec. 8): each tyre's contact point and
/// frame and its slips kappa [-], beta, gamma [rad] at eq. (10)'s loads, from the kinematics
/// compute_kinematics wrote; no force, no load transfer. Overwrites d.tyre (but its forces). For
/// readers of the slips only (the danger monitor, docs/danger.md "Indicators"). double only.
template <class T> void compute_contacts(const Model& m, Data<T>& d);

/// eq. (5): d.v_dot = M^-1 (Q_a - Q_r) by Cholesky. Overwrites d.L, d.v_dot, d.kinetic_energy.
/// Throws std::domain_error if M is not positive definite (spd_solve.hpp).
template <class T> void solve_accelerations(const Model& m, Data<T>& d);

/// All six stages in order at (q, v, F, u).
template <class T>
void forward_dynamics(const Model& m, Data<T>& d, const Vec7<T>& q, const Vec7<T>& v, const TyreForces4<T>& F,
                      const InputT<T>& u);

/// eq. (40c): dX/dt = h(X, u) (14) with x, y and the wheel angles taken as zero. Writes d.X_dot
/// (and everything forward_dynamics writes) and returns it.
template <class T> const StateT<T>& h(const Model& m, Data<T>& d, const StateT<T>& X, const InputT<T>& u);

/// Coordinates q (7) from X and the trajectory position (wheel angles zero).
template <class T> Vec7<T> coordinates_of(const StateT<T>& X, const T& x, const T& y);

}  // namespace moto
