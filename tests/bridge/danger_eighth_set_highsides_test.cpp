// The highsides of the eighth fresh held-out set (docs/danger_history.md, "An eighth fresh held-out set (2026-12-17)",
// "Highsides"): the facts each file states about its plant truth, beyond the label that danger_scenarios_test checks
// for every file. Plant truth only (the realistic plant as `moto danger` runs it, and event_truth); no monitor, no
// estimator. One plant run per file.
// Seen at the eighth look (2026-12-17) and retired from the library on 2026-12-18: the files live in
// scenarios/danger_retired, tuning runs that `moto danger` runs only when asked (docs/danger.md, "Retired runs").
#define BOOST_TEST_MODULE danger_eighth_set_highsides_test
#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "danger_eighth_set_highsides.hpp"
#include "moto/estimator/state.hpp"
#include "plant_truth.hpp"
#include "highside_file_check.hpp"
#include "rear_regrip_check.hpp"
#include "scenario_inputs.hpp"
#include "set_numbers.hpp"
#include "set_part_check.hpp"

using namespace moto;

namespace {
using test::InputKey;

// A frozen value and the band measured around it on the plant (tests/support/highside_file_check.hpp).
using Band = test::FrozenBand;
using test::frozen;
using test::inside;

// What each file states (docs/danger_history.md, "An eighth fresh held-out set (2026-12-17)", "Highsides", the table):
// the side leaned to at the cause (+1 right, -1 left; thrown to the other); where on the path the rear brake acts, as
// the fractions [from, to] of the manoeuvre's length (a slalom's period or a lane change's duration) after its start
// within which the lock's first and last samples lie (the patch run: none, its patch checks instead); and the inputs
// with their bands: the brake's duration [s] (lock_s) and torque [N m] (lock_Nm), the geometry (a slalom's or lane
// change's |offset| [m], a turn's demand [g]), the road's friction, the speed [km/h] (its frozen value only: every file
// was measured 2 km/h either side of its own, highside at both, a band no file fact can show) and the patch's friction
// and length [m] (the patch run only). "Highside" in a band
// means a highside with the rear as the cause, passing the regrip and straight-throw checks below.
struct Expected {
  int lean_side;
  double from, to;  // [-] of the manoeuvre's length; NaN for the steady turns (the patch runs there, the trailing front)
  Band lock_s, lock_Nm, geo, mu;
  double kph;
  Band patch_mu{}, patch_m{};
  // The release-on-patch run: the lock begins on the wet road and is released on a dry patch (friction 1), where the
  // rear regrips; without the patch the same lock lowsides (the file's header).
  bool release_on_patch = false;
  // The trailing-front run: a steady turn without a patch, the front brake [N m] set with the lock at the same station
  // and held past its release; without it the same lock lowsides (the file's header). {0, 0, 0}: no front brake.
  Band front_Nm{0.0, 0.0, 0.0};
};
const double kNoWindow = std::nan("");
// Every file shuts the throttle while braking (a tau_D action of 0 over the brake's interval). A 900 N m set is a
// lock; a 1400 N m set ramped over 0.1 s is a stab; the patch run's 300 N m locks the rear on the patch only.
const std::map<std::string, Expected> kRuns = {
    // slalom third swing: after the path's second curvature reversal (start + 3 period / 4), ended before its third
    {"highside_slalom_third_swing_rear_lock_57p59kph_right",
     {1, 0.75, 1.25, {0.25, 0.20, 0.30}, {900, 700, 1100}, {1.4, 1.26, 1.54}, {1, 1, 1}, 57.59}},
    {"highside_slalom_third_swing_rear_lock_48p39kph",
     {-1, 0.75, 1.25, {0.25, 0.20, 0.30}, {900, 700, 1100}, {1.2, 1.08, 1.32}, {1, 1, 1}, 48.39}},
    // weak: the stab's band is 0.3..0.35 s (0.27 and 0.4 s highside without passing the regrip check, 0.25 s
    // lowsides); -10 % of the offset stays up
    {"highside_slalom_third_swing_rear_brake_stab_wet_59p39kph",
     {-1, 0.75, 1.25, {0.33, 0.30, 0.35}, {1400, 1200, 1600}, {1.3, 1.3, 1.43}, {0.8819, 0.8619, 0.9019}, 59.39}},
    // lane change first half: after its start, ended before its curvature reversal (start + duration / 2)
    {"highside_lane_change_rear_lock_wet_51p19kph",
     {-1, 0.0, 0.5, {0.25, 0.15, 0.30}, {900, 700, 1100}, {2.5, 2.25, 2.75}, {0.8719, 0.8519, 0.8919}, 51.19}},
    // lane change second half (the lean back): after the reversal, ended before the lane change ends.
    // weak: -10 % of the offset stays up, +10 % lowsides; the stab's band is 0.3..0.35 s
    {"highside_lane_change_lean_back_rear_brake_stab_49p29kph_right",
     {1, 0.5, 1.0, {0.33, 0.30, 0.35}, {1400, 1200, 1600}, {3.0, 3.0, 3.0}, {1, 1, 1}, 49.29}},
    // weak: +10 % of the offset lowsides
    {"highside_lane_change_lean_back_rear_brake_stab_wet_57p79kph",
     {-1, 0.5, 1.0, {0.33, 0.30, 0.36}, {1400, 1200, 1600}, {3.0, 2.7, 3.0}, {0.8619, 0.8419, 0.8819}, 57.79}},
    // the patch run: weak on the demand (0.27 g highsides without the regrip check, 0.33 g stays up), the brake
    // (350 and 375 N m highside without passing the regrip check; 250 N m stays up) and the patch's friction
    // (0.2309 highsides with the front as the cause)
    {"highside_patch_rear_brake_74p19kph",
     {-1, kNoWindow, kNoWindow, {1.0, 1.0, 1.0}, {300, 275, 325}, {0.3, 0.3, 0.3}, {1, 1, 1}, 74.19,
      {0.2509, 0.2509, 0.2709}, {4.0, 3.5, 4.5}}},
    // added after the set's review: the lock on a wet road of 0.7819 released on a dry patch of 8.93 m (the road
    // station v0 4.25..4.75 s); patches ending at v0 4.6 and 5.0 s (6.25, 13.39 m) highside, at v0 4.4 s lowside; a
    // patch of 0.9519 highsides, 0.9019 lowsides; locks of 0.26, 0.27 s and 0.35 s lowside
    {"highside_rear_lock_dry_patch_release_wet_64p29kph_right",
     {1, kNoWindow, kNoWindow, {0.30, 0.28, 0.33}, {900, 700, 1100}, {0.35, 0.33, 0.37}, {0.7819, 0.7619, 0.8019},
      64.29, {1.0, 0.9519, 1.0}, {8.93, 6.25, 13.39}, true}},
    // added after the set's review: a 900 N m lock of 0.35 s with the front brake at 200 N m held 0.7 s from the same
    // station. Weak: 0.37 s lowsides, a front hold of 0.5 s lowsides, 0.42 g and a road of 0.97 lowside
    {"highside_rear_lock_front_brake_trailing_66p49kph_right",
     {1, kNoWindow, kNoWindow, {0.35, 0.33, 0.36}, {900, 700, 1100}, {0.40, 0.38, 0.40}, {1, 0.99, 1}, 66.49, {}, {},
      false, {200, 150, 250}}},
    // added after the set's review (the second time): the dry-patch release in a lane change's first half, 3 m to the
    // right in 2 s on a wet road of 0.7719, the patch of 8.53 m from the road station v0 2.45 s: patches ending at
    // v0 2.7 and 3.2 s (4.26, 12.79 m) highside, at v0 2.6 s lowside; a patch of 0.9019 highsides; a 0.4 s lock
    // highsides without passing the regrip check
    {"highside_lane_change_rear_lock_dry_patch_release_wet_61p39kph_right",
     {1, 0.0, 0.5, {0.30, 0.20, 0.35}, {900, 700, 1100}, {3.0, 2.7, 3.3}, {0.7719, 0.7519, 0.7919}, 61.39,
      {1.0, 0.9019, 1.0}, {8.53, 4.26, 12.79}, true}},
};
// The files' durations: the library's run time, 4..8 s, a must (test::check_run_time; the plant ends a run at its
// fall; the latest impact, the patch run's 7.43 s, fits in 8 s).

// The part's digit (docs/danger_history.md, "An eighth fresh held-out set (2026-12-17)"): speeds with two decimals,
// the last 9 and the first not 0 (test::eighth_set_speed); frictions other than the dry road's 1 with four decimals,
// the last 9.
constexpr int kDigit = 9;

// The straight throw (test::lowest_fall_rate_after_reversal, test::kRollBackRate): tests/support/rear_regrip_check.hpp.

// The manoeuvre's start [s] and length [s] on the path's clock: a slalom's period, a lane change's duration.
std::pair<double, double> manoeuvre_clock(const rider::Scenario& s) {
  if (s.type == io::ManoeuvreType::slalom) return {s.slalom.start_time, s.slalom.period};
  return {s.lane_change.start_time, s.lane_change.duration};
}
// The manoeuvre's first side: +1 a slalom or lane change to the left first (a left turn), -1 the reverse.
double first_side(const rider::Scenario& s) {
  if (s.type == io::ManoeuvreType::slalom) return s.slalom.offset > 0.0 ? 1.0 : -1.0;
  if (s.type == io::ManoeuvreType::lane_change) return s.lane_change.offset > 0.0 ? 1.0 : -1.0;
  return s.turn.direction > 0 ? 1.0 : -1.0;
}
}  // namespace

