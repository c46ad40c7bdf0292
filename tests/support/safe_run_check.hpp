// The plant-truth checks of a safe run the held-out sets' safe parts share (docs/danger.md, "Event truth"): labelled
// safe with no impact and run to the file's end, and the lean to the side the file states, below atan(mu_y) of its
// road. Test-only: include it in a Boost.Test module. Used by safe_turn_check.hpp and the danger_eighth_set and
// danger_ninth_set safe part tests.
#pragma once

#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <cmath>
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

}  // namespace moto::test
