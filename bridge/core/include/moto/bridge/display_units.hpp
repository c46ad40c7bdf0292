// The units a reader uses for the 14 states (eq. (3e) order) in figures and reports: angles in
// deg, angular rates in deg/s (wheel spin in rad/s, as the paper plots it), the forward speed in
// km/h, the lateral speed in m/s, forces in N. Internally everything is SI (docs/notation.md);
// value_display = value_SI * factor (moto/estimator/units.hpp).
#pragma once

#include "moto/estimator/units.hpp"

namespace moto::bridge {

struct DisplayUnit {
  const char* quantity;  ///< what the state is, in words ("lean", "steer angle", ...)
  const char* unit;      ///< "deg", "deg/s", "km/h", "m/s", "rad/s", "N"
  double factor;         ///< [display unit / SI unit]
};

/// The display unit of state i (0 <= i < ix::n); throws std::out_of_range otherwise.
const DisplayUnit& display_unit(int state);

/// Factor and unit of state i as a pair: value_display = value * value_SI (the estimate report's
/// and the truth comparison's form of display_unit).
struct DisplayValue {
  double value = 0.0;
  const char* unit = "";
};
inline DisplayValue display_scale(int i) {
  const DisplayUnit& u = display_unit(i);
  return {u.factor, u.unit};
}
/// x [SI unit of state i] in display units.
inline DisplayValue to_display(int i, double x) {
  const DisplayUnit& u = display_unit(i);
  return {u.factor * x, u.unit};
}
/// [km/h] of V [m/s].
inline double display_speed(double V) { return units::mps_to_kph(V); }

}  // namespace moto::bridge
