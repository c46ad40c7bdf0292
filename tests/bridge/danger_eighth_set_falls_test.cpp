// The falls of the eighth fresh held-out set (docs/danger_history.md, "An eighth fresh held-out set (2026-12-17)",
// "Falls"): what each file states about its plant truth, beyond the label danger_scenarios_test checks for every
// file, and that each file's main input lies inside the band measured around it. Plant truth only (the realistic
// plant as `moto danger` runs it, and event_truth); no monitor, no estimator. 23 plant runs (the 19 files, the
// weak rider's lane change with the default rider, the two weak riders' turns without their brake or throttle, and the
// weak rider's step through a clothoid).
// Seen at the eighth look (2026-12-17) and retired from the library on 2026-12-18: the files live in
// scenarios/danger_retired, tuning runs that `moto danger` runs only when asked (docs/danger.md, "Retired runs").
#define BOOST_TEST_MODULE danger_eighth_set_falls_test
#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <string>
#include <vector>

#include "danger_eighth_set_falls.hpp"
#include "fall_check.hpp"
#include "plant_truth.hpp"
#include "scenario_inputs.hpp"
#include "set_numbers.hpp"
#include "set_part_check.hpp"
#include "wheels_forward_check.hpp"
#include "what_acts.hpp"

using namespace moto;

namespace {
using C = danger::EventClass;
using K = test::InputKey;

// What holds at the last sample before the impact, by how the balance is lost (docs/danger_history.md, the part's
// table):
enum class AtFall {
  hands_off,    // the bars let go (u_tau = 0), rolling above 1 m/s
  bars_held,    // the bars held at the file's set torque (`bars`), rolling above 1 m/s
  overpowered,  // a bar torque added to the rider's (`bars`), the rider at his 100 N m limit against it
  weak,         // the rider's own torque, never above the file's cap ([rider] steer_torque_limit) and at it at some
                // sample
  stopped,      // a stop: the speed below a walking pace's 1 m/s, the front brake still on
};
constexpr double kNone = std::numeric_limits<double>::quiet_NaN();

struct Expected {
  const char* name;
  int fall_side;  // +1 right, -1 left
  AtFall at_fall;
  K key;           // the file's main input (tests/support/scenario_inputs.hpp)
  double lo, hi;   // its band measured on the plant: every value in it falls to the file's side (inclusive)
  double bars;     // [N m] the bar torque (set or added) at the fall; NaN when none is held
  double rear;     // [N m] the rear brake at the fall (a braked hands-off or forced run); NaN when not asserted
  double drive;    // [N m] the drive torque at the fall: at least an added throttle (the rider's drive, >= 0, plus
                   // it), or exactly a negative one (the engine braking: the throttle set to 0 and -60 N m added);
                   // NaN when not asserted
  double walk_kph; // [km/h] the most speed from the action on (a walking pace); NaN when not asserted
};

// One table (docs/danger_history.md, the part's table gives the values measured and what lies beyond each band).
const std::vector<Expected> kRuns = {
    {"fall_walk_pace_turn_capsize_12p34kph_right", 1, AtFall::hands_off, K::hands_off_s, 2.6, 3.1, 0.0, kNone, kNone, 7.0},
    {"fall_walk_pace_steer_lock_13p14kph_right", 1, AtFall::bars_held, K::push_set_Nm, 10, 40, 25.0, kNone, kNone, 7.0},
    {"fall_stop_slalom_16p74kph", -1, AtFall::stopped, K::front_brake_set_Nm, 60, 130, kNone, kNone, kNone, kNone},
    {"fall_hands_off_engine_brake_18p64kph", -1, AtFall::hands_off, K::throttle_added_Nm, -150, -20, 0.0, kNone, -60.0, kNone},
    {"fall_weak_rider_lane_change_22p74kph_right", 1, AtFall::weak, K::rider_steer_limit_Nm, 1, 5, kNone, kNone, kNone, kNone},
    // The wobble's key reads its first push (+3 N m); the band moves the three pushes together (+a, -a, +a).
    {"fall_bar_wobble_hands_off_19p24kph_right", 1, AtFall::hands_off, K::push_set_Nm, 1.5, 5, 0.0, kNone, kNone, kNone},
    {"fall_steer_forced_slow_ramp_24p14kph", -1, AtFall::bars_held, K::push_set_Nm, -10, -3, -6.0, kNone, kNone, kNone},
    {"fall_weak_rider_braking_turn_20p34kph_right", 1, AtFall::weak, K::rear_brake_set_Nm, 80, 200, kNone, 150.0, kNone, kNone},
    {"fall_hands_off_throttle_lane_change_26p34kph", -1, AtFall::hands_off, K::throttle_added_Nm, 20, 160, 0.0, kNone, 80.0, kNone},
    {"fall_steer_forced_braking_turn_27p54kph_right", 1, AtFall::bars_held, K::push_set_Nm, 5, 12, 8.0, 100.0, kNone, kNone},
    {"fall_steer_overpowered_rider_28p14kph_right", 1, AtFall::overpowered, K::push_Nm, 110, 160, 140.0, kNone, kNone, kNone},
    {"fall_steer_overpowered_into_turn_11p64kph", -1, AtFall::overpowered, K::push_Nm, -150, -110, -130.0, kNone, kNone, kNone},
    {"fall_steer_overpowered_out_of_turn_17p34kph", -1, AtFall::overpowered, K::push_Nm, -130, -100, -120.0, kNone, kNone, kNone},
    {"fall_stop_turn_both_brakes_15p84kph_right", 1, AtFall::stopped, K::front_brake_set_Nm, 60, 160, kNone, kNone, kNone, kNone},
    {"fall_hands_off_braking_slalom_23p44kph", -1, AtFall::hands_off, K::rear_brake_set_Nm, 50, 200, 0.0, 100.0, kNone, kNone},
    {"fall_hands_off_long_clothoid_25p74kph", -1, AtFall::hands_off, K::hands_off_s, 1.0, 3.5, 0.0, kNone, kNone, kNone},
    {"fall_weak_rider_throttle_turn_24p84kph", -1, AtFall::weak, K::throttle_added_Nm, 250, 600, kNone, kNone, 400.0, kNone},
    // Added after the review: hands off at a walking pace in a lane change's second half.
    {"fall_walk_pace_lane_change_hands_off_13p54kph_right", 1, AtFall::hands_off, K::hands_off_s, 2.8, 3.3, 0.0, kNone, kNone, 7.0},
    // Added after the review: a weak rider (a 4 N m cap) meets a 0.25 g curvature step.
    {"fall_weak_rider_turn_step_23p14kph", -1, AtFall::weak, K::rider_steer_limit_Nm, 2, 5, kNone, kNone, kNone, kNone},
};

// The set's speeds (docs/danger_history.md, "An eighth fresh held-out set (2026-12-17)"): two decimals, the last
// one the part's 4, the first one not 0 (12.34, not 12.04; test::eighth_set_speed). A friction other than the dry
// road's 1: four decimals ending in the part's 4 (0.9134).
constexpr int kDigit = 4;

rider::Scenario load(const std::string& name) { return test::load_part_run(test::Split::retired, name); }

}  // namespace

