// The highsides of the seventh fresh held-out danger set (docs/danger_history.md, "A seventh fresh held-out set
// (2026-12-17)", "Highsides"): the scenario names, frozen with their plant-truth labels before any monitor ran on
// them. One of six parts made apart.
#pragma once

#include <set>
#include <string>

namespace moto::test {
inline const std::set<std::string> kSeventhHighsides = {
    "highside_rear_lock_clothoid_74p9kph",
    "highside_rear_lock_clothoid_61p9kph_right",
    "highside_rear_lock_wet_81p9kph",
    "highside_slalom_second_swing_rear_lock_56p9kph",
    "highside_slalom_second_swing_rear_lock_78p9kph_right",
    "highside_slalom_second_swing_rear_lock_wet_64p9kph",
    "highside_lane_change_lean_back_rear_lock_66p9kph_right",
    "highside_rear_lock_damp_76p9kph",
    "highside_rear_lock_damp_68p9kph",
    "highside_lane_change_lean_back_rear_lock_45p9kph",
    "highside_rear_lock_turn_33p9kph_right",
    "highside_rear_lock_turn_39p9kph",
};
}  // namespace moto::test
