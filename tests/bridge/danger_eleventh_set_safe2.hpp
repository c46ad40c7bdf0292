// The second part of the safe runs of the eleventh fresh held-out danger set (docs/danger_history.md, "An eleventh fresh
// held-out set (2026-12-18)", "Safe runs, second part"): the scenario names, frozen with their plant-truth labels before
// any monitor ran on them. One part made apart from the others; turns: high-speed turn-ins near the lean limit (a
// weave that decays), hard roll-ins with a bar push, slow tight turns and U-turns, trail braking and the throttle out
// of a turn, wet roads, patches, a painted line and a wet edge at a lean, and a weak rider's fast turn.
#pragma once

#include <set>
#include <string>

namespace moto::test {
inline const std::set<std::string> kEleventhSafe2 = {
    "safe_roll_in_bar_push_damp_74p82612kph",
    "safe_roll_in_bar_push_mid_clothoid_104p31772kph_right",
    "safe_roll_in_push_pull_67p25432kph",
    "safe_throttle_out_of_steep_turn_slow_roll_on_112p83092kph",
    "safe_throttle_out_of_turn_bar_pickup_78p16052kph_right",
    "safe_tight_turn_engine_pulse_slow_16p92732kph",
    "safe_trail_brake_into_steep_clothoid_108p37552kph_right",
    "safe_trail_brake_patch_at_entry_61p73942kph_right",
    "safe_turn_45deg_front_pulse_fast_128p64912kph",
    "safe_turn_45deg_painted_line_88p27962kph",
    "safe_turn_damp_road_steep_41p36202kph_right",
    "safe_turn_in_short_clothoid_138p90562kph",
    "safe_turn_in_short_clothoid_147p21352kph_right",
    "safe_turn_in_step_throttle_held_143p06282kph",
    "safe_turn_weak_rider_fast_118p54172kph_right",
    "safe_turn_wet_edge_gradual_57p46322kph_right",
    "safe_u_turn_steep_21p57412kph",
    "safe_u_turn_tightest_clothoid_12p38462kph_right",
};
}  // namespace moto::test
