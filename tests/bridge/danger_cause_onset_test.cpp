// The cause onset of a run (moto/danger/cause_onset.hpp, docs/danger.md "Physical lead bound") on
// hand-built records at fixed states: an input action starts at the first sample whose travelled
// station (x_0 + path length of the ground positions) reaches the action's station; a tyre reaches a
// patch at the first sample whose road friction differs from the base; the earlier of the two counts.
#define BOOST_TEST_MODULE danger_cause_onset_test
#include <boost/test/unit_test.hpp>

#include <cmath>
#include <stdexcept>

#include "moto/danger/cause_onset.hpp"

using namespace moto;

namespace {
constexpr double kRate = 200.0;  // [Hz] the library's sample rate
constexpr double kSpeed = 10.0;  // [m/s] ground speed of the hand-built run

/// 10 s at kSpeed along the diagonal x = y (heading 45 deg: the path length is hypot of both
/// coordinates, not x alone) from x_0 = y_0 = 3 m; road_mu_f / road_mu_r given per sample.
runs::RunRecord diagonal_run(double (*mu_f)(double), double (*mu_r)(double)) {
  runs::RunRecord rec;
  rec.extra_columns = {{"road_mu_f", "-"}, {"road_mu_r", "-"}};
  for (int k = 0; k <= 2000; ++k) {
    runs::Sample s;
    s.t = k / kRate;
    s.Z[ifull::x] = 3.0 + kSpeed * s.t / std::sqrt(2.0);
    s.Z[ifull::y] = 3.0 + kSpeed * s.t / std::sqrt(2.0);
    s.extras = Eigen::Vector2d(mu_f(s.t), mu_r(s.t));
    rec.samples.push_back(s);
  }
  return rec;
}
double dry(double) { return 1.0; }
double front_on_patch_from_4(double t) { return t >= 4.0 ? 0.999 : 1.0; }
double rear_on_patch_from_3(double t) { return t >= 3.0 ? 0.5 : 1.0; }

io::InputEvent action_at(double station) {
  io::InputEvent e;
  e.station = station;
  e.duration = 1.0;
  return e;
}
io::ScenarioSpec with_patch(io::ScenarioSpec s) {
  s.road.patches.push_back({100.0, 120.0, 0.5});  // only its presence matters: the columns say when
  return s;
}
}  // namespace

BOOST_AUTO_TEST_CASE(an_action_starts_where_the_travelled_station_reaches_it) {
  io::ScenarioSpec s;
  // Station x_0 + 10 t (x_0 = 3 m): 28.02 m is passed between t = 2.50 s (28.00 m) and 2.505 s
  // (28.05 m), so the first sample at or beyond it is 2.505 s. Along x alone (3 + 7.07 t) it would
  // be 3.535 s.
  s.input_events = {action_at(40.0), action_at(28.02)};
  BOOST_TEST(danger::cause_onset(diagonal_run(dry, dry), s) == 2.505, boost::test_tools::tolerance(1e-12));
  // An action at or before x_0 has started at the first sample.
  s.input_events = {action_at(3.0)};
  BOOST_TEST(danger::cause_onset(diagonal_run(dry, dry), s) == 0.0);
}

BOOST_AUTO_TEST_CASE(a_tyre_reaches_a_patch_where_its_friction_leaves_the_base) {
  io::ScenarioSpec s = with_patch({});
  // Any departure from the base counts (0.999 on the front at 4 s), the earlier tyre first (the
  // rear at 3 s), and an earlier action wins over both.
  BOOST_TEST(danger::cause_onset(diagonal_run(front_on_patch_from_4, dry), s) == 4.0);
  BOOST_TEST(danger::cause_onset(diagonal_run(front_on_patch_from_4, rear_on_patch_from_3), s) == 3.0);
  s.input_events = {action_at(28.02)};
  BOOST_TEST(danger::cause_onset(diagonal_run(front_on_patch_from_4, rear_on_patch_from_3), s) == 2.505,
             boost::test_tools::tolerance(1e-12));
  // A wet base road: the patch is where the friction differs from that base, not from 1.
  io::ScenarioSpec wet = with_patch({});
  wet.road.friction = 0.5;
  BOOST_TEST(danger::cause_onset(diagonal_run(rear_on_patch_from_3, rear_on_patch_from_3), wet) == 0.0);
}

BOOST_AUTO_TEST_CASE(no_action_and_no_patch_has_no_onset) {
  // A danger of the manoeuvre itself (no [[input]], no [[road.patch]]): -1, even when the record's
  // road columns vary (a wet base road has no instant at which the cause begins).
  BOOST_TEST(danger::cause_onset(diagonal_run(front_on_patch_from_4, dry), io::ScenarioSpec{}) == -1.0);
  // Patches need the road columns.
  runs::RunRecord bare = diagonal_run(dry, dry);
  bare.extra_columns.clear();
  BOOST_CHECK_THROW(danger::cause_onset(bare, with_patch({})), std::invalid_argument);
}
