// The second part of the safe runs of the ninth fresh held-out danger set (docs/danger_history.md, "A ninth fresh
// held-out set (2026-12-18)", "Safe runs, second part"): the scenario names, frozen with their plant-truth labels before
// any monitor ran on them. One of six parts made apart; turns: steady 45 deg leans, curvature steps, turn-ins, tight
// turns (two below 24 km/h, one by a weak rider), trail braking, throttle out of a turn and patches in turns.
#pragma once

#include <set>
#include <string>

namespace moto::test {
inline const std::set<std::string> kNinthSafe2 = {
    "safe_patch_in_turn_45deg_stiff_rider_93p812kph_right",
    "safe_patch_in_u_turn_throttle_24p632kph",
    "safe_throttle_out_onto_wet_exit_54p712kph_right",
    "safe_tight_turn_clothoid_slow_22p162kph_right",
    "safe_tight_turn_engine_brake_26p872kph_right",
    "safe_tight_turn_rear_in_throttle_out_30p112kph",
    "safe_tight_turn_rear_pulses_33p572kph_right",
    "safe_tight_turn_weak_rider_20p452kph",
    "safe_trail_brake_rear_into_clothoid_62p382kph",
    "safe_trail_brake_to_throttle_76p252kph_right",
    "safe_turn_45deg_front_drag_88p732kph",
    "safe_turn_45deg_long_preview_103p482kph_right",
    "safe_turn_bar_wobble_52p712kph",
    "safe_turn_hands_off_short_74p182kph",
    "safe_turn_in_step_early_push_71p622kph",
    "safe_turn_in_step_throttle_on_58p312kph_right",
    "safe_turn_in_step_weak_rider_64p892kph_right",
};
}  // namespace moto::test
