// Normal-load estimates F_fz, F_rz from an observer's estimate (docs/observer.md sec. 12):
// quasi-static longitudinal load transfer of the whole machine, pitch-free, from the estimated
// longitudinal force balance, the lean, drag and (if the vehicle has it) aerodynamic lift.
#pragma once

#include <Eigen/Core>

#include "moto/estimator/state.hpp"
#include "moto/estimator/vehicle_params.hpp"

namespace moto::obs {

/// Aerodynamic data beyond the vehicle file (the model has drag at G_r and no lift): lift and
/// the point the aerodynamic force acts at. Defaults: no lift, drag at G_r (the model's).
struct AeroLoadParams {
  double lift_area = 0.0;  ///< [m^2] C_L A_v: lift = 0.5 rho_air C_L A_v v_x^2, up
  double x_cp = 0.0;       ///< [m] centre of pressure ahead of V at upright
  double h_cp = -1.0;      ///< [m] its height above the road; < 0: the model's drag point G_r (h)
};

struct NormalLoads {
  double F_fz = 0.0;  ///< [N] front normal load
  double F_rz = 0.0;  ///< [N] rear normal load
  double a_x = 0.0;   ///< [m/s^2] longitudinal acceleration of the machine used
};

/// X_hat: 14 states (eq. (3e) order); resistance_moment [N m]: sum d_k R_k of the augmented
/// resistance states, each a moment -d_k R_k on its wheel (obs::resistance_moment, augmentation.hpp;
/// 0 without them); their moments and the vehicle file's own rolling-resistance moments
/// (static_rolling_couple, load_transfer.hpp) enter as a couple on the machine, the ground forces
/// being the tyre states (docs/observer.md sec. 12).
NormalLoads estimate_normal_loads(const VehicleParams& p, const State& X_hat, double resistance_moment,
                                  const AeroLoadParams& aero = {});

}  // namespace moto::obs
