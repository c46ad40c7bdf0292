// The cause onset of a run (moto/danger/cause_onset.hpp, docs/danger.md "Physical lead bound") on
// hand-built records at fixed states: an input action starts at the first sample whose travelled
// station (x_0 + path length of the ground positions) reaches the action's station; a tyre reaches a
// patch at the first sample whose road friction differs from the base; the earlier of the two counts;
// on a turn, the sample is the rider's own (rider::with_input_events). And the judgement against the
// onset (danger::judge): a warning before the cause is a false warning, not a detection.
#define BOOST_TEST_MODULE danger_cause_onset_test
#include <boost/test/unit_test.hpp>

#include <cmath>
#include <stdexcept>

#include "moto/danger/cause_onset.hpp"
#include "moto/danger/monitor_pass.hpp"
#include "moto/rider/input_events.hpp"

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
  // (28.05 m), so the first sample at or beyond it is 2.505 s. Along x alone (3 + 7.071 t) it would
  // be passed at 25.02 / 7.071 = 3.538 s, so at the sample 3.540 s.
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

namespace {
/// 10 s at kSpeed on a left turn of radius 25 m from (x, y) = (3, 0) m heading along +x, then a
/// right turn of the same radius from 5 s (an S: the heading and lateral motion both change sign).
runs::RunRecord s_bend_run() {
  runs::RunRecord rec;
  constexpr double kR = 25.0, w = kSpeed / kR;  // [m], [rad/s]
  for (int k = 0; k <= 2000; ++k) {
    runs::Sample s;
    s.t = k / kRate;
    const double t1 = std::min(s.t, 5.0), t2 = std::max(0.0, s.t - 5.0);
    // The left arc about (3, kR), then the right arc about the mirrored centre.
    const double x1 = 3.0 + kR * std::sin(w * t1), y1 = kR - kR * std::cos(w * t1);
    const double h = w * t1;  // heading at the joint
    const double cx = x1 + kR * std::sin(h), cy = y1 - kR * std::cos(h);
    s.Z[ifull::x] = t2 > 0.0 ? cx - kR * std::sin(h - w * t2) : x1;
    s.Z[ifull::y] = t2 > 0.0 ? cy + kR * std::cos(h - w * t2) : y1;
    rec.samples.push_back(s);
  }
  return rec;
}
}  // namespace

BOOST_AUTO_TEST_CASE(an_action_starts_at_the_riders_sample_on_a_turn) {
  // The cause onset and the rider's event clock (rider::with_input_events) fed the same positions
  // start every action at the same sample, on a path whose heading turns both ways (so neither x
  // nor the chord stands in for the path length): the first sample at which the rider's input
  // carries the action. Stations from before the joint (28.02 m, about 2.5 s) to well past it
  // (93.3 m, about 9 s on the second arc), and one at x_0.
  const runs::RunRecord rec = s_bend_run();
  for (double station : {3.0, 28.02, 51.7, 93.3}) {
    io::InputEvent e = action_at(station);
    e.input = iu::tau;
    e.value = 2.0;  // [N m]
    e.duration = 100.0;
    const InputPolicy rider = moto::rider::with_input_events([](double, const FullState&) { return Input::Zero().eval(); }, {e});
    double t_rider = -1.0;
    for (const runs::Sample& x : rec.samples)
      if (rider(x.t, x.Z)[iu::tau] != 0.0 && t_rider < 0.0) t_rider = x.t;
    BOOST_REQUIRE(t_rider >= 0.0);
    io::ScenarioSpec s;
    s.input_events = {e};
    BOOST_TEST(danger::cause_onset(rec, s) == t_rider, station);
  }
  // On the arc the station runs at kSpeed: 28.02 m is reached at (28.02 - 3) / 10 = 2.502 s, so at
  // the sample 2.505 s (the arc's x, 3 + 25 sin(0.4 t), never reaches it: its largest value is 28 m).
  io::ScenarioSpec s;
  s.input_events = {action_at(28.02)};
  BOOST_TEST(danger::cause_onset(rec, s) == 2.505, boost::test_tools::tolerance(1e-12));
}

