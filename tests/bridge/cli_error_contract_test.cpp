// Unit test of the CLI's one error contract (bridge/cli/error_contract.cpp, README "Errors and
// exit codes"): what a command throws maps to exit 2 (input / usage, one line naming the command)
// or exit 3 (internal error, one line with "internal error" and what to report). Exit 3 cannot be
// reached from the shipped CLI without a bug, so it is tested here on the mapping function itself.
#define BOOST_TEST_MODULE cli_error_contract_test
#include <boost/test/unit_test.hpp>

#include <filesystem>
#include <new>
#include <sstream>
#include <stdexcept>
#include <string>
#include <system_error>

#include "error_contract.hpp"
#include "moto/io/input_error.hpp"

using moto::cli::kExitInput;
using moto::cli::kExitInternal;

namespace {
struct Outcome {
  int rc;
  std::string out, err;
};
/// An app with one subcommand `simulate` (option --speed-kph, a number) whose callback throws
/// what `thrower` throws; runs `moto <args...>` through the contract.
Outcome run(const std::vector<std::string>& args, const std::function<void()>& thrower) {
  CLI::App app{"test"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "moto 9.9.9");
  CLI::App* cmd = app.add_subcommand("simulate", "");
  double speed = 80.0;
  cmd->add_option("--speed-kph", speed, "")->check(CLI::Range(10.0, 250.0));
  cmd->callback(thrower);
  std::vector<const char*> argv{"moto"};
  for (const std::string& a : args) argv.push_back(a.c_str());
  std::ostringstream out, err;
  const int rc = moto::cli::run_with_error_contract(
      app, [&] { app.parse(static_cast<int>(argv.size()), const_cast<char**>(argv.data())); }, "9.9.9", out, err);
  return {rc, out.str(), err.str()};
}
/// Exactly one line, ending in a newline.
bool one_line(const std::string& s) { return !s.empty() && s.back() == '\n' && s.find('\n') == s.size() - 1; }
bool starts_with(const std::string& s, const std::string& prefix) { return s.rfind(prefix, 0) == 0; }
}  // namespace

BOOST_AUTO_TEST_CASE(logic_error_is_internal_exit_3_with_what_to_report) {
  const Outcome o = run({"simulate"}, [] { throw std::logic_error("index out of range\nin step"); });
  BOOST_CHECK_EQUAL(o.rc, kExitInternal);
  BOOST_CHECK_EQUAL(kExitInternal, 3);
  BOOST_CHECK_MESSAGE(one_line(o.err), o.err);  // the newline of the message is folded
  BOOST_CHECK_MESSAGE(starts_with(o.err, "moto simulate: internal error: index out of range in step; please report"), o.err);
  BOOST_CHECK_MESSAGE(o.err.find("`moto --version` (9.9.9)") != std::string::npos, o.err);
  BOOST_CHECK(o.out.empty());
}

BOOST_AUTO_TEST_CASE(bad_alloc_and_unknown_exceptions_are_internal) {
  const Outcome a = run({"simulate"}, [] { throw std::bad_alloc(); });
  BOOST_CHECK_EQUAL(a.rc, kExitInternal);
  BOOST_CHECK_MESSAGE(one_line(a.err) && starts_with(a.err, "moto simulate: internal error: "), a.err);
  const Outcome u = run({"simulate"}, [] { throw 42; });
  BOOST_CHECK_EQUAL(u.rc, kExitInternal);
  BOOST_CHECK_MESSAGE(one_line(u.err) && starts_with(u.err, "moto simulate: internal error: unknown exception; please report"),
                      u.err);
}

BOOST_AUTO_TEST_CASE(input_errors_are_one_line_exit_2) {
  const Outcome e = run({"simulate"}, [] { throw moto::InputError("v.toml", "geometry.wheelbase", "must be > 0"); });
  BOOST_CHECK_EQUAL(e.rc, kExitInput);
  BOOST_CHECK_EQUAL(kExitInput, 2);
  BOOST_CHECK_MESSAGE(one_line(e.err) && starts_with(e.err, "moto simulate: v.toml: geometry.wheelbase: "), e.err);
  const Outcome r = run({"simulate"}, [] { throw std::runtime_error("out.csv: integrator failure:\nstiff"); });
  BOOST_CHECK_EQUAL(r.rc, kExitInput);
  BOOST_CHECK_MESSAGE(one_line(r.err) && r.err == "moto simulate: out.csv: integrator failure: stiff\n", r.err);
  const Outcome i = run({"simulate"}, [] { throw std::invalid_argument("--engine x: unknown"); });
  BOOST_CHECK_EQUAL(i.rc, kExitInput);
  BOOST_CHECK_EQUAL(i.err, "moto simulate: --engine x: unknown\n");
}

// The audit's "raw filesystem error texts": the path and the system's reason, not the library's
// "filesystem error: ..." wording.
BOOST_AUTO_TEST_CASE(filesystem_errors_name_the_path_without_library_wording) {
  const Outcome o = run({"simulate"}, [] {
    throw std::filesystem::filesystem_error("cannot create directories", std::filesystem::path("/proc/x/out"),
                                            std::make_error_code(std::errc::permission_denied));
  });
  BOOST_CHECK_EQUAL(o.rc, kExitInput);
  BOOST_CHECK_MESSAGE(o.err == "moto simulate: /proc/x/out: " + std::make_error_code(std::errc::permission_denied).message() + "\n",
                      o.err);
  BOOST_CHECK(o.err.find("filesystem error") == std::string::npos);
}

// The audit's "CLI11 usage errors exit 104..109 with two lines": one line naming the command and
// the option, exit 2.
BOOST_AUTO_TEST_CASE(usage_errors_are_one_line_exit_2) {
  const Outcome range = run({"simulate", "--speed-kph", "5"}, [] {});
  BOOST_CHECK_EQUAL(range.rc, kExitInput);
  BOOST_CHECK_MESSAGE(one_line(range.err) && starts_with(range.err, "moto simulate: --speed-kph: "), range.err);
  const Outcome unknown = run({"simulate", "--bogus"}, [] {});
  BOOST_CHECK_EQUAL(unknown.rc, kExitInput);
  BOOST_CHECK_MESSAGE(one_line(unknown.err) && starts_with(unknown.err, "moto simulate: --bogus: "), unknown.err);
  const Outcome none = run({}, [] {});  // no subcommand
  BOOST_CHECK_EQUAL(none.rc, kExitInput);
  BOOST_CHECK_MESSAGE(one_line(none.err) && starts_with(none.err, "moto: "), none.err);
}

BOOST_AUTO_TEST_CASE(success_help_and_version_exit_0) {
  const Outcome ok = run({"simulate"}, [] {});
  BOOST_CHECK_EQUAL(ok.rc, 0);
  BOOST_CHECK(ok.err.empty());
  const Outcome v = run({"--version"}, [] {});
  BOOST_CHECK_EQUAL(v.rc, 0);
  BOOST_CHECK_EQUAL(v.out, "moto 9.9.9\n");
  const Outcome h = run({"--help"}, [] {});
  BOOST_CHECK_EQUAL(h.rc, 0);
  BOOST_CHECK(h.out.find("simulate") != std::string::npos);
}
