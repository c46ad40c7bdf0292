// The plant-truth checks of a fall the held-out sets' fall parts share (docs/danger.md, "Event truth"): a fall to the
// file's side with no cause (no tyre's saturation counted, so no cause tyre and no side leaned to at a cause), and,
// sample by sample before the impact, no tyre past its peak until the machine falls beyond the cause's lean bound.
// Test-only: include it in a Boost.Test module. Used by danger_eighth_set_falls_test and danger_ninth_set_falls_test.
#pragma once

#include <boost/test/unit_test.hpp>

#include <cmath>
#include <cstddef>
#include <string>

#include "plant_truth.hpp"

namespace moto::test {

/// A fall to side (+1 right, -1 left) with no cause and an impact; returns whether there is one (the checks after it
/// need it). name: the run's, for the messages; t: its plant truth.
inline bool check_fall_without_cause(const std::string& name, const Truth& t, int side) {
  const danger::EventTruth& e = t.e;
  BOOST_TEST((e.label == danger::EventClass::fall), name << ": " << danger::to_string(e.label));
  BOOST_TEST(e.fall_side == side, name << ": the side fallen to");
  BOOST_TEST(e.saturated_tyre == -1, name << ": a cause tyre " << e.saturated_tyre);
  BOOST_TEST(e.lean_side == 0, name << ": a side leaned to at a cause");
  BOOST_TEST(e.t_impact > 0.0, name);
  return e.t_impact > 0.0;
}

/// The balance is lost without a tyre at its peak: at sample k a tyre may be past it (event_truth's per-sample
/// saturation) only once |phi| is at the cause's lean bound (EventTruthOptions' max_cause_roll, atan(1.3)) or beyond.
/// Returns whether a tyre is past its peak at k.
inline bool check_peak_only_falling(const std::string& name, const Truth& t, std::size_t k) {
  if (!(t.e.saturated_f[k] || t.e.saturated_r[k])) return false;
  const auto& smp = t.rec.samples[k];
  const double phi = std::abs(smp.Z[ix::phi]);
  BOOST_TEST(phi >= danger::EventTruthOptions{}.max_cause_roll,
             name << ": a tyre past its peak at " << smp.t << " s, lean " << phi * 180.0 / M_PI << " deg");
  return true;
}

}  // namespace moto::test
