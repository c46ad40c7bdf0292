// The Musts of the augmented settings (docs/observer.md sec. 11, 12) measured by `moto paper` on the
// realistic plant: straight running at 80 km/h (all settings of the must), and imu+aug at 50 and
// 100 km/h (the full 15 s scenarios, final window 3 s).
#define BOOST_TEST_MODULE aug_suite_test
#include <boost/test/unit_test.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>
#include <unistd.h>

#include "moto/estimator/units.hpp"
#include "moto/io/realistic_params_loader.hpp"
#include "moto/io/sensor_loader.hpp"
#include "moto/suite/paper_suite.hpp"
#include "test_paths.hpp"
#include "vehicles.hpp"

using namespace moto;
namespace fs = std::filesystem;

namespace {
/// Mean of a truth-log column over the final `window` [s] of the realistic run of `scenario`.
double final_window_mean(const std::string& out_dir, const std::string& scenario, const std::string& column,
                         double window) {
  std::ifstream f(fs::path(out_dir) / scenario / "realistic" / "truth.csv");
  std::string line, cell;
  BOOST_REQUIRE(std::getline(f, line));
  int col = -1, i = 0;
  for (std::stringstream h(line); std::getline(h, cell, ','); ++i)
    if (cell == column) col = i;
  BOOST_REQUIRE(col >= 0);
  std::vector<std::pair<double, double>> rows;  // (t [s], value)
  while (std::getline(f, line)) {
    std::stringstream r(line);
    std::vector<double> v;
    while (std::getline(r, cell, ',')) v.push_back(std::stod(cell));
    rows.emplace_back(v.at(0), v.at(static_cast<std::size_t>(col)));
  }
  BOOST_REQUIRE(!rows.empty());
  double sum = 0.0;
  int n = 0;
  for (const auto& tv : rows)
    if (tv.first >= rows.back().first - window) sum += tv.second, ++n;
  return sum / n;
}

/// The suite's options for `scenarios` on the realistic plant with the shipped inputs.
suite::SuiteOptions realistic_options(const std::vector<std::string>& scenarios, const char* tag) {
  suite::SuiteOptions o;
  o.scenario_dir = test::source_path("scenarios/paper");
  o.only = scenarios;
  o.plants = {"realistic"};
  o.out_dir = (fs::temp_directory_path() / ("moto_aug_suite_" + std::string(tag) + std::to_string(::getpid()))).string();
  o.paper_sensors = test::source_path("data/sensors/paper.toml");
  o.imu_sensors = test::source_path("data/sensors/imu.toml");
  o.weights = test::source_path("data/weights/default.toml");
  o.paper_augmentation = test::source_path("data/augmentation/paper_aug.toml");
  o.imu_augmentation = test::source_path("data/augmentation/imu_aug.toml");
  o.figures = false;
  o.jobs = 1;
  return o;
}
}  // namespace

