#include "moto/bridge/offline_estimate.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <memory>
#include <sstream>
#include <stdexcept>

#include "moto/estimator/equilibrium.hpp"
#include "moto/estimator/observer/augmented_observer.hpp"
#include "moto/estimator/observer/augmentation_text.hpp"
#include "moto/estimator/observer/augmented_tv_observer.hpp"
#include "moto/estimator/observer/observer.hpp"
#include "moto/estimator/units.hpp"
#include "moto/io/atomic_file.hpp"
#include "moto/io/augmented_gain_io.hpp"
#include "moto/io/finite_output.hpp"
#include "moto/io/input_file.hpp"
#include "moto/io/gain_io.hpp"
#include "moto/io/input_error.hpp"
#include "moto/io/vehicle_hash.hpp"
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
  const Input u_star = d.u_star;
  step_over_log(*observer, p, log, s, [&](double) { return u_star; });
  return s;
}

double initial_speed(const EstimateOptions& opt, double design_speed) {
  const double V = opt.initial_speed > 0.0 ? opt.initial_speed : design_speed;
  if (!std::isfinite(V) || V > kMaxEquilibriumSpeed)
    throw std::invalid_argument("initial speed " + std::to_string(units::mps_to_kph(V)) + " km/h; allowed: (0, " +
                                std::to_string(units::mps_to_kph(kMaxEquilibriumSpeed)) + "] km/h");
  return V;
}

void step_over_log(obs::Observer& observer, const VehicleParams& p, const SensorLog& log, EstimateSeries& s,
                   const HeldInput& u_star) {
  observer.reset(obs::paper_initial_estimate(p, s.initial_speed));  // paper sec. 5
  s.t = log.t;
  s.X_hat.clear();
  s.X_hat.reserve(log.t.size());
  const bool all_measured = std::all_of(log.input_measured.begin(), log.input_measured.end(), [](bool b) { return b; });
  for (std::size_t k = 0; k < log.t.size(); ++k) {
    Input u = log.u[k];
    if (!all_measured) {  // an unmeasured input is held at the gain's u* (header)
      const Input held = u_star(observer.estimate()(ix::v_x));
      for (int i = 0; i < iu::n; ++i)
        if (!log.input_measured[static_cast<std::size_t>(i)]) u(i) = held(i);
    }
    s.X_hat.push_back(observer.update({log.t[k], u, log.y[k]}));
  }
}

std::string check_gain_vehicle(const GainFile& g, const std::string& vehicle_file, const VehicleParams& p) {
  const std::string allowed = "; allowed: a gain designed for this vehicle (moto design --vehicle " + vehicle_file + ")";
  if (!g.vehicle_hash.empty()) {
    const std::string h = io::vehicle_hash(p);
    if (h != g.vehicle_hash)
      throw InputError(g.path, "vehicle_hash",
                       "the gain was designed on vehicle parameters " + g.vehicle_hash + " ('" + g.vehicle_name() +
                           "'), but " + vehicle_file + " has " + h + " ('" + p.name + "')" + allowed);
    if (g.vehicle_name() != p.name)
      return g.path + ": the gain's vehicle name '" + g.vehicle_name() + "' differs from " + vehicle_file + "'s '" + p.name +
             "', but the parameters are the same (" + h + "); proceeding";
    return "";
  }
  // An older file records the vehicle only by its [vehicle] name: a gain designed for another
  // machine would converge to the wrong equilibrium without a sign.
  if (g.vehicle_name() != p.name)
    throw InputError(g.path, g.vehicle_key(),
                     "the gain was designed for vehicle '" + g.vehicle_name() + "', but " + vehicle_file + " is '" + p.name + "'" + allowed);
  return g.path + ": no vehicle_hash (written by an older moto design); the vehicle was checked by name only, not by its parameters";
}

void write_estimate_rows(std::ostream& os, const std::string& path, const std::vector<double>& t,
                         const std::vector<State>& X_hat) {
  if (t.size() != X_hat.size())
    throw std::invalid_argument(path + ": " + std::to_string(t.size()) + " times and " + std::to_string(X_hat.size()) +
                                " estimates; allowed: one estimate per time");
  std::vector<std::string> columns{"time"};
  for (int i = 0; i < ix::n; ++i) columns.emplace_back(kStateNames[static_cast<std::size_t>(i)]);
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
}