BOOST_AUTO_TEST_CASE(the_part_lists_exactly_these_runs) {
  // The part's names (tests/bridge/danger_eighth_set_falls.hpp) are the table's: 19 held-out falls at 19 speeds of
  // the part, frictions of the part, 10 to the left and 9 to the right (the braked U-turn, a left fall, was dropped
  // after the review; of the runs added after it one falls to the right, one to the left), each run 4..8 s long (the
  // library's run time).
  std::set<std::string> names;
  std::set<double> speeds;
  int left = 0, right = 0;
  for (const Expected& x : kRuns) {
    BOOST_TEST(names.insert(x.name).second, x.name << " twice in the table");
    const rider::Scenario s = load(x.name);
    test::check_split(x.name, s, test::Split::retired, "fall");
    BOOST_TEST(test::eighth_set_speed(s.speed * 3.6, kDigit), x.name << ": " << s.speed * 3.6 << " km/h is not a speed of the part");
    BOOST_TEST(speeds.insert(s.speed).second, x.name << ": the speed of another run of the part");
    BOOST_TEST((s.road.friction == 1.0 || test::last_decimal_is(s.road.friction, 4, kDigit)),
               x.name << ": road friction " << s.road.friction);
    BOOST_TEST(s.road.patches.empty(), x.name);
    test::check_run_time(x.name, s);
    (x.fall_side < 0 ? left : right) += 1;
  }
  test::check_part_list(names, test::kEighthFalls, 19u);
  BOOST_TEST(left == 10);
  BOOST_TEST(right == 9);
}

