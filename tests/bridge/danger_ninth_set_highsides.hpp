// The highsides of the ninth fresh held-out danger set (docs/danger_history.md, "A ninth fresh held-out set
// (2026-12-18)", "Highsides"): the scenario names, frozen with their plant-truth labels before any monitor ran on
// them. One of six parts made apart.
#pragma once

#include <set>
#include <string>

namespace moto::test {
inline const std::set<std::string> kNinthHighsides = {
    "highside_lane_change_steep_lean_rear_lock_60p139kph",
    "highside_lane_change_steep_lean_rear_lock_65p279kph_right",
    "highside_lane_change_lean_back_patch_rear_lock_64p609kph_right",
    "highside_lane_change_patch_rear_lock_59p829kph",
    "highside_slalom_second_swing_patch_rear_lock_60p419kph_right",
    "highside_slalom_third_swing_patch_rear_lock_59p769kph",
    "highside_lane_change_patch_rear_lock_63p009kph_right",
    "highside_lane_change_lean_back_steep_lean_rear_lock_61p489kph",
    "highside_slalom_second_swing_steep_lean_rear_lock_60p879kph_right",
    "highside_lane_change_lean_back_hard_rear_lock_wet_58p709kph_right",
    "highside_lane_change_short_rear_lock_wet_63p409kph_right",
    "highside_lane_change_short_rear_lock_wet_55p209kph",
};
}  // namespace moto::test