BOOST_AUTO_TEST_CASE(an_action_that_adds_nothing_is_no_cause) {
  io::ScenarioSpec s;
  io::InputEvent e = action_at(28.02);
  e.add = true;
  e.value = 0.0;  // the rider's own input, unchanged
  s.input_events = {e};
  BOOST_TEST(danger::cause_onset(diagonal_run(dry, dry), s) == -1.0);
  s.input_events[0].value = 1.0;
  BOOST_TEST(danger::cause_onset(diagonal_run(dry, dry), s) == 2.505, boost::test_tools::tolerance(1e-12));
}

namespace {
/// A lowside run (impact at 5.5 s) with the given warnings of one class on over [on, off) [s]
/// intervals, samples at kRate from 0 to 6 s.
struct Warned {
  std::vector<double> t;
  danger::MonitorTrace tr;
  danger::EventTruth truth;
};
Warned warned(int warning, std::vector<std::pair<double, double>> on_off) {
  Warned w;
  w.truth.label = danger::EventClass::lowside;
  w.truth.t_impact = 5.5;
  for (int k = 0; k <= 1200; ++k) {
    w.t.push_back(k / kRate);
    std::array<bool, danger::kNumWarnings> on{};
    for (const auto& [a, b] : on_off) on[warning] = on[warning] || (w.t.back() >= a && w.t.back() < b);
    w.tr.warnings.push_back(on);
  }
  w.tr.indicators.resize(w.t.size());
  return w;
}
}  // namespace

BOOST_AUTO_TEST_CASE(a_warning_before_the_cause_is_false_not_a_detection) {
  // Cause onset 5.0 s, impact 5.5 s: the physical bound is 0.5 s. A lowside warning at 2.0 s warns
  // of a danger that does not exist yet: it is a false warning, and the detection is the warning
  // raised again at 5.2 s (lead 0.3 s, within the bound), not the 3.5 s an early warning would claim.
  Warned w = warned(danger::kLowside, {{2.0, 2.2}, {5.2, 6.0}});
  danger::Detection d = danger::judge(w.tr, w.t, w.truth, 1.0, 5.0);
  BOOST_TEST(d.detected);
  BOOST_TEST(d.lead == 5.5 - 5.2, boost::test_tools::tolerance(1e-12));
  BOOST_TEST(d.lead <= 5.5 - 5.0);
  BOOST_TEST(d.early == 1);
  BOOST_TEST(d.first_early == 2.0);
  BOOST_TEST(d.onsets == 2);
  BOOST_TEST(d.first_warning == 5.2, boost::test_tools::tolerance(1e-12));
  // Only the early warning: no detection at all.
  w = warned(danger::kLowside, {{2.0, 2.2}});
  d = danger::judge(w.tr, w.t, w.truth, 1.0, 5.0);
  BOOST_TEST(!d.detected);
  BOOST_TEST(d.early == 1);
  BOOST_TEST(d.first_class == -1);
  // A wrong-class warning before the cause is a false warning, not a class error.
  w = warned(danger::kHighside, {{2.0, 2.2}});
  d = danger::judge(w.tr, w.t, w.truth, 1.0, 5.0);
  BOOST_TEST(!d.wrong_class);
  BOOST_TEST(d.early == 1);
  // A warning raised at the cause onset's sample itself counts (lead == the bound).
  w = warned(danger::kLowside, {{5.0, 6.0}});
  d = danger::judge(w.tr, w.t, w.truth, 1.0, 5.0);
  BOOST_TEST(d.detected);
  BOOST_TEST(d.lead == 5.5 - 5.0);
  // Without a cause onset (t_cause < 0) every warning after the arm time counts, as before.
  w = warned(danger::kLowside, {{2.0, 2.2}, {5.2, 6.0}});
  d = danger::judge(w.tr, w.t, w.truth, 1.0);
  BOOST_TEST(d.lead == 5.5 - 2.0, boost::test_tools::tolerance(1e-12));
  BOOST_TEST(d.early == 0);
}
