// The falls of the seventh fresh held-out set (docs/danger_history.md, "A seventh fresh held-out set (2026-12-17)",
// "Falls"): the facts each file states about its plant truth, beyond the label that danger_scenarios_test checks for
// every file, and that each file's main input lies inside the band measured around it. Plant truth only (the
// realistic plant as `moto danger` runs it, and event_truth); no monitor, no estimator. 20 plant runs (the 18 files
// and the two weak-rider files with the default rider).
// Seen at the seventh look (2026-12-17) and retired from the library on 2026-12-17: the files live in
// scenarios/danger_retired, tuning runs that `moto danger` runs only when asked (docs/danger.md, "Retired runs").
#define BOOST_TEST_MODULE danger_seventh_set_falls_test
#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <set>
#include <string>

#include "danger_seventh_set_falls.hpp"
#include "fall_check.hpp"
#include "plant_truth.hpp"
#include "scenario_inputs.hpp"
#include "set_part_check.hpp"

using namespace moto;

namespace {
using C = danger::EventClass;
// How the balance is lost (docs/danger_history.md, the part's table):
enum class Mech {
  hands_off,  // the bars let go (at walking pace, in a lane change, a slalom, after a turn's curvature step)
  braked,     // the bars let go while a rear brake slows the machine, rolling
  driven,     // the bars let go while a throttle added to the rider's drives the machine
  forced,     // the bars held at a torque (towards the lock, after a flick, in a lane change, a slalom, a U-turn)
  weak,       // the rider keeps the bars, but his torque is capped at the file's [rider] steer_torque_limit
  stop,       // a stop: the speed decays below a walking pace's 1 m/s before the fall
};
using K = test::InputKey;
constexpr double kNone = std::numeric_limits<double>::quiet_NaN();
struct Expected {
  int fall_side;  // +1 right, -1 left
  Mech mech;
  test::InputKey key;  // the file's main input, whose band the docs' table gives
  double lo, hi;       // the measured band of the main input with the same label (inclusive) [N m or s]
  double bars_at_fall;  // [N m] the torque the file holds the bars at through the fall (NaN: none held)
};
// The bands: the main input's values measured on the plant (plant only, before the freeze) that give a fall with
// no tyre past its peak below 52.4 deg; the file's value lies inside. The table in docs/danger_history.md gives
// the values measured and what lies beyond.
const std::map<std::string, Expected> kRuns = {
    {"fall_walk_pace_capsize_10p4kph_right", {1, Mech::hands_off, K::push_set_Nm, 0.2, 4.0, kNone}},
    {"fall_steer_forced_into_u_turn_14p4kph_right", {1, Mech::forced, K::push_set_Nm, 8.0, 50.0, 30.0}},
    {"fall_steer_lock_braking_11p4kph", {-1, Mech::forced, K::push_set_Nm, -40.0, -15.0, -25.0}},
    // The flick is the file's first bar torque (the key reads it); the bars are held at +8 N m after it.
    {"fall_steer_flick_16p4kph_right", {1, Mech::forced, K::push_set_Nm, -7.0, -3.0, 8.0}},
    {"fall_steer_forced_lane_change_22p4kph", {-1, Mech::forced, K::push_set_Nm, -11.0, -3.0, -6.0}},
    {"fall_steer_forced_slalom_19p4kph_right", {1, Mech::forced, K::push_set_Nm, 2.0, 10.0, 5.0}},
    {"fall_steer_forced_wet_26p4kph", {-1, Mech::forced, K::push_set_Nm, -9.0, -3.0, -6.0}},
    {"fall_steer_forced_throttle_17p4kph_right", {1, Mech::forced, K::push_set_Nm, 4.0, 15.0, 8.0}},
    {"fall_weak_rider_slalom_18p4kph", {-1, Mech::weak, K::rider_steer_limit_Nm, 1.0, 4.0, kNone}},
    {"fall_hands_off_cosine_lane_change_24p4kph_right", {-1, Mech::hands_off, K::hands_off_s, 1.5, 2.5, kNone}},
    {"fall_hands_off_throttle_turn_27p4kph", {-1, Mech::driven, K::throttle_added_Nm, 20.0, 150.0, kNone}},
    {"fall_hands_off_slalom_31p4kph_right", {-1, Mech::hands_off, K::hands_off_s, 2.6, 3.05, kNone}},
    {"fall_stop_lane_change_15p4kph_right", {-1, Mech::stop, K::front_brake_set_Nm, 60.0, 130.0, kNone}},
    {"fall_steer_forced_out_of_u_turn_12p4kph", {1, Mech::forced, K::push_set_Nm, 4.0, 14.0, 10.0}},
    {"fall_weak_rider_turn_entry_21p4kph_right", {1, Mech::weak, K::rider_steer_limit_Nm, 1.0, 5.0, kNone}},
    {"fall_stop_forced_bars_20p4kph_right", {1, Mech::stop, K::push_set_Nm, 1.0, 6.0, 3.0}},
    {"fall_hands_off_braking_lane_change_29p4kph", {1, Mech::braked, K::rear_brake_set_Nm, 60.0, 220.0, kNone}},
    {"fall_hands_off_turn_step_33p4kph_right", {1, Mech::hands_off, K::hands_off_s, 1.8, 3.0, kNone}},
};
// The falls in which neither tyre is ever past its peak before the impact, not even while falling (measured): those
// whose friction utilisation stays below 1 (0.35..0.64, measured), also on a road 0.046 below theirs (0.954: at most
// 0.66). Not the other three without a saturated sample on their own road (the flick, the lock while braking, the
// forced U-turn exit): their front's utilisation passes 1 as its load vanishes (2.2..2.8, measured), a knife edge
// on a detail beyond their label, so only the 52.4 deg bound is asserted for them.
const std::set<std::string> kNoSaturationAtAll = {
    "fall_walk_pace_capsize_10p4kph_right", "fall_steer_forced_into_u_turn_14p4kph_right",
    "fall_stop_lane_change_15p4kph_right", "fall_stop_forced_bars_20p4kph_right"};

// The part's speeds (docs/danger_history.md, "A seventh fresh held-out set (2026-12-17)"): one decimal ending in .4.
// Speeds below 10 km/h are refused by the scenario loader (docs/scenario_file.md: speed_kph in [10, 250]); the walking
// pace is reached by braking (fall_walk_pace_capsize_10p4kph_right).
bool in_speed_list(double kph) {
  const double tenths = std::round(kph * 10.0);
  // speed_kph / 3.6 * 3.6 is kph to within a few ulps (1e-6 of a tenth is far below the 0.1 km/h step)
  return std::abs(kph * 10.0 - tenths) < 1e-6 && static_cast<long>(tenths) % 10 == 4;
}

rider::Scenario load(const std::string& name) {
  return test::load_part_run(test::Split::retired, name);
}

}  // namespace

