// The falls of the ninth fresh held-out danger set (docs/danger_history.md, "A ninth fresh held-out set
// (2026-12-18)", "Falls"): the scenario names, frozen with their plant-truth labels before any monitor ran on
// them. One of six parts made apart.
#pragma once

#include <set>
#include <string>

namespace moto::test {
inline const std::set<std::string> kNinthFalls = {
    "fall_weak_rider_kick_out_of_turn_25p374kph_right",
    "fall_weak_rider_kick_out_of_right_turn_23p574kph",
    "fall_weak_rider_kick_into_left_turn_29p774kph",
    "fall_weak_rider_kick_braking_26p174kph",
    "fall_weak_rider_kick_lane_change_24p374kph_right",
    "fall_weak_rider_kick_walk_pace_13p374kph_right",
    "fall_weak_rider_kick_throttle_27p574kph",
    "fall_weak_rider_kick_turn_entry_27p174kph_right",
    "fall_weak_rider_kick_walk_pace_14p874kph",
    "fall_weak_rider_kick_lane_change_23p274kph",
    "fall_weak_rider_kick_throttle_28p974kph_right",
    "fall_walk_pace_steer_out_of_turn_12p874kph",
    "fall_walk_pace_steer_out_of_turn_11p974kph_right",
    "fall_weak_rider_braked_slow_turn_15p374kph",
    "fall_stall_lane_change_14p974kph_right",
    "fall_stall_slalom_15p174kph",
    "fall_stop_front_brake_slalom_17p674kph_right",
};
}  // namespace moto::test
