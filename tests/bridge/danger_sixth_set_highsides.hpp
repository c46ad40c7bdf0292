// The highsides of the sixth fresh held-out danger set (docs/danger_history.md, "A sixth fresh held-out set
// (2026-12-16)", "Highsides"): the scenario names, frozen with their plant-truth labels before any monitor
// ran on them. One of six parts made apart; danger_sixth_set.hpp joins them.
#pragma once

#include <set>
#include <string>

namespace moto::test {
inline const std::set<std::string> kSixthHighsides = {
    "highside_rear_lock_65_5kph",
    "highside_rear_lock_86_5kph",
    "highside_rear_lock_92_5kph",
    "highside_rear_lock_75_5kph_right",
    "highside_rear_brake_stab_68_5kph",
    "highside_slalom_rear_lock_59_5kph_right",
    "highside_slalom_rear_lock_71_5kph",
    "highside_slalom_rear_lock_43_5kph",
    "highside_slalom_rear_lock_82_5kph_right",
    "highside_slalom_rear_lock_37_5kph_right",
    "highside_lane_change_rear_lock_53_5kph",
    "highside_lane_change_rear_lock_78_5kph_right",
    "highside_patch_rear_brake_89_5kph_right",
};
}  // namespace moto::test
