// The model options of every command that builds a Jourdain model: --profile, --contact,
// --tyre-law (docs/model.md sec. 6, 8.1, 8.4), registered by one helper so that every command
// has the same names, choices, defaults and help (README, "Commands").
#pragma once

#include <CLI/CLI.hpp>
#include <string>

#include "moto/estimator/model_config.hpp"

namespace moto::cli {

/// Adds --profile corrected|paper, --contact exact|paper, --tyre-law mfmc|linear to `cmd`, each
/// writing `cfg` when given (defaults: ModelConfig's, shown in --help). The combined-slip switch
/// follows the profile (on with corrected, off with paper, as ModelConfig::paper()). `cfg` must
/// outlive the parse (a member of the command's shared argument struct).
void add_model_options(CLI::App& cmd, ModelConfig& cfg);

/// The Simbody plants model the corrected profile with exact contact and the MF-MC law only:
/// throws std::invalid_argument naming the option otherwise (`command` prefixes the message).
void require_plant_model(const ModelConfig& cfg, const std::string& command);

/// "profile corrected, contact exact, tyre law mfmc": the configuration for a report line.
std::string model_summary(const ModelConfig& cfg);

}  // namespace moto::cli
