#include "moto/io/atomic_file.hpp"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <unistd.h>

namespace moto::io {

namespace fs = std::filesystem;

StagedFiles::~StagedFiles() { discard(); }

void StagedFiles::discard() noexcept {
  for (const Staged& s : staged_) {
    std::error_code ec;
    fs::remove(s.tmp, ec);
  }
  staged_.clear();
}

void StagedFiles::stage(const std::string& path, const std::function<void(std::ostream&)>& write) {
  const fs::path target(path);
  // The index keeps two staged files of one directory apart even when their names coincide.
  const fs::path tmp = target.parent_path() / (target.filename().string() + ".tmp." + std::to_string(::getpid()) + "." +
                                               std::to_string(staged_.size()));
  staged_.push_back({path, tmp.string()});
  try {
    std::ofstream os(tmp, std::ios::binary | std::ios::trunc);
    if (!os) throw std::runtime_error(path + ": cannot open for writing");
    write(os);
    os.flush();
    if (!os) throw std::runtime_error(path + ": write failed");
  } catch (...) {
    discard();
    throw;
  }
}

void StagedFiles::commit() {
  for (std::size_t i = 0; i < staged_.size(); ++i) {
    std::error_code ec;
    fs::rename(staged_[i].tmp, staged_[i].target, ec);
    if (ec) {
      const std::string path = staged_[i].target;
      staged_.erase(staged_.begin(), staged_.begin() + static_cast<long>(i));  // renamed ones are final
      discard();
      throw std::runtime_error(path + ": cannot rename the completed temporary file into place");
    }
  }
  staged_.clear();
}

void write_file_atomic(const std::string& path, const std::function<void(std::ostream&)>& write) {
  StagedFiles files;
  files.stage(path, write);
  files.commit();
}

}  // namespace moto::io
