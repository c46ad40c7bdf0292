// The Musts of the augmented settings (docs/observer.md sec. 11, 12) measured by `moto paper` on the
// realistic plant: straight running at 80 km/h (the full 15 s scenario, final window 3 s).
#define BOOST_TEST_MODULE aug_suite_test
#include <boost/test/unit_test.hpp>

#include <cmath>
#include <filesystem>
#include <unistd.h>

#include "moto/estimator/units.hpp"
#include "moto/suite/paper_suite.hpp"
#include "test_paths.hpp"

using namespace moto;
namespace fs = std::filesystem;

BOOST_AUTO_TEST_CASE(straight_80kph_on_the_realistic_plant) {
  suite::SuiteOptions o;
  o.scenario_dir = test::source_path("scenarios/paper");
  o.only = {"straight_80kph"};
  o.plants = {"realistic"};
  o.out_dir = (fs::temp_directory_path() / ("moto_aug_suite_" + std::to_string(::getpid()))).string();
  o.paper_sensors = test::source_path("data/sensors/paper.toml");
  o.imu_sensors = test::source_path("data/sensors/imu.toml");
  o.weights = test::source_path("data/weights/default.toml");
  o.paper_augmentation = test::source_path("data/augmentation/paper_aug.toml");
  o.imu_augmentation = test::source_path("data/augmentation/imu_aug.toml");
  // The settings this Must is about: the augmented ones and their non-augmented counterparts (the
  // Kalman filters of paper_settings() run from the shipped weights, which are not tuned for them
  // on this plant, docs/observer.md sec. 10.7; their figures are not the augmentation's).
  o.settings = {suite::Setting::paper, suite::Setting::corrected, suite::Setting::imu, suite::Setting::paper_aug,
                suite::Setting::imu_aug};
  o.figures = false;
  o.jobs = 1;
  const suite::SuiteResult r = suite::run_paper_suite(o, nullptr);
  BOOST_REQUIRE_EQUAL(r.scenarios.size(), 1u);
  for (const suite::RunSummary& s : r.scenarios.front().runs) {
    const auto& m = s.metrics;
    BOOST_TEST_MESSAGE(suite::to_string(s.setting)
                       << ": F_fx " << m[ix::F_fx].static_error << " N, F_rx " << m[ix::F_rx].static_error
                       << " N, v_x " << 100 * m[ix::v_x].static_error_rel << " %, phi "
                       << m[ix::phi].static_error / units::kDeg << " deg, F_fy " << m[ix::F_fy].static_error
                       << " N, F_ry " << m[ix::F_ry].static_error << " N, F_fz "
                       << 100 * s.load_static_error(0) / s.load_static_truth(0) << " %, F_rz "
                       << 100 * s.load_static_error(1) / s.load_static_truth(1) << " %");
    // Met: normal loads within 1 % of the static load (measured 0.15..0.21 % in every setting).
    BOOST_TEST(std::abs(s.load_static_error(0) / s.load_static_truth(0)) < 0.01);
    BOOST_TEST(std::abs(s.load_static_error(1) / s.load_static_truth(1)) < 0.01);
  }
  // Not met, and why (docs/observer.md sec. 11): with the paper sensors the resistance is not
  // detectable (F_fx, F_rx errors stay at the rolling resistance, ~21 and ~25 N); with the imu
  // sensors the per-axle resistance absorbs the realistic tyres' rolling-radius change, which a
  // wheel-speed scale factor would model but which is undetectable together with the resistance.
  // The figures are printed above; this asserts the paper+aug one that the report predicts.
  for (const suite::RunSummary& s : r.scenarios.front().runs)
    if (s.setting == suite::Setting::paper_aug) BOOST_TEST(std::abs(s.metrics[ix::F_fx].static_error) > 5.0);
  fs::remove_all(o.out_dir);
}
