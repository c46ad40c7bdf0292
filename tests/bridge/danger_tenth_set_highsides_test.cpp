// The highsides of the tenth fresh held-out set (docs/danger_history.md, "A tenth fresh held-out set (2026-12-18)",
// "Highsides"): the facts each file states about its plant truth, beyond the label that danger_scenarios_test checks
// for every file. Plant truth only (the realistic plant as `moto danger` runs it, and event_truth); no monitor, no
// estimator. Two plant runs per file: the file, and the file without its novelty.
// Seen at the tenth look (2026-12-18) and retired from the library on 2026-12-18: the files live in
// scenarios/danger_retired, tuning runs that `moto danger` runs only when asked (docs/danger.md, "Retired runs").
#define BOOST_TEST_MODULE danger_tenth_set_highsides_test
#include <boost/test/unit_test.hpp>

#include <cmath>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "danger_tenth_set_highsides.hpp"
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

// The file without its novelty (one plant run).
enum class Without {
  push,     // the bar push removed (the file's tau action): the same lock at the same station
  quintic,  // the seen lane changes' quintic shape instead of the cosine, the lock unchanged
  patch,    // the high-friction patch removed: the dry road everywhere
  step,     // the slow squeeze set as a step (ramp 0), its torque, start and length unchanged
};
const char* without_name(Without w) {
  switch (w) {
    case Without::push: return "the bar push";
    case Without::quintic: return "the cosine shape";
    case Without::patch: return "the high-friction patch";
    case Without::step: return "the slow squeeze";
  }
  return "?";
}

// What the file claims of the lean at the rear's first locked sample (kappa_r <= -0.9), from the plant truth:
// nothing, or at least kSteepLeanDeg toward the lean side, rolling in, with the lean ahead of the turn (more than the
// steady-turn lean atan(V r / g) at that sample, V the forward speed v_x and r the yaw rate toward the lean side) or
// short of it.
enum class Onset { none, steep_ahead, steep_short };
constexpr double kSteepLeanDeg = 36.0;  // the set's steep lean (docs/danger_history.md, the tenth set's brief)

