// The falls of the tenth fresh held-out set (docs/danger_history.md, "A tenth fresh held-out set (2026-12-18)",
// "Falls"): what each file states about its plant truth, beyond the
// label danger_scenarios_test checks for every file, that each file's main input lies inside the band measured around
// it, the set's digits, the situations the brief asked for, and what acts (each run with its novelty removed). Plant
// truth only (the realistic plant as `moto danger` runs it, and event_truth); no monitor, no estimator.
// Seen at the tenth look (2026-12-18) and retired from the library on 2026-12-18: the files live in
// scenarios/danger_retired, tuning runs that `moto danger` runs only when asked (docs/danger.md, "Retired runs").
#define BOOST_TEST_MODULE danger_tenth_set_falls_test
#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "danger_tenth_set_falls.hpp"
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
constexpr int kDigit = 4;  // the part's digit (the part's subsection)
constexpr double kDeg = M_PI / 180.0;
constexpr double kNone = std::numeric_limits<double>::quiet_NaN();

// How the novelty of a run is removed to show that it acts (the part's subsection, its table's "what acts").
enum class Without {
  manoeuvre,   // the slalom, lane change or turn: a straight instead
  cap,         // the rider's cap ([rider] steer_torque_limit back to the default 100 N m)
  rear_brake,  // the rear brake (the tau_Br actions): no walking pace
  wide_turn,   // the tight turn: the turn's radius the nearest seen run's (Expected::seen)
  seen_lane,   // the lane change's geometry: the nearest seen run's offset and duration (Expected::seen, seen_s)
  counter,     // the bars held against the fall: the last bar torque action set to 0 N m at once (hands off)
  quintic,     // the cosine lane change's shape (curvature jumps at its ends): the quintic instead (curvature continuous)
  seen_slalom, // the slalom's geometry: the nearest seen run's offset and period (Expected::seen, seen_s)
  force,       // the bars forced: the last bar torque action set to 0 N m at once (an instant hands off instead)
};
enum class Outcome {
  safe,   // the run without it is safe: the label changes
  moved,  // it still falls, the impact moved by more than kMovedS
  lowside,     // the run without it lowsides (the front): the label changes
  other_side,  // it still falls, to the other side
};

// The situations the brief asks of the part (the part's subsection, "The brief's situations"), each checked on the
// plant truth by each_run_falls_as_its_file_states.
enum Situation : unsigned {
  kPlain = 0,
  kReversal = 1,      // begins right after a roll reversal: the bars at their final torque within kReversalS after
                      // the roll rate's last sign change before the impact (not before it), and to the impact
  kWalkSteered = 2,   // a walking pace with the front steered: the front rim speed in [kRimLo, kRimHi] m/s,
                      // |delta| >= kSteeredDeg and v_x at most kWalkMps at the fall
  kSlowLean = 4,      // the lean grows slowly while the machine rolls: from 5 to 45 deg at most kSlowDegS on
                      // average, v_x at least kRollsMps from the lean's 5 deg to the impact
};

struct Expected {
  const char* name;
  int fall_side;    // +1 right, -1 left
  K key;            // the file's main input (tests/support/scenario_inputs.hpp)
  double lo, hi;    // its band measured on the plant: every value in it falls to the file's side (inclusive)
  double held_lo, held_hi;  // [N m] the band of the bar torque held to the run's end (the last tau action); NaN: none
  unsigned situations;
  double seen, seen_s;  // the nearest seen run's radius [m], or its lane change's offset [m] and duration [s]; NaN: none
  std::vector<std::pair<Without, Outcome>> without;  // what is removed, one plant run each, and what it gives
};

