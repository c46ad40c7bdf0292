// Run-time switches of the `realistic` plant (docs/realistic_plant.md). Free of Simbody types: the
// mobilized bodies and the derived suspension geometry are in the private moto/simbody/realistic_bodies.hpp.
#pragma once

#include "moto/estimator/model_config.hpp"
#include "moto/reference_sim/road_friction.hpp"

namespace moto::sim {

/// Run-time switches of the realistic plant (not vehicle data). The defaults are the full model.
struct RealisticConfig {
  ModelConfig model;            ///< tyre_law, combined_slip, v_min, brake_sign_speed as in `matched` (docs/model.md sec. 8)
  bool suspension = true;       ///< false: fork and swing arm welded at the nominal (static-sag) position
  bool slip_forces = true;      ///< false: frictionless floor (no longitudinal/lateral tyre forces)
  bool rolling_resistance = true;
  bool damping = true;          ///< tyre radial damping, suspension damping and the steering damper
  bool aero = true;             ///< drag and lift at the centre of pressure
  /// [N] below this normal load the MF-MC law is evaluated at this load and scaled by F_z/F_z,min,
  /// so the force vanishes with the load (MF-MC divides by D = mu F_z).
  double law_min_load = 10.0;
  /// true: the MF-MC law gets the eq. (10) static loads instead of the penetration loads (the
  /// normal forces applied to the wheels stay dynamic). Only for the convergence check against
  /// `matched`, whose law uses eq. (10); the realistic default is false (dynamic loads).
  bool static_law_loads = false;
  RoadFriction road;  ///< friction factor lambda_mu of the road under each tyre (default: 1 everywhere)
};

}  // namespace moto::sim
