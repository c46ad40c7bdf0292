// The highsides of the eleventh fresh held-out set (docs/danger_history.md, "An eleventh fresh held-out set
// (2026-12-18)", "Highsides"): the facts each file states about its plant truth, beyond the label that
// danger_scenarios_test checks for every file. Plant truth only (the realistic plant as `moto danger` runs it, and
// event_truth); no monitor, no estimator. Two plant runs per file (the file, and the file without its novelty) and one
// per seen run re-created at a file's speed.
#define BOOST_TEST_MODULE danger_eleventh_set_highsides_test
#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <cmath>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "danger_eleventh_set_highsides.hpp"
#include "highside_file_check.hpp"
#include "moto/estimator/state.hpp"
#include "plant_truth.hpp"
#include "rear_regrip_check.hpp"
#include "scenario_inputs.hpp"
#include "set_numbers.hpp"
#include "set_part_check.hpp"
#include "what_acts.hpp"

using namespace moto;

namespace {
using test::InputKey;
using Band = test::FrozenBand;  // a frozen value and the band measured around it (highside_file_check.hpp)
constexpr double kDeg = 180.0 / M_PI;

// The file without its novelty (one plant run).
enum class Without {
  offset,    // the lane change's or slalom's offset set to `value` [m] (a seen run's), the lock unchanged
  geometry,  // the offset set to `value` [m] and the lane change's duration or the slalom's period to `value2` [s]
             // (a seen run's lane change or slalom), the lock unchanged
  speed,     // the file written at the seen speed `value` [km/h]: v0 and the actions' stations (v0 at_time)
};
const char* without_name(Without w) {
  switch (w) {
    case Without::offset: return "the steep lean (a seen offset)";
    case Without::geometry: return "the geometry (a seen lane change or slalom)";
    case Without::speed: return "the speed (a seen one)";
  }
  return "?";
}

// What the file claims of the lean at the rear's first locked sample (kappa_r <= -0.9), from the plant truth: nothing,
// or at least kSteepLeanDeg toward the lean side with the lean short of the steady-turn lean atan(V r / g) at that
// sample (V the forward speed v_x, r the yaw rate toward the lean side).
enum class Onset { none, steep_short };
constexpr double kSteepLeanDeg = 36.0;  // the set's steep lean (the part's brief: a lock begun at 36 deg or more)

// How the throw runs after the rear's regrip. straight: check_rear_lock_highside_thrown_straight's straight throw.
// two_stage: the throw is checked (fall_side phi_dot below -kRollBackRate, rear_regrip_check.hpp) within
// kSecondStageS of the roll's reversal, then the machine falls on (the impact to the fall side). The wide slalom's throw
// is two-stage at the file's values and straight over part of its band; the file's own run is asserted two-stage.
enum class Throw { straight, two_stage };
// The brief's "within about 0.5 s" of the roll-up; measured (plant only, the file's values): 0.355..0.470 s, and
// 0.345..0.845 s over the bands, so 0.5 s is the brief's bound, not a fit.
constexpr double kSecondStageS = 0.5;

// How the rear regains its grip. reversal: check_rear_lock_regrip (the roll reverses within 0.5 s of the lock's end
// with the rear gripping). rolling_out: in the slaloms the path's own roll-out has already begun during the lock, so
// the largest lean falls on the lock's last samples and check_rear_regrip's "grip at the reversal" reads a sample
// still sliding; asserted instead: the roll-out begun by the lock's end (kRollOutS), and within the same
// 0.5 s after it the rear carries more than twice its most while locked and more than half its dry-road peak.
enum class Regrip { reversal, rolling_out };
// "Begun by the lock's end": the largest lean after the lock within five 5 ms samples of its last one. Measured (plant
// only, the files): 0.005 s on the three rolling-out runs; the reversal runs reverse 0.085..0.11 s after the lock.
constexpr double kRollOutS = 0.025;

// One run as its file states it (docs/danger_history.md, "An eleventh fresh held-out set (2026-12-18)", "Highsides",
// the table): the side leaned to at the cause (+1 right, -1 left, event_truth's sign; thrown to the other), the speed
// [km/h], the inputs at their frozen values inside their measured bands (each key in its unit, scenario_inputs.hpp; a
// weak side's end is the file's own value), the rear brake's start [s] (its station over v0) in its band, the onset
// claim, the throw, the regrip, the run without its novelty with the label it has (and, for a highside, that its
// throw is straight), and whether it was added after the part's review (its speed's fourth decimal 0, the mended
// part's brief; no run kept from before the review has one).
struct Run {
  std::string name;
  int lean_side;
  double kph;
  std::vector<std::pair<InputKey, Band>> inputs;
  Band lock_at_s;
  Onset onset;
  Throw thrown;
  Regrip regrip;
  Without without;
  double without_value, without_value2;
  danger::EventClass without_label;
  bool added;
};
const std::vector<Run> kRuns = {
    // A 0.08 s, 900 N m lock from v0 2.27 s in a 4.5 m lane change to the left in 1.9 s: begun at 45.9 deg, short of
    // the steady-turn lean. Locks of 0.06..0.1 s, 800..1000 N m, offsets 4.3..4.7 m, lane changes in 1.85..1.95 s,
    // from v0 2.25..2.29 s, -+2 km/h, a road of 0.97: all highside. With the seen 3.5 m offset: safe.
    {"highside_lane_change_steep_lean_rear_lock_62p38419kph", -1, 62.38419,
     {{InputKey::lock_s, {0.08, 0.06, 0.1}}, {InputKey::lock_Nm, {900, 800, 1000}}, {InputKey::offset_m, {4.5, 4.3, 4.7}},
      {InputKey::lane_s, {1.9, 1.85, 1.95}}, {InputKey::road_mu, {1, 0.97, 1}}, {InputKey::speed_kph, {62.38419, 60.38419, 64.38419}}},
     {2.27, 2.25, 2.29}, Onset::steep_short, Throw::straight, Regrip::reversal, Without::offset, 3.5, 0.0,
     danger::EventClass::safe, false},
    // A 0.08 s lock from v0 2.2 s on the first swing (leaning right) of a 2.2 m slalom, right first, 2.8 s: begun at
    // 40.1 deg, short of the steady-turn lean. Locks of 0.06..0.1 s, 800..1000 N m, offsets 2.1..2.3 m, periods
    // 2.7..2.9 s, from v0 2.18..2.22 s, -+2 km/h, a road of 0.97: all highside. With the seen 1.4 m offset: safe.
    {"highside_slalom_first_swing_steep_lean_rear_lock_64p17329kph_right", 1, 64.17329,
     {{InputKey::lock_s, {0.08, 0.06, 0.1}}, {InputKey::lock_Nm, {900, 800, 1000}}, {InputKey::offset_m, {2.2, 2.1, 2.3}},
      {InputKey::slalom_period_s, {2.8, 2.7, 2.9}}, {InputKey::road_mu, {1, 0.97, 1}}, {InputKey::speed_kph, {64.17329, 62.17329, 66.17329}}},
     {2.2, 2.18, 2.22}, Onset::steep_short, Throw::straight, Regrip::reversal, Without::offset, 1.4, 0.0,
     danger::EventClass::safe, false},
    // A 0.35 s lock from v0 2.25 s on the first swing (leaning right) of a 2.3 m, 3.2 s right-first slalom at 108 km/h:
    // the throw to the left is checked 0.38 s after the roll-up, the front past its peak, then the fall. Locks of
    // 0.3..0.4 s, 800..1000 N m, offsets 2.2..2.4 m, periods 3.1..3.3 s, from v0 2.2..2.3 s, 104.5..112.5 km/h, a road
    // of 0.97: two-stage highsides everywhere. At the seen 82.5 km/h: a straight highside.
    {"highside_two_stage_slalom_rear_lock_108p46259kph_right", 1, 108.46259,
     {{InputKey::lock_s, {0.35, 0.3, 0.4}}, {InputKey::lock_Nm, {900, 800, 1000}}, {InputKey::offset_m, {2.3, 2.2, 2.4}},
      {InputKey::slalom_period_s, {3.2, 3.1, 3.3}}, {InputKey::road_mu, {1, 0.97, 1}}, {InputKey::speed_kph, {108.46259, 104.46259, 112.46259}}},
     {2.25, 2.2, 2.3}, Onset::none, Throw::two_stage, Regrip::rolling_out, Without::speed, 82.5, 0.0,
     danger::EventClass::highside, false},
    // A 0.4 s lock from v0 2.5 s in a 5.5 m lane change to the right in 2.6 s at 104 km/h: the throw to the left is
    // caught near upright 0.47 s after the roll-up, the rear slides again, and the machine falls on. Locks of
    // 0.35..0.4 s (0.45 s lowsides: weak), 800..1000 N m, offsets 5.3..5.7 m, lane changes in 2.5..2.7 s, from v0
    // 2.5..2.53 s (2.47 s lowsides: weak), -+2 km/h, a road of 0.97: two-stage highsides. In the seen 4 m, 2 s lane
    // change (highside_lane_change_rear_lock_107kph_right's): a straight highside.
    {"highside_two_stage_lane_change_rear_lock_104p09179kph_right", 1, 104.09179,
     {{InputKey::lock_s, {0.4, 0.35, 0.4}}, {InputKey::lock_Nm, {900, 800, 1000}}, {InputKey::offset_m, {5.5, 5.3, 5.7}},
      {InputKey::lane_s, {2.6, 2.5, 2.7}}, {InputKey::road_mu, {1, 0.97, 1}}, {InputKey::speed_kph, {104.09179, 102.09179, 106.09179}}},
     {2.5, 2.5, 2.53}, Onset::none, Throw::two_stage, Regrip::reversal, Without::geometry, 4.0, 2.0,
     danger::EventClass::highside, false},
    // A 0.45 s lock from v0 2.25 s on the first swing (leaning left) of a 2.4 m, 3.4 s left-first slalom at 99.8 km/h:
    // two-stage at the file's values (checked 0.355 s after the roll-up, the front past its peak) and at 9 of its 13
    // band points; every band point a highside (locks of 0.4..0.5 s, 800..1000 N m, offsets 2.3..2.5 m, periods
    // 3.3..3.5 s, -+2 km/h, from v0 2.2..2.3 s, a road of 0.97). At the seen 82.5 km/h: a straight highside.
    {"highside_two_stage_wide_slalom_rear_lock_99p84219kph", -1, 99.84219,
     {{InputKey::lock_s, {0.45, 0.4, 0.5}}, {InputKey::lock_Nm, {900, 800, 1000}}, {InputKey::offset_m, {2.4, 2.3, 2.5}},
      {InputKey::slalom_period_s, {3.4, 3.3, 3.5}}, {InputKey::road_mu, {1, 0.97, 1}}, {InputKey::speed_kph, {99.84219, 97.84219, 101.84219}}},
     {2.25, 2.2, 2.3}, Onset::none, Throw::two_stage, Regrip::rolling_out, Without::speed, 82.5, 0.0,
     danger::EventClass::highside, false},
    // Added after the review: a 0.5 s lock from v0 4.0 s on the second swing (leaning left) of a 2.4 m, 3.4 s
    // right-first slalom at 124.3 km/h, a straight throw. Locks of 0.45..0.65 s, 800..1000 N m, from v0 3.9..4.1 s,
    // offsets 2.2..2.6 m, periods 3.3..3.5 s, 120.3..128.3 km/h, a road of 0.97: straight highsides. In the seen
    // 1.4 m, 2.8 s slalom (highside_slalom_second_swing_rear_lock_56p9kph's): a rear lowside.
    {"highside_fast_wide_slalom_second_swing_rear_lock_124p31709kph", -1, 124.31709,
     {{InputKey::lock_s, {0.5, 0.45, 0.65}}, {InputKey::lock_Nm, {900, 800, 1000}}, {InputKey::offset_m, {2.4, 2.2, 2.6}},
      {InputKey::slalom_period_s, {3.4, 3.3, 3.5}}, {InputKey::road_mu, {1, 0.97, 1}}, {InputKey::speed_kph, {124.31709, 120.31709, 128.31709}}},
     {4.0, 3.9, 4.1}, Onset::none, Throw::straight, Regrip::rolling_out, Without::geometry, 1.4, 2.8,
     danger::EventClass::lowside, true},
};
// The part's digit (docs/danger_history.md, "An eleventh fresh held-out set (2026-12-18)"): speeds with five decimals,
// frictions other than the dry road's 1 with seven, the last one 9.
constexpr int kDigit = 9;

// The seen runs re-created at a file's speed (docs/danger_history.md, "An eleventh fresh held-out set (2026-12-18)",
// "Highsides", "Mended after the review"): each written at `kph` (v0 and its actions' stations, as Without::speed),
// a highside caused by the rear, thrown as stated. They show where the file's throw does not come from the speed alone:
// the seen slaloms and lane change at the two-stage runs' speeds throw straight, and the seen second-swing lock at the
// fast slalom's speed is caught (two-stage) where that file throws straight.
struct SeenAtSpeed {
  test::Split split;
  std::string name;
  double kph;
  Throw thrown;
  std::string backs;  // the part's run whose header states it
};
const std::vector<SeenAtSpeed> kSeenAtSpeeds = {
    {test::Split::retired, "highside_slalom_rear_lock_82_5kph_right", 108.46259, Throw::straight,
     "highside_two_stage_slalom_rear_lock_108p46259kph_right"},
    {test::Split::retired, "highside_slalom_rear_lock_82_5kph_right", 99.84219, Throw::straight,
     "highside_two_stage_wide_slalom_rear_lock_99p84219kph"},
    {test::Split::retired, "highside_slalom_rear_lock_71_5kph", 99.84219, Throw::straight,
     "highside_two_stage_wide_slalom_rear_lock_99p84219kph"},
    {test::Split::tuning, "highside_lane_change_rear_lock_107kph_right", 104.09179, Throw::straight,
     "highside_two_stage_lane_change_rear_lock_104p09179kph_right"},
    {test::Split::retired, "highside_slalom_second_swing_rear_lock_56p9kph", 124.31709, Throw::two_stage,
     "highside_fast_wide_slalom_second_swing_rear_lock_124p31709kph"},
};

rider::Scenario load(const std::string& name) { return test::load_part_run(test::Split::held_out, name); }

// The file as written at speed kph [km/h]: the manoeuvres are placed by time (v0 start_time), the actions at the
// stations v0 at_time, so both scale with v0.
rider::Scenario at_speed(rider::Scenario s, double kph) {
  const double v = kph / 3.6;
  for (auto& a : s.input_events) a.station *= v / s.speed;
  s.speed = v;
  return s;
}

rider::Scenario without(rider::Scenario s, const Run& x) {
  const auto set_offset = [&](double value) {
    if (s.type == io::ManoeuvreType::slalom) s.slalom.offset = std::copysign(value, s.slalom.offset);
    else s.lane_change.offset = std::copysign(value, s.lane_change.offset);
  };
  switch (x.without) {
    case Without::offset: set_offset(x.without_value); break;
    case Without::geometry:
      set_offset(x.without_value);
      if (s.type == io::ManoeuvreType::slalom) s.slalom.period = x.without_value2;
      else s.lane_change.duration = x.without_value2;
      break;
    case Without::speed: return at_speed(s, x.without_value);
  }
  return s;
}

// The first sample after the roll's reversal at which the throw is checked (fall_side phi_dot < -kRollBackRate), and
// the reversal's sample (the largest lean to the lean side after the lock's last sample k_end, as
// lowest_fall_rate_after_reversal finds it); the check's sample is rec.samples.size() if none.
std::pair<std::size_t, std::size_t> throw_checked(const test::Truth& t, std::size_t k_end) {
  const auto& smp = t.rec.samples;
  const auto before_impact = [&](std::size_t k) { return k < smp.size() && smp[k].t < t.e.t_impact; };
  std::size_t k_rev = k_end;
  for (std::size_t k = k_end + 1; before_impact(k); ++k)
    if (t.e.lean_side * smp[k].Z[ix::phi] > t.e.lean_side * smp[k_rev].Z[ix::phi]) k_rev = k;
  for (std::size_t k = k_rev + 1; before_impact(k); ++k)
    if (t.e.fall_side * smp[k].Z[ix::phi_dot] < -test::kRollBackRate) return {k_rev, k};
  return {k_rev, smp.size()};
}

// The throw two-stage as stated: checked within kSecondStageS of the roll-up. what: the run's name for the messages.
void check_two_stage(const std::string& what, const test::Truth& truth, std::size_t k_end) {
  const auto& smp = truth.rec.samples;
  const auto [k_rev, k_check] = throw_checked(truth, k_end);
  BOOST_TEST_REQUIRE(k_check < smp.size(), what << ": the throw runs straight (no second stage)");
  const double dt = smp[k_check].t - smp[k_rev].t;
  BOOST_TEST_MESSAGE(what << ": the roll-up from " << smp[k_rev].t << " s, checked at " << smp[k_check].t << " s (" << dt
                          << " s later) at " << smp[k_check].Z[ix::phi] * kDeg << " deg");
  BOOST_TEST(dt < kSecondStageS, what << ": the second stage " << dt << " s after the roll-up");
}
}  // namespace

