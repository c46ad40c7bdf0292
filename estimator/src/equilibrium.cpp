#include "moto/estimator/equilibrium.hpp"

#include <Eigen/LU>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "moto/estimator/dynamics/jacobian.hpp"

namespace moto {

Linearization linearize(const VehicleParams& p, const ModelConfig& cfg, const State& X, const Input& u) {
  const Model model(p, cfg);
  JacobianData jd;
  Linearization L;
  compute_jacobians(model, jd, X, u, L);  // dynamics/jacobian.hpp
  return L;
}

Equilibrium straight_running_equilibrium(const VehicleParams& p, const ModelConfig& cfg, double V) {
  validate(cfg);
  if (!(V >= kMinEquilibriumSpeed * (1 - 1e-12) && V <= kMaxEquilibriumSpeed * (1 + 1e-12))) {
    std::ostringstream os;
    os << "equilibrium: speed " << V * 3.6 << " km/h is outside the allowed range " << kMinEquilibriumSpeed * 3.6
       << ".." << kMaxEquilibriumSpeed * 3.6 << " km/h";
    throw std::invalid_argument(os.str());
  }
  const StaticLoads loads = static_loads(p);
  const double drag = 0.5 * p.rho_air * p.C_d * p.A_v * V * V;
  // Initial guess: the closed forms of spec 7 with kappa_r from the linear slip stiffness.
  State X = State::Zero();
  X(ix::v_x) = V;
  X(ix::thf_dot) = V / p.front_wheel.radius;
  X(ix::thr_dot) = V / p.rear_wheel.radius;
  // Rolling resistance acts at the contact points (docs/model.md sec. 8.1): each wheel's spin
  // balance makes its slip force cancel it, F_x = f_r F_z, and the drive torque balances the drag.
  X(ix::F_fx) = p.front_wheel.rolling_resistance * loads.F_fz;
  X(ix::F_rx) = drag + p.rear_wheel.rolling_resistance * loads.F_rz;
  Input u = Input::Zero();
  u(iu::tau_D) = drag * p.rear_wheel.radius;

  // Unknowns and the residual rows they close (square 5x5 system).
  constexpr int kUnknownX[4] = {ix::thf_dot, ix::thr_dot, ix::F_fx, ix::F_rx};
  constexpr int kRows[5] = {ix::v_x, ix::thf_dot, ix::thr_dot, ix::F_fx, ix::F_rx};
  // Residual scales: accelerations against V per second, force rates against the static load per second.
  auto scale = [&](int row) { return row >= ix::F_fx ? loads.F_rz : (row == ix::v_x ? V : V / p.rear_wheel.radius); };

  Equilibrium eq;
  eq.speed = V;
  bool converged_once = false;
  for (int it = 0; it < 50; ++it) {
    const Linearization L = linearize(p, cfg, X, u);
    Eigen::Matrix<double, 5, 1> r;
    Eigen::Matrix<double, 5, 5> J;
    for (int i = 0; i < 5; ++i) {
      r(i) = L.h0(kRows[i]);
      for (int k = 0; k < 4; ++k) J(i, k) = L.A(kRows[i], kUnknownX[k]);
      J(i, 4) = L.B(kRows[i], iu::tau_D);
    }
    double worst = 0.0;
    for (int i = 0; i < ix::n; ++i) worst = std::max(worst, std::abs(L.h0(i)) / scale(i));
    eq.residual = worst;
    eq.iterations = it;
    // Converged when the scaled residual is at round-off level: h involves M^-1 (condition ~1e3)
    // and relaxation rates V/sigma ~1e3 1/s multiplying forces ~1e2..1e3 N, so ~1e-16 * 1e3 * 1e3.
    // One more Newton step after the bound is met takes the residual to round-off (quadratic convergence).
    if (worst < 1e-10 && it > 0 && (worst < 1e-13 || converged_once)) {
      eq.X = X;
      eq.u = u;
      return eq;
    }
    converged_once = worst < 1e-10;
    const Eigen::Matrix<double, 5, 1> dz = J.fullPivLu().solve(-r);
    for (int k = 0; k < 4; ++k) X(kUnknownX[k]) += dz(k);
    u(iu::tau_D) += dz(4);
    if (!X.allFinite() || !u.allFinite()) break;
  }
  std::ostringstream os;
  os << "equilibrium: Newton did not converge at " << V * 3.6 << " km/h (scaled residual " << eq.residual << ")";
  throw std::runtime_error(os.str());
}

}  // namespace moto
