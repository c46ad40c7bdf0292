// The first part of the safe runs of the ninth fresh held-out danger set (docs/danger_history.md, "A ninth fresh
// held-out set (2026-12-18)", "Safe runs, first part"): the scenario names, frozen with their plant-truth labels before
// any monitor ran on them. One of six parts made apart.
#pragma once

#include <set>
#include <string>

namespace moto::test {
inline const std::set<std::string> kNinthSafe1 = {
    "safe_brake_dry_strip_squeeze_wet_88p316kph",
    "safe_brake_painted_line_102p636kph",
    "safe_brake_rider_throttle_open_71p556kph",
    "safe_brake_stoppie_rear_lands_locked_96p476kph",
    "safe_rear_brake_pulsed_wet_118p276kph",
    "safe_rear_drag_patch_series_69p776kph",
    "safe_rear_lock_gradual_edge_86p916kph",
    "safe_rear_lock_grippy_strip_wet_63p196kph",
    "safe_rear_lock_rolling_in_steep_lean_52p736kph",
    "safe_rear_lock_steep_lean_68p436kph_right",
    "safe_rider_rear_lock_after_launch_12p316kph",
    "safe_throttle_burnout_front_brake_16p236kph",
    "safe_throttle_oily_strips_37p916kph",
    "safe_throttle_pulsed_wet_47p356kph",
    "safe_throttle_spin_bar_push_wet_54p596kph",
    "safe_throttle_spin_onto_dry_wet_57p836kph",
    "safe_throttle_wheelie_front_braked_33p136kph",
};
}  // namespace moto::test
