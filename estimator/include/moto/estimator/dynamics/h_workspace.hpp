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
// as h does. The operations are h's, in h's order: the result equals h<double> bit for bit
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

/// Data<double> and whether its configuration stages (compute_configuration, M, L) are those of
/// (*model, d.q). The model is recognised by its address: a Model changed in place, or destroyed
/// and another built at the same address, while a workspace is configured for it is not detected
/// (keep the Model unchanged and alive as long as the workspace is used with it).
struct HWorkspace {
  Data<double> d;
  const Model* model = nullptr;  ///< the Model of the last complete evaluation (nullptr: none)
  bool configured = false;  ///< false until the first evaluation (d.q is then unset)
  long kept = 0;            ///< evaluations that kept the configuration stages (diagnostic)
};

/// h(m, w.d, X, u) of algorithms.hpp, bitwise: X 14 [state units], u 4 [N m]; returns w.d.X_dot.
/// Keeps the configuration stages when &m == w.model and X's coordinates equal w.d.q bit for bit
/// (header).
/// w.d.want_force_directions is read as by h.
const State& h(const Model& m, HWorkspace& w, const State& X, const Input& u);

}  // namespace moto
