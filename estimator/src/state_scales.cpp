#include "moto/estimator/state_scales.hpp"

#include <stdexcept>

#include "moto/estimator/jourdain.hpp"

namespace moto {

State nominal_scales(const VehicleParams& p, double V) {
  if (!(V > 0.0)) throw std::invalid_argument("nominal_scales: the speed must be positive");
  const StaticLoads L = static_loads(p);
  State s;
  s(ix::psi) = s(ix::phi) = s(ix::delta) = 1.0;                 // 1 rad
  s(ix::v_x) = s(ix::v_y) = V;                                   // forward speed
  s(ix::psi_dot) = s(ix::phi_dot) = s(ix::delta_dot) = V / 1.0;  // speed over 1 m [1/s]
  s(ix::thf_dot) = V / p.front_wheel.radius;                     // rolling spin rates
  s(ix::thr_dot) = V / p.rear_wheel.radius;
  s(ix::F_fx) = s(ix::F_fy) = L.F_fz;                            // static loads [N]
  s(ix::F_rx) = s(ix::F_ry) = L.F_rz;
  return s;
}

}  // namespace moto
