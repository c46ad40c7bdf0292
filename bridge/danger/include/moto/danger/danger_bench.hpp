// The danger benchmark (`moto danger`, docs/danger.md "Benchmark"): every scenario of
// scenarios/danger on the realistic plant with the IMU sensor set (noise and bias synthesized),
// the linear scheduled observer on the IMU set, the danger monitor on its estimates and, as the
// bound any estimator could reach, on the plant's truth states with the clean IMU; the event truth
// of each run, detections and lead times per class, false warnings on the safe runs, a report with
// tuning and held-out columns and a figure per dangerous run.
#pragma once

#include <cstdint>
#include <iosfwd>
#include <string>
#include <vector>

#include "moto/danger/event_truth.hpp"
#include "moto/danger/monitor_pass.hpp"
#include "moto/rider/scenario.hpp"
#include "moto/runs/run_record.hpp"

namespace moto::danger {

struct DangerOptions {
  std::string scenario_dir = "scenarios/danger";   ///< every *.toml with a [danger] table, sorted by name
  std::vector<std::string> only;                   ///< scenario names to run (empty: all)
  std::string out_dir = "danger_out";
  std::string imu_sensors = "data/sensors/imu.toml";
  std::string weights = "data/weights/default.toml";
  std::string thresholds = "data/danger/thresholds.toml";
  std::vector<double> schedule_speeds_kph{10, 20, 30, 40, 50, 60, 70, 80, 90, 100, 110, 120, 130, 140, 150, 160};
  std::uint64_t seed = 20241010;  ///< base seed of the IMU noise (per run: seed_from_label(name))
  double arm_time = 1.0;          ///< [s] warnings before this are ignored (the observer starts from the paper's estimate)
  bool figures = true;            ///< gnuplot PNGs
  int jobs = 0;                   ///< parallel runs (0: hardware threads)
};

struct DangerRun {
  rider::Scenario scenario;
  runs::RunStatus plant_status;
  EventTruth truth;
  double riding_time = 0.0;   ///< [s] logged duration (to the impact or the end)
  Detection estimated;        ///< monitor on the observer's estimates and the noisy IMU
  Detection ideal;            ///< monitor on the plant's truth states and the clean IMU
  std::string figure;         ///< PNG relative to out_dir (dangerous runs with figures)
};

struct DangerResult {
  std::vector<DangerRun> runs;  ///< in scenario order
  double wall_seconds = 0.0;
  int jobs = 0;
  std::string observer;         ///< one line: which estimator the estimate column used
};

/// Runs the benchmark and writes out_dir/report.md (last, atomically), out_dir/summary.json and
/// out_dir/<scenario>/{truth.csv, monitor.csv, danger.png}. Throws moto::InputError for bad input
/// files (before any run) and std::runtime_error naming a failed run.
DangerResult run_danger(const DangerOptions& opt, std::ostream* progress);

/// The report (summary table first) of a finished benchmark.
std::string danger_report(const DangerResult& r, const DangerOptions& opt);

}  // namespace moto::danger
