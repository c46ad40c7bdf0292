// The third part of the safe runs of the tenth fresh held-out danger set (docs/danger_history.md, "A tenth fresh
// held-out set (2026-12-18)", "Safe runs, third part"): the scenario names, frozen with their plant-truth labels before
// any monitor ran on them. One of six parts made apart: transients (slaloms, lane changes at 100..150 km/h, chicanes (one hands off through a flick),
// two short mixed rides, two slow transients below 24 km/h, two roll reversals flicked by a bar push).
#pragma once

#include <set>
#include <string>

namespace moto::test {
inline const std::set<std::string> kTenthSafe3 = {
    "safe_lane_change_walk_pace_11p6428kph",
    "safe_chicane_slow_21p3478kph_right",
    "safe_chicane_flick_push_82p4168kph",
    "safe_slalom_flick_push_96p7038kph_right",
    "safe_chicane_hands_off_flick_71p9268kph_right",
    "safe_slalom_engine_brake_68p2718kph",
    "safe_lane_change_swerve_101p9368kph_right",
    "safe_lane_change_engine_brake_143p7128kph",
    "safe_mixed_slalom_18s_wet_108p5578kph_right",
    "safe_lane_change_reversal_line_121p4738kph_right",
    "safe_slalom_brake_throttle_alternate_88p1458kph_right",
    "safe_chicane_fast_early_rider_124p9778kph",
    "safe_lane_change_cosine_swerve_112p8438kph",
    "safe_slalom_rear_brake_pulses_118p6178kph",
    "safe_mixed_lane_change_in_lean_7s_139p4268kph_right",
    "safe_slalom_throttle_chop_84p3558kph",
    "safe_chicane_mid_flick_front_brake_93p6618kph_right",
};
}  // namespace moto::test
