// The Musts of the augmented settings (docs/observer.md sec. 11, 12) measured by `moto paper` on the
// realistic plant: straight running at 80 km/h (the full 15 s scenario, final window 3 s).
#define BOOST_TEST_MODULE aug_suite_test
#include <boost/test/unit_test.hpp>

#include <cmath>
#include <filesystem>
#include <unistd.h>

#include "moto/estimator/units.hpp"
#include "moto/io/realistic_params_loader.hpp"
#include "moto/suite/paper_suite.hpp"
#include "test_paths.hpp"
#include "vehicles.hpp"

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
  // Not met, and why (docs/observer.md sec. 11, 12; measured figures there).
  const VehicleParams& v = test::gsxr1000();
  const sim::RealisticParams p = sim::load_realistic_params(test::source_path("data/vehicles/gsxr1000_realistic.toml"), v);
  for (const suite::RunSummary& s : r.scenarios.front().runs) {
    const auto& m = s.metrics;
    if (s.setting == suite::Setting::corrected || s.setting == suite::Setting::paper_aug) {
      // Paper sensors. F_fx: the plant's free front wheel balances its rolling resistance by an equal
      // slip force (realistic_tyre_radius_test), so the truth is f_r F_fz; the model's vehicle file
      // has f_r = 0 and, without wheel speeds, the resistance state is not detectable (its estimate
      // stays ~0), so the estimate stays at the model's free-wheel 0 and the error is -f_r F_fz.
      // Bounds: 1 % of f_r F_fz (~0.2 N): the steady state of a speed-held run is exact far below
      // that (truth measured within 1e-5 N of f_r F_fz, estimate 1e-3 N).
      const double fr_Fz = p.front_tyre.rolling_resistance * s.load_static_truth(0);  // [N]
      BOOST_TEST(v.front_wheel.rolling_resistance == 0.0);
      BOOST_TEST(std::abs(s.static_truth[ix::F_fx] - fr_Fz) < 0.01 * fr_Fz);
      BOOST_TEST(std::abs(s.static_estimate[ix::F_fx]) < 0.01 * fr_Fz);
      BOOST_TEST(std::abs(m[ix::F_fx].static_error) > 5.0);
      if (s.setting == suite::Setting::paper_aug) BOOST_TEST(std::abs(s.static_disturbances(0)) < 0.01 * fr_Fz);
      // v_x: the plant's drive force acts on the loaded radius R_r - pen_r, the model's on R_r; the
      // observer closes the model's drag balance tau_D/R_r = D(v) at a lower speed, v_hat/v - 1 =
      // sqrt(1 - pen_r/R_r) - 1 = -1.35 % (pen_r = 8 mm); measured -1.43 %, and -0.03 % when the
      // plant's tyres are made 50 times stiffer (docs/observer.md sec. 12). Far outside 0.2 %.
      BOOST_TEST(m[ix::v_x].static_error_rel < -0.01);
    }
    // imu+aug: with the wheel speeds measured the F_kx errors are the slip stiffness times the v_x
    // error (F_hat - F ~ -C_kappa F_z (v_hat - v)/v): an under-estimated speed reads as more slip.
    // The per-axle resistances absorb the extra force, so the v_x error is pinned only weakly.
    if (s.setting == suite::Setting::imu_aug) {
      BOOST_TEST(m[ix::v_x].static_error_rel < 0.0);
      BOOST_TEST(m[ix::F_fx].static_error > 5.0);
      BOOST_TEST(m[ix::F_rx].static_error > 5.0);
    }
  }
  fs::remove_all(o.out_dir);
}
