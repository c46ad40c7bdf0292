// The second part of the falls of the eleventh fresh held-out set (docs/danger_history.md, "An eleventh fresh held-out
// set (2026-12-18)", "Falls, second part"): what each file states
// about its plant truth, beyond the label danger_scenarios_test checks for every file, that each file's main inputs lie
// inside the bands measured around them, the part's numbers, and what acts (each run with its novelty removed, and in
// its nearest seen run's form). Plant truth only (the realistic plant as `moto danger` runs it, and event_truth); no
// monitor, no estimator.
#define BOOST_TEST_MODULE danger_eleventh_set_falls2_test
#include <boost/test/unit_test.hpp>

#include <cmath>
#include <cstddef>
#include <limits>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "danger_eleventh_set_falls2.hpp"
#include "fall_check.hpp"
#include "plant_truth.hpp"
#include "scenario_inputs.hpp"
#include "set_numbers.hpp"
#include "set_part_check.hpp"
#include "what_acts.hpp"
#include "wheels_forward_check.hpp"

using namespace moto;

namespace {
using C = danger::EventClass;
using K = test::InputKey;
constexpr int kDigit = 4;  // the part's digit (the part's subsection): the last decimal 4, the one before it 0

// How the novelty of a run is taken away to show that it acts, or the run put in its nearest seen run's form
// (the part's subsection, its table's "what acts").
enum class Without {
  front_brake,  // the front brake pulse at 0 N m (the throttle still shut for it, the hands off kept)
  rear_instead, // the brake pulse on the rear instead of the front (the seen hands-off braking runs' brake)
  hold,         // the bars held: the held torque set to 0 N m at once (an instant hands off, the seen runs' kind)
  steady_hold,  // the hold started at kSteadyHoldS, in the steady turn after the entry (the seen weak counter-steer's)
};
enum class Outcome {
  moved,        // it still falls to the file's side, the impact moved by more than kMovedS
  other_side,   // it falls to the other side
  not_shifted,  // it falls to the file's side, the impact not the file's shifted by the hold's move (by more than kMovedS)
};

struct Expected {
  const char* name;
  int fall_side;       // +1 right, -1 left
  double t_impact;     // [s] the impact the file states (to 1 ms)
  std::vector<test::InputBand> bands;  // measured on the plant: every value in each falls to the file's side (inclusive)
  std::vector<std::pair<Without, Outcome>> without;  // one plant run each, and what it gives
};

// One table (the part's subsection gives the values measured inside and beyond each band).
const std::vector<Expected> kRuns = {
    // Hands off with a 150 N m front brake pulse in a steady 0.2 g left turn: falls to the outside. Front brakes of
    // 60..300 N m, the let-go at 2.4..3.6 s, 20.6..26.6 km/h all fall to the right (40 N m into the turn).
    {"fall_hands_off_front_brake_turn_22p61204kph_right", 1, 4.968,
     {{K::front_brake_set_Nm, 60, 300}, {K::hands_off_s, 2.4, 3.6}, {K::speed_kph, 20.61204, 26.61204}},
     {{Without::front_brake, Outcome::other_side}, {Without::rear_instead, Outcome::other_side}}},
    // The same with 300 N m in a 0.25 g right turn's clothoid entry: falls to the outside. 200..450 N m, the let-go
    // at 1.4..2.0 s, 31.3..35.3 km/h all fall to the left (150, 175 N m safe; 500 N m a rear lowside).
    {"fall_hands_off_front_brake_turn_entry_33p31204kph", -1, 4.982,
     {{K::front_brake_set_Nm, 200, 450}, {K::hands_off_s, 1.4, 2.0}, {K::speed_kph, 31.31204, 35.31204}},
     {{Without::front_brake, Outcome::other_side}, {Without::rear_instead, Outcome::other_side}}},
    // The same with 150 N m early in a 3 m lane change to the left: falls to the right at once. 75..250 N m, the
    // let-go at 1.3..1.9 s, 23.4..26.4 km/h all fall to the right (300 N m a front lowside). Without the brake 1.76 s
    // later; with the rear instead to the left.
    {"fall_hands_off_front_brake_lane_change_24p41204kph_right", 1, 3.023,
     {{K::front_brake_set_Nm, 75, 250}, {K::hands_off_s, 1.3, 1.9}, {K::speed_kph, 23.41204, 26.41204}},
     {{Without::front_brake, Outcome::moved}, {Without::rear_instead, Outcome::other_side}}},
    // The bars held at +2.5 N m into a tight right U-turn against its capsize to the outside: +0.5..+3 N m and
    // 13.2..15.2 km/h fall to the left (+3.5 N m to the right). Let go at once instead 0.44 s earlier.
    {"fall_u_turn_weak_countersteer_14p21204kph", -1, 4.300,
     {{K::push_set_Nm, 0.5, 3.0}, {K::speed_kph, 13.21204, 15.21204}},
     {{Without::hold, Outcome::moved}}},
    // The bars held at +0.75 N m against the fall into a 0.25 g left turn from 1.6 s, in its clothoid entry:
    // +0.25..+1 N m and 26.4..28.4 km/h fall to the left (+1.25 N m safe). Let go at once instead 0.79 s earlier; the
    // hold in the steady turn (from 3.0 s, 1.4 s later) moves the fall only 0.59 s.
    {"fall_turn_entry_weak_countersteer_27p41204kph", -1, 4.566,
     {{K::push_set_Nm, 0.25, 1.0}, {K::speed_kph, 26.41204, 28.41204}},
     {{Without::hold, Outcome::moved}, {Without::steady_hold, Outcome::not_shifted}}},
};

// Removing the novelty must move the impact by more than this [s]: the 118 ms by which the truth's event times move
// with the settling alone (docs/danger.md, "Event truth"), so a move beyond it is the input's, not the start's.
constexpr double kMovedS = 0.118;
// The stated impact: written to 1 ms (0.5 ms of rounding), and one 5 ms sample of the 200 Hz record, by which another
// build's floating-point rounding could move the sample at which the roll passes the fall limit.
constexpr double kImpactTolS = 0.0005 + 0.005;
// The seen weak counter-steer's hold time in a turn [s] (fall_turn_weak_countersteer_24p7334kph: from 3.0 s, after its
// entry), for Without::steady_hold.
constexpr double kSteadyHoldS = 3.0;
// Slack of the bands [s, km/h]: the loader stores a station v0 at_time and the speed in m/s; hands_off_s and speed_kph
// read them back to about 1e-14 of their value (set_part_check.hpp, check_in_band).
constexpr double kBandSlack = 1e-9;

rider::Scenario load(const std::string& name) { return test::load_part_run(test::Split::held_out, name); }

// The part's number format (the part's subsection): `places` decimals, the last one the part's digit, the one
// before it 0 (37.12304 km/h; a friction 0.9500004).
bool part_number(double x, int places) {
  return test::last_decimal_is(x, places, kDigit) && std::lround(x * std::pow(10.0, places)) / 10 % 10 == 0;
}

const char* what(Without w) {
  switch (w) {
    case Without::front_brake: return "the front brake (0 N m)";
    case Without::rear_instead: return "the front brake (the rear instead)";
    case Without::hold: return "the held torque (0 N m at once)";
    case Without::steady_hold: return "the hold in the entry (from 3.0 s instead)";
  }
  return "?";
}

// The file's bar torque action (the hands off or the hold: each file has one, to the run's end).
io::InputEvent* bar_action(rider::Scenario& s) {
  for (auto& a : s.input_events)
    if (a.input == iu::tau) return &a;
  return nullptr;
}

}  // namespace

