// Shared model options (model_options.hpp).
#include "model_options.hpp"

#include <stdexcept>

namespace moto::cli {

void add_model_options(CLI::App& cmd, ModelConfig& cfg) {
  cmd.add_option_function<std::string>(
         "--profile",
         [&cfg](const std::string& v) {
           cfg.profile = parse_force_profile(v);
           cfg.combined_slip = cfg.profile == ForceProfile::corrected;  // as ModelConfig::paper()
         },
         "Applied-force profile: corrected | paper (docs/model.md sec. 6)")
      ->check(CLI::IsMember({"corrected", "paper"}))
      ->default_str(to_string(cfg.profile));
  cmd.add_option_function<std::string>(
         "--contact", [&cfg](const std::string& v) { cfg.contact = parse_contact_geometry(v); },
         "Contact-point geometry: exact | paper (docs/model.md sec. 8.1)")
      ->check(CLI::IsMember({"exact", "paper"}))
      ->default_str(to_string(cfg.contact));
  cmd.add_option_function<std::string>(
         "--tyre-law", [&cfg](const std::string& v) { cfg.tyre_law = parse_tyre_law(v); },
         "Steady-state tyre law: mfmc | linear (docs/model.md sec. 8.4)")
      ->check(CLI::IsMember({"mfmc", "linear"}))
      ->default_str(to_string(cfg.tyre_law));
}

void require_plant_model(const ModelConfig& cfg, const std::string& command) {
  const ModelConfig plant;
  if (cfg.profile != plant.profile)
    throw std::invalid_argument(command + ": --profile " + to_string(cfg.profile) + ": the Simbody plant models only " +
                                to_string(plant.profile));
  if (cfg.contact != plant.contact)
    throw std::invalid_argument(command + ": --contact " + to_string(cfg.contact) + ": the Simbody plant models only " +
                                to_string(plant.contact));
  if (cfg.tyre_law != plant.tyre_law)
    throw std::invalid_argument(command + ": --tyre-law " + to_string(cfg.tyre_law) +
                                ": the matched plant of the trajectory check runs only " + to_string(plant.tyre_law));
}

std::string model_summary(const ModelConfig& cfg) {
  return std::string("profile ") + to_string(cfg.profile) + ", contact " + to_string(cfg.contact) + ", tyre law " +
         to_string(cfg.tyre_law);
}

}  // namespace moto::cli
