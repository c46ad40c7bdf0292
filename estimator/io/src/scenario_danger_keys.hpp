// Private to moto::estimator_io: the danger-library tables of a scenario file (docs/danger.md,
// "Scenario keys"), read by scenario_loader.cpp.
#pragma once

#include <vector>

#include "moto/io/scenario_spec.hpp"
#include "moto/io/toml_reader.hpp"

namespace moto::io {

/// Reads the optional `[road]` table (keys friction, transition_m, [[road.patch]] start_m, end_m,
/// friction) of `root`; absent: the nominal road. InputError naming the key on a bad value.
RoadSpec read_road(const TomlReader& root);

/// Reads the `[[input]]` tables (keys input, at_time [s], duration [s], value [N m], ramp [s],
/// mode = "set" | "add"); speed [m/s] places them on the road. InputError naming the key.
std::vector<InputEvent> read_input_events(const TomlReader& root, double speed);

/// The turn's optional `entry_duration` [s] (default 0, a curvature step): the clothoid length
/// v0 entry_duration must not exceed 2 radius (a clothoid turning at most 1 rad). InputError naming the key.
double read_turn_entry_duration(const TomlReader& manoeuvre, double speed, double radius);

/// The slalom's keys of `[manoeuvre]` (offset [m], start_time [s], period [s]). Refuses a
/// peak lateral acceleration |offset| (10/sqrt 3) (2/period)^2 beyond g tan(max_lean). InputError naming the key.
SlalomSpec read_slalom(const TomlReader& manoeuvre, double max_lean);

/// Reads the optional `[danger]` table (keys expect, split, description).
DangerSpec read_danger(const TomlReader& root);

}  // namespace moto::io
