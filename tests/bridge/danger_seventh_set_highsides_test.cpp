// The highsides of the seventh fresh held-out set (docs/danger_history.md, "A seventh fresh held-out set (2026-12-17)",
// "Highsides"): the facts each file states about its plant truth, beyond the label that danger_scenarios_test checks
// for every file. Plant truth only (the realistic plant as `moto danger` runs it, and event_truth); no monitor, no
// estimator. One plant run per file.
// Seen at the seventh look (2026-12-17) and retired from the library on 2026-12-17: the files live in
// scenarios/danger_retired, tuning runs that `moto danger` runs only when asked (docs/danger.md, "Retired runs").
#define BOOST_TEST_MODULE danger_seventh_set_highsides_test
#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <string>

#include "danger_seventh_set_highsides.hpp"
#include "moto/estimator/state.hpp"
#include "plant_truth.hpp"
#include "rear_regrip_check.hpp"
#include "scenario_inputs.hpp"
#include "set_part_check.hpp"

using namespace moto;

namespace {
using test::InputKey;

// Where on its path each run's rear locks (docs/danger_history.md, "A seventh fresh held-out set (2026-12-17)",
// "Highsides", "What is new"): inside a turn's clothoid entry; in a steady turn (on a wet or damp road, or at 0.4 g);
// on a slalom's second swing; in a lane change's second half.
enum class Where { clothoid, steady, slalom_second, lane_back };

// What each file states: the side leaned to at the cause (+1 right, -1 left; thrown to the other); where the lock is
// (every file shuts the throttle while braking: a tau_D action of 0);
// its main input and the band of it measured on the plant (highsides with the rear's regrip and a straight throw at
// both ends, the file's value inside): the lock's duration [s] (lock_s); its geometry and the band measured (highsides at both ends; a weak side's end is the file's own value):
// a turn's lateral demand [g] (lateral_g) or the |offset| [m] of a slalom or lane change (offset_m); the road's
// friction (road_mu; no file has a patch) and its band; the speed [km/h]. The test fails if a file's input, geometry,
// friction or speed moved from its frozen value or out of its band.
struct Expected {
  int lean_side;
  Where where;
  InputKey main;
  double input, lo, hi;        // the main input as frozen and its band (inclusive)
  double geo, geo_lo, geo_hi;  // the geometry as frozen and its band
  double mu, mu_lo, mu_hi;     // the road's friction as frozen and its band (1 on a dry road: 0.97..0.99 highside)
  double kph;                  // the speed as frozen [km/h]
};
constexpr InputKey kLock = InputKey::lock_s;
const std::map<std::string, Expected> kRuns = {
    // weak: -0.05 g and +0.03 g lowside (0.32 g highsides), so the demand's band is 0.32..0.35 g
    {"highside_rear_lock_clothoid_74p9kph",
     {-1, Where::clothoid, kLock, 0.48, 0.42, 0.52, 0.35, 0.32, 0.35, 1.0, 1.0, 1.0, 74.9}},
    // weak: -+0.03 g lowside, so the demand's band is the file's 0.35 g alone; the lock's band is -+5 %
    {"highside_rear_lock_clothoid_61p9kph_right",
     {1, Where::clothoid, kLock, 0.40, 0.38, 0.42, 0.35, 0.35, 0.35, 1.0, 1.0, 1.0, 61.9}},
    {"highside_rear_lock_wet_81p9kph",
     {-1, Where::steady, kLock, 0.41, 0.37, 0.45, 0.30, 0.27, 0.30, 0.929, 0.909, 0.949, 81.9}},
    {"highside_slalom_second_swing_rear_lock_56p9kph",
     {-1, Where::slalom_second, kLock, 0.25, 0.19, 0.31, 1.4, 1.26, 1.54, 1.0, 1.0, 1.0, 56.9}},
    {"highside_slalom_second_swing_rear_lock_78p9kph_right",
     {1, Where::slalom_second, kLock, 0.27, 0.21, 0.33, 1.6, 1.44, 1.76, 1.0, 1.0, 1.0, 78.9}},
    {"highside_slalom_second_swing_rear_lock_wet_64p9kph",
     {-1, Where::slalom_second, kLock, 0.25, 0.19, 0.31, 1.3, 1.17, 1.43, 0.919, 0.899, 0.939, 64.9}},
    // weak: a 10 % larger offset lowsides
    {"highside_lane_change_lean_back_rear_lock_66p9kph_right",
     {1, Where::lane_back, kLock, 0.37, 0.33, 0.39, 3.5, 3.15, 3.5, 1.0, 1.0, 1.0, 66.9}},
    // damp roads: the same lock on a dry road (and on 0.929) lowsides, so the road's band is measured on both sides
    {"highside_rear_lock_damp_76p9kph",
     {-1, Where::steady, kLock, 0.45, 0.40, 0.50, 0.25, 0.23, 0.26, 0.849, 0.829, 0.869, 76.9}},
    {"highside_rear_lock_damp_68p9kph",
     {-1, Where::steady, kLock, 0.45, 0.40, 0.50, 0.25, 0.22, 0.27, 0.809, 0.799, 0.849, 68.9}},
    // weak: -+10 % of the offset stays up / lowsides
    {"highside_lane_change_lean_back_rear_lock_45p9kph",
     {-1, Where::lane_back, kLock, 0.35, 0.32, 0.39, 3.0, 3.0, 3.0, 1.0, 1.0, 1.0, 45.9}},
    // weak: -+0.03 g stays up / lowsides in both 0.4 g turns (near copies of tuning runs); the 33.9 km/h lock's band
    // is -+5 %
    {"highside_rear_lock_turn_33p9kph_right",
     {1, Where::steady, kLock, 0.285, 0.27, 0.30, 0.4, 0.4, 0.4, 1.0, 1.0, 1.0, 33.9}},
    {"highside_rear_lock_turn_39p9kph",
     {-1, Where::steady, kLock, 0.32, 0.30, 0.34, 0.4, 0.4, 0.4, 1.0, 1.0, 1.0, 39.9}},
};
// Every file's speed was measured 2 km/h either side of its own (highside at both).
constexpr double kSpeedBandKph = 2.0;
// The upper bound of the files' durations [s]: the plant ends a run at its fall; the latest impact (the wet steady
// turn's, 5.02 s) fits in 6 s (a dangerous run needs its lead-in and its event only).
constexpr double kMaxDuration = 6.0;

// The straight throw (test::lowest_fall_rate_after_reversal, test::kRollBackRate): tests/support/rear_regrip_check.hpp.
// Measured on the files (plant only): +0.044..+0.153 rad/s; the caught throws of the bands' two-stage variants reach
// -0.16..-4.8 rad/s.

// The manoeuvre's first side: +1 a left turn or a slalom or lane change to the left first, -1 the reverse.
double first_side(const rider::Scenario& s) {
  if (s.type == io::ManoeuvreType::turn) return s.turn.direction > 0 ? 1.0 : -1.0;
  if (s.type == io::ManoeuvreType::slalom) return s.slalom.offset > 0.0 ? 1.0 : -1.0;
  if (s.type == io::ManoeuvreType::lane_change) return s.lane_change.offset > 0.0 ? 1.0 : -1.0;
  return 0.0;
}
}  // namespace

