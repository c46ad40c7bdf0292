// Shared declarations of the `realistic` plant: run-time switches, the mobilized bodies
// the force elements act on, and the derived suspension geometry. See docs/realistic_plant.md.
#pragma once

#include "Simbody.h"
#include "moto/estimator/model_config.hpp"
#include "moto/reference_sim/road_friction.hpp"

namespace moto::sim {

/// Run-time switches of the realistic plant (not vehicle data). The defaults are the full model.
struct RealisticConfig {
  ModelConfig model;            ///< tyre_law, combined_slip, v_min, brake_sign_speed as in `matched` (spec 5)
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

/// Mobilized bodies of the realistic plant (docs/realistic_plant.md, topology).
struct RealisticBodies {
  SimTK::MobilizedBodyIndex rear_body;       ///< G_r, Free on Ground
  SimTK::MobilizedBodyIndex front_assembly;  ///< G_f upper (handlebar, stanchions), Pin about the steering axis
  SimTK::MobilizedBodyIndex lower_fork;      ///< L_f, Slider along the steering axis (Weld when locked)
  SimTK::MobilizedBodyIndex front_wheel;     ///< R_f, Pin on L_f
  SimTK::MobilizedBodyIndex swing_arm;       ///< S, Pin on G_r at the pivot (Weld when locked)
  SimTK::MobilizedBodyIndex rear_wheel;      ///< R_r, Pin on S
};

/// Suspension geometry derived by the plant from the data and the eq. (10) loads.
struct SuspensionGeometry {
  double fork_sag = 0.0;       ///< [m] fork compression from top-out at the nominal position (static)
  double arm_sag = 0.0;        ///< [m] rear wheel travel from top-out at the nominal position (static)
  double fork_static_force = 0.0;  ///< [N] axial spring force at the nominal position
  double arm_static_force = 0.0;   ///< [N] equivalent wheel force at the nominal position
  SimTK::Vec3 p_GroPivot_Gr;    ///< [m] swing-arm pivot in the rear-body frame
};

}  // namespace moto::sim
