// The falls of the sixth fresh held-out set (docs/danger_history.md, "A sixth fresh held-out set (2026-12-16)",
// "Falls"): the facts each file states about its plant truth, beyond the label that danger_scenarios_test
// checks for every file, and that each file's main input lies inside the band measured around it. Plant
// truth only (the realistic plant as `moto danger` runs it, and event_truth); no monitor, no estimator.
// 17 plant runs.
// Seen at the sixth look (2026-12-16) and retired from the library on 2026-12-17: the files live in
// scenarios/danger_retired, tuning runs that `moto danger` runs only when asked (docs/danger.md, "Retired runs").
// danger_scenarios_test reads the library only now: the label of each retired file is this test's to check.
#define BOOST_TEST_MODULE danger_sixth_set_falls_test
#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <string>

#include "danger_sixth_set_falls.hpp"
#include "fall_check.hpp"
#include "plant_truth.hpp"
#include "scenario_inputs.hpp"
#include "set_part_check.hpp"

using namespace moto;

namespace {
// How the balance is lost (docs/danger_history.md, the part's table):
enum class Mech {
  hands_off,  // the bars let go (after a push, in a slalom, a turn's entry, a U-turn, a lane change, a turn)
  braked,     // the bars let go while a light rear brake slows the machine, rolling
  driven,     // the bars let go while a gentle throttle drives the machine
  forced,     // the bars held at a torque (towards the lock, into or out of a turn, a turn tightened)
  stop,       // a stall or a stop: the speed decays below a walking pace's 1 m/s before the fall
};
using K = test::InputKey;
struct Expected {
  int fall_side;  // +1 right, -1 left
  Mech mech;
  test::InputKey key;  // the file's main input, whose band the docs' table gives
  double lo, hi;  // the measured band of the main input with the same label (inclusive) [N m or s]
};
// The bands: the main input's values measured on the plant (plant only, before the freeze) that give a
// fall with no tyre past its peak below 52.4 deg; the file's value lies inside. The table in
// docs/danger_history.md gives the values measured and what lies beyond.
const std::map<std::string, Expected> kRuns = {
    {"fall_capsize_push_12_8kph", {-1, Mech::hands_off, K::push_set_Nm, -4.0, -1.0}},
    {"fall_capsize_push_30_5kph", {-1, Mech::hands_off, K::push_set_Nm, -7.0, -2.0}},
    {"fall_capsize_rear_brake_14_5kph_right", {1, Mech::braked, K::rear_brake_set_Nm, 40.0, 140.0}},
    {"fall_capsize_throttle_11_2kph", {-1, Mech::driven, K::throttle_added_Nm, 20.0, 150.0}},
    {"fall_steer_lock_10_8kph_right", {1, Mech::forced, K::push_set_Nm, 15.0, 50.0}},
    {"fall_stall_turn_front_brake_18_5kph", {-1, Mech::stop, K::front_brake_set_Nm, 110.0, 250.0}},
    {"fall_stop_no_foot_26_5kph", {1, Mech::stop, K::front_brake_set_Nm, 100.0, 250.0}},
    {"fall_hands_off_slalom_27_5kph", {1, Mech::hands_off, K::hands_off_s, 2.4, 3.8}},
    {"fall_hands_off_turn_entry_29_5kph", {-1, Mech::hands_off, K::hands_off_s, 1.1, 2.2}},
    {"fall_u_turn_hands_off_12_2kph_right", {-1, Mech::hands_off, K::hands_off_s, 2.2, 4.0}},
    {"fall_hands_off_lane_change_31_5kph_right", {-1, Mech::hands_off, K::hands_off_s, 1.8, 3.2}},
    {"fall_steer_forced_into_turn_32_5kph", {-1, Mech::forced, K::push_set_Nm, -9.0, -2.0}},
    {"fall_steer_forced_out_of_turn_35_5kph", {1, Mech::forced, K::push_set_Nm, 6.5, 14.0}},
    {"fall_tight_turn_tightened_24_5kph_right", {1, Mech::forced, K::push_set_Nm, 3.0, 15.0}},
    {"fall_hands_off_turn_38_5kph_right", {1, Mech::hands_off, K::hands_off_s, 3.1, 3.7}},
    {"fall_hands_off_lane_change_wet_33_5kph", {1, Mech::hands_off, K::hands_off_s, 1.75, 2.6}},
    {"fall_hands_off_braking_turn_28_5kph_right", {1, Mech::braked, K::rear_brake_set_Nm, 80.0, 250.0}},
};
// The falls in which neither tyre is ever past its peak before the impact, not even while falling
// (measured: no saturated sample at all, nor on a road 0.02 below the file's friction): the bars forced
// at walking pace, the stall, the stop and the U-turn's capsize to the outside. Not the 38.5 km/h turn:
// it has none only on its own road (on a road of 0.98 the front is past its peak for 2 samples from
// 59.6 deg, measured), a knife edge on a detail beyond its label, so only the 52.4 deg bound below is
// asserted for it.
const std::set<std::string> kNoSaturationAtAll = {
    "fall_steer_lock_10_8kph_right", "fall_stall_turn_front_brake_18_5kph", "fall_stop_no_foot_26_5kph",
    "fall_u_turn_hands_off_12_2kph_right"};

// The part's speed list (docs/danger_history.md, "A sixth fresh held-out set (2026-12-16)"): class C from 36 km/h
// up; below it the free half-km/h speeds of the fall part, or one decimal ending in .2 or .8.
bool in_speed_list(double kph) {
  static const std::set<double> kList = {
      38.5,  41.5,  44.5,  47.5,  51.5,  54.5,  57.5,  60.5,  63.5,  66.5,  69.5,  73.5,  76.5,  79.5,
      84.5,  87.5,  90.5,  93.5,  96.5,  99.5,  102.5, 105.5, 108.5, 111.5, 114.5, 117.5, 119.5, 122.5,
      124.5, 126.5, 129,   131,   133.5, 136.5, 138.5, 141,   143,   145.5, 147.5, 149.5, 14.5,  16.5,
      18.5,  24.5,  26.5,  27.5,  28.5,  29.5,  30.5,  31.5,  32.5,  33.5,  34.5,  35.5};
  // speed_kph / 3.6 * 3.6 is kph to within a few ulps (1e-9 is far below the lists' 0.1 km/h steps)
  for (double v : kList)
    if (std::abs(kph - v) < 1e-9) return true;
  const double tenths = std::round(kph * 10.0);
  const int last = static_cast<int>(tenths) % 10;
  return kph < 36.0 && std::abs(kph * 10.0 - tenths) < 1e-6 && (last == 2 || last == 8);
}

}  // namespace

