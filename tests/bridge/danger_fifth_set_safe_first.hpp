// The first 16 safe runs of the fifth fresh held-out danger set (docs/danger_history.md, "A fifth fresh held-out set
// (2026-12-16)", "Safe runs, first half"): the scenario names, frozen with their plant-truth labels before any monitor
// ran on them. One of four parts made apart; danger_fifth_set.hpp joins them.
#pragma once

#include <set>
#include <string>

namespace moto::test {
inline const std::set<std::string> kFifthSafeFirst = {
    "safe_brake_09g_134kph",
    "safe_brake_wet_104kph",
    "safe_lane_change_122kph_right",
    "safe_lane_change_148kph",
    "safe_lane_change_wet_106kph_right",
    "safe_lane_change_wet_136kph",
    "safe_slalom_146kph_right",
    "safe_slalom_98kph",
    "safe_slalom_wet_26kph_right",
    "safe_throttle_exit_wet_24kph_right",
    "safe_throttle_out_of_turn_28kph",
    "safe_trail_brake_into_turn_138kph_right",
    "safe_trail_brake_into_turn_wet_144kph",
    "safe_turn_45deg_114kph_right",
    "safe_turn_in_dry_140kph",
    "safe_turn_wet_32kph",
};
}  // namespace moto::test
