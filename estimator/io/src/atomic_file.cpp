#include "moto/io/atomic_file.hpp"

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <unistd.h>

namespace moto::io {

namespace fs = std::filesystem;

namespace {
/// Temporaries of one process never share a name, whichever thread or StagedFiles stages them.
std::atomic<unsigned long> g_temporaries{0};

/// A fresh temporary name next to `path`: "<name>.tmp.<pid>.<index>", the index process-wide (it
/// keeps two temporaries of one directory apart even when their targets' names coincide).
std::string temporary_for(const std::string& path) {
  const fs::path target(path);
  return (target.parent_path() / (target.filename().string() + ".tmp." + std::to_string(::getpid()) + "." +
                                  std::to_string(g_temporaries++)))
      .string();
}

/// write(os) into the file `tmp` (std::runtime_error naming `path` on failure; `tmp` may remain).
void write_temporary(const std::string& tmp, const std::string& path, const std::function<void(std::ostream&)>& write) {
  std::ofstream os(tmp, std::ios::binary | std::ios::trunc);
  if (!os) throw std::runtime_error(path + ": cannot open for writing");
  write(os);
  os.flush();
  if (!os) throw std::runtime_error(path + ": write failed");
}
}  // namespace

StagedFiles::~StagedFiles() { discard(); }

void StagedFiles::discard() noexcept {
  for (const Staged& s : staged_) {
    std::error_code ec;
    fs::remove(s.tmp, ec);
  }
  staged_.clear();
}

void StagedFiles::stage(const std::string& path, const std::function<void(std::ostream&)>& write) {
  staged_.push_back({path, temporary_for(path)});
  try {
    write_temporary(staged_.back().tmp, path, write);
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

bool create_file_exclusive(const std::string& path, const std::function<void(std::ostream&)>& write) {
  const std::string tmp = temporary_for(path);
  struct Remove {  // the temporary goes in every case: linked, refused or failed
    const std::string& f;
    ~Remove() {
      std::error_code ec;
      fs::remove(f, ec);
    }
  } remove{tmp};
  write_temporary(tmp, path, write);
  if (::link(tmp.c_str(), path.c_str()) == 0) return true;
  if (errno == EEXIST) return false;
  throw std::runtime_error(path + ": cannot create (" + std::strerror(errno) + ")");
}

}  // namespace moto::io
