// The output directory of a command that writes one, and what a refused or failed command leaves
// of it (README, "The CLI", Output directories). In the library of the CLI's error contract
// (moto::cli_errors) so that its unit test (tests/bridge/cli_output_directory_test.cpp) runs it
// without the commands.
#pragma once

#include <filesystem>
#include <iosfwd>
#include <string>
#include <utility>
#include <vector>

namespace moto::cli {

/// The output directory of a command (--out of moto paper, observers, danger, campaign run and
/// report, simulate --scenario). Policy (README, "The CLI"; docs/campaigns.md):
///  - a refusal (every validation error, raised before create()) leaves nothing: no directory exists yet;
///  - create() is called where the command commits to writing, after all validation. It makes each
///    missing component of the path itself (std::filesystem::create_directory, whose `true` is
///    proof that this process made it) and records only those. A failure between create() and
///    started() removes exactly them: the --out leaf with its contents if this process made it
///    (only while empty after leaf_only_while_empty()), each made parent only while empty. A directory made by anyone else (a sibling run, a user, a
///    concurrent shard) is never removed, nor is anything in it;
///  - started(): runs have begun. A failure from here keeps what was written (every file is
///    written atomically; the command writes its report.md / summary last, so nothing looks
///    complete) and the destructor says on `note` in one line which directory holds the partial
///    results: "<command>: <option> <path>: partial results of the failed run kept (no report)";
///  - keep(): from here a failure leaves the directory silently: what was written is the
///    command's result (moto simulate --scenario: a failed run's truth log ends with its status).
/// The assumption left: nothing else writes into a directory this process made.
class OutputDirectory {
 public:
  /// command: "moto paper", for the note; option: the option naming the directory ("--out");
  /// path: as given (not normalised: the components are created as the kernel resolves them);
  /// note: where the partial-results line goes (std::cerr by the commands). A path that is not
  /// UTF-8 is refused here, up front (require_utf8_path): InputError(option, "", "\"<path>\": not
  /// valid UTF-8; ...").
  OutputDirectory(std::string command, std::string option, std::string path, std::ostream& note);
  ~OutputDirectory();
  OutputDirectory(const OutputDirectory&) = delete;
  OutputDirectory& operator=(const OutputDirectory&) = delete;
  /// Makes the missing components of the path one at a time; InputError(option, "", "<path>:
  /// cannot create the output directory (<reason>)") when the file system refuses one (what it
  /// had made is removed first); InputError(option, "", "empty; ...") for an empty path.
  void create();
  /// For a directory shared by concurrent processes (moto campaign run): the --out leaf, too, is
  /// removed only while empty, after its subdirectory `subdir` (only while empty), never with its
  /// contents, which may be another process's. Call before create().
  void leaf_only_while_empty(std::string subdir) { leaf_subdir_ = std::move(subdir), leaf_empty_only_ = true; }
  /// Runs have started: a failure keeps the directory and writes the partial-results line.
  void started() { started_ = true; }
  /// A failure keeps the directory without a note (see above).
  void keep() { kept_ = true; }
  /// The directories this process made, outermost first (for tests).
  const std::vector<std::filesystem::path>& made() const { return made_; }

 private:
  void remove_made() noexcept;
  std::string command_, option_, path_;
  std::ostream* note_;
  std::vector<std::filesystem::path> made_;  ///< made by create(), outermost first
  bool leaf_made_ = false;                   ///< the last component of the path is made_.back()
  int uncaught_;                             ///< std::uncaught_exceptions() at construction
  bool started_ = false, kept_ = false;
  bool leaf_empty_only_ = false;             ///< leaf_only_while_empty() was called
  std::string leaf_subdir_;                  ///< its subdirectory, removed (while empty) before it
};

/// Refuses a path option that is not UTF-8: metrics.json and --json record paths as given, and a
/// path that is not UTF-8 cannot be written there (the JSON writer's own check). Throws
/// InputError(option, "", "\"<path>\": not valid UTF-8; allowed: ..."), the path shown with U+FFFD
/// for the bad bytes. Used by the constructor (--out) and by the input-file options (suite_options.cpp).
void require_utf8_path(const std::string& option, const std::string& given);

}  // namespace moto::cli
