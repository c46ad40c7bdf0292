#include "moto/runs/truth_log.hpp"

#include <sstream>
#include <stdexcept>

#include "moto/io/atomic_file.hpp"
#include "moto/io/number_format.hpp"

namespace moto::runs {

namespace {

/// s on one line: line breaks and tabs become spaces.
std::string one_line(const std::string& s) {
  std::string o = s;
  for (char& c : o)
    if (c == '\n' || c == '\r' || c == '\t') c = ' ';
  return o;
}

std::string toml_escape(const std::string& s) {
  std::string o;
  for (char c : s) {
    if (c == '"' || c == '\\') {
      o += '\\';
      o += c;
    } else if (c == '\n' || c == '\r' || c == '\t') {
      o += ' ';
    } else {
      o += c;
    }
  }
  return o;
}

/// One row: t, Z (16), u (4), extras, 17 significant digits, comma separated.
void put_row(std::string& line, const Sample& s) {
  line.clear();
  io::append_number(line, s.t);
  auto put = [&line](double v) {
    line += ',';
    io::append_number(line, v);
  };
  for (int i = 0; i < ifull::n; ++i) put(s.Z(i));
  for (int i = 0; i < iu::n; ++i) put(s.u(i));
  for (Eigen::Index i = 0; i < s.extras.size(); ++i) put(s.extras(i));
  line += '\n';
}

}  // namespace

const std::vector<std::string>& state_input_columns() {
  static const std::vector<std::string> cols = [] {
    std::vector<std::string> c;
    c.push_back("time [s]");
    for (int i = 0; i < ix::n; ++i) c.push_back(std::string(kStateNames[i]) + " [" + kStateUnits[i] + "]");
    c.push_back("x [m]");
    c.push_back("y [m]");
    for (int i = 0; i < iu::n; ++i) c.push_back(std::string(kInputNames[i]) + " [N m]");
    return c;
  }();
  return cols;
}

std::vector<std::string> truth_log_columns(const RunRecord& r) {
  std::vector<std::string> c = state_input_columns();
  for (const Column& e : r.extra_columns) c.push_back(e.name + " [" + e.unit + "]");
  return c;
}

void write_truth_csv(std::ostream& os, const RunRecord& r) {
  const std::vector<std::string> cols = truth_log_columns(r);
  for (std::size_t i = 0; i < cols.size(); ++i) os << (i ? "," : "") << cols[i];
  os << '\n';
  const Eigen::Index n_extra = static_cast<Eigen::Index>(r.extra_columns.size());
  std::string line;
  for (const Sample& s : r.samples) {
    if (s.extras.size() != n_extra)
      throw std::invalid_argument("truth log: a sample at t = " + io::format_number(s.t) + " has " +
                                  std::to_string(s.extras.size()) + " extras for " + std::to_string(n_extra) +
                                  " extra columns");
    put_row(line, s);
    os << line;
  }
  // A failed or budget-stopped run says so in the file itself, as the Jourdain CSV of
  // `moto simulate` does (docs/reliability.md sec. 4): one last line after the samples.
  if (r.status.status == SimStatus::integrator_failure) os << status_line(r.status) << '\n';
}

std::string status_line(const RunStatus& s) {
  return "# status: " + std::string(to_string(s.status)) + ": " + one_line(s.message);
}

void write_truth_log(const std::string& log_path, const RunRecord& r) {
  io::write_file_atomic(log_path, [&r](std::ostream& os) { write_truth_csv(os, r); });
  write_run_status(log_path, r.status);
}

std::string status_path(const std::string& log_path) { return log_path + ".status"; }

void write_run_status(const std::string& log_path, const RunStatus& s) {
  std::ostringstream os;
  os << "# moto run status of " << log_path << "\n";
  os << "status = \"" << to_string(s.status) << "\"\n";
  os << "message = \"" << toml_escape(s.message) << "\"\n";
  os << "samples = " << s.samples << "\n";
  os << "t_end = " << io::format_number(s.t_end) << "   # s\n";
  os << "engine = \"" << toml_escape(s.engine) << "\"\n";
  const std::string text = os.str();
  io::write_file_atomic(status_path(log_path), [&text](std::ostream& out) { out << text; });
}

}  // namespace moto::runs
