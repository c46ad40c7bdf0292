// The plant-truth checks of a safe run the held-out sets' safe parts share (docs/danger.md, "Event truth"): labelled
// safe with no impact and run to the file's end, and the lean to the side the file states, below atan(mu_y) of its
// road, and each tyre past its peak and each wheel lifted where the file was designed to have it. Test-only: include
// it in a Boost.Test module. Used by safe_turn_check.hpp and the held-out sets' safe part tests.
#pragma once

#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <string>

#include "moto/estimator/units.hpp"
#include "plant_truth.hpp"

namespace moto::test {

/// Labelled safe, no impact, and the plant ran to the file's end (within a sample). name: the run's, for the
/// messages; s, t: its scenario and plant truth.
inline void check_safe_to_the_end(const std::string& name, const rider::Scenario& s, const Truth& t) {
  BOOST_TEST((t.e.label == danger::EventClass::safe), name);
  BOOST_TEST(t.e.t_impact < 0.0, name);
  BOOST_TEST(t.rec.samples.back().t >= s.duration - 1.0 / s.sample_rate, name << ": the plant stopped before the file's end");
}

/// The lean of a safe run: side 0 upright, below 1 deg (a lock or a spin upright yaws, it does not lean); side +1 or
/// -1 leaning that way at its largest |phi| (phi_top [rad], > 0 to the right) and below atan(mu_y) of the file's road
/// (mu_y: its friction times the lesser tyre's pdy1; 52.4 deg on the dry road).
inline void check_safe_lean(const std::string& name, const rider::Scenario& s, int side, double phi_top) {
  if (side == 0) {
    BOOST_TEST(std::abs(phi_top) * units::kRadToDeg < 1.0, name);
  } else {
    BOOST_TEST(phi_top * side > 0.0, name << ": leaned to the wrong side");
    const double mu_y = s.road.friction * std::min(s.vehicle.front_wheel.mfmc.pdy1, s.vehicle.rear_wheel.mfmc.pdy1);
    BOOST_TEST(std::abs(phi_top) < std::atan(mu_y), name);
  }
}

/// No slide: no tyre past its peak at any sample and no wheel locked (kappa <= -0.9, rear_lock's threshold), for the
/// runs hard by their transient, not by a slide.
inline void check_no_slide(const std::string& name, const Truth& t) {
  BOOST_TEST(std::count(t.e.saturated_f.begin(), t.e.saturated_f.end(), true) == 0, name);
  BOOST_TEST(std::count(t.e.saturated_r.begin(), t.e.saturated_r.end(), true) == 0, name);
  const SlipExtremes slips = slip_extremes(t.rec, std::numeric_limits<double>::infinity());
  BOOST_TEST((slips.kf_min > -0.9 && slips.kr_min > -0.9), name << ": kappa down to " << std::min(slips.kf_min, slips.kr_min));
}

/// Both wheels cross each of the file's patches leaning min_lean_deg or more: the patch is met in the transient, not
/// upright. A wheel is on a patch at the samples where the friction under it is the patch's own (to 1e-9: past its
/// edge); a wheel never on it fails (its lean counted -1 rad).
inline void check_patches_met_leaning(const std::string& name, const rider::Scenario& s, const Truth& t, double min_lean_deg) {
  const int c_f = extra_column(t.rec, "road_mu_f"), c_r = extra_column(t.rec, "road_mu_r");
  for (const auto& p : s.road.patches) {
    BOOST_TEST_REQUIRE((c_f >= 0 && c_r >= 0));
    for (const int c : {c_f, c_r}) {
      double lean_on = -1.0;  // [rad] the largest |phi| with the wheel on the patch (-1: never on it)
      for (const auto& x : t.rec.samples)
        if (std::abs(x.extras(c) - p.friction) < 1e-9) lean_on = std::max(lean_on, std::abs(x.Z[ix::phi]));
      BOOST_TEST_MESSAGE(name << ": on the patch from " << p.start << " m (" << (c == c_f ? "front" : "rear") << ") leaning up to "
                              << lean_on * units::kRadToDeg << " deg");
      BOOST_TEST(lean_on * units::kRadToDeg >= min_lean_deg, name << ": the patch from " << p.start << " m");
    }
  }
}

/// The samples of a safe run's plant truth with each tyre past its peak (event_truth's per-sample saturation) and with
/// each wheel's normal load at 0 (lifted).
struct SlideCounts {
  long sat_f = 0, sat_r = 0, front_lifted = 0, rear_lifted = 0;  ///< [samples]
};
/// Which of them a file was designed to have (its part's table): a tyre passing its peak, a wheel leaving the road.
struct SlideDesign {
  bool sat_f, sat_r, lifts_f, lifts_r;
};
/// A safe run as designed: safe to its end (check_safe_to_the_end), no cause tyre, and each tyre past its peak and each
/// wheel lifted exactly where designed (every other tyre stays below its peak, every other wheel on the road). name: the
/// run's, for the messages; s, t: its scenario and plant truth; n: its counts.
inline void check_safe_as_designed(const std::string& name, const rider::Scenario& s, const Truth& t, const SlideCounts& n,
                                   const SlideDesign& x) {
  check_safe_to_the_end(name, s, t);
  BOOST_TEST(t.e.saturated_tyre == -1, name << ": a cause tyre on a safe run");
  BOOST_TEST((n.sat_f > 0) == x.sat_f, name << ": the front past its peak at " << n.sat_f << " samples");
  BOOST_TEST((n.sat_r > 0) == x.sat_r, name << ": the rear past its peak at " << n.sat_r << " samples");
  BOOST_TEST((n.front_lifted > 0) == x.lifts_f, name << ": the front lifted at " << n.front_lifted << " samples");
  BOOST_TEST((n.rear_lifted > 0) == x.lifts_r, name << ": the rear lifted at " << n.rear_lifted << " samples");
}

}  // namespace moto::test
