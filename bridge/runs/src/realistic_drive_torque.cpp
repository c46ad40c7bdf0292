// The realistic plant's straight-running drive torque in closed form (realistic_drive_torque.hpp).
#include "moto/runs/realistic_drive_torque.hpp"

#include <cmath>

#include "moto/estimator/dynamics/model.hpp"  // static_loads: the design model's eq. (10) loads
#include "moto/rider/rider.hpp"

namespace moto::runs {

double realistic_straight_drive_torque(const sim::RealisticParams& p, const sim::RealisticConfig& cfg, double V) {
  const VehicleParams& v = p.vehicle;
  const double q = cfg.aero ? 0.5 * v.rho_air * v.A_v * V * V : 0.0;  // [N / unit coefficient] dynamic pressure x area
  const double drag = q * v.C_d, lift = q * p.C_L;                     // [N] (realistic_actuator_element: at Gro's speed)
  // Loads: they sum to m g - L (no vertical acceleration); split as the static eq. (10) loads, which
  // enters only through f_f != f_r (realistic_drive_torque.hpp).
  const StaticLoads s = static_loads(v);
  const double share_f = s.F_fz / (s.F_fz + s.F_rz);         // [-]
  const double load = s.m * v.g - lift;                        // [N] F_fz + F_rz
  const bool rolling = cfg.rolling_resistance && cfg.slip_forces;
  const double sign = std::tanh(V / p.rolling_sign_speed);     // [-] smooth sign at the rim speed V
  const double f_f = rolling ? p.front_tyre.rolling_resistance : 0.0, f_r = rolling ? p.rear_tyre.rolling_resistance : 0.0;
  // docs/realistic_plant.md "Use": tau_D* = R_r (D + f_f F_fz t + f_r F_rz t).
  return v.rear_wheel.radius * (drag + (f_f * share_f + f_r * (1.0 - share_f)) * load * sign);
}

double realistic_speed_integral_start(const rider::Scenario& s, const sim::RealisticParams& p,
                                      const sim::RealisticConfig& cfg) {
  return realistic_straight_drive_torque(p, cfg, s.speed) - rider::drive_feed_forward(s.vehicle, ModelConfig{}, s.speed);
}

}  // namespace moto::runs
