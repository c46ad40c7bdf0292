// The second part of the safe runs of the tenth fresh held-out danger set (docs/danger_history.md, "A tenth fresh
// held-out set (2026-12-18)", "Safe runs, second part"): the scenario names, frozen with their plant-truth labels before
// any monitor ran on them. One of six parts made apart; turns: steady 45 deg leans, curvature steps, turn-ins, tight
// turns (one below 24 km/h), hard roll-ins with a bar push, trail and engine braking, the throttle
// out of a turn and patches in turns.
#pragma once

#include <set>
#include <string>

namespace moto::test {
inline const std::set<std::string> kTenthSafe2 = {
    "safe_patch_in_tight_turn_front_pulses_32p8412kph",
    "safe_roll_in_bar_push_58p3452kph",
    "safe_roll_in_bar_push_96p7212kph_right",
    "safe_throttle_out_of_turn_painted_line_47p8152kph_right",
    "safe_throttle_out_of_turn_rear_overlap_63p4692kph",
    "safe_tight_turn_front_pulses_31p2652kph",
    "safe_tight_turn_hands_off_short_36p1492kph",
    "safe_tight_turn_slow_throttle_held_21p3852kph",
    "safe_tight_turn_speed_integral_rider_34p6872kph_right",
    "safe_tight_turn_throttle_blip_29p7452kph_right",
    "safe_trail_brake_engine_into_clothoid_91p5832kph_right",
    "safe_trail_brake_late_in_clothoid_82p3472kph",
    "safe_turn_45deg_path_integral_rider_84p6132kph",
    "safe_turn_45deg_brake_with_outward_push_81p3452kph",
    "safe_turn_bar_bias_held_71p9052kph_right",
    "safe_turn_in_step_tight_path_rider_68p5332kph_right",
};
}  // namespace moto::test
