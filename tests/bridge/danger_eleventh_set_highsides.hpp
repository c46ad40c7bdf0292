// The highsides of the eleventh fresh held-out danger set (docs/danger_history.md, "An eleventh fresh held-out set
// (2026-12-18)", "Highsides"): the scenario names, frozen with their plant-truth labels before any monitor ran on
// them. One of the parts made apart; mended after its review (four runs dropped, one added).
#pragma once

#include <set>
#include <string>

namespace moto::test {
inline const std::set<std::string> kEleventhHighsides = {
    "highside_lane_change_steep_lean_rear_lock_62p38419kph",
    "highside_slalom_first_swing_steep_lean_rear_lock_64p17329kph_right",
    "highside_two_stage_slalom_rear_lock_108p46259kph_right",
    "highside_two_stage_lane_change_rear_lock_104p09179kph_right",
    "highside_two_stage_wide_slalom_rear_lock_99p84219kph",
    "highside_fast_wide_slalom_second_swing_rear_lock_124p31709kph",  // added after the review
};
}  // namespace moto::test
