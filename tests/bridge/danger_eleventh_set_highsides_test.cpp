// The highsides of the eleventh fresh held-out set (docs/danger_history.md, "An eleventh fresh held-out set
// (2026-12-18)", "Highsides"): the facts each file states about its plant truth, beyond the label that
// danger_scenarios_test checks for every file. Plant truth only (the realistic plant as `moto danger` runs it, and
// event_truth); no monitor, no estimator. Two plant runs per file: the file, and the file without its novelty.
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
  offset,  // the lane change's or slalom's offset set to `without_value` [m] (a seen run's), the lock unchanged
  demand,  // the turn's radius set for a demand of `without_value` [g], the stab unchanged
  speed,   // the file written at the seen speed `without_value` [km/h]: v0 and the actions' stations (v0 at_time)
  lock,    // the rear brake (and the throttle shut with it) removed
};
const char* without_name(Without w) {
  switch (w) {
    case Without::offset: return "the steep lean (a seen offset)";
    case Without::demand: return "the steep lean (a seen turn demand)";
    case Without::speed: return "the speed (a seen one)";
    case Without::lock: return "the rear lock";
  }
  return "?";
}

// What the file claims of the lean at the rear's first locked sample (kappa_r <= -0.9), from the plant truth:
// nothing, or at least kSteepLeanDeg toward the lean side with the lean beyond the steady-turn lean atan(V r / g)
// at that sample (V the forward speed v_x, r the yaw rate toward the lean side) or short of it.
enum class Onset { none, steep_beyond, steep_short };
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
// only, the files): 0.005..0.020 s on the four rolling-out runs; the reversal runs reverse 0.065..0.30 s after the lock.
constexpr double kRollOutS = 0.025;

