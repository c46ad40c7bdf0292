#include "moto/io/log_csv.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <map>
#include <sstream>

#include "moto/estimator/units.hpp"
#include "moto/io/input_error.hpp"
#include "moto/io/input_file.hpp"

namespace moto::io {

namespace {
std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r");
  const auto e = s.find_last_not_of(" \t\r");
  return b == std::string::npos ? std::string() : s.substr(b, e - b + 1);
}
std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  std::string cell;
  while (std::getline(ss, cell, ',')) out.push_back(trim(cell));
  if (!line.empty() && line.back() == ',') out.emplace_back();
  return out;
}
/// "name [unit]" -> (name, unit); unit empty when absent.
std::pair<std::string, std::string> parse_header_cell(const std::string& cell) {
  const auto lb = cell.find('[');
  const auto rb = cell.rfind(']');
  if (lb == std::string::npos || rb == std::string::npos || rb < lb) return {trim(cell), ""};
  return {trim(cell.substr(0, lb)), trim(cell.substr(lb + 1, rb - lb - 1))};
}
// True when s is a decimal number: [+-] digits [. digits] [e [+-] digits] (at least one digit in
// the mantissa). strtod alone would also take hex (0x10), inf, nan and leading blanks.
bool is_decimal(const std::string& s) {
  std::size_t i = 0, digits = 0;
  auto run = [&] {
    std::size_t n = 0;
    while (i < s.size() && s[i] >= '0' && s[i] <= '9') ++i, ++n;
    return n;
  };
  if (i < s.size() && (s[i] == '+' || s[i] == '-')) ++i;
  digits += run();
  if (i < s.size() && s[i] == '.') ++i, digits += run();
  if (digits == 0) return false;
  if (i < s.size() && (s[i] == 'e' || s[i] == 'E')) {
    ++i;
    if (i < s.size() && (s[i] == '+' || s[i] == '-')) ++i;
    if (run() == 0) return false;
  }
  return i == s.size();
}
// One row per unit a log may carry: its quantity's SI unit and the factor to it.
struct UnitRow {
  const char* unit;
  const char* si;
  double to_si;
};
constexpr UnitRow kUnits[] = {
    {"s", "s", 1.0},         {"rad", "rad", 1.0},         {"deg", "rad", units::kDeg},
    {"rad/s", "rad/s", 1.0}, {"deg/s", "rad/s", units::kDeg}, {"m/s", "m/s", 1.0},
    {"km/h", "m/s", units::kKphToMps},                    {"m/s^2", "m/s^2", 1.0},
    {"g", "m/s^2", units::kStandardGravity},              {"N m", "N m", 1.0},
    {"N", "N", 1.0},         {"m", "m", 1.0},             {"-", "-", 1.0},
};
const UnitRow* find_unit(const std::string& u) {
  for (const UnitRow& r : kUnits)
    if (u == r.unit) return &r;
  return nullptr;
}
[[noreturn]] void fail(const std::string& file, const std::string& where, const std::string& msg) {
  throw InputError(file, where, msg);
}
}  // namespace

double log_unit_factor(const std::string& from, const std::string& to) {
  const UnitRow* f = find_unit(from);
  const UnitRow* t = find_unit(to);
  if (!f || !t || std::string(f->si) != t->si) return 0.0;
  return f->to_si / t->to_si;  // from -> SI -> to; exactly 1 for the same unit
}

std::string allowed_log_units(const std::string& to) {
  std::string out;
  for (const UnitRow& r : kUnits)
    if (log_unit_factor(r.unit, to) != 0.0) out += (out.empty() ? "[" : ", [") + std::string(r.unit) + "]";
  return out.empty() ? "[" + to + "]" : out;
}

LogTable read_log_csv(const std::string& path, const std::vector<ColumnSpec>& required, const LogReadOptions& opt) {
  return parse_log_csv(read_input_file(path), path, required, opt);  // directory, missing file, UTF-8 BOM: input_file.hpp
}

namespace {
/// Median period, largest relative deviation and longest period of t (>= 2 samples); with
/// opt.require_uniform the first period beyond kMaxRelativeJitter is refused (file row of its end).
void check_periods(const std::string& path, const std::vector<long>& file_row, const LogReadOptions& opt, LogTable& out) {
  std::vector<double> dts;
  for (size_t k = 1; k < out.time.size(); ++k) dts.push_back(out.time[k] - out.time[k - 1]);
  std::vector<double> sorted = dts;
  std::nth_element(sorted.begin(), sorted.begin() + sorted.size() / 2, sorted.end());
  out.dt = sorted[sorted.size() / 2];
  for (size_t k = 0; k < dts.size(); ++k) {
    const double rel = std::abs(dts[k] - out.dt) / out.dt;
    out.max_relative_jitter = std::max(out.max_relative_jitter, rel);
    out.max_period = std::max(out.max_period, dts[k]);
    if (opt.require_uniform && rel > kMaxRelativeJitter) {
      std::ostringstream os;
      os << "sample period " << dts[k] << " s differs from the median " << out.dt << " s by more than "
         << kMaxRelativeJitter * 100 << " %; "
         << (opt.resample_hint.empty() ? std::string("resample the log to a uniform rate") : opt.resample_hint);
      // dts[k] ends at sample k + 1: that sample is the one off the grid.
      fail(path, "row " + std::to_string(file_row[k + 1]) + ", column 'time'", os.str());
    }
  }
}
}  // namespace

