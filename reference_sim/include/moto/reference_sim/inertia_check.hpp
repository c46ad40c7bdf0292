// Guard run before any data reaches Simbody: the four inertia tensors must be rigid-body inertias
// (docs/model.md sec. 16, docs/simbody.md). Table 1's literal wheels diag(0, J, 0) break the triangle inequality and would make
// Simbody abort deep inside MassProperties; we refuse them here with a message naming the body.
#pragma once

#include <Eigen/Core>
#include <string>

#include "moto/estimator/vehicle_params.hpp"

namespace moto::sim {

/// Why one inertia tensor (tensor elements about the CoM, body axes, [kg m^2]) is not a rigid-body
/// inertia; empty when it is one (decision by moto::is_rigid_body_inertia, docs/simbody.md).
std::string explain_inertia_defect(const Eigen::Matrix3d& I_Bcm_B);

/// Throws std::runtime_error naming the first offending body (G_r, R_r, G_f, R_f), its tensor, the
/// violated condition and the remedy (thin-disc wheels diag(J/2, J, J/2), docs/model.md sec. 16), or a
/// non-positive mass. Called by both plants' constructors before Simbody sees the data.
void require_simbody_compatible(const VehicleParams& p);

/// Throws std::invalid_argument, one line naming the vehicle, its file, the key (front_wheel. or
/// rear_wheel.crown_radius), its value and the allowed range [0, radius), when a wheel's crown radius
/// r_c [m] is outside it (NaN included; docs/model.md sec. 8.1). Called by the matched plant's constructor.
void require_crowns_in_range(const VehicleParams& p);

/// Throws std::runtime_error, one line naming the vehicle, its file, the key (front_wheel. or
/// rear_wheel.crown_radius) and its value, when a wheel of p has a non-zero crown radius: the
/// realistic plant's tyres come from its own file (docs/realistic_plant.md) and would silently drop
/// it. Called by the realistic plant's constructor; the matched plant honours crowns.
void require_no_vehicle_crown(const VehicleParams& p);

}  // namespace moto::sim