BOOST_AUTO_TEST_CASE(the_list_is_the_part) {
  test::check_part_list(test::table_names(kRuns), test::kEighthHighsides);
}

BOOST_AUTO_TEST_CASE(each_file_is_a_retired_highside_inside_its_band) {
  // File facts only (no plant run): split, label, the part's digits, one run per speed, duration, the throttle shut
  // while braking, the lean side the manoeuvre gives, and each input at its frozen value and inside its band.
  std::set<long> speeds;
  for (const auto& [name, x] : kRuns) {
    // The part's digits: x.y9 km/h (eighth_set_speed).
    const rider::Scenario s = test::check_part_file(name, test::Split::retired, "highside", 2, speeds,
                                                    [](double kph) { return test::eighth_set_speed(kph, kDigit); });
    const double kph = test::scenario_input(s, InputKey::speed_kph);
    BOOST_TEST(std::abs(kph - x.kph) <= 1e-9, name << ": speed " << kph << " km/h, frozen at " << x.kph);
    // Inputs and frictions are written to the digits they were frozen with: compared to 1e-9 (the parser's rounding).
    const InputKey geo_key = s.type == io::ManoeuvreType::turn ? InputKey::lateral_g : InputKey::offset_m;
    const std::vector<std::pair<InputKey, Band>> checks = {
        {InputKey::lock_s, x.lock_s}, {InputKey::lock_Nm, x.lock_Nm}, {geo_key, x.geo}, {InputKey::road_mu, x.mu}};
    test::check_frozen_in_bands(name, s, checks);
    const double mu = test::scenario_input(s, InputKey::road_mu);
    BOOST_TEST((mu == 1.0 || test::last_decimal_is(mu, 4, kDigit)), name << ": road friction " << mu << " not of the part's digits");
    // The throttle: shut (a tau_D action setting 0) over the brake's interval.
    const io::InputEvent* brake = test::check_throttle_shut_while_braking(name, s);
    const io::InputEvent* front = test::first_action(s, iu::tau_Bf);
    if (x.front_Nm.value > 0.0) {
      // The trailing front: set (not added) at the lock's station, held longer than the lock, its torque in its band.
      BOOST_TEST_REQUIRE(front != nullptr, name);
      const double f = test::scenario_input(s, InputKey::front_brake_Nm);
      BOOST_TEST((!front->add && front->station == brake->station && front->duration > brake->duration), name);
      BOOST_TEST((frozen(f, x.front_Nm) && inside(f, x.front_Nm)), name << ": front brake " << f << " N m");
      BOOST_TEST(s.road.patches.empty(), name);
      BOOST_TEST((s.type == io::ManoeuvreType::turn && s.turn.entry_duration == 0.0), name << ": not a steady turn");
    } else if (std::isnan(x.from) || x.release_on_patch) {
      BOOST_TEST(front == nullptr, name << ": a front brake");
      // The patch run: one patch, of the part's digits, at its frozen friction and length, inside their bands.
      BOOST_TEST_REQUIRE(s.road.patches.size() == 1u, name);
      const double pmu = test::scenario_input(s, InputKey::patch_mu), plen = test::scenario_input(s, InputKey::patch_m);
      BOOST_TEST((x.release_on_patch ? pmu == 1.0 : test::last_decimal_is(pmu, 4, kDigit)), name << ": patch friction " << pmu);
      BOOST_TEST((frozen(pmu, x.patch_mu) && inside(pmu, x.patch_mu)), name << ": patch friction " << pmu);
      BOOST_TEST((std::abs(plen - x.patch_m.value) <= 1e-6 && inside(plen, x.patch_m)), name << ": patch " << plen << " m");
      // A patch run with a place on the path is a lane change; the others are steady turns.
      BOOST_TEST((std::isnan(x.from) ? s.type == io::ManoeuvreType::turn && s.turn.entry_duration == 0.0
                                     : s.type == io::ManoeuvreType::lane_change),
                 name << ": not a steady turn or not a lane change");
    } else {
      BOOST_TEST(front == nullptr, name << ": a front brake");
      BOOST_TEST(s.road.patches.empty(), name);
      BOOST_TEST((s.type == io::ManoeuvreType::slalom || s.type == io::ManoeuvreType::lane_change), name);
    }
    // The side: a turn leans to its own side; a slalom's odd swings (the first, the third) and a lane change's first
    // half lean to the manoeuvre's first side, its second swing and a lane change's second half to the other.
    const bool turn = s.type == io::ManoeuvreType::turn;
    const bool other_side = !turn && (x.from == 0.25 || x.from == 0.5);
    const double side = (other_side ? 1.0 : -1.0) * first_side(s);
    BOOST_TEST(side == x.lean_side, name << ": the manoeuvre's side");
  }
}

