// The second part of the safe runs of the eighth fresh held-out danger set (docs/danger_history.md, "An eighth fresh
// held-out set (2026-12-17)", "Safe runs, second part"): the scenario names, frozen with their plant-truth labels before
// any monitor ran on them. One of six parts made apart; turns: steady 45 deg leans, curvature steps, tight turns, trail
// brakes, throttle out of a turn and patches in turns.
#pragma once

#include <set>
#include <string>

namespace moto::test {
inline const std::set<std::string> kEighthSafe2 = {
    "safe_patch_gradual_in_turn_118p42kph_right",
    "safe_patch_in_tight_turn_wet_33p12kph",
    "safe_patch_in_trail_brake_entry_82p72kph_right",
    "safe_throttle_out_of_turn_45deg_67p92kph_right",
    "safe_throttle_pulse_on_grippy_strip_wet_78p42kph",
    "safe_throttle_pulses_in_turn_86p32kph_right",
    "safe_tight_turn_bar_push_out_28p92kph",
    "safe_trail_brake_into_tight_turn_wet_39p72kph_right",
    "safe_trail_brake_ramped_release_97p52kph",
    "safe_trail_brake_rear_only_into_turn_63p22kph_right",
    "safe_turn_45deg_rear_drag_76p12kph_right",
    "safe_turn_45deg_throttle_lift_93p42kph",
    "safe_turn_45deg_tight_41p52kph",
    "safe_turn_in_step_damp_throttle_shut_112p72kph",
    "safe_turn_in_step_tight_36p82kph_right",
    "safe_turn_tight_rear_brake_wet_31p62kph",
    "safe_u_turn_throttle_26p32kph",
};
}  // namespace moto::test