BOOST_AUTO_TEST_CASE(straight_80kph_on_the_realistic_plant) {
  suite::SuiteOptions o = realistic_options({"straight_80kph"}, "80_");
  // The settings this Must is about: the augmented ones and their non-augmented counterparts (the
  // Kalman filters of paper_settings() run from the shipped weights, which are not tuned for them
  // on this plant, docs/observer.md sec. 10.7; their figures are not the augmentation's).
  o.settings = {suite::Setting::paper, suite::Setting::corrected, suite::Setting::imu, suite::Setting::paper_aug,
                suite::Setting::imu_aug};
  const suite::SuiteResult r = suite::run_paper_suite(o, nullptr);
  BOOST_REQUIRE_EQUAL(r.scenarios.size(), 1u);
  const VehicleParams& v = test::gsxr1000();
  const sim::RealisticParams p = sim::load_realistic_params(test::source_path("data/vehicles/gsxr1000_realistic.toml"), v);
  const SensorSet imu = io::load_sensor_set(o.imu_sensors);
  BOOST_REQUIRE(imu.channels.at(0).channel == Channel::f_x);  // the f_x bias read below
  BOOST_TEST(v.front_wheel.rolling_resistance == 0.0);  // the paper's data set: the model has none
  for (const suite::RunSummary& s : r.scenarios.front().runs) {
    const auto& m = s.metrics;
    const double F_fz = s.load_static_truth(0), F_rz = s.load_static_truth(1);  // [N] the plant's loads
    BOOST_TEST_MESSAGE(suite::to_string(s.setting)
                       << ": F_fx " << m[ix::F_fx].static_error << " N, F_rx " << m[ix::F_rx].static_error
                       << " N, v_x " << 100 * m[ix::v_x].static_error_rel << " %, phi "
                       << m[ix::phi].static_error / units::kDeg << " deg, F_fy " << m[ix::F_fy].static_error
                       << " N, F_ry " << m[ix::F_ry].static_error << " N, F_fz " << 100 * s.load_static_error(0) / F_fz
                       << " %, F_rz " << 100 * s.load_static_error(1) / F_rz << " %");
    // The plant's rolling resistance is a wheel moment (docs/model.md sec. 8.1): its free front wheel
    // brakes with F_fx = -f_r F_fz (realistic_tyre_radius_test). Bound 1 % of f_r F_fz (~0.2 N): the
    // steady state of a speed-held run is exact far below that (measured within 3e-3 N).
    const double fr_Fzf = p.front_tyre.rolling_resistance * F_fz, fr_Fz = fr_Fzf + p.rear_tyre.rolling_resistance * F_rz;
    BOOST_TEST(std::abs(s.static_truth[ix::F_fx] + fr_Fzf) < 0.01 * fr_Fzf);
    if (s.setting == suite::Setting::paper) continue;  // the paper's profile: the counterpart of `corrected` only
    const bool aug = s.setting == suite::Setting::paper_aug || s.setting == suite::Setting::imu_aug;
    const double d_hat = aug ? s.static_disturbances.head(s.setting == suite::Setting::imu_aug ? 2 : 1).sum() : 0.0;
    if (s.setting == suite::Setting::corrected || s.setting == suite::Setting::paper_aug) {
      // Paper sensors (no speed, no wheel speeds; docs/observer.md sec. 12). The model (f_r = 0) closes its
      // balance tau_D / R_r = D(v_hat) + d_hat with the plant's tau_D = R_r (D(v) + f_r (F_fz + F_rz)):
      // v_hat / v = sqrt(1 + (f_r (F_fz + F_rz) - d_hat) / D(v)), +21 % at 80 km/h. Bound 0.01 on v_hat / v:
      // the balance neglects the estimate's F_fx (|F_fx_hat| < 1.4 N) and the difference of the model's and
      // the plant's drag at v_hat (0.4 N), 2 N of D(v_hat) ~ 137 N: 1.5 % of D, 0.75 % of v. Measured
      // within 0.002.
      const double V = s.static_truth[ix::v_x];
      const double D = 0.5 * v.rho_air * v.C_d * v.A_v * V * V;
      const double predicted = std::sqrt(1.0 + (fr_Fz - d_hat) / D);
      BOOST_TEST(std::abs(1.0 + m[ix::v_x].static_error_rel - predicted) < 0.01);
      BOOST_TEST(m[ix::v_x].static_error_rel > 0.1);  // far outside 0.2 %: not met
      // The model's free front wheel carries no force: F_fx_hat ~ 0, error +f_r F_fz (not met, > 5 N).
      BOOST_TEST(std::abs(s.static_estimate[ix::F_fx]) < 0.1 * fr_Fzf);
      BOOST_TEST(m[ix::F_fx].static_error > 5.0);
      // The speed error's drag moves load to the rear in the estimate: the front load is not met either.
      BOOST_TEST(s.load_static_error(0) / F_fz < -0.01);
    } else {
      // IMU sensors (imu, imu+aug): the wheel speeds pin the speed: v_x within 0.2 % (met), loads within 1 %.
      BOOST_TEST(std::abs(m[ix::v_x].static_error_rel) < 2e-3);
      BOOST_TEST(std::abs(s.load_static_error(0) / F_fz) < 0.01);
      BOOST_TEST(std::abs(s.load_static_error(1) / F_rz) < 0.01);
    }
    // imu+aug: the per-axle resistances are the same wheel moments as the plant's rolling resistance,
    // so they take its sign and size (measured 19.9 of 21.3 N front, 24.0 of 22.8 N rear; their split
    // follows the slips read at the model's static loads, below).
    if (s.setting == suite::Setting::imu_aug) {
      for (int k = 0; k < 2; ++k) {
        const double truth = (k == 0 ? p.front_tyre : p.rear_tyre).rolling_resistance * s.load_static_truth(k);
        BOOST_TEST(s.static_disturbances(k) > 0.3 * truth);
        BOOST_TEST(s.static_disturbances(k) < 1.3 * truth);
      }
      // The longitudinal specific-force offset (imu_aug.toml's last state) is the accelerometer's
      // f_x bias plus g sin(pitch) of the plant's rear body (nose up under the drag moment and lift,
      // 2.0 mrad here). Bound: 5 % of the offset (e^-3 of the b_x-resistance mode left at the centre
      // of the final window, data/weights/imu_aug.toml) plus 3 sigma of the Cramer-Rao bound of b_x
      // from 15 s of the imu set's noise (5.3e-4 m/s^2, a perfect model): 3.6e-3 m/s^2 at this
      // offset (0.0397 m/s^2). Measured 0.0392.
      const double b_x = imu.channels[0].bias + v.g * std::sin(-final_window_mean(o.out_dir, "straight_80kph", "pitch [rad]", s.final_window));
      const double b_hat = s.static_disturbances(s.static_disturbances.size() - 1);
      BOOST_TEST_MESSAGE("imu+aug: b_x " << b_hat << " m/s^2, f_x bias + g sin(pitch) " << b_x);
      BOOST_TEST(std::abs(b_hat - b_x) < 0.05 * std::abs(b_x) + 3 * 5.3e-4);
      // Must: |static error| of F_fx and F_rx < 5 N (measured +1.46 / -1.39 N): with b_x estimated
      // the sum F_fx + F_rx is exact to the noise; what is left is the split, read from the slips at the
      // model's static loads while the plant's front carries 72 N less (docs/observer.md sec. 12).
      BOOST_TEST(std::abs(m[ix::F_fx].static_error) < 5.0);
      BOOST_TEST(std::abs(m[ix::F_rx].static_error) < 5.0);
    }
  }
  fs::remove_all(o.out_dir);
}