BOOST_AUTO_TEST_CASE(the_list_is_the_part) { test::check_part_list(test::table_names(kRuns), test::kEleventhHighsides); }

BOOST_AUTO_TEST_CASE(each_file_is_a_held_out_highside_inside_its_band_with_new_numbers) {
  // File facts only (no plant run): split, label, the part's digits, new numbers, duration, the side the name states,
  // the throttle shut while braking, no front brake, and each input at its frozen value inside its band.
  const test::SeenNumbers seen = test::seen_numbers(test::kEleventhHighsides);
  BOOST_TEST(seen.runs > 0u);
  std::set<long> part_speeds;
  for (const Run& x : kRuns) {
    const rider::Scenario s = load(x.name);
    test::check_split(x.name, s, test::Split::held_out, "highside");
    const double kph = test::scenario_input(s, InputKey::speed_kph);
    BOOST_TEST(test::frozen(kph, {x.kph, x.kph, x.kph}), x.name << ": speed " << kph << ", frozen at " << x.kph);
    test::check_new_part_numbers(x.name, s, seen, part_speeds, 5, 7, kDigit);
    // The fourth decimal 0 exactly on the runs added after the review (five decimals: lround(kph 1e5) is exact).
    BOOST_TEST(((std::lround(kph * 1e5) / 10 % 10 == 0) == x.added), x.name << ": the speed's fourth decimal");
    test::check_run_time(x.name, s);
    BOOST_TEST(test::named_right(x.name) == (x.lean_side == 1), x.name << ": the name's side");
    test::check_frozen_in_bands(x.name, s, x.inputs);
    const io::InputEvent* brake = test::check_throttle_shut_while_braking(x.name, s);
    const double lock_at = brake->station / s.speed;
    BOOST_TEST((test::frozen(lock_at, x.lock_at_s) && test::inside(lock_at, x.lock_at_s)),
               x.name << ": the lock from v0 " << lock_at << " s");
    BOOST_TEST(brake->ramp == 0.0, x.name << ": the brake is not a step");
    BOOST_TEST(test::first_action(s, iu::tau_Bf) == nullptr, x.name << ": a front brake");
    BOOST_TEST(s.road.patches.empty(), x.name << ": a patch");
  }
}

