// Timed input actions of a scenario on top of the rider (tables `[[input]]`, docs/danger.md,
// "Scenario keys"): a brake grabbed, the throttle opened, the bars let go or forced. Each action
// starts when the machine has travelled to the road station v0 at_time (placed by distance, as the
// manoeuvres are, so it is where it would be after any settling run) and lasts `duration` seconds;
// it sets (or adds to) one input, with an optional linear ramp-in.
#pragma once

#include <vector>

#include "moto/estimator/simulate.hpp"  // InputPolicy
#include "moto/io/scenario_spec.hpp"

namespace moto::rider {

// Plain data on the io layer (moto/io/scenario_spec.hpp; read by moto/io/scenario_loader.hpp).
using io::InputEvent;

/// The policy with the events applied: the travelled station is x_0 + the path length of V's
/// successive sample positions (x_0 the x of the first call), the event clock starts at the first
/// call at which the station reaches the event's. Deterministic in the sequence of calls.
InputPolicy with_input_events(InputPolicy rider, const std::vector<InputEvent>& events);

}  // namespace moto::rider
