// The lowsides of the eighth fresh held-out set (docs/danger_history.md, "An eighth fresh held-out set
// (2026-12-17)", "Lowsides"): what each file states about its plant truth and that its main input lies inside the
// band measured around it. Plant truth only (the realistic plant as `moto danger` runs it, and event_truth); no
// monitor, no estimator. 28 plant runs: the 20 files, and eight of them with one thing taken away (the
// throttle-on-patch file without its patch, the late rider with the default preview, the mixed lane change
// without its throttle, the rider's drive after a brake without the brake, the two rider's rear brakes after a
// throttle held off from the throttle's end, the two bar pushes without their push), each of which stays
// up.
// Seen at the eighth look (2026-12-17) and retired from the library on 2026-12-18: the files live in
// scenarios/danger_retired, tuning runs that `moto danger` runs only when asked (docs/danger.md, "Retired runs").
#define BOOST_TEST_MODULE danger_eighth_set_lowsides_test
#include <boost/test/unit_test.hpp>

#include <cmath>
#include <map>
#include <set>
#include <string>

#include "danger_eighth_set_lowsides.hpp"
#include "lowside_cause_check.hpp"
#include "plant_truth.hpp"
#include "scenario_inputs.hpp"
#include "set_numbers.hpp"
#include "set_part_check.hpp"
#include "what_acts.hpp"

using namespace moto;

namespace {
// How the lowside comes about, as each file states it (tests/support/lowside_cause_check.hpp holds each check).
using Mech = test::LowsideMech;
// The one thing taken away in the file's second run, which stays up (measured; docs/danger_history.md, the part's
// table): it shows what the file's mechanism needs.
enum class Without { nothing, patch, preview, throttle, brake, rider_rear_brake_after_throttle, push };
struct Expected {
  int tyre, side;  // cause tyre (0 front, 1 rear); side leaned to at the cause and fallen to (+1 right, -1 left)
  Mech mech;
  test::InputKey key;  // the main input the band is measured on
  double lo, hi;   // the measured band of the main input, inclusive [N m or -]: the same label, tyre and side at both ends
  Without without = Without::nothing;
};
using K = test::InputKey;
// The bands (docs/danger_history.md, the part's table, which also says what lies beyond each end).
const std::map<std::string, Expected> kRuns = {
    {"lowside_front_brake_short_lane_change_exit_wet_108p51kph_right", {0, 1, Mech::front_brake, K::front_brake_set_Nm, 700, 1200}},
    {"lowside_front_brake_long_clothoid_131p41kph", {0, -1, Mech::front_brake, K::front_brake_set_Nm, 900, 1600}},
    {"lowside_front_brake_slalom_second_cycle_63p71kph", {0, -1, Mech::front_brake, K::front_brake_set_Nm, 1200, 2500}},
    {"lowside_mixed_lane_change_throttle_wet_37p21kph",
     {1, -1, Mech::throttle_spin, K::throttle_added_Nm, 550, 1100, Without::throttle}},
    {"lowside_patch_cosine_lane_change_57p61kph_right", {0, 1, Mech::patch, K::sole_patch_mu, 0.2501, 0.3501}},
    {"lowside_patch_hard_turn_74p61kph_right", {0, 1, Mech::patch, K::sole_patch_mu, 0.3501, 0.5001}},
    {"lowside_patch_slalom_second_cycle_88p91kph", {0, -1, Mech::patch, K::sole_patch_mu, 0.2001, 0.4001}},
    {"lowside_rider_drive_after_brake_wet_61p41kph",
     {1, -1, Mech::rider_drive, K::front_brake_set_Nm, 350, 600, Without::brake}},
    // Added after the review: the rider's own rear brake after a throttle (the band's throttle; +450 N m stays up).
    {"lowside_rider_rear_brake_after_throttle_71p81kph",
     {1, -1, Mech::rider_brake, K::throttle_added_Nm, 500, 1000, Without::rider_rear_brake_after_throttle}},
    {"lowside_rider_rear_brake_steady_turn_86p51kph_right",
     {1, 1, Mech::rider_brake, K::throttle_added_Nm, 500, 1000, Without::rider_rear_brake_after_throttle}},
    {"lowside_rear_brake_across_turn_in_58p91kph", {1, -1, Mech::rear_brake, K::rear_brake_set_Nm, 500, 1200}},
    {"lowside_rear_brake_long_clothoid_wet_78p21kph", {1, -1, Mech::rear_brake, K::rear_brake_set_Nm, 360, 840}},
    {"lowside_rear_brake_low_lean_142p71kph_right", {1, 1, Mech::rear_brake, K::rear_brake_set_Nm, 540, 1260}},
    {"lowside_rear_brake_squeeze_92p81kph_right", {1, 1, Mech::rear_brake, K::rear_brake_set_Nm, 600, 1400}},
    {"lowside_rear_brake_slalom_68p31kph", {1, -1, Mech::rear_brake, K::rear_brake_set_Nm, 500, 1300}},
    // The throttle-on-patch bands are those in which the patch is needed: the file without its patch stays up at the
    // file's torque and at the band's upper end (measured).
    {"lowside_throttle_patch_lane_change_exit_53p41kph_right",
     {1, 1, Mech::throttle_patch, K::throttle_added_Nm, 400, 600, Without::patch}},
    {"lowside_wet_cosine_lane_change_122p31kph_right", {0, 1, Mech::wet, K::wet_road_mu, 0.2501, 0.3501}},
    {"lowside_wet_turn_in_short_preview_44p81kph_right", {0, 1, Mech::wet, K::wet_road_mu, 0.4501, 0.6001, Without::preview}},
    // Added after the review (second round): a bar push added to the rider's steering (the band's push in N m, signed
    // as the file writes it; -40 N m and no push stay up).
    {"lowside_bar_push_wet_turn_66p31kph", {0, -1, Mech::bar_push, K::push_Nm, -130, -50, Without::push}},
    {"lowside_bar_push_lane_change_wet_77p41kph_right", {0, 1, Mech::bar_push, K::push_Nm, 100, 150, Without::push}},
};
// s with the one thing of w taken away.
rider::Scenario without(rider::Scenario s, Without w) {
  switch (w) {
    case Without::nothing: break;
    case Without::patch: s.road.patches.clear(); break;
    case Without::preview: s.rider.preview_time = rider::RiderOptions{}.preview_time; break;
    case Without::throttle: test::zero_actions(s, iu::tau_D, true); break;
    case Without::brake: test::zero_actions(s, iu::tau_Bf, false); break;
    case Without::push: test::zero_actions(s, iu::tau, true); break;
    case Without::rider_rear_brake_after_throttle: test::coast_after_throttle(s); break;
  }
  return s;
}
}  // namespace

