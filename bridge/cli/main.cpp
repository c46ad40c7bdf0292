// moto: command-line front end. `moto --help` lists the commands.
#include <CLI/CLI.hpp>
#include <iostream>
#include <string>

#include "commands.hpp"
#include "error_contract.hpp"

int main(int argc, char** argv) {
  CLI::App app{"moto — four-body motorcycle model (Jourdain), LQR observer and Simbody reference plant"};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string("moto ") + MOTO_VERSION);  // project(moto VERSION ...)
  // Every option's default is shown in --help (the commands below inherit this setting).
  app.option_defaults()->always_capture_default();
  moto::cli::register_vehicle(app);
  moto::cli::register_simulate(app);
  moto::cli::register_equilibrium(app);
  moto::cli::register_observability(app);
  moto::cli::register_design(app);
  moto::cli::register_modes(app);
  moto::cli::register_paper(app);
  moto::cli::register_estimate(app);
  moto::cli::register_campaign(app);
  moto::cli::register_observers(app);
#ifdef MOTO_HAVE_SIMBODY
  moto::cli::register_crosscheck(app);
  moto::cli::register_danger(app);
#endif
  // A required option has no default to show (its initial value is a placeholder).
  for (CLI::App* cmd : app.get_subcommands([](CLI::App*) { return true; }))
    for (CLI::Option* o : cmd->get_options([](CLI::Option* opt) { return opt->get_required(); })) o->default_str("");
  // The error contract (README, "Errors and exit codes"; error_contract.hpp): exit 0, 2 or 3.
  return moto::cli::run_with_error_contract(app, [&] { app.parse(argc, argv); }, MOTO_VERSION, std::cout, std::cerr);
}
