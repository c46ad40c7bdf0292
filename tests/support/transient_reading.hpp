// The plant-truth reading of a safe transient the held-out sets' transient parts share (docs/danger_history.md,
// the third safe parts' tables): the path's point-mass lean, and over a plant run the largest leans to each side,
// the first lean past a share of that point-mass lean, the largest utilisations and the forward speed's range.
// Test-only: include it in a Boost.Test module. Used by danger_ninth_set_safe3_test and danger_tenth_set_safe3_test.
#pragma once

#include <algorithm>
#include <cmath>

#include "moto/rider/scenario.hpp"
#include "plant_truth.hpp"

namespace moto::test {

/// The point-mass lean [rad] of the path at v0: atan(a / g), a the path's peak lateral acceleration |offset| c / T^2
/// (docs/scenario_file.md: T the lane change's duration or half the slalom's period; c the shape's max |S''|: the
/// quintic's 10 / sqrt 3, the cosine lane change's pi^2 / 2).
inline double point_mass_lean(const rider::Scenario& s) {
  const bool lane = s.type == io::ManoeuvreType::lane_change;
  const double c = lane && s.lane_change.shape == io::LaneChangeShape::cosine ? 0.5 * M_PI * M_PI : 10.0 / std::sqrt(3.0);
  const double a = std::abs(lane ? s.lane_change.offset : s.slalom.offset) * c /
                   std::pow(lane ? s.lane_change.duration : 0.5 * s.slalom.period, 2);
  return std::atan(a / s.vehicle.g);
}

/// What a transient's plant run shows (every sample of truth's record).
struct TransientReading {
  double to_left = 0.0, to_right = 0.0;  ///< [rad] the largest lean to the left (phi < 0) and to the right
  double first = 0.0;                    ///< [rad] the first lean past each_way of the path's point-mass lean (0: none)
  double u_f = 0.0, u_r = 0.0;           ///< [-] the largest utilisations (event truth's)
  double v_lo = 1e9, v_hi = 0.0;         ///< [km/h] the least and largest forward speed
};

/// The reading of s's plant run truth; each_way [-]: the share of point_mass_lean(s) whose first crossing is `first`.
inline TransientReading read_transient(const rider::Scenario& s, const Truth& truth, double each_way) {
  const runs::RunRecord& rec = truth.rec;
  const double lean_ref = each_way * point_mass_lean(s);
  TransientReading r;
  for (std::size_t k = 0; k < rec.samples.size(); ++k) {
    const double phi = rec.samples[k].Z[ix::phi];
    r.to_left = std::max(r.to_left, -phi), r.to_right = std::max(r.to_right, phi);
    if (r.first == 0.0 && std::abs(phi) >= lean_ref) r.first = phi;
    r.u_f = std::max(r.u_f, truth.e.utilisation_f[k]), r.u_r = std::max(r.u_r, truth.e.utilisation_r[k]);
    const double v = 3.6 * rec.samples[k].Z[ix::v_x];
    r.v_lo = std::min(r.v_lo, v), r.v_hi = std::max(r.v_hi, v);
  }
  return r;
}

}  // namespace moto::test
