// Normal-load estimates (docs/observer.md sec. 12). See normal_loads.hpp.
#include "moto/estimator/observer/normal_loads.hpp"

#include <cmath>

#include "moto/estimator/dynamics/load_transfer.hpp"

namespace moto::obs {

NormalLoads estimate_normal_loads(const VehicleParams& p, const State& X_hat, double resistance_moment,
                                  const AeroLoadParams& aero) {
  const StaticLoads s = static_loads(p);  // m, l_m, h_m of eq. (10)
  const double w = p.l_f + p.l_r;         // [m] wheelbase
  const double v = X_hat(ix::v_x), c_phi = std::cos(X_hat(ix::phi));
  const double q = 0.5 * p.rho_air * v * v;                  // [Pa] dynamic pressure
  const double drag = q * p.C_d * p.A_v * (v < 0 ? -1.0 : 1.0);  // [N] backwards
  const double lift = q * aero.lift_area;                    // [N] up
  const double h_cp = aero.h_cp < 0.0 ? p.h : aero.h_cp;
  // The rolling-resistance moments at the static loads (docs/model.md sec. 8.6, rolling resistance)
  // and those of the resistance states, -d_k R_k on each wheel: a couple on the machine.
  const double couple =
      static_rolling_couple<double>(p, s, X_hat(ix::thf_dot), X_hat(ix::thr_dot)) - resistance_moment;  // [N m]
  // Longitudinal balance of the machine: the ground forces are the tyre states (the resistances are
  // moments on the wheels, whose slip forces they load), less the drag.
  NormalLoads L;
  L.a_x = (X_hat(ix::F_fx) + X_hat(ix::F_rx) - drag) / s.m;
  // Moments about the rear contact point (d'Alembert, no pitch; load_transfer.hpp); heights shrink by cos(phi) with lean.
  L.F_fz = quasi_static_front_load<double>(s, p.g, p.l_r, w, L.a_x, c_phi, drag, h_cp, lift, aero.x_cp, couple);
  L.F_rz = s.m * p.g - lift - L.F_fz;
  return L;
}

}  // namespace moto::obs
