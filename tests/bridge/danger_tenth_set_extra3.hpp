// The extra part "Extra part: engine brake and throttle" of the tenth fresh held-out danger set
// (docs/danger_history.md, "A tenth fresh held-out set (2026-12-18)", "Extra part: engine brake and throttle"): the
// scenario names, frozen with their plant-truth labels before any monitor ran on them.
#pragma once

#include <set>
#include <string>

namespace moto::test {
inline const std::set<std::string> kTenthExtra3 = {
    "lowside_engine_brake_lane_change_swing_wet_72p3457kph_right",
};
}  // namespace moto::test
