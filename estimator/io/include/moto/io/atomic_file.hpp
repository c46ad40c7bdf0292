// Atomic output: content is written to a temporary file in the target's directory and published
// only when complete, renamed over the target (write_file_atomic; StagedFiles stages several files
// and renames them only when every one is complete, so a failure leaves none behind) or hard-linked
// to it (create_file_exclusive: only if no such file exists, so of concurrent creators exactly one
// wins). One set of temporary-file helpers for all three; rename and link are atomic on POSIX.
#pragma once

#include <functional>
#include <ostream>
#include <string>
#include <vector>

namespace moto::io {

/// Calls write(os) on a temporary file next to `path`, then renames it to `path`. If write throws
/// or the stream fails, the temporary is removed, `path` is untouched, and the error propagates
/// (std::runtime_error naming the path).
void write_file_atomic(const std::string& path, const std::function<void(std::ostream&)>& write);

/// Creates `path` with the content write(os) only if no file of that name exists, atomically: the
/// content goes to a temporary next to `path`, which is then hard-linked to `path` (link(2) fails
/// when `path` exists, so of concurrent creators, threads or processes, exactly one wins, and a
/// reader never sees a partial file). Returns true when this call created `path`, false when it
/// already existed (left untouched); the temporary is removed either way. std::runtime_error naming
/// the path on any other failure (write, or a file system without hard links).
bool create_file_exclusive(const std::string& path, const std::function<void(std::ostream&)>& write);

/// All-or-nothing writing of several files: stage() writes each one completely into its own
/// temporary next to its target (an exception there removes every temporary staged so far);
/// commit() renames them all into place, in staging order. Temporaries not committed are removed
/// by the destructor, so an exception between stage() and commit() leaves no file behind.
class StagedFiles {
 public:
  StagedFiles() = default;
  StagedFiles(const StagedFiles&) = delete;
  StagedFiles& operator=(const StagedFiles&) = delete;
  ~StagedFiles();

  /// Writes the content of `path` into its temporary (std::runtime_error naming path on failure).
  void stage(const std::string& path, const std::function<void(std::ostream&)>& write);
  /// Renames every staged temporary onto its target; throws std::runtime_error naming the first
  /// path that cannot be renamed (the temporaries not yet renamed are removed).
  void commit();

 private:
  void discard() noexcept;
  struct Staged {
    std::string target, tmp;
  };
  std::vector<Staged> staged_;
};

}  // namespace moto::io
