// The CLI's error contract (error_contract.hpp).
#include "error_contract.hpp"

#include <algorithm>
#include <cctype>
#include <exception>
#include <filesystem>
#include <stdexcept>
#include <vector>

namespace moto::cli {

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

// "moto <command>" of the subcommand being run ("moto" before one is known).
std::string command_of(const CLI::App& app) {
  const std::vector<CLI::App*> sub = app.get_subcommands();  // the parsed ones
  return sub.empty() ? "moto" : "moto " + sub.front()->get_name();
}

std::string one_line(std::string text) {
  for (char& c : text)
    if (c == '\n' || c == '\r') c = ' ';
  return text;
}

int internal_error(const CLI::App& app, const std::string& what, const std::string& version, std::ostream& err) {
  err << command_of(app) << ": internal error: " << one_line(what)
      << "; please report it with the command line, the input files and `moto --version` (" << version << ")\n";
  return kExitInternal;
}

int input_error(const CLI::App& app, const std::string& what, std::ostream& err) {
  err << command_of(app) << ": " << one_line(what) << "\n";
  return kExitInput;
}
}  // namespace

std::string usage_error_line(const CLI::App& app, const CLI::ParseError& e) {
  std::string msg = one_line(e.what());
  const std::string option = option_in(msg);
  if (!option.empty() && msg.rfind(option + ": ", 0) == 0) msg.erase(0, option.size() + 2);  // "--x: bad value"
  else if (!option.empty() && msg.rfind(option + " ", 0) == 0) msg.erase(0, option.size() + 1);  // "--x is required"
  std::string line = command_of(app);
  if (!option.empty()) line += ": " + option;
  return line + ": " + msg;
}

int run_with_error_contract(const CLI::App& app, const std::function<void()>& body, const std::string& version,
                            std::ostream& out, std::ostream& err) {
  try {
    body();
  } catch (const CLI::Success& e) {
    return app.exit(e, out, err);  // --help, --version: the text, exit 0
  } catch (const CLI::RuntimeError& e) {
    return e.get_exit_code();  // a command that printed its own one-line error (moto estimate)
  } catch (const CLI::ParseError& e) {
    err << usage_error_line(app, e) << "\n";  // usage errors: one line, exit 2 like input errors
    return kExitInput;
  } catch (const std::filesystem::filesystem_error& e) {
    // A path the user gave that the file system refused: the path and the system's reason, without
    // the library's "filesystem error: " wording.
    return input_error(app, e.path1().string() + ": " + e.code().message(), err);
  } catch (const std::invalid_argument& e) {
    return input_error(app, e.what(), err);  // InputError derives from runtime_error: next clause
  } catch (const std::runtime_error& e) {
    return input_error(app, e.what(), err);  // InputError, solver refusals, integrator failures (inputs it cannot run)
  } catch (const std::exception& e) {
    return internal_error(app, e.what(), version, err);  // logic_error, bad_alloc, ...: a bug
  } catch (...) {
    return internal_error(app, "unknown exception", version, err);
  }
  return 0;
}

}  // namespace moto::cli