BOOST_AUTO_TEST_CASE(the_part_lists_exactly_these_runs) {
  test::check_part_list(test::table_names(kRuns), test::kEighthLowsides, 20u);
}

BOOST_AUTO_TEST_CASE(each_run_shows_what_its_file_states) {
  std::set<long> speeds;
  int right = 0;
  for (const auto& [name, x] : kRuns) {
    // The part's speeds have two decimals, the last one 1 and the first one not 0 (docs/danger_history.md, "An eighth
    // fresh held-out set (2026-12-17)": the part's digit; no run seen before this set has a second decimal).
    const rider::Scenario s =
        test::check_part_file(name, test::Split::retired, "lowside", 2, speeds, [](double kph) { return test::eighth_set_speed(kph, 1); });
    test::check_in_band(name, s, {x.key, x.lo, x.hi});

    const test::Truth truth = test::plant_truth(s);
    const test::LowsideCause cause = test::check_lowside(name, s, truth, x.tyre, x.side);
    right += truth.e.fall_side > 0;
    test::check_lowside_mechanism(name, s, truth, cause, x.mech, x.tyre);
    // The part's front brakes lock before the impact (kappa_f <= -0.9, test::slip_extremes): the brake's torque beyond
    // what the road carries.
    if (x.mech == Mech::front_brake) BOOST_TEST(cause.sx.front_locked, name << ": the front never locks");
    if (x.without != Without::nothing) {
      test::check_taken_away(name, std::to_string(static_cast<int>(x.without)), test::plant_truth(without(s, x.without)),
                             danger::EventClass::safe);
    }
  }
  // Sides: 10 of the part's 20 runs fall to the right (docs/danger_history.md, the part's table).
  BOOST_TEST(right == 10);
}
