// The units a reader uses for the 14 states (eq. (3e) order) in figures and reports: angles in
// deg, angular rates in deg/s (wheel spin in rad/s, as the paper plots it), the forward speed in
// km/h, the lateral speed in m/s, forces in N. Internally everything is SI (docs/notation.md);
// value_display = value_SI * factor (moto/estimator/units.hpp).
#pragma once

namespace moto::bridge {

struct DisplayUnit {
  const char* quantity;  ///< what the state is, in words ("lean", "steer angle", ...)
  const char* unit;      ///< "deg", "deg/s", "km/h", "m/s", "rad/s", "N"
  double factor;         ///< [display unit / SI unit]
};

/// The display unit of state i (0 <= i < ix::n); throws std::out_of_range otherwise.
const DisplayUnit& display_unit(int state);

}  // namespace moto::bridge
