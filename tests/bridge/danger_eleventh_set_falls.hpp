// The falls of the eleventh fresh held-out danger set (docs/danger_history.md, "An eleventh fresh held-out set
// (2026-12-18)", "Falls"): the scenario names, frozen with their plant-truth labels before any monitor ran on them. One
// of the parts made apart.
#pragma once

#include <set>
#include <string>

namespace moto::test {
inline const std::set<std::string> kEleventhFalls = {
    "fall_hands_off_slalom_gate_33p07254kph",
    "fall_hands_off_lane_change_roll_back_28p65914kph_right",
    "fall_hands_off_push_slow_capsize_55p71654kph_right",
    "fall_walk_pace_braked_slalom_hands_off_11p63524kph",
    "fall_weak_rider_fast_slalom_50p13914kph_right",
    "fall_weak_rider_kick_fast_turn_45p91054kph_right",
    "fall_weak_rider_rear_slide_regrip_40p52834kph",
    "fall_weak_gain_rider_turn_30p41734kph",
    "fall_weak_gain_rider_lane_change_31p20574kph",
    "fall_forced_bars_after_roll_reversal_30p94414kph",
    "fall_forced_bars_slow_ramp_fast_60p35574kph_right",
    "fall_forced_bars_fast_slalom_52p55814kph",
    "fall_overpowered_out_of_fast_turn_46p33394kph_right",
    "fall_hands_off_fast_turn_pulse_hesitates_45p61594kph",
    "fall_fast_turn_weak_countersteer_48p26274kph_right",
    "fall_fast_slalom_weak_countersteer_42p70134kph",
    "fall_stall_tight_slalom_12p49934kph_right",
    "fall_stop_at_slalom_gate_19p27714kph_right",
};
}  // namespace moto::test