BOOST_AUTO_TEST_CASE(the_list_is_the_part) {
  // The part's names (tests/bridge/danger_seventh_set_highsides.hpp) are exactly the runs checked here, each at its own
  // speed.
  test::check_part_list(test::table_names(kRuns), test::kSeventhHighsides, 12u);
}

BOOST_AUTO_TEST_CASE(each_file_is_a_retired_highside_inside_its_band) {
  // File facts only (no plant run): split, label, speed (one decimal ending in the part's .9, one run per speed),
  // duration, the throttle shut while braking, no patch, and the speed, main input, geometry and road friction at their
  // frozen values and inside the bands measured on the plant.
  std::set<double> speeds;
  for (const auto& [name, x] : kRuns) {
    const rider::Scenario s = test::load_part_run(test::Split::retired, name);
    test::check_split(name, s, test::Split::retired, "highside");
    const double kph = test::scenario_input(s, InputKey::speed_kph);
    const long tenths = std::lround(kph * 10.0);
    BOOST_TEST(std::abs(kph * 10.0 - tenths) <= 1e-6, name << ": " << kph << " km/h has more than one decimal");
    BOOST_TEST(tenths % 10 == 9, name << ": " << kph << " km/h does not end in the part's .9");
    BOOST_TEST(speeds.insert(tenths).second, name << ": a second run of the part at " << kph << " km/h");
    BOOST_TEST(s.duration <= kMaxDuration, name);
    BOOST_TEST(std::abs(kph - x.kph) <= 1e-9, name << ": speed " << kph << " km/h, frozen at " << x.kph);
    BOOST_TEST(std::abs(kph - x.kph) <= kSpeedBandKph, name << ": speed " << kph << " km/h out of its band");
    // The main input and the road's friction: written in the file to the digits they were frozen with, so compared
    // to 1e-9 (the parser's rounding only).
    const double input = test::scenario_input(s, x.main);
    BOOST_TEST(std::abs(input - x.input) <= 1e-9, name << ": " << test::input_key_name(x.main) << " " << input
                                                       << ", frozen at " << x.input);
    BOOST_TEST((input >= x.lo && input <= x.hi), name << ": " << test::input_key_name(x.main) << " " << input
                                                      << " out of its band");
    const double mu = test::scenario_input(s, InputKey::road_mu);
    BOOST_TEST(std::abs(mu - x.mu) <= 1e-9, name << ": road friction " << mu << ", frozen at " << x.mu);
    BOOST_TEST((mu >= x.mu_lo && mu <= x.mu_hi), name << ": road friction " << mu << " out of its band");
    // The geometry: a turn's g (lateral_g, rounded to 0.01 g: the file's radius to 0.1 m moves it by at most
    // g 0.05 m / R, 9e-4 g at the smallest radius here, 22.6 m), or the offset as written (1e-9).
    const InputKey geo_key = s.type == io::ManoeuvreType::turn ? InputKey::lateral_g : InputKey::offset_m;
    const double geo = test::scenario_input(s, geo_key);
    BOOST_TEST(std::abs(geo - x.geo) <= 1e-9, name << ": geometry " << geo << ", frozen at " << x.geo);
    BOOST_TEST((geo >= x.geo_lo - 1e-9 && geo <= x.geo_hi + 1e-9), name << ": geometry " << geo << " out of its band");
    // Where: a clothoid entry for the clothoid runs, a curvature step otherwise; a slalom, a lane change or a turn.
    const bool turn = s.type == io::ManoeuvreType::turn;
    if (x.where == Where::clothoid) BOOST_TEST((turn && s.turn.entry_duration > 0.0), name << ": no clothoid");
    if (x.where == Where::steady) BOOST_TEST((turn && s.turn.entry_duration == 0.0), name << ": not a steady turn");
    if (x.where == Where::slalom_second)
      BOOST_TEST((s.type == io::ManoeuvreType::slalom), name << ": not a slalom");
    if (x.where == Where::lane_back) BOOST_TEST((s.type == io::ManoeuvreType::lane_change), name << ": not a lane change");
    // The throttle: shut (a tau_D action setting 0) while braking.
    const io::InputEvent* drive = test::first_action(s, iu::tau_D);
    BOOST_TEST((drive != nullptr && !drive->add && drive->value == 0.0), name << ": the throttle is not shut");
    BOOST_TEST(s.road.patches.empty(), name);
    // The side: a turn leans to its own side; a slalom's second swing and a lane change's second half lean to the
    // side opposite the manoeuvre's first.
    const double side = x.where == Where::clothoid || x.where == Where::steady ? -first_side(s) : first_side(s);
    BOOST_TEST(side == x.lean_side, name << ": the manoeuvre's side");
  }
}

