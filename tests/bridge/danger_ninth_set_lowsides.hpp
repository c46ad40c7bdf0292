// The lowsides of the ninth fresh held-out danger set (docs/danger_history.md, "A ninth fresh held-out set
// (2026-12-18)", "Lowsides"): the scenario names, frozen with their plant-truth labels before any monitor ran on
// them. One of six parts made apart.
#pragma once

#include <set>
#include <string>

namespace moto::test {
inline const std::set<std::string> kNinthLowsides = {
    "lowside_bar_push_wet_long_clothoid_92p131kph_right",
    "lowside_bar_push_wet_slalom_second_swing_61p271kph",
    "lowside_engine_brake_dry_steep_turn_71p321kph_right",
    "lowside_engine_brake_patch_turn_58p641kph",
    "lowside_front_brake_fast_lane_change_148p611kph_right",
    "lowside_front_brake_fast_slalom_151p891kph",
    "lowside_front_brake_turn_in_step_83p411kph_right",
    "lowside_mixed_bar_push_patch_68p551kph_right",
    "lowside_patch_ice_sweeper_151p231kph_right",
    "lowside_patch_short_hard_turn_52p611kph",
    "lowside_rear_brake_across_lane_change_61p851kph_right",
    "lowside_rear_brake_rolling_in_hard_turn_44p771kph_right",
    "lowside_rear_brake_rolling_in_steep_clothoid_57p331kph",
    "lowside_rear_brake_u_turn_19p331kph_right",
    "lowside_rear_brake_wet_sweeper_131p571kph_right",
    "lowside_rider_rear_brake_slalom_76p181kph",
    "lowside_throttle_patch_fast_sweeper_112p341kph",
    "lowside_throttle_patch_hard_turn_49p171kph",
    "lowside_wet_long_clothoid_hard_turn_101p571kph",
    "lowside_wet_swerve_95p311kph_right",
    "lowside_wet_u_turn_23p151kph",
};
}  // namespace moto::test