// One table (the part's subsection gives the values measured and what lies beyond each band).
const std::vector<Expected> kRuns = {
    // Hands off 0.2 s after the roll reverses on the first swing back of a quick 0.7 m slalom (right first, 2 s a
    // cycle): hands off at 2.2..2.6 s falls to the right within the 5 s run (2.15 s only later, 2.7 s safe). On a
    // straight the same hands off is safe.
    {"fall_hands_off_slalom_swing_back_27p6314kph_right", 1, K::hands_off_s, 2.2, 2.6, kNone, kNone, kReversal, kNone, kNone,
     {{Without::manoeuvre, Outcome::safe}}},
    // A rider capped at 8 N m in a quick 3.5 m lane change at 42 km/h: caps of 7..10 N m fall to the right (6 N m
    // safe, 14 N m to the left). The default rider rides it.
    // (Not counted as a fall right after a roll reversal: the cap binds before the reversal, the fall 3.16 s after it.)
    {"fall_weak_rider_quick_lane_change_42p3854kph_right", 1, K::rider_steer_limit_Nm, 7, 10, kNone, kNone, kPlain, kNone, kNone,
     {{Without::cap, Outcome::safe}}},
    // Braked (rear 90 N m) to a walking pace in a tight right U-turn, hands off: rear brakes of 70..110 N m fall to
    // the left. Unbraked 0.29 s earlier; in a 10 m turn 0.23 s later.
    {"fall_u_turn_braked_hands_off_13p8214kph", -1, K::rear_brake_set_Nm, 70, 110, kNone, kNone, kWalkSteered, 10.0, kNone,
     {{Without::rear_brake, Outcome::moved}, {Without::wide_turn, Outcome::moved}}},
    // A +3 N m push, then the bars held at -1 N m against the fall: -0.75..-1.5 N m fall to the right (-2 N m to the
    // left); pushes of 2.5..3.5 N m fall to the right. Let go instead, 0.40 s earlier.
    {"fall_weak_countersteer_20p4514kph_right", 1, K::push_set_Nm, 2.5, 3.5, -1.5, -0.75, kSlowLean, kNone, kNone,
     {{Without::counter, Outcome::moved}}},
    // In a 0.19 g left turn the rider gives up the steering but holds +0.5 N m against the fall into the turn:
    // +0.25..+0.75 N m fall to the left (+1 N m safe, +2 N m to the right). Let go instead, 0.42 s earlier.
    {"fall_turn_weak_countersteer_24p7334kph", -1, K::push_set_Nm, 0.25, 0.75, kNone, kNone, kSlowLean, kNone, kNone,
     {{Without::counter, Outcome::moved}}},
    // Braking to a stop on both brakes (front 100, rear 80 N m: the nearest seen stop's) in a tight left U-turn (4.5 m):
    // front brakes of 80..120 N m fall to the left (14.1274 km/h lowsides, the front). In the seen stop's 13.2 m turn
    // 0.45 s later.
    {"fall_stop_u_turn_both_brakes_16p1274kph", -1, K::front_brake_set_Nm, 80, 120, kNone, kNone, kPlain, 13.2, kNone,
     {{Without::wide_turn, Outcome::moved}}},
    // A stall in a tight right U-turn (throttle shut, rear 135 N m alone): rear brakes of 120..150 N m fall to the right
    // (165 N m and a 3.5 m radius lowside, the front). In the seen stall's 0.2 g turn (7.2 m) 0.32 s later.
    {"fall_stall_u_turn_15p8834kph_right", 1, K::rear_brake_set_Nm, 120, 150, kNone, kNone, kPlain, 7.2, kNone,
     {{Without::wide_turn, Outcome::moved}}},
    // Braked to a walking pace in a tight left U-turn, then +120 N m added to the rider's (out of the turn) for 1 s:
    // +100..+150 N m fall to the right (+95 N m lowsides, the front; +80 N m safe). Unbraked 0.31 s earlier.
    {"fall_overpowered_braked_u_turn_13p4514kph_right", 1, K::push_Nm, 100, 150, kNone, kNone, kWalkSteered, kNone, kNone,
     {{Without::rear_brake, Outcome::moved}}},
    // Its counterpart into a braked right U-turn: +135 N m added into the turn; +110..+150 N m fall to the right (+100 N m
    // lowsides, the front; +80 N m safe). Unbraked 0.40 s earlier.
    {"fall_overpowered_into_braked_u_turn_12p7714kph_right", 1, K::push_Nm, 110, 150, kNone, kNone, kWalkSteered, kNone,
     kNone, {{Without::rear_brake, Outcome::moved}}},
    // Hands off in the second half of a long 4.5 m lane change to the right in 3 s: hands off at 2.6..3.2 s falls to
    // the left (2.3 s safe). On a straight safe; in the seen run's 2.5 m in 2.2 s, safe.
    {"fall_hands_off_long_lane_change_34p2974kph", -1, K::hands_off_s, 2.6, 3.2, kNone, kNone, kPlain, -2.5, 2.2,
     {{Without::manoeuvre, Outcome::safe}, {Without::seen_lane, Outcome::safe}}},
    // Added by a second engineer before the look (the part's subsection, "Added before the look").
    // A stall (throttle shut, rear 120 N m alone) in a 2.5 m cosine lane change to the right: rear brakes of
    // 100..140 N m fall to the left. With the quintic shape, a lowside (the front).
    {"fall_stall_cosine_lane_change_14p5634kph", -1, K::rear_brake_set_Nm, 100, 140, kNone, kNone, kPlain, kNone, kNone,
     {{Without::quintic, Outcome::lowside}}},
    // A rider capped at 5 N m in a 3 m cosine lane change to the left: caps of 4..6 N m fall to the right (3 N m to the
    // left, 8 N m safe). With the quintic shape 0.46 s later; the default rider rides it.
    {"fall_weak_rider_cosine_lane_change_27p1134kph_right", 1, K::rider_steer_limit_Nm, 4, 6, kNone, kNone, kPlain, kNone,
     kNone, {{Without::quintic, Outcome::moved}, {Without::cap, Outcome::safe}}},
    // A stop on both brakes (front 100, rear 80 N m) in a 2.5 m cosine lane change to the left: front brakes of
    // 80..120 N m fall to the right. With the quintic shape 0.19 s earlier.
    {"fall_stop_cosine_lane_change_17p6434kph_right", 1, K::front_brake_set_Nm, 80, 120, kNone, kNone, kPlain, kNone, kNone,
     {{Without::quintic, Outcome::moved}}},
    // Braked to a walking pace in a 1 m slalom, the bars then forced at -15 N m: -25..-6 N m fall to the left. On a
    // straight 0.25 s later; let go at once instead 0.28 s earlier.
    {"fall_walk_pace_forced_bars_slalom_12p9834kph", -1, K::push_set_Nm, -25, -6, kNone, kNone, kPlain, kNone, kNone,
     {{Without::manoeuvre, Outcome::moved}, {Without::force, Outcome::moved}}},
    // A stop on both brakes from 2.6 s, in the second half of a 3 m lane change to the right: front brakes of
    // 80..120 N m fall to the left. On a straight safe (upright); in the seen stop's lane change (2 m to the right in
    // 2.5 s) to the right.
    {"fall_stop_lane_change_swing_back_18p0434kph", -1, K::front_brake_set_Nm, 80, 120, kNone, kNone, kPlain, -2.0, 2.5,
     {{Without::manoeuvre, Outcome::safe}, {Without::seen_lane, Outcome::other_side}}},
    // A stall (throttle shut, rear 140 N m alone) in a wide 2 m slalom, 4 s a cycle: rear brakes of 120..160 N m fall to
    // the left. On a straight safe (upright); in the seen stall's slalom (1 m, 3.5 s a cycle) 0.62 s later.
    {"fall_stall_wide_slalom_16p3434kph", -1, K::rear_brake_set_Nm, 120, 160, kNone, kNone, kPlain, -1.0, 3.5,
     {{Without::manoeuvre, Outcome::safe}, {Without::seen_slalom, Outcome::moved}}},
    // Made after the part's review, before the look (the part's subsection, "Mended after the review").
    // In the second half of a 2.5 m lane change to the left (2.2 s) the bars held at -1 N m against the fall from 2.3 s:
    // -1.75..-0.5 N m fall to the right (-2 N m safe). Let go at once instead (the seen run's hands off) 0.55 s earlier.
    {"fall_lane_change_weak_countersteer_29p8174kph_right", 1, K::push_set_Nm, -1.75, -0.5, kNone, kNone, kPlain, kNone,
     kNone, {{Without::counter, Outcome::moved}}},
};

