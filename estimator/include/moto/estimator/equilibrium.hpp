// Straight-running equilibrium (paper sec. 4, docs/model.md sec. 11) and the exact linearization
// A = dh/dX, B = dh/du (docs/model.md sec. 12), by the fast exact Jacobian of dynamics/jacobian.hpp.
#pragma once

#include "moto/estimator/jourdain.hpp"

namespace moto {

/// Exact Jacobians of h at (X, u): A 14x14 [1/s and mixed units], B 14x4.
struct Linearization {
  Eigen::Matrix<double, ix::n, ix::n> A;
  Eigen::Matrix<double, ix::n, iu::n> B;
  State h0;  ///< h(X, u) at the linearization point
};
Linearization linearize(const VehicleParams& p, const ModelConfig& cfg, const State& X, const Input& u);

struct Equilibrium {
  double speed = 0.0;       ///< [m/s] forward speed v_x*
  State X;                  ///< X*, eq. (3e) order
  Input u;                  ///< u* = [0, tau_D*, 0, 0]
  double residual = 0.0;    ///< max_i |h_i(X*, u*)| / scale_i; scales per 1 s: V for v_x_dot, V/R_r for the other
                            ///< speed rows, the static rear load F_rz for the force rates
  int iterations = 0;       ///< Newton iterations used
  double floor_ratio = 0.0; ///< max_i |h_i| / floor_i, floor_i = c eps (sum_k |A_ik||X_k| + sum_j |B_ij||u_j|), the
                            ///< row's rounding floor (docs/model.md sec. 11); <= 1 means converged to round-off
  bool stagnated = false;   ///< accepted because the Newton step fell within a few ulp after the residual fell
};

/// Allowed speed range of the solver [m/s]: 10..250 km/h.
constexpr double kMinEquilibriumSpeed = 10.0 / 3.6;
constexpr double kMaxEquilibriumSpeed = 250.0 / 3.6;

/// Newton on h = 0 for the unknowns (theta_f_dot, theta_r_dot, F_fx, F_rx, tau_D) at phi = delta =
/// psi = v_y = 0 and forward speed V (docs/model.md sec. 11). Converged when the scaled residual is
/// below 1e-10 (twice) or 1e-13, or every row is within its rounding floor, or the Newton step
/// stagnates within a few ulp after the residual fell (scale-aware: any sane vehicle, stiff tyres and
/// short relaxation lengths included). Throws std::invalid_argument for V outside the range and
/// std::runtime_error if Newton does not converge: the message names the vehicle file, the speed,
/// the worst row with its residual and rounding floor, and a physical hint.
Equilibrium straight_running_equilibrium(const VehicleParams& p, const ModelConfig& cfg, double speed);

}  // namespace moto
