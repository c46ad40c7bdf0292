// The front-tyre-first lowsides of the eleventh fresh held-out danger set (docs/danger_history.md, "An eleventh fresh
// held-out set (2026-12-18)", "Lowsides, front tyre first"): the scenario names, frozen with their plant-truth labels
// before any monitor ran on them. One part of the set, made apart from the others.
#pragma once

#include <set>
#include <string>

namespace moto::test {
inline const std::set<std::string> kEleventhLowsidesFront = {
    "lowside_bar_push_weak_rider_tight_turn_18p52121kph_right",
    "lowside_front_brake_wet_sweeper_143p61521kph",
    "lowside_patch_two_strips_steep_turn_70p61441kph",
    "lowside_patch_wet_edge_long_transition_124p57321kph_right",
    "lowside_wet_lane_change_swing_back_early_rider_70p85631kph_right",
};
}  // namespace moto::test
