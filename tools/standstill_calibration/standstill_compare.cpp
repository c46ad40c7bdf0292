// moto_standstill_compare: imu+aug with the standstill gyro calibration (data/augmentation/imu_aug.toml,
// shipped by the rule below; measured before it shipped as an exploratory file, the same but for its
// name) against the same file without its [calibration] (the
// imu_aug.toml before) on the same runs, and the ship rule of docs/observer.md sec. 11.9 (written by the
// lead before any run):
//   (a) on both plants no straight's (the speed, rider-mass and off-design straights of scenarios/paper)
//       static lean, F_fy or F_ry error grows by more than the tie margins 0.01 deg / 0.25 N;
//   (b) the overtaking's lean, F_fy, F_ry RMSE within 1.2x the uncalibrated file's;
//   (c) no imu+aug claim verdict goes from met to not met;
//   (d) on the new bias draws F, G, H (seeds 20261220..20261222, bias_variants.hpp; never run before),
//       straights only (scenarios/tuning), the calibrated |lean| error below the uncalibrated one on
//       every straight, both plants.
// `suite` runs (a)..(c) (scenarios/paper, matched and realistic, the suite's seed and imu.toml);
// `variants` runs (d). Both print every figure and the items' verdicts. Exploratory: its runs are not in ctest (its refusals are:
// bad input is one line, exit 2).
//
// Usage (from the repository root): moto_standstill_compare OUT_DIR suite|variants [JOBS]
#include <cmath>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <fstream>
#include <string>
#include <system_error>
#include <vector>

#include "../adaptation_tuning/bias_variants.hpp"
#include "imu_aug_rows.hpp"
#include "moto/bridge/sensor_noise.hpp"
#include "moto/io/augmentation_loader.hpp"
#include "moto/io/input_error.hpp"
#include "moto/estimator/state.hpp"
#include "moto/estimator/units.hpp"
#include "moto/suite/paper_suite.hpp"

using namespace moto;
namespace fs = std::filesystem;

