// The extra part "gradual grip loss" of the tenth fresh held-out danger set (docs/danger_history.md, "A tenth fresh
// held-out set (2026-12-18)", "Extra part: gradual grip loss"): the scenario names, frozen with their plant-truth
// labels before any monitor ran on them. A machine held at a lean while the road's friction falls under it over a
// long transition (docs/danger.md, "Road friction").
#pragma once

#include <set>
#include <string>

namespace moto::test {
inline const std::set<std::string> kTenthExtra2 = {
    "lowside_front_brake_patch_gradual_turn_66p2365kph_right",
    "lowside_patch_gradual_lane_change_exit_88p6145kph",
    "lowside_patch_gradual_long_clothoid_72p4135kph_right",
    "lowside_patch_gradual_steady_turn_95p3215kph",
};
}  // namespace moto::test
