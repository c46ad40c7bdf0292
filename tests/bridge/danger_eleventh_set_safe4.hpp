// The fourth part of the safe runs of the eleventh fresh held-out danger set (docs/danger_history.md, "An eleventh fresh
// held-out set (2026-12-18)", "Safe runs, fourth part"): the scenario names, frozen with their plant-truth labels before
// any monitor ran on them. One part of several made apart: transients, each with a brake or throttle action placed at a
// roll reversal, where the machine rolls through upright (the rear locked through it in a slalom and in a damp lane
// change, throttle pulses lifting the front at a slalom's three reversals, the front grabbed in a lane change, both
// brakes grabbed in a chicane, the front locked at a wet slalom's reversal).
#pragma once

#include <set>
#include <string>

namespace moto::test {
inline const std::set<std::string> kEleventhSafe4 = {
    "safe_slalom_rear_lock_through_reversal_64p53108kph",
    "safe_lane_change_rear_lock_through_reversal_wet_88p47208kph_right",
    "safe_slalom_throttle_pulses_at_reversals_78p29608kph_right",
    "safe_lane_change_front_grab_at_reversal_123p41708kph",
    "safe_chicane_both_brakes_grab_at_reversal_101p06408kph",
    "safe_slalom_front_lock_at_reversal_wet_56p18708kph_right",
};
}  // namespace moto::test
