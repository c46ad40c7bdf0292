// The danger benchmark's orchestration (danger_bench.hpp, docs/danger.md "Benchmark").
#include "moto/danger/danger_bench.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <filesystem>
#include <mutex>
#include <ostream>
#include <stdexcept>
#include <thread>

#include "danger_internal.hpp"
#include "moto/bridge/estimation_run.hpp"
#include "moto/bridge/sensor_noise.hpp"
#include "moto/danger/thresholds_loader.hpp"
#include "moto/estimator/observer/design.hpp"
#include "moto/estimator/observer/observer.hpp"
#include "moto/estimator/observer/schedule.hpp"
#include "moto/estimator/state_scales.hpp"
#include "moto/estimator/units.hpp"
#include "moto/io/atomic_file.hpp"
#include "moto/io/input_error.hpp"
#include "moto/io/path_resolve.hpp"
#include "moto/io/sensor_loader.hpp"
#include "moto/io/weights_loader.hpp"
#include "moto/runs/realistic_plant.hpp"
#include "moto/runs/truth_log.hpp"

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
  SensorSet imu;
  DangerThresholds thr;
  obs::GainSchedule schedule;
  fs::path out;
};

std::vector<rider::Scenario> load_library(const DangerOptions& opt, const std::string& dir) {
  std::vector<std::string> files;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.is_regular_file() && e.path().extension() == ".toml") files.push_back(e.path().string());
  std::sort(files.begin(), files.end());
  std::vector<rider::Scenario> out;
  for (const auto& f : files) {
    rider::Scenario s = rider::load_scenario(f);
    if (!s.danger.present) throw InputError(f, "danger", "missing; allowed: every danger scenario has a [danger] table");
    if (!opt.only.empty() && std::find(opt.only.begin(), opt.only.end(), s.name) == opt.only.end()) continue;
    out.push_back(std::move(s));
  }
  if (out.empty()) throw InputError(dir, "", "no danger scenario (*.toml with [danger]) selected");
  return out;
}

std::vector<ImuSample> imu_samples(const SensorSet& set, const std::vector<Eigen::VectorXd>& y) {
  std::vector<ImuSample> v;
  v.reserve(y.size());
  for (const auto& row : y) v.push_back(imu_of(set, row));
  return v;
}

/// One scenario: plant, truth, observer, the two monitor passes, files.
DangerRun run_one(const Shared& sh, const rider::Scenario& s) {
  DangerRun r;
  r.scenario = s;
  runs::RealisticSettings st;
  st.settle_time = runs::kRealisticSettleTime;
  runs::RunOptions ro;
  ro.sensors = &sh.imu;
  const runs::RunRecord rec = runs::RealisticPlant(st).run(s, ro);
  if (rec.samples.size() < 2) throw std::runtime_error("the plant run has fewer than 2 samples (" + rec.status.message + ")");
  r.plant_status = rec.status;
  r.truth = event_truth(rec, s.vehicle);
  const std::vector<double> t = runs::sample_times(rec);
  r.riding_time = (r.truth.label == EventClass::safe ? t.back() : r.truth.t_impact) - t.front();
  const std::vector<Eigen::VectorXd> y = runs::measurements(rec);
  obs::ScheduledObserver ob(s.nominal_vehicle, ModelConfig{}, sh.schedule);
  bridge::SensorNoise noise(sh.imu, s.sample_rate, bridge::seed_from_label(s.name, sh.opt->seed));
  const bridge::EstimationResult e =
      bridge::run_estimation(rec, y, ob, noise, obs::paper_initial_estimate(s.nominal_vehicle, s.speed),
                             std::min(1.0, t.back() - t.front()), nominal_scales(s.nominal_vehicle, s.speed));
  const DangerModel m(s.nominal_vehicle, sh.thr, s.sample_rate);
  const MonitorTrace est = monitor_pass(m, e.X_hat, imu_samples(sh.imu, e.y));
  const MonitorTrace ideal = monitor_pass(m, runs::states(rec), imu_samples(sh.imu, y));
  r.estimated = judge(est, t, r.truth, sh.opt->arm_time);
  r.ideal = judge(ideal, t, r.truth, sh.opt->arm_time);
  const fs::path dir = sh.out / s.name;
  fs::create_directories(dir);
  runs::write_truth_log((dir / "truth.csv").string(), rec);
  write_monitor_csv((dir / "monitor.csv").string(), t, est, ideal);
  if (sh.opt->figures && r.truth.label != EventClass::safe) {
    plot_run((dir / "danger.png").string(), s.name, t, runs::states(rec), e.X_hat, r.truth, est, ideal);
    r.figure = (fs::path(s.name) / "danger.png").string();
  }
  return r;
}

}  // namespace

DangerResult run_danger(const DangerOptions& opt, std::ostream* progress) {
  const auto t0 = std::chrono::steady_clock::now();
  Shared sh;
  sh.opt = &opt;
  sh.scenarios = load_library(opt, find_input(opt.scenario_dir, "danger scenario directory"));
  sh.imu = io::load_sensor_set(find_input(opt.imu_sensors, "IMU sensor set"));
  sh.thr = load_thresholds(find_input(opt.thresholds, "danger thresholds file"));
  std::vector<double> grid;
  for (double v : opt.schedule_speeds_kph) grid.push_back(units::kph_to_mps(v));
  obs::DesignOptions dopt;
  dopt.rate_hz = 0.0;  // the continuous scheduled observer, as `moto paper`'s imu setting
  sh.schedule = obs::design_schedule(sh.scenarios.front().nominal_vehicle, ModelConfig{}, sh.imu, grid,
                                     io::load_weights(find_input(opt.weights, "weights file")), dopt);
  sh.out = fs::path(opt.out_dir);
  fs::create_directories(sh.out);
  fs::remove(sh.out / "report.md");  // a failed run must not leave an old, complete-looking report

  DangerResult res;
  res.runs.resize(sh.scenarios.size());
  std::vector<std::string> errors(sh.scenarios.size());
  std::atomic<std::size_t> next{0};
  std::mutex say;
  auto worker = [&] {
    for (std::size_t i = next++; i < sh.scenarios.size(); i = next++) {
      try {
        res.runs[i] = run_one(sh, sh.scenarios[i]);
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
    if (!e.empty()) throw std::runtime_error("moto danger: " + e);
  res.observer = "linear scheduled observer (RK4) on the IMU set with noise and bias, gain schedule " +
                 std::to_string(opt.schedule_speeds_kph.size()) + " designs, corrected profile";
  res.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  write_summary_json((sh.out / "summary.json").string(), res);
  const std::string md = danger_report(res, opt);
  io::write_file_atomic((sh.out / "report.md").string(), [&](std::ostream& os) { os << md; });
  return res;
}

}  // namespace moto::danger
