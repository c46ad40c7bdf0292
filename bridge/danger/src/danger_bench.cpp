// The danger benchmark's orchestration (danger_bench.hpp, docs/danger.md "Benchmark").
#include "moto/danger/danger_bench.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <memory>
#include <mutex>
#include <optional>
#include <ostream>
#include <stdexcept>
#include <thread>

#include "danger_internal.hpp"
#include "moto/danger/cause_onset.hpp"
#include "moto/bridge/sensor_noise.hpp"
#include "moto/danger/thresholds_loader.hpp"
#include "moto/estimator/observer/design.hpp"
#include "moto/estimator/observer/observer.hpp"
#include "moto/io/atomic_file.hpp"
#include "moto/io/input_error.hpp"
#include "moto/io/path_resolve.hpp"
#include "moto/io/sensor_loader.hpp"
#include "moto/io/weights_loader.hpp"
#include "moto/runs/realistic_plant.hpp"
#include "moto/runs/truth_log.hpp"
#include "moto/suite/setting_observers.hpp"

namespace moto::danger {

namespace fs = std::filesystem;

namespace {

std::string find_input(const std::string& given, const char* what) {
  const io::PathLookup l = io::find_upwards_from_cwd(given);
  if (!l.found) throw InputError(given, "", std::string(what) + " not found in the working directory or any parent");
  return *l.found;
}

/// Inputs shared read-only by the runs.
struct Shared {
  const DangerOptions* opt = nullptr;
  std::vector<rider::Scenario> scenarios;
  /// The riders' steering schedules (rider::ScheduleCache), handed to every scenario: the runs on one
  /// vehicle with the same weights design one grid (about 0.16e9 instructions per further rider).
  std::shared_ptr<rider::ScheduleCache> schedules = std::make_shared<rider::ScheduleCache>();
  SensorSet imu;
  DangerThresholds thr;
  std::vector<suite::Setting> settings;                    ///< the estimate columns
  std::unique_ptr<suite::ImuSettingObservers> observers;  ///< the suite's designs of those settings
  obs::DesignWeights kalman_w;                            ///< the Kalman filters' weights file (its [model] tyres)
  /// per scenario (index as `scenarios`): suite::scenario_inputs, hashed once right after loading
  std::vector<std::vector<suite::InputFile>> inputs;
  fs::path out;
};

}  // namespace

// Every --only name a scenario of the library (danger_internal.hpp).
void check_only(const std::vector<std::string>& only, const std::vector<std::string>& names, const std::string& dir) {
  std::string unknown;
  std::size_t n_unknown = 0;
  for (const std::string& n : only)
    if (std::find(names.begin(), names.end(), n) == names.end()) {
      unknown += (unknown.empty() ? "" : ", ") + n;
      ++n_unknown;
    }
  if (unknown.empty()) return;
  std::string allowed;
  if (names.size() <= kOnlyNamesListed)
    for (const std::string& n : names) allowed += (allowed.empty() ? "" : ", ") + n;
  else
    allowed = "one of the " + std::to_string(names.size()) + " scenario names in " + dir +
              " (each *.toml's [scenario] name; the shipped library's: docs/danger.md, \"Scenario library\")";
  throw InputError("--only", unknown,
                   std::string(n_unknown == 1 ? "no danger scenario of that name" : "no danger scenario of these names") +
                       "; allowed: " + allowed);
}

namespace {

/// The danger scenarios of directory `dir` (its *.toml, by file name) that opt.only selects, each
/// with the run context's schedule cache `schedules` (rider::Scenario::schedule_cache).
std::vector<rider::Scenario> load_library(const DangerOptions& opt, const std::string& dir,
                                          const std::shared_ptr<rider::ScheduleCache>& schedules) {
  std::vector<std::string> files;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.is_regular_file() && e.path().extension() == ".toml") files.push_back(e.path().string());
  std::sort(files.begin(), files.end());
  std::vector<rider::Scenario> out;
  std::vector<std::string> names;  // every scenario's, for the --only check
  for (const auto& f : files) {
    rider::Scenario s = rider::load_scenario(f);
    if (!s.danger.present) throw InputError(f, "danger", "missing; allowed: every danger scenario has a [danger] table");
    names.push_back(s.name);
    if (!opt.only.empty() && std::find(opt.only.begin(), opt.only.end(), s.name) == opt.only.end()) continue;
    s.schedule_cache = schedules;
    out.push_back(std::move(s));
  }
  check_only(opt.only, names, dir);
  if (out.empty()) throw InputError(dir, "", "no danger scenario (*.toml with [danger]) selected");
  return out;
}

std::vector<ImuSample> imu_samples(const SensorSet& set, const std::vector<Eigen::VectorXd>& y) {
  std::vector<ImuSample> v;
  v.reserve(y.size());
  for (const auto& row : y) v.push_back(imu_of(set, row));
  return v;
}

/// max |phi_hat - phi| [rad] over the samples in [arm_time, t_stop) (t_stop: the impact, or the end).
double lean_error_max(const std::vector<State>& X_hat, const std::vector<State>& X, const std::vector<double>& t,
                      double arm_time, double t_stop) {
  double e = 0.0;
  for (std::size_t k = 0; k < t.size() && t[k] < t_stop; ++k)
    if (t[k] >= arm_time) e = std::max(e, std::abs(X_hat[k](ix::phi) - X[k](ix::phi)));
  return e;
}

}  // namespace

