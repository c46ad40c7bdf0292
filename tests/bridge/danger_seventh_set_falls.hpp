// The falls of the seventh fresh held-out danger set (docs/danger_history.md, "A seventh fresh held-out set
// (2026-12-17)", "Falls"): the scenario names, frozen with their plant-truth labels before any monitor ran on
// them. One of six parts made apart.
#pragma once

#include <set>
#include <string>

namespace moto::test {
inline const std::set<std::string> kSeventhFalls = {
    "fall_walk_pace_capsize_10p4kph_right",
    "fall_steer_forced_into_u_turn_14p4kph_right",
    "fall_steer_lock_braking_11p4kph",
    "fall_steer_flick_16p4kph_right",
    "fall_steer_forced_lane_change_22p4kph",
    "fall_steer_forced_slalom_19p4kph_right",
    "fall_steer_forced_wet_26p4kph",
    "fall_steer_forced_throttle_17p4kph_right",
    "fall_weak_rider_slalom_18p4kph",
    "fall_hands_off_cosine_lane_change_24p4kph_right",
    "fall_hands_off_throttle_turn_27p4kph",
    "fall_hands_off_slalom_31p4kph_right",
    "fall_stop_lane_change_15p4kph_right",
    "fall_steer_forced_out_of_u_turn_12p4kph",
    "fall_weak_rider_turn_entry_21p4kph_right",
    "fall_stop_forced_bars_20p4kph_right",
    "fall_hands_off_braking_lane_change_29p4kph",
    "fall_hands_off_turn_step_33p4kph_right",
};
}  // namespace moto::test
