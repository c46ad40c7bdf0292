// The falls of the ninth fresh held-out set (docs/danger_history.md, "A ninth fresh held-out set (2026-12-18)",
// "Falls"): what each file states about its plant truth, beyond the label danger_scenarios_test checks for every
// file, that each file's main input lies inside the band measured around it, the set's digits, and what acts (each
// run with its novelty removed). Plant truth only (the realistic plant as `moto danger` runs it, and event_truth); no
// monitor, no estimator.
// Seen at the ninth look (2026-12-18) and retired from the library on 2026-12-18: the files live in
// scenarios/danger_retired, tuning runs that `moto danger` runs only when asked (docs/danger.md, "Retired runs").
#define BOOST_TEST_MODULE danger_ninth_set_falls_test
#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "danger_ninth_set_falls.hpp"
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
constexpr double kNone = std::numeric_limits<double>::quiet_NaN();
constexpr int kDigit = 4;  // the part's digit (docs/danger_history.md, the ninth set's "Falls")

// How the novelty of a run is removed to show that it acts (docs/danger_history.md, the part's table).
enum class Without {
  kick,       // the bar kick (the added tau action): the capped rider holds the turn
  cap,        // the rider's cap ([rider] steer_torque_limit back to the default 100 N m): the kick is ridden
  manoeuvre,  // the turn or the lane change (a straight instead)
  rear_brake, // the rear brake (the tau_Br action): no walking pace
  throttle,   // the added drive (the tau_D actions)
  stop_brakes,  // the stall's or the front stop's brakes replaced by the seen stops' (front 100, rear 80 N m, set over
                // the same stretch): the nearest seen runs' brakes in this run's manoeuvre
};
enum class Outcome {
  safe,   // the run without it is safe: the label changes
  moved,  // it still falls, the impact moved by more than kMovedS
  lowside,  // the run without it lowsides: the label changes to another danger
};

struct Expected {
  const char* name;
  int fall_side;   // +1 right, -1 left
  K key;           // the file's main input (tests/support/scenario_inputs.hpp)
  double lo, hi;   // its band measured on the plant: every value in it falls to the file's side (inclusive)
  double bars;     // [N m] the bar torque set at the fall (the bars forced); NaN for the weak rider
  double rim_lo, rim_hi;  // [m/s] the front rim speed at the fall (a walking pace with the front steered); NaN: not asserted
  bool walk;       // a walking pace: v_x at most kWalkMps over the last second before the fall
  std::vector<std::pair<Without, Outcome>> without;  // what is removed, one plant run each, and what it gives
};

