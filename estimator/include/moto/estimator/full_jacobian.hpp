// Exact Jacobian of the trajectory ODE d/dt [X; x; y] = full_derivative(Z, u) (jourdain.hpp), 16x16,
// for the stiff integrator (simulate.hpp, Integrator::rosenbrock):
//  - rows and columns 0..13: A = dh/dX of eq. (40c), exact (dynamics/jacobian.hpp);
//  - rows x, y: dq/dt = Tq(psi) v (docs/model.md sec. 2): in `body` x_dot = cos(psi) v_x - sin(psi) v_y,
//    y_dot = sin(psi) v_x + cos(psi) v_y; in `inertial` x_dot = v_x, y_dot = v_y;
//  - columns x, y: zero (the position of V enters nothing, docs/model.md sec. 2).
#pragma once

#include <Eigen/Core>

#include "moto/estimator/dynamics/jacobian.hpp"

namespace moto {

using FullJacobian = Eigen::Matrix<double, ifull::n, ifull::n>;  ///< d Z_dot / d Z, 16x16, units row/column

/// J = d full_derivative / dZ at Z (16) and u (4, held). Overwrites jd and J.
void full_jacobian(const Model& m, JacobianData& jd, const FullState& Z, const Input& u, FullJacobian& J);

}  // namespace moto
