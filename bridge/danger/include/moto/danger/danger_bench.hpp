// The danger benchmark (`moto danger`, docs/danger.md "Benchmark"): every scenario of
// scenarios/danger on the realistic plant with the IMU sensor set (noise and bias synthesized),
// one or more observers of the suite's IMU settings (the linear scheduled observer `imu`, the
// Kalman filters `ekf`, `ukf`; moto/suite/setting_observers.hpp), the danger monitor on each
// observer's estimates and, as the bound any estimator could reach, on the plant's truth states
// with the clean IMU; the event truth of each run, detections and lead times per class, false
// warnings on the safe runs, a report with tuning and held-out columns and a figure per dangerous run
// and per falsely-warned safe run.
#pragma once

#include <cstdint>
#include <functional>
#include <iosfwd>
#include <string>
#include <vector>

#include "moto/danger/event_truth.hpp"
#include "moto/danger/monitor_pass.hpp"
#include "moto/rider/scenario.hpp"
#include "moto/runs/run_record.hpp"
#include "moto/suite/paper_suite.hpp"  // suite::InputFile

namespace moto::danger {

struct DangerOptions {
  std::string scenario_dir = "scenarios/danger";   ///< every *.toml with a [danger] table, sorted by name
  std::vector<std::string> only;                   ///< scenario names to run (empty: all)
  std::string out_dir = "danger_out";
  /// Called once everything is loaded and validated, just before out_dir is first written (the
  /// CLI's OutputDirectory). Empty: the benchmark makes out_dir itself (create_directories).
  std::function<void()> commit_out_dir;
  std::string imu_sensors = "data/sensors/imu.toml";
  std::string weights = "data/weights/default.toml";          ///< Luenberger weights (imu, fixed, extended)
  /// Q, R of the Kalman filters (ekf, ukf): kalman.toml with the tyre-force intensities set on the tuning split
  std::string kalman_weights = "data/danger/kalman.toml";
  /// Observer settings of the estimate columns, in report order (suite names: imu, ekf, ukf, fixed, extended).
  std::vector<std::string> observers{"imu", "ekf", "ukf"};
  std::string thresholds = "data/danger/thresholds.toml";
  std::vector<double> schedule_speeds_kph{10, 20, 30, 40, 50, 60, 70, 80, 90, 100, 110, 120, 130, 140, 150, 160};
  std::uint64_t seed = 20241010;  ///< base seed of the IMU noise (per run: seed_from_label(name))
  double arm_time = 1.0;          ///< [s] warnings before this are ignored (the observer starts from the paper's estimate)
  bool figures = true;            ///< gnuplot figures (PNG and SVG)
  int jobs = 0;                   ///< parallel runs (0: hardware threads)
};

struct DangerRun {
  rider::Scenario scenario;
  runs::RunStatus plant_status;
  EventTruth truth;
  double riding_time = 0.0;   ///< [s] logged duration (to the impact or the end)
  /// [s] when the danger's cause begins (cause_onset.hpp; < 0: no input action and no patch)
  double t_cause = -1.0;
  /// [s] physical lead bound t_impact - t_cause of a dangerous run with a cause onset at or before
  /// its impact (< 0: none; see cause_after_impact)
  double lead_bound = -1.0;
  /// a dangerous run whose cause onset comes after its impact (the manoeuvre itself fell before the
  /// scheduled action): no bound, and its warnings are judged as those of a run without a cause onset
  bool cause_after_impact = false;
  /// per observer (DangerResult::observer_names): monitor on its estimates and the noisy IMU
  std::vector<Detection> estimated;
  /// [s] per observer: when it threw or went non-finite (< 0: never; the estimate is held after)
  std::vector<double> t_failure;
  std::vector<std::string> failure;    ///< per observer: what failed (empty: nothing)
  std::vector<double> cpu_seconds;     ///< [s] per observer: thread CPU time of its update loop
  /// [rad] per observer: max |phi_hat - phi| from the arm time to the impact (or the end): how far
  /// the estimated lean, which every roll indicator and the lean gate read, strays from the truth
  std::vector<double> lean_error_max;
  /// per observer: samples from the arm time to the impact (or the end) at which a Kalman filter's
  /// NIS is over its bound (nis_health.hpp; 0 for another observer or a filter never over it),
  /// and the first such sample's time [s] (< 0: none)
  std::vector<int> unhealthy_samples;
  std::vector<double> t_unhealthy;
  std::vector<bool> has_health;  ///< per observer: a Kalman filter with a health flag (shorter or empty: none)
  Detection ideal;            ///< monitor on the plant's truth states and the clean IMU
  std::string figure;         ///< PNG relative to out_dir, the SVG beside it (runs with a figure; empty: none)
  std::vector<suite::InputFile> inputs;  ///< the run's scenario and vehicle files (suite::scenario_inputs, realistic plant)
};

struct DangerResult {
  std::vector<DangerRun> runs;  ///< in scenario order
  double wall_seconds = 0.0;
  int jobs = 0;
  std::vector<std::string> observer_names;  ///< setting name of each estimate column
  std::vector<std::string> observers;       ///< one line per estimate column: which estimator it used
};

/// Runs the benchmark and writes out_dir/report.md (last, atomically), out_dir/summary.json and
/// out_dir/<scenario>/{truth.csv, monitor.csv} and, for a dangerous run or a safe run on which a pass
/// warned, danger.png and danger.svg. Throws moto::InputError for bad input
/// files (before any run) and std::runtime_error naming a failed run.
DangerResult run_danger(const DangerOptions& opt, std::ostream* progress);

/// The report (summary table first) of a finished benchmark.
std::string danger_report(const DangerResult& r, const DangerOptions& opt);

}  // namespace moto::danger
