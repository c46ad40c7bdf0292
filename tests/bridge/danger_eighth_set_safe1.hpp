// The first part of the safe runs of the eighth fresh held-out danger set (docs/danger_history.md, "An eighth fresh
// held-out set (2026-12-17)", "Safe runs, first part"): the scenario names, frozen with their plant-truth labels before
// any monitor ran on them. One of six parts made apart.
#pragma once

#include <set>
#include <string>

namespace moto::test {
inline const std::set<std::string> kEighthSafe1 = {
    "safe_brake_bar_push_92p16kph_right",
    "safe_brake_eased_patch_76p36kph",
    "safe_brake_engine_front_131p56kph",
    "safe_brake_onto_wet_98p26kph",
    "safe_brake_pulsed_112p36kph",
    "safe_brake_rear_first_very_wet_86p46kph",
    "safe_patch_upright_front_skid_81p66kph",
    "safe_rear_lock_long_upright_136p26kph",
    "safe_rear_lock_stepped_release_68p56kph_right",
    "safe_rear_lock_thrice_upright_24p46kph",
    "safe_rear_lock_tight_turn_27p36kph",
    "safe_stop_in_turn_walking_pace_31p46kph",
    "safe_throttle_patch_spin_41p26kph",
    "safe_throttle_then_brake_63p46kph",
    "safe_throttle_wheelspin_wet_54p16kph",
};
}  // namespace moto::test
