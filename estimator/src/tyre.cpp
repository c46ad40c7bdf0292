#include "moto/estimator/tyre.hpp"

#include "moto/estimator/dual.hpp"

namespace moto {

SlipStiffness mfmc_slip_stiffness(const MfmcCoeffs& p, double Fz) {
  // Exact derivatives at zero slip by forward-mode AD (docs/model.md sec. 5: no finite differences).
  using D = Dual<double, 1>;
  const D k = D::variable(0.0, 0);
  const D b = D::variable(0.0, 0);
  const D g = D::variable(0.0, 0);
  const D zero(0.0);
  SlipStiffness s{};
  s.Kx = mfmc_fx0<D>(p, D(Fz), k).d[0];
  s.Ky = mfmc_fy0<D>(p, D(Fz), b, zero).d[0];
  s.Kg = mfmc_fy0<D>(p, D(Fz), zero, g).d[0];
  return s;
}

}  // namespace moto
