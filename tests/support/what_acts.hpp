// "What acts" in a held-out set's run (docs/danger_history.md, the parts' tables): the file with one thing taken away
// (an input's actions, the rider's own brake after a throttle) and the plant-truth label it then has. Test-only:
// include it in a Boost.Test module. Used by the danger_eighth_set and danger_ninth_set part tests.
#pragma once

#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <string>

#include "moto/estimator/state.hpp"
#include "plant_truth.hpp"

namespace moto::test {

/// Removes the file's [[input]] actions on input i (an index of iu).
inline void drop_input(rider::Scenario& s, int i) {
  auto& ev = s.input_events;
  ev.erase(std::remove_if(ev.begin(), ev.end(), [&](const auto& a) { return static_cast<int>(a.input) == i; }), ev.end());
}

/// Sets to 0 N m the file's actions on input i: every one, or (added_only) those added to the rider's.
inline void zero_actions(rider::Scenario& s, int i, bool added_only) {
  for (auto& a : s.input_events)
    if (a.input == i && (a.add || !added_only)) a.value = 0.0;
}

/// The rider coasts after the throttle: the rear brake set to 0 N m from the station of the first added throttle's end
/// (at_time + duration, over v0) to past the run's end, as the files' headers measured it.
inline void coast_after_throttle(rider::Scenario& s) {
  for (const auto& a : s.input_events)
    if (a.input == iu::tau_D && a.add && a.value > 0.0) {
      s.input_events.push_back({iu::tau_Br, a.station + s.speed * a.duration, s.duration, 0.0, 0.0, false});
      return;
    }
}

/// The run with one thing taken away (what, for the messages) has the plant-truth label `label`; a lowside's cause tyre
/// is also checked when tyre >= 0 (0 front, 1 rear). name: the file's; t: the changed run's truth.
inline void check_taken_away(const std::string& name, const std::string& what, const Truth& t, danger::EventClass label,
                             int tyre = -1) {
  BOOST_TEST((t.e.label == label), name << " with one thing taken away (" << what << "): " << danger::to_string(t.e.label));
  if (label == danger::EventClass::lowside && tyre >= 0)
    BOOST_TEST(t.e.saturated_tyre == tyre, name << " with one thing taken away (" << what << "): the cause's tyre");
}

}  // namespace moto::test