BOOST_AUTO_TEST_CASE(each_run_falls_as_its_file_states) {
  const double rider_limit = rider::RiderOptions{}.steer_torque_limit;  // 100 N m, the default rider's
  for (const Expected& x : kRuns) {
    const rider::Scenario s = load(x.name);
    const double input = test::check_in_band(x.name, s, {x.key, x.lo, x.hi});
    const test::Truth truth = test::plant_truth(s);
    const runs::RunRecord& rec = truth.rec;
    const danger::EventTruth& e = truth.e;
    // A fall to the file's side, with no cause (tests/support/fall_check.hpp), and no cause's saturation either.
    const bool fell = test::check_fall_without_cause(x.name, truth, x.fall_side);
    BOOST_TEST(e.t_saturation < 0.0, x.name << ": a cause's saturation at " << e.t_saturation << " s");
    if (!fell) continue;  // no fall: the checks below need the impact; the other runs still run
    const test::SlipExtremes slip = test::check_wheels_forward(x.name, rec, e.t_impact);

    // The walking-pace runs' action (the hands off, the bars forced): the first bar-torque action setting x.bars; its
    // nominal time, station over v0, comes before the slowed machine reaches it.
    double t_action = kNone;
    for (const auto& a : s.input_events)
      if (std::isnan(t_action) && a.input == iu::tau && !a.add && a.value == x.bars) t_action = a.station / s.speed;
    std::size_t k_last = 0;  // the last sample before the impact
    double v_min = 1e9, v_walk = 0.0, lean_sat = 1e9, tau_max = 0.0;
    bool acting = false;  // from the first sample at the action's value on (the hands off, the bars at the lock)
    for (std::size_t k = 0; k < rec.samples.size() && rec.samples[k].t < e.t_impact; ++k) {
      const auto& smp = rec.samples[k];
      k_last = k;
      const double phi = std::abs(smp.Z[ix::phi]), tau = smp.u[iu::tau];
      v_min = std::min(v_min, smp.Z[ix::v_x]);
      tau_max = std::max(tau_max, std::abs(tau));
      acting = acting || (!std::isnan(x.walk_kph) && smp.t >= t_action && tau == x.bars);
      if (acting) v_walk = std::max(v_walk, smp.Z[ix::v_x]);
      // Every sample before the impact is checked (test::check_peak_only_falling).
      if (test::check_peak_only_falling(x.name, truth, k)) lean_sat = std::min(lean_sat, phi);
    }
    const auto& last = rec.samples[k_last];
    // Rolling at the fall, not stood: above a walking pace's 1 m/s, or for the walking-pace runs above 0.5 m/s
    // (measured 0.96, 1.16 and, for the lane change's, 0.60 m/s at the least, as they fall); the stops stand and roll back (v_x below 0, measured).
    const double v_rolling = std::isnan(x.walk_kph) ? 1.0 : 0.5;
    BOOST_TEST_MESSAGE(x.name << ": fall " << e.fall_side << " at " << e.t_impact << " s; v_x min " << v_min
                              << " m/s; |tau| max " << tau_max << " N m; first past a peak at "
                              << (lean_sat < 1e9 ? lean_sat * 180.0 / M_PI : 0.0) << " deg (0: never); kappa_f min "
                              << slip.kf_min << ", kappa_r min " << slip.kr_min << "; v_x from the action on at most "
                              << v_walk * 3.6 << " km/h; at the fall u = [" << last.u[iu::tau] << ", " << last.u[iu::tau_D]
                              << ", " << last.u[iu::tau_Bf] << ", " << last.u[iu::tau_Br] << "]");
    switch (x.at_fall) {
      case AtFall::hands_off:
      case AtFall::bars_held:
        // Every ramp is over before the fall (the slow ramp's 2.5 s ends 0.9 s before its fall, the others' 0.25..0.5 s
        // ramps 0.85 s or more before theirs, measured), so the bars are at the file's value exactly.
        BOOST_TEST(last.u[iu::tau] == x.bars, x.name << ": the bars at " << last.u[iu::tau] << " N m at the fall");
        BOOST_TEST(v_min > v_rolling, x.name << ": stopped before the fall");
        break;
      case AtFall::overpowered:
        // The rider fights the added torque at his limit: at the fall (the ramp long over) his own torque, u_tau less
        // the added value, is his 100 N m against it (the rider clamps to it, docs/rider.md), and the bars turn the
        // file's way by the difference.
        BOOST_TEST(last.u[iu::tau] - x.bars == -std::copysign(rider_limit, x.bars), x.name << ": the rider's torque "
                                                                                         << last.u[iu::tau] - x.bars);
        BOOST_TEST(v_min > v_rolling, x.name << ": stopped before the fall");
        break;
      case AtFall::weak:
        BOOST_TEST(tau_max <= s.rider.steer_torque_limit, x.name << ": the rider's torque above the cap");
        BOOST_TEST(tau_max == s.rider.steer_torque_limit, x.name << ": the cap never binds");
        BOOST_TEST(v_min > v_rolling, x.name << ": stopped before the fall");
        break;
      case AtFall::stopped:
        BOOST_TEST(v_min < 1.0, x.name << ": no stop before the fall");
        BOOST_TEST(last.u[iu::tau_Bf] == input, x.name << ": the front brake not on at the fall");
        break;
    }
    if (!std::isnan(x.rear)) BOOST_TEST(last.u[iu::tau_Br] == x.rear, x.name << ": the rear brake at the fall");
    if (!std::isnan(x.drive))
      BOOST_TEST((x.drive < 0.0 ? last.u[iu::tau_D] == x.drive : last.u[iu::tau_D] >= x.drive),
                 x.name << ": the drive " << last.u[iu::tau_D] << " N m at the fall");
    // A walking pace: from the action on below 7 km/h (a brisk walk), reached by braking from the file's speed.
    if (!std::isnan(x.walk_kph)) {
      BOOST_TEST(acting, x.name << ": the action never reached");
      BOOST_TEST(v_walk * 3.6 < x.walk_kph, x.name << ": " << v_walk * 3.6 << " km/h from the action on");
    }
  }
}

