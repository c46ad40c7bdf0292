// The part "Lowsides, front tyre first, second part" of the eleventh fresh held-out danger set (docs/danger_history.md,
// "An eleventh fresh held-out set (2026-12-18)", "Lowsides, front tyre first, second part"): the scenario names, frozen
// with their plant-truth labels before any monitor ran on them.
#pragma once

#include <set>
#include <string>

namespace moto::test {
inline const std::set<std::string> kEleventhLowsidesFront2 = {
    "lowside_bar_kick_steep_turn_58p69055kph_right",
    "lowside_bar_kick_steep_turn_75p13245kph",
    "lowside_front_brake_slow_slalom_reversal_26p41185kph_right",
    "lowside_front_brake_trail_clothoid_62p31475kph_right",
    "lowside_front_brake_walking_slalom_reversal_18p27645kph",
    "lowside_painted_line_steep_turn_86p04215kph_right",
};
}  // namespace moto::test
