// The rear-tyre-first lowsides of the eleventh fresh held-out set (docs/danger_history.md, "An eleventh fresh held-out
// set (2026-12-18)", "Lowsides, rear tyre first"): the list is the files; each file's split, label, numbers (speeds
// with five decimals ending in 3, frictions other than 1 with seven, none of a seen run), run time and main input inside
// the band measured around it; its plant truth as its header states it (label, the rear the cause, sides, saturation and
// impact times, the mechanism, the set's musts at the rear's first locked sample, the two stages); and what its header
// says acts (the file with one thing taken away and its plant-truth label then). Plant truth only (the realistic plant as
// `moto danger` runs it, and event_truth); no monitor, no estimator. 24 plant runs: the 8 files and 16 of them with one
// thing taken away.
#define BOOST_TEST_MODULE danger_eleventh_set_lowsides_rear_test
#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <cmath>
#include <set>
#include <string>
#include <vector>

#include "danger_eleventh_set_lowsides_rear.hpp"
#include "lowside_cause_check.hpp"
#include "moto/estimator/units.hpp"
#include "plant_truth.hpp"
#include "scenario_inputs.hpp"
#include "set_numbers.hpp"
#include "set_part_check.hpp"
#include "what_acts.hpp"

using namespace moto;

namespace {
using K = test::InputKey;
using E = danger::EventClass;
using Mech = test::LowsideMech;

// The part's digit (docs/danger_history.md, "An eleventh fresh held-out set (2026-12-18)", "Lowsides, rear tyre
// first"): speeds with five decimals, frictions with seven, the last 3.
constexpr int kDigit = 3;

// How the run's rear goes: a shared mechanism (lowside_cause_check.hpp), or two stages (a lock, a regrip, a throttle
// spin).
enum class How { shared, two_stage };

// What the file says of the rear's first locked sample (the set's musts): leaned 36 deg or more, and the lean short of
// the steady-turn lean atan(V r / g) there (the part's one lock ahead of the turn was dropped at the review).
enum class LockMust { none, short_of_turn };

// One thing taken away from a file (each measured; the file's header gives the label then).
enum class Away {
  brake,           // every rear brake action set to 0 N m
  added_torque,    // the added drive torque (a throttle or an engine brake) set to 0 N m
  dry,             // the road's friction set to 1
  road_057,        // the road's friction set to 0.57, the seen engine brakes' road
  seen_lane_change,  // the seen rear-brake lane change's geometry: 3.5 m in 2.0 s, the brake from 2.5 s
  lock_alone,      // the two-stage run without its throttle
  throttle_alone,  // the two-stage run without its lock (the brake and its throttle shut)
  stepped,         // the file's ramp set to 0 (a stepped action)
  coast,           // the rider's own rear brake held at 0 N m from the throttle's end
};
struct AwayRun {
  Away what;
  E label;
  double impact_moves = 0.0;  // [s] > 0: the impact moves by more than this (the earlier parts' 0.118 s)
};

struct Row {
  const char* name;
  int side;  // side leaned to at the cause and fallen to (+1 right, -1 left); the cause is the rear in every run
  How how;
  Mech mech;  // the shared check (How::shared)
  K key;      // the main input its band is measured on
  double lo, hi;               // the measured band, inclusive: the file's label, tyre and side at both ends
  double t_sat, t_impact;      // [s] the header's saturation and impact, printed to 0.001 s
  std::vector<AwayRun> away;
  LockMust must = LockMust::none;
};

// The earlier parts' criterion for a novelty that acts on the timing (docs/danger_history.md, the tenth set's parts).
constexpr double kActs = 0.118;

// The part's table (docs/danger_history.md, "An eleventh fresh held-out set (2026-12-18)", "Lowsides, rear tyre
// first", which says what lies beyond each band's ends).
const std::vector<Row> kRows = {
    {"lowside_rear_brake_lane_change_roll_in_62p14273kph", -1, How::shared, Mech::rear_brake, K::rear_brake_set_Nm, 600,
     1200, 2.645, 2.860, {{Away::brake, E::safe}, {Away::seen_lane_change, E::lowside, kActs}}, LockMust::short_of_turn},
    // The ramp acts: stepped, the impact 0.164 s earlier and the lock ahead of the turn.
    {"lowside_rear_brake_ramped_fast_steep_turn_104p52613kph_right", 1, How::shared, Mech::rear_brake, K::rear_brake_set_Nm,
     800, 1300, 3.680, 4.028, {{Away::brake, E::safe}, {Away::stepped, E::lowside, kActs}}, LockMust::short_of_turn},
    {"lowside_rear_lock_regrip_throttle_two_stage_71p05153kph_right", 1, How::two_stage, Mech::rear_brake,
     K::throttle_added_Nm, 600, 700, 3.040, 4.378, {{Away::lock_alone, E::safe}, {Away::throttle_alone, E::safe}}},
    {"lowside_throttle_roll_on_wet_turn_44p72193kph_right", 1, How::shared, Mech::throttle_spin, K::throttle_added_Nm, 700,
     1000, 3.620, 3.964, {{Away::added_torque, E::safe}, {Away::stepped, E::lowside, kActs}}},
    {"lowside_throttle_spin_wet_u_turn_18p26533kph_right", 1, How::shared, Mech::throttle_spin, K::throttle_added_Nm, 400,
     600, 3.050, 3.436, {{Away::added_torque, E::safe}, {Away::dry, E::safe}}},
    {"lowside_engine_brake_low_grip_turn_66p50213kph", -1, How::shared, Mech::engine_brake, K::throttle_Nm, -285, -275,
     3.265, 3.897, {{Away::added_torque, E::safe}, {Away::road_057, E::safe}}},
    {"lowside_engine_brake_lane_change_exit_low_grip_80p11573kph_right", 1, How::shared, Mech::engine_brake, K::throttle_Nm,
     -350, -300, 3.180, 4.114, {{Away::added_torque, E::safe}, {Away::road_057, E::safe}}},
    {"lowside_rider_rear_brake_fast_turn_in_122p47793kph", -1, How::shared, Mech::rider_brake, K::throttle_added_Nm, 700, 800,
     2.180, 2.938, {{Away::added_torque, E::safe}, {Away::coast, E::safe}}},
};

// s with the one thing a taken away.
rider::Scenario without(rider::Scenario s, Away a) {
  auto& ev = s.input_events;
  switch (a) {
    case Away::brake: test::zero_actions(s, iu::tau_Br, false); break;
    case Away::added_torque: test::zero_actions(s, iu::tau_D, true); break;
    case Away::dry: s.road.friction = 1.0; break;
    case Away::road_057: s.road.friction = 0.57; break;
    case Away::seen_lane_change:  // lowside_rear_brake_lane_change_65p1kph's lane change, mirrored to this file's side
      s.lane_change.offset = std::copysign(3.5, s.lane_change.offset);
      s.lane_change.duration = 2.0;
      for (auto& e : ev) e.station = s.speed * 2.5;
      break;
    case Away::lock_alone: test::zero_actions(s, iu::tau_D, true); break;
    case Away::throttle_alone:
      ev.erase(std::remove_if(ev.begin(), ev.end(), [](const auto& e) { return e.input == iu::tau_Br || !e.add; }), ev.end());
      break;
    case Away::stepped:
      for (auto& e : ev) e.ramp = 0.0;
      break;
    case Away::coast: test::coast_after_throttle(s); break;
  }
  return s;
}

// The set's musts at the rear's first locked sample (as the tenth set's lowside part checks them): the lean to the
// file's side side * phi >= 36 deg, and short of the signed steady-turn lean atan(-side v_x psi_dot / g) (a left turn
// has psi_dot > 0 and phi < 0, docs/danger.md).
void check_lock_must(const std::string& name, const rider::Scenario& s, const test::Truth& t, const test::RearLock& lock, int side,
                     LockMust must) {
  const auto& z = t.rec.samples[lock.k_first].Z;
  const double lean = side * z[ix::phi];
  const double steady = std::atan(-side * z[ix::v_x] * z[ix::psi_dot] / s.vehicle.g);
  BOOST_TEST_MESSAGE(name << ": the rear's first locked sample at " << t.rec.samples[lock.k_first].t << " s: lean "
                          << lean / units::kDeg << " deg, steady-turn lean " << steady / units::kDeg << " deg, roll rate "
                          << side * z[ix::phi_dot] / units::kDeg << " deg/s (to the side)");
  if (must == LockMust::none) return;
  BOOST_TEST(lean >= 36.0 * units::kDeg, name << ": lean " << lean / units::kDeg << " deg at the lock");
  BOOST_TEST(lean < steady, name << ": the lean not short of the turn at the lock");
}

// Two stages: from the cause, the rear's first stage ends at its first regrip, the first run of 10 samples or more
// (0.05 s at the record's 5 ms: a regrip event truth sees, longer than the one-sample flickers at a lock's onset) with
// the rear not saturated; over the regrip the lean comes back by 5 deg or more from the first stage's largest (the
// machine rolls up); the rear is saturated again before the impact, driven (the second stage an added throttle).
void check_two_stages(const std::string& name, const test::Truth& t, int side) {
  constexpr std::size_t kRegripSamples = 10;
  const auto& rec = t.rec;
  const auto& sat = t.e.saturated_r;
  const auto lean = [&](std::size_t k) { return side * rec.samples[k].Z[ix::phi]; };
  const std::size_t n = rec.samples.size();
  std::size_t k = test::sample_at(rec, t.e.t_saturation), k_regrip = n;
  double lean_max = lean(k);
  for (std::size_t run = 0; k < n && rec.samples[k].t < t.e.t_impact; ++k) {
    run = sat[k] ? 0 : run + 1;
    if (run == kRegripSamples) {
      k_regrip = k + 1 - kRegripSamples;
      break;
    }
    lean_max = std::max(lean_max, lean(k));
  }
  BOOST_TEST_REQUIRE(k_regrip < n, name << ": the rear never regrips");
  std::size_t k_again = k_regrip;
  double lean_min = lean(k_regrip);
  while (k_again < n && rec.samples[k_again].t < t.e.t_impact && !sat[k_again]) lean_min = std::min(lean_min, lean(k_again++));
  BOOST_TEST_REQUIRE(k_again < n, name);
  BOOST_TEST_MESSAGE(name << ": the rear regrips " << rec.samples[k_regrip].t << ".." << rec.samples[k_again].t
                          << " s; lean " << lean_max / units::kDeg << " deg at most in the first stage, back to "
                          << lean_min / units::kDeg << " deg over the regrip");
  BOOST_TEST(rec.samples[k_again].t < t.e.t_impact, name << ": no second stage");
  BOOST_TEST(lean_max - lean_min >= 5.0 * units::kDeg, name << ": the machine does not roll up");
  BOOST_TEST(rec.samples[k_again].u[iu::tau_D] > 0.0, name << ": the second stage not driven");
}
}  // namespace