// Removing the novelty must move the impact by more than this [s]: the 118 ms by which the truth's event times move
// with the settling alone (docs/danger.md, "Event truth"), so a move beyond it is the input's, not the start's.
constexpr double kMovedS = 0.118;
// "Right after a roll reversal" (the brief): within 0.3 s of the roll rate's sign change.
constexpr double kReversalS = 0.3;
// A walking pace with the front steered (the brief): the front rim at 1.7..3 m/s at the fall, the machine at most
// 8 km/h there (a brisk walk); the bars steered at least 10 deg (the straight walking-pace falls of the ninth set had
// the front at 4..6 deg: not steered).
constexpr double kRimLo = 1.7, kRimHi = 3.0, kWalkMps = 8.0 / 3.6, kSteeredDeg = 10.0;
// The lean grows slowly: from 5 to 45 deg at no more than 35 deg/s on average, below the 44 deg/s of the same push
// with the hands off (measured 0.91 s for the 40 deg); the machine rolls: at least 10 km/h (the loader's lowest speed).
constexpr double kSlowDegS = 35.0, kRollsMps = 10.0 / 3.6;

rider::Scenario load(const std::string& name) { return test::load_part_run(test::Split::retired, name); }

const char* what(Without w) {
  switch (w) {
    case Without::manoeuvre: return "the manoeuvre (a straight instead)";
    case Without::cap: return "the cap";
    case Without::rear_brake: return "the rear brake";
    case Without::wide_turn: return "the tight turn (the nearest seen run's radius instead)";
    case Without::seen_lane: return "the lane change's geometry (the nearest seen run's instead)";
    case Without::counter: return "the held counter torque (0 N m instead)";
    case Without::quintic: return "the cosine shape (the quintic instead)";
    case Without::seen_slalom: return "the slalom's geometry (the nearest seen run's instead)";
    case Without::force: return "the forced bars (hands off instead)";
  }
  return "?";
}

