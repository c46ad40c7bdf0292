// The rear-tyre-first lowsides of the eleventh fresh held-out danger set (docs/danger_history.md, "An eleventh fresh
// held-out set (2026-12-18)", "Lowsides, rear tyre first"): the scenario names, frozen with their plant-truth labels
// before any monitor ran on them. One part made apart from the others.
#pragma once

#include <set>
#include <string>

namespace moto::test {
inline const std::set<std::string> kEleventhLowsidesRear = {
    "lowside_engine_brake_lane_change_exit_low_grip_80p11573kph_right",
    "lowside_engine_brake_low_grip_turn_66p50213kph",
    "lowside_rear_brake_lane_change_roll_in_62p14273kph",
    "lowside_rear_brake_ramped_fast_steep_turn_104p52613kph_right",
    "lowside_rear_lock_regrip_throttle_two_stage_71p05153kph_right",
    "lowside_rider_rear_brake_fast_turn_in_122p47793kph",
    "lowside_throttle_roll_on_wet_turn_44p72193kph_right",
    "lowside_throttle_spin_wet_u_turn_18p26533kph_right",
};
}  // namespace moto::test