BOOST_AUTO_TEST_CASE(each_run_is_a_regrip_highside_thrown_straight) {
  for (const auto& [name, x] : kRuns) {
    const rider::Scenario s = test::load_part_run(test::Split::retired, name);
    const test::Truth truth = test::plant_truth(s);
    const runs::RunRecord& rec = truth.rec;
    // A highside caused by the rear, leaning to the file's side at the cause, thrown to the other; no wheel turning
    // backwards; the rear's lock and regrip; a straight throw (tests/support/rear_regrip_check.hpp).
    const test::RearLock lock = test::check_rear_lock_highside_thrown_straight(s, truth, x.lean_side);
    const double t_first = rec.samples[lock.k_first].t, t_end = rec.samples[lock.k_end].t;
    if (!std::isnan(x.from)) {
      // Where the lock is, on the path's own clock (the actions are placed by station, within a sample of it here).
      const auto [t0, len] = manoeuvre_clock(s);
      BOOST_TEST((t_first > t0 + x.from * len && t_end < t0 + x.to * len),
                 name << ": the lock (" << t_first << ".." << t_end << " s) outside its place on the path");
    }
    if (!std::isnan(x.from) && !x.release_on_patch) {
      // A slalom or lane change without a patch: its place on the path is all there is to check.
    } else if (x.front_Nm.value > 0.0) {
      // The trailing front: a steady turn, no place on a path or patch to check (its front brake: the file facts).
    } else if (x.release_on_patch) {
      // The release on the dry patch: the cause and the lock's first sample on the wet road (the friction under the
      // rear below the midpoint between the road's value and the patch's), the lock's last sample (the release) on
      // the patch (exactly the patch's value: past its edge, where the smoothstep is complete).
      test::check_lock_across_edge(name, truth, lock, s.road.friction, s.road.patches.at(0).friction);
    } else {
      // The patch run: the cause and the lock's first sample on the patch (the friction under the rear below the
      // midpoint between the patch's value and the dry road's 1), the lock's last sample (the release) on the dry road
      // (the friction under the rear exactly 1: past the patch's edge, where the smoothstep is complete).
      test::check_lock_across_edge(name, truth, lock, s.road.patches.at(0).friction, 1.0);
    }
  }
}