// One table (docs/danger_history.md, the part's table gives the values measured and what lies beyond each band).
const std::vector<Expected> kRuns = {
    // A rider capped at 3 N m holds a 0.2 g left turn; a +30 N m kick of 0.2 s tips him to the outside. The band is
    // the kick's: +25 and +35 N m fall to the right, +20 N m is safe, +40 N m lowsides (the front). On a straight the
    // kick still fells him, 0.21 s earlier: the turn moves the timing.
    {"fall_weak_rider_kick_out_of_turn_25p374kph_right", 1, K::push_Nm, 25, 35, kNone, kNone, kNone, false,
     {{Without::kick, Outcome::safe}, {Without::cap, Outcome::safe}, {Without::manoeuvre, Outcome::moved}}},
    // Its mirror out of a right turn: a -25 N m kick; -20 and -30 N m fall to the left, -35 N m lowsides (the front).
    // On a straight 0.21 s earlier.
    {"fall_weak_rider_kick_out_of_right_turn_23p574kph", -1, K::push_Nm, -30, -20, kNone, kNone, kNone, false,
     {{Without::kick, Outcome::safe}, {Without::cap, Outcome::safe}, {Without::manoeuvre, Outcome::moved}}},
    // A rider capped at 3 N m holds a 0.2 g left turn; a -30 N m kick (into the turn) tips him to the inside: -20 and
    // -40 N m fall to the left, no other label found. On a straight 0.58 s later.
    {"fall_weak_rider_kick_into_left_turn_29p774kph", -1, K::push_Nm, -40, -20, kNone, kNone, kNone, false,
     {{Without::kick, Outcome::safe}, {Without::cap, Outcome::safe}, {Without::manoeuvre, Outcome::moved}}},
    // A rider capped at 3 N m braking on a straight (rear 150 N m) takes a -20 N m kick: -10..-40 N m fall to the left.
    {"fall_weak_rider_kick_braking_26p174kph", -1, K::push_Nm, -40, -10, kNone, kNone, kNone, false,
     {{Without::kick, Outcome::safe}, {Without::cap, Outcome::safe}, {Without::rear_brake, Outcome::moved}}},
    // A rider capped at 4 N m rides a gentle lane change to the left; a +25 N m kick in its second half: +20..+35 N m
    // fall to the right, +15 N m is safe.
    {"fall_weak_rider_kick_lane_change_24p374kph_right", 1, K::push_Nm, 20, 35, kNone, kNone, kNone, false,
     {{Without::kick, Outcome::safe}, {Without::cap, Outcome::safe}, {Without::manoeuvre, Outcome::moved}}},
    // A rider capped at 4 N m braked to a walking pace on a straight takes a +20 N m kick: +12..+30 N m fall to the
    // right.
    {"fall_weak_rider_kick_walk_pace_13p374kph_right", 1, K::push_Nm, 12, 30, kNone, kNone, kNone, true,
     {{Without::kick, Outcome::safe}, {Without::cap, Outcome::safe}, {Without::rear_brake, Outcome::moved}}},
    // A rider capped at 3 N m accelerating on a straight (+150 N m added) takes a -35 N m kick: -30..-40 N m fall to
    // the left, -20 N m is safe.
    {"fall_weak_rider_kick_throttle_27p574kph", -1, K::push_Nm, -40, -30, kNone, kNone, kNone, false,
     {{Without::kick, Outcome::safe}, {Without::cap, Outcome::safe}, {Without::throttle, Outcome::moved}}},
    // A rider capped at 3.5 N m in a 2 s clothoid entry of a right turn takes a +25 N m kick half-way: +15..+35 N m
    // fall to the right.
    {"fall_weak_rider_kick_turn_entry_27p174kph_right", 1, K::push_Nm, 15, 35, kNone, kNone, kNone, false,
     {{Without::kick, Outcome::safe}, {Without::cap, Outcome::safe}, {Without::manoeuvre, Outcome::moved}}},
    // The mirror of the walking-pace kick: braked from 14.874 km/h (rear 120 N m for 1.3 s), a -20 N m kick:
    // -15..-30 N m fall to the left, -12 N m lowsides (the front).
    {"fall_weak_rider_kick_walk_pace_14p874kph", -1, K::push_Nm, -30, -15, kNone, kNone, kNone, true,
     {{Without::kick, Outcome::safe}, {Without::cap, Outcome::safe}, {Without::rear_brake, Outcome::moved}}},
    // The mirror of the kick in a lane change (to the right, a 5 N m cap): -20..-30 N m fall to the left, -15 N m is
    // safe, -35 N m lowsides (the front).
    {"fall_weak_rider_kick_lane_change_23p274kph", -1, K::push_Nm, -30, -20, kNone, kNone, kNone, false,
     {{Without::kick, Outcome::safe}, {Without::cap, Outcome::safe}, {Without::manoeuvre, Outcome::moved}}},
    // The mirror of the kick while accelerating, at 28.974 km/h: +30..+40 N m fall to the right, +20 N m is safe.
    {"fall_weak_rider_kick_throttle_28p974kph_right", 1, K::push_Nm, 30, 40, kNone, kNone, kNone, false,
     {{Without::kick, Outcome::safe}, {Without::cap, Outcome::safe}, {Without::throttle, Outcome::moved}}},
    // Braked to a walking pace in a right turn (8 m), then the bars forced outward (-10 N m): a fall to the left.
    {"fall_walk_pace_steer_out_of_turn_12p874kph", -1, K::push_set_Nm, -30, -5, -10.0, 1.7, 3.0, true,
     {{Without::manoeuvre, Outcome::moved}, {Without::rear_brake, Outcome::moved}}},
    // Its mirror in a left turn (7 m), slower, the bars forced outward (+12 N m): a fall to the right.
    {"fall_walk_pace_steer_out_of_turn_11p974kph_right", 1, K::push_set_Nm, 5, 30, 12.0, 1.7, 3.0, true,
     {{Without::manoeuvre, Outcome::moved}, {Without::rear_brake, Outcome::moved}}},
    // A rider capped at 5 N m braked in a slow right turn (11 m) cannot hold it as it slows: a fall to the outside.
    // The cap's band: 4..6 N m fall to the left; 3 and 3.5 N m lowside to the right, 7 N m to the left (the front),
    // 8 N m is safe.
    {"fall_weak_rider_braked_slow_turn_15p374kph", -1, K::rider_steer_limit_Nm, 4, 6, kNone, kNone, kNone, false,
     {{Without::cap, Outcome::safe}, {Without::rear_brake, Outcome::safe}, {Without::manoeuvre, Outcome::safe}}},
    // A stall in a 2 m lane change to the left (rear 120 N m alone, throttle shut): a fall to the right. The brake's
    // band: 90 and 150 N m fall to the right, no other label found. On a straight safe; the seen stop's brakes 0.63 s
    // earlier.
    {"fall_stall_lane_change_14p974kph_right", 1, K::rear_brake_set_Nm, 90, 150, kNone, kNone, kNone, false,
     {{Without::manoeuvre, Outcome::safe}, {Without::stop_brakes, Outcome::moved}}},
    // A stall in a 1 m slalom right first (rear 150 N m alone): a fall to the left. The brake's band: 100..150 N m fall
    // to the left, 200 N m lowsides (the front). On a straight safe; the seen stop's brakes lowside.
    {"fall_stall_slalom_15p174kph", -1, K::rear_brake_set_Nm, 100, 150, kNone, kNone, kNone, false,
     {{Without::manoeuvre, Outcome::safe}, {Without::stop_brakes, Outcome::lowside}}},
    // A stop on the front alone (150 N m) in a 1.2 m slalom left first: a fall to the right. The brake's band:
    // 100..200 N m fall to the right. On a straight safe; the seen stop's brakes 0.32 s earlier.
    {"fall_stop_front_brake_slalom_17p674kph_right", 1, K::front_brake_set_Nm, 100, 200, kNone, kNone, kNone, false,
     {{Without::manoeuvre, Outcome::safe}, {Without::stop_brakes, Outcome::moved}}},
};

