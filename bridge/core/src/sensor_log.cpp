#include "moto/bridge/sensor_log.hpp"

#include <cmath>
#include <iomanip>
#include <sstream>
#include <stdexcept>

#include "moto/io/atomic_file.hpp"
#include "moto/io/input_error.hpp"

namespace moto::bridge {

std::vector<io::ColumnSpec> sensor_log_columns(const SensorSet& set) {
  std::vector<io::ColumnSpec> cols;
  for (const ChannelSpec& c : set.channels) cols.push_back({to_string(c.channel), unit_of(c.channel)});
  for (const char* name : kInputNames) cols.push_back({name, "N m"});
  return cols;
}

void write_sensor_log(const std::string& path, const SensorSet& set, const std::vector<double>& t,
                      const std::vector<Eigen::VectorXd>& y, const std::vector<Input>& u) {
  if (y.size() != t.size() || u.size() != t.size())
    throw std::invalid_argument(path + ": sensor log with " + std::to_string(t.size()) + " times, " +
                                std::to_string(y.size()) + " measurements and " + std::to_string(u.size()) +
                                " inputs; allowed: one of each per sample");
  for (std::size_t k = 0; k < y.size(); ++k)
    if (y[k].size() != set.size())
      throw std::invalid_argument(path + ": measurement " + std::to_string(k) + " has " + std::to_string(y[k].size()) +
                                  " entries; the sensor set '" + set.name + "' has " + std::to_string(set.size()));
  const std::vector<io::ColumnSpec> cols = sensor_log_columns(set);
  io::write_file_atomic(path, [&](std::ostream& os) {
    // 17 significant digits: every double reads back exactly (strtod is correctly rounded).
    os << std::setprecision(17);
    os << "time [s]";
    for (const io::ColumnSpec& c : cols) os << "," << c.name << " [" << c.unit << "]";
    os << "\n";
    for (std::size_t k = 0; k < t.size(); ++k) {
      os << t[k];
      for (Eigen::Index i = 0; i < y[k].size(); ++i) os << "," << y[k](i);
      for (Eigen::Index i = 0; i < iu::n; ++i) os << "," << u[k](i);
      os << "\n";
    }
  });
}

std::array<bool, iu::n> parse_input_list(const std::string& option, const std::string& list) {
  std::array<bool, iu::n> flags{};
  std::stringstream ss(list);
  std::string name;
  std::string allowed;
  for (const char* n : kInputNames) allowed += (allowed.empty() ? "" : ", ") + std::string(n);
  while (std::getline(ss, name, ',')) {
    int found = -1;
    for (int i = 0; i < iu::n; ++i)
      if (name == kInputNames[static_cast<std::size_t>(i)]) found = i;
    if (found < 0) throw InputError(option, "", "'" + name + "' is not an input; allowed: " + allowed + " (comma separated)");
    flags[static_cast<std::size_t>(found)] = true;
  }
  return flags;
}

SensorLog sensor_log_of_run(const runs::RunRecord& run, SensorNoise& noise) {
  SensorLog log;
  for (const runs::Sample& smp : run.samples) {
    if (smp.y.size() != noise.sigma().size())
      throw std::invalid_argument("sensor_log_of_run: the run has " + std::to_string(smp.y.size()) +
                                  " measurements per sample, the sensor set " + std::to_string(noise.sigma().size()));
    log.t.push_back(smp.t);
    log.y.push_back(noise.apply(smp.y));  // y_k read at t_k with u_k (sample.hpp)
    log.u.push_back(smp.u);
  }
  log.raw_samples = log.t.size();
  return log;
}

SensorLog read_sensor_log(const std::string& path, const SensorSet& set, const SensorLogOptions& opt) {
  std::vector<io::ColumnSpec> cols = sensor_log_columns(set);
  const int m = set.size();
  for (int i = 0; i < iu::n; ++i) cols[static_cast<std::size_t>(m + i)].optional = true;  // absence checked below
  io::LogReadOptions ro;
  ro.require_uniform = !(opt.resample_hz > 0.0);
  ro.resample_hint = opt.uniform_hint;
  const io::LogTable table = io::read_log_csv(path, cols, ro);
  const std::size_t n = table.time.size();
  SensorLog log;
  for (int i = 0; i < iu::n; ++i) {
    const auto ii = static_cast<std::size_t>(i);
    const std::string name = kInputNames[ii];
    if (!table.present[static_cast<std::size_t>(m + i)] && !opt.unmeasured[ii])
      throw InputError(path, "column '" + name + "'",
                       "missing; allowed: a `" + name + " [N m]` column, or the input declared unmeasured "
                       "(moto estimate --unmeasured-inputs " + name + ": held at the gain's u*)");
    log.input_measured[ii] = !opt.unmeasured[ii];
    log.input_column_ignored[ii] = opt.unmeasured[ii] && table.present[static_cast<std::size_t>(m + i)];
  }
  for (std::size_t c = 0; c < cols.size(); ++c)
    if (table.present[c] && table.file_units[c] != cols[c].unit)
      log.conversions.push_back(cols[c].name + " [" + table.file_units[c] + "] -> [" + cols[c].unit + "]");
  log.t = table.time;
  log.dt = table.dt;
  log.raw_samples = n;
  log.raw_dt = table.dt;
  log.raw_max_relative_jitter = table.max_relative_jitter;
  log.y.assign(n, Eigen::VectorXd(m));
  log.u.assign(n, Input::Zero());
  for (std::size_t k = 0; k < n; ++k) {
    for (int i = 0; i < m; ++i) log.y[k](i) = table.columns[static_cast<std::size_t>(i)][k];
    for (int i = 0; i < iu::n; ++i)
      if (log.input_measured[static_cast<std::size_t>(i)]) log.u[k](i) = table.columns[static_cast<std::size_t>(m + i)][k];
  }
  return opt.resample_hz > 0.0 ? resample_sensor_log(log, opt.resample_hz, path) : log;
}

SensorLog resample_sensor_log(const SensorLog& raw, double rate_hz, const std::string& path) {
  if (!(rate_hz > 0.0) || !std::isfinite(rate_hz))
    throw InputError("--resample-hz", "", std::to_string(rate_hz) + ": allowed a rate > 0 Hz");
  for (std::size_t k = 1; k < raw.t.size(); ++k)
    if (raw.t[k] - raw.t[k - 1] > kMaxResampleGap * raw.raw_dt) {
      std::ostringstream os;
      os << std::setprecision(6) << "gap of " << raw.t[k] - raw.t[k - 1] << " s before t = " << raw.t[k]
         << " s; allowed when resampling: periods up to " << kMaxResampleGap << " x the median " << raw.raw_dt
         << " s (split the log at the gap)";
      throw InputError(path, "column 'time'", os.str());
    }
  SensorLog out = raw;
  out.t.clear();
  out.y.clear();
  out.u.clear();
  out.resample_hz = rate_hz;
  out.dt = 1.0 / rate_hz;
  const double t0 = raw.t.front();
  const auto n = static_cast<std::size_t>(std::floor((raw.t.back() - t0) * rate_hz * (1.0 + 1e-12))) + 1;
  std::size_t k = 0;  // raw interval [t_k, t_k+1] holding t_j
  for (std::size_t j = 0; j < n; ++j) {
    const double t = std::min(t0 + static_cast<double>(j) / rate_hz, raw.t.back());
    while (k + 2 < raw.t.size() && raw.t[k + 1] <= t) ++k;
    const double w = (t - raw.t[k]) / (raw.t[k + 1] - raw.t[k]);  // in [0, 1]
    out.t.push_back(t);
    // Exactly the logged value at a logged time (w = 0, or w = 1 at the last sample).
    out.y.push_back(w == 0.0 ? raw.y[k] : w >= 1.0 ? raw.y[k + 1] : Eigen::VectorXd(raw.y[k] + w * (raw.y[k + 1] - raw.y[k])));
    out.u.push_back(w >= 1.0 ? raw.u[k + 1] : raw.u[k]);  // zero-order hold; the last sample at t_end
  }
  return out;
}

}  // namespace moto::bridge
