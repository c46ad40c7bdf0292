// The danger Kalman filters' lean in a steady hard turn (docs/danger_history.md "Lean in a steady turn",
// "Round tyres in the filters"): on the tuning split's 35 deg turn (realistic plant, 0.7 g, plant
// lean 41.2 deg, IMU with noise and bias) the EKF and the UKF with data/danger/kalman.toml (the
// Jourdain model with the plant's round tyres, wheel speeds at their sensor noise) hold the lean
// within 0.6 deg (mean) and 1 deg (largest) of the plant's through the steady turn. The failures
// this guards against, measured: thin-disc filters with the sensor's wheel-speed R settle 8.1 deg
// over (the rolling radius read as drive slip); with the de-weighted R 4.7 / 9.3 the EKF is 0.73 deg
// (mean) / 1.07 deg (largest) and the UKF 5.8 deg off. The run is a tuning-split scenario.
#define BOOST_TEST_MODULE danger_steady_lean_test
#include <boost/test/unit_test.hpp>

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>

#include "danger_options.hpp"
#include "moto/danger/danger_bench.hpp"
#include "moto/estimator/units.hpp"
#include "moto/io/log_csv.hpp"
#include "moto/io/realistic_params_loader.hpp"
#include "moto/io/vehicle_loader.hpp"
#include "moto/io/weights_loader.hpp"
#include "test_paths.hpp"

using namespace moto;
namespace fs = std::filesystem;

BOOST_AUTO_TEST_CASE(kalman_filters_hold_the_lean_in_the_steady_35deg_turn) {
  const fs::path out = fs::temp_directory_path() / ("moto_danger_steady_lean_" + std::to_string(::getpid()));
  danger::DangerOptions o = test::shipped_danger_options(out.string());
  o.observers = {"ekf", "ukf"};
  o.only = {"safe_turn_35deg_72kph"};
  o.figures = false;
  o.jobs = 1;
  danger::run_danger(o, nullptr);
  for (const std::string f : {"ekf", "ukf"}) {
    // monitor.csv: columns <f>_phi [rad] (the filter's lean) and truth_phi [rad] (the plant's).
    const io::LogTable log = io::read_log_csv((out / "safe_turn_35deg_72kph" / "monitor.csv").string(),
                                              {{f + "_phi", "rad"}, {"truth_phi", "rad"}});
    // The steady turn: 3 s after the curvature step at 2 s (the entry's overshoot has decayed) to the end.
    const double t_steady = 5.0;
    double sum = 0.0, worst = 0.0, lean_sum = 0.0;
    int n = 0;
    for (std::size_t k = 0; k < log.time.size(); ++k) {
      if (log.time[k] < t_steady) continue;
      const double e = log.columns[0][k] - log.columns[1][k];  // [rad] phi_hat - phi
      sum += e;
      worst = std::max(worst, std::abs(e));
      lean_sum += log.columns[1][k];
      ++n;
    }
    BOOST_REQUIRE(n > 500);  // at least 2.5 s of steady turn at 200 Hz
    const double mean_deg = sum / n / units::kDeg, worst_deg = worst / units::kDeg;
    BOOST_TEST_MESSAGE("plant lean " << lean_sum / n / units::kDeg << " deg, " << f << " lean error mean " << mean_deg
                                     << " deg, largest " << worst_deg << " deg over " << n << " samples");
    // The plant leans about 41 deg, beyond the 35 deg of the turn's 0.7 g (round tyres): the test is
    // in the hard-lean regime where the rolling-radius error is largest.
    BOOST_REQUIRE(std::abs(lean_sum / n / units::kDeg) > 38.0);
    // Bounds halfway between the measured values and the nearest failure mode (the thin-disc EKF with
    // the de-weighted wheel speeds, 0.73 / 1.07 deg; the thin-disc UKF 5.8 / 6.1 deg): measured
    // -0.246 / 0.465 (EKF) and -0.247 / 0.466 deg (UKF). Mean: (0.25 + 0.73) / 2 = 0.49 -> 0.5 deg;
    // the error's own noise over the window is sd 0.062 deg with ~0.3 s correlation, ~16 independent
    // samples in 5 s, so the mean moves by ~0.016 deg with another noise realisation, 15 times less
    // than the 0.25 deg margin on either side. Largest: (0.47 + 1.07) / 2 = 0.77 -> 0.75 deg; the
    // largest excursion (mean + 3.5 sd) moves by about one sd (0.062 deg) between realisations,
    // 4.5 times less than its 0.28 deg margin, and the failure lies 0.32 deg above the bound.
    BOOST_TEST(std::abs(mean_deg) < 0.5, f);
    BOOST_TEST(worst_deg < 0.75, f);
  }
  fs::remove_all(out);
}

BOOST_AUTO_TEST_CASE(kalman_crown_radii_are_the_realistic_plants) {
  // The danger filters' crown radii (data/danger/kalman.toml [model]) are the realistic plant's, the
  // machine they estimate (its companion file of the default vehicle), so the two cannot drift apart.
  const VehicleParams p = io::load_vehicle(test::source_path("data/vehicles/gsxr1000.toml"));
  const obs::DesignWeights danger = io::load_weights(test::source_path("data/danger/kalman.toml"));
  const sim::RealisticParams r = sim::load_realistic_params(p.realistic_file, p);
  BOOST_TEST(danger.crown_radius_front == r.front_tyre.crown_radius);
  BOOST_TEST(danger.crown_radius_rear == r.rear_tyre.crown_radius);
  BOOST_TEST(obs::kalman_vehicle(p, danger).rear_wheel.crown_radius == r.rear_tyre.crown_radius);
}
