// Initial conditions for plant runs: straight running at speed V (docs/model.md sec. 11).
#pragma once

#include "moto/estimator/model_config.hpp"
#include "moto/estimator/state.hpp"
#include "moto/estimator/vehicle_params.hpp"

namespace moto::sim {

struct StartCondition {
  FullState Z;  ///< [X*; x = 0; y = 0]
  Input u;      ///< u* = [0, tau_D*, 0, 0]
};

/// Straight running at forward speed V [m/s]: phi = delta = psi = v_y = 0, rates 0, theta_f_dot
/// = V/R_f, and theta_r_dot, F_rx, tau_D from the Jourdain equilibrium (docs/model.md sec. 11, Newton on h = 0;
/// the plant agrees with it to round-off, see plant_equilibrium_test). Throws what
/// moto::straight_running_equilibrium throws (V outside 10..250 km/h, no convergence).
StartCondition straight_running_start(const VehicleParams& p, const ModelConfig& cfg, double V);

}  // namespace moto::sim