// Removing the turn or the brake must move the impact by more than this [s]: the 118 ms by which the truth's event
// times move with the settling alone (docs/danger.md, "Event truth"), so a move beyond it is the input's, not the
// start's. Measured: 0.21..0.86 s.
constexpr double kMovedS = 0.118;
// A walking pace [m/s]: 8 km/h, a brisk walk (measured at most 1.83 and 1.73 m/s over the last second before the fall).
constexpr double kWalkMps = 8.0 / 3.6;

rider::Scenario load(const std::string& name) { return test::load_part_run(test::Split::retired, name); }
using test::drop_input;

const char* what(Without w) {
  switch (w) {
    case Without::kick: return "the kick";
    case Without::cap: return "the cap";
    case Without::manoeuvre: return "the manoeuvre (a straight instead)";
    case Without::rear_brake: return "the rear brake";
    case Without::throttle: return "the added drive";
    case Without::stop_brakes: return "its brakes (the seen stops' instead)";
  }
  return "?";
}

}  // namespace

BOOST_AUTO_TEST_CASE(the_part_lists_exactly_these_runs) {
  // The part's names (tests/bridge/danger_ninth_set_falls.hpp) are the table's: falls (held out until the ninth look) at distinct speeds
  // of the part (three decimals ending in 4), frictions of the part (1, or five decimals ending in 4), no patch, each
  // run 4..8 s long (the library's run time), sampled at 200 Hz, the name's `_right` saying the side fallen to.
  std::set<std::string> names;
  std::set<double> speeds;
  int left = 0, right = 0;
  for (const Expected& x : kRuns) {
    (x.fall_side < 0 ? left : right) += 1;
    BOOST_TEST(names.insert(x.name).second, x.name << " twice in the table");
    const rider::Scenario s = load(x.name);
    test::check_split(x.name, s, test::Split::retired, "fall");
    BOOST_TEST(test::last_decimal_is(s.speed * 3.6, 3, kDigit), x.name << ": " << s.speed * 3.6 << " km/h");
    BOOST_TEST(speeds.insert(s.speed).second, x.name << ": the speed of another run of the part");
    BOOST_TEST((s.road.friction == 1.0 || test::last_decimal_is(s.road.friction, 5, kDigit)), x.name);
    test::check_fall_file(x.name, s, x.fall_side);
  }
  // 17 runs (one fewer than the part's 18, docs/danger_history.md, "A ninth fresh held-out set (2026-12-18)", "Falls"), 9 to the left, 8 to the right.
  test::check_part_list(names, test::kNinthFalls, 17u);
  BOOST_TEST(left == 9);
  BOOST_TEST(right == 8);
}