LogTable parse_log_csv(const std::string& text, const std::string& path, const std::vector<ColumnSpec>& required,
                       const LogReadOptions& opt) {
  std::istringstream in(text.compare(0, 3, "\xEF\xBB\xBF") == 0 ? text.substr(3) : text);
  std::string line;
  if (!std::getline(in, line)) fail(path, "header", "the log is empty; expected a header row of `name [unit]` cells");
  const std::vector<std::string> header = split(line);
  std::map<std::string, size_t> index;
  for (size_t i = 0; i < header.size(); ++i) {
    const auto [name, unit] = parse_header_cell(header[i]);
    if (index.count(name)) fail(path, "column '" + name + "'", "appears twice in the header");
    index[name] = i;
    (void)unit;
  }
  LogTable out;
  std::vector<double> factor;  // file unit -> requested unit, per requested column
  auto locate = [&](const ColumnSpec& c) -> size_t {
    const auto it = index.find(c.name);
    if (it == index.end()) {
      if (c.optional) return header.size();  // absent: no cells read
      fail(path, "column '" + c.name + "'", "missing; the header must contain `" + c.name + " [" + c.unit + "]`");
    }
    const auto [name, unit] = parse_header_cell(header[it->second]);
    const double f = log_unit_factor(unit, c.unit);
    if (f == 0.0)
      fail(path, "column '" + c.name + "'",
           "unit [" + unit + "] in the header" + (find_unit(unit) ? " is not a unit of [" + c.unit + "]" : " is unknown") +
               "; allowed: " + allowed_log_units(c.unit));
    factor.push_back(f);
    out.file_units.push_back(unit);
    return it->second;
  };
  const size_t t_col = locate({"time", "s"});
  const double t_factor = factor.front();
  factor.clear();
  out.file_units.clear();
  std::vector<size_t> cols;
  for (const auto& c : required) {
    cols.push_back(locate(c));
    if (cols.back() == header.size()) {
      factor.push_back(0.0);
      out.file_units.emplace_back();
    }
    out.present.push_back(cols.back() != header.size());
  }
  out.columns.assign(required.size(), {});
  long row = 1;
  std::vector<long> file_row;  // file line of each sample (header = 1; blank lines skipped)
  while (std::getline(in, line)) {
    ++row;
    if (trim(line).empty()) continue;
    if (trim(line).rfind("# status:", 0) == 0)  // the runs layer's mark of a failed run (docs/reliability.md)
      fail(path, "row " + std::to_string(row),
           "'" + trim(line) + "': the log is the record of a run that stopped early; allowed: a complete log");
    const std::vector<std::string> cells = split(line);
    if (cells.size() != header.size())
      fail(path, "row " + std::to_string(row), "has " + std::to_string(cells.size()) + " cells; the header has " + std::to_string(header.size()));
    // The cell times its unit factor; a product that overflows (1e308 g) is refused like inf.
    auto number = [&](size_t c, const std::string& name, double f) {
      const std::string& s = cells[c];
      const double v = is_decimal(s) ? f * std::strtod(s.c_str(), nullptr) : std::nan("");
      if (!std::isfinite(v))
        fail(path, "row " + std::to_string(row) + ", column '" + name + "'",
             "'" + s + "' is not a finite decimal number; allowed: e.g. -1.25, 3e-4 (no hex, inf or nan; |x| < 1.8e308)");
      return v;
    };
    const double t = number(t_col, "time", t_factor);
    if (!out.time.empty() && !(t > out.time.back()))
      fail(path, "row " + std::to_string(row) + ", column 'time'",
           "time " + cells[t_col] + " s is not after the previous sample; time must be strictly increasing (no duplicates)");
    out.time.push_back(t);
    file_row.push_back(row);
    for (size_t k = 0; k < cols.size(); ++k)
      if (out.present[k]) out.columns[k].push_back(number(cols[k], required[k].name, factor[k]));
  }
  if (out.time.size() < 2) fail(path, "rows", "fewer than 2 samples");
  check_periods(path, file_row, opt, out);
  return out;
}

}  // namespace moto::io