BOOST_AUTO_TEST_CASE(the_part_lists_exactly_these_runs) {
  // The part's names (tests/bridge/danger_eleventh_set_falls2.hpp) are the table's: held-out falls at distinct speeds of
  // the part's format, new against every seen run's speed (and friction, none here), no patch, 4..8 s at 200 Hz, the
  // name's `_right` saying the side fallen to, one bar torque action (the hands off or the hold, listed first, to the
  // run's end: no gap in which the rider's torque would act).
  const test::SeenNumbers seen = test::seen_numbers(test::kEleventhFalls2);
  // Every seen run read: the library's 193 tuning and 99 tenth-set runs and the 401 retired (docs/danger.md), and the
  // other eleventh-set parts once joined.
  BOOST_TEST(seen.runs >= 693u, "the seen runs read: " << seen.runs);
  std::set<long> part_speeds;
  for (const Expected& x : kRuns) {
    rider::Scenario s = load(x.name);
    test::check_split(x.name, s, test::Split::held_out, "fall");
    test::check_new_numbers(x.name, s, seen, part_speeds, [](double kph) { return part_number(kph, 5); },
                            [](double mu) { return part_number(mu, 7); });
    test::check_part_frictions(x.name, s, 7, kDigit);
    test::check_fall_file(x.name, s, x.fall_side);
    const auto bars = test::actions_on(s, iu::tau);
    BOOST_TEST_REQUIRE(bars.size() == 1u, x.name << ": bar torque actions");
    BOOST_TEST(s.input_events.front().input == iu::tau, x.name << ": the bar action listed first");
    BOOST_TEST(std::abs(bars[0].station / s.speed + bars[0].duration - s.duration) < 1e-9, x.name << ": to the run's end");
  }
  test::check_part_list(test::table_names(kRuns), test::kEleventhFalls2, kRuns.size());
}

