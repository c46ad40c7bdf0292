#include "moto/bridge/offline_estimate.hpp"

#include <cmath>
#include <iomanip>
#include <memory>
#include <sstream>
#include <stdexcept>

#include "moto/estimator/equilibrium.hpp"
#include "moto/estimator/observer/observer.hpp"
#include "moto/estimator/units.hpp"
#include "moto/io/atomic_file.hpp"
#include "moto/io/finite_output.hpp"
#include "moto/io/input_file.hpp"
#include "moto/io/gain_io.hpp"
#include "moto/io/input_error.hpp"
#include "moto/io/vehicle_loader.hpp"

namespace moto::bridge {

const char* to_string(ObserverForm f) { return f == ObserverForm::discrete ? "discrete" : "continuous"; }

ObserverForm choose_form(const obs::ObserverDesign& d, double log_dt, std::string* reason) {
  std::ostringstream os;
  os << std::setprecision(6);
  ObserverForm form = ObserverForm::continuous;
  if (!d.discrete) {
    os << "the gain has no discrete part; continuous observer (eq. 50a, exact ZOH per logged interval)";
  } else if (std::abs(log_dt - d.discrete->dt) <= io::kMaxRelativeJitter * d.discrete->dt) {
    // Same tolerance as the per-sample jitter bound of the log itself: a log accepted at that rate
    // is, to the same accuracy, sampled at the design's rate.
    form = ObserverForm::discrete;
    os << "log rate " << 1.0 / log_dt << " Hz matches the discrete gain's " << d.discrete->rate_hz
       << " Hz within " << io::kMaxRelativeJitter * 100 << " %; discrete current-estimate observer";
  } else {
    os << "log rate " << 1.0 / log_dt << " Hz differs from the discrete gain's " << d.discrete->rate_hz
       << " Hz by more than " << io::kMaxRelativeJitter * 100
       << " %; continuous observer (eq. 50a, exact ZOH per logged interval)";
  }
  if (reason) *reason = os.str();
  return form;
}

EstimateSeries estimate_log(const VehicleParams& p, const obs::ObserverDesign& d, const SensorLog& log,
                            const EstimateOptions& opt) {
  const std::size_t n = log.t.size();
  if (n < 2 || log.y.size() != n || log.u.size() != n)
    throw std::invalid_argument("estimate_log: the log needs at least 2 samples with one measurement and one input each");
  for (const Eigen::VectorXd& y : log.y)
    if (y.size() != d.outputs())
      throw std::invalid_argument("estimate_log: measurement of " + std::to_string(y.size()) + " entries; the gain's sensor set '" +
                                  d.sensors.name + "' has " + std::to_string(d.outputs()));
  EstimateSeries s;
  s.initial_speed = initial_speed(opt, d.speed);
  s.form = choose_form(d, log.dt, &s.form_reason);
  std::unique_ptr<obs::Observer> observer;
  if (s.form == ObserverForm::discrete) {
    // Each logged period is within kMaxRelativeJitter of the median, the median within it of the
    // design's dt, so a period is within (1 + j)^2 - 1 of dt (the discrete step uses dt itself).
    const double j = io::kMaxRelativeJitter;
    observer = obs::make_discrete_observer(d, (1.0 + j) * (1.0 + j) - 1.0);
    s.step_dt = d.discrete->dt;
  } else {
    observer = std::make_unique<obs::LinearObserver>(d);
  }
  step_over_log(*observer, p, log, s);
  return s;
}

double initial_speed(const EstimateOptions& opt, double design_speed) {
  const double V = opt.initial_speed > 0.0 ? opt.initial_speed : design_speed;
  if (!std::isfinite(V) || V > kMaxEquilibriumSpeed)
    throw std::invalid_argument("initial speed " + std::to_string(units::mps_to_kph(V)) + " km/h; allowed: (0, " +
                                std::to_string(units::mps_to_kph(kMaxEquilibriumSpeed)) + "] km/h");
  return V;
}

void step_over_log(obs::Observer& observer, const VehicleParams& p, const SensorLog& log, EstimateSeries& s) {
  observer.reset(obs::paper_initial_estimate(p, s.initial_speed));  // paper sec. 5
  s.t = log.t;
  s.X_hat.clear();
  s.X_hat.reserve(log.t.size());
  for (std::size_t k = 0; k < log.t.size(); ++k) s.X_hat.push_back(observer.update({log.t[k], log.u[k], log.y[k]}));
}

void check_gain_vehicle(const std::string& gain_file, const std::string& key, const std::string& designed_for,
                        const std::string& vehicle_file, const VehicleParams& p) {
  // The gain records the vehicle only by its [vehicle] name (design.cpp: vehicle_name = p.name);
  // a gain designed for another machine would converge to the wrong equilibrium without a sign.
  if (designed_for != p.name)
    throw InputError(gain_file, key,
                     "the gain was designed for vehicle '" + designed_for + "', but " + vehicle_file + " is '" + p.name +
                         "'; allowed: a gain designed for this vehicle (moto design --vehicle " + vehicle_file + ")");
}

void write_estimate_csv(const std::string& path, const std::vector<double>& t, const std::vector<State>& X_hat) {
  if (t.size() != X_hat.size())
    throw std::invalid_argument(path + ": " + std::to_string(t.size()) + " times and " + std::to_string(X_hat.size()) +
                                " estimates; allowed: one estimate per time");
  std::vector<std::string> columns{"time"};
  for (int i = 0; i < ix::n; ++i) columns.emplace_back(kStateNames[static_cast<std::size_t>(i)]);
  io::write_file_atomic(path, [&](std::ostream& os) {
    os << std::setprecision(17);  // round trip exact
    os << "time [s]";
    for (int i = 0; i < ix::n; ++i) os << "," << kStateNames[static_cast<std::size_t>(i)] << " [" << kStateUnits[static_cast<std::size_t>(i)] << "]";
    os << "\n";
    for (std::size_t k = 0; k < t.size(); ++k) {
      // A 1e308 gain entry or log cell can overflow the estimate: refused, first bad row and column.
      Eigen::Matrix<double, 1 + ix::n, 1> row;
      row << t[k], X_hat[k];
      io::require_finite_row(path, k + 2, row, columns);
      os << t[k];
      for (int i = 0; i < ix::n; ++i) os << "," << X_hat[k](i);
      os << "\n";
    }
  });
}

EstimateSeries estimate_files(const EstimateFiles& f, const EstimateOptions& opt) {
  io::check_output_not_input({"--out", f.out}, {{"--vehicle", f.vehicle}, {"--observer", f.gain}, {"--log", f.log}});
  const VehicleParams p = io::load_vehicle(f.vehicle);
  const obs::ObserverDesign d = io::load_gain_json(f.gain);
  check_gain_vehicle(f.gain, "vehicle", d.vehicle_name, f.vehicle, p);
  const SensorLog log = read_sensor_log(f.log, d.sensors);
  EstimateSeries s = estimate_log(p, d, log, opt);
  write_estimate_csv(f.out, s.t, s.X_hat);  // last: every refusal above leaves nothing behind
  return s;
}

}  // namespace moto::bridge
