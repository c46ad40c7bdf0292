// Timed input actions of a scenario on top of the rider (tables `[[input]]`, docs/danger.md,
// "Scenario keys"): a brake grabbed, the throttle opened, the bars let go or forced. Each action
// starts when the machine has travelled to the road station v0 at_time (placed by distance, as the
// manoeuvres are, so it is where it would be after any settling run) and lasts `duration` seconds;
// it sets (or adds to) one input, with an optional linear ramp-in.
#pragma once

#include <vector>

#include "moto/estimator/simulate.hpp"  // InputPolicy
#include "moto/io/toml_reader.hpp"

namespace moto::rider {

struct InputEvent {
  int input = 0;          ///< iu index (tau, tau_D, tau_Bf, tau_Br)
  double station = 0.0;   ///< [m] the action starts when the travelled station reaches this (v0 at_time)
  double duration = 0.0;  ///< [s] how long it lasts from its start
  double value = 0.0;     ///< [N m] the input's value (or increment with add)
  double ramp = 0.0;      ///< [s] linear ramp from the rider's value to `value` (0: a step)
  bool add = false;       ///< true: value is added to the rider's input
};

/// Reads the `[[input]]` tables (keys input, at_time [s], duration [s], value [N m], ramp [s],
/// mode = "set" | "add"); speed [m/s] places them on the road. InputError naming the key.
std::vector<InputEvent> read_input_events(const io::TomlReader& root, double speed);

/// The policy with the events applied: the travelled station is x_0 + the path length of V's
/// successive sample positions (x_0 the x of the first call), the event clock starts at the first
/// call at which the station reaches the event's. Deterministic in the sequence of calls.
InputPolicy with_input_events(InputPolicy rider, const std::vector<InputEvent>& events);

}  // namespace moto::rider
