// Realistic plant: the fall instant localized within the internal step on which the end condition
// first holds (reference_sim/src/fall_instant.hpp, docs/simbody.md sec. 5), for the roll limit and
// for a ground-touch point. Without the localization the run ends at the end of that step (up to a
// step cap, 3.33 ms here, after the crossing) and every check below fails.
#define BOOST_TEST_MODULE realistic_fall_instant_test
#include <boost/test/unit_test.hpp>

#include <cmath>
#include <string>

#include "moto/reference_sim/realistic_integration.hpp"
#include "realistic_rider_test_support.hpp"

namespace ix = moto::ix;
namespace iu = moto::iu;
namespace sim = moto::sim;

namespace {
// The lowside of realistic_simulator_falls_test: a steady left turn at 0.5 g (V = 20 m/s, lean ~ 29
// deg) reached by t = 6 s, then the front brake far beyond the front grip; the machine falls to the
// inside within a second.
constexpr double kV = 20.0, kEvent = 6.0;
// [s] The localization's bracket (kFallInstantTolerance of fall_instant.hpp, private to
// reference_sim): the final state is within it after the crossing.
constexpr double kTol = 1e-6;
// [rad] The lean budget of the danger truth (1e-4 deg, realistic_integration.hpp): the integration
// error of phi at accuracy <= 1e-6, which moves a crossing by kLeanBudget / |phi_dot|.
constexpr double kLeanBudget = 1e-4 * moto::units::kDeg;

sim::RealisticRun lowside(const sim::SimulatorOptions& opt, double fall_roll_deg = 60.0) {
  sim::RealisticParams p = moto::test::gsxr1000_realistic();
  p.fall_roll = fall_roll_deg * moto::units::kDeg;
  sim::RealisticPlant plant(p);
  const auto st = sim::realistic_straight_start(plant, kV);
  sim::RealisticSimulator s(plant, opt);
  s.initialize(st.Z, st.u, st.pose);
  auto brake = [](double t, const moto::Input& u) {
    moto::Input w = u;
    if (t >= kEvent) {
      w[iu::tau_Bf] = 1500.0;  // N m: beyond the front grip (~1.3 x 1.5 kN x 0.28 m = 550 N m)
      w[iu::tau_D] = 0.0;
      w[iu::tau_Br] = 0.0;
    }
    return w;
  };
  return s.run(kEvent + 3.0, moto::test::turn_rider(kV, kV * kV / (0.5 * 9.81), kV * 1.0, brake));
}

sim::SimulatorOptions options(double accuracy, double max_step) {
  sim::SimulatorOptions o;
  o.accuracy = accuracy;
  o.max_step = max_step;  // 0: control period / 3 (3.33 ms at the 100 Hz of SimulatorOptions)
  return o;
}

/// The run's fall instant [s] and roll rate there [rad/s], with the checks every fall run shares.
std::pair<double, double> fall_of(const sim::RealisticRun& r, const std::string& cause) {
  BOOST_REQUIRE(r.status == moto::SimStatus::fall);
  BOOST_TEST(r.message.find(cause) != std::string::npos, r.message);
  BOOST_REQUIRE(r.samples.size() >= 2);
  const auto& last = r.samples.back();
  BOOST_TEST(last.t == r.t_end);
  BOOST_TEST(last.t > r.samples[r.samples.size() - 2].t);  // the samples stay in time order
  return {last.t, last.Z[ix::phi_dot]};
}

/// Two fall instants of the same fall: within the two brackets plus the integration error's
/// shift of the crossing, kLeanBudget / |phi_dot| (phi_dot at the fall, the slower of the two).
void same_fall(std::pair<double, double> a, std::pair<double, double> b) {
  const double bound = 2 * kTol + kLeanBudget / std::min(std::abs(a.second), std::abs(b.second));
  BOOST_TEST_MESSAGE("fall at " << a.first << " s and " << b.first << " s: " << std::abs(a.first - b.first) * 1e6
                                << " us apart, bound " << bound * 1e6 << " us");
  BOOST_TEST(std::abs(a.first - b.first) <= bound);
}
}  // namespace

// The run ends on the roll limit within kTol after the crossing: |phi| exceeds fall_roll by at most
// |phi_dot| kTol (1 % for the change of phi_dot within 1 us), where the end of the step would
// overshoot by |phi_dot| times up to a step.
BOOST_AUTO_TEST_CASE(roll_limit_ends_the_run_within_the_tolerance_of_the_crossing) {
  const sim::RealisticRun r = lowside(options(sim::kDangerTruthAccuracy, 0.0));
  const auto f = fall_of(r, "beyond the fall limit");
  const double phi = r.samples.back().Z[ix::phi], excess = std::abs(phi) - 60.0 * moto::units::kDeg;
  BOOST_TEST_MESSAGE("roll limit at t = " << f.first << " s, phi_dot " << f.second << " rad/s, excess " << excess
                                          << " rad");
  BOOST_TEST(excess > 0.0);
  BOOST_TEST(excess <= 1.01 * std::abs(f.second) * kTol);
}

// The danger truth's setting (1e-6, cap 3.33 ms) against 1e-9 with steps of at most 0.1 ms.
BOOST_AUTO_TEST_CASE(fall_instant_agrees_with_a_reference_at_a_much_smaller_step) {
  same_fall(fall_of(lowside(options(sim::kDangerTruthAccuracy, 0.0)), "beyond the fall limit"),
            fall_of(lowside(options(1e-9, 1e-4)), "beyond the fall limit"));
}

// Caps of a third of the control period and of the whole control period (10 ms, the control
// instants end the steps): the same fall instant, where the ends of the steps differ by up to a step.
BOOST_AUTO_TEST_CASE(fall_instant_does_not_depend_on_the_step_cap) {
  same_fall(fall_of(lowside(options(sim::kDangerTruthAccuracy, 0.0)), "beyond the fall limit"),
            fall_of(lowside(options(sim::kDangerTruthAccuracy, 0.01)), "beyond the fall limit"));
}

// With the roll limit at 85 deg a ground-touch point ends the run: the same instant at both caps. The
// touch point's height moves with phi by its lever arm r, its descent rate is r phi_dot, so the
// integration error shifts the touch by the same kLeanBudget / |phi_dot|.
BOOST_AUTO_TEST_CASE(touch_point_fall_instant_does_not_depend_on_the_step_cap) {
  const auto a = fall_of(lowside(options(sim::kDangerTruthAccuracy, 0.0), 85.0), "touches the ground");
  const auto b = fall_of(lowside(options(sim::kDangerTruthAccuracy, 0.01), 85.0), "touches the ground");
  same_fall(a, b);
}
