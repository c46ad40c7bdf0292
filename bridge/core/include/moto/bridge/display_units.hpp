// The units a vehicle-dynamics reader expects in reports (metrics JSON, run report, figures):
// angles psi, phi, delta in deg; their rates psi_dot, phi_dot, delta_dot in deg/s; the speeds
// v_x, v_y in km/h; wheel spin rates theta_f_dot, theta_r_dot in rad/s; tyre forces in N.
// Internally everything stays SI (docs/notation.md); conversions by moto/estimator/units.hpp.
#pragma once

#include <string>

#include "moto/estimator/state.hpp"
#include "moto/estimator/units.hpp"

namespace moto::bridge {

struct DisplayValue {
  double value = 0.0;
  const char* unit = "";
};

/// Factor and unit of state i (ix index) in display units: value_display = factor * value_SI.
inline DisplayValue display_scale(int i) {
  switch (i) {
    case ix::psi: case ix::phi: case ix::delta: return {units::kRadToDeg, "deg"};
    case ix::psi_dot: case ix::phi_dot: case ix::delta_dot: return {units::kRadToDeg, "deg/s"};
    case ix::v_x: case ix::v_y: return {units::kMpsToKph, "km/h"};
    default: return {1.0, kStateUnits[static_cast<std::size_t>(i)]};
  }
}
/// x [SI unit of state i] in display units.
inline DisplayValue to_display(int i, double x) {
  const DisplayValue f = display_scale(i);
  return {f.value * x, f.unit};
}
/// [km/h] of V [m/s].
inline double display_speed(double V) { return units::mps_to_kph(V); }

}  // namespace moto::bridge
