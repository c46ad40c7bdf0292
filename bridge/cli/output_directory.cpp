// The output directory of a command (output_directory.hpp).
#include "output_directory.hpp"

#include <exception>
#include <ostream>
#include <system_error>
#include <utility>

#include <nlohmann/json.hpp>

#include "moto/io/input_error.hpp"

namespace moto::cli {

namespace fs = std::filesystem;

void require_utf8_path(const std::string& option, const std::string& given) {
  try {
    (void)nlohmann::json(given).dump();
  } catch (const nlohmann::json::type_error&) {
    throw InputError(option, "", nlohmann::json(given).dump(-1, ' ', false, nlohmann::json::error_handler_t::replace) +
                                     ": not valid UTF-8; allowed: a path in UTF-8 (metrics.json and --json record it as given)");
  }
}

OutputDirectory::OutputDirectory(std::string command, std::string option, std::string path, std::ostream& note)
    : command_(std::move(command)), option_(std::move(option)), path_(std::move(path)), note_(&note),
      uncaught_(std::uncaught_exceptions()) {
  require_utf8_path(option_, path_);  // up front, before the command's own validation and work
}

OutputDirectory::~OutputDirectory() {
  if (kept_ || std::uncaught_exceptions() <= uncaught_) return;  // success, or a result to keep
  if (started_) {
    *note_ << command_ << ": " << option_ << " " << path_ << ": partial results of the failed run kept (no report)\n";
    return;
  }
  remove_made();
}

void OutputDirectory::remove_made() noexcept {
  std::error_code ec;  // errors ignored: the exception in flight is what the user sees
  for (auto d = made_.rbegin(); d != made_.rend(); ++d) {
    if (d == made_.rbegin() && leaf_made_) {  // the --out leaf
      if (!leaf_empty_only_) {
        fs::remove_all(*d, ec);  // this process's, contents and all
        continue;
      }
      if (!leaf_subdir_.empty()) fs::remove(*d / leaf_subdir_, ec);  // shared: only while empty
    }
    fs::remove(*d, ec);  // a parent (or a shared leaf): only while empty (a sibling's output keeps it)
  }
  made_.clear();
}

void OutputDirectory::create() {
  // Component by component as given ("a/../b", "./x", "x/" and symbolic links resolved by the
  // kernel, as the command's own writes will be); create_directory is false for what exists.
  if (path_.empty()) throw InputError(option_, "", "empty; allowed: a directory path");  // not the working directory
  fs::path prefix;
  bool last_made = false;
  for (const fs::path& part : fs::path(path_)) {
    prefix /= part;
    if (part.empty()) continue;  // the trailing "" of "dir/": the same directory
    std::error_code ec;
    last_made = fs::create_directory(prefix, ec);
    if (ec) {
      remove_made();
      std::error_code st;  // a regular file in the way: say so (mkdir's own reason is "File exists")
      const bool file = fs::exists(prefix, st) && !fs::is_directory(prefix, st);
      throw InputError(option_, "", path_ + ": cannot create the output directory (" + prefix.string() + ": " +
                                        (file ? std::string("not a directory") : ec.message()) + ")");
    }
    if (last_made) made_.push_back(prefix);
  }
  leaf_made_ = last_made;
}

}  // namespace moto::cli