namespace {

const std::string kSource = MOTO_SOURCE_DIR;
const std::string kCalibrated = kSource + "/data/augmentation/imu_aug.toml";

/// imu_aug.toml without its [calibration] table (the file before sec. 11.9), written to dir.
std::string uncalibrated(const fs::path& dir) {
  return io::write_augmentation_without(kCalibrated, {"calibration"}, (dir / "imu_aug_uncalibrated.toml").string());
}
constexpr double kTiePhi = 0.01, kTieForce = 0.25;  // (a) [deg], [N]
constexpr double kRmseRatio = 1.2;                  // (b) [-]

using Row = tools::ImuAugRow;

std::vector<Row> run(const fs::path& out, const std::string& tag, const std::string& scenarios,
                     const std::vector<std::string>& only, const std::string& augmentation, const std::string& sensors,
                     std::uint64_t seed, int jobs) {
  suite::SuiteOptions o;
  o.scenario_dir = kSource + "/" + scenarios;
  o.only = only;
  o.out_dir = (out / ("run_" + tag)).string();
  o.imu_augmentation = augmentation;
  o.imu_sensors = sensors;
  o.seed = seed;
  o.jobs = jobs;
  return tools::imu_aug_rows(o);
}

bool is_manoeuvre(const std::string& n) { return n.rfind("overtaking", 0) == 0; }

void print(const std::vector<Row>& b, const std::vector<Row>& c) {
  std::printf("| plant | scenario | phi [deg] uncalibrated / calibrated | F_fy [N] | F_ry [N] | RMSE phi [deg] | RMSE F_fy [N] | "
              "RMSE F_ry [N] | claim figure (met) |\n|---|---|---|---|---|---|---|---|---|\n");
  for (std::size_t i = 0; i < b.size(); ++i) {
    std::printf("| %s | %s | %+.3f / %+.3f | %+.2f / %+.2f | %+.2f / %+.2f | %.3f / %.3f | %.2f / %.2f | %.2f / %.2f |",
                b[i].plant.c_str(), b[i].scenario.c_str(), b[i].phi, c[i].phi, b[i].F_fy, c[i].F_fy, b[i].F_ry, c[i].F_ry,
                b[i].phi_rms, c[i].phi_rms, b[i].F_fy_rms, c[i].F_fy_rms, b[i].F_ry_rms, c[i].F_ry_rms);
    if (b[i].claim) std::printf(" %.4g (%s) / %.4g (%s) |\n", b[i].figure, b[i].met ? "met" : "not met", c[i].figure,
                                c[i].met ? "met" : "not met");
    else std::printf(" - |\n");
  }
}

void require_same_runs(const std::vector<Row>& b, const std::vector<Row>& c) {
  if (b.size() != c.size()) throw std::runtime_error("the two runs have different run lists");
  for (std::size_t i = 0; i < b.size(); ++i)
    if (b[i].plant != c[i].plant || b[i].scenario != c[i].scenario) throw std::runtime_error("run order differs");
}

int suite_mode(const fs::path& out, int jobs) {
  const std::string sensors = kSource + "/data/sensors/imu.toml";
  const std::vector<Row> b = run(out, "uncalibrated", "scenarios/paper", {}, uncalibrated(out), sensors, bridge::kSuiteNoiseSeed, jobs);
  const std::vector<Row> c = run(out, "calibrated", "scenarios/paper", {}, kCalibrated, sensors, bridge::kSuiteNoiseSeed, jobs);
  require_same_runs(b, c);
  print(b, c);
  bool a_ok = true, b_ok = true, c_ok = true;
  for (std::size_t i = 0; i < b.size(); ++i) {
    if (is_manoeuvre(b[i].scenario)) {
      const bool ok = c[i].phi_rms <= kRmseRatio * b[i].phi_rms && c[i].F_fy_rms <= kRmseRatio * b[i].F_fy_rms &&
                      c[i].F_ry_rms <= kRmseRatio * b[i].F_ry_rms;
      std::printf("(b) %s %s: RMSE ratios phi %.3f, F_fy %.3f, F_ry %.3f: %s\n", b[i].plant.c_str(), b[i].scenario.c_str(),
                  c[i].phi_rms / b[i].phi_rms, c[i].F_fy_rms / b[i].F_fy_rms, c[i].F_ry_rms / b[i].F_ry_rms,
                  ok ? "pass" : "FAIL");
      b_ok = b_ok && ok;
    } else {
      const bool ok = std::abs(c[i].phi) <= std::abs(b[i].phi) + kTiePhi &&
                      std::abs(c[i].F_fy) <= std::abs(b[i].F_fy) + kTieForce &&
                      std::abs(c[i].F_ry) <= std::abs(b[i].F_ry) + kTieForce;
      if (!ok) std::printf("(a) FAIL %s %s\n", b[i].plant.c_str(), b[i].scenario.c_str());
      a_ok = a_ok && ok;
    }
    if (b[i].claim && b[i].met && !(c[i].claim && c[i].met)) {
      std::printf("(c) FAIL %s %s: met -> not met\n", b[i].plant.c_str(), b[i].scenario.c_str());
      c_ok = false;
    }
  }
  std::printf("\nship rule (a) %s, (b) %s, (c) %s\n", a_ok ? "pass" : "FAIL", b_ok ? "pass" : "FAIL", c_ok ? "pass" : "FAIL");
  return 0;
}

int variants_mode(const fs::path& out, int jobs) {
  const std::vector<std::string> straights{"straight_60kph", "straight_90kph", "straight_100kph_tuning"};
  bool d_ok = true;
  for (const tools::Variant& v : tools::all_variants()) {
    if (v.name != "F" && v.name != "G" && v.name != "H") continue;  // (d): the new draws only
    std::vector<double> bias;
    const std::string sensors = tools::sensor_file(kSource + "/data/sensors/imu.toml", out, v, bias);
    std::printf("\nvariant %s: seed %llu, biases f_x f_y f_z [m/s^2] w_x w_y w_z [rad/s] =", v.name.c_str(),
                static_cast<unsigned long long>(v.seed));
    for (double x : bias) std::printf(" %+.6f", x);
    std::printf("\n\n");
    const std::vector<Row> b = run(out, v.name + "_uncalibrated", "scenarios/tuning", straights, uncalibrated(out), sensors, v.seed, jobs);
    const std::vector<Row> c = run(out, v.name + "_calibrated", "scenarios/tuning", straights, kCalibrated, sensors, v.seed, jobs);
    require_same_runs(b, c);
    print(b, c);
    for (std::size_t i = 0; i < b.size(); ++i)
      if (!(std::abs(c[i].phi) < std::abs(b[i].phi))) {
        std::printf("(d) FAIL %s %s %s\n", v.name.c_str(), b[i].plant.c_str(), b[i].scenario.c_str());
        d_ok = false;
      }
  }
  std::printf("\nship rule (d) %s\n", d_ok ? "pass" : "FAIL");
  return 0;
}

}  // namespace

/// JOBS as a whole positive decimal number, else 0 (refused by main).
int parse_jobs(const std::string& text) {
  if (text.empty() || text.size() > 4 || text.find_first_not_of("0123456789") != std::string::npos) return 0;
  return std::stoi(text);
}

int main(int argc, char** argv) {
  if (argc < 3 || argc > 4 || (std::string(argv[2]) != "suite" && std::string(argv[2]) != "variants")) {
    std::fprintf(stderr, "moto_standstill_compare: usage: moto_standstill_compare OUT_DIR suite|variants [JOBS]\n");
    return 2;
  }
  const int jobs = argc > 3 ? parse_jobs(argv[3]) : 1;
  if (jobs < 1) {
    std::fprintf(stderr, "moto_standstill_compare: JOBS '%s': allowed a whole number 1..9999\n", argv[3]);
    return 2;
  }
  const fs::path out = argv[1];
  std::error_code ec;
  fs::create_directories(out, ec);
  if (ec || !fs::is_directory(out)) {
    std::fprintf(stderr, "moto_standstill_compare: OUT_DIR '%s': cannot be created (%s)\n", argv[1],
                 ec ? ec.message().c_str() : "not a directory");
    return 2;
  }
  try {
    return std::string(argv[2]) == "suite" ? suite_mode(out, jobs) : variants_mode(out, jobs);
  } catch (const InputError& e) {  // the loaders' one line names the file, the key and what is allowed
    std::fprintf(stderr, "moto_standstill_compare: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "moto_standstill_compare: %s\n", e.what());
    return 1;
  }
}