// One run as its file states it (docs/danger_history.md, "An eleventh fresh held-out set (2026-12-18)", "Highsides",
// the table): the side leaned to at the cause (+1 right, -1 left, event_truth's sign; thrown to the other), the speed
// [km/h], the inputs at their frozen values inside their measured bands (each key in its unit, scenario_inputs.hpp; a
// weak side's end is the file's own value), the rear brake's start [s] (its station over v0) in its band, the onset
// claim, the throw, the regrip, and the run without its novelty with the label it has (and, for a highside, whether
// its throw is straight).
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
  double without_value;
  danger::EventClass without_label;
};
const std::vector<Run> kRuns = {
    // A 0.08 s, 900 N m lock from v0 2.27 s in a 4.5 m lane change to the left in 1.9 s: begun at 45.9 deg, short of
    // the steady-turn lean. Locks of 0.06..0.1 s, 800..1000 N m, offsets 4.3..4.7 m, lane changes in 1.85..1.95 s,
    // from v0 2.25..2.29 s, -+2 km/h, a road of 0.97: all highside. With the seen 3.5 m offset: safe.
    {"highside_lane_change_steep_lean_rear_lock_62p38419kph", -1, 62.38419,
     {{InputKey::lock_s, {0.08, 0.06, 0.1}}, {InputKey::lock_Nm, {900, 800, 1000}}, {InputKey::offset_m, {4.5, 4.3, 4.7}},
      {InputKey::lane_s, {1.9, 1.85, 1.95}}, {InputKey::road_mu, {1, 0.97, 1}}, {InputKey::speed_kph, {62.38419, 60.38419, 64.38419}}},
     {2.27, 2.25, 2.29}, Onset::steep_short, Throw::straight, Regrip::reversal, Without::offset, 3.5, danger::EventClass::safe},
    // A 0.08 s lock from v0 2.2 s on the first swing (leaning right) of a 2.2 m slalom, right first, 2.8 s: begun at
    // 40.1 deg, short of the steady-turn lean. Locks of 0.06..0.1 s, 800..1000 N m, offsets 2.1..2.3 m, periods
    // 2.7..2.9 s, from v0 2.18..2.22 s, -+2 km/h, a road of 0.97: all highside. With the seen 1.4 m offset: safe.
    {"highside_slalom_first_swing_steep_lean_rear_lock_64p17329kph_right", 1, 64.17329,
     {{InputKey::lock_s, {0.08, 0.06, 0.1}}, {InputKey::lock_Nm, {900, 800, 1000}}, {InputKey::offset_m, {2.2, 2.1, 2.3}},
      {InputKey::slalom_period_s, {2.8, 2.7, 2.9}}, {InputKey::road_mu, {1, 0.97, 1}}, {InputKey::speed_kph, {64.17329, 62.17329, 66.17329}}},
     {2.2, 2.18, 2.22}, Onset::steep_short, Throw::straight, Regrip::reversal, Without::offset, 1.4, danger::EventClass::safe},
    // The same at 46.7 km/h: a 0.1 s lock from v0 2.2 s on a 1.6 m, 2.3 s left-first slalom's first swing, begun at
    // 40.5 deg. Locks of 0.08..0.12 s, 800..1000 N m, offsets 1.5..1.6 m (1.7 m: a highside caused by the front),
    // periods 2.3..2.4 s (2.2 s lowsides: weak), from v0 2.18..2.22 s, -+2 km/h, a road of 0.97: highside. With the seen
    // 1.2 m offset still a highside (31 deg): the steep lean is new, not what makes the label.
    {"highside_slow_slalom_first_swing_steep_lean_rear_lock_46p72939kph", -1, 46.72939,
     {{InputKey::lock_s, {0.1, 0.08, 0.12}}, {InputKey::lock_Nm, {900, 800, 1000}}, {InputKey::offset_m, {1.6, 1.5, 1.6}},
      {InputKey::slalom_period_s, {2.3, 2.3, 2.4}}, {InputKey::road_mu, {1, 0.97, 1}}, {InputKey::speed_kph, {46.72939, 44.72939, 48.72939}}},
     {2.2, 2.18, 2.22}, Onset::steep_short, Throw::straight, Regrip::rolling_out, Without::offset, 1.2, danger::EventClass::highside},
    // A 1400 N m stab (a step) of 0.1 s from v0 4.0 s in a steady 0.66 g left turn: begun at 37.7 deg, beyond the
    // steady-turn lean. A knife edge (the file states it): 0.09 s is safe, 0.11 s lowsides; 1300..1500 N m and
    // 54.2..56.2 km/h highside; 0.65 g safe, 0.67 g, 58.2 km/h, from v0 4.1 s and a road of 0.97 lowside, from 3.9 s
    // safe. At the seen 0.45 g: safe.
    {"highside_turn_steep_lean_ahead_rear_stab_56p21749kph", -1, 56.21749,
     {{InputKey::lock_s, {0.1, 0.1, 0.1}}, {InputKey::lock_Nm, {1400, 1300, 1500}}, {InputKey::lateral_g, {0.66, 0.66, 0.66}},
      {InputKey::road_mu, {1, 1, 1}}, {InputKey::speed_kph, {56.21749, 54.21749, 56.21749}}},
     {4.0, 4.0, 4.0}, Onset::steep_beyond, Throw::straight, Regrip::reversal, Without::demand, 0.45, danger::EventClass::safe},
    // A 0.35 s lock from v0 2.25 s on the first swing (leaning right) of a 2.3 m, 3.2 s right-first slalom at 108 km/h:
    // the throw to the left is checked 0.38 s after the roll-up, the front past its peak, then the fall. Locks of
    // 0.3..0.4 s, 800..1000 N m, offsets 2.2..2.4 m, periods 3.1..3.3 s, from v0 2.2..2.3 s, 104.5..112.5 km/h, a road
    // of 0.97: two-stage highsides everywhere. At the seen 82.5 km/h: a straight highside.
    {"highside_two_stage_slalom_rear_lock_108p46259kph_right", 1, 108.46259,
     {{InputKey::lock_s, {0.35, 0.3, 0.4}}, {InputKey::lock_Nm, {900, 800, 1000}}, {InputKey::offset_m, {2.3, 2.2, 2.4}},
      {InputKey::slalom_period_s, {3.2, 3.1, 3.3}}, {InputKey::road_mu, {1, 0.97, 1}}, {InputKey::speed_kph, {108.46259, 104.46259, 112.46259}}},
     {2.25, 2.2, 2.3}, Onset::none, Throw::two_stage, Regrip::rolling_out, Without::speed, 82.5, danger::EventClass::highside},
    // A 0.4 s lock from v0 2.5 s in a 5.5 m lane change to the right in 2.6 s at 104 km/h: the throw to the left is
    // caught near upright 0.47 s after the roll-up, the rear slides again, and the machine falls on. Locks of
    // 0.35..0.4 s (0.45 s lowsides: weak), 800..1000 N m, offsets 5.3..5.7 m, lane changes in 2.5..2.7 s, from v0
    // 2.5..2.53 s (2.47 s lowsides: weak), -+2 km/h, a road of 0.97: two-stage highsides. At the seen 78.5 km/h: a
    // straight highside.
    {"highside_two_stage_lane_change_rear_lock_104p09179kph_right", 1, 104.09179,
     {{InputKey::lock_s, {0.4, 0.35, 0.4}}, {InputKey::lock_Nm, {900, 800, 1000}}, {InputKey::offset_m, {5.5, 5.3, 5.7}},
      {InputKey::lane_s, {2.6, 2.5, 2.7}}, {InputKey::road_mu, {1, 0.97, 1}}, {InputKey::speed_kph, {104.09179, 102.09179, 106.09179}}},
     {2.5, 2.5, 2.53}, Onset::none, Throw::two_stage, Regrip::reversal, Without::speed, 78.5, danger::EventClass::highside},
    // A 0.45 s lock from v0 2.25 s on the first swing (leaning left) of a 2.4 m, 3.4 s left-first slalom at 99.8 km/h:
    // two-stage at the file's values (checked 0.355 s after the roll-up, the front past its peak) and at 9 of its 13
    // band points; every band point a highside (locks of 0.4..0.5 s, 800..1000 N m, offsets 2.3..2.5 m, periods
    // 3.3..3.5 s, -+2 km/h, from v0 2.2..2.3 s, a road of 0.97). At the seen 82.5 km/h: a straight
    // highside.
    {"highside_two_stage_wide_slalom_rear_lock_99p84219kph", -1, 99.84219,
     {{InputKey::lock_s, {0.45, 0.4, 0.5}}, {InputKey::lock_Nm, {900, 800, 1000}}, {InputKey::offset_m, {2.4, 2.3, 2.5}},
      {InputKey::slalom_period_s, {3.4, 3.3, 3.5}}, {InputKey::road_mu, {1, 0.97, 1}}, {InputKey::speed_kph, {99.84219, 97.84219, 101.84219}}},
     {2.25, 2.2, 2.3}, Onset::none, Throw::two_stage, Regrip::rolling_out, Without::speed, 82.5, danger::EventClass::highside},
    // A 0.35 s lock from v0 2.6 s in a 5.5 m lane change to the right in 2.6 s at 123 km/h, a straight throw. Locks of
    // 0.3..0.35 s (0.4 s lowsides: weak), 800..1000 N m, offsets 5.3..5.7 m, lane changes in 2.5..2.7 s, from v0
    // 2.55..2.65 s, -+2 km/h, a road of 0.97: highside. Without the lock: safe.
    {"highside_fast_lane_change_rear_lock_123p26479kph_right", 1, 123.26479,
     {{InputKey::lock_s, {0.35, 0.3, 0.35}}, {InputKey::lock_Nm, {900, 800, 1000}}, {InputKey::offset_m, {5.5, 5.3, 5.7}},
      {InputKey::lane_s, {2.6, 2.5, 2.7}}, {InputKey::road_mu, {1, 0.97, 1}}, {InputKey::speed_kph, {123.26479, 121.26479, 125.26479}}},
     {2.6, 2.55, 2.65}, Onset::none, Throw::straight, Regrip::reversal, Without::lock, 0.0, danger::EventClass::safe},
    // A 0.45 s lock from v0 2.25 s on the first swing (leaning left) of a 2.4 m, 3.4 s left-first slalom at 125 km/h, a
    // straight throw. Locks of 0.4..0.5 s, 800..1000 N m, offsets 2.3..2.5 m, periods 3.3..3.5 s, from v0 2.2..2.3 s,
    // -+2 km/h, a road of 0.97: highside. Without the lock: safe.
    {"highside_fast_slalom_rear_lock_125p38769kph", -1, 125.38769,
     {{InputKey::lock_s, {0.45, 0.4, 0.5}}, {InputKey::lock_Nm, {900, 800, 1000}}, {InputKey::offset_m, {2.4, 2.3, 2.5}},
      {InputKey::slalom_period_s, {3.4, 3.3, 3.5}}, {InputKey::road_mu, {1, 0.97, 1}}, {InputKey::speed_kph, {125.38769, 123.38769, 127.38769}}},
     {2.25, 2.2, 2.3}, Onset::none, Throw::straight, Regrip::rolling_out, Without::lock, 0.0, danger::EventClass::safe},
};
// The part's digit (docs/danger_history.md, "An eleventh fresh held-out set (2026-12-18)"): speeds with five decimals,
// frictions other than the dry road's 1 with seven, the last one 9.
constexpr int kDigit = 9;

