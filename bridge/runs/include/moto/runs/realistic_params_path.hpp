// The file the realistic plant's data of a run comes from (docs/realistic_plant.md): the one rule,
// used by realistic_params_for (realistic_plant.hpp) to load it and by the suite's and danger's
// input records (suite::scenario_inputs) to name and hash it. Simbody-free, so it is built with or
// without MOTO_WITH_SIMBODY.
#pragma once

#include <string>

#include "moto/rider/scenario.hpp"

namespace moto::runs {

/// The resolved path of the realistic data completing the scenario's vehicle.
/// `override_file` empty (RealisticSettings::realistic_params_file's default): the vehicle's own
/// companion, its [realistic] file key as resolved by the vehicle loader (VehicleParams::
/// realistic_file); moto::InputError naming the vehicle file and `realistic.file` when the vehicle
/// has none or it does not exist. Non-empty: that file; a relative path that does not exist from the
/// working directory is looked up from the scenario's vehicle file directory upwards
/// (moto::io::find_upwards), else returned as given (the loader then names it).
std::string realistic_params_path(const rider::Scenario& s, const std::string& override_file = "");

}  // namespace moto::runs
