// The first part of the safe runs of the seventh fresh held-out danger set (docs/danger_history.md, "A seventh fresh
// held-out set (2026-12-17)", "Safe runs, first part"): the scenario names, frozen with their plant-truth labels before
// any monitor ran on them. One of six parts made apart.
#pragma once

#include <set>
#include <string>

namespace moto::test {
inline const std::set<std::string> kSeventhSafeFirst = {
    "safe_brake_front_rear_wet_96p6kph",
    "safe_brake_grab_118p6kph",
    "safe_brake_grab_wet_62p6kph",
    "safe_brake_staged_141p6kph",
    "safe_engine_brake_upright_88p6kph",
    "safe_patch_upright_brake_exit_84p6kph",
    "safe_patch_upright_rear_lock_58p6kph",
    "safe_patch_upright_two_126p6kph",
    "safe_rear_lock_in_stop_102p6kph",
    "safe_rear_lock_short_upright_wet_66p6kph",
    "safe_rear_lock_turn_in_78p6kph_right",
    "safe_rear_lock_twice_52p6kph",
    "safe_stop_front_rear_wet_44p6kph",
    "safe_stop_rear_only_38p6kph",
    "safe_throttle_hard_wet_72p6kph",
    "safe_throttle_hard_wheelie_46p6kph",
    "safe_throttle_roll_on_108p6kph",
};
}  // namespace moto::test