// The over-bound count from the arm time to the stop (danger_internal.hpp).
void count_unhealthy(const EstimatePass& e, const std::vector<double>& t, double arm_time, double t_stop, DangerRun& r) {
  int n = 0;
  double first = -1.0;
  for (std::size_t k = 0; k < e.unhealthy.size() && t[k] < t_stop; ++k)
    if (t[k] >= arm_time && e.unhealthy[k]) {
      if (n++ == 0) first = t[k];
    }
  r.unhealthy_samples.push_back(n);
  r.t_unhealthy.push_back(first);
  r.has_health.push_back(!e.unhealthy.empty());
}

// Longest first, ties by index (danger_internal.hpp).
std::vector<std::size_t> dispatch_order(const std::vector<rider::Scenario>& scenarios) {
  std::vector<std::size_t> order(scenarios.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return scenarios[a].duration > scenarios[b].duration; });
  return order;
}

namespace {

/// Whether the setting is one of the Kalman filters, whose model is kalman_vehicle's (weights.hpp).
bool is_kalman(suite::Setting st) {
  return st == suite::Setting::ekf || st == suite::Setting::ukf || st == suite::Setting::ekf_aug ||
         st == suite::Setting::ukf_aug;
}

/// The Kalman weights' crown radii against every scenario's vehicle (obs::kalman_vehicle), before any
/// run: a radius not below its wheel's is an input error naming the file and the key, not an
/// exception inside a run's job thread.
void check_kalman_tyres(const Shared& sh, const std::string& file) {
  for (const rider::Scenario& s : sh.scenarios) {
    try {
      (void)obs::kalman_vehicle(s.nominal_vehicle, sh.kalman_w);
    } catch (const std::invalid_argument& e) {
      // e names the key (model.crown_radius_front / _rear) and its allowed range.
      throw InputError(file, "", std::string(e.what()) + " (vehicle of scenario '" + s.name + "')");
    }
    try {  // the monitor's steady-turn lean on those crowns (DangerModel: below half the CoM height)
      (void)DangerModel(obs::kalman_vehicle(s.nominal_vehicle, sh.kalman_w), sh.thr, s.sample_rate);
    } catch (const std::invalid_argument& e) {
      throw InputError(file, "model.crown_radius_front / model.crown_radius_rear",
                       std::string(e.what()) + " (vehicle of scenario '" + s.name + "')");
    }
  }
}

/// The scenario's nominal vehicle with the realistic plant's own tyre crown radii (its companion
/// file, runs::realistic_params_for): the machine the truth-state column's monitor reads.
VehicleParams plant_crowns(const rider::Scenario& s, const runs::RealisticSettings& st) {
  const sim::RealisticParams rp = runs::realistic_params_for(s, st);
  VehicleParams p = s.nominal_vehicle;
  p.front_wheel.crown_radius = rp.front_tyre.crown_radius;
  p.rear_wheel.crown_radius = rp.rear_tyre.crown_radius;
  return p;
}

/// One scenario: plant, truth, every observer, the monitor passes, files.
DangerRun run_one(const Shared& sh, std::size_t i) {
  const rider::Scenario& s = sh.scenarios[i];
  DangerRun r;
  r.scenario = s;
  r.inputs = sh.inputs[i];
  const runs::RealisticSettings st = runs::danger_truth_settings();
  runs::RunOptions ro;
  ro.sensors = &sh.imu;
  const runs::RunRecord rec = runs::RealisticPlant(st).run(s, ro);
  if (rec.samples.size() < 2) throw std::runtime_error("the plant run has fewer than 2 samples (" + rec.status.message + ")");
  r.plant_status = rec.status;
  r.truth = event_truth(rec, s.vehicle);
  const std::vector<double> t = runs::sample_times(rec);
  r.riding_time = (r.truth.label == EventClass::safe ? t.back() : r.truth.t_impact) - t.front();
  r.t_cause = cause_onset(rec, s);
  if (r.truth.label != EventClass::safe && r.t_cause >= 0.0) {
    r.cause_after_impact = r.t_cause > r.truth.t_impact;
    if (!r.cause_after_impact) r.lead_bound = r.truth.t_impact - r.t_cause;
  }
  // The cause onset the warnings are judged against (monitor_pass.hpp, Detection): none after the impact.
  const double t_judge = r.cause_after_impact ? -1.0 : r.t_cause;
  const std::vector<Eigen::VectorXd> y = runs::measurements(rec);
  // The monitor reads each pass's states with that observer's own vehicle: the Kalman filters' with
  // their tyres (round with crown radii, docs/danger_history.md "Round tyres in the filters"), the others'
  // the nominal one; a thin-disc reading of a round-tyre estimate sees its spins as drive slip.
  const DangerModel m(s.nominal_vehicle, sh.thr, s.sample_rate);
  std::optional<DangerModel> m_kalman;  // only with a Kalman column (its tyres checked by check_kalman_tyres)
  if (std::any_of(sh.settings.begin(), sh.settings.end(), is_kalman))
    m_kalman.emplace(obs::kalman_vehicle(s.nominal_vehicle, sh.kalman_w), sh.thr, s.sample_rate);
  const State X0 = obs::paper_initial_estimate(s.nominal_vehicle, s.speed);
  const std::size_t n_obs = sh.settings.size();
  const std::vector<State> X_true = runs::states(rec);
  const double t_stop = r.truth.label == EventClass::safe ? 1e300 : r.truth.t_impact;
  std::vector<EstimatePass> est(n_obs);
  std::vector<MonitorTrace> traces(n_obs + 1);
  for (std::size_t i = 0; i < n_obs; ++i) {
    std::string description;
    const std::unique_ptr<obs::Observer> ob = sh.observers->make(sh.settings[i], s, X0, description);
    // Every observer sees the same noise realisation (one seed per scenario), as the suite's IMU settings.
    bridge::SensorNoise noise(sh.imu, s.sample_rate, bridge::seed_from_label(s.name, sh.opt->seed));
    est[i] = estimate_pass(rec, y, *ob, noise, X0);
    traces[i] = monitor_pass(is_kalman(sh.settings[i]) ? *m_kalman : m, est[i].X_hat, imu_samples(sh.imu, est[i].y));
    r.estimated.push_back(judge(traces[i], t, r.truth, sh.opt->arm_time, t_judge));
    r.t_failure.push_back(est[i].t_failure);
    r.failure.push_back(est[i].failure);
    r.cpu_seconds.push_back(est[i].cpu_seconds);
    r.lean_error_max.push_back(lean_error_max(est[i].X_hat, X_true, t, sh.opt->arm_time, t_stop));
    count_unhealthy(est[i], t, sh.opt->arm_time, t_stop, r);
  }
  // The truth-state column: the plant's states, clean IMU and the plant's own tyre loads, slips
  // and camber (a perfect estimator's), not the thin-disc model's reading of the truth states; its
  // steady-turn lean that of the plant's own crown radii (docs/danger.md, "Indicators").
  const std::vector<TyreReading> tyres = plant_tyres(rec);
  traces[n_obs] = monitor_pass(DangerModel(plant_crowns(s, st), sh.thr, s.sample_rate), X_true,
                               imu_samples(sh.imu, y), &tyres);
  r.ideal = judge(traces[n_obs], t, r.truth, sh.opt->arm_time, t_judge);
  std::vector<NamedPass> passes;
  for (std::size_t i = 0; i < n_obs; ++i) passes.push_back({suite::to_string(sh.settings[i]), &est[i].X_hat, &traces[i]});
  passes.push_back({"truth", &X_true, &traces[n_obs]});
  const fs::path dir = sh.out / s.name;
  fs::create_directories(dir);
  runs::write_truth_log((dir / "truth.csv").string(), rec);
  write_monitor_csv((dir / "monitor.csv").string(), t, passes);
  std::vector<std::string> health_names;
  std::vector<const EstimatePass*> health_est;
  for (std::size_t i = 0; i < n_obs; ++i)
    if (!est[i].unhealthy.empty()) health_names.push_back(passes[i].name), health_est.push_back(&est[i]);
  if (!health_est.empty()) write_health_csv((dir / "health.csv").string(), t, health_names, health_est);
  if (sh.opt->figures && needs_figure(r)) {
    plot_run((dir / "danger.png").string(), r, t, passes, sh.opt->arm_time);
    r.figure = (fs::path(s.name) / "danger.png").string();
  }
  return r;
}

}  // namespace

