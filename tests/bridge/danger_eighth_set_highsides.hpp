// The highsides of the eighth fresh held-out danger set (docs/danger_history.md, "An eighth fresh held-out set
// (2026-12-17)", "Highsides"): the scenario names, frozen with their plant-truth labels before any monitor ran on
// them. One of six parts made apart. Five of the 12 frozen runs were dropped after the set's review: their claimed
// novelty (a stab for the lock, a wet road) did not act on the plant (docs/danger_history.md, the same section).
#pragma once

#include <set>
#include <string>

namespace moto::test {
inline const std::set<std::string> kEighthHighsides = {
    "highside_slalom_third_swing_rear_lock_57p59kph_right",
    "highside_slalom_third_swing_rear_lock_48p39kph",
    "highside_slalom_third_swing_rear_brake_stab_wet_59p39kph",
    "highside_lane_change_rear_lock_wet_51p19kph",
    "highside_lane_change_lean_back_rear_brake_stab_49p29kph_right",
    "highside_lane_change_lean_back_rear_brake_stab_wet_57p79kph",
    "highside_patch_rear_brake_74p19kph",
    // added after the review: a run whose novelty acts (the dry patch at the release; without it a lowside)
    "highside_rear_lock_dry_patch_release_wet_64p29kph_right",
    // added after the review: a run whose novelty acts (the trailing front brake; without it a lowside)
    "highside_rear_lock_front_brake_trailing_66p49kph_right",
    // added after the review (the second time): the dry-patch release in a lane change (without the patch a lowside)
    "highside_lane_change_rear_lock_dry_patch_release_wet_61p39kph_right",
};
}  // namespace moto::test
