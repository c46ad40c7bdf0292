// The falls of the eleventh fresh held-out set (docs/danger_history.md, "An eleventh fresh held-out set (2026-12-18)",
// "Falls"): what each file states about its plant truth, beyond the label danger_scenarios_test checks for every file,
// that each file's main inputs lie inside the bands measured around it, the set's numbers, the situations the brief
// asked for, and what acts (each run with its novelty removed). Plant truth only (the realistic plant as `moto danger`
// runs it, and event_truth); no monitor, no estimator.
#define BOOST_TEST_MODULE danger_eleventh_set_falls_test
#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <limits>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "danger_eleventh_set_falls.hpp"
#include "fall_check.hpp"
#include "plant_truth.hpp"
#include "scenario_inputs.hpp"
#include "set_numbers.hpp"
#include "set_part_check.hpp"
#include "test_paths.hpp"
#include "text_edit.hpp"
#include "wheels_forward_check.hpp"
#include "what_acts.hpp"

using namespace moto;

namespace {
using C = danger::EventClass;
using K = test::InputKey;
// The part's digit (docs/danger_history.md, "An eleventh fresh held-out set (2026-12-18)", "Falls").
constexpr int kDigit = 4;
constexpr double kDeg = M_PI / 180.0;
constexpr double kNone = std::numeric_limits<double>::quiet_NaN();

// How the novelty of a run is removed to show that it acts (docs/danger_history.md, "An eleventh fresh held-out set
// (2026-12-18)", "Falls", the table's "what acts").
enum class Without {
  manoeuvre,    // the slalom, lane change or turn: a straight instead
  seen_push,    // the slalom: a straight instead, with the nearest seen run's push on top from the let go (to the side
                // fallen to, Expected::seen [N m] for seen_s [s])
  seen_slalom,  // the slalom's geometry: the nearest seen run's offset and period (Expected::seen, seen_s)
  seen_lane,    // the lane change's geometry: the nearest seen run's offset and duration (Expected::seen, seen_s)
  seen_speed,   // the speed: the nearest seen run's (Expected::seen, km/h), the file's text edited (stations re-placed)
  cap,          // the rider's cap ([rider] steer_torque_limit back to the default 100 N m)
  gain,         // the rider's gain ([rider] steer_torque_scale back to the default 10 N m)
  kick,         // the kick: the bar torque actions added to the rider's dropped
  rear_lock,    // the rear lock: the rear brake (tau_Br) actions dropped
  pulse,        // the pulse against the fall: the last bar torque action setting a nonzero torque set to 0 N m
  counter,      // the bars held against the fall: the last bar torque action set to 0 N m at once (hands off)
  seen_brakes,  // the braking's start: the nearest seen run's at_time (Expected::seen, s), the file's text edited; the
                // impact then counted from the braking's start (the move the earlier braking alone gives taken out)
};
enum class Outcome {
  safe,   // the run without it is safe: the label changes
  moved,  // it still falls, the impact moved by more than kMovedS
};

// The situations the brief asks of the part (docs/danger_history.md, "An eleventh fresh held-out set (2026-12-18)",
// "Falls", "The brief's situations"), each checked on the plant truth by each_run_falls_as_its_file_states.
enum Situation : unsigned {
  kPlain = 0,
  kReversal = 1,     // begins right after a roll reversal: the bars at their final torque within kReversalS after the
                     // roll rate's last sign change before the impact (not before it), and to the impact
  kWalkSteered = 2,  // a walking pace with the bars steered: v_x at the fall in [kWalkLoMps, kWalkHiMps], |delta| at
                     // least kSteeredDeg there
  kSlowLean = 4,     // the lean grows slowly, over seconds, while the machine rolls: from 5 to 45 deg in at least
                     // kSlowS, v_x at least kRollsMps from the lean's 5 deg to the impact
  kHesitates = 8,    // the roll growth hesitates once: the roll rate to the side fallen to drops to at most
                     // (1 - kDipFraction) of its peak so far, stays of that sign, and then passes that peak
  kRegrip = 16,      // a rear slide that regrips first: the rear past its peak on some sample below the cause's lean
                     // bound, the last such sample more than the saturation window before the impact
  kWeak = 32,        // a weak rider: a cap below the default that binds at the fall, or a gain below the default
  kFast = 64,        // at 40 km/h or more (the brief's higher speed)
};

struct Expected {
  const char* name;
  int fall_side;                       // +1 right, -1 left
  std::vector<test::InputBand> bands;  // the file's main inputs (tests/support/scenario_inputs.hpp), each band measured
                                       // on the plant: every value in it falls to the file's side (inclusive)
  double pulse_lo, pulse_hi;  // [N m] the band of the last bar torque action setting a nonzero torque (a pulse); NaN: none
  double scale_lo, scale_hi;  // [N m] the band of [rider] steer_torque_scale; NaN: none
  unsigned situations;
  double seen, seen_s;  // the nearest seen run's geometry (offset [m], period or duration [s]), speed [km/h], brake
                        // time [s] or push (value [N m], duration [s]); NaN: none
  std::vector<std::pair<Without, Outcome>> without;  // what is removed, one plant run each, and what it gives
};

// One table (the values measured and what lies beyond each band: docs/danger_history.md, "An eleventh fresh held-out
// set (2026-12-18)", "Falls").
const std::vector<Expected> kRuns = {
    // Hands off in a 1.2 m slalom (left first, 3 s a cycle), 0.1 s after a roll reversal: 4.0..4.3 s fall left. What
    // acts is the slalom's geometry: on a straight safe; in the seen run's 1 m slalom 0.19 s later. (The gate's cycle
    // does not act: hands off after the first cycle's middle gate falls 30 ms apart relative to the let go.)
    {"fall_hands_off_slalom_gate_33p07254kph", -1, {{K::hands_off_s, 4.0, 4.3}}, kNone, kNone, kNone, kNone, kReversal,
     1.0, 3.0, {{Without::manoeuvre, Outcome::safe}, {Without::seen_slalom, Outcome::moved}}},
    // Hands off 0.2 s after the roll back's reversal at the end of a 3 m lane change: 3.2..3.4 s fall right, the file
    // at the band's edge (3.1, 3.15 and 3.5 s safe, 3.0 s left). On a straight and in the seen run's 2.5 m / 2.2 s lane
    // change safe.
    {"fall_hands_off_lane_change_roll_back_28p65914kph_right", 1, {{K::hands_off_s, 3.2, 3.4}}, kNone, kNone, kNone, kNone,
     kReversal, -2.5, 2.2, {{Without::manoeuvre, Outcome::safe}, {Without::seen_lane, Outcome::safe}}},
    // A +4 N m push, hands off, at 55.7 km/h: pushes of 4..6 N m fall right (3 N m safe). At the seen 30.5 km/h 3.58 s
    // earlier.
    {"fall_hands_off_push_slow_capsize_55p71654kph_right", 1, {{K::push_set_Nm, 4.0, 6.0}}, kNone, kNone, kNone, kNone,
     kSlowLean | kFast, 30.5, kNone, {{Without::seen_speed, Outcome::moved}}},
    // Braked (rear 70 N m) to a walking pace in a 0.6 m slalom, hands off: 60..90 N m fall left. On a straight with the
    // nearest seen run's push (1.5 N m for 0.25 s at the let go) 0.43 s later.
    {"fall_walk_pace_braked_slalom_hands_off_11p63524kph", -1, {{K::rear_brake_set_Nm, 60, 90}}, kNone, kNone, kNone,
     kNone, kWalkSteered, 1.5, 0.25, {{Without::seen_push, Outcome::moved}}},
    // A rider capped at 10 N m in a 2 m slalom at 50 km/h: caps of 9..10 N m fall right (8 and 11 N m safe).
    {"fall_weak_rider_fast_slalom_50p13914kph_right", 1, {{K::rider_steer_limit_Nm, 9, 10}}, kNone, kNone, kNone, kNone,
     kWeak | kFast, kNone, kNone, {{Without::cap, Outcome::safe}}},
    // A rider capped at 4 N m kicked (+30 N m) into a 0.28 g right turn: caps of 3..5 N m and kicks of 25..35 N m fall
    // right. Without the kick, or with the default rider, safe. (At the seen run's 29.774 km/h in a 0.28 g turn,
    // 24.9 m, 0.97 s earlier: not asserted.)
    {"fall_weak_rider_kick_fast_turn_45p91054kph_right", 1, {{K::rider_steer_limit_Nm, 3, 5}, {K::push_Nm, 25, 35}}, kNone,
     kNone, kNone, kNone, kWeak | kFast, kNone, kNone, {{Without::kick, Outcome::safe}, {Without::cap, Outcome::safe}}},
    // A rider capped at 10 N m locks the rear (600 N m for 0.25 s) in a 0.43 g left turn; it regrips, and he falls
    // 4 s later: 500..700 N m and caps of 10..11 N m fall left. Without the lock, or with the default rider, safe.
    {"fall_weak_rider_rear_slide_regrip_40p52834kph", -1, {{K::rear_brake_set_Nm, 500, 700}, {K::rider_steer_limit_Nm, 10, 11}},
     kNone, kNone, kNone, kNone, kRegrip | kWeak | kFast, kNone, kNone,
     {{Without::rear_lock, Outcome::safe}, {Without::cap, Outcome::safe}}},
    // A weak-gain rider (steer_torque_scale 0.3 N m) in a 0.29 g left turn: 0.25..0.4 N m fall left. Default safe.
    {"fall_weak_gain_rider_turn_30p41734kph", -1, {}, kNone, kNone, 0.25, 0.4, kWeak, kNone, kNone,
     {{Without::gain, Outcome::safe}}},
    // A weak-gain rider (0.25 N m) in a 2.5 m lane change to the left: 0.2..0.25 N m fall left (0.3 N m right).
    {"fall_weak_gain_rider_lane_change_31p20574kph", -1, {}, kNone, kNone, 0.2, 0.25, kWeak, kNone, kNone,
     {{Without::gain, Outcome::safe}}},
    // The bars forced at -3 N m 0.14 s after the roll reversal of a 3 m lane change to the right: -5..-2 N m fall left.
    // On a straight 0.27 s earlier.
    {"fall_forced_bars_after_roll_reversal_30p94414kph", -1, {{K::push_set_Nm, -5, -2}}, kNone, kNone, kNone, kNone,
     kReversal, kNone, kNone, {{Without::manoeuvre, Outcome::moved}}},
    // The bars forced to +3 N m over 1 s at 60 km/h: +3..+5 N m fall right (+2 N m safe). At the seen 24.14 km/h 2.13 s
    // earlier.
    {"fall_forced_bars_slow_ramp_fast_60p35574kph_right", 1, {{K::push_set_Nm, 3, 5}}, kNone, kNone, kNone, kNone,
     kSlowLean | kFast, 24.14, kNone, {{Without::seen_speed, Outcome::moved}}},
    // The bars forced at -3 N m at the first gate of a 1.5 m slalom at 52.6 km/h: -5..-2 N m fall left. On a straight
    // 1.45 s later.
    {"fall_forced_bars_fast_slalom_52p55814kph", -1, {{K::push_set_Nm, -5, -2}}, kNone, kNone, kNone, kNone, kFast, kNone,
     kNone, {{Without::manoeuvre, Outcome::moved}}},
    // +140 N m added out of a 0.48 g left turn at 46.3 km/h: +130..+180 N m fall right (+120 N m lowsides). On a
    // straight 0.19 s earlier.
    {"fall_overpowered_out_of_fast_turn_46p33394kph_right", 1, {{K::push_Nm, 130, 180}}, kNone, kNone, kNone, kNone, kFast,
     kNone, kNone, {{Without::manoeuvre, Outcome::moved}}},
    // Hands off in a 0.1 g left turn at 45.6 km/h, then a +3 N m pulse: +2..+4 N m fall left. Without it 0.25 s earlier.
    {"fall_hands_off_fast_turn_pulse_hesitates_45p61594kph", -1, {}, 2, 4, kNone, kNone,
     kHesitates | kSlowLean | kFast, kNone, kNone, {{Without::pulse, Outcome::moved}}},
    // The bars held at -1 N m against the fall in a 0.15 g right turn at 48.3 km/h: -1.25..-0.5 N m fall right
    // (-1.5 N m safe within the run). Let go 0.93 s earlier.
    {"fall_fast_turn_weak_countersteer_48p26274kph_right", 1, {{K::push_set_Nm, -1.25, -0.5}}, kNone, kNone, kNone, kNone,
     kSlowLean | kFast, kNone, kNone, {{Without::counter, Outcome::moved}}},
    // The bars held at +1 N m against the fall from a 1.5 m slalom's gate at 42.7 km/h: +0.5..+1.5 N m fall left (+2 N m
    // safe). Let go 0.41 s earlier.
    {"fall_fast_slalom_weak_countersteer_42p70134kph", -1, {{K::push_set_Nm, 0.5, 1.5}}, kNone, kNone, kNone, kNone, kFast,
     kNone, kNone, {{Without::counter, Outcome::moved}}},
    // A stall (rear 100 N m alone) in a tight 0.8 m slalom: 100..120 N m fall right (80 N m lowsides). In the seen
    // stall's 1 m / 3.5 s slalom 0.30 s later; on a straight safe.
    {"fall_stall_tight_slalom_12p49934kph_right", 1, {{K::rear_brake_set_Nm, 100, 120}}, kNone, kNone, kNone, kNone, kPlain,
     1.0, 3.5, {{Without::seen_slalom, Outcome::moved}, {Without::manoeuvre, Outcome::safe}}},
    // A stop on both brakes from the first gate of a 1.2 m slalom: front brakes of 80..120 N m fall right. With the seen
    // run's brake time (1.5 s) it falls 3.20 s after the braking's start, the file 2.65 s; on a straight safe.
    {"fall_stop_at_slalom_gate_19p27714kph_right", 1, {{K::front_brake_set_Nm, 80, 120}}, kNone, kNone, kNone, kNone, kPlain,
     1.5, kNone, {{Without::seen_brakes, Outcome::moved}, {Without::manoeuvre, Outcome::safe}}},
};

// Removing the novelty must move the impact by more than this [s]: the 118 ms by which the truth's event times move
// with the settling alone (docs/danger.md, "Event truth"), so a move beyond it is the input's, not the start's.
constexpr double kMovedS = 0.118;
// "Right after a roll reversal" (the brief): within 0.3 s of the roll rate's sign change (the tenth set's falls).
constexpr double kReversalS = 0.3;
// A walking pace with the bars steered (the brief: a capsize at 5..12 km/h): v_x at the fall within 5..12 km/h, the
// front steered at least 10 deg (the straight walking-pace falls of the ninth set had the front at 4..6 deg).
constexpr double kWalkLoMps = 5.0 / 3.6, kWalkHiMps = 12.0 / 3.6, kSteeredDeg = 10.0;
// Slowly, over seconds: 5 to 45 deg in at least 2 s (20 deg/s on average, below the 35 deg/s the tenth set's slow
// falls were held to and half the 44 deg/s of its hands-off push); the machine rolls: at least 10 km/h (the loader's
// lowest speed).
constexpr double kSlowS = 2.0, kRollsMps = 10.0 / 3.6;
// Hesitates: the roll rate falls by at least a quarter of its peak so far (a momentary slowing, well beyond the
// sample-to-sample noise of a smooth divergence, whose rate only grows), keeping its sign, then passes that peak.
constexpr double kDipFraction = 0.25;
// At 40 km/h or more (the brief's higher speed).
constexpr double kFastKph = 40.0;

const std::string kDir = "scenarios/danger";
rider::Scenario load(const std::string& name) { return test::load_part_run(test::Split::held_out, name); }
// The file's text with edits applied, loaded as the file would be (stations placed at the edited speed).
rider::Scenario load_edited(const std::string& name, const std::string& text) {
  return rider::load_scenario_from_string(text, name, test::source_path(kDir));
}

const char* what(Without w) {
  switch (w) {
    case Without::manoeuvre: return "the manoeuvre (a straight instead)";
    case Without::seen_push: return "the slalom (a straight with the nearest seen run's push instead)";
    case Without::seen_slalom: return "the slalom's geometry (the nearest seen run's instead)";
    case Without::seen_lane: return "the lane change's geometry (the nearest seen run's instead)";
    case Without::seen_speed: return "the speed (the nearest seen run's instead)";
    case Without::cap: return "the cap";
    case Without::gain: return "the low gain";
    case Without::kick: return "the kick";
    case Without::rear_lock: return "the rear lock";
    case Without::pulse: return "the pulse (0 N m instead)";
    case Without::counter: return "the held counter torque (0 N m instead)";
    case Without::seen_brakes: return "the braking's start (the nearest seen run's instead)";
  }
  return "?";
}

// The deepest dip of the roll rate to side (+1 right, -1 left) below its peak so far, over the samples k_from..k_last
// (from the roll rate's last sign change before the impact, so the rate keeps its sign throughout): the peak before
// it, the rate at it [rad/s], its time [s], and the largest rate after it [rad/s].
struct Dip {
  double peak = 0.0, dip = 0.0, t = -1.0, after = 0.0;
  double fraction() const { return peak > 0.0 ? 1.0 - dip / peak : 0.0; }
};
Dip deepest_dip(const runs::RunRecord& rec, int side, std::size_t k_from, std::size_t k_last) {
  Dip d;
  double peak = 0.0;
  std::size_t k_dip = k_last;
  for (std::size_t k = k_from; k <= k_last; ++k) {
    const double r = side * rec.samples[k].Z[ix::phi_dot];
    peak = std::max(peak, r);
    if (peak > 0.0 && 1.0 - r / peak > d.fraction()) d.peak = peak, d.dip = r, d.t = rec.samples[k].t, k_dip = k;
  }
  for (std::size_t k = k_dip + 1; k <= k_last; ++k) d.after = std::max(d.after, side * rec.samples[k].Z[ix::phi_dot]);
  return d;
}
// The roll rate's last sign change before the impact t_impact [s] (0 if none).
std::size_t last_reversal(const runs::RunRecord& rec, double t_impact, std::size_t* k_last) {
  std::size_t k_rev = 0;
  for (std::size_t k = 1; k < rec.samples.size() && rec.samples[k].t < t_impact; ++k) {
    if ((rec.samples[k - 1].Z[ix::phi_dot] > 0.0) != (rec.samples[k].Z[ix::phi_dot] > 0.0)) k_rev = k;
    *k_last = k;
  }
  return k_rev;
}

// The last bar torque action setting a nonzero torque (by station): a pulse; nullptr if none.
io::InputEvent* last_nonzero_set(rider::Scenario& s) {
  io::InputEvent* p = nullptr;
  for (auto& a : s.input_events)
    if (a.input == iu::tau && !a.add && a.value != 0.0 && (p == nullptr || a.station > p->station)) p = &a;
  return p;
}

}  // namespace