// One run as its file states it (docs/danger_history.md, "A tenth fresh held-out set (2026-12-18)", "Highsides", the
// table): the side leaned to at the cause (+1 right, -1 left, event_truth's sign; thrown to the other), the speed
// [km/h] (its frozen value; its band is a row of `inputs`), the inputs at their frozen values inside their measured
// bands (each key in its unit, scenario_inputs.hpp; a weak side's end is the file's own value), the rear brake's start
// [s] (its station over v0) and its ramp [s] (0: a step) in their bands, the onset claim, and the run without its novelty with the label it has.
// "Highside" in a band means a highside with the rear as the cause, passing the regrip and straight-throw checks.
struct Run {
  std::string name;
  int lean_side;
  double kph;
  std::vector<std::pair<InputKey, Band>> inputs;
  Band lock_at_s;
  Band ramp_s;
  Onset onset;
  Without without;
  danger::EventClass without_label;
};
const Band kStep{0.0, 0.0, 0.0};  // a step brake (ramp 0)
const std::vector<Run> kRuns = {
    // A 45 N m push for 0.25 s from 3.0 s in a 0.45 g left turn; the 1400 N m lock 0.25 s into it begins at 37 deg, the
    // lean ahead of the turn. Pushes of 40..50 N m, 0.22..0.28 s, locks of 0.09..0.12 s (0.13 lowsides), 1200..1600 N m,
    // 0.43..0.47 g, 57.1339..60.1339 km/h (61.1339 lowsides: weak), roads of 0.97, 0.99 highside. Without the push: safe.
    {"highside_turn_bar_push_lean_ahead_rear_lock_59p1339kph", -1, 59.1339,
     {{InputKey::lock_s, {0.11, 0.09, 0.12}}, {InputKey::lock_Nm, {1400, 1200, 1600}}, {InputKey::push_Nm, {-45, -50, -40}},
      {InputKey::push_s, {0.25, 0.22, 0.28}}, {InputKey::lateral_g, {0.45, 0.43, 0.47}}, {InputKey::road_mu, {1, 0.97, 1}},
      {InputKey::speed_kph, {59.1339, 57.1339, 60.1339}}},
     {3.25, 3.23, 3.27}, kStep, Onset::steep_ahead, Without::push, danger::EventClass::safe},
    // A 50 N m push in a 0.42 g left turn; the lock 0.3 s into it begins at 38 deg, still rolling in, short of the
    // steady-turn lean. Pushes of 45..60 N m (40 lowsides), locks of 0.08..0.12 s (0.14 lowsides), the lock 0.28..0.32 s
    // into the push, 0.40..0.44 g, -+2 km/h highside. Without the push: safe.
    {"highside_turn_bar_push_rolling_in_rear_lock_66p0739kph", -1, 66.0739,
     {{InputKey::lock_s, {0.10, 0.08, 0.12}}, {InputKey::lock_Nm, {1400, 1200, 1600}}, {InputKey::push_Nm, {-50, -60, -45}},
      {InputKey::push_s, {0.25, 0.22, 0.28}}, {InputKey::lateral_g, {0.42, 0.40, 0.44}}, {InputKey::road_mu, {1, 0.97, 1}},
      {InputKey::speed_kph, {66.0739, 64.0739, 68.0739}}},
     {3.30, 3.28, 3.32}, kStep, Onset::steep_short, Without::push, danger::EventClass::safe},
    // A 40 N m push into the lean back (leaning right) of a 3 m lane change to the left in 2 s; pushes of 35..50 N m,
    // locks of 0.09..0.14 s, offsets 2.8..3.2 m, lane changes in 1.9..2.0 s (2.1 s stays up) highside. Without the push:
    // safe.
    {"highside_lane_change_lean_back_bar_push_rear_lock_59p8869kph_right", 1, 59.8869,
     {{InputKey::lock_s, {0.10, 0.09, 0.14}}, {InputKey::lock_Nm, {1400, 1200, 1600}}, {InputKey::push_Nm, {40, 35, 50}},
      {InputKey::offset_m, {3.0, 2.8, 3.2}}, {InputKey::lane_s, {2.0, 1.9, 2.0}}, {InputKey::road_mu, {1, 0.97, 1}},
      {InputKey::speed_kph, {59.8869, 57.8869, 61.8869}}},
     {3.25, 3.23, 3.27}, kStep, Onset::none, Without::push, danger::EventClass::safe},
    // A 0.25 s, 900 N m lock just after the curvature jump of a 3.5 m cosine lane change in 2 s (to the left; to the
    // right): locks of 0.2..0.3 s, 700..1100 N m, offsets 3.15..3.85 m, lane changes in 1.9..2.1 s, -+2 km/h, roads of
    // 0.97, 0.99 and the lock's start -+0.03 s highside (the left one's from v0 2.14 s stays up, from 2.02 s lowsides;
    // the right one's from 2.05 s lowsides). In the quintic lane change the same lock lowsides.
    {"highside_cosine_lane_change_rear_lock_60p1339kph", -1, 60.1339,
     {{InputKey::lock_s, {0.25, 0.2, 0.3}}, {InputKey::lock_Nm, {900, 700, 1100}}, {InputKey::offset_m, {3.5, 3.15, 3.85}},
      {InputKey::lane_s, {2.0, 1.9, 2.1}}, {InputKey::road_mu, {1, 0.97, 1}}, {InputKey::speed_kph, {60.1339, 58.1339, 62.1339}}},
     {2.08, 2.05, 2.11}, kStep, Onset::none, Without::quintic, danger::EventClass::lowside},
    {"highside_cosine_lane_change_rear_lock_62p0339kph_right", 1, 62.0339,
     {{InputKey::lock_s, {0.25, 0.2, 0.3}}, {InputKey::lock_Nm, {900, 700, 1100}}, {InputKey::offset_m, {3.5, 3.15, 3.85}},
      {InputKey::lane_s, {2.0, 1.9, 2.1}}, {InputKey::road_mu, {1, 0.97, 1}}, {InputKey::speed_kph, {62.0339, 60.0339, 64.0339}}},
     {2.11, 2.08, 2.14}, kStep, Onset::none, Without::quintic, danger::EventClass::lowside},
    // A slow squeeze: the rear brake ramped to 1200 N m over 0.22 s (0.35 s in all) from v0 2.24 s in the first half of a
    // 3.5 m lane change to the right in 2 s: brakes of 0.3..0.4 s, ramps of 0.18..0.25 s, from v0 2.21..2.27 s,
    // 1000..1400 N m, offsets 3.15..3.85 m, lane changes in 1.9..2.1 s, -+2 km/h, roads of 0.97, 0.99 highside. As a step
    // (and ramped over 0.1 s) the same brake lowsides.
    {"highside_lane_change_slow_squeeze_rear_lock_60p2459kph_right", 1, 60.2459,
     {{InputKey::lock_s, {0.35, 0.3, 0.4}}, {InputKey::lock_Nm, {1200, 1000, 1400}}, {InputKey::offset_m, {3.5, 3.15, 3.85}},
      {InputKey::lane_s, {2.0, 1.9, 2.1}}, {InputKey::road_mu, {1, 0.97, 1}}, {InputKey::speed_kph, {60.2459, 58.2459, 62.2459}}},
     {2.24, 2.21, 2.27}, {0.22, 0.18, 0.25}, Onset::none, Without::step, danger::EventClass::lowside},
    // The same squeeze, 0.3 s in all from v0 2.16 s, in a 3 m lane change to the left in 1.8 s: brakes of 0.27..0.33 s,
    // ramps of 0.18..0.25 s, from v0 2.13..2.19 s, 1000..1400 N m, offsets 2.7..3.3 m, lane changes in 1.7..1.9 s,
    // -+2 km/h, roads of 0.97, 0.99 highside. As a step (and ramped over 0.1 s) the same brake lowsides.
    {"highside_lane_change_slow_squeeze_rear_lock_59p6559kph", -1, 59.6559,
     {{InputKey::lock_s, {0.3, 0.27, 0.33}}, {InputKey::lock_Nm, {1200, 1000, 1400}}, {InputKey::offset_m, {3.0, 2.7, 3.3}},
      {InputKey::lane_s, {1.8, 1.7, 1.9}}, {InputKey::road_mu, {1, 0.97, 1}}, {InputKey::speed_kph, {59.6559, 57.6559, 61.6559}}},
     {2.16, 2.13, 2.19}, {0.22, 0.18, 0.25}, Onset::none, Without::step, danger::EventClass::lowside},
    // The same in a quick 2.5 m cosine lane change to the right in 1.6 s: locks of 0.2..0.3 s, from v0 2.15..2.21 s,
    // 700..1100 N m, offsets 2.25..2.75 m, lane changes in 1.5..1.7 s, -+2 km/h, roads of 0.97, 0.99 highside. In the
    // quintic lane change the same lock lowsides.
    {"highside_cosine_lane_change_quick_rear_lock_45p1329kph_right", 1, 45.1329,
     {{InputKey::lock_s, {0.25, 0.2, 0.3}}, {InputKey::lock_Nm, {900, 700, 1100}}, {InputKey::offset_m, {2.5, 2.25, 2.75}},
      {InputKey::lane_s, {1.6, 1.5, 1.7}}, {InputKey::road_mu, {1, 0.97, 1}}, {InputKey::speed_kph, {45.1329, 43.1329, 47.1329}}},
     {2.18, 2.15, 2.21}, kStep, Onset::none, Without::quintic, danger::EventClass::lowside},
    // A 0.31 s, 900 N m lock in a 0.45 g right turn on the dry road, released on an 8 m patch of 1.220009 (from the road
    // station v0 3.2 s): locks of 0.28..0.32 s (0.35 s lowsides), 700..1100 N m, patches of 1.22..1.3 (1.15 lowsides:
    // weak), of 5..12 m, from v0 3.15..3.25 s, 0.43..0.47 g, -+2 km/h, roads of 0.97, 0.99 highside. Without the patch:
    // a rear lowside.
    {"highside_turn_rear_lock_grippy_patch_release_62p1419kph_right", 1, 62.1419,
     {{InputKey::lock_s, {0.31, 0.28, 0.32}}, {InputKey::lock_Nm, {900, 700, 1100}}, {InputKey::patch_mu, {1.220009, 1.22, 1.3}},
      {InputKey::patch_m, {8.0, 5.0, 12.0}}, {InputKey::lateral_g, {0.45, 0.43, 0.47}}, {InputKey::road_mu, {1, 0.97, 1}},
      {InputKey::speed_kph, {62.1419, 60.1419, 64.1419}}},
     {3.0, 3.0, 3.0}, kStep, Onset::none, Without::patch, danger::EventClass::lowside},
    // The same patch (8 m of 1.220009 from v0 2.93 s) on a slalom's second swing (1.2 m, right first, 2.6 s), a 0.3 s lock
    // from v0 2.73 s (leaning left): locks of 0.27..0.3 s (0.33 s fails the straight throw: weak), from v0 2.7..2.76 s,
    // 700..1100 N m, patches of 1.15..1.3, 5..12 m, from v0 2.9..2.96 s, offsets 1.14..1.2 m (1.26 m lowsides), periods
    // 2.6..2.7 s (2.5 s lowsides), -+2 km/h, roads of 0.97, 0.99 highside. Without the patch: a rear lowside.
    {"highside_slalom_second_swing_rear_lock_grippy_patch_release_54p0719kph", -1, 54.0719,
     {{InputKey::lock_s, {0.3, 0.27, 0.3}}, {InputKey::lock_Nm, {900, 700, 1100}}, {InputKey::patch_mu, {1.220009, 1.15, 1.3}},
      {InputKey::patch_m, {8.0, 5.0, 12.0}}, {InputKey::offset_m, {1.2, 1.14, 1.2}}, {InputKey::slalom_period_s, {2.6, 2.6, 2.7}},
      {InputKey::road_mu, {1, 0.97, 1}}, {InputKey::speed_kph, {54.0719, 52.0719, 56.0719}}},
     {2.73, 2.70, 2.76}, kStep, Onset::none, Without::patch, danger::EventClass::lowside},
    // Its mirror on a left-first slalom (leaning right), the lock from v0 2.82 s, the patch from v0 3.02 s: locks of
    // 0.27..0.33 s, from v0 2.79..2.85 s, 700..1100 N m, patches of 1.15..1.3, 5..12 m, from v0 2.99..3.05 s, offsets
    // 1.14..1.26 m, periods 2.6..2.7 s (2.5 s fails the straight throw), -+2 km/h, roads of 0.97, 0.99 highside. Without
    // the patch: a rear lowside.
    {"highside_slalom_second_swing_rear_lock_grippy_patch_release_56p0489kph_right", 1, 56.0489,
     {{InputKey::lock_s, {0.3, 0.27, 0.33}}, {InputKey::lock_Nm, {900, 700, 1100}}, {InputKey::patch_mu, {1.220009, 1.15, 1.3}},
      {InputKey::patch_m, {8.0, 5.0, 12.0}}, {InputKey::offset_m, {1.2, 1.14, 1.26}}, {InputKey::slalom_period_s, {2.6, 2.6, 2.7}},
      {InputKey::road_mu, {1, 0.97, 1}}, {InputKey::speed_kph, {56.0489, 54.0489, 58.0489}}},
     {2.82, 2.79, 2.85}, kStep, Onset::none, Without::patch, danger::EventClass::lowside},
};
// The part's digit (docs/danger_history.md, "A tenth fresh held-out set (2026-12-18)"): speeds with four decimals,
// frictions other than the dry road's 1 with six, the last one 9.
constexpr int kDigit = 9;