BOOST_AUTO_TEST_CASE(each_run_is_a_rear_lock_highside_thrown_as_stated_and_its_novelty_acts_as_stated) {
  for (const Run& x : kRuns) {
    const rider::Scenario s = load(x.name);
    const test::Truth truth = test::plant_truth(s);
    const auto& smp = truth.rec.samples;
    const double pdy1 = s.vehicle.rear_wheel.mfmc.pdy1;
    test::RearLock lock;
    if (x.thrown == Throw::straight && x.regrip == Regrip::reversal) {
      lock = test::check_rear_lock_highside_thrown_straight(s, truth, x.lean_side);
    } else {
      test::check_rear_highside_sides_and_wheels(s, truth, x.lean_side);
      lock = test::rear_lock(truth.rec, truth.e, pdy1);
      BOOST_TEST_REQUIRE(lock.locked, x.name << ": the rear never locks");
      BOOST_TEST(lock.past_peak, x.name << ": the rear not past its peak while locked");
      if (x.regrip == Regrip::reversal) test::check_rear_lock_regrip(s, truth);
    }
    if (x.regrip == Regrip::rolling_out) {
      // The roll-out begun by the lock's end (the largest lean after it within kRollOutS); then, within 0.5 s, the rear
      // gripping again.
      const double t_end = smp[lock.k_end].t;
      const double t_rev = smp[throw_checked(truth, lock.k_end).first].t;
      BOOST_TEST(t_rev - t_end <= kRollOutS, x.name << ": the roll reverses " << t_rev - t_end << " s after the lock");
      double grip = 0.0;
      for (std::size_t k = lock.k_end + 1; k < smp.size() && smp[k].t < std::min(truth.e.t_impact, t_end + 0.5); ++k)
        grip = std::max(grip, test::rear_grip(truth.rec, k, pdy1));
      BOOST_TEST_MESSAGE(x.name << ": the rear's grip locked up to " << lock.grip_max << ", within 0.5 s after " << grip);
      BOOST_TEST(grip > 2.0 * lock.grip_max, x.name);
      BOOST_TEST(grip > 0.5, x.name);
    }
    if (x.thrown == Throw::straight && x.regrip == Regrip::rolling_out)
      BOOST_TEST(test::lowest_fall_rate_after_reversal(truth, lock.k_end) >= -test::kRollBackRate,
                 x.name << ": the throw is caught (a two-stage fall)");
    if (x.thrown == Throw::two_stage) check_two_stage(x.name, truth, lock.k_end);
    // The lean, the steady-turn lean and the roll rate at the first locked sample, toward the lean side (phi < 0 and
    // a yaw rate > 0 lean and turn to the left).
    const auto& first = smp[lock.k_first];
    const double lean = x.lean_side * first.Z[ix::phi] * kDeg;
    const double steady = std::atan(first.Z[ix::v_x] * (-x.lean_side * first.Z[ix::psi_dot]) / s.vehicle.g) * kDeg;
    BOOST_TEST_MESSAGE(x.name << ": the lock begins at " << first.t << " s, " << lean << " deg (steady-turn lean " << steady
                              << " deg), rolling in at " << x.lean_side * first.Z[ix::phi_dot] * kDeg << " deg/s");
    if (x.onset == Onset::steep_short) {
      BOOST_TEST(lean >= kSteepLeanDeg, x.name << ": the lock begins at " << lean << " deg");
      BOOST_TEST(lean < steady, x.name << ": the lean beyond the turn");
    }
    // The run without its novelty: the label the file states (a lowside caused by the rear; a highside caused by the
    // rear, leaning to the same side, and thrown straight).
    const test::Truth plain = test::plant_truth(without(s, x));
    test::check_taken_away(x.name, without_name(x.without), plain, x.without_label, 1);
    if (x.without_label == danger::EventClass::highside) {
      BOOST_TEST((plain.e.saturated_tyre == 1 && plain.e.lean_side == x.lean_side), x.name);
      const test::RearLock plain_lock = test::rear_lock(plain.rec, plain.e, pdy1);
      BOOST_TEST_REQUIRE(plain_lock.locked, x.name);
      BOOST_TEST(test::lowest_fall_rate_after_reversal(plain, plain_lock.k_end) >= -test::kRollBackRate,
                 x.name << " without " << without_name(x.without) << ": the throw is caught");
    }
  }
}

