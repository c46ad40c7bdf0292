// The second 16 safe runs of the fifth fresh held-out danger set (docs/danger_history.md, "A fifth fresh held-out set
// (2026-12-16)", "Safe runs, second half"): the scenario names, frozen with their plant-truth labels before any monitor
// ran on them. One of four parts made apart; danger_fifth_set.hpp joins them.
#pragma once

#include <set>
#include <string>

namespace moto::test {
inline const std::set<std::string> kFifthSafeSecond = {
    "safe_patch_upright_brake_133kph",
    "safe_patch_in_turn_short_83kph",
    "safe_patch_series_in_turn_121kph_right",
    "safe_patch_in_u_turn_19_5kph",
    "safe_rear_lock_short_91kph_right",
    "safe_rear_lock_short_39kph",
    "safe_rear_lock_short_wet_117kph",
    "safe_turn_in_wet_103kph_right",
    "safe_turn_in_wet_37kph",
    "safe_turn_tight_15_5kph_right",
    "safe_u_turn_17_5kph",
    "safe_u_turn_wet_23_5kph",
    "safe_slow_push_11_5kph",
    "safe_brake_in_turn_109kph_right",
    "safe_throttle_exit_wet_49kph_right",
    "safe_mixed_20s_127kph",
};
}  // namespace moto::test
