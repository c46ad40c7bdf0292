// moto: command-line front end. `moto --help` lists the commands.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <cctype>
#include <exception>
#include <filesystem>
#include <stdexcept>
#include <iostream>
#include <string>
#include <vector>

#include "commands.hpp"

namespace {

// The option a CLI11 message is about: its first word that looks like an option name
// ("--speed", "-o"), without trailing punctuation; empty when the message names none.
std::string option_in(const std::string& msg) {
  std::size_t pos = 0;
  while (pos < msg.size()) {
    const std::size_t end = std::min(msg.find(' ', pos), msg.size());
    std::string word = msg.substr(pos, end - pos);
    while (!word.empty() && (word.back() == ':' || word.back() == ',' || word.back() == '.')) word.pop_back();
    const std::size_t dashes = word.rfind("--", 0) == 0 ? 2 : (word.rfind('-', 0) == 0 ? 1 : 0);
    if (dashes > 0 && word.size() > dashes && std::isalpha(static_cast<unsigned char>(word[dashes]))) return word;
    pos = end + 1;
  }
  return "";
}

// One line "moto <command>: <option>: <message>" for a CLI11 parse or usage error (the command
// and the option are left out when the error has none), with newlines folded to spaces.
std::string usage_error_line(const CLI::App& app, const CLI::ParseError& e) {
  std::string msg = e.what();
  for (char& c : msg)
    if (c == '\n') c = ' ';
  const std::string option = option_in(msg);
  if (!option.empty() && msg.rfind(option + ": ", 0) == 0) msg.erase(0, option.size() + 2);  // "--x: bad value"
  else if (!option.empty() && msg.rfind(option + " ", 0) == 0) msg.erase(0, option.size() + 1);  // "--x is required"
  std::string line = "moto";
  const std::vector<CLI::App*> sub = app.get_subcommands();
  if (!sub.empty()) line += " " + sub.front()->get_name();
  if (!option.empty()) line += ": " + option;
  return line + ": " + msg;
}

// "moto <command>" of the subcommand being run ("moto" before one is known).
std::string command_of(const CLI::App& app) {
  const std::vector<CLI::App*> sub = app.get_subcommands();
  return sub.empty() ? "moto" : "moto " + sub.front()->get_name();
}

// The error contract (README, "Errors and exit codes"): every input error is one line
// `moto <command>: <file or option>: <key>: <message>` and exit 2; anything the program did not
// expect is an internal error, exit 3, with what to report.
constexpr int kExitInput = 2;
constexpr int kExitInternal = 3;

int internal_error(const CLI::App& app, const std::string& what) {
  std::string line = what;
  for (char& c : line)
    if (c == '\n' || c == '\r') c = ' ';
  std::cerr << command_of(app) << ": internal error: " << line << "; please report it with the command line, the input files and `moto --version` ("
            << MOTO_VERSION << ")\n";
  return kExitInternal;
}

int input_error(const CLI::App& app, std::string what) {
  for (char& c : what)
    if (c == '\n' || c == '\r') c = ' ';
  std::cerr << command_of(app) << ": " << what << "\n";
  return kExitInput;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"moto — four-body motorcycle model (Jourdain), LQR observer and Simbody reference plant"};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string("moto ") + MOTO_VERSION);  // project(moto VERSION ...)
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
  try {
    app.parse(argc, argv);
  } catch (const CLI::Success& e) {
    return app.exit(e);  // --help: the help text, exit 0
  } catch (const CLI::RuntimeError& e) {
    return e.get_exit_code();  // a command that printed its own one-line error (moto estimate)
  } catch (const CLI::ParseError& e) {
    std::cerr << usage_error_line(app, e) << "\n";  // usage errors: one line, exit 2 like input errors
    return kExitInput;
  } catch (const std::filesystem::filesystem_error& e) {
    // A path the user gave that the file system refused: the path and the system's reason, without
    // the library's "filesystem error: " wording.
    return input_error(app, e.path1().string() + ": " + e.code().message());
  } catch (const std::invalid_argument& e) {
    return input_error(app, e.what());  // InputError derives from runtime_error: next clause
  } catch (const std::runtime_error& e) {
    return input_error(app, e.what());  // InputError, solver refusals, integrator failures (inputs it cannot run)
  } catch (const std::exception& e) {
    return internal_error(app, e.what());  // logic_error, bad_alloc, ...: a bug
  } catch (...) {
    return internal_error(app, "unknown exception");
  }
  return 0;
}