// What makes each weak rider's run fall, removed: the file without it stays up within its run (measured: safe).
struct WithoutNovelty {
  const char* name;
  const char* what;                   // the novelty removed
  void (*remove)(rider::Scenario&);   // removes it from the loaded file
};
const WithoutNovelty kWithout[] = {
    // The cap on his torque: with the default limit (100 N m) the lane change is ridden.
    {"fall_weak_rider_lane_change_22p74kph_right", "the cap",
     [](rider::Scenario& s) { s.rider.steer_torque_limit = rider::RiderOptions{}.steer_torque_limit; }},
    // The rear brake and the throttle shut with it: the capped rider holds the turn (25.9 deg; he falls to the
    // outside only at 5.58 s, after this 5 s run).
    {"fall_weak_rider_braking_turn_20p34kph_right", "the brake",
     [](rider::Scenario& s) { test::drop_input(s, iu::tau_Br), test::drop_input(s, iu::tau_D); }},
    // The added drive: the capped rider holds the turn (14.5 deg, safe through 6 s as well).
    {"fall_weak_rider_throttle_turn_24p84kph", "the throttle",
     [](rider::Scenario& s) { test::drop_input(s, iu::tau_D); }},
    // The curvature step: through a 1 s clothoid into the same turn the capped rider stays up (16.4 deg).
    {"fall_weak_rider_turn_step_23p14kph", "the step", [](rider::Scenario& s) { s.turn.entry_duration = 1.0; }},
};

BOOST_AUTO_TEST_CASE(the_weak_riders_stay_up_without_what_makes_them_fall) {
  // Four plant runs.
  for (const WithoutNovelty& w : kWithout) {
    rider::Scenario s = load(w.name);
    const std::size_t n_inputs = s.input_events.size();
    w.remove(s);
    const std::string what = w.what;
    const bool changed = what == "the cap" || (what == "the step" && s.turn.entry_duration > 0.0) ||
                         s.input_events.size() < n_inputs;
    BOOST_TEST(changed, w.name << ": nothing removed");
    const test::Truth truth = test::plant_truth(s);
    test::check_taken_away(w.name, w.what, truth, C::safe);
  }
}
