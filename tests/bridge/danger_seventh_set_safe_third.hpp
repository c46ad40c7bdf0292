// The third part of the safe runs of the seventh fresh held-out danger set (docs/danger_history.md, "A seventh fresh
// held-out set (2026-12-17)", "Safe runs, third part"): the scenario names, frozen with their plant-truth labels before
// any monitor ran on them. One of six parts made apart: transients (slaloms, lane changes at 100..150 km/h, chicanes,
// a short mixed ride).
#pragma once

#include <set>
#include <string>

namespace moto::test {
inline const std::set<std::string> kSeventhSafeThird = {
    "safe_slalom_throttle_68p8kph",
    "safe_slalom_front_brake_84p8kph_right",
    "safe_slalom_rear_brake_wet_56p8kph",
    "safe_slalom_patch_116p8kph_right",
    "safe_slalom_quick_40p8kph_right",
    "safe_slalom_wide_134p8kph",
    "safe_lane_change_cosine_126p8kph",
    "safe_lane_change_front_brake_104p8kph_right",
    "safe_lane_change_throttle_112p8kph",
    "safe_lane_change_patch_144p8kph_right",
    "safe_lane_change_rear_brake_138p8kph_right",
    "safe_lane_change_wet_front_brake_120p8kph",
    "safe_chicane_62p8kph",
    "safe_chicane_wet_46p8kph_right",
    "safe_chicane_92p8kph_right",
    "safe_chicane_slow_30p8kph",
    "safe_mixed_slalom_patch_14s_76p8kph",
};
}  // namespace moto::test
