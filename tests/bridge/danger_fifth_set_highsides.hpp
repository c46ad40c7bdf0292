// The highsides and seven falls of the fifth fresh held-out danger set (docs/danger_history.md, "A fifth fresh held-out set
// (2026-12-16)", "Highsides and seven falls"): the scenario names, frozen with their plant-truth labels before any monitor
// ran on them. One of four parts made apart; danger_fifth_set.hpp joins them.
#pragma once

#include <set>
#include <string>

namespace moto::test {
inline const std::set<std::string> kFifthHighsidesAndFalls = {
    "highside_rear_lock_91kph",
    "highside_rear_lock_83kph_right",
    "highside_rear_lock_103kph",
    "highside_rear_lock_37kph_right",
    "highside_rear_lock_117kph_right",
    "highside_rear_lock_39kph",
    "highside_patch_rear_brake_83_5kph_right",
    "highside_rear_brake_stab_49kph",
    "highside_rear_brake_stab_111kph",
    "fall_u_turn_hands_off_11_5kph",
    "fall_stall_turn_13_5kph_right",
    "fall_hands_off_slalom_15_5kph_right",
    "fall_hands_off_turn_entry_17_5kph_right",
    "fall_steer_forced_into_turn_21_5kph_right",
    "fall_steer_forced_out_of_turn_23_5kph_right",
    "fall_capsize_push_25_5kph",
};
}  // namespace moto::test
