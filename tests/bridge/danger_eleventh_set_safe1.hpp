// The first part of the safe runs of the eleventh fresh held-out danger set (docs/danger_history.md, "An eleventh fresh
// held-out set (2026-12-18)", "Safe runs, first part"): the scenario names, frozen with their plant-truth labels before
// any monitor ran on them. One part of the set, made apart from the others; after its read-only review five runs were taken
// out and seven added (not reviewed read-only again).
#pragma once

#include <set>
#include <string>

namespace moto::test {
inline const std::set<std::string> kEleventhSafe1 = {
    "safe_brake_both_three_tar_strips_82p64916kph",
    "safe_brake_both_wet_drying_gradual_edge_87p91536kph",
    "safe_brake_front_slow_squeeze_to_lift_limit_110p27856kph",
    "safe_brake_front_slow_squeeze_turn_to_lift_limit_80p31406kph_right",
    "safe_brake_front_slow_squeeze_wet_93p41276kph",
    "safe_brake_rear_held_by_throttle_wet_71p53216kph",
    "safe_engine_brake_ramped_mild_lean_wet_70p52706kph",
    "safe_engine_brake_upright_wet_76p84596kph",
    "safe_launch_hard_no_wheelie_19p63416kph",
    "safe_launch_hard_spin_patch_24p16836kph",
    "safe_rear_brake_wet_drying_gradual_edge_80p62106kph",
    "safe_rear_lock_mild_lean_front_drag_77p10836kph_right",
    "safe_rear_lock_steep_after_engine_brake_67p04536kph",
    "safe_rear_lock_steep_front_drag_65p38276kph_right",
    "safe_rider_capped_rear_brake_after_launch_17p35206kph",
    "safe_rider_capped_rear_brake_after_throttle_wet_50p24806kph_right",
    "safe_rider_capped_throttle_after_trail_brake_wet_75p18306kph",
    "safe_rider_own_throttle_spin_after_braking_wet_61p72936kph",
    "safe_rider_slow_speed_loop_after_trail_brake_wet_68p73506kph_right",
    "safe_rider_weak_rear_lock_mild_lean_64p93116kph",
};
}  // namespace moto::test