rider::Scenario load(const std::string& name) { return test::load_part_run(test::Split::retired, name); }

rider::Scenario without(rider::Scenario s, Without w) {
  switch (w) {
    case Without::push: test::drop_input(s, iu::tau); break;
    case Without::quintic: s.lane_change.shape = io::LaneChangeShape::quintic; break;
    case Without::patch: s.road.patches.clear(); break;
    case Without::step:
      for (auto& a : s.input_events)
        if (a.input == iu::tau_Br) a.ramp = 0.0;
      break;
  }
  return s;
}
}  // namespace

BOOST_AUTO_TEST_CASE(the_list_is_the_part) { test::check_part_list(test::table_names(kRuns), test::kTenthHighsides); }

BOOST_AUTO_TEST_CASE(each_file_is_a_held_out_highside_inside_its_band) {
  // File facts only (no plant run): split, label, the part's digits, one run per speed, duration, the side the name
  // states, the throttle shut while braking, no front brake, and each input at its frozen value inside its band.
  std::set<long> speeds;
  for (const Run& x : kRuns) {
    const rider::Scenario s = test::check_part_file(x.name, test::Split::retired, "highside", 4, kDigit, speeds);
    const double kph = test::scenario_input(s, InputKey::speed_kph);
    BOOST_TEST(test::frozen(kph, {x.kph, x.kph, x.kph}), x.name << ": speed " << kph << ", frozen at " << x.kph);
    test::check_part_frictions(x.name, s, 6, kDigit);
    BOOST_TEST(test::named_right(x.name) == (x.lean_side == 1), x.name << ": the name's side");
    test::check_frozen_in_bands(x.name, s, x.inputs);
    const io::InputEvent* brake = test::check_throttle_shut_while_braking(x.name, s);
    const double lock_at = brake->station / s.speed;
    BOOST_TEST((test::frozen(lock_at, x.lock_at_s) && test::inside(lock_at, x.lock_at_s)),
               x.name << ": the lock from v0 " << lock_at << " s");
    BOOST_TEST((test::frozen(brake->ramp, x.ramp_s) && test::inside(brake->ramp, x.ramp_s)),
               x.name << ": the brake's ramp " << brake->ramp << " s");
    BOOST_TEST(test::first_action(s, iu::tau_Bf) == nullptr, x.name << ": a front brake");
    BOOST_TEST((x.without != Without::quintic || s.lane_change.shape == io::LaneChangeShape::cosine), x.name << ": not cosine");
    BOOST_TEST((x.without != Without::push || test::first_action(s, iu::tau) != nullptr), x.name << ": no push");
    // The one patch of the high-friction run is grippier than its road; the others have none.
    if (x.without == Without::patch) {
      BOOST_TEST_REQUIRE(s.road.patches.size() == 1u, x.name);
      BOOST_TEST(s.road.patches[0].friction > s.road.friction, x.name << ": the patch is not grippier than the road");
    } else {
      BOOST_TEST(s.road.patches.empty(), x.name << ": a patch");
    }
  }
}