DangerResult run_danger(const DangerOptions& opt, std::ostream* progress) {
  const auto t0 = std::chrono::steady_clock::now();
  Shared sh;
  sh.opt = &opt;
  sh.scenarios = load_library(opt, find_input(opt.scenario_dir, "danger scenario directory"), sh.schedules);
  sh.imu = io::load_sensor_set(find_input(opt.imu_sensors, "IMU sensor set"));
  sh.thr = load_thresholds(find_input(opt.thresholds, "danger thresholds file"));
  for (const std::string& name : opt.observers) {
    try {
      sh.settings.push_back(suite::parse_setting(name));
    } catch (const std::invalid_argument& e) {
      throw InputError("--observers", name, e.what());
    }
  }
  if (sh.settings.empty()) throw InputError("--observers", "", "empty; allowed: imu, ekf, ukf, fixed, extended");
  const std::string kalman_file = find_input(opt.kalman_weights, "Kalman weights file");
  sh.kalman_w = io::load_weights(kalman_file);
  check_kalman_tyres(sh, kalman_file);
  try {
    sh.observers = std::make_unique<suite::ImuSettingObservers>(
        sh.scenarios, sh.imu, opt.schedule_speeds_kph, io::load_weights(find_input(opt.weights, "weights file")),
        sh.kalman_w, sh.settings);
  } catch (const std::invalid_argument& e) {
    throw InputError("--observers", "", e.what());
  }
  DangerResult res;
  for (suite::Setting st : sh.settings) {  // the descriptions, before any run
    std::string d;
    const rider::Scenario& s0 = sh.scenarios.front();
    sh.observers->make(st, s0, obs::paper_initial_estimate(s0.nominal_vehicle, s0.speed), d);
    res.observer_names.push_back(suite::to_string(st));
    res.observers.push_back(d);
  }
  // The realistic plant's companion data of every scenario's vehicle (its [realistic] file),
  // refused here, before the directory, rather than by a job after others have written their runs.
  for (const rider::Scenario& s : sh.scenarios) (void)runs::realistic_params_for(s);
  // The scenario and vehicle files of every run (danger always runs the realistic plant), hashed
  // once here, right after loading and checking them.
  for (const rider::Scenario& s : sh.scenarios)
    sh.inputs.push_back(suite::scenario_inputs(s, /*realistic_plant=*/true));
  sh.out = fs::path(opt.out_dir);
  if (opt.commit_out_dir) opt.commit_out_dir();
  else fs::create_directories(sh.out);
  for (const char* last : {"report.md", "summary.json"})  // a failed run must not leave an old, complete-looking report
    fs::remove(sh.out / last);

  res.runs.resize(sh.scenarios.size());
  std::vector<std::string> errors(sh.scenarios.size());
  const std::vector<std::size_t> order = dispatch_order(sh.scenarios);
  std::atomic<std::size_t> next{0};
  std::mutex say;
  auto worker = [&] {
    for (std::size_t n = next++; n < order.size(); n = next++) {
      const std::size_t i = order[n];
      try {
        res.runs[i] = run_one(sh, i);
        std::lock_guard<std::mutex> lock(say);
        if (progress) *progress << "moto danger: " << sh.scenarios[i].name << ": " << to_string(res.runs[i].truth.label) << std::endl;
      } catch (const std::exception& e) {
        errors[i] = sh.scenarios[i].name + ": " + e.what();
      }
    }
  };
  const unsigned hw = std::max(1u, std::thread::hardware_concurrency());
  res.jobs = std::max(1, std::min<int>(opt.jobs > 0 ? opt.jobs : static_cast<int>(hw), static_cast<int>(sh.scenarios.size())));
  std::vector<std::thread> pool;
  for (int i = 0; i < res.jobs; ++i) pool.emplace_back(worker);
  for (auto& th : pool) th.join();
  for (const auto& e : errors)
    if (!e.empty()) throw std::runtime_error(e);  // the command's name: the CLI's prefix
  res.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  write_summary_json((sh.out / "summary.json").string(), res);
  const std::string md = danger_report(res, opt);
  io::write_file_atomic((sh.out / "report.md").string(), [&](std::ostream& os) { os << md; });
  return res;
}

}  // namespace moto::danger
