// The second part of the safe runs of the seventh fresh held-out danger set (docs/danger_history.md, "A seventh fresh
// held-out set (2026-12-17)", "Safe runs, second part"): the scenario names, frozen with their plant-truth labels before
// any monitor ran on them. One of six parts made apart; turns: steady 45 deg leans, curvature steps, turn-ins, tight
// turns, trail brakes, throttle out of a turn and patches in turns.
#pragma once

#include <set>
#include <string>

namespace moto::test {
inline const std::set<std::string> kSeventhSafeSecond = {
    "safe_brake_in_tight_turn_29p2kph_right",
    "safe_patch_in_clothoid_wet_72p2kph",
    "safe_patch_in_turn_45deg_92p2kph",
    "safe_patch_in_turn_throttle_57p2kph",
    "safe_patch_pair_in_turn_97p2kph_right",
    "safe_patch_turn_entry_48p2kph_right",
    "safe_throttle_out_of_turn_108p2kph_right",
    "safe_trail_brake_both_into_turn_68p2kph",
    "safe_trail_brake_into_clothoid_102p2kph_right",
    "safe_trail_brake_into_tight_turn_34p2kph",
    "safe_trail_brake_stepped_release_88p2kph_right",
    "safe_turn_45deg_bar_nudge_84p2kph",
    "safe_turn_45deg_damp_118p2kph_right",
    "safe_turn_in_clothoid_short_61p2kph_right",
    "safe_turn_in_step_76p2kph_right",
    "safe_turn_in_step_wet_132p2kph",
    "safe_u_turn_rear_drag_21p2kph",
};
}  // namespace moto::test