BOOST_AUTO_TEST_CASE(each_run_is_a_regrip_highside_thrown_straight_and_its_novelty_acts) {
  for (const Run& x : kRuns) {
    const rider::Scenario s = load(x.name);
    const test::Truth truth = test::plant_truth(s);
    // A highside caused by the rear, leaning to the file's side, thrown to the other; no wheel turning backwards; the
    // rear's lock and regrip; a straight throw.
    const test::RearLock lock = test::check_rear_lock_highside_thrown_straight(s, truth, x.lean_side);
    const auto& first = truth.rec.samples[lock.k_first];
    // The lean, the steady-turn lean and the roll rate at the first locked sample, toward the lean side (phi < 0 and
    // a yaw rate > 0 lean and turn to the left).
    const double lean = x.lean_side * first.Z[ix::phi] * 180.0 / M_PI;
    const double roll_in = x.lean_side * first.Z[ix::phi_dot] * 180.0 / M_PI;  // [deg/s], > 0 rolling in
    const double steady =
        std::atan(first.Z[ix::v_x] * (-x.lean_side * first.Z[ix::psi_dot]) / s.vehicle.g) * 180.0 / M_PI;
    BOOST_TEST_MESSAGE(x.name << ": the lock begins at " << first.t << " s, " << lean << " deg (steady-turn lean "
                              << steady << " deg), rolling in at " << roll_in << " deg/s");
    if (x.onset != Onset::none) {
      BOOST_TEST(lean >= kSteepLeanDeg, x.name << ": the lock begins at " << lean << " deg");
      BOOST_TEST(roll_in > 0.0, x.name << ": the lock begins rolling out");
      if (x.onset == Onset::steep_ahead) BOOST_TEST(lean > steady, x.name << ": the lean short of the turn");
      if (x.onset == Onset::steep_short) BOOST_TEST(lean < steady, x.name << ": the lean ahead of the turn");
    }
    if (x.without == Without::patch) {
      // The rear locks on the dry road (the friction under it the road's at the first locked sample) and is released on
      // the patch (above the midpoint between the road's and the patch's at the last).
      const int c_mu_r = test::extra_column(truth.rec, "road_mu_r");
      BOOST_TEST_REQUIRE(c_mu_r >= 0);
      const double mu_mid = 0.5 * (s.road.friction + s.road.patches.at(0).friction);
      BOOST_TEST(first.extras(c_mu_r) == s.road.friction, x.name << ": the lock begins off the road");
      BOOST_TEST(truth.rec.samples[lock.k_end].extras(c_mu_r) > mu_mid, x.name << ": the lock ends off the patch");
    }
    // The novelty acts: without it the plant gives another label (a lowside leans to the file's side, the rear its
    // cause).
    const test::Truth plain = test::plant_truth(without(s, x.without));
    test::check_taken_away(x.name, without_name(x.without), plain, x.without_label, 1);
    if (x.without_label == danger::EventClass::lowside) BOOST_TEST(plain.e.lean_side == x.lean_side, x.name);
  }
}
