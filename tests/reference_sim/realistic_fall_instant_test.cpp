// Realistic plant: the fall instant localized within the internal step on which the end condition
// first holds (reference_sim/src/fall_instant.hpp, docs/simbody.md sec. 5), for the roll limit and
// for a ground-touch point, on a danger run as `moto danger` integrates it (runs::danger_truth_settings).
// The run is a slow capsize (fall_capsize_10kph: the machine topples at 10 km/h, no tyre slides),
// whose steps near the fall are long: without the localization the run ends at the end of the step
// on which the condition holds, microseconds to milliseconds after the crossing, and every check
// below fails.
#define BOOST_TEST_MODULE realistic_fall_instant_test
#include <boost/test/unit_test.hpp>

#include <cmath>
#include <string>
#include <utility>

#include "moto/estimator/units.hpp"
#include "moto/reference_sim/realistic_integration.hpp"
#include "moto/rider/scenario.hpp"
#include "moto/runs/realistic_plant.hpp"
#include "test_paths.hpp"

namespace ix = moto::ix;
namespace runs = moto::runs;

namespace {
// [s] The localization's bracket (kFallInstantTolerance of fall_instant.hpp, private to
// reference_sim): the final state lies at most this long after the crossing.
constexpr double kTol = 1e-6;
// [rad] The lean item of the danger truth's integration budget (1e-4 deg, realistic_integration.hpp),
// the integration error of phi the truth's setting keeps to: it moves a crossing by kLeanBudget / |phi_dot|.
constexpr double kLeanBudget = 1e-4 * moto::units::kDeg;
constexpr double kFallRoll = 60.0 * moto::units::kDeg;  // [rad] the scenario's fall_roll (the default)

/// fall_capsize_10kph on the danger truth's settings with the logged run's step cap max_step [s]
/// (0: the plant's rule), its accuracy (0: the danger truth's) and its fall_roll [rad].
runs::RunRecord capsize(double max_step, double accuracy = 0.0, double fall_roll = kFallRoll) {
  moto::rider::Scenario s = moto::rider::load_scenario(moto::test::source_path("scenarios/danger/fall_capsize_10kph.toml"));
  BOOST_REQUIRE(std::abs(s.fall_roll - kFallRoll) < 1e-12);
  s.fall_roll = fall_roll;
  runs::RealisticSettings st = runs::danger_truth_settings();
  st.max_step = max_step;
  if (accuracy > 0.0) st.accuracy = accuracy;
  return runs::RealisticPlant(st).run(s, {});
}

/// The run's fall instant [s] and roll rate there [rad/s], with the checks every fall run shares.
std::pair<double, double> fall_of(const runs::RunRecord& r, const std::string& cause) {
  BOOST_REQUIRE(r.status.status == moto::SimStatus::fall);
  BOOST_TEST(r.status.message.find(cause) != std::string::npos, r.status.message);
  BOOST_REQUIRE(r.samples.size() >= 2);
  const runs::Sample& last = r.samples.back();
  BOOST_TEST(last.t > r.samples[r.samples.size() - 2].t);  // the samples stay in time order
  BOOST_TEST(std::abs(r.status.t_end - last.t) < 1e-9);  // the status line's end is the fall instant
  return {last.t, last.Z[ix::phi_dot]};
}

/// Two fall instants of the same fall: within the two brackets plus the integration error's shift
/// of the crossing, kLeanBudget / |phi_dot| (phi_dot at the fall, the slower of the two).
void same_fall(std::pair<double, double> a, std::pair<double, double> b) {
  const double bound = 2 * kTol + kLeanBudget / std::min(std::abs(a.second), std::abs(b.second));
  BOOST_TEST_MESSAGE("fall at " << a.first << " s and " << b.first << " s: " << std::abs(a.first - b.first) * 1e6
                                << " us apart, bound " << bound * 1e6 << " us");
  BOOST_TEST(std::abs(a.first - b.first) <= bound);
}
}  // namespace

// The run ends on the roll limit within kTol after the crossing: |phi| exceeds fall_roll by at most
// |phi_dot| kTol (1 % for the change of phi_dot within 1 us), where the end of the step overshoots by
// |phi_dot| times a part of a step.
BOOST_AUTO_TEST_CASE(roll_limit_ends_the_run_within_the_tolerance_of_the_crossing) {
  const runs::RunRecord r = capsize(0.0);
  const auto f = fall_of(r, "beyond the fall limit");
  const double excess = std::abs(r.samples.back().Z[ix::phi]) - kFallRoll;  // [rad]
  BOOST_TEST_MESSAGE("roll limit at t = " << f.first << " s, phi_dot " << f.second << " rad/s, excess " << excess
                                          << " rad");
  BOOST_TEST(excess > 0.0);
  BOOST_TEST(excess <= 1.01 * std::abs(f.second) * kTol);
}

// The danger truth's setting against 1e-9 with steps of at most 0.1 ms.
BOOST_AUTO_TEST_CASE(fall_instant_agrees_with_a_reference_at_a_much_smaller_step) {
  same_fall(fall_of(capsize(0.0), "beyond the fall limit"), fall_of(capsize(1e-4, 1e-9), "beyond the fall limit"));
}

// Caps of a third of the 200 Hz control period and of the whole period (5 ms: the control instants
// end the steps): the same fall instant, where the ends of the steps differ by up to a step.
BOOST_AUTO_TEST_CASE(fall_instant_does_not_depend_on_the_step_cap) {
  same_fall(fall_of(capsize(0.0), "beyond the fall limit"), fall_of(capsize(5e-3), "beyond the fall limit"));
}

// With the roll limit at 85 deg a ground-touch point ends the run: the same instant as the reference
// (1e-9, steps <= 0.1 ms) and at both caps. The point's height moves with phi by its lever arm r and
// falls at r |phi_dot|, so the integration error shifts the touch by the same kLeanBudget / |phi_dot|.
BOOST_AUTO_TEST_CASE(touch_point_fall_instant_agrees_with_the_reference_at_both_caps) {
  const double roll = 85.0 * moto::units::kDeg;
  const auto a = fall_of(capsize(0.0, 0.0, roll), "touches the ground");
  same_fall(a, fall_of(capsize(1e-4, 1e-9, roll), "touches the ground"));
  same_fall(a, fall_of(capsize(5e-3, 0.0, roll), "touches the ground"));
}
