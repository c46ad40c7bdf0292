// The drive torque that holds the realistic plant's straight running, in closed form from the
// plant's own resistance laws (docs/realistic_plant.md "Use"), and the rider's speed-integral
// start it gives: a settling that starts with the speed loop already wound up.
#pragma once

#include "moto/reference_sim/realistic_config.hpp"
#include "moto/reference_sim/realistic_params.hpp"
#include "moto/rider/scenario.hpp"

namespace moto::runs {

/// [N m] tau_D* holding the realistic plant (p, cfg) at speed V [m/s] straight upright on a level road:
///   tau_D* = R_r (D + f_f F_fz t_f + f_r F_rz t_r),  D = rho C_d A_v V^2 / 2,  F_fz + F_rz = m g - rho C_L A_v V^2 / 2,
/// t_k = tanh(V / v_s) (the smooth sign of the rolling-resistance moment, rim speed Omega R_P = V (1 + kappa)
/// taken as V). Derivation (docs/realistic_plant.md "Use"): in steady running the free front
/// wheel's spin balance gives F_fx = -f_f F_fz t_f (the moment -f F_z R_P t on the lever R_P of the
/// tyre force), the machine's F_fx + F_rx = D, the rear's tau_D = R_P,r (F_rx + f_r F_rz t_r); upright
/// the lever of the crown's lowest point is R_P = (R - r_c) + r_c = R whatever the carcass's
/// penetration, and the loads sum to the weight less the lift. Exact with f_f = f_r (then the split of
/// the loads, which the suspension's settling moves, does not enter); otherwise the split is the
/// design model's static one (VehicleParams' eq. (10) loads, the lift shared as the weight) and the
/// remainder is |f_f - f_r| R_r times the load transfer it misses. cfg.aero off: no drag nor lift;
/// cfg.rolling_resistance or cfg.slip_forces off: no rolling resistance.
double realistic_straight_drive_torque(const sim::RealisticParams& p, const sim::RealisticConfig& cfg, double V);

/// [N m] The rider's speed-integral start that holds the realistic plant at the scenario's speed from
/// the first instant: realistic_straight_drive_torque at s.speed less the rider's feed-forward
/// (rider::drive_feed_forward on the design model ModelConfig{}, as the plant's rider designs).
double realistic_speed_integral_start(const rider::Scenario& s, const sim::RealisticParams& p,
                                      const sim::RealisticConfig& cfg);

}  // namespace moto::runs
