// Each CLI command registers itself on the app and runs from its callback. Commands report bad
// input by throwing (moto::InputError, std::invalid_argument, std::runtime_error); main() turns any
// exception into one line on stderr and a non-zero exit.
#pragma once

#include <CLI/CLI.hpp>

namespace moto::cli {

void register_vehicle(CLI::App& app);
void register_simulate(CLI::App& app);
void register_equilibrium(CLI::App& app);
void register_observability(CLI::App& app);
void register_design(CLI::App& app);
void register_modes(CLI::App& app);
void register_paper(CLI::App& app);
void register_estimate(CLI::App& app);
void register_campaign(CLI::App& app);
void register_observers(CLI::App& app);
#ifdef MOTO_HAVE_SIMBODY
void register_crosscheck(CLI::App& app);
void register_danger(CLI::App& app);
#endif

}  // namespace moto::cli
