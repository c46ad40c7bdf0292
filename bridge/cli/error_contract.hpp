// The CLI's error contract (README, "Errors and exit codes"), in one place so that it can be tested:
// every input or usage error is one line `moto <command>: <file or option>: <key>: <message>` on
// stderr and exit 2; anything the program did not expect (std::logic_error, bad_alloc, a non-standard
// exception) is one line `moto <command>: internal error: ...; please report it ...` and exit 3.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>
#include <ostream>
#include <string>

namespace moto::cli {

constexpr int kExitInput = 2;     ///< input or usage error
constexpr int kExitInternal = 3;  ///< internal error (a bug)

/// Runs `body` (parsing `app` and running its command) and maps what it throws onto the contract:
/// returns the exit code (0 when it returns normally or prints --help / --version on `out`) and
/// writes the one error line on `err`. `version` is quoted in the internal-error line.
int run_with_error_contract(const CLI::App& app, const std::function<void()>& body, const std::string& version,
                            std::ostream& out, std::ostream& err);

/// One line "moto <command>: <option>: <message>" for a CLI11 parse or usage error (the command
/// and the option are left out when the error has none), with newlines folded to spaces.
std::string usage_error_line(const CLI::App& app, const CLI::ParseError& e);

}  // namespace moto::cli
