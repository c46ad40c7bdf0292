// The second part of the falls of the eleventh fresh held-out danger set (docs/danger_history.md, "An eleventh fresh
// held-out set (2026-12-18)", "Falls, second part"): the scenario
// names, frozen with their plant-truth labels before any monitor ran on them. One part made apart from the others.
#pragma once

#include <set>
#include <string>

namespace moto::test {
inline const std::set<std::string> kEleventhFalls2 = {
    "fall_hands_off_front_brake_turn_22p61204kph_right",
    "fall_hands_off_front_brake_turn_entry_33p31204kph",
    "fall_hands_off_front_brake_lane_change_24p41204kph_right",
    "fall_u_turn_weak_countersteer_14p21204kph",
    "fall_turn_entry_weak_countersteer_27p41204kph",
};
}  // namespace moto::test
