// The third part of the safe runs of the ninth fresh held-out danger set (docs/danger_history.md, "A ninth fresh
// held-out set (2026-12-18)", "Safe runs, third part"): the scenario names, frozen with their plant-truth labels before
// any monitor ran on them. One of six parts made apart: transients (slaloms, lane changes at 100..150 km/h, chicanes,
// a short mixed ride, two slow transients below 24 km/h).
#pragma once

#include <set>
#include <string>

namespace moto::test {
inline const std::set<std::string> kNinthSafe3 = {
    "safe_slalom_walk_pace_11p258kph_right",
    "safe_lane_change_slow_19p468kph",
    "safe_lane_change_tight_rider_104p738kph_right",
    "safe_lane_change_entry_push_112p318kph",
    "safe_lane_change_brake_into_121p558kph_right",
    "safe_lane_change_early_rider_129p308kph",
    "safe_lane_change_hands_off_137p948kph_right",
    "safe_lane_change_two_lanes_146p508kph",
    "safe_slalom_gradual_patch_52p368kph_right",
    "safe_slalom_throttle_pulses_63p738kph",
    "safe_slalom_front_brake_pulses_74p198kph_right",
    "safe_slalom_stiff_rider_86p548kph",
    "safe_slalom_rear_brake_97p828kph_right",
    "safe_chicane_bar_push_44p628kph",
    "safe_chicane_late_rider_58p148kph_right",
    "safe_chicane_patch_middle_69p358kph",
    "safe_mixed_slalom_patch_16s_141p388kph_right",
};
}  // namespace moto::test
