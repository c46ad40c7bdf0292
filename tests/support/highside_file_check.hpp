// The file checks the held-out sets' highside parts share (docs/danger_history.md, the parts' tables): each input at
// the value it was frozen with and inside the band measured around it on the plant, and the throttle shut over the
// rear brake's interval. No plant run. Test-only: include it in a Boost.Test module. Used by
// danger_eighth_set_highsides_test and danger_ninth_set_highsides_test.
#pragma once

#include <boost/test/unit_test.hpp>

#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "moto/estimator/state.hpp"
#include "scenario_inputs.hpp"

namespace moto::test {

/// A frozen value and the band measured around it on the plant, one input moved at a time (inclusive; a weak side's
/// end is the file's own value), in the key's unit.
struct FrozenBand {
  double value, lo, hi;
};

/// x inside b, to 1e-9 (the parser's rounding of the digits the files were written with).
inline bool inside(double x, const FrozenBand& b) { return x >= b.lo - 1e-9 && x <= b.hi + 1e-9; }
/// x at b's frozen value: inputs and frictions are written to the digits they were frozen with, compared to 1e-9 (the
/// parser's rounding) unless the caller states another tol.
inline bool frozen(double x, const FrozenBand& b, double tol = 1e-9) { return std::abs(x - b.value) <= tol; }

/// Each key's value in s at its frozen value and inside its band. name: the run's, for the messages.
inline void check_frozen_in_bands(const std::string& name, const rider::Scenario& s,
                                  const std::vector<std::pair<InputKey, FrozenBand>>& checks) {
  for (const auto& [key, band] : checks) {
    const double v = scenario_input(s, key);
    BOOST_TEST(frozen(v, band), name << ": " << input_key_name(key) << " " << v << ", frozen at " << band.value);
    BOOST_TEST(inside(v, band), name << ": " << input_key_name(key) << " " << v << " out of its band");
  }
}

/// The throttle shut (a tau_D action setting 0) over the first rear brake action's interval; returns that action.
inline const io::InputEvent* check_throttle_shut_while_braking(const std::string& name, const rider::Scenario& s) {
  const io::InputEvent* drive = first_action(s, iu::tau_D);
  const io::InputEvent* brake = first_action(s, iu::tau_Br);
  BOOST_TEST_REQUIRE((drive != nullptr && brake != nullptr), name);
  BOOST_TEST((!drive->add && drive->value == 0.0 && drive->station == brake->station && drive->duration == brake->duration),
             name << ": the throttle is not shut while braking");
  return brake;
}

}  // namespace moto::test
