// The third part of the safe runs of the eighth fresh held-out danger set (docs/danger_history.md, "An eighth fresh
// held-out set (2026-12-17)", "Safe runs, third part"): the scenario names, frozen with their plant-truth labels before
// any monitor ran on them. One of six parts made apart: transients (slaloms, lane changes at 100..150 km/h, chicanes,
// a short mixed ride).
#pragma once

#include <set>
#include <string>

namespace moto::test {
inline const std::set<std::string> kEighthSafe3 = {
    "safe_slalom_weak_rider_72p38kph",
    "safe_slalom_two_patches_94p58kph_right",
    "safe_slalom_bar_push_58p48kph",
    "safe_slalom_both_brakes_102p38kph",
    "safe_slalom_throttle_wet_48p78kph_right",
    "safe_lane_change_both_brakes_108p48kph",
    "safe_lane_change_cosine_front_brake_132p18kph_right",
    "safe_lane_change_bar_push_146p38kph",
    "safe_lane_change_two_patches_wet_114p58kph_right",
    "safe_lane_change_late_rider_124p78kph",
    "safe_lane_change_throttle_wet_138p38kph_right",
    "safe_chicane_trail_brake_66p38kph",
    "safe_chicane_patch_exit_54p78kph_right",
    "safe_chicane_both_brakes_wet_78p58kph",
    "safe_chicane_rear_trail_36p48kph_right",
    "safe_mixed_slalom_push_12s_wet_90p18kph_right",
};
}  // namespace moto::test
