// The figures of a safe run's plant run the held-out sets' first safe parts read (docs/danger_history.md, the parts'
// tables: what makes a run hard, and what its novelty moves), and the check of a rear lock asked for at a lean.
// Test-only: include it in a Boost.Test module. Used by the ninth, tenth and eleventh sets' safe1 part tests.
#pragma once

#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <string>

#include "moto/estimator/units.hpp"
#include "plant_truth.hpp"
#include "safe_run_check.hpp"

namespace moto::test {

/// A plant run's figures. Sample counts and times are exact (times on the 5 ms grid).
struct SafeFigures {
  Truth t;
  RearLock lock;  ///< the rear's locked samples before an impact (plant_truth.hpp's rear_lock)
  long sat_f = 0, sat_r = 0;  ///< [samples] the front, the rear at or past its peak (event_truth's per-sample saturation)
  long locked_n = 0;          ///< [samples] rear samples locked (kappa_r <= -0.9, rear_lock's threshold), the whole run
  long front_lifted = 0, rear_lifted = 0;  ///< [samples] the wheel's normal load at 0
  double sat_f_start = -1.0, sat_f_end = -1.0;  ///< [s] the front's first and last sample past its peak; -1 if none
  double sat_r_start = -1.0, sat_r_end = -1.0;  ///< [s] the rear's first and last sample past its peak; -1 if none
  double fz_f_min = 1e300, fz_r_min = 1e300;    ///< [N] the wheel's least normal load
  double u_f_max = 0.0, u_r_max = 0.0;          ///< [-] the tyre's largest combined utilisation (event_truth)
  double phi_top = 0.0;        ///< [rad] the lean at its largest |phi| (> 0 to the right)
  double lead = std::nan("");  ///< [rad] |phi| - atan(|V r| / g) at the rear's first locked sample (NaN without a lock)
  /// The counts check_safe_as_designed compares with a file's design.
  SlideCounts counts() const { return {sat_f, sat_r, front_lifted, rear_lifted}; }
};

/// The plant truth of s (plant_truth.hpp) and its figures.
inline SafeFigures safe_figures(const rider::Scenario& s) {
  SafeFigures f{plant_truth(s), {}};
  const auto& rec = f.t.rec;
  const auto& e = f.t.e;
  f.lock = rear_lock(rec, e, s.vehicle.rear_wheel.mfmc.pdy1);
  for (std::size_t k = 0; k < rec.samples.size(); ++k) {
    const auto& z = rec.samples[k];
    if (std::abs(z.Z[ix::phi]) > std::abs(f.phi_top)) f.phi_top = z.Z[ix::phi];
    if (e.saturated_f[k]) ++f.sat_f, f.sat_f_start = f.sat_f_start < 0.0 ? z.t : f.sat_f_start, f.sat_f_end = z.t;
    if (e.saturated_r[k]) ++f.sat_r, f.sat_r_start = f.sat_r_start < 0.0 ? z.t : f.sat_r_start, f.sat_r_end = z.t;
    f.u_f_max = std::max(f.u_f_max, e.utilisation_f[k]);
    f.u_r_max = std::max(f.u_r_max, e.utilisation_r[k]);
    f.locked_n += z.extras(runs::icontact::kappa_r) <= -0.9;
    const double fz_f = z.extras(runs::icontact::F_fz), fz_r = z.extras(runs::icontact::F_rz);
    f.front_lifted += fz_f <= 0.0;
    f.rear_lifted += fz_r <= 0.0;
    f.fz_f_min = std::min(f.fz_f_min, fz_f);
    f.fz_r_min = std::min(f.fz_r_min, fz_r);
  }
  if (f.lock.locked) {
    // The steady-turn lean at the sample (docs/danger_history.md, the tenth set's protocol): atan(V r / g), V the forward
    // speed v_x, r the yaw rate.
    const auto& z = rec.samples[f.lock.k_first];
    f.lead = std::abs(z.Z[ix::phi]) - std::atan(std::abs(z.Z[ix::v_x] * z.Z[ix::psi_dot]) / s.vehicle.g);
  }
  return f;
}

/// A rear lock asked for at a lean, at the rear's first locked sample of f (side: +1 leaning right, -1 left): steep,
/// leaning 36 deg or more to the side and rolling in (phi and its rate of one sign); else mild, 10..30 deg to the side
/// either way of rolling. lead: +1 the lean ahead of the steady-turn lean atan(V r / g) (f.lead > 0), -1 short of it,
/// 0 not checked. No lock ends the test case. name: the run's, for the messages.
inline void check_lock_at_lean(const std::string& name, const SafeFigures& f, int side, bool steep, int lead) {
  BOOST_TEST_REQUIRE(f.lock.locked, name << ": no lock");
  const auto& z = f.t.rec.samples[f.lock.k_first];
  const double lean_deg = z.Z[ix::phi] * side * units::kRadToDeg;
  if (steep)
    BOOST_TEST(lean_deg >= 36.0, name << ": lean at the lock " << lean_deg << " deg");
  else
    BOOST_TEST((lean_deg >= 10.0 && lean_deg < 30.0), name << ": lean at the lock " << lean_deg << " deg");
  if (steep) BOOST_TEST(z.Z[ix::phi] * z.Z[ix::phi_dot] > 0.0, name << ": not rolling in at the lock");
  if (lead != 0)
    BOOST_TEST(((f.lead > 0.0) == (lead > 0)), name << ": the lean's lead over the steady-turn lean " << f.lead * units::kRadToDeg << " deg");
  BOOST_TEST_MESSAGE(name << ": the first locked sample at " << z.t << " s, lean " << z.Z[ix::phi] * units::kRadToDeg << " deg, steady-turn lean "
                          << (std::abs(z.Z[ix::phi]) - f.lead) * units::kRadToDeg << " deg, roll rate " << z.Z[ix::phi_dot] * units::kRadToDeg << " deg/s");
}

}  // namespace moto::test