// The imu+aug musts at the other straight speeds (realistic plant, final window 3 s): |F_fx|,
// |F_rx| < 5 N (measured +0.28 / -0.16 N at 50 km/h, +3.19 / -2.85 N at 100 km/h: the split read from
// the slips at the model's static loads grows with the aerodynamic load transfer, docs/observer.md
// sec. 12, item 5), v_x < 0.2 %, normal loads < 1 %, and the offset state at the f_x bias plus
// g sin(pitch) (0.0221 and 0.0558 m/s^2; bound as at 80 km/h: 5 % of it plus 3 sigma of its
// Cramer-Rao bound, 5.3e-4 m/s^2 at every speed).
BOOST_AUTO_TEST_CASE(imu_aug_at_50_and_100kph_on_the_realistic_plant) {
  suite::SuiteOptions o = realistic_options({"straight_50kph", "straight_100kph"}, "50_100_");
  o.settings = {suite::Setting::imu_aug};
  const suite::SuiteResult r = suite::run_paper_suite(o, nullptr);
  BOOST_REQUIRE_EQUAL(r.scenarios.size(), 2u);
  const SensorSet imu = io::load_sensor_set(o.imu_sensors);
  BOOST_REQUIRE(imu.channels.at(0).channel == Channel::f_x);
  for (const suite::ScenarioOutcome& so : r.scenarios) {
    BOOST_REQUIRE_EQUAL(so.runs.size(), 1u);
    const suite::RunSummary& s = so.runs.front();
    const auto& m = s.metrics;
    const double b_x = imu.channels[0].bias +
                       test::gsxr1000().g * std::sin(-final_window_mean(o.out_dir, so.scenario.name, "pitch [rad]", s.final_window));
    const double b_hat = s.static_disturbances(s.static_disturbances.size() - 1);
    BOOST_TEST_MESSAGE(so.scenario.name << " imu+aug: F_fx " << m[ix::F_fx].static_error << " N, F_rx " << m[ix::F_rx].static_error
                       << " N, v_x " << 100 * m[ix::v_x].static_error_rel << " %, b_x " << b_hat << " (" << b_x << ") m/s^2");
    BOOST_TEST(std::abs(m[ix::F_fx].static_error) < 5.0);
    BOOST_TEST(std::abs(m[ix::F_rx].static_error) < 5.0);
    BOOST_TEST(std::abs(m[ix::v_x].static_error_rel) < 2e-3);
    BOOST_TEST(std::abs(s.load_static_error(0) / s.load_static_truth(0)) < 0.01);
    BOOST_TEST(std::abs(s.load_static_error(1) / s.load_static_truth(1)) < 0.01);
    BOOST_TEST(std::abs(b_hat - b_x) < 0.05 * std::abs(b_x) + 3 * 5.3e-4);
  }
  fs::remove_all(o.out_dir);
}
