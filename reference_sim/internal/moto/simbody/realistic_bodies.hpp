// Mobilized bodies of the `realistic` plant the force elements act on, and the suspension geometry
// the plant derives from the data (docs/realistic_plant.md). Private to reference_sim (Simbody types).
#pragma once

#include "Simbody.h"
#include "moto/reference_sim/realistic_config.hpp"

namespace moto::sim {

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