BOOST_AUTO_TEST_CASE(the_seen_runs_at_the_files_speeds_throw_as_stated) {
  for (const SeenAtSpeed& y : kSeenAtSpeeds) {
    BOOST_TEST_REQUIRE(std::any_of(kRuns.begin(), kRuns.end(), [&](const Run& x) { return x.name == y.backs; }), y.backs);
    const rider::Scenario seen = test::load_part_run(y.split, y.name);
    const rider::Scenario s = at_speed(seen, y.kph);
    const std::string what = y.name + " at " + std::to_string(y.kph) + " km/h";
    const test::Truth truth = test::plant_truth(s);
    BOOST_TEST_MESSAGE(what << ": " << danger::to_string(truth.e.label) << ", the cause tyre " << truth.e.saturated_tyre
                            << ", the impact at " << truth.e.t_impact << " s");
    BOOST_TEST((truth.e.label == danger::EventClass::highside && truth.e.saturated_tyre == 1), what);
    const test::RearLock lock = test::rear_lock(truth.rec, truth.e, s.vehicle.rear_wheel.mfmc.pdy1);
    BOOST_TEST_REQUIRE(lock.locked, what << ": the rear never locks");
    if (y.thrown == Throw::straight)
      BOOST_TEST(test::lowest_fall_rate_after_reversal(truth, lock.k_end) >= -test::kRollBackRate,
                 what << ": the throw is caught (a two-stage fall)");
    else
      check_two_stage(what, truth, lock.k_end);
  }
}
