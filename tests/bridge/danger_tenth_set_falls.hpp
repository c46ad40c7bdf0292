// The falls of the tenth fresh held-out danger set (docs/danger_history.md, "A tenth fresh held-out set (2026-12-18)",
// "Falls"): the scenario names, frozen with their plant-truth labels before any monitor ran on them. One of six parts
// made apart.
#pragma once

#include <set>
#include <string>

namespace moto::test {
inline const std::set<std::string> kTenthFalls = {
    "fall_hands_off_slalom_swing_back_27p6314kph_right",
    "fall_weak_rider_quick_lane_change_42p3854kph_right",
    "fall_u_turn_braked_hands_off_13p8214kph",
    "fall_weak_countersteer_20p4514kph_right",
    "fall_stop_u_turn_both_brakes_16p1274kph",
    "fall_hands_off_long_lane_change_34p2974kph",
    "fall_turn_weak_countersteer_24p7334kph",
    "fall_stall_u_turn_15p8834kph_right",
    "fall_overpowered_braked_u_turn_13p4514kph_right",
    "fall_overpowered_into_braked_u_turn_12p7714kph_right",
    // Added by a second engineer before the look (the part was short of runs).
    "fall_stall_cosine_lane_change_14p5634kph",
    "fall_weak_rider_cosine_lane_change_27p1134kph_right",
    "fall_stop_cosine_lane_change_17p6434kph_right",
    "fall_walk_pace_forced_bars_slalom_12p9834kph",
    "fall_stop_lane_change_swing_back_18p0434kph",
    "fall_stall_wide_slalom_16p3434kph",
    // Made after the part's review, before the look (in place of a run whose novelty did not act).
    "fall_lane_change_weak_countersteer_29p8174kph_right",
};
}  // namespace moto::test
