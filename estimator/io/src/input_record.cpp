// CSV input records (input_record.hpp).
#include "moto/io/input_record.hpp"

#include "moto/io/input_error.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace moto::io {

namespace {

std::vector<std::string> split_csv(const std::string& line) {
  std::vector<std::string> out;
  std::string cell;
  std::istringstream is(line);
  while (std::getline(is, cell, ',')) out.push_back(cell);
  if (!line.empty() && line.back() == ',') out.emplace_back();
  return out;
}

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return "";
  const auto e = s.find_last_not_of(" \t\r");
  return s.substr(b, e - b + 1);
}

}  // namespace

InputRecord read_input_record(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path, "", "cannot open the input record for reading");
  std::string line;
  if (!std::getline(in, line)) throw InputError(path, "", "empty file; expected a CSV header row");
  const std::vector<std::string> header = split_csv(line);

  struct Want {
    const char* name;
    const char* unit;
    int col;
  };
  Want want[] = {{"time", "s", -1}, {"tau", "N m", -1}, {"tau_D", "N m", -1}, {"tau_Bf", "N m", -1},
                 {"tau_Br", "N m", -1}};
  for (std::size_t c = 0; c < header.size(); ++c) {
    const std::string h = trim(header[c]);
    const auto br = h.find('[');
    const std::string name = trim(h.substr(0, br));
    for (Want& w : want) {
      if (name != w.name) continue;
      if (br != std::string::npos) {
        const auto close = h.find(']', br);
        const std::string unit = trim(h.substr(br + 1, close == std::string::npos ? std::string::npos : close - br - 1));
        if (unit != w.unit)
          throw InputError(path, std::string("column ") + w.name,
                           "unit [" + unit + "] found; allowed: [" + w.unit + "] or no unit");
      }
      if (w.col >= 0) throw InputError(path, std::string("column ") + w.name, "appears twice in the header");
      w.col = static_cast<int>(c);
    }
  }
  for (const Want& w : want)
    if (w.col < 0)
      throw InputError(path, std::string("column ") + w.name,
                       std::string("missing from the header; required columns: time [s], tau [N m], tau_D [N m], "
                                   "tau_Bf [N m], tau_Br [N m]"));

  InputRecord rec;
  rec.source = path;
  int line_no = 1;
  while (std::getline(in, line)) {
    ++line_no;
    if (trim(line).empty()) continue;
    const std::vector<std::string> cells = split_csv(line);
    const std::string where = "line " + std::to_string(line_no);
    if (cells.size() != header.size())
      throw InputError(path, where,
                       std::to_string(cells.size()) + " fields; the header has " + std::to_string(header.size()));
    double v[5];
    for (int i = 0; i < 5; ++i) {
      const std::string s = trim(cells[want[i].col]);
      char* end = nullptr;
      errno = 0;
      v[i] = std::strtod(s.c_str(), &end);
      if (s.empty() || end != s.c_str() + s.size() || errno == ERANGE || !std::isfinite(v[i]))
        throw InputError(path, where + ", column " + want[i].name,
                         "'" + s + "' is not a finite number");
    }
    if (!rec.t.empty() && !(v[0] > rec.t.back()))
      throw InputError(path, where + ", column time",
                       "time " + cells[want[0].col] + " s is not after the previous sample; times must increase");
    rec.t.push_back(v[0]);
    rec.u.push_back(Input(v[1], v[2], v[3], v[4]));
  }
  if (rec.t.empty()) throw InputError(path, "", "no data rows after the header");
  return rec;
}

}  // namespace moto::io