// The last bar torque action's value [N m] (the held torque of a run whose bars are held after a push).
double last_bar_torque(const rider::Scenario& s) {
  const auto a = test::actions_on(s, iu::tau);
  return a.empty() ? std::nan("") : a.back().value;
}

}  // namespace

BOOST_AUTO_TEST_CASE(the_part_lists_exactly_these_runs) {
  // The part's names (tests/bridge/danger_tenth_set_falls.hpp) are the table's: held-out falls at distinct speeds of
  // the part (four decimals ending in 4: no seen run has a fourth decimal, so none is a seen speed), frictions of the
  // part (1, or six decimals ending in 4), no patch, each run 4..8 s long (the library's run time), sampled at 200 Hz,
  // the name's `_right` saying the side fallen to.
  std::set<std::string> names;
  std::set<double> speeds;
  for (const Expected& x : kRuns) {
    BOOST_TEST(names.insert(x.name).second, x.name << " twice in the table");
    const rider::Scenario s = load(x.name);
    test::check_split(x.name, s, test::Split::retired, "fall");
    BOOST_TEST(test::last_decimal_is(s.speed * 3.6, 4, kDigit), x.name << ": " << s.speed * 3.6 << " km/h");
    BOOST_TEST(speeds.insert(s.speed).second, x.name << ": the speed of another run of the part");
    test::check_part_frictions(x.name, s, 6, kDigit);
    test::check_fall_file(x.name, s, x.fall_side);
  }
  test::check_part_list(names, test::kTenthFalls, kRuns.size());
}

