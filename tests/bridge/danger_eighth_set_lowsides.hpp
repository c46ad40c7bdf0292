// The lowsides of the eighth fresh held-out danger set (docs/danger_history.md, "An eighth fresh held-out
// set (2026-12-17)", "Lowsides"): the scenario names, frozen with their plant-truth labels before any monitor
// ran on them. One of six parts made apart.
#pragma once

#include <set>
#include <string>

namespace moto::test {
inline const std::set<std::string> kEighthLowsides = {
    "lowside_bar_push_lane_change_wet_77p41kph_right",
    "lowside_bar_push_wet_turn_66p31kph",
    "lowside_front_brake_long_clothoid_131p41kph",
    "lowside_front_brake_short_lane_change_exit_wet_108p51kph_right",
    "lowside_front_brake_slalom_second_cycle_63p71kph",
    "lowside_mixed_lane_change_throttle_wet_37p21kph",
    "lowside_patch_cosine_lane_change_57p61kph_right",
    "lowside_patch_hard_turn_74p61kph_right",
    "lowside_patch_slalom_second_cycle_88p91kph",
    "lowside_rear_brake_across_turn_in_58p91kph",
    "lowside_rider_drive_after_brake_wet_61p41kph",
    "lowside_rider_rear_brake_after_throttle_71p81kph",
    "lowside_rider_rear_brake_steady_turn_86p51kph_right",
    "lowside_rear_brake_long_clothoid_wet_78p21kph",
    "lowside_rear_brake_low_lean_142p71kph_right",
    "lowside_rear_brake_slalom_68p31kph",
    "lowside_rear_brake_squeeze_92p81kph_right",
    "lowside_throttle_patch_lane_change_exit_53p41kph_right",
    "lowside_wet_cosine_lane_change_122p31kph_right",
    "lowside_wet_turn_in_short_preview_44p81kph_right",
};
}  // namespace moto::test
