// The lowsides of the ninth fresh held-out set (docs/danger_history.md, "A ninth fresh held-out set
// (2026-12-18)", "Lowsides"): what each file states about its plant truth, that its main input lies inside the band
// measured around it, and, for each run, what its file says acts: the same file with one thing taken away and its
// plant-truth label then. Plant truth only (the realistic plant as `moto danger` runs it, and event_truth); no
// monitor, no estimator. 51 plant runs: the 21 files and 30 of them with one thing taken away.
// Seen at the ninth look (2026-12-18) and retired from the library on 2026-12-18: the files live in
// scenarios/danger_retired, tuning runs that `moto danger` runs only when asked (docs/danger.md, "Retired runs").
#define BOOST_TEST_MODULE danger_ninth_set_lowsides_test
#include <boost/test/unit_test.hpp>

#include <cmath>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "danger_ninth_set_lowsides.hpp"
#include "lowside_cause_check.hpp"
#include "moto/estimator/units.hpp"
#include "plant_truth.hpp"
#include "scenario_inputs.hpp"
#include "set_numbers.hpp"
#include "set_part_check.hpp"
#include "what_acts.hpp"

using namespace moto;

namespace {
// How the lowside comes about, as each file states it (tests/support/lowside_cause_check.hpp holds each check).
using Mech = test::LowsideMech;
// One thing taken away from the file, and the plant-truth label the file then has (measured; the file's header).
enum class Without { brake, throttle, patch, push, wet, straight, lane_1s, rider_rear_brake_after_throttle, turn_07g };
struct Away {
  Without w;
  danger::EventClass label;
  int tyre = -1;  // the cause's tyre then, when it is a lowside (0 front, 1 rear)
};
struct Expected {
  int tyre, side;  // cause tyre (0 front, 1 rear); side leaned to at the cause and fallen to (+1 right, -1 left)
  Mech mech;
  test::InputKey key;  // the main input the band is measured on
  double lo, hi;       // the measured band of the main input, inclusive [N m or -]: the same label, tyre and side at both ends
  std::vector<Away> away;  // each thing taken away and what the plant then says
  bool steep_lock = false;  // the rear's first locked sample at 36 deg of lean or more, rolling in (the set's must)
};
using K = test::InputKey;
using E = danger::EventClass;
// The bands (docs/danger_history.md, the part's table, which also says what lies beyond each end).
const std::map<std::string, Expected> kRuns = {
    {"lowside_rear_brake_rolling_in_steep_clothoid_57p331kph",
     {1, -1, Mech::rear_brake, K::rear_brake_set_Nm, 600, 1000, {{Without::brake, E::safe}}, true}},
    {"lowside_rear_brake_rolling_in_hard_turn_44p771kph_right",
     {1, 1, Mech::rear_brake, K::rear_brake_set_Nm, 400, 1000, {{Without::brake, E::safe}}, true}},
    {"lowside_rear_brake_u_turn_19p331kph_right", {1, 1, Mech::rear_brake, K::rear_brake_set_Nm, 400, 800, {{Without::brake, E::safe}}}},
    {"lowside_rear_brake_across_lane_change_61p851kph_right",
     {1, 1, Mech::rear_brake, K::rear_brake_set_Nm, 500, 1200, {{Without::straight, E::safe}}}},
    {"lowside_rear_brake_wet_sweeper_131p571kph_right",
     {1, 1, Mech::rear_brake, K::rear_brake_set_Nm, 500, 1000, {{Without::brake, E::safe}, {Without::wet, E::safe}}}},
    // The rider's rear brake held at 0 N m from the throttle's end: the front slides instead (the cause changes).
    {"lowside_rider_rear_brake_slalom_76p181kph",
     {1, -1, Mech::rider_brake, K::throttle_added_Nm, 500, 800,
      {{Without::throttle, E::safe}, {Without::rider_rear_brake_after_throttle, E::lowside, 0}}}},
    {"lowside_front_brake_fast_slalom_151p891kph", {0, -1, Mech::front_brake, K::front_brake_set_Nm, 800, 2000, {{Without::brake, E::safe}}}},
    {"lowside_front_brake_fast_lane_change_148p611kph_right",
     {0, 1, Mech::front_brake, K::front_brake_set_Nm, 800, 2000, {{Without::brake, E::safe}}}},
    {"lowside_front_brake_turn_in_step_83p411kph_right",
     {0, 1, Mech::front_brake, K::front_brake_set_Nm, 700, 1200, {{Without::brake, E::safe}}}},
    {"lowside_patch_ice_sweeper_151p231kph_right", {1, 1, Mech::patch, K::sole_patch_mu, 0.07001, 0.15001, {{Without::patch, E::safe}}}},
    {"lowside_patch_short_hard_turn_52p611kph", {0, -1, Mech::patch, K::sole_patch_mu, 0.25001, 0.45001, {{Without::patch, E::safe}}}},
    {"lowside_throttle_patch_fast_sweeper_112p341kph",
     {1, -1, Mech::throttle_patch, K::throttle_added_Nm, 250, 400, {{Without::patch, E::safe}}}},
    {"lowside_throttle_patch_hard_turn_49p171kph", {1, -1, Mech::throttle_patch, K::throttle_added_Nm, 300, 800, {{Without::patch, E::safe}}}},
    // Added after the review: engine braking (the drive torque lowered) at a steep lean on a dry road, and on a patch.
    {"lowside_engine_brake_dry_steep_turn_71p321kph_right",
     {1, 1, Mech::engine_brake, K::throttle_added_Nm, -600, -500, {{Without::throttle, E::safe}, {Without::turn_07g, E::safe}}}},
    {"lowside_engine_brake_patch_turn_58p641kph",
     {1, -1, Mech::engine_brake, K::throttle_added_Nm, -450, -350, {{Without::throttle, E::safe}, {Without::patch, E::safe}}}},
    {"lowside_bar_push_wet_long_clothoid_92p131kph_right",
     {0, 1, Mech::bar_push, K::push_Nm, 80, 150, {{Without::push, E::safe}, {Without::wet, E::safe}}}},
    {"lowside_bar_push_wet_slalom_second_swing_61p271kph", {0, -1, Mech::bar_push, K::push_Nm, -130, -80, {{Without::push, E::safe}}}},
    {"lowside_mixed_bar_push_patch_68p551kph_right",
     {0, 1, Mech::push_patch, K::push_Nm, 40, 80, {{Without::push, E::safe}, {Without::patch, E::safe}}}},
    {"lowside_wet_long_clothoid_hard_turn_101p571kph", {0, -1, Mech::wet, K::wet_road_mu, 0.33001, 0.44001, {{Without::wet, E::safe}}}},
    // On the dry road the machine leans too far and falls with no tyre past its peak.
    {"lowside_wet_u_turn_23p151kph", {0, -1, Mech::wet, K::wet_road_mu, 0.70001, 0.82001, {{Without::wet, E::fall}}}},
    // The wet road does not decide the label (dry, it lowsides too; the file's header): the 0.8 s swerve does.
    {"lowside_wet_swerve_95p311kph_right", {0, 1, Mech::wet, K::wet_road_mu, 0.60001, 0.80001, {{Without::lane_1s, E::safe}}}},
};
// s with the one thing w taken away.
rider::Scenario without(rider::Scenario s, Without w) {
  switch (w) {
    case Without::brake: test::zero_actions(s, iu::tau_Bf, false), test::zero_actions(s, iu::tau_Br, false); break;
    case Without::throttle: test::zero_actions(s, iu::tau_D, true); break;
    case Without::patch: s.road.patches.clear(); break;
    case Without::push: test::zero_actions(s, iu::tau, true); break;
    case Without::wet: s.road.friction = 1.0; break;
    case Without::straight: s.type = io::ManoeuvreType::straight; break;
    case Without::lane_1s: s.lane_change.duration = 1.0; break;
    // The steep lean taken away: the turn's radius for 0.7 g at the same speed (a = v0^2 / R).
    case Without::turn_07g: s.turn.radius = s.speed * s.speed / (0.7 * s.vehicle.g); break;
    case Without::rider_rear_brake_after_throttle: test::coast_after_throttle(s); break;
  }
  return s;
}
}  // namespace

