// The output directory of a command that writes one, and what a refused or failed command leaves
// of it: nothing of its own (README, "The CLI"). In the library of the CLI's error contract
// (moto::cli_errors) so that its unit test (tests/bridge/cli_output_directory_test.cpp) runs it
// without the commands.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace moto::cli {

/// The output directory of a command (--out of moto paper, observers, danger, campaign run and
/// report, simulate --scenario): a command refused or failed leaves no directory of its own behind
/// (README, "The CLI"). Constructed before the command writes anything, it notes which directories
/// of `path` do not exist yet (a dangling symbolic link counts as existing); if the command then
/// ends by an exception before keep(), the destructor removes them again:
///  - Cleanup::all: the outermost of them, with everything the command wrote in it;
///  - Cleanup::empty_only: those still empty, innermost first (a campaign directory: shared by
///    concurrent shards and resumable, its completed draws are kept for the rerun).
/// A directory that existed before is never removed, nor is anything in it. The command validates
/// its inputs before it writes, so a refusal usually leaves nothing to remove; this covers the
/// failures after that (a plant run refused, a job failed, a figure not drawn).
class OutputDirectory {
 public:
  enum class Cleanup { all, empty_only };
  /// option: the command-line option naming the directory ("--out"), for the messages; path: as given.
  OutputDirectory(std::string option, const std::string& path, Cleanup cleanup = Cleanup::all);
  ~OutputDirectory();
  OutputDirectory(const OutputDirectory&) = delete;
  OutputDirectory& operator=(const OutputDirectory&) = delete;
  /// Creates the directory and its missing parents; InputError(option, "", "<path>: cannot create
  /// the output directory (<reason>)") when the file system refuses.
  void create() const;
  /// From here on a failure leaves the directory: what the command wrote is its result (moto
  /// simulate --scenario: a failed run's truth log, ending with its `# status:` line).
  void keep() { kept_ = true; }

 private:
  std::string option_, path_;
  Cleanup cleanup_;
  std::vector<std::filesystem::path> missing_;  ///< the directories not there at construction, innermost first
  int uncaught_;                                 ///< std::uncaught_exceptions() at construction
  bool kept_ = false;
};

}  // namespace moto::cli
