// The part "Lowsides, rear tyre first, second part" of the eleventh fresh held-out danger set (docs/danger_history.md,
// "An eleventh fresh held-out set (2026-12-18)", "Lowsides, rear tyre first, second part"): the scenario names, frozen
// with their plant-truth labels before any monitor ran on them. Six lowsides whose cause is the rear tyre.
#pragma once

#include <set>
#include <string>

namespace moto::test {
inline const std::set<std::string> kEleventhLowsidesRear2 = {
    "lowside_both_brakes_rear_lock_steep_turn_88p35617kph_right",
    "lowside_eased_rear_lock_spin_up_wet_80p41327kph",
    "lowside_rear_brake_drag_patch_gradual_turn_101p28437kph",
    "lowside_throttle_painted_line_turn_50p36127kph_right",
    "lowside_throttle_slalom_second_reversal_wet_60p72847kph",
    "lowside_throttle_slow_slalom_second_reversal_27p36587kph_right",
};
}  // namespace moto::test
