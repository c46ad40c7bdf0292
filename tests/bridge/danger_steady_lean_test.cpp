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
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "danger_options.hpp"
#include "moto/danger/danger_bench.hpp"
#include "moto/estimator/units.hpp"
#include "test_paths.hpp"

using namespace moto;
namespace fs = std::filesystem;

namespace {
/// Splits one CSV line at commas.
std::vector<std::string> fields(const std::string& line) {
  std::vector<std::string> f;
  std::istringstream ls(line);
  for (std::string x; std::getline(ls, x, ',');) f.push_back(x);
  return f;
}
/// Index of column `name` in `head` (fails the test when absent).
std::size_t column(const std::vector<std::string>& head, const std::string& name) {
  const auto it = std::find(head.begin(), head.end(), name);
  BOOST_REQUIRE_MESSAGE(it != head.end(), name);
  return static_cast<std::size_t>(it - head.begin());
}
}  // namespace

BOOST_AUTO_TEST_CASE(ekf_holds_the_lean_in_the_steady_35deg_turn) {
  const fs::path out = fs::temp_directory_path() / ("moto_danger_steady_lean_" + std::to_string(::getpid()));
  danger::DangerOptions o = test::shipped_danger_options(out.string());
  o.observers = {"ekf"};
  o.only = {"safe_turn_35deg_72kph"};
  o.figures = false;
  o.jobs = 1;
  danger::run_danger(o, nullptr);
  std::ifstream csv(out / "safe_turn_35deg_72kph" / "monitor.csv");
  std::string line;
  std::getline(csv, line);
  const std::vector<std::string> head = fields(line);
  const std::size_t i_est = column(head, "ekf_phi [rad]"), i_true = column(head, "truth_phi [rad]");
  // The steady turn: 3 s after the curvature step at 2 s (the entry's overshoot has decayed) to the end.
  const double t_steady = 5.0;
  double sum = 0.0, worst = 0.0, lean_sum = 0.0;
  int n = 0;
  while (std::getline(csv, line)) {
    const std::vector<std::string> f = fields(line);
    if (std::stod(f[0]) < t_steady) continue;
    const double e = std::stod(f[i_est]) - std::stod(f[i_true]);  // [rad] phi_hat - phi
    sum += e;
    worst = std::max(worst, std::abs(e));
    lean_sum += std::stod(f[i_true]);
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