BOOST_AUTO_TEST_CASE(the_part_lists_exactly_these_runs) {
  test::check_part_list(test::table_names(kRows), test::kEleventhLowsidesRear, 8u);
}

BOOST_AUTO_TEST_CASE(each_file_has_the_parts_numbers_and_its_input_inside_its_band) {
  // File facts only (no plant run).
  const test::SeenNumbers seen = test::seen_numbers(test::kEleventhLowsidesRear);
  BOOST_TEST(seen.runs >= 693u);  // the 292 runs of scenarios/danger and 401 retired before this part
  std::set<long> speeds;
  int right = 0;
  for (const Row& x : kRows) {
    const std::string name = x.name;
    const rider::Scenario s = test::check_part_file_new(name, test::Split::held_out, "lowside", seen, speeds, 5, 7, kDigit);
    test::check_in_band(name, s, {x.key, x.lo, x.hi}, 1e-9);
    BOOST_TEST(s.road.patches.empty(), name << ": a patch");
    BOOST_TEST(test::named_right(name) == (x.side > 0), name << ": the name's side");
    right += x.side > 0;
  }
  BOOST_TEST(right == 5);  // 5 of the part's 8 runs fall to the right
}

BOOST_AUTO_TEST_CASE(each_run_shows_what_its_file_states) {
  for (const Row& x : kRows) {
    const std::string name = x.name;
    const rider::Scenario s = test::load_part_run(test::Split::held_out, name);
    const test::Truth truth = test::plant_truth(s);
    const test::LowsideCause cause = test::check_lowside(name, s, truth, 1, x.side);
    // The header's times, printed to 0.001 s: within half of that (the plant is deterministic).
    BOOST_TEST(std::abs(truth.e.t_saturation - x.t_sat) <= 0.0005, name << ": saturation " << truth.e.t_saturation << " s");
    BOOST_TEST(std::abs(truth.e.t_impact - x.t_impact) <= 0.0005, name << ": impact " << truth.e.t_impact << " s");
    switch (x.how) {
      case How::shared: {
        const test::RearLock lock = test::check_lowside_mechanism(name, s, truth, cause, x.mech, 1);
        if (x.mech == Mech::rear_brake || x.mech == Mech::rider_brake) check_lock_must(name, s, truth, lock, x.side, x.must);
        break;
      }
      case How::two_stage:
        BOOST_TEST(truth.rec.samples[cause.k].u[iu::tau_Br] > 0.0, name << ": the first stage not braked");
        test::check_locked_rear(name, s, truth);
        check_two_stages(name, truth, x.side);
        break;
    }
    for (const AwayRun& a : x.away) {
      const test::Truth t = test::plant_truth(without(s, a.what));
      const std::string what = std::to_string(static_cast<int>(a.what));
      BOOST_TEST_MESSAGE(name << " without " << what << ": " << danger::to_string(t.e.label) << ", impact " << t.e.t_impact << " s");
      test::check_taken_away(name, what, t, a.label, a.label == E::lowside ? 1 : -1);
      if (a.impact_moves > 0.0)
        BOOST_TEST(std::abs(t.e.t_impact - truth.e.t_impact) > a.impact_moves, name << " without " << what << ": impact moves "
                                                                                   << t.e.t_impact - truth.e.t_impact << " s");
    }
  }
}