void write_estimate_csv(const std::string& path, const std::vector<double>& t, const std::vector<State>& X_hat) {
  if (t.size() != X_hat.size())  // before the temporary is opened
    throw std::invalid_argument(path + ": " + std::to_string(t.size()) + " times and " + std::to_string(X_hat.size()) +
                                " estimates; allowed: one estimate per time");
  io::write_file_atomic(path, [&](std::ostream& os) { write_estimate_rows(os, path, t, X_hat); });
}

GainFile load_gain_file(const std::string& path) {
  GainFile g;
  g.path = path;
  const io::GainFileHeader h = io::read_gain_file_header(path);
  g.vehicle_hash = h.vehicle_hash;
  if (h.format == "moto.observer_gain") {
    g.design = io::load_gain_json(path);
  } else if (h.format == "moto.gain_schedule") {
    g.kind = GainFile::Kind::schedule;
    g.schedule = io::load_schedule_json(path);
    g.design = g.schedule.designs.front();
  } else if (h.format == "moto.augmented_gain") {
    g.kind = GainFile::Kind::augmented;
    g.augmented = io::load_augmented_gain_json(path);
    g.design = g.augmented.base;
  } else {
    throw InputError(path, "format",
                     "found '" + h.format + "'; allowed: 'moto.observer_gain', 'moto.gain_schedule', 'moto.augmented_gain' (moto design)");
  }
  return g;
}

namespace {
/// Index of the schedule design nearest to V [m/s].
std::size_t nearest_design(const obs::GainSchedule& s, double V) {
  std::size_t best = 0;
  for (std::size_t i = 1; i < s.designs.size(); ++i)
    if (std::abs(s.designs[i].speed - V) < std::abs(s.designs[best].speed - V)) best = i;
  return best;
}

EstimateSeries estimate_schedule(const VehicleParams& p, const GainFile& g, const SensorLog& log, const EstimateOptions& opt) {
  if (!(opt.initial_speed > 0.0))
    throw std::invalid_argument("--initial-speed-kph: required with a gain schedule (" + g.path +
                                "), which has no single design speed; allowed: the speed at the log's start (0, " +
                                std::to_string(units::mps_to_kph(kMaxEquilibriumSpeed)) + "] km/h");
  EstimateSeries s;
  s.initial_speed = initial_speed(opt, 0.0);
  std::ostringstream os;
  os << std::setprecision(4) << "gain schedule " << units::mps_to_kph(g.schedule.min_speed()) << ".."
     << units::mps_to_kph(g.schedule.max_speed()) << " km/h (" << g.schedule.designs.size()
     << " designs), linear scheduled observer at the estimated v_x (continuous, RK4)";
  s.form_reason = os.str();
  obs::ScheduledObserver o(p, g.design.cfg, g.schedule, obs::ScheduledObserver::Model::linear);
  obs::ScheduledPoint pt = obs::interpolate(g.schedule, s.initial_speed);
  step_over_log(o, p, log, s, [&](double v_x) {
    obs::interpolate_into(g.schedule, v_x, pt);
    return pt.u_star;
  });
  return s;
}

EstimateSeries estimate_augmented(const VehicleParams& p, const GainFile& g, const SensorLog& log, const EstimateOptions& opt) {
  const obs::AugmentedDesign& d = g.augmented;
  bool on_grid = d.dt > 0.0;
  for (std::size_t k = 1; k < log.t.size() && on_grid; ++k)
    on_grid = std::abs(log.t[k] - log.t[k - 1] - d.dt) <= 1e-9 * d.dt;  // the discrete runtime's own dt check
  EstimateSeries s;
  s.form = on_grid ? ObserverForm::discrete : ObserverForm::continuous;
  s.form_reason = on_grid ? "augmented '" + d.augmentation.name + "', every logged period is the design's dt; discrete"
                          : "augmented '" + d.augmentation.name + "', log not on the design's sample grid; continuous";
  s.step_dt = on_grid ? d.dt : 0.0;
  s.initial_speed = initial_speed(opt, d.base.speed);
  const Input u_star = d.base.u_star;
  const HeldInput held = [&](double) { return u_star; };
  // The file's prior_std: the time-varying gain (docs/observer.md sec. 11.1) on the DARE's Qd, Rd, which
  // the gains loader requires with prior_std (no silent fall-back to the steady gain).
  const bool time_varying = on_grid && d.augmentation.has_prior();
  const obs::AugmentationText text = obs::describe(d.augmentation, d.base.sensors);  // the file's own states and runtime
  if (opt.calibration != nullptr && !on_grid)  // AugmentedLinearObserver has no disturbance start
    throw InputError("--standstill", "log",
                     "the log is not on the design's sample grid (continuous form); allowed: a log every period of which is the "
                     "design's dt (the discrete augmented observer)");
  if (time_varying) {
    s.form_reason += text.runtime;
    obs::AugmentedTimeVaryingObserver o({d});
    if (opt.calibration != nullptr) apply_standstill_calibration(d, *opt.calibration, o);  // docs/observer.md sec. 11.9
    step_over_log(o, p, log, s, held);
    s.disturbances = o.disturbances();
  } else if (on_grid) {
    obs::AugmentedDiscreteObserver o(d);
    if (opt.calibration != nullptr)  // the steady gain has no prior: only the means start d
      o.set_disturbances(calibrated_disturbances(*opt.calibration, d.augmentation.size()));
    step_over_log(o, p, log, s, held);
    s.disturbances = o.disturbances();
  } else {
    s.form_reason += obs::unused_text(d.augmentation, "continuous form");  // said, not dropped silently
    obs::AugmentedLinearObserver o(d);
    step_over_log(o, p, log, s, held);
    s.disturbances = o.disturbances();
  }
  s.form_reason += "; disturbance states: " + text.states;
  s.augmentation = d.augmentation;
  return s;
}
}  // namespace