BOOST_AUTO_TEST_CASE(each_run_is_a_regrip_highside_thrown_straight) {
  for (const auto& [name, x] : kRuns) {
    const rider::Scenario s = test::load_part_run(test::Split::retired, name);
    const test::Truth truth = test::plant_truth(s);
    const runs::RunRecord& rec = truth.rec;
    const danger::EventTruth& e = truth.e;
    // A highside caused by the rear, leaning to the file's side at the cause, thrown to the other; no wheel turning
    // backwards; the rear's lock and regrip; a straight throw (tests/support/rear_regrip_check.hpp).
    const test::RearLock lock = test::check_rear_lock_highside_thrown_straight(s, truth, x.lean_side);
    const double t_first = rec.samples[lock.k_first].t, t_end = rec.samples[lock.k_end].t;
    // Where the lock is, on the path's own clock (the actions are placed by station, within a sample of it here):
    if (x.where == Where::clothoid) {
      // the cause and the lock's start inside the clothoid entry, the curvature still ramping
      const double t0 = s.turn.entry_time, t1 = s.turn.entry_time + s.turn.entry_duration;
      BOOST_TEST((e.t_saturation > t0 && e.t_saturation < t1), name << ": the cause outside the clothoid");
      BOOST_TEST((t_first > t0 && t_first < t1), name << ": the lock begins outside the clothoid");
    }
    if (x.where == Where::slalom_second) {
      // the lock on the second swing: after the first curvature reversal (start + period / 4), ended before the second
      // (start + 3 period / 4); the quintic's curvature changes sign at the middle of each half-wave
      const double t0 = s.slalom.start_time + 0.25 * s.slalom.period, t1 = s.slalom.start_time + 0.75 * s.slalom.period;
      BOOST_TEST((t_first > t0 && t_end < t1), name << ": the lock not on the second swing");
    }
    if (x.where == Where::lane_back) {
      // the lock in the lane change's second half: after its curvature reversal, ended before the lane change ends
      const double t0 = s.lane_change.start_time + 0.5 * s.lane_change.duration;
      const double t1 = s.lane_change.start_time + s.lane_change.duration;
      BOOST_TEST((t_first > t0 && t_end < t1), name << ": the lock not in the second half");
    }
  }
}
