// Nominal scale of each of the 14 states at a forward speed: the unit of "relative" in every
// comparison of two trajectories (engines' cross-check, the observer benchmark's relative errors).
#pragma once

#include "moto/estimator/state.hpp"
#include "moto/estimator/vehicle_params.hpp"

namespace moto {

/// At forward speed V [m/s] (> 0, else std::invalid_argument): 1 rad for the angles, V for v_x
/// and v_y, V / 1 m for the body rates, V / R for the wheel spin rates, the static loads of
/// eq. (10) (docs/model.md sec. 7) for the tyre forces.
State nominal_scales(const VehicleParams& p, double V);

}  // namespace moto
