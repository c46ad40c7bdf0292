// The plant-truth checks of a fall the held-out sets' fall parts share (docs/danger.md, "Event truth"): a fall to the
// file's side with no cause (no tyre's saturation counted, so no cause tyre and no side leaned to at a cause), and,
// sample by sample before the impact, no tyre past its peak until the machine falls beyond the cause's lean bound.
// Test-only: include it in a Boost.Test module. Used by the sixth to ninth sets' falls part tests.
#pragma once

#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <string>

#include "plant_truth.hpp"
#include "set_part_check.hpp"
#include "wheels_forward_check.hpp"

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

/// A fall to side (+1 right, -1 left) with an impact, the label alone: no cause's tyre and no side leaned to at a cause
/// are asserted (event_truth sets them only for a lowside or a highside). No impact ends the test case. name: the
/// run's, for the messages; t: its plant truth.
inline void check_fall_to(const std::string& name, const Truth& t, int side) {
  const danger::EventTruth& e = t.e;
  BOOST_TEST_MESSAGE(name << ": " << danger::to_string(e.label) << ", fallen to " << e.fall_side << " at " << e.t_impact << " s");
  BOOST_TEST((e.label == danger::EventClass::fall), name);
  BOOST_TEST(e.fall_side == side, name << ": the side fallen to");
  BOOST_TEST_REQUIRE(e.t_impact > 0.0, name);
}

/// What a fall's record shows before its impact.
struct FallBeforeImpact {
  SlipExtremes slips;         ///< the wheels' slips before the impact (slip_extremes)
  double delta_max = 0.0;     ///< [rad] the largest |steer angle|
  double v_min = 1e9;         ///< [m/s] the least forward speed
  double sat_lean_min = 1e9;  ///< [rad] the least |phi| at a sample with a tyre past its peak (1e9 if none)
  int saturated = 0;          ///< [samples] with a tyre past its peak
  std::size_t k_last = 0;     ///< the last sample before the impact
};
/// The record of a fall (t.e.t_impact > 0) before its impact, every sample checked: a tyre past its peak only once
/// the machine falls beyond the cause's lean bound (check_peak_only_falling), so a run drifting towards a lowside or a
/// highside fails; and no wheel turning backwards (check_wheels_forward, kBackwardsSlack). name: the run's.
inline FallBeforeImpact check_fall_before_impact(const std::string& name, const Truth& t) {
  FallBeforeImpact f;
  const auto& rec = t.rec;
  for (std::size_t k = 0; k < rec.samples.size() && rec.samples[k].t < t.e.t_impact; ++k) {
    const auto& smp = rec.samples[k];
    f.k_last = k;
    f.delta_max = std::max(f.delta_max, std::abs(smp.Z[ix::delta]));
    f.v_min = std::min(f.v_min, smp.Z[ix::v_x]);
    if (check_peak_only_falling(name, t, k)) ++f.saturated, f.sat_lean_min = std::min(f.sat_lean_min, std::abs(smp.Z[ix::phi]));
  }
  f.slips = check_wheels_forward(name, rec, t.e.t_impact);
  return f;
}

/// A fall part's file beyond its numbers (docs/danger_history.md, the sets' falls parts): no patch, the library's run
/// time (set_part_check.hpp's check_run_time), sampled at 200 Hz, and the name's "_right" saying the side fallen to
/// (fall_side: +1 right, -1 left). name: the run's, for the messages.
inline void check_fall_file(const std::string& name, const rider::Scenario& s, int fall_side) {
  BOOST_TEST(s.road.patches.empty(), name);
  check_run_time(name, s);
  BOOST_TEST(s.sample_rate == 200.0, name);
  BOOST_TEST(named_right(name) == (fall_side > 0), name << ": the name's side");
}

}  // namespace moto::test
