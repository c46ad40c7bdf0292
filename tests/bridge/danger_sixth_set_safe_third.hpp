// The third part of the safe runs of the sixth fresh held-out danger set (docs/danger_history.md, "A sixth fresh held-out set
// (2026-12-16)", "Safe runs, third part"): the scenario names, frozen with their plant-truth labels before any monitor
// ran on them. One of six parts made apart; danger_sixth_set.hpp joins them.
#pragma once

#include <set>
#include <string>

namespace moto::test {
inline const std::set<std::string> kSixthSafeThird = {
    "safe_patch_upright_coast_66_5kph",
    "safe_patch_upright_brake_light_93_5kph",
    "safe_patch_upright_throttle_51_5kph",
    "safe_patch_in_turn_gentle_76_5kph",
    "safe_patch_in_turn_105_5kph_right",
    "safe_patch_in_turn_brake_light_44_5kph_right",
    "safe_rear_lock_short_upright_84_5kph",
    "safe_rear_lock_short_63_5kph_right",
    "safe_rear_lock_short_108_5kph",
    "safe_brake_in_turn_73_5kph",
    "safe_brake_in_turn_front_129kph_right",
    "safe_throttle_wet_lean_57_5kph",
    "safe_throttle_wet_lean_90_5kph_right",
    "safe_slow_push_12_3kph",
    "safe_walk_pace_turn_10_3kph",
    "safe_sweeper_147_5kph",
    "safe_mixed_patch_15s_99_5kph_right",
};
}  // namespace moto::test