EstimateSeries estimate_gain(const VehicleParams& p, const GainFile& g, const SensorLog& log, const EstimateOptions& opt) {
  if (opt.calibration != nullptr && g.kind != GainFile::Kind::augmented)  // no gyro-bias state (run_estimate_files says so first)
    throw InputError("--standstill", "observer", g.path + " is not an augmented gains JSON; allowed: `moto design --augmentation`");
  if (g.kind == GainFile::Kind::schedule) return estimate_schedule(p, g, log, opt);
  if (g.kind == GainFile::Kind::augmented) return estimate_augmented(p, g, log, opt);
  return estimate_log(p, g.design, log, opt);
}

EstimateRun run_estimate_files(const EstimateFiles& f, const EstimateOptions& opt) {
  io::check_output_not_input({"--out", f.out},
                             {{"--vehicle", f.vehicle}, {"--observer", f.gain}, {"--log", f.log}, {"--standstill", f.standstill}});
  EstimateRun r;
  r.p = io::load_vehicle(f.vehicle);
  r.gain = load_gain_file(f.gain);
  r.vehicle_warning = check_gain_vehicle(r.gain, f.vehicle, r.p);
  if (r.gain.kind == GainFile::Kind::schedule && opt.initial_speed > 0.0)
    r.gain.design = r.gain.schedule.designs[nearest_design(r.gain.schedule, opt.initial_speed)];
  r.log = read_sensor_log(f.log, r.gain.design.sensors, f.log_options);
  EstimateOptions o = opt;
  if (!f.standstill.empty()) {
    if (r.gain.kind != GainFile::Kind::augmented)
      throw InputError("--standstill", "observer",
                       f.gain + " is not an augmented gains JSON; allowed: `moto design --augmentation` with a gyro-bias state");
    r.standstill = read_standstill_record(f.standstill, r.gain.augmented, r.p.g);
    o.calibration = &r.standstill->calibration;
  }
  r.series = estimate_gain(r.p, r.gain, r.log, o);
  return r;
}

EstimateSeries estimate_files(const EstimateFiles& f, const EstimateOptions& opt) {
  EstimateRun r = run_estimate_files(f, opt);
  write_estimate_csv(f.out, r.series.t, r.series.X_hat);  // last: every refusal above leaves nothing behind
  return std::move(r.series);
}

}  // namespace moto::bridge
