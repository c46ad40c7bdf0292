// h of eq. (40c) evaluated many times on one workspace at states that often share their
// coordinates: the sigma points of the square-root UKF (ukf.hpp). With S lower triangular, the
// point x +- gamma S_j differs from the mean x only in the states j..13, so for j >= 3 its
// coordinates (psi, phi, delta) are the mean's, bit for bit: 22 of the 28 off-centre points of a
// 14-state step have them, and 20 of those keep the configuration (the points of column 3, each
// evaluated right after a point that moved the coordinates, recompute it). The configuration
// stages depend on the model and the coordinates alone (docs/model.md sec. 15.2):
//   poses and partial velocities (compute_kinematics without its rates), M of eq. (5a) and its
//   Cholesky factor L (solve_accelerations),
// so h on an HWorkspace keeps them when the Model is the one of its last evaluation (the same
// object) and q = (0, 0, psi, phi, delta, 0, 0) equals the q of that evaluation bit for bit, and
// runs the rest (rates, Q_r, Q_a, tyres, v_dot = L^-T L^-1 (Q_a - Q_r))
// as h does. The speeds stages depend on the model, q, the speeds v and the input u alone:
//   velocities and residual accelerations (compute_rates), Q_r (compute_velocity_terms), Q_a
//   without the tyres, G_u and the drag (compute_applied_forces), the contacts and slips at
//   eq. (10)'s loads (compute_contacts),
// so when the configuration is kept and v and u also equal the last evaluation's bit for bit (a
// sigma point that moves only the tyre forces F, states 10..13), h keeps them too and runs the
// tyres from their contacts (compute_tyre_forces_at_contacts: loads, laws, F_dot, Q_a) and the
// solve; a tyre whose load also equals that of its last law evaluation at these contacts bit for
// bit (F_fy, F_ry alone moved; or any F without load transfer) takes that evaluation's forces.
// The operations are h's, in h's order: the result equals h<double> bit for bit
// (h_workspace_test). docs/model.md sec. 15.5.
#pragma once

#include "moto/estimator/dynamics/model.hpp"
#include "moto/estimator/dynamics/model_data.hpp"

namespace moto {

/// Coordinates stage alone (the first half of compute_kinematics): d.q = q (7) [m, rad], poses,
/// heading axes, head point, steering axis, J_O and the partial velocities P_v, P_w of every body.
template <class T> void compute_configuration(const Model& m, Data<T>& d, const Vec7<T>& q);

/// Speeds stage alone (the second half of compute_kinematics), at the coordinates d.q that
/// compute_configuration wrote: d.v = v (7) [m/s, rad/s], d.q_dot, the body velocities and the
/// residual accelerations.
template <class T> void compute_rates(const Model& m, Data<T>& d, const Vec7<T>& v);

/// The steady-state forces of the last law evaluation per tyre (TyreIndex order) at the load Fz [N]
/// of that evaluation, for contacts (kappa, beta, gamma) that have not changed since: valid[w] says
/// the entry may be reused (its caller clears it whenever the contacts change).
struct TyreLawMemo {
  bool valid[2] = {false, false};
  double Fz[2] = {0.0, 0.0};                            ///< [N] the load of the entry
  double Fx_ss[2] = {0.0, 0.0}, Fy_ss[2] = {0.0, 0.0};  ///< [N] the law's forces there
  long reused = 0;                                      ///< law evaluations taken from it (diagnostic)
};

/// The rest of compute_tyre_forces after compute_contacts, on the contacts in d.tyre: the loads (with
/// load transfer), steady-state forces, relaxation rates and generalized forces of F (4, X order)
/// [N], added to d.Q_a. compute_contacts then this with a null memo is compute_tyre_forces,
/// operation for operation. With a memo (h below, which runs the two apart to keep the
/// contacts across equal speeds), a tyre whose load equals its valid entry's bit for bit takes that
/// entry's forces instead of evaluating the law again (the same inputs: the same forces), and every
/// law evaluated is written to the memo. double only.
template <class T>
void compute_tyre_forces_at_contacts(const Model& m, Data<T>& d, const TyreForces4<T>& F, TyreLawMemo* memo);

/// Data<double> and whether its configuration stages (compute_configuration, M, L) are those of
/// (*model, d.q). The model is recognised by its address: a Model changed in place, or destroyed
/// and another built at the same address, while a workspace is configured for it is not detected
/// (keep the Model unchanged and alive as long as the workspace is used with it).
struct HWorkspace {
  Data<double> d;
  const Model* model = nullptr;  ///< the Model of the last complete evaluation (nullptr: none)
  bool configured = false;  ///< false until the first evaluation (d.q is then unset)
  long kept = 0;            ///< evaluations that kept the configuration stages (diagnostic)
  /// The speeds stages of (model, d.q, d.v, u) are in d and below: false until an evaluation has
  /// written them, and from the start of a recomputation until it completes.
  bool rates_valid = false;
  Input u = Input::Zero();    ///< [N m] u of those stages (4)
  Vec7<double> Q_a_applied;   ///< [N, N m] d.Q_a after compute_applied_forces, before the tyres add theirs
  std::array<TyreState<double>, 2> contacts;  ///< d.tyre after compute_contacts (eq. (10)'s loads)
  TyreLawMemo law;          ///< each tyre's last law evaluation at these contacts (above)
  long kept_rates = 0;      ///< evaluations that also kept the speeds stages (diagnostic)
};

/// h(m, w.d, X, u) of algorithms.hpp, bitwise: X 14 [state units], u 4 [N m]; returns w.d.X_dot.
/// Keeps the configuration stages when &m == w.model and X's coordinates equal w.d.q bit for bit,
/// and then also the speeds stages when X's speeds equal w.d.v and u equals w.u bit for bit
/// (header).
/// w.d.want_force_directions is read as by h.
const State& h(const Model& m, HWorkspace& w, const State& X, const Input& u);

}  // namespace moto