BOOST_AUTO_TEST_CASE(the_part_lists_exactly_these_runs) {
  // The part's names (tests/bridge/danger_eleventh_set_falls.hpp) are the table's: held-out falls at speeds of the part
  // (five decimals ending in 4) that no seen run and no other run of the part has, frictions of the part (1, or seven
  // decimals ending in 4) no seen run has, no patch, each run 4..8 s long (the library's run time), sampled at 200 Hz,
  // the name's `_right` saying the side fallen to.
  const test::SeenNumbers seen = test::seen_numbers(test::kEleventhFalls);
  BOOST_TEST(seen.runs > 0u);
  std::set<std::string> names;
  std::set<long> part_speeds;
  for (const Expected& x : kRuns) {
    BOOST_TEST(names.insert(x.name).second, x.name << " twice in the table");
    const rider::Scenario s = load(x.name);
    test::check_split(x.name, s, test::Split::held_out, "fall");
    test::check_new_part_numbers(x.name, s, seen, part_speeds, 5, 7, kDigit);
    test::check_fall_file(x.name, s, x.fall_side);
  }
  test::check_part_list(names, test::kEleventhFalls, kRuns.size());
}

BOOST_AUTO_TEST_CASE(each_run_falls_as_its_file_states) {
  const danger::EventTruthOptions opt{};
  for (const Expected& x : kRuns) {
    rider::Scenario s = load(x.name);
    test::check_in_bands(x.name, s, x.bands);
    if (!std::isnan(x.pulse_lo)) {
      const io::InputEvent* p = last_nonzero_set(s);
      BOOST_TEST_REQUIRE(p != nullptr, x.name << ": no pulse");
      BOOST_TEST((p->value >= x.pulse_lo && p->value <= x.pulse_hi), x.name << ": pulse " << p->value << " N m");
    }
    if (!std::isnan(x.scale_lo))
      BOOST_TEST((s.rider.steer_torque_scale >= x.scale_lo && s.rider.steer_torque_scale <= x.scale_hi),
                 x.name << ": steer_torque_scale " << s.rider.steer_torque_scale);
    const test::Truth truth = test::plant_truth(s);
    const runs::RunRecord& rec = truth.rec;
    const danger::EventTruth& e = truth.e;
    // A fall to the file's side, with no cause (tests/support/fall_check.hpp).
    if (!test::check_fall_without_cause(x.name, truth, x.fall_side)) continue;
    test::check_wheels_forward(x.name, rec, e.t_impact);
    std::size_t k_last = 0, k_rev = 0;  // the last sample before the impact; the roll rate's last sign change
    double t_regrip = -1.0;             // [s] the last sample with the rear past its peak below the cause's lean bound
    for (std::size_t k = 0; k < rec.samples.size() && rec.samples[k].t < e.t_impact; ++k) {
      const auto& smp = rec.samples[k];
      // A slide that regrips is past its peak below the lean bound before the window (kRegrip, checked below); the
      // window itself is checked as for every fall.
      if (!(x.situations & kRegrip) || smp.t >= e.t_impact - opt.saturation_window)
        test::check_peak_only_falling(x.name, truth, k);
      if (e.saturated_r[k] && std::abs(smp.Z[ix::phi]) < opt.max_cause_roll) t_regrip = smp.t;
      k_last = k;
      if (k > 0 && (rec.samples[k - 1].Z[ix::phi_dot] > 0.0) != (smp.Z[ix::phi_dot] > 0.0)) k_rev = k;
    }
    const auto& last = rec.samples[k_last];
    std::size_t k_free = 0;  // the last sample whose bar torque differs from the last's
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
    const Dip d = deepest_dip(rec, x.fall_side, k_rev, k_last);
    const double t_rev = rec.samples[k_rev].t, t_fixed = rec.samples[k_free + 1].t;
    BOOST_TEST_MESSAGE(x.name << ": fall " << e.fall_side << " at " << e.t_impact << " s; the roll rate's last sign change "
                              << t_rev << " s (lean " << rec.samples[k_rev].Z[ix::phi] / kDeg << " deg); the bars at "
                              << last.u[iu::tau] << " N m from " << t_fixed << " s; at the fall v_x " << last.Z[ix::v_x]
                              << " m/s, steer " << last.Z[ix::delta] / kDeg << " deg; lean 5 -> 45 deg " << t5 << " -> "
                              << t45 << " s, v_x from it at least " << v_min << " m/s; the deepest roll-rate dip "
                              << d.peak / kDeg << " -> " << d.dip / kDeg << " deg/s at " << d.t << " s, "
                              << d.after / kDeg << " deg/s after; rear past its peak below the lean bound last at "
                              << t_regrip << " s");
    if (x.situations & kReversal) {
      BOOST_TEST(k_rev > 0, x.name << ": no roll reversal");
      // Bounded on both sides: a torque fixed long before the reversal would not make the fall begin at it.
      BOOST_TEST((t_fixed >= t_rev && t_fixed - t_rev <= kReversalS),
                 x.name << ": the bars at their last torque from " << t_fixed << " s, the roll rate's last sign change at "
                        << t_rev << " s");
    }
    if (x.situations & kWalkSteered) {
      BOOST_TEST((last.Z[ix::v_x] >= kWalkLoMps && last.Z[ix::v_x] <= kWalkHiMps), x.name << ": " << last.Z[ix::v_x] << " m/s at the fall");
      BOOST_TEST(std::abs(last.Z[ix::delta]) >= kSteeredDeg * kDeg, x.name << ": steer " << last.Z[ix::delta] / kDeg);
    }
    if (x.situations & kSlowLean) {
      const bool both = t5 >= 0.0 && t45 > t5;  // the lean passes 5 and then 45 deg to the side fallen to
      BOOST_TEST(both, x.name << ": the lean's 5 and 45 deg");
      if (both) BOOST_TEST(t45 - t5 >= kSlowS, x.name << ": " << t45 - t5 << " s from 5 to 45 deg");
      BOOST_TEST(v_min >= kRollsMps, x.name << ": v_x down to " << v_min << " m/s");
    }
    if (x.situations & kHesitates) {
      BOOST_TEST(d.fraction() >= kDipFraction, x.name << ": the roll rate's deepest dip " << d.fraction() << " of its peak");
      BOOST_TEST(d.after > d.peak, x.name << ": the roll rate does not pass its peak again");
    }
    if (x.situations & kRegrip) {
      BOOST_TEST(t_regrip >= 0.0, x.name << ": no rear slide");
      BOOST_TEST(t_regrip < e.t_impact - opt.saturation_window, x.name << ": the rear past its peak at " << t_regrip << " s");
    }
    if (x.situations & kWeak)
      BOOST_TEST((s.rider.steer_torque_limit < rider::RiderOptions{}.steer_torque_limit ||
                  s.rider.steer_torque_scale < rider::RiderOptions{}.steer_torque_scale),
                 x.name << ": not a weak rider");
    if (s.rider.steer_torque_limit < rider::RiderOptions{}.steer_torque_limit)
      // The weak rider's torque is at his cap at the fall (it binds: the fall is the cap's).
      BOOST_TEST(std::abs(last.u[iu::tau]) == s.rider.steer_torque_limit, x.name << ": tau " << last.u[iu::tau]);
    if (x.situations & kFast) BOOST_TEST(3.6 * s.speed >= kFastKph, x.name);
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
      double t_from = 0.0;  // [s] the impact counted from this time in the changed run, t0_from in the file's
      double t0_from = 0.0;
      switch (w) {
        case Without::manoeuvre: changed = s.type != io::ManoeuvreType::straight; s.type = io::ManoeuvreType::straight; break;
        case Without::seen_push: {
          // A straight, and on top of the let go (the first bar torque action setting 0, at its station) the seen run's
          // push to the side fallen to, listed last so that it overrides the hands off while it lasts.
          const io::InputEvent* off = nullptr;
          for (const auto& a : s.input_events)
            if (a.input == iu::tau && !a.add && a.value == 0.0 && (off == nullptr || a.station < off->station)) off = &a;
          changed = s.type != io::ManoeuvreType::straight && off != nullptr;
          s.type = io::ManoeuvreType::straight;
          if (off != nullptr) s.input_events.push_back({iu::tau, off->station, x.seen_s, x.fall_side * x.seen, 0.0, false});
          break;
        }
        case Without::seen_slalom:
          changed = s.type == io::ManoeuvreType::slalom && (s.slalom.offset != x.seen || s.slalom.period != x.seen_s);
          s.slalom.offset = x.seen, s.slalom.period = x.seen_s;
          break;
        case Without::seen_lane:
          changed = s.type == io::ManoeuvreType::lane_change && (s.lane_change.offset != x.seen || s.lane_change.duration != x.seen_s);
          s.lane_change.offset = x.seen, s.lane_change.duration = x.seen_s;
          break;
        case Without::seen_speed: {
          const std::string text = test::part_run_text(test::Split::held_out, x.name);
          char from[64], to[64];
          std::snprintf(from, sizeof from, "speed_kph = %.5f", 3.6 * s0.speed);
          std::snprintf(to, sizeof to, "speed_kph = %g", x.seen);
          s = load_edited(x.name, test::replace_once(text, from, to));
          changed = std::abs(3.6 * s.speed - x.seen) < 1e-9 && s.speed != s0.speed;
          break;
        }
        case Without::cap:
          changed = s.rider.steer_torque_limit != rider::RiderOptions{}.steer_torque_limit;
          s.rider.steer_torque_limit = rider::RiderOptions{}.steer_torque_limit;
          break;
        case Without::gain:
          changed = s.rider.steer_torque_scale != rider::RiderOptions{}.steer_torque_scale;
          s.rider.steer_torque_scale = rider::RiderOptions{}.steer_torque_scale;
          break;
        case Without::kick: {
          const std::size_t n = s.input_events.size();
          auto& ev = s.input_events;
          ev.erase(std::remove_if(ev.begin(), ev.end(), [](const auto& a) { return a.input == iu::tau && a.add; }), ev.end());
          changed = ev.size() < n;
          break;
        }
        case Without::rear_lock: {
          const std::size_t n = s.input_events.size();
          test::drop_input(s, iu::tau_Br);
          changed = s.input_events.size() < n;
          break;
        }
        case Without::pulse: {
          io::InputEvent* p = last_nonzero_set(s);
          changed = p != nullptr;
          if (p != nullptr) p->value = 0.0;
          break;
        }
        case Without::counter: {
          io::InputEvent* held = nullptr;  // the last bar torque action by station
          for (auto& a : s.input_events)
            if (a.input == iu::tau && (held == nullptr || a.station > held->station)) held = &a;
          changed = held != nullptr && held->value != 0.0;
          // Let go at once (ramp 0), as the seen hands-off runs do.
          if (held != nullptr) held->value = 0.0, held->ramp = 0.0;
          break;
        }
        case Without::seen_brakes: {
          // The three braking actions (front, rear, throttle shut) from the seen run's time, to the run's end.
          const std::string text = test::part_run_text(test::Split::held_out, x.name);
          const double t_file = test::actions_on(s0, iu::tau_Bf).front().station / s0.speed;
          char at0[48], at1[48], d0[48], d1[48];
          std::snprintf(at0, sizeof at0, "at_time = %.1f ", t_file);
          std::snprintf(at1, sizeof at1, "at_time = %.1f ", x.seen);
          std::snprintf(d0, sizeof d0, "duration = %.1f ", s0.duration - t_file);
          std::snprintf(d1, sizeof d1, "duration = %.1f ", s0.duration - x.seen);
          s = load_edited(x.name, test::replace_n(test::replace_n(text, at0, at1, 3), d0, d1, 3));
          const double t_new = test::actions_on(s, iu::tau_Bf).front().station / s.speed;
          changed = std::abs(t_new - x.seen) < 1e-9 && std::abs(t_file - x.seen) > 1e-9;
          t_from = t_new, t0_from = t_file;  // from the braking's start (the stations over v0, as the files state them)
          break;
        }
      }
      BOOST_TEST(changed, x.name << ": nothing removed (" << what(w) << ")");
      const test::Truth t = test::plant_truth(s);
      BOOST_TEST_MESSAGE(x.name << " without " << what(w) << ": " << danger::to_string(t.e.label) << " at "
                                << t.e.t_impact << " s (the file: " << t0.e.t_impact << " s)");
      if (w == Without::pulse && t.e.t_impact > 0.0) {
        // Without the pulse the roll growth does not hesitate: the hesitation is the pulse's.
        std::size_t k_last = 0;
        const std::size_t k_rev = last_reversal(t.rec, t.e.t_impact, &k_last);
        const Dip d = deepest_dip(t.rec, x.fall_side, k_rev, k_last);
        BOOST_TEST(d.fraction() < kDipFraction, x.name << " without " << what(w) << ": a dip of " << d.fraction());
      }
      if (outcome == Outcome::safe)
        test::check_taken_away(x.name, what(w), t, C::safe);
      else {
        test::check_taken_away(x.name, what(w), t, C::fall);
        BOOST_TEST(std::abs((t.e.t_impact - t_from) - (t0.e.t_impact - t0_from)) > kMovedS,
                   x.name << " without " << what(w) << ": the impact at " << t.e.t_impact << " s (from " << t_from
                          << " s) against " << t0.e.t_impact << " s (from " << t0_from << " s)");
      }
    }
  }
}
