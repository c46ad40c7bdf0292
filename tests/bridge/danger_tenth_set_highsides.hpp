// The highsides of the tenth fresh held-out danger set (docs/danger_history.md, "A tenth fresh held-out set
// (2026-12-18)", "Highsides"): the scenario names, frozen with their plant-truth labels before any monitor ran on
// them. One of six parts made apart.
#pragma once

#include <set>
#include <string>

namespace moto::test {
inline const std::set<std::string> kTenthHighsides = {
    "highside_turn_bar_push_lean_ahead_rear_lock_59p1339kph",
    "highside_turn_bar_push_rolling_in_rear_lock_66p0739kph",
    "highside_lane_change_lean_back_bar_push_rear_lock_59p8869kph_right",
    "highside_cosine_lane_change_rear_lock_60p1339kph",
    "highside_cosine_lane_change_rear_lock_62p0339kph_right",
    "highside_cosine_lane_change_quick_rear_lock_45p1329kph_right",
    "highside_lane_change_slow_squeeze_rear_lock_60p2459kph_right",
    "highside_lane_change_slow_squeeze_rear_lock_59p6559kph",
    "highside_turn_rear_lock_grippy_patch_release_62p1419kph_right",
    "highside_slalom_second_swing_rear_lock_grippy_patch_release_54p0719kph",
    "highside_slalom_second_swing_rear_lock_grippy_patch_release_56p0489kph_right",
};
}  // namespace moto::test
