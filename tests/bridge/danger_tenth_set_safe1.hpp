// The first part of the safe runs of the tenth fresh held-out danger set (docs/danger_history.md, "A tenth fresh
// held-out set (2026-12-18)", "Safe runs, first part"): the scenario names, frozen with their plant-truth labels before
// any monitor ran on them. One of six parts made apart.
#pragma once

#include <set>
#include <string>

namespace moto::test {
inline const std::set<std::string> kTenthSafe1 = {
    "safe_brake_both_wheels_locked_patch_87p3836kph",
    "safe_brake_both_wheels_locked_wet_72p9546kph",
    "safe_brake_front_gradual_edge_88p6136kph",
    "safe_brake_front_lock_patch_68p7156kph",
    "safe_rear_lock_ended_by_front_release_84p2936kph",
    "safe_rear_lock_into_spin_wet_62p7856kph",
    "safe_rear_lock_steep_bar_push_in_66p4126kph",
    "safe_rear_lock_steep_bar_push_out_71p8636kph_right",
    "safe_rider_fast_speed_loop_rear_lock_wet_81p0926kph",
    "safe_rider_rear_lock_after_spin_wet_76p3416kph",
    "safe_rider_speed_integral_rear_lock_wet_57p3426kph",
    "safe_stop_then_launch_spin_wet_46p8216kph",
    "safe_stop_then_launch_wheelie_44p5636kph",
    "safe_stop_to_walking_pace_launch_29p7436kph",
    "safe_throttle_painted_line_43p8156kph",
    "safe_throttle_spin_gradual_edge_52p9426kph",
    "safe_throttle_spin_onto_dry_gradual_edge_wet_54p1836kph",
};
}  // namespace moto::test
