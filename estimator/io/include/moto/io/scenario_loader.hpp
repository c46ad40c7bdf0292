// Scenario files (TOML, format in docs/scenario_file.md and docs/danger.md, "Scenario keys") into
// the plain ScenarioSpec (scenario_spec.hpp). moto::rider::load_scenario wraps these.
#pragma once

#include <string>

#include "moto/io/scenario_spec.hpp"

namespace moto::io {

/// Load and validate a scenario. Relative paths (vehicle, replay file) are looked up in the
/// scenario's directory, then in each parent directory in turn (so "data/vehicles/x.toml" works
/// from anywhere below the repository root). Throws moto::InputError naming the file and key on the
/// first problem (unknown/missing key, wrong type, out of range, bad manoeuvre type, file not found,
/// implausible manoeuvre); errors inside the vehicle or replay file name that file.
ScenarioSpec load_scenario_spec(const std::string& path);
/// As load_scenario_spec from text; relative paths are resolved from base_dir.
ScenarioSpec load_scenario_spec_from_string(const std::string& text, const std::string& source_name,
                                            const std::string& base_dir);

}  // namespace moto::io