BOOST_AUTO_TEST_CASE(the_part_lists_exactly_these_runs) {
  test::check_part_list(test::table_names(kRuns), test::kNinthLowsides, 21u);
}

BOOST_AUTO_TEST_CASE(each_run_shows_what_its_file_states) {
  std::set<long> speeds;
  int right = 0;
  for (const auto& [name, x] : kRuns) {
    // The part's numbers (docs/danger_history.md, the ninth set's protocol): speeds with three decimals ending in 1,
    // one run per speed; frictions other than the dry road's 1 with five decimals ending in 1.
    const rider::Scenario s = test::check_part_file(name, test::Split::retired, "lowside", 3, 1, speeds);
    if (s.road.friction != 1.0) BOOST_TEST(test::last_decimal_is(s.road.friction, 5, 1), name << ": road " << s.road.friction);
    for (const auto& p : s.road.patches) BOOST_TEST(test::last_decimal_is(p.friction, 5, 1), name << ": patch " << p.friction);
    test::check_in_band(name, s, {x.key, x.lo, x.hi});

    const test::Truth truth = test::plant_truth(s);
    const runs::RunRecord& rec = truth.rec;
    const test::LowsideCause cause = test::check_lowside(name, s, truth, x.tyre, x.side);
    right += truth.e.fall_side > 0;
    // The part's own: its front brakes on a road without a patch; its patch runs without an action.
    if (x.mech == Mech::front_brake) BOOST_TEST(s.road.patches.empty(), name);
    if (x.mech == Mech::patch) BOOST_TEST(s.input_events.empty(), name);
    const test::RearLock lock = test::check_lowside_mechanism(name, s, truth, cause, x.mech, x.tyre);
    if (x.mech == Mech::rear_brake) {
      const auto& z = rec.samples[lock.k_first].Z;
      BOOST_TEST_MESSAGE(name << ": the rear's first locked sample at " << rec.samples[lock.k_first].t << " s, lean "
                              << z[ix::phi] / units::kDeg << " deg, roll rate " << z[ix::phi_dot] / units::kDeg << " deg/s");
      if (x.steep_lock) {
        // Leaned 36 deg or more and rolling in: the lean's magnitude growing (phi and its rate of one sign).
        BOOST_TEST(std::abs(z[ix::phi]) >= 36.0 * units::kDeg, name << ": lean " << z[ix::phi] / units::kDeg << " deg at the lock");
        BOOST_TEST(z[ix::phi] * z[ix::phi_dot] > 0.0, name << ": not rolling in at the lock");
      }
    }
    for (const Away& a : x.away) {
      test::check_taken_away(name, std::to_string(static_cast<int>(a.w)), test::plant_truth(without(s, a.w)), a.label, a.tyre);
    }
  }
  // Sides: 11 of the part's 21 runs fall to the right (docs/danger_history.md, the part's table).
  BOOST_TEST(right == 11);
}