BOOST_AUTO_TEST_CASE(the_part_lists_exactly_these_runs) {
  // The part's names (tests/bridge/danger_seventh_set_falls.hpp) are exactly the runs checked here: 18 falls, at 18
  // speeds ending in .4, no two at one speed, each run at most 7 s long (a fall needs its lead-in and its event only).
  test::check_part_list(test::table_names(kRuns), test::kSeventhFalls, 18u);
  std::set<double> speeds;
  int left = 0, right = 0;
  for (const auto& [name, x] : kRuns) {
    const rider::Scenario s = load(name);
    BOOST_TEST(!s.danger.held_out, name);  // seen at the seventh look, retired from the library (docs/danger.md, "Retired runs")
    BOOST_TEST(s.danger.expect == "fall", name);
    BOOST_TEST(in_speed_list(s.speed * 3.6), name << ": " << s.speed * 3.6 << " km/h does not end in .4");
    BOOST_TEST(speeds.insert(s.speed).second, name << ": a speed of another run of the part");
    BOOST_TEST(s.duration <= 7.0, name);
    (x.fall_side < 0 ? left : right) += 1;
  }
  BOOST_TEST(left == 8);  // both sides: 8 falls to the left, 10 to the right
  BOOST_TEST(right == 10);
}

BOOST_AUTO_TEST_CASE(each_run_shows_what_its_file_states) {
  for (const auto& [name, x] : kRuns) {
    const rider::Scenario s = load(name);
    const double input = test::check_in_band(name, s, {x.key, x.lo, x.hi});
    const test::Truth truth = test::plant_truth(s);
    const runs::RunRecord& rec = truth.rec;
    // A fall, fallen to the side the file states. (No cause's tyre and no side leaned to at a cause come with the
    // label: event_truth sets them only for a lowside or a highside, so they are not asserted apart.)
    test::check_fall_to(name, truth, x.fall_side);
    // The balance is lost without a tyre at its peak: a tyre is past its peak, if ever, only once the machine
    // is falling beyond the cause's lean bound (max_cause_roll, 52.4 deg), where no steady turn exists. Every
    // sample is checked, so a run drifting towards a lowside or a highside fails here.
    // No wheel turns backwards before the impact: kappa = -1 is a stopped wheel, the most a brake can do; 1e-3 of
    // slack for a locked wheel's -0.9993..-1.0000 in the plant, while a wheel driven backwards passes -1 at about
    // 12 /s, below -1.001 within one 5 ms sample (danger_fourth_set_dangerous_test).
    const test::FallBeforeImpact fb = test::check_fall_before_impact(name, truth);
    const double kf_min = fb.slips.kf_min, kr_min = fb.slips.kr_min, delta_max = fb.delta_max, v_min = fb.v_min;
    const double sat_lean_min = fb.sat_lean_min;
    const int saturated = fb.saturated;
    double tau_max = 0.0;
    double v_walk_max = 0.0;  // [m/s] the largest v_x from the first sample of a bar torque (the push) on
    bool pushed = false;
    for (std::size_t k = 0; k < rec.samples.size() && rec.samples[k].t < truth.e.t_impact; ++k) {
      const auto& smp = rec.samples[k];
      tau_max = std::max(tau_max, std::abs(smp.u[iu::tau]));
      pushed = pushed || (x.key == K::push_set_Nm && smp.u[iu::tau] == input);
      if (pushed) v_walk_max = std::max(v_walk_max, smp.Z[ix::v_x]);
    }
    BOOST_TEST_MESSAGE(name << ": kappa_f min " << kf_min << ", kappa_r min " << kr_min << ", |delta| max "
                            << delta_max * 180.0 / M_PI << " deg, v_x min " << v_min << " m/s, |tau| max " << tau_max
                            << " N m, v_x max from the push " << v_walk_max << " m/s, " << saturated
                            << " samples past a peak"
                            << (saturated > 0 ? ", from " + std::to_string(sat_lean_min * 180.0 / M_PI) + " deg" : ""));
    if (kNoSaturationAtAll.count(name)) BOOST_TEST(saturated == 0, name);
    const auto& last = rec.samples[fb.k_last];  // the last sample before the impact
    if (!std::isnan(x.bars_at_fall))
      // The bars are held at the file's torque up to the fall (every ramp is over well before it, measured).
      BOOST_TEST(last.u[iu::tau] == x.bars_at_fall, name << ": the bars not held at " << x.bars_at_fall << " N m at the fall");
    switch (x.mech) {
      case Mech::hands_off:
      case Mech::braked:
      case Mech::driven:
        // The hands are off at the fall and it comes while rolling, above the 1 m/s the stops fall below.
        BOOST_TEST(last.u[iu::tau] == 0.0, name << ": the hands not off at the fall");
        BOOST_TEST(v_min > 1.0, name << ": stopped before the fall");
        break;
      case Mech::forced: BOOST_TEST(v_min > 1.0, name << ": stopped before the fall"); break;
      case Mech::weak:
        // The rider's torque never exceeds the file's cap (the rider clamps |tau| to it, docs/rider.md), and the
        // cap binds: the rider asks for it at some sample before the fall.
        BOOST_TEST(tau_max <= input, name << ": the rider's torque above the cap");
        BOOST_TEST(tau_max == input, name << ": the cap never binds");
        break;
      case Mech::stop:
        BOOST_TEST(v_min < 1.0, name << ": no stop before the fall");
        BOOST_TEST(last.u[iu::tau_Bf] > 0.0, name << ": the front brake off at the fall");
        break;
    }
    if (x.mech == Mech::braked) BOOST_TEST(last.u[iu::tau_Br] == input, name << ": the rear brake off at the fall");
    if (x.mech == Mech::driven) {
      // The drive at the fall is the rider's (>= 0: its negative demand goes to the rear brake) plus the added
      // value, its ramp long over: at least the added value, exactly.
      BOOST_TEST_MESSAGE(name << ": drive " << last.u[iu::tau_D] << " N m at the fall");
      BOOST_TEST(last.u[iu::tau_D] >= input, name);
    }
    if (name == "fall_steer_lock_braking_11p4kph")
      // Towards the lock: the bars are driven beyond 20 deg of steer before the impact (measured 34.8 deg), well
      // past the 8.4 deg of the free capsize at walking pace (measured, fall_walk_pace_capsize_10p4kph_right). The
      // plant has no steering stop (a real lock is about 35 deg).
      BOOST_TEST(delta_max * 180.0 / M_PI > 20.0, name);
    if (name == "fall_walk_pace_capsize_10p4kph_right") {
      // A capsize at walking pace: from the push on, below the loader's lowest start speed of 10 km/h (measured
      // 5.8 km/h at most), and still rolling (above 1 m/s, checked above; 5.1 km/h at the fall, measured).
      BOOST_TEST(pushed, name);
      BOOST_TEST(v_walk_max < 10.0 / 3.6, name << ": " << v_walk_max * 3.6 << " km/h from the push on");
    }
  }
}

BOOST_AUTO_TEST_CASE(the_weak_riders_stay_up_with_the_default_rider) {
  // What makes the two weak-rider runs fall is the cap on the rider's torque: the same files with the rider's
  // default limit (100 N m) stay up (measured: safe). Two plant runs.
  for (const std::string name : {"fall_weak_rider_slalom_18p4kph", "fall_weak_rider_turn_entry_21p4kph_right"}) {
    rider::Scenario s = load(name);
    s.rider.steer_torque_limit = rider::RiderOptions{}.steer_torque_limit;
    const test::Truth truth = test::plant_truth(s);
    BOOST_TEST((truth.e.label == C::safe), name << " with the default rider: " << danger::to_string(truth.e.label));
  }
}
