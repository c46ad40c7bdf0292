// The first part of the safe runs of the sixth fresh held-out danger set (docs/danger_history.md, "A sixth fresh held-out set
// (2026-12-16)", "Safe runs, first part"): the scenario names, frozen with their plant-truth labels before any monitor
// ran on them. One of six parts made apart; danger_sixth_set.hpp joins them.
#pragma once

#include <set>
#include <string>

namespace moto::test {
inline const std::set<std::string> kSixthSafeFirst = {
    "safe_brake_09g_123kph",
    "safe_brake_hard_85_5kph",
    "safe_brake_wet_112_5kph",
    "safe_brake_wet_70_5kph",
    "safe_mixed_14s_77_5kph",
    "safe_trail_brake_into_turn_143_5kph_right",
    "safe_trail_brake_into_turn_58_5kph_right",
    "safe_trail_brake_into_turn_wet_106_5kph",
    "safe_trail_brake_into_turn_wet_45_5kph_right",
    "safe_turn_45deg_137kph",
    "safe_turn_45deg_64_5kph",
    "safe_turn_45deg_97_5kph_right",
    "safe_turn_tight_18_5kph_right",
    "safe_turn_wet_52_5kph_right",
    "safe_turn_wet_91_5kph",
    "safe_u_turn_14_5kph",
    "safe_u_turn_damp_27_5kph_right",
};
}  // namespace moto::test
