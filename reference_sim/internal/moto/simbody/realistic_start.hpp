// Start condition of the realistic plant: the counterpart of initial_state.hpp's
// straight_running_start for the matched plant.
#pragma once

#include "moto/reference_sim/realistic_types.hpp"  // RealisticStart
#include "moto/simbody/realistic_plant.hpp"

namespace moto::sim {

/// Straight running at speed V on the realistic plant: the matched docs/model.md sec. 11 equilibrium (X, u) on
/// the settled pose (tyres compressed by the eq. (10) loads, suspension at static sag). Not an
/// exact equilibrium of the realistic plant (aero lift, rolling resistance, dynamic loads):
/// engines::RealisticRunOptions::settle_time settles it. V <= 0: at rest, zero inputs.
RealisticStart realistic_straight_start(const RealisticPlant& plant, double V);

}  // namespace moto::sim
