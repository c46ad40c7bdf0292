// The lowsides of the tenth fresh held-out danger set (docs/danger_history.md, "A tenth fresh held-out set
// (2026-12-18)", "Lowsides"): the scenario names, frozen with their plant-truth labels before any monitor ran on
// them. One of six parts made apart.
#pragma once

#include <set>
#include <string>

namespace moto::test {
inline const std::set<std::string> kTenthLowsides = {
    "lowside_bar_kick_wet_straight_90p3151kph_right",
    "lowside_bar_push_u_turn_22p3151kph_right",
    "lowside_front_brake_pulsed_turn_59p4121kph",
    "lowside_front_brake_slow_lane_change_26p3151kph_right",
    "lowside_front_brake_wet_slow_turn_20p3151kph_right",
    "lowside_mixed_throttle_bar_push_wet_55p3151kph",
    "lowside_patch_mild_steep_turn_85p3151kph",
    "lowside_patch_short_ice_steep_turn_61p3151kph_right",
    "lowside_patch_u_turn_15p3151kph",
    "lowside_rear_brake_steep_turn_80p3151kph",
    "lowside_rider_rear_brake_hard_turn_in_63p3151kph_right",
    "lowside_rider_rear_brake_wet_turn_in_55p7151kph",
    "lowside_throttle_spin_wet_slow_lane_change_25p3151kph_right",
    "lowside_wet_turn_in_long_preview_70p3151kph_right",
    "lowside_wet_turn_in_weak_rider_60p3151kph",
};
}  // namespace moto::test
