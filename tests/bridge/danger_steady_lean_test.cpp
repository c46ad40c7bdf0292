// The danger EKF's lean in a steady hard turn (docs/danger.md "Lean in a steady turn"): on the
// tuning split's 35 deg turn (realistic plant, 0.7 g, plant lean 41.2 deg, IMU with noise and bias)
// the filter with data/danger/kalman.toml holds the lean within 2 deg of the plant's through the
// steady turn. With the wheel-speed channels weighted by their sensor noise alone (R = n^2), the
// thin-disc model reads the round tyres' smaller rolling radius in a lean (5.6 % front, 8.1 % rear
// at 41.2 deg) as drive slip and the lean settles 8.1 deg over the plant's (measured): this test then
// fails. The run is a tuning-split scenario (a held-out run is never looked at to set the filter).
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
#include "test_paths.hpp"

using namespace moto;
namespace fs = std::filesystem;

BOOST_AUTO_TEST_CASE(ekf_holds_the_lean_in_the_steady_35deg_turn) {
  const fs::path out = fs::temp_directory_path() / ("moto_danger_steady_lean_" + std::to_string(::getpid()));
  danger::DangerOptions o = test::shipped_danger_options(out.string());
  o.observers = {"ekf"};
  o.only = {"safe_turn_35deg_72kph"};
  o.figures = false;
  o.jobs = 1;
  danger::run_danger(o, nullptr);
  // monitor.csv: columns ekf_phi [rad] (the filter's lean) and truth_phi [rad] (the plant's).
  const io::LogTable log = io::read_log_csv((out / "safe_turn_35deg_72kph" / "monitor.csv").string(),
                                            {{"ekf_phi", "rad"}, {"truth_phi", "rad"}});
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
  fs::remove_all(out);
  BOOST_REQUIRE(n > 500);  // at least 2.5 s of steady turn at 200 Hz
  const double mean_deg = sum / n / units::kDeg, worst_deg = worst / units::kDeg;
  BOOST_TEST_MESSAGE("plant lean " << lean_sum / n / units::kDeg << " deg, EKF lean error mean " << mean_deg
                                   << " deg, largest " << worst_deg << " deg over " << n << " samples");
  // The plant leans about 41 deg, beyond the 35 deg of the turn's 0.7 g (round tyres): the test is
  // in the hard-lean regime where the rolling-radius error is largest.
  BOOST_REQUIRE(std::abs(lean_sum / n / units::kDeg) > 38.0);
  // 2 deg: what remains of a thin-disc filter's lean in this turn once its wheel speeds no longer
  // pull v_x by the rolling-radius error (measured 0.7 deg mean, 1.1 deg largest); the failure this
  // guards against is 8.1 deg. The bound is a quarter of that, and more than the 1.1 deg that the
  // 4 % v_x error of the rolling radius alone would leave in the balance tan(phi) = v psi_dot / g
  // (0.04 sin(phi) cos(phi) rad at 41 deg).
  BOOST_TEST(std::abs(mean_deg) < 2.0);
  BOOST_TEST(worst_deg < 2.0);
}
