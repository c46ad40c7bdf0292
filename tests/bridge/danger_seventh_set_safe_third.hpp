// The third part of the safe runs of the seventh fresh held-out danger set (docs/danger_history.md, "A seventh fresh
// held-out set (2026-12-17)", "Safe runs, third part"): the scenario names, frozen with their plant-truth labels before
// any monitor ran on them. One of six parts made apart: transients (slaloms, lane changes at 100..150 km/h, chicanes,
// a short mixed ride).
#pragma once

#include <set>
#include <string>

namespace moto::test {
inline const std::set<std::string> kSeventhSafeThird = {
    "safe_slalom_throttle_68_8kph",
    "safe_slalom_front_brake_84_8kph_right",
    "safe_slalom_rear_brake_wet_56_8kph",
    "safe_slalom_patch_116_8kph_right",
    "safe_slalom_quick_40_8kph_right",
    "safe_slalom_wide_134_8kph",
    "safe_lane_change_cosine_126_8kph",
    "safe_lane_change_front_brake_104_8kph_right",
    "safe_lane_change_throttle_112_8kph",
    "safe_lane_change_patch_144_8kph_right",
    "safe_lane_change_rear_brake_138_8kph_right",
    "safe_lane_change_wet_front_brake_120_8kph",
    "safe_chicane_62_8kph",
    "safe_chicane_wet_46_8kph_right",
    "safe_chicane_92_8kph_right",
    "safe_chicane_slow_30_8kph",
    "safe_mixed_slalom_patch_14s_76_8kph",
};
}  // namespace moto::test
