// The danger benchmark's shipped inputs (docs/danger.md "Benchmark"), as the tests of tests/bridge
// run it: scenario library, IMU set, Luenberger and Kalman weights, thresholds from the source tree.
#pragma once

#include <string>

#include "moto/danger/danger_bench.hpp"
#include "test_paths.hpp"

namespace moto::test {

/// DangerOptions with the shipped files and out_dir; observers, only, figures and jobs as the
/// options' defaults (set them per test).
inline danger::DangerOptions shipped_danger_options(const std::string& out_dir) {
  danger::DangerOptions o;
  o.scenario_dir = source_path("scenarios/danger");
  o.imu_sensors = source_path("data/sensors/imu.toml");
  o.weights = source_path("data/weights/default.toml");
  o.kalman_weights = source_path("data/danger/kalman.toml");
  o.thresholds = source_path("data/danger/thresholds.toml");
  o.out_dir = out_dir;
  return o;
}

}  // namespace moto::test