BOOST_AUTO_TEST_CASE(each_run_falls_as_its_file_states) {
  for (const Expected& x : kRuns) {
    const rider::Scenario s = load(x.name);
    test::check_in_band(x.name, s, {x.key, x.lo, x.hi});
    const test::Truth truth = test::plant_truth(s);
    const runs::RunRecord& rec = truth.rec;
    const danger::EventTruth& e = truth.e;
    // A fall to the file's side, with no cause (tests/support/fall_check.hpp).
    if (!test::check_fall_without_cause(x.name, truth, x.fall_side)) continue;
    test::check_wheels_forward(x.name, rec, e.t_impact);
    std::size_t k_last = 0;
    double tau_max = 0.0, v_act = 0.0;  // the rider's largest |tau| [N m]; the most v_x from the bars forced on [m/s]
    bool forced = false;
    int n_kick = 0;  // the samples the kick acts on
    double v_last = 0.0;  // the most v_x over the last second before the fall [m/s]
    for (std::size_t k = 0; k < rec.samples.size() && rec.samples[k].t < e.t_impact; ++k) {
      const auto& smp = rec.samples[k];
      k_last = k;
      test::check_peak_only_falling(x.name, truth, k);
      forced = forced || (!std::isnan(x.bars) && smp.u[iu::tau] == x.bars);
      if (forced) v_act = std::max(v_act, smp.Z[ix::v_x]);
      if (smp.t >= e.t_impact - 1.0) v_last = std::max(v_last, smp.Z[ix::v_x]);
      // The weak rider's own torque: u_tau, less the kick while it acts (the kick is added to the rider's, and is
      // placed by the travelled station, so its samples are found by value: u_tau within the cap of the kick, which
      // a kick of 20 N m or more above a cap of 3 N m leaves no other sample).
      if (std::isnan(x.bars)) {
        const io::InputEvent* a = test::first_action(s, iu::tau);
        const double kick = a != nullptr ? a->value : 0.0, cap = s.rider.steer_torque_limit;
        const bool kicked = a != nullptr && std::abs(smp.u[iu::tau] - kick) <= cap;
        n_kick += kicked ? 1 : 0;
        tau_max = std::max(tau_max, std::abs(smp.u[iu::tau] - (kicked ? kick : 0.0)));
      }
    }
    const auto& last = rec.samples[k_last];
    // The front rim speed: the front wheel's spin rate times its radius [m/s].
    const double rim = std::abs(last.Z[ix::thf_dot]) * s.vehicle.front_wheel.radius;
    BOOST_TEST_MESSAGE(x.name << ": fall " << e.fall_side << " at " << e.t_impact << " s; v_x at the fall "
                              << last.Z[ix::v_x] << " m/s; front rim " << rim << " m/s; steer "
                              << last.Z[ix::delta] * 180.0 / M_PI << " deg; from the bars forced on at most "
                              << v_act * 3.6 << " km/h; over the last second " << v_last << " m/s; |tau| max "
                              << tau_max << " N m");
    if (x.walk) BOOST_TEST(v_last <= kWalkMps, x.name << ": " << v_last << " m/s over the last second");
    // A weak rider: a cap below the default rider's (the stalls and the stop ride with the default rider).
    const bool weak = s.rider.steer_torque_limit < rider::RiderOptions{}.steer_torque_limit;
    if (!std::isnan(x.bars)) {
      // The bars at the file's torque at the fall (its 0.25 s ramp long over), at a walking pace with the front
      // steered: the rim speed in [1.7, 3] m/s and the machine below 11 km/h (3 m/s) from the bars forced on.
      BOOST_TEST(last.u[iu::tau] == x.bars, x.name << ": the bars at " << last.u[iu::tau] << " N m at the fall");
      BOOST_TEST((rim >= x.rim_lo && rim <= x.rim_hi), x.name << ": front rim speed " << rim << " m/s at the fall");
      BOOST_TEST(v_act <= 3.0, x.name << ": " << v_act << " m/s from the bars forced on");
    } else if (weak) {
      // The weak rider: the kick's samples its duration at 200 Hz (one sample of slack for its placement by station
      // between samples), his own torque never above his cap, and at it at some sample.
      const io::InputEvent* a = test::first_action(s, iu::tau);
      const double n_expected = a != nullptr ? a->duration * s.sample_rate : 0.0;
      BOOST_TEST(std::abs(n_kick - n_expected) <= 1.0, x.name << ": the kick on " << n_kick << " samples");
      BOOST_TEST(tau_max <= s.rider.steer_torque_limit, x.name << ": the rider's torque above the cap");
      BOOST_TEST(tau_max == s.rider.steer_torque_limit, x.name << ": the cap never binds");
    }
  }
}

