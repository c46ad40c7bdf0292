// Suspension state of the realistic plant at one state, as RealisticPlant::suspension reports it.
// The force element (private to reference_sim: src/realistic_suspension_element.hpp) applies the
// fork and swing-arm springs, dampers, preload and travel stops as mobility forces of the fork
// Slider and the swing-arm Pin:
//   fork:  x = q_fork + fork_sag (compression from top-out, q_fork = slider coordinate, 0 at the
//          nominal position), extension force F = preload + k x + stops + c x_dot; mobility force -F.
//   arm:   w = L alpha + arm_sag (wheel travel from top-out, alpha = pin angle, + = wheel up),
//          F = preload + k w + stops + c w_dot at the wheel; mobility torque -F L.
//   stops: k_stop x for x < 0 and k_stop (x - travel) for x > travel (same at the wheel for w).
// Potential energy: preload x + k x^2/2 + stop energies (zero at top-out). With
// RealisticConfig::suspension = false the mobilizers are Welds and this element does nothing.
#pragma once

#include "Simbody.h"

namespace moto::sim {

struct SuspensionSample {
  double fork_travel = 0, fork_rate = 0, fork_force = 0;  ///< [m], [m/s], [N] (extension force)
  double arm_travel = 0, arm_rate = 0, arm_force = 0;     ///< [m], [m/s], [N] at the wheel
  double spring_energy = 0;                               ///< [J] springs and stops
};

}  // namespace moto::sim
