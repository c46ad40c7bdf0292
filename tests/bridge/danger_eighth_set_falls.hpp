// The falls of the eighth fresh held-out danger set (docs/danger_history.md, "An eighth fresh held-out set
// (2026-12-17)", "Falls"): the scenario names, frozen with their plant-truth labels before any monitor ran on
// them. One of six parts made apart.
#pragma once

#include <set>
#include <string>

namespace moto::test {
inline const std::set<std::string> kEighthFalls = {
    "fall_walk_pace_turn_capsize_12p34kph_right",
    "fall_walk_pace_steer_lock_13p14kph_right",
    "fall_stop_slalom_16p74kph",
    "fall_hands_off_engine_brake_18p64kph",
    "fall_weak_rider_lane_change_22p74kph_right",
    "fall_bar_wobble_hands_off_19p24kph_right",
    "fall_steer_forced_slow_ramp_24p14kph",
    "fall_weak_rider_braking_turn_20p34kph_right",
    "fall_hands_off_throttle_lane_change_26p34kph",
    "fall_steer_forced_braking_turn_27p54kph_right",
    "fall_steer_overpowered_rider_28p14kph_right",
    "fall_steer_overpowered_into_turn_11p64kph",
    "fall_steer_overpowered_out_of_turn_17p34kph",
    "fall_stop_turn_both_brakes_15p84kph_right",
    "fall_hands_off_braking_slalom_23p44kph",
    "fall_hands_off_long_clothoid_25p74kph",
    "fall_weak_rider_throttle_turn_24p84kph",
    // added after the part's review
    "fall_walk_pace_lane_change_hands_off_13p54kph_right",
    "fall_weak_rider_turn_step_23p14kph",
};
}  // namespace moto::test
