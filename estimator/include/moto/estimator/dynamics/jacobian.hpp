// Exact Jacobians of h (eq. (40c)): A = dh/dX (14x14), B = dh/du (14x4), by one double pass and one
// forward-mode pass with 10 directions instead of AD along all 18 (docs/model.md sec. 15.3):
//  - x, y and the wheel angles do not enter h; of X only (psi, phi, delta) and the 7 speeds enter
//    nonlinearly: the JacScalar pass seeds exactly those 10 (they are X's first 10 entries).
//  - F and u enter affinely: Q_a = ... + G_F F + G_u u and F_dot = relax (F_ss - F), so their
//    columns are M^-1 G_F, M^-1 G_u and -relax, read off the double pass. With
//    ModelConfig::load_transfer the loads depend on F_fx + F_rx (load_transfer.hpp): their columns
//    add M^-1 G_Fz dF_z/dF_x and dF_dot/dF_z dF_z/dF_x, also from the double pass.
//  - v_dot solves M v_dot = Q_a - Q_r; differentiating, M dv_dot = d(Q_a - ID(q, v, a))|_{a = v_dot}
//    with ID = M a + Q_r (inverse_dynamics), so dM/dq is never formed.
#pragma once

#include "moto/estimator/dynamics/algorithms.hpp"
#include "moto/estimator/equilibrium.hpp"

namespace moto {

/// Workspaces of the two passes; allocate once and reuse (about 30 kB).
struct JacobianData {
  Data<double> value;       ///< the double pass (h itself, M's factor, G_F, G_u, relax)
  Data<JacScalar> tangent;  ///< the 10-direction pass
  JacobianData() { tangent.want_force_directions = false; }
};

/// A, B and h0 = h(X, u) at X (14) and u (4). Overwrites jd and out.
void compute_jacobians(const Model& m, JacobianData& jd, const State& X, const Input& u, Linearization& out);

}  // namespace moto
