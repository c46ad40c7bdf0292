// Exact A = dh/dX and B = dh/du (dynamics/jacobian.hpp, docs/model.md sec. 15.3).
#include "moto/estimator/dynamics/jacobian.hpp"

#include <Eigen/Core>

namespace moto {

namespace {
constexpr int kAffineColumns = 2 * iu::n;  // 4 tyre forces and 4 inputs
static_assert(ix::F_fx == kJacDirections, "the JacScalar directions are X's first entries");

/// Seed the tangent pass: (psi, phi, delta) and the speeds are directions 0..9, F and u constants
/// (with cfg.load_transfer F_fx, F_rx enter the loads too: compute_jacobians adds that chain).
/// The `body` formulation is heading-invariant (docs/model.md sec. 2): h does not depend on psi,
/// so psi is not seeded there and its column is exactly zero.
void tangent_pass(const Model& m, Data<JacScalar>& d, const State& X, const Input& u) {
  const JacScalar psi = m.cfg.formulation == Formulation::body ? JacScalar(X(ix::psi))
                                                               : JacScalar::variable(X(ix::psi), ix::psi);
  Vec7<JacScalar> q, v;
  q << JacScalar(0.0), JacScalar(0.0), psi,
      JacScalar::variable(X(ix::phi), ix::phi), JacScalar::variable(X(ix::delta), ix::delta), JacScalar(0.0),
      JacScalar(0.0);
  for (int k = 0; k < 7; ++k) v(k) = JacScalar::variable(X(ix::v0 + k), ix::v0 + k);
  TyreForces4<JacScalar> F;
  InputT<JacScalar> uj;
  for (int k = 0; k < 4; ++k) {
    F(k) = JacScalar(X(ix::F_fx + k));
    uj(k) = JacScalar(u(k));
  }
  compute_kinematics(m, d, q, v);
  compute_applied_forces(m, d, uj);
  compute_tyre_forces(m, d, F);
}
/// rhs <- (L L^T)^-1 rhs for all 18 columns at once (row operations vectorize across the columns).
template <class R> void solve_with_factor(const Mat7<double>& L, R& rhs) {
  for (int i = 0; i < 7; ++i) {
    for (int k = 0; k < i; ++k) rhs.row(i) -= L(i, k) * rhs.row(k);
    rhs.row(i) /= L(i, i);
  }
  for (int i = 6; i >= 0; --i) {
    for (int k = i + 1; k < 7; ++k) rhs.row(i) -= L(k, i) * rhs.row(k);
    rhs.row(i) /= L(i, i);
  }
}
}  // namespace

void compute_jacobians(const Model& m, JacobianData& jd, const State& X, const Input& u, Linearization& out) {
  out.h0 = h<double>(m, jd.value, X, u);
  const Data<double>& d0 = jd.value;
  Data<JacScalar>& dt = jd.tangent;
  tangent_pass(m, dt, X, u);
  // Right-hand sides of M dv_dot = ...: 10 tangent directions, then G_F and G_u.
  const Vec7<JacScalar> r = dt.Q_a - inverse_dynamics<JacScalar, double>(m, dt, d0.v_dot);
  Eigen::Matrix<double, 7, kJacDirections + kAffineColumns> rhs;
  for (int i = 0; i < 7; ++i)
    for (int k = 0; k < kJacDirections; ++k) rhs(i, k) = r(i).d[k];
  rhs.middleCols<iu::n>(kJacDirections) = d0.G_F;
  rhs.rightCols<iu::n>() = d0.G_u;
  if (m.cfg.load_transfer) {  // F_fx, F_rx also move the loads (load_transfer.hpp): d Q_a / d F_z d F_z / d F_x
    const Vec7<double> through_loads = d0.G_Fz * d0.dFz_dFx;
    rhs.col(kJacDirections + 0) += through_loads;  // F_fx
    rhs.col(kJacDirections + 1) += through_loads;  // F_rx
  }
  solve_with_factor(d0.L, rhs);  // M^-1 [dr, G_F, G_u]

  out.A.setZero();
  out.B.setZero();
  out.A.block<7, ix::n>(ix::v0, 0) = rhs.leftCols<ix::n>();
  out.B.block<7, iu::n>(ix::v0, 0) = rhs.rightCols<iu::n>();
  for (int k = 0; k < kJacDirections; ++k) {
    for (int i = 0; i < 3; ++i) out.A(ix::psi + i, k) = dt.q_dot(iq::psi + i).d[k];  // dq/dt rows
    for (int i = 0; i < 4; ++i) out.A(ix::F_fx + i, k) = dt.F_dot(i).d[k];
  }
  for (int i = 0; i < 4; ++i) out.A(ix::F_fx + i, ix::F_fx + i) = -d0.relax(i);  // eq. (9): d F_dot / d F
  if (!m.cfg.load_transfer) return;
  for (int i = 0; i < 4; ++i)  // relax (F_ss(F_z) - F): the law at the tyre's load (i % 2: front, rear)
    for (int j = 0; j < 2; ++j) out.A(ix::F_fx + i, ix::F_fx + j) += d0.dFdot_dFz(i) * d0.dFz_dFx(i % 2);
}

}  // namespace moto
