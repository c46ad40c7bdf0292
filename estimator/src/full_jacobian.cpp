// Exact Jacobian of the trajectory ODE (full_jacobian.hpp).
#include "moto/estimator/full_jacobian.hpp"

#include <cmath>

namespace moto {

void full_jacobian(const Model& m, JacobianData& jd, const FullState& Z, const Input& u, FullJacobian& J) {
  Linearization lin;
  compute_jacobians(m, jd, Z.head<ix::n>(), u, lin);  // A = dh/dX, eq. (40c)
  J.setZero();
  J.topLeftCorner<ix::n, ix::n>() = lin.A;
  // Position rows, dq/dt = Tq(psi) v (docs/model.md sec. 2).
  const double v_x = Z(ix::v_x), v_y = Z(ix::v_y);
  if (m.cfg.formulation == Formulation::body) {
    const double c = std::cos(Z(ix::psi)), s = std::sin(Z(ix::psi));
    J(ifull::x, ix::psi) = -s * v_x - c * v_y;  // d(c v_x - s v_y)/d psi
    J(ifull::x, ix::v_x) = c;
    J(ifull::x, ix::v_y) = -s;
    J(ifull::y, ix::psi) = c * v_x - s * v_y;  // d(s v_x + c v_y)/d psi
    J(ifull::y, ix::v_x) = s;
    J(ifull::y, ix::v_y) = c;
  } else {
    J(ifull::x, ix::v_x) = 1.0;
    J(ifull::y, ix::v_y) = 1.0;
  }
}

}  // namespace moto
