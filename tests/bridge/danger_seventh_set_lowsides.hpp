// The lowsides of the seventh fresh held-out danger set (docs/danger_history.md, "A seventh fresh held-out
// set (2026-12-17)", "Lowsides"): the scenario names, frozen with their plant-truth labels before any monitor
// ran on them. One of six parts made apart.
#pragma once

#include <set>
#include <string>

namespace moto::test {
inline const std::set<std::string> kSeventhLowsides = {
    "lowside_both_brakes_turn_77p1kph_right",
    "lowside_front_brake_clothoid_wet_101p1kph",
    "lowside_front_brake_deep_lean_55p1kph",
    "lowside_front_brake_grab_93p1kph",
    "lowside_mixed_throttle_spin_wet_52p1kph",
    "lowside_patch_clothoid_entry_103p1kph",
    "lowside_patch_gradual_67p1kph_right",
    "lowside_patch_slalom_first_swing_44p1kph",
    "lowside_patch_tight_turn_wet_36p1kph_right",
    "lowside_rear_brake_clothoid_71p1kph_right",
    "lowside_rear_brake_hard_turn_47p1kph_right",
    "lowside_rear_brake_lane_change_65p1kph",
    "lowside_rear_brake_patch_held_87p1kph",
    "lowside_throttle_patch_ramped_81p1kph",
    "lowside_throttle_patch_slalom_61p1kph_right",
    "lowside_throttle_patch_tight_turn_33p1kph",
    "lowside_throttle_slide_clothoid_42p1kph",
    "lowside_wet_short_lane_change_59p1kph_right",
    "lowside_wet_tight_turn_in_clothoid_27p1kph_right",
    "lowside_wet_turn_in_long_clothoid_113p1kph_right",
};
}  // namespace moto::test
