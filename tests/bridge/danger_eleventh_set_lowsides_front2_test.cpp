// The part "Lowsides, front tyre first, second part" of the eleventh fresh held-out set (docs/danger_history.md, "An
// eleventh fresh held-out set (2026-12-18)", "Lowsides, front tyre first, second part"): what each file states about
// its plant truth (a lowside with the front as the cause, its side, saturation and impact), its numbers new against
// every seen run, its main inputs inside the bands measured around them, and what acts (the same file with its novelty
// taken away, and its plant-truth label then). Plant truth only (the realistic plant as `moto danger` runs it, and
// event_truth); no monitor, no estimator. 18 plant runs: the 6 files and 12 of them with one thing taken away.
#define BOOST_TEST_MODULE danger_eleventh_set_lowsides_front2_test
#include <boost/test/unit_test.hpp>

#include <cmath>
#include <cstddef>
#include <set>
#include <string>
#include <vector>

#include "danger_eleventh_set_lowsides_front2.hpp"
#include "lowside_cause_check.hpp"
#include "moto/estimator/units.hpp"
#include "plant_truth.hpp"
#include "scenario_inputs.hpp"
#include "set_numbers.hpp"
#include "set_part_check.hpp"

using namespace moto;

namespace {
using K = test::InputKey;
using E = danger::EventClass;
using Mech = test::LowsideMech;

// The part's digit (docs/danger_history.md, the eleventh set's protocol): speeds written with five decimals and
// frictions other than the dry road's 1 with seven, the last one 5.
constexpr int kDigit = 5, kSpeedPlaces = 5, kFrictionPlaces = 7;

// One thing taken away from a file (each measured; the file's header gives the label then).
enum class Away {
  actions,          // every [[input]] removed (the kick; the brake and its throttle shut)
  line,             // the painted line removed
  wide_patch,       // the line widened to 2 m with 0.5 m edges (the seen shortest patch under a lowside), same friction
  kick_spread,      // the kick's impulse (value x duration) spread over 0.3 s, the seen pushes' length
  brake_at_steady,  // the brake and its throttle shut begun at 4.5 s, at the turn's steady lean
  brake_at_peak,    // the brake and its throttle shut begun 0.35 s earlier, at the swing's peak lean
  brake_earlier,    // the brake and its throttle shut begun 0.3 s earlier, before the roll through upright
};
const char* away_name(Away a) {
  switch (a) {
    case Away::actions: return "the actions";
    case Away::line: return "the line";
    case Away::wide_patch: return "the line widened to a 2 m patch";
    case Away::kick_spread: return "the kick spread over 0.3 s";
    case Away::brake_at_steady: return "the brake at the steady lean";
    case Away::brake_at_peak: return "the brake at the swing's peak";
    case Away::brake_earlier: return "the brake 0.3 s earlier";
  }
  return "?";
}
struct AwayRun {
  Away what;
  E label;
  int fall_side = 0;    // when nonzero, the side the changed run falls to (+1 right, -1 left)
  double shift = 0.0;   // [s] when nonzero, how much later the file's impact is, measured from the first action's start
                        // (wide_patch: from the run's start), than the changed run's (the file's header)
};

struct Row {
  const char* name;
  int side;                            // leaned to at the cause and fallen to (+1 right, -1 left); the front is the cause
  Mech mech;                           // the shared check of the mechanism at the cause
  std::vector<test::InputBand> bands;  // inputs measured one at a time: a front lowside to the same side at both ends
  double t_saturation, t_impact;       // [s] the file's plant truth (its header)
  std::vector<AwayRun> away;
};

// The part's table (the part's subsection, which also says what lies beyond each band's ends). The bands'
// ends are written as the files are (five-decimal speeds, seven-decimal frictions, N m, s, m), so each file's value is
// compared as written (slack 0).
const std::vector<Row> kRows = {
    {"lowside_painted_line_steep_turn_86p04215kph_right", 1, Mech::patch,
     {{K::sole_patch_mu, 0.2500005, 0.3250005}, {K::patch_m, 1.2, 1.5}, {K::speed_kph, 84.04215, 88.04215},
      {K::lateral_g, 0.82, 0.84}},
     5.495, 5.9342, {{Away::line, E::safe}, {Away::wide_patch, E::lowside, 1, 0.153}}},
    {"lowside_bar_kick_steep_turn_75p13245kph", -1, Mech::bar_push,
     {{K::push_Nm, -300, -175}, {K::push_s, 0.025, 0.035}, {K::speed_kph, 73.13245, 77.13245}, {K::lateral_g, 0.65, 0.84}},
     6.130, 6.2951, {{Away::actions, E::safe}, {Away::kick_spread, E::safe}}},
    {"lowside_bar_kick_steep_turn_58p69055kph_right", 1, Mech::bar_push,
     {{K::push_Nm, 200, 350}, {K::push_s, 0.025, 0.04}, {K::speed_kph, 54.69055, 62.69055}, {K::lateral_g, 0.7, 0.85}},
     6.115, 6.3023, {{Away::actions, E::safe}, {Away::kick_spread, E::fall}}},
    // The roll-in acts on the timing: braked at the steady lean the same brake lowsides 0.320 s after its start, here
    // 0.815 s after it.
    {"lowside_front_brake_trail_clothoid_62p31475kph_right", 1, Mech::front_brake,
     {{K::front_brake_set_Nm, 750, 900}, {K::entry_s, 1.5, 2.5}, {K::speed_kph, 58.31475, 66.31475},
      {K::lateral_g, 0.6, 0.8}},
     2.430, 3.1151, {{Away::actions, E::safe}, {Away::brake_at_steady, E::lowside, 1, 0.495}}},
    {"lowside_front_brake_slow_slalom_reversal_26p41185kph_right", 1, Mech::front_brake,
     {{K::front_brake_set_Nm, 550, 1300}, {K::offset_m, 0.85, 1.05}, {K::slalom_period_s, 2.3, 2.4},
      {K::speed_kph, 24.41185, 28.41185}},
     3.405, 3.7323, {{Away::actions, E::safe}, {Away::brake_at_peak, E::safe}}},
    // Braked before the roll through upright, the machine falls to the other side, the side it leaned to before.
    {"lowside_front_brake_walking_slalom_reversal_18p27645kph", -1, Mech::front_brake,
     {{K::front_brake_set_Nm, 600, 1200}, {K::offset_m, 0.7, 0.9}, {K::slalom_period_s, 2.5, 2.6},
      {K::speed_kph, 16.27645, 20.27645}},
     3.625, 4.0859, {{Away::actions, E::safe}, {Away::brake_earlier, E::lowside, 1}}},
};

// The plant is deterministic: a stated time or shift is checked to 2 samples at 200 Hz (0.01 s), which only guards a
// changed file or plant; a novelty acts on the timing when it moves the impact by more than 0.118 s (the part's brief:
// two dozen samples, beyond the 118 ms a settled start moves an event, docs/danger.md "Event truth").
constexpr double kTimeTol = 0.01, kClearShift = 0.118;

rider::Scenario load(const std::string& name) { return test::load_part_run(test::Split::held_out, name); }

// The start [s] of the file's first action, v0 at_time (the stations the loader stores).
double first_action_s(const rider::Scenario& s) { return s.input_events.front().station / s.speed; }

// s with the one thing a taken away.
rider::Scenario without(rider::Scenario s, Away a) {
  switch (a) {
    case Away::actions: s.input_events.clear(); break;
    case Away::line: s.road.patches.clear(); break;
    case Away::wide_patch:
      s.road.patches.front().end = s.road.patches.front().start + 2.0;
      s.road.transition = 0.5;
      break;
    case Away::kick_spread:
      for (auto& e : s.input_events) e.value *= e.duration / 0.3, e.duration = 0.3;
      break;
    case Away::brake_at_steady:
      for (auto& e : s.input_events) e.station = s.speed * 4.5;
      break;
    case Away::brake_at_peak:
      for (auto& e : s.input_events) e.station -= s.speed * 0.35;
      break;
    case Away::brake_earlier:
      for (auto& e : s.input_events) e.station -= s.speed * 0.3;
      break;
  }
  return s;
}

// What each mechanism's file states at its cause, beyond the shared check (the part's subsection).
void check_cause_state(const std::string& name, const rider::Scenario& s, const test::Truth& t,
                       const test::LowsideCause& cause, int side) {
  const auto& z = t.rec.samples[cause.k].Z;
  const double lean = side * z[ix::phi], roll = side * z[ix::phi_dot];
  BOOST_TEST_MESSAGE(name << ": at the cause lean " << lean / units::kDeg << " deg, roll rate " << roll / units::kDeg
                          << " deg/s (to the side)");
  if (s.type == io::ManoeuvreType::slalom) {
    // Just past the roll through upright: leaning to the new side by less than half the slalom's peak lean without the
    // brake (20 deg at 26 km/h, 14 deg at 18 km/h; the causes are at 5.0 and 3.0 deg) and still rolling into it.
    BOOST_TEST((lean > 0.0 && lean < 7.0 * units::kDeg), name << ": lean " << lean / units::kDeg << " deg at the cause");
    BOOST_TEST(roll > 0.0, name << ": not rolling into the new lean at the cause");
  } else if (!s.input_events.empty() && s.input_events.front().input == iu::tau_Bf) {
    // The trail brake in the roll-in: still rolling in, the lean short of the path's steady-turn lean atan(v0^2 / (g R))
    // (35 deg at 0.7 g; the cause is at 21.0 deg).
    const double steady = std::atan(s.speed * s.speed / (s.vehicle.g * s.turn.radius));
    BOOST_TEST(roll > 0.0, name << ": not rolling in at the cause");
    BOOST_TEST(lean < steady, name << ": lean " << lean / units::kDeg << " deg, the steady-turn lean " << steady / units::kDeg);
  } else if (!s.input_events.empty() && s.input_events.front().input == iu::tau) {
    // The kick overloads the front for good: past its peak on every sample from the cause to the impact.
    std::size_t k = cause.k, n = 0;
    for (; k < t.rec.samples.size() && t.rec.samples[k].t < t.e.t_impact; ++k) n += t.e.saturated_f[k] ? 0 : 1;
    BOOST_TEST(n == 0u, name << ": " << n << " samples with the front below its peak between the cause and the impact");
  }
}
}  // namespace