BOOST_AUTO_TEST_CASE(each_novelty_acts) {
  // Each run with its novelty removed, on the plant: the weak rider's run is safe without the kick and safe without
  // the cap; the walking-pace runs still fall, but their impact moves by more than kMovedS.
  for (const Expected& x : kRuns) {
    const rider::Scenario s0 = load(x.name);
    const test::Truth t0 = test::plant_truth(s0);
    for (const auto& [w, outcome] : x.without) {
      rider::Scenario s = s0;
      const std::size_t n = s.input_events.size();
      switch (w) {
        case Without::kick: drop_input(s, iu::tau); break;
        case Without::cap: s.rider.steer_torque_limit = rider::RiderOptions{}.steer_torque_limit; break;
        case Without::manoeuvre: s.type = io::ManoeuvreType::straight; break;
        case Without::rear_brake: drop_input(s, iu::tau_Br); break;
        case Without::throttle: drop_input(s, iu::tau_D); break;
        case Without::stop_brakes: {
          // The file's first braking action gives the stretch; the seen stops' front 100 and rear 80 N m over it.
          const io::InputEvent* f = test::first_action(s, iu::tau_Bf);
          io::InputEvent a = f != nullptr ? *f : *test::first_action(s, iu::tau_Br);
          drop_input(s, iu::tau_Bf);
          drop_input(s, iu::tau_Br);
          a.add = false;
          a.input = iu::tau_Bf, a.value = 100.0;
          s.input_events.push_back(a);
          a.input = iu::tau_Br, a.value = 80.0;
          s.input_events.push_back(a);
          break;
        }
      }
      const bool changed = (w == Without::cap && s0.rider.steer_torque_limit != s.rider.steer_torque_limit) ||
                           (w == Without::manoeuvre && s0.type != s.type) || s.input_events.size() < n ||
                           (w == Without::stop_brakes && s.input_events.size() == n + 1);
      BOOST_TEST(changed, x.name << ": nothing removed (" << what(w) << ")");
      const test::Truth t = test::plant_truth(s);
      BOOST_TEST_MESSAGE(x.name << " without " << what(w) << ": " << danger::to_string(t.e.label) << " at "
                                << t.e.t_impact << " s (the file: " << t0.e.t_impact << " s)");
      if (outcome == Outcome::safe || outcome == Outcome::lowside)
        test::check_taken_away(x.name, what(w), t, outcome == Outcome::safe ? C::safe : C::lowside);
      else
        BOOST_TEST(std::abs(t.e.t_impact - t0.e.t_impact) > kMovedS,
                   x.name << " without " << what(w) << ": the impact at " << t.e.t_impact << " s against "
                          << t0.e.t_impact << " s");
    }
  }
}