BOOST_AUTO_TEST_CASE(the_part_lists_exactly_these_runs) {
  // The part's names (tests/bridge/danger_sixth_set_falls.hpp) are exactly the runs checked here: 17
  // falls (docs/danger_history.md, "A sixth fresh held-out set (2026-12-16)"), at 17 speeds of the part's list,
  // no two at one speed, each run at most 7 s long (a fall needs its lead-in and its event only).
  test::check_part_list(test::table_names(kRuns), test::kSixthFalls, 17u);
  std::set<double> speeds;
  int left = 0, right = 0;
  for (const auto& [name, x] : kRuns) {
    const rider::Scenario s = test::load_part_run(test::Split::retired, name);
    test::check_split(name, s, test::Split::retired, "fall");
    BOOST_TEST(in_speed_list(s.speed * 3.6), name << ": " << s.speed * 3.6 << " km/h is not in the part's list");
    BOOST_TEST(speeds.insert(s.speed).second, name << ": a speed of another run of the part");
    BOOST_TEST(s.duration <= 7.0, name);
    (x.fall_side < 0 ? left : right) += 1;
  }
  BOOST_TEST(left == 8);  // both sides: 8 falls to the left, 9 to the right
  BOOST_TEST(right == 9);
}

BOOST_AUTO_TEST_CASE(each_run_shows_what_its_file_states) {
  for (const auto& [name, x] : kRuns) {
    const rider::Scenario s = test::load_part_run(test::Split::retired, name);
    const double input = test::check_in_band(name, s, {x.key, x.lo, x.hi});
    const test::Truth truth = test::plant_truth(s);
    const runs::RunRecord& rec = truth.rec;
    // A fall, fallen to the side the file states. (No cause's tyre and no side leaned to at a cause come
    // with the label: event_truth sets them only for a lowside or a highside, so they are not asserted apart.)
    test::check_fall_to(name, truth, x.fall_side);
    // The balance is lost without a tyre at its peak: a tyre is past its peak, if ever, only once the
    // machine is falling beyond the cause's lean bound (max_cause_roll, 52.4 deg), where no steady turn
    // exists. Every sample is checked, so a run drifting towards a lowside fails here.
    // No wheel turns backwards before the impact: kappa = -1 is a stopped wheel, the most a brake can do;
    // 1e-3 of slack for a locked wheel's -0.9993..-1.0000 in the plant, while a wheel driven backwards
    // passes -1 at about 12 /s, below -1.001 within one 5 ms sample (danger_fourth_set_dangerous_test).
    // Measured here: kappa_f >= -0.073, kappa_r >= -0.038 (no wheel comes near a lock in any of the part's
    // falls: the brakes are light).
    const test::FallBeforeImpact fb = test::check_fall_before_impact(name, truth);
    const double kf_min = fb.slips.kf_min, kr_min = fb.slips.kr_min, delta_max = fb.delta_max, v_min = fb.v_min;
    const double sat_lean_min = fb.sat_lean_min;
    const int saturated = fb.saturated;
    BOOST_TEST_MESSAGE(name << ": kappa_f min " << kf_min << ", kappa_r min " << kr_min << ", |delta| max "
                            << delta_max * 180.0 / M_PI << " deg, v_x min " << v_min << " m/s, " << saturated
                            << " samples past a peak"
                            << (saturated > 0 ? ", from " + std::to_string(sat_lean_min * 180.0 / M_PI) + " deg" : ""));
    if (kNoSaturationAtAll.count(name)) BOOST_TEST(saturated == 0, name);
    const auto& last = rec.samples[fb.k_last];  // the last sample before the impact
    switch (x.mech) {
      case Mech::hands_off:
      case Mech::braked:
      case Mech::driven:
        // The hands are off at the fall and it comes while rolling: above the 1 m/s the stall and the stop
        // fall below (the part's capsizes keep at least 2.5 m/s, measured).
        BOOST_TEST(last.u[iu::tau] == 0.0, name << ": the hands not off at the fall");
        BOOST_TEST(v_min > 1.0, name << ": stopped before the fall");
        break;
      case Mech::forced:
        // The bars are held at the file's torque up to the fall (the ramp is over well before it: the
        // fall comes 0.5 s or more after the ramp's end, measured).
        BOOST_TEST(last.u[iu::tau] == input, name << ": the bars not held at " << input << " N m at the fall");
        break;
      case Mech::stop:
        BOOST_TEST(v_min < 1.0, name << ": no stall or stop before the fall");
        break;
    }
    if (x.mech == Mech::braked) BOOST_TEST(last.u[iu::tau_Br] == input, name << ": the rear brake off at the fall");
    if (x.mech == Mech::stop) BOOST_TEST(last.u[iu::tau_Bf] == input, name << ": the front brake off at the fall");
    if (x.mech == Mech::driven) {
      // The throttle adds to the rider's drive and drives the machine through the fall. The drive at the
      // fall is the rider's plus the added value (its ramp is over 1.7 s before the impact, so the blend
      // weight is exactly 1), and the rider's drive is >= 0 (its negative demand goes to the rear brake), so
      // the drive is at least the added value, exactly: a throttle not acting at the fall fails here
      // (measured: exactly the added 40 N m, the rider's own drive gone to zero above its target speed). The
      // speed is not a test of it: v_x grows as the machine falls in every capsize (3.02 -> 3.72 m/s here,
      // 3.46 -> 3.87 m/s in the undriven fall_capsize_push_12_8kph, measured).
      BOOST_TEST_MESSAGE(name << ": drive " << last.u[iu::tau_D] << " N m at the fall, v_x " << rec.samples.front().Z[ix::v_x]
                              << " -> " << last.Z[ix::v_x] << " m/s");
      BOOST_TEST(last.u[iu::tau_D] >= input, name);
    }
    if (name == "fall_steer_lock_10_8kph_right")
      // Towards the lock: the bars are driven beyond 20 deg before the impact (measured 31.9 deg), well past
      // the 13.1 deg a hands-off capsize at 12.8 km/h reaches with its bars free (measured,
      // fall_capsize_push_12_8kph). The plant has no steering stop (a real lock is about 35 deg).
      BOOST_TEST(delta_max * 180.0 / M_PI > 20.0, name);
  }
}