BOOST_AUTO_TEST_CASE(the_part_lists_exactly_these_runs) {
  test::check_part_list(test::table_names(kRows), test::kEleventhLowsidesFront2, 6u);
}

BOOST_AUTO_TEST_CASE(the_part_numbers_are_its_own_and_new) {
  // Speeds with five decimals and frictions other than 1 with seven, the last the part's digit 5 (no seen run has a
  // fifth speed decimal or a seventh friction one), and none of them a seen run's or another run's of the part.
  // 693: the runs seen (292 in scenarios/danger, 401 retired) at least.
  test::check_numbers_are_new(test::table_names(kRows), test::kEleventhLowsidesFront2, test::Split::held_out, 693u, kSpeedPlaces,
                              kFrictionPlaces, kDigit);
}

BOOST_AUTO_TEST_CASE(each_run_shows_what_its_file_states) {
  int right = 0;
  for (const Row& x : kRows) {
    const std::string name = x.name;
    const rider::Scenario s = load(name);
    test::check_split(name, s, test::Split::held_out, "lowside");
    test::check_run_time(name, s);
    test::check_in_bands(name, s, x.bands);
    BOOST_TEST(test::named_right(name) == (x.side > 0), name << ": the name's side");

    const test::Truth truth = test::plant_truth(s);
    const test::LowsideCause cause = test::check_lowside(name, s, truth, 0, x.side);
    test::check_lowside_mechanism(name, s, truth, cause, x.mech, 0);
    check_cause_state(name, s, truth, cause, x.side);
    BOOST_TEST(std::abs(truth.e.t_saturation - x.t_saturation) < kTimeTol, name << ": saturation " << truth.e.t_saturation);
    BOOST_TEST(std::abs(truth.e.t_impact - x.t_impact) < kTimeTol, name << ": impact " << truth.e.t_impact);
    right += truth.e.fall_side > 0;

    for (const AwayRun& a : x.away) {
      const rider::Scenario changed = without(s, a.what);
      const test::Truth t = test::plant_truth(changed);
      const std::string what = std::string(name) + " with " + away_name(a.what);
      BOOST_TEST((t.e.label == a.label), what << ": " << danger::to_string(t.e.label));
      if (a.label == E::lowside) BOOST_TEST(t.e.saturated_tyre == 0, what << ": the cause's tyre");
      if (a.fall_side != 0) BOOST_TEST(t.e.fall_side == a.fall_side, what << ": the side fallen to");
      if (a.shift != 0.0) {
        const bool from_action = a.what != Away::wide_patch;
        const double shift = (truth.e.t_impact - (from_action ? first_action_s(s) : 0.0)) -
                             (t.e.t_impact - (from_action ? first_action_s(changed) : 0.0));
        BOOST_TEST_MESSAGE(what << ": the file's impact " << shift << " s later");
        BOOST_TEST(shift > kClearShift, what << ": the impact only " << shift << " s apart");
        BOOST_TEST(std::abs(shift - a.shift) < kTimeTol, what << ": shift " << shift << " s, measured " << a.shift);
      }
    }
  }
  // Sides: 4 of the part's 6 runs fall to the right (the part's subsection, its table).
  BOOST_TEST(right == 4);
}
