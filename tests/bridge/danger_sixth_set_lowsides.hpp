// The lowsides of the sixth fresh held-out danger set (docs/danger_history.md, "A sixth fresh held-out set
// (2026-12-16)", "Lowsides"): the scenario names, frozen with their plant-truth labels before any monitor
// ran on them. One of six parts made apart; danger_sixth_set.hpp joins them.
#pragma once

#include <set>
#include <string>

namespace moto::test {
inline const std::set<std::string> kSixthLowsides = {
    "lowside_front_brake_clothoid_88p5kph_right",
    "lowside_front_brake_lane_change_118p5kph",
    "lowside_front_brake_slalom_wet_52p5kph_right",
    "lowside_front_brake_squeeze_100p5kph_right",
    "lowside_front_brake_tight_turn_wet_28p7kph",
    "lowside_front_brake_turn_61p5kph",
    "lowside_front_brake_wet_137kph",
    "lowside_lane_change_wet_85p5kph",
    "lowside_patch_lane_change_exit_70p5kph",
    "lowside_patch_mid_turn_106p5kph_right",
    "lowside_patch_turn_entry_45p5kph",
    "lowside_rear_brake_held_wet_94p5kph",
    "lowside_rear_brake_slalom_wet_58p5kph",
    "lowside_rear_brake_tight_turn_wet_32p3kph_right",
    "lowside_slalom_wet_74p5kph_right",
    "lowside_throttle_patch_clothoid_39p5kph",
    "lowside_throttle_patch_wet_64p5kph_right",
    "lowside_throttle_slide_wet_49p5kph_right",
    "lowside_wet_tight_turn_in_21p3kph",
    "lowside_wet_turn_in_42p5kph",
    "lowside_wet_turn_in_clothoid_125kph_right",
};
}  // namespace moto::test
