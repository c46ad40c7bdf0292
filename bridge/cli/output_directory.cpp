// The output directory of a command (output_directory.hpp).
#include "output_directory.hpp"

#include <exception>
#include <system_error>
#include <utility>

#include "moto/io/input_error.hpp"

namespace moto::cli {

namespace fs = std::filesystem;

OutputDirectory::OutputDirectory(std::string option, const std::string& path, Cleanup cleanup)
    : option_(std::move(option)), path_(path), cleanup_(cleanup), uncaught_(std::uncaught_exceptions()) {
  std::error_code ec;
  for (fs::path d = fs::absolute(path, ec).lexically_normal(); !ec && !d.empty() && d.has_relative_path();
       d = d.parent_path()) {
    if (d.filename().empty()) continue;  // "dir/" normalizes to a trailing empty name
    std::error_code missing;  // set for a path that does not exist: not an error here
    if (fs::exists(fs::symlink_status(d, missing))) break;
    missing_.push_back(d);
  }
}

OutputDirectory::~OutputDirectory() {
  if (kept_ || missing_.empty() || std::uncaught_exceptions() <= uncaught_) return;  // success, or nothing created
  std::error_code ec;  // errors ignored: the exception in flight is what the user sees
  if (cleanup_ == Cleanup::all) {
    fs::remove_all(missing_.back(), ec);
    return;
  }
  for (const fs::path& d : missing_) fs::remove(d, ec);  // fails on a directory that is not empty
}

void OutputDirectory::create() const {
  std::error_code ec;
  fs::create_directories(path_, ec);
  if (ec || !fs::is_directory(path_))
    throw InputError(option_, "", path_ + ": cannot create the output directory" + (ec ? " (" + ec.message() + ")" : ""));
}

}  // namespace moto::cli
