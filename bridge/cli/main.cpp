// moto: command-line front end. `moto --help` lists the commands.
#include <CLI/CLI.hpp>
#include <exception>
#include <iostream>

#include "commands.hpp"

int main(int argc, char** argv) {
  CLI::App app{"moto — four-body motorcycle model (Jourdain), LQR observer and Simbody reference plant"};
  app.require_subcommand(1);
  app.failure_message(CLI::FailureMessage::simple);  // one line on stderr for usage errors
  moto::cli::register_vehicle(app);
  moto::cli::register_simulate(app);
  moto::cli::register_equilibrium(app);
  moto::cli::register_observability(app);
  moto::cli::register_design(app);
  moto::cli::register_modes(app);
  moto::cli::register_paper(app);
  moto::cli::register_estimate(app);
#ifdef MOTO_HAVE_SIMBODY
  moto::cli::register_crosscheck(app);
#endif
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);  // --help exits 0; usage errors print one message and exit non-zero
  } catch (const std::exception& e) {
    std::cerr << "moto: error: " << e.what() << "\n";
    return 2;
  }
  return 0;
}