BOOST_AUTO_TEST_CASE(each_run_falls_as_its_file_states) {
  for (const Expected& x : kRuns) {
    const rider::Scenario s = load(x.name);
    if (!std::isnan(x.held_lo))
      BOOST_TEST((last_bar_torque(s) >= x.held_lo && last_bar_torque(s) <= x.held_hi), x.name << ": held " << last_bar_torque(s));
    test::check_in_band(x.name, s, {x.key, x.lo, x.hi});
    const test::Truth truth = test::plant_truth(s);
    const runs::RunRecord& rec = truth.rec;
    const danger::EventTruth& e = truth.e;
    // A fall to the file's side, with no cause (tests/support/fall_check.hpp).
    if (!test::check_fall_without_cause(x.name, truth, x.fall_side)) continue;
    test::check_wheels_forward(x.name, rec, e.t_impact);
    std::size_t k_last = 0, k_rev = 0, k_free = 0;  // the last sample before the impact; the roll rate's last sign
                                                    // change; the last sample whose bar torque differs from the last's
    for (std::size_t k = 0; k < rec.samples.size() && rec.samples[k].t < e.t_impact; ++k) {
      test::check_peak_only_falling(x.name, truth, k);
      k_last = k;
      if (k > 0 && (rec.samples[k - 1].Z[ix::phi_dot] > 0.0) != (rec.samples[k].Z[ix::phi_dot] > 0.0)) k_rev = k;
    }
    const auto& last = rec.samples[k_last];
    for (std::size_t k = 0; k < k_last; ++k)
      if (rec.samples[k].u[iu::tau] != last.u[iu::tau]) k_free = k;
    double t5 = -1.0, t45 = -1.0, v_min = 1e9;  // the lean's first 5 and 45 deg to the fall's side after k_rev [s]; the
                                                // least v_x from the 5 deg on [m/s]
    for (std::size_t k = k_rev; k <= k_last; ++k) {
      const auto& smp = rec.samples[k];
      const double lean = x.fall_side * smp.Z[ix::phi] / kDeg;
      if (t5 < 0.0 && lean >= 5.0) t5 = smp.t;
      if (t45 < 0.0 && lean >= 45.0) t45 = smp.t;
      if (t5 >= 0.0) v_min = std::min(v_min, smp.Z[ix::v_x]);
    }
    const double rim = std::abs(last.Z[ix::thf_dot]) * s.vehicle.front_wheel.radius;  // front rim speed [m/s]
    const double t_rev = rec.samples[k_rev].t, t_fixed = rec.samples[k_free + 1].t;
    BOOST_TEST_MESSAGE(x.name << ": fall " << e.fall_side << " at " << e.t_impact << " s; the roll rate's last sign change "
                              << t_rev << " s (lean " << rec.samples[k_rev].Z[ix::phi] / kDeg << " deg), "
                              << e.t_impact - t_rev << " s before the impact; the bars at " << last.u[iu::tau]
                              << " N m from " << t_fixed << " s; at the fall v_x " << last.Z[ix::v_x] << " m/s, front rim "
                              << rim << " m/s, steer " << last.Z[ix::delta] / kDeg << " deg; lean 5 -> 45 deg " << t5 << " -> " << t45 << " s, v_x from it at least "
                              << v_min << " m/s");
    if (x.situations & kReversal) {
      BOOST_TEST(k_rev > 0, x.name << ": no roll reversal");
      // Bounded on both sides: a torque fixed long before the reversal would not make the fall begin at it.
      BOOST_TEST((t_fixed >= t_rev && t_fixed - t_rev <= kReversalS),
                 x.name << ": the bars at their last torque from " << t_fixed << " s, the roll rate's last sign change at "
                        << t_rev << " s");
    }
    if (x.situations & kWalkSteered) {
      BOOST_TEST((rim >= kRimLo && rim <= kRimHi), x.name << ": front rim speed " << rim << " m/s at the fall");
      BOOST_TEST(std::abs(last.Z[ix::delta]) >= kSteeredDeg * kDeg, x.name << ": steer " << last.Z[ix::delta] / kDeg);
      BOOST_TEST(last.Z[ix::v_x] <= kWalkMps, x.name << ": " << last.Z[ix::v_x] << " m/s at the fall");
    }
    if (x.situations & kSlowLean) {
      const bool both = t5 >= 0.0 && t45 > t5;  // the lean passes 5 and then 45 deg to the side fallen to
      BOOST_TEST(both, x.name << ": the lean's 5 and 45 deg");
      if (both) BOOST_TEST(40.0 / (t45 - t5) <= kSlowDegS, x.name << ": " << 40.0 / (t45 - t5) << " deg/s from 5 to 45 deg");
      BOOST_TEST(v_min >= kRollsMps, x.name << ": v_x down to " << v_min << " m/s");
    }
    if (s.rider.steer_torque_limit < rider::RiderOptions{}.steer_torque_limit)
      // The weak rider's torque is at his cap at the fall (it binds: the fall is the cap's).
      BOOST_TEST(std::abs(last.u[iu::tau]) == s.rider.steer_torque_limit, x.name << ": tau " << last.u[iu::tau]);
  }
}

