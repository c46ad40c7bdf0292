// The input quantities of a danger scenario file whose measured band a scenario-set test checks (docs/danger_history.md, the
// parts' tables): one key per quantity, its name for the messages, and one reader of it from a loaded Scenario.
// Inputs: a rider::Scenario as rider::load_scenario gives it (speeds in m/s, stations in m, torques in N m) and a
// key. Output: the key's value in the unit its documentation states. Two families of keys:
//  - the safe parts' band keys (lateral_g .. lane_s): the file must have what the key reads (a turn, a patch, an
//    action on the input); a file without it fails with BOOST_TEST_REQUIRE, naming the file;
//  - the dangerous parts' main-input keys (front_brake_set_Nm .. sole_patch_mu): NaN if the file has none, which lies
//    outside every band; rider_steer_limit_Nm always has a value (the rider's default without a [rider] limit).
// Test-only: include it in a Boost.Test module (after <boost/test/unit_test.hpp>). Used by the danger_fifth_set,
// danger_sixth_set and danger_seventh_set plant-only tests.
#pragma once

#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <cmath>

#include "moto/estimator/state.hpp"
#include "moto/io/scenario_spec.hpp"
#include "moto/rider/scenario.hpp"

namespace moto::test {

/// One input quantity of a scenario file. "The first action of input i": the first [[input]] of the file on iu
/// index i, whatever its mode (set or added) and value.
enum class InputKey {
  // Safe parts' band keys.
  lateral_g,        ///< [g] v0^2 / (g R) of the turn, rounded to 0.01 g (scenario_input); requires a turn
  road_mu,          ///< [-] lambda_mu of the road outside the patches (road.friction)
  patch_mu,         ///< [-] lambda_mu of the lowest patch; requires a patch
  patch_m,          ///< [m] length of the first patch, end - start; requires a patch
  lock_s,           ///< [s] duration of the first rear brake (tau_Br) action
  lock_Nm,          ///< [N m] value of the first rear brake action (the short lock's torque; reads as rear_brake_Nm)
  front_brake_Nm,   ///< [N m] value of the first front brake (tau_Bf) action
  rear_brake_Nm,    ///< [N m] value of the first rear brake (tau_Br) action
  throttle_Nm,      ///< [N m] value of the first throttle (tau_D) action (added to the rider's)
  push_Nm,          ///< [N m] value of the first bar torque (tau) action (added to the rider's)
  push_s,           ///< [s] duration of the first bar torque action
  speed_kph,        ///< [km/h] the file's speed, 3.6 v0
  slalom_offset_m,  ///< [m] the slalom's offset as written (signed)
  slalom_period_s,  ///< [s] slalom period (one cycle, two gates); requires a slalom
  entry_s,          ///< [s] the turn's clothoid entry_duration (0: a curvature step); requires a turn
  offset_m,         ///< [m] |offset| of the slalom or the lane change; requires one of them
  lane_s,           ///< [s] the lane change's duration; requires a lane change
  // Dangerous parts' main-input keys (NaN if the file has none).
  front_brake_set_Nm,  ///< [N m] value of the first front brake action that sets (not adds) a nonzero torque
  rear_brake_set_Nm,   ///< [N m] value of the first rear brake action that sets a nonzero torque
  throttle_added_Nm,   ///< [N m] value of the first drive torque action added to the rider's with a nonzero value
  push_set_Nm,         ///< [N m] value of the first bar torque action that sets a nonzero torque (a push, or the bars forced)
  hands_off_s,         ///< [s] when the bars are let go: the station of the first bar torque action setting 0, over v0
  wet_road_mu,         ///< [-] road.friction of a file with no patch (NaN with a patch)
  sole_patch_mu,       ///< [-] lambda_mu of the file's one patch (NaN unless it has exactly one)
  rider_steer_limit_Nm,  ///< [N m] the rider's bar torque limit (`[rider]` steer_torque_limit; the default 100 without one)
};

/// The key's name as written above, for the messages.
inline const char* input_key_name(InputKey k) {
  switch (k) {
    case InputKey::lateral_g: return "lateral_g";
    case InputKey::road_mu: return "road_mu";
    case InputKey::patch_mu: return "patch_mu";
    case InputKey::patch_m: return "patch_m";
    case InputKey::lock_s: return "lock_s";
    case InputKey::lock_Nm: return "lock_Nm";
    case InputKey::front_brake_Nm: return "front_brake_Nm";
    case InputKey::rear_brake_Nm: return "rear_brake_Nm";
    case InputKey::throttle_Nm: return "throttle_Nm";
    case InputKey::push_Nm: return "push_Nm";
    case InputKey::push_s: return "push_s";
    case InputKey::speed_kph: return "speed_kph";
    case InputKey::slalom_offset_m: return "slalom_offset_m";
    case InputKey::slalom_period_s: return "slalom_period_s";
    case InputKey::entry_s: return "entry_s";
    case InputKey::offset_m: return "offset_m";
    case InputKey::lane_s: return "lane_s";
    case InputKey::front_brake_set_Nm: return "front_brake_set_Nm";
    case InputKey::rear_brake_set_Nm: return "rear_brake_set_Nm";
    case InputKey::throttle_added_Nm: return "throttle_added_Nm";
    case InputKey::push_set_Nm: return "push_set_Nm";
    case InputKey::hands_off_s: return "hands_off_s";
    case InputKey::wet_road_mu: return "wet_road_mu";
    case InputKey::sole_patch_mu: return "sole_patch_mu";
    case InputKey::rider_steer_limit_Nm: return "rider_steer_limit_Nm";
  }
  return "?";
}

/// A band [lo, hi] of key's value measured on the plant around a file's value, in the key's unit; each test states
/// what was measured at its ends and how the file's value is compared with it.
struct InputBand {
  InputKey key;
  double lo, hi;
};

/// The first action of input i (iu index) in s, whatever its mode and value; nullptr if none.
inline const io::InputEvent* first_action(const rider::Scenario& s, int i) {
  for (const auto& a : s.input_events)
    if (a.input == i) return &a;
  return nullptr;
}

/// The value of key k in the file s, in the key's unit (InputKey).
inline double scenario_input(const rider::Scenario& s, InputKey k) {
  const bool turn = s.type == io::ManoeuvreType::turn, slalom = s.type == io::ManoeuvreType::slalom;
  const bool lane = s.type == io::ManoeuvreType::lane_change;
  const auto first = [&](int i) {  // the first action of input i, required
    const io::InputEvent* a = first_action(s, i);
    BOOST_TEST_REQUIRE(a != nullptr, s.name << ": no action on input " << i);
    return *a;
  };
  const auto first_nonzero = [&](int i, bool add) {  // the first action of input i in mode add with a nonzero value
    for (const auto& a : s.input_events)
      if (a.input == i && a.add == add && a.value != 0.0) return a.value;
    return std::nan("");
  };
  switch (k) {
    case InputKey::lateral_g:
      // The radius is written to 0.1 m, which moves v0^2 / (g R) from the demand the file was made at by at most
      // 0.05 / R of it: at the parts' smallest radii 0.006 g (4.0 m at 0.47 g, fifth set's safe second half), 0.0005 g
      // (42.5 m at 0.4 g, sixth set's safe second part), 0.0004 g (13.9 m at 0.06 g, its third). Rounded to 0.01 g it
      // is that demand.
      BOOST_TEST_REQUIRE(turn, s.name << ": not a turn");
      return std::round(100.0 * s.speed * s.speed / (s.vehicle.g * s.turn.radius)) / 100.0;
    case InputKey::road_mu: return s.road.friction;
    case InputKey::patch_mu:
    case InputKey::patch_m: {
      const auto& patches = s.road.patches;
      BOOST_TEST_REQUIRE(!patches.empty(), s.name << ": no patch");
      if (k == InputKey::patch_m) return patches.front().end - patches.front().start;
      return std::min_element(patches.begin(), patches.end(), [](const auto& a, const auto& b) { return a.friction < b.friction; })
          ->friction;
    }
    case InputKey::lock_s: return first(iu::tau_Br).duration;
    case InputKey::lock_Nm:
    case InputKey::rear_brake_Nm: return first(iu::tau_Br).value;
    case InputKey::front_brake_Nm: return first(iu::tau_Bf).value;
    case InputKey::throttle_Nm: return first(iu::tau_D).value;
    case InputKey::push_Nm: return first(iu::tau).value;
    case InputKey::push_s: return first(iu::tau).duration;
    case InputKey::speed_kph: return s.speed * 3.6;
    case InputKey::slalom_offset_m: return s.slalom.offset;
    case InputKey::slalom_period_s: BOOST_TEST_REQUIRE(slalom, s.name << ": not a slalom"); return s.slalom.period;
    case InputKey::entry_s: BOOST_TEST_REQUIRE(turn, s.name << ": not a turn"); return s.turn.entry_duration;
    case InputKey::offset_m:
      BOOST_TEST_REQUIRE((slalom || lane), s.name << ": neither a slalom nor a lane change");
      return std::abs(slalom ? s.slalom.offset : s.lane_change.offset);
    case InputKey::lane_s: BOOST_TEST_REQUIRE(lane, s.name << ": not a lane change"); return s.lane_change.duration;
    case InputKey::front_brake_set_Nm: return first_nonzero(iu::tau_Bf, false);
    case InputKey::rear_brake_set_Nm: return first_nonzero(iu::tau_Br, false);
    case InputKey::throttle_added_Nm: return first_nonzero(iu::tau_D, true);
    case InputKey::push_set_Nm: return first_nonzero(iu::tau, false);
    case InputKey::hands_off_s:
      for (const auto& a : s.input_events)
        if (a.input == iu::tau && !a.add && a.value == 0.0) return a.station / s.speed;
      return std::nan("");
    case InputKey::wet_road_mu: return s.road.patches.empty() ? s.road.friction : std::nan("");
    case InputKey::sole_patch_mu: return s.road.patches.size() == 1 ? s.road.patches[0].friction : std::nan("");
    case InputKey::rider_steer_limit_Nm: return s.rider.steer_torque_limit;
  }
  return std::nan("");
}

}  // namespace moto::test