BOOST_AUTO_TEST_CASE(each_run_falls_as_its_file_states) {
  for (const Expected& x : kRuns) {
    const rider::Scenario s = load(x.name);
    test::check_in_bands(x.name, s, x.bands, kBandSlack);
    const test::Truth truth = test::plant_truth(s);
    // A fall to the file's side, with no cause (tests/support/fall_check.hpp), at the stated time.
    if (!test::check_fall_without_cause(x.name, truth, x.fall_side)) continue;
    BOOST_TEST(std::abs(truth.e.t_impact - x.t_impact) <= kImpactTolS, x.name << ": impact " << truth.e.t_impact << " s");
    test::check_wheels_forward(x.name, truth.rec, truth.e.t_impact);
    // No tyre past its peak (event_truth's per-sample saturation) below the cause's lean bound, 52.4 deg: the balance is
    // lost with the tyres gripping (fall_check.hpp); past it only as the machine falls beyond.
    std::size_t past = 0;
    double lean_first = -1.0;  // [deg] |phi| at the first sample with a tyre past its peak (-1: none)
    for (std::size_t k = 0; k < truth.rec.samples.size() && truth.rec.samples[k].t < truth.e.t_impact; ++k)
      if (test::check_peak_only_falling(x.name, truth, k)) {
        if (past++ == 0) lean_first = std::abs(truth.rec.samples[k].Z[ix::phi]) * 180.0 / M_PI;
      }
    BOOST_TEST_MESSAGE(x.name << ": " << past << " samples before the impact with a tyre past its peak, the first at "
                              << lean_first << " deg");
    BOOST_TEST_MESSAGE(x.name << ": fall " << truth.e.fall_side << " at " << truth.e.t_impact << " s");
  }
}

BOOST_AUTO_TEST_CASE(each_novelty_acts) {
  // Each run with its novelty taken away, or in its nearest seen run's form, on the plant: to the other side, or the
  // impact moved by more than kMovedS.
  for (const Expected& x : kRuns) {
    const rider::Scenario s0 = load(x.name);
    const test::Truth t0 = test::plant_truth(s0);
    for (const auto& [w, outcome] : x.without) {
      rider::Scenario s = s0;
      bool changed = false;
      double shift = 0.0;  // [s] how far the change moves the action it moves
      switch (w) {
        case Without::front_brake:
          for (const auto& a : s.input_events) changed = changed || (a.input == iu::tau_Bf && a.value != 0.0);
          test::zero_actions(s, iu::tau_Bf, false);
          break;
        case Without::rear_instead:
          for (auto& a : s.input_events)
            if (a.input == iu::tau_Bf) a.input = iu::tau_Br, changed = true;
          break;
        case Without::hold:
        case Without::steady_hold: {
          io::InputEvent* held = bar_action(s);
          if (held == nullptr) break;
          if (w == Without::hold) {
            changed = held->value != 0.0;
            held->value = 0.0, held->ramp = 0.0;
          } else {
            shift = kSteadyHoldS - held->station / s.speed;
            changed = shift > 0.0;
            held->station = s.speed * kSteadyHoldS, held->duration = s.duration - kSteadyHoldS;
          }
          break;
        }
      }
      BOOST_TEST(changed, x.name << ": nothing changed (" << what(w) << ")");
      const test::Truth t = test::plant_truth(s);
      BOOST_TEST_MESSAGE(x.name << " without " << what(w) << ": " << danger::to_string(t.e.label) << " to "
                                << t.e.fall_side << " at " << t.e.t_impact << " s (the file: " << t0.e.t_impact << " s)");
      test::check_taken_away(x.name, what(w), t, C::fall);
      if (outcome == Outcome::other_side)
        BOOST_TEST(t.e.fall_side == -x.fall_side, x.name << " without " << what(w) << ": falls to " << t.e.fall_side);
      else {
        BOOST_TEST(t.e.fall_side == x.fall_side, x.name << " without " << what(w) << ": falls to " << t.e.fall_side);
        BOOST_TEST(std::abs(t.e.t_impact - (t0.e.t_impact + shift)) > kMovedS,
                   x.name << " without " << what(w) << ": the impact at " << t.e.t_impact << " s against " << t0.e.t_impact
                          << " s + " << shift << " s");
      }
    }
  }
}