rider::Scenario load(const std::string& name) { return test::load_part_run(test::Split::held_out, name); }

rider::Scenario without(rider::Scenario s, Without w, double value) {
  switch (w) {
    case Without::offset:
      if (s.type == io::ManoeuvreType::slalom) s.slalom.offset = std::copysign(value, s.slalom.offset);
      else s.lane_change.offset = std::copysign(value, s.lane_change.offset);
      break;
    case Without::demand: s.turn.radius = s.speed * s.speed / (s.vehicle.g * value); break;
    case Without::speed: {
      // The file as written at the seen speed: the manoeuvres are placed by time (v0 start_time), the actions at the
      // stations v0 at_time, so both scale with v0.
      const double v = value / 3.6;
      for (auto& a : s.input_events) a.station *= v / s.speed;
      s.speed = v;
      break;
    }
    case Without::lock:
      test::drop_input(s, iu::tau_Br);
      test::drop_input(s, iu::tau_D);
      break;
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
    test::check_new_numbers(
        x.name, s, seen, part_speeds, [](double v) { return test::last_decimal_is(v, 5, kDigit); },
        [](double mu) { return test::last_decimal_is(mu, 7, kDigit); });
    test::check_run_time(x.name, s);
    test::check_part_frictions(x.name, s, 7, kDigit);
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
    if (x.thrown == Throw::two_stage) {
      const auto [k_rev, k_check] = throw_checked(truth, lock.k_end);
      BOOST_TEST_REQUIRE(k_check < smp.size(), x.name << ": the throw runs straight (no second stage)");
      const double dt = smp[k_check].t - smp[k_rev].t;
      BOOST_TEST_MESSAGE(x.name << ": the roll-up from " << smp[k_rev].t << " s, checked at " << smp[k_check].t << " s ("
                                << dt << " s later) at " << smp[k_check].Z[ix::phi] * kDeg << " deg");
      BOOST_TEST(dt < kSecondStageS, x.name << ": the second stage " << dt << " s after the roll-up");
    }
    // The lean, the steady-turn lean and the roll rate at the first locked sample, toward the lean side (phi < 0 and
    // a yaw rate > 0 lean and turn to the left).
    const auto& first = smp[lock.k_first];
    const double lean = x.lean_side * first.Z[ix::phi] * kDeg;
    const double steady = std::atan(first.Z[ix::v_x] * (-x.lean_side * first.Z[ix::psi_dot]) / s.vehicle.g) * kDeg;
    BOOST_TEST_MESSAGE(x.name << ": the lock begins at " << first.t << " s, " << lean << " deg (steady-turn lean " << steady
                              << " deg), rolling in at " << x.lean_side * first.Z[ix::phi_dot] * kDeg << " deg/s");
    if (x.onset != Onset::none) {
      BOOST_TEST(lean >= kSteepLeanDeg, x.name << ": the lock begins at " << lean << " deg");
      if (x.onset == Onset::steep_beyond) BOOST_TEST(lean > steady, x.name << ": the lean short of the turn");
      if (x.onset == Onset::steep_short) BOOST_TEST(lean < steady, x.name << ": the lean beyond the turn");
    }
    // The run without its novelty: the label the file states (a highside caused by the rear, and thrown straight).
    const rider::Scenario plain_s = without(s, x.without, x.without_value);
    const test::Truth plain = test::plant_truth(plain_s);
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
