#include "moto/io/input_file.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>
#include <system_error>

#include "moto/io/input_error.hpp"

namespace moto::io {

namespace fs = std::filesystem;

std::string read_input_file(const std::string& path) {
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (ec || !fs::exists(st)) throw InputError(path, "", "no such file");
  if (fs::is_directory(st)) throw InputError(path, "", "is a directory; allowed: a file");
  if (!fs::is_regular_file(st)) throw InputError(path, "", "is not a regular file; allowed: a file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "", "cannot open the file for reading (permissions?)");
  std::ostringstream buf;
  buf << in.rdbuf();
  if (in.bad()) throw InputError(path, "", "read error");
  std::string text = buf.str();
  if (text.compare(0, 3, "\xEF\xBB\xBF") == 0) text.erase(0, 3);  // UTF-8 byte-order mark
  return text;
}

namespace {
// True when a and b name the same file: equal lexically normal absolute paths, or (when both
// exist) the same inode.
bool same_file(const std::string& a, const std::string& b) {
  std::error_code ec;
  const fs::path pa = fs::absolute(a, ec).lexically_normal();
  const fs::path pb = fs::absolute(b, ec).lexically_normal();
  if (!ec && pa == pb) return true;
  if (fs::exists(a, ec) && fs::exists(b, ec)) return fs::equivalent(a, b, ec) && !ec;
  return false;
}
}  // namespace

void check_output_not_input(const PathOption& out, const std::vector<PathOption>& inputs) {
  if (out.second.empty()) return;
  for (const PathOption& in : inputs)
    if (!in.second.empty() && same_file(out.second, in.second))
      throw InputError(out.first, "",
                       out.second + " is also given as " + in.first + "; allowed: an output path that is none of the "
                       "inputs (the input would be overwritten)");
}

void check_outputs_distinct(const std::vector<PathOption>& outputs, const std::vector<PathOption>& inputs) {
  for (std::size_t i = 0; i < outputs.size(); ++i) {
    check_output_not_input(outputs[i], inputs);
    check_output_not_input(outputs[i], std::vector<PathOption>(outputs.begin(), outputs.begin() + static_cast<long>(i)));
  }
}

}  // namespace moto::io
