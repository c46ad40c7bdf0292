// The lowsides and four falls of the fifth fresh held-out danger set (docs/danger_history.md, "A fifth fresh held-out set
// (2026-12-16)", "Lowsides and four falls"): the scenario names, frozen with their plant-truth labels before any monitor
// ran on them. One of four parts made apart; danger_fifth_set.hpp joins them.
#pragma once

#include <set>
#include <string>

namespace moto::test {
inline const std::set<std::string> kFifthLowsidesAndFalls = {
    "lowside_front_brake_slalom_104kph",
    "lowside_front_brake_lane_change_wet_72p5kph_right",
    "lowside_front_brake_tight_turn_28kph_right",
    "lowside_patch_turn_in_134kph_right",
    "lowside_throttle_patch_lane_change_48p5kph",
    "lowside_wet_turn_in_clothoid_98kph",
    "lowside_lane_change_wet_140kph_right",
    "lowside_rear_brake_tight_turn_26kph",
    "lowside_engine_brake_wet_80p5kph_right",
    "lowside_slalom_patch_122kph_right",
    "lowside_front_brake_146kph_right",
    "lowside_u_turn_patch_24kph_right",
    "lowside_rear_brake_lane_change_wet_106kph_right",
    "fall_capsize_rear_brake_12p5kph",
    "fall_steer_lock_10p5kph",
    "fall_stall_turn_22p5kph_right",
    "fall_stop_no_foot_20p5kph",
};
}  // namespace moto::test
