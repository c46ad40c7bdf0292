// Tuning runs of imu+aug's adaptive process noise (docs/observer.md sec. 11.2). Not part of ctest.
//
// Runs the suite's imu+aug setting (realistic plant, the shipped sensors, weights and seed) on
// scenarios/tuning (straights at 60 and 90 km/h, a lane change at 70 km/h, a slalom at 90 km/h: none
// of them a claim run of scenarios/paper) once with data/augmentation/imu_aug.toml's disturbances
// and no [adaptation] (the design Q) and once per grid point (floor, window, fall_time), each from a
// copy of that file's [augmentation] and [[disturbance]] tables with the grid point's [adaptation].
// Prints one markdown row per run and the selection, by the criterion fixed here before any run:
//   1. admissible: on each tuning manoeuvre the lean, F_fy and F_ry RMSE are each <= 1.2 times the
//      design Q's on the same run (the overtaking must not lose what the design Q gives it);
//   2. among the admissible: the smallest worst must ratio over the two tuning straights,
//      max(|phi static| / 0.05 deg, |F_fy static| / 2 N, |F_ry static| / 2 N).
//
// Usage (from the repository root): moto_adaptation_tuning OUT_DIR
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "moto/estimator/state.hpp"
#include "moto/estimator/units.hpp"
#include "moto/suite/paper_suite.hpp"

using namespace moto;
namespace fs = std::filesystem;

namespace {

const std::string kSource = MOTO_SOURCE_DIR;

struct Point {
  double floor = 0.0, window = 0.0, fall_time = 0.0;  ///< [-], [s], [s]; floor 0: the design Q
};

struct Figures {
  std::vector<std::string> names;
  std::vector<double> phi, F_fy, F_ry;           ///< static errors [deg], [N], [N]
  std::vector<double> phi_rms, F_fy_rms, F_ry_rms;  ///< RMSE [deg], [N], [N]
};

/// imu_aug.toml with its [adaptation] replaced by the point's (none for floor 0), written to dir.
std::string augmentation_file(const fs::path& dir, const Point& p, int index) {
  std::ifstream in(kSource + "/data/augmentation/imu_aug.toml");
  const fs::path path = dir / ("imu_aug_" + std::to_string(index) + ".toml");
  std::ofstream out(path);
  bool skip = false;
  for (std::string line; std::getline(in, line);) {
    if (!line.empty() && line[0] == '[') skip = line.rfind("[adaptation]", 0) == 0;
    if (!skip) out << line << "\n";
  }
  if (p.floor > 0.0) out << "[adaptation]\nfloor = " << p.floor << "\nwindow = " << p.window << "\nfall_time = " << p.fall_time << "\n";
  return path.string();
}

Figures run(const fs::path& out, const Point& p, int index) {
  suite::SuiteOptions o;
  o.scenario_dir = kSource + "/scenarios/tuning";
  o.plants = {"realistic"};
  o.settings = {suite::Setting::imu_aug};
  o.out_dir = (out / ("run_" + std::to_string(index))).string();
  o.imu_augmentation = augmentation_file(out, p, index);
  o.figures = false;
  o.jobs = 1;
  const suite::SuiteResult r = suite::run_paper_suite(o, nullptr);
  Figures f;
  for (const suite::ScenarioOutcome& s : r.scenarios) {
    const auto& m = s.runs.front().metrics;
    f.names.push_back(s.scenario.name);
    f.phi.push_back(m[ix::phi].static_error / units::kDeg);
    f.F_fy.push_back(m[ix::F_fy].static_error);
    f.F_ry.push_back(m[ix::F_ry].static_error);
    f.phi_rms.push_back(m[ix::phi].rmse / units::kDeg);
    f.F_fy_rms.push_back(m[ix::F_fy].rmse);
    f.F_ry_rms.push_back(m[ix::F_ry].rmse);
  }
  fs::remove_all(o.out_dir);
  return f;
}

bool is_straight(const std::string& name) { return name.rfind("straight_", 0) == 0; }

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: moto_adaptation_tuning OUT_DIR\n");
    return 2;
  }
  const fs::path out = argv[1];
  fs::create_directories(out);
  std::vector<Point> grid{{}};  // the design Q first
  // The grid, fixed before any run: floors over six decades below the design Q (the design's base
  // weights, 1 per state, are 1e4..1e5 times kalman.toml's angle and rate intensities), windows of
  // 0.5 and 2 s (100 and 400 samples), fall times 0.25 and 1 s (1e-7 reached after 4.0 and 16 s).
  for (const double floor : {1e-2, 1e-3, 1e-4, 1e-5, 1e-6, 1e-7})
    for (const double window : {0.5, 2.0})
      for (const double fall : {0.25, 1.0}) grid.push_back({floor, window, fall});
  std::vector<Figures> res;
  for (std::size_t i = 0; i < grid.size(); ++i) res.push_back(run(out, grid[i], static_cast<int>(i)));
  const Figures& base = res.front();
  std::printf("| floor | window [s] | fall_time [s] |");
  for (const std::string& n : base.names)
    std::printf(is_straight(n) ? " %s phi [deg] / F_fy / F_ry [N] |" : " %s RMSE phi [deg] / F_fy / F_ry [N] |", n.c_str());
  std::printf(" worst must ratio | admissible |\n|---|---|---|");
  for (std::size_t j = 0; j < base.names.size(); ++j) std::printf("---|");
  std::printf("---|---|\n");
  int best = -1;
  double best_ratio = 0.0;
  for (std::size_t i = 0; i < grid.size(); ++i) {
    const Figures& f = res[i];
    bool ok = true;
    double ratio = 0.0;
    if (grid[i].floor > 0.0) std::printf("| %g | %g | %g |", grid[i].floor, grid[i].window, grid[i].fall_time);
    else std::printf("| design Q | - | - |");
    for (std::size_t j = 0; j < f.names.size(); ++j) {
      if (is_straight(f.names[j])) {
        std::printf(" %+.3f / %.2f / %.2f |", f.phi[j], f.F_fy[j], f.F_ry[j]);
        ratio = std::max({ratio, std::abs(f.phi[j]) / 0.05, std::abs(f.F_fy[j]) / 2.0, std::abs(f.F_ry[j]) / 2.0});
      } else {
        std::printf(" %.3f / %.2f / %.2f |", f.phi_rms[j], f.F_fy_rms[j], f.F_ry_rms[j]);
        ok = ok && f.phi_rms[j] <= 1.2 * base.phi_rms[j] && f.F_fy_rms[j] <= 1.2 * base.F_fy_rms[j] &&
             f.F_ry_rms[j] <= 1.2 * base.F_ry_rms[j];
      }
    }
    std::printf(" %.2f | %s |\n", ratio, grid[i].floor > 0.0 ? (ok ? "yes" : "no") : "(reference)");
    if (grid[i].floor > 0.0 && ok && (best < 0 || ratio < best_ratio)) best = static_cast<int>(i), best_ratio = ratio;
  }
  if (best < 0) std::printf("\nselected: none admissible\n");
  else std::printf("\nselected: floor %g, window %g s, fall_time %g s (worst must ratio %.2f)\n", grid[best].floor,
                   grid[best].window, grid[best].fall_time, best_ratio);
  return 0;
}
