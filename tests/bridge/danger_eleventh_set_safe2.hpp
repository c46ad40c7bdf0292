// The second part of the safe runs of the eleventh fresh held-out danger set (docs/danger_history.md, "An eleventh fresh
// held-out set (2026-12-18)", "Safe runs, second part"): the scenario names, frozen with their plant-truth labels before
// any monitor ran on them. One part made apart from the others; turns. Seven runs kept after the part's read-only
// review (a front brake pulse at a high-speed lean, two hard roll-ins with a bar push, a trail brake with the throttle
// left on, a throttle exit with a bar torque, a painted line at a lean, a weak rider's fast turn) and eight made after
// it as replacements: slow-steering riders' turn-ins on wet and damp roads, small throttle pulses in long wet and damp
// sweepers, a throttle exit with a bar push into the turn, a wet throttle exit by a rider with a lazy speed loop and a
// wet trail brake by a rider with a fast one.
#pragma once

#include <set>
#include <string>

namespace moto::test {
inline const std::set<std::string> kEleventhSafe2 = {
    "safe_damp_sweeper_throttle_pulses_112p91002kph",
    "safe_roll_in_bar_push_mid_clothoid_104p31772kph_right",
    "safe_roll_in_push_pull_67p25432kph",
    "safe_throttle_out_of_damp_turn_bar_push_in_101p53002kph",
    "safe_throttle_out_of_turn_bar_pickup_78p16052kph_right",
    "safe_throttle_out_of_wet_turn_lazy_speed_loop_68p93002kph_right",
    "safe_trail_brake_into_steep_clothoid_108p37552kph_right",
    "safe_trail_brake_wet_fast_speed_loop_83p57002kph",
    "safe_turn_45deg_front_pulse_fast_128p64912kph",
    "safe_turn_45deg_painted_line_88p27962kph",
    "safe_turn_in_damp_slow_steering_rider_137p45002kph_right",
    "safe_turn_in_step_wet_slow_steering_rider_58p71002kph_right",
    "safe_turn_in_wet_slow_steering_rider_94p61002kph",
    "safe_turn_weak_rider_fast_118p54172kph_right",
    "safe_wet_sweeper_throttle_pulses_76p81002kph_right",
};
}  // namespace moto::test
