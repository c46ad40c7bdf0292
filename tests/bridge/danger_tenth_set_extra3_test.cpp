// The extra part "Extra part: engine brake and throttle" of the tenth fresh held-out set (docs/danger_history.md,
// "A tenth fresh held-out set (2026-12-18)", "Extra part: engine brake and throttle"): what each file states about its
// plant truth, that its main input lies inside the band measured around it, and what its file says acts: the same
// inputs in the nearest seen run's geometry (a steady turn), where the impact comes clearly sooner after the pulse.
// Plant truth only (the realistic plant as `moto danger` runs it, and event_truth); no monitor, no estimator.
// Seen at the tenth look (2026-12-18) and retired from the library on 2026-12-18: the files live in
// scenarios/danger_retired, tuning runs that `moto danger` runs only when asked (docs/danger.md, "Retired runs").
#define BOOST_TEST_MODULE danger_tenth_set_extra3_test
#include <boost/test/unit_test.hpp>

#include <cmath>
#include <set>
#include <string>
#include <vector>

#include "danger_tenth_set_extra3.hpp"
#include "lowside_cause_check.hpp"
#include "moto/estimator/units.hpp"
#include "plant_truth.hpp"
#include "scenario_inputs.hpp"
#include "set_numbers.hpp"
#include "set_part_check.hpp"
#include "what_acts.hpp"

using namespace moto;

namespace {
using Mech = test::LowsideMech;
using K = test::InputKey;
struct Expected {
  std::string name;
  int tyre, side;      // cause tyre (0 front, 1 rear); side leaned to at the cause and fallen to (+1 right, -1 left)
  Mech mech;
  K key;               // the main input the band is measured on
  double lo, hi;       // its measured band, inclusive [N m]: the same label, tyre and side at both ends
  // What acts: the nearest seen run's geometry and inputs (a steady turn, -600 N m for 0.12 s) bring the impact at
  // least min_later_s sooner after the pulse's start than the file does.
  double min_later_s;
  // The file's own pulse in that steady turn: the rear past its peak at least min_lean_gap_deg more leaned than here.
  double min_lean_gap_deg;
};
// The band and figures: docs/danger_history.md, "A tenth fresh held-out set (2026-12-18)", "Extra part: engine brake and throttle", and each file's header.
const std::vector<Expected> kRuns = {
    // -500..-575 N m lowside (rear, right); -450 N m safe; -600 N m drives the wheel backwards. The impact 0.620 s
    // after the pulse's start, 0.477 s in the nearest seen run's steady turn and inputs: 0.143 s; 0.118 s is the set's
    // threshold for a timing that moves clearly (the part's brief). The lean at the cause 23.5 deg, 31.5 deg with this
    // pulse in the steady turn: 8.0 deg; 5 deg leaves room for the plant's small changes and is still a clear gap.
    {"lowside_engine_brake_lane_change_swing_wet_72p3457kph_right", 1, 1, Mech::engine_brake, K::throttle_added_Nm,
     -575, -500, 0.118, 5.0},
};
// The nearest seen run's geometry (lowside_engine_brake_wet_80p5kph_right): a steady 0.5 g turn (R = v0^2 / (0.5 g))
// to the side of the lane change's second half, entered at once 2 s into the run, the pulse at 5 s, the run 8 s long.
constexpr double kPulseInTurn = 5.0;  // [s] the pulse's start in the steady turn (its station over v0)
rider::Scenario in_steady_turn(rider::Scenario s) {
  s.type = io::ManoeuvreType::turn;
  s.turn.radius = s.speed * s.speed / (0.5 * s.vehicle.g);  // [m]
  s.turn.direction = s.lane_change.offset > 0.0 ? -1 : 1;  // a lane change to the left leans right in its second half
  s.turn.entry_time = 2.0;                                  // [s]
  s.turn.entry_duration = 0.0;                              // [s] a curvature step
  const double shift = s.speed * kPulseInTurn - s.input_events.front().station;  // [m]
  for (auto& e : s.input_events) e.station += shift;
  s.duration = 8.0;  // [s]
  return s;
}
// ... with the nearest seen run's inputs too: -600 N m added to the drive torque for 0.12 s.
rider::Scenario nearest_seen(rider::Scenario s) {
  s = in_steady_turn(s);
  for (auto& e : s.input_events) e.value = -600.0, e.duration = 0.12;
  return s;
}
}  // namespace

BOOST_AUTO_TEST_CASE(the_part_lists_exactly_these_runs) {
  test::check_part_list(test::table_names(kRuns), test::kTenthExtra3, 1u);
}

BOOST_AUTO_TEST_CASE(each_run_shows_what_its_file_states) {
  std::set<long> speeds;
  for (const Expected& x : kRuns) {
    const std::string& name = x.name;
    // The part's numbers (the tenth set's protocol): speeds with four decimals ending in 7, one run per speed;
    // frictions other than the dry road's 1 with six decimals ending in 7.
    const rider::Scenario s = test::check_part_file(name, test::Split::retired, "lowside", 4, 7, speeds);
    test::check_part_frictions(name, s, 6, 7);
    BOOST_TEST(test::named_right(name) == (x.side > 0), name);
    test::check_in_band(name, s, {x.key, x.lo, x.hi});

    const test::Truth truth = test::plant_truth(s);
    const test::LowsideCause cause = test::check_lowside(name, s, truth, x.tyre, x.side);
    test::check_lowside_mechanism(name, s, truth, cause, x.mech, x.tyre);
    const auto& z = truth.rec.samples[cause.k].Z;
    BOOST_TEST_MESSAGE(name << ": at the cause lean " << z[ix::phi] / units::kDeg << " deg, roll rate "
                            << z[ix::phi_dot] / units::kDeg << " deg/s");
    BOOST_TEST(z[ix::phi] * z[ix::phi_dot] > 0.0, name << ": the lean not growing at the cause");
    // The pulse's start [s]: its station over v0 (docs/danger.md, "Scenario keys": at_time is placed at v0 at_time).
    const double after = truth.e.t_impact - test::first_action(s, iu::tau_D)->station / s.speed;

    const test::Truth seen = test::plant_truth(nearest_seen(s));
    test::check_taken_away(name, "the nearest seen run's turn and pulse", seen, danger::EventClass::lowside, x.tyre);
    const double after_seen = seen.e.t_impact - kPulseInTurn;
    BOOST_TEST_MESSAGE(name << ": impact " << after << " s after the pulse's start; the nearest seen run's " << after_seen << " s");
    BOOST_TEST(after - after_seen > x.min_later_s, name << ": " << after << " s against " << after_seen << " s");

    const test::Truth turn = test::plant_truth(in_steady_turn(s));
    test::check_taken_away(name, "the lane change, as a steady turn", turn, danger::EventClass::lowside, x.tyre);
    const double lean_turn = std::abs(turn.rec.samples[test::sample_at(turn.rec, turn.e.t_saturation)].Z[ix::phi]);
    BOOST_TEST_MESSAGE(name << ": the file's pulse in the steady turn: impact " << turn.e.t_impact - kPulseInTurn
                            << " s after it, lean at the cause " << lean_turn / units::kDeg << " deg");
    BOOST_TEST((lean_turn - std::abs(z[ix::phi])) / units::kDeg > x.min_lean_gap_deg, name);
  }
}