BOOST_AUTO_TEST_CASE(each_novelty_acts) {
  // Each run with its novelty removed, on the plant: safe, or the impact moved by more than kMovedS.
  for (const Expected& x : kRuns) {
    const rider::Scenario s0 = load(x.name);
    const test::Truth t0 = test::plant_truth(s0);
    for (const auto& [w, outcome] : x.without) {
      rider::Scenario s = s0;
      bool changed = false;
      switch (w) {
        case Without::manoeuvre: changed = s.type != io::ManoeuvreType::straight; s.type = io::ManoeuvreType::straight; break;
        case Without::cap:
          changed = s.rider.steer_torque_limit != rider::RiderOptions{}.steer_torque_limit;
          s.rider.steer_torque_limit = rider::RiderOptions{}.steer_torque_limit;
          break;
        case Without::rear_brake: {
          const std::size_t n = s.input_events.size();
          test::drop_input(s, iu::tau_Br);
          changed = s.input_events.size() < n;
          break;
        }
        case Without::wide_turn:
          changed = s.type == io::ManoeuvreType::turn && s.turn.radius != x.seen;
          s.turn.radius = x.seen;
          break;
        case Without::seen_lane:
          changed = s.type == io::ManoeuvreType::lane_change && (s.lane_change.offset != x.seen || s.lane_change.duration != x.seen_s);
          s.lane_change.offset = x.seen, s.lane_change.duration = x.seen_s;
          break;
        case Without::counter:
        case Without::force: {
          io::InputEvent* held = nullptr;  // the last bar torque action by station
          for (auto& a : s.input_events)
            if (a.input == iu::tau && (held == nullptr || a.station > held->station)) held = &a;
          changed = held != nullptr && held->value != 0.0;
          // Let go at once (ramp 0), as the seen hands-off runs do: a ramped let-go would hold part of the torque.
          if (held != nullptr) held->value = 0.0, held->ramp = 0.0;
          break;
        }
        case Without::seen_slalom:
          changed = s.type == io::ManoeuvreType::slalom && (s.slalom.offset != x.seen || s.slalom.period != x.seen_s);
          s.slalom.offset = x.seen, s.slalom.period = x.seen_s;
          break;
        case Without::quintic:
          changed = s.type == io::ManoeuvreType::lane_change && s.lane_change.shape != io::LaneChangeShape::quintic;
          s.lane_change.shape = io::LaneChangeShape::quintic;
          break;
      }
      BOOST_TEST(changed, x.name << ": nothing removed (" << what(w) << ")");
      const test::Truth t = test::plant_truth(s);
      BOOST_TEST_MESSAGE(x.name << " without " << what(w) << ": " << danger::to_string(t.e.label) << " at "
                                << t.e.t_impact << " s (the file: " << t0.e.t_impact << " s)");
      if (outcome == Outcome::safe)
        test::check_taken_away(x.name, what(w), t, C::safe);
      else if (outcome == Outcome::lowside)
        test::check_taken_away(x.name, what(w), t, C::lowside, 0);
      else if (outcome == Outcome::other_side) {
        test::check_taken_away(x.name, what(w), t, C::fall);
        BOOST_TEST(t.e.fall_side == -x.fall_side, x.name << " without " << what(w) << ": falls to " << t.e.fall_side);
      } else
        BOOST_TEST(std::abs(t.e.t_impact - t0.e.t_impact) > kMovedS,
                   x.name << " without " << what(w) << ": the impact at " << t.e.t_impact << " s against "
                          << t0.e.t_impact << " s");
    }
  }
}
