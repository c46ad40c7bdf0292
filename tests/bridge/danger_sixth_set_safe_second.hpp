// The second part of the safe runs of the sixth fresh held-out danger set (docs/danger_history.md, "A sixth fresh held-out set
// (2026-12-16)", "Safe runs, second part"): the scenario names, frozen with their plant-truth labels before any monitor
// ran on them. One of six parts made apart; danger_sixth_set.hpp joins them.
#pragma once

#include <set>
#include <string>

namespace moto::test {
inline const std::set<std::string> kSixthSafeSecond = {
    "safe_slalom_wet_59_5kph",
    "safe_slalom_89_5kph_right",
    "safe_slalom_wet_137_5kph",
    "safe_slalom_small_78_5kph_right",
    "safe_slalom_low_22_8kph",
    "safe_lane_change_140_5kph_right",
    "safe_lane_change_wet_119kph",
    "safe_lane_change_wet_101_5kph_right",
    "safe_lane_change_53_5kph",
    "safe_lane_change_wet_68_5kph_right",
    "safe_throttle_out_of_turn_71_5kph_right",
    "safe_throttle_exit_wet_46_5kph",
    "safe_turn_in_step_128_5kph_right",
    "safe_turn_in_clothoid_92_5kph",
    "safe_turn_in_clothoid_wet_110_5kph_right",
    "safe_turn_in_step_wet_65_5kph",
    "safe_mixed_15s_104_5kph_right",
};
}  // namespace moto::test
