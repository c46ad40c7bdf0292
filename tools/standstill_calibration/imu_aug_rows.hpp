// One row per run of the paper suite's imu+aug setting: the static errors and RMSE of lean, F_fy and
// F_ry and the run's paper claim. Shared by the exploratory tools that judge an imu+aug change by a
// ship rule on the same runs (moto_standstill_compare, docs/observer.md sec. 11.9; moto_lean_remainder,
// sec. 11.10), so both read the suite's figures the same way.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "moto/estimator/state.hpp"
#include "moto/estimator/units.hpp"
#include "moto/suite/paper_suite.hpp"

namespace moto::tools {

struct ImuAugRow {
  std::string plant, scenario;
  double phi = 0, F_fy = 0, F_ry = 0;              ///< static errors [deg], [N], [N]
  double phi_rms = 0, F_fy_rms = 0, F_ry_rms = 0;  ///< RMSE [deg], [N], [N]
  bool claim = false, met = false;                 ///< claim evaluated, met
  double figure = 0;                               ///< claim figure
};

/// Runs `o` (its scenarios, sensors, augmentation, seed, jobs and out_dir as the caller set them) with
/// imu+aug alone on the matched and realistic plants, no figures, and returns one row per run in the
/// suite's order; o.out_dir is removed afterwards.
inline std::vector<ImuAugRow> imu_aug_rows(suite::SuiteOptions o) {
  o.plants = {"matched", "realistic"};
  o.settings = {suite::Setting::imu_aug};
  o.figures = false;
  const suite::SuiteResult r = suite::run_paper_suite(o, nullptr);
  std::vector<ImuAugRow> rows;
  for (const suite::ScenarioOutcome& s : r.scenarios)
    for (const suite::RunSummary& u : s.runs) {
      const auto& m = u.metrics;
      rows.push_back(ImuAugRow{u.plant, s.scenario.name, m[ix::phi].static_error / units::kDeg, m[ix::F_fy].static_error,
                               m[ix::F_ry].static_error, m[ix::phi].rmse / units::kDeg, m[ix::F_fy].rmse, m[ix::F_ry].rmse,
                               u.claim.evaluated, u.claim.met, u.claim.figure});
    }
  std::filesystem::remove_all(o.out_dir);
  return rows;
}

}  // namespace moto::tools
