// "What acts" in a held-out set's run (docs/danger_history.md, the parts' tables): the file with one thing taken away
// (an input's actions, the rider's own brake after a throttle) and the plant-truth label it then has. Test-only:
// include it in a Boost.Test module. Used by the held-out sets' part tests.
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

/// What a run without its novelty shows against the file's own figure v0 (the safe parts' tables, each file's "What
/// acts"): zero: w == 0; positive: w > 0; more: w >= v0 + d; less: w <= v0 - d; label: no figure (the caller checks
/// the changed run's label, check_taken_away). d is half the change measured (the headers' figures), so the check asks
/// for a clear change, not its size. name: the file's, for the messages; v0, w, d in the figure's unit.
enum class Claim { zero, positive, more, less, label };
inline void check_novelty_claim(const std::string& name, Claim claim, double v0, double w, double d) {
  BOOST_TEST_MESSAGE(name << ": without its novelty " << w << " (the file " << v0 << ")");
  switch (claim) {
    case Claim::zero: BOOST_TEST(w == 0.0, name << ": without its novelty " << w); break;
    case Claim::positive: BOOST_TEST(w > 0.0, name << ": without its novelty " << w); break;
    case Claim::more: BOOST_TEST(w >= v0 + d, name << ": without its novelty " << w << ", the file " << v0); break;
    case Claim::less: BOOST_TEST(w <= v0 - d, name << ": without its novelty " << w << ", the file " << v0); break;
    case Claim::label: break;
  }
}

}  // namespace moto::test
