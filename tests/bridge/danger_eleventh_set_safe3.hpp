// The third part of the safe runs of the eleventh fresh held-out danger set (docs/danger_history.md, "An eleventh fresh
// held-out set (2026-12-18)", "Safe runs, third part"): the scenario names, frozen with their plant-truth labels before
// any monitor ran on them. One of the set's parts made apart: transients (lane changes, slaloms and chicanes near the
// lean limit, a roll reversal with a bar push, a quick flick and a hard roll-in, hands-off stretches caught, kicks on
// the bars ridden out, a limited rider's overshoot cut by a kick, a mixed ride). 14 runs: the part's 18 as frozen less
// the four taken out after its review (the subsection's "Mended after the review").
#pragma once

#include <set>
#include <string>

namespace moto::test {
inline const std::set<std::string> kEleventhSafe3 = {
    "safe_lane_change_near_limit_wet_88p52718kph",
    "safe_lane_change_near_limit_36p41278kph_right",
    "safe_slalom_near_limit_wet_131p26948kph",
    "safe_chicane_near_limit_138p06528kph",
    "safe_chicane_near_limit_wet_42p93178kph_right",
    "safe_chicane_first_reversal_push_wet_74p60958kph",
    "safe_lane_change_cosine_hard_roll_in_52p14738kph_right",
    "safe_lane_change_hands_off_lean_in_123p84558kph_right",
    "safe_lane_change_kick_wet_48p27368kph",
    "safe_chicane_kick_at_gate_limited_rider_86p95018kph_right",
    "safe_slalom_kick_inward_116p47098kph",
    "safe_mixed_slalom_8s_damp_79p05408kph_right",
    "safe_slalom_quick_flick_wet_33p71458kph_right",
    "safe_slalom_hands_off_reversal_101p69238kph",
};
}  // namespace moto::test
