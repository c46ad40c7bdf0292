// The falls of the sixth fresh held-out danger set (docs/danger_history.md, "A sixth fresh held-out set
// (2026-12-16)", "Falls"): the scenario names, frozen with their plant-truth labels before any monitor
// ran on them. One of six parts made apart; danger_sixth_set.hpp joins them.
#pragma once

#include <set>
#include <string>

namespace moto::test {
inline const std::set<std::string> kSixthFalls = {
    "fall_capsize_push_12_8kph",
    "fall_capsize_push_30_5kph",
    "fall_capsize_rear_brake_14_5kph_right",
    "fall_capsize_throttle_11_2kph",
    "fall_steer_lock_10_8kph_right",
    "fall_stall_turn_front_brake_18_5kph",
    "fall_stop_no_foot_26_5kph",
    "fall_hands_off_slalom_27_5kph",
    "fall_hands_off_turn_entry_29_5kph",
    "fall_u_turn_hands_off_12_2kph_right",
    "fall_hands_off_lane_change_31_5kph_right",
    "fall_steer_forced_into_turn_32_5kph",
    "fall_steer_forced_out_of_turn_35_5kph",
    "fall_tight_turn_tightened_24_5kph_right",
    "fall_hands_off_turn_38_5kph_right",
    "fall_hands_off_lane_change_wet_33_5kph",
    "fall_hands_off_braking_turn_28_5kph_right",
};
}  // namespace moto::test
