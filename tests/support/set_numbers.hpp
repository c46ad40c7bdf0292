// The numbers of a fresh held-out danger set's files (docs/danger_history.md: each set's part writes its speeds
// and frictions with a stated number of decimals ending in the part's digit, so that no two parts, and no set
// and the runs seen before it, share a value). Test-only.
#pragma once

#include <cmath>

namespace moto::test {

/// Whether x written with `places` decimals has last decimal d (e.g. 0.636: places 3, d 6; 44.61: places 2, d 1).
/// 1e-6 of the last step: the loader's km/h -> m/s -> km/h round trip moves a speed by about 1e-14 of it, far
/// below that, and a friction is read as written.
inline bool last_decimal_is(double x, int places, int d) {
  const double scaled = x * std::pow(10.0, places);
  return std::abs(scaled - std::round(scaled)) < 1e-6 && std::lround(scaled) % 10 == d;
}

/// The eighth set's speeds [km/h] (docs/danger_history.md, "An eighth fresh held-out set (2026-12-17)"): two decimals,
/// the last the part's digit d and the first not 0 (12.34, not 12.04; no run seen before it has a second decimal).
inline bool eighth_set_speed(double kph, int d) {
  return last_decimal_is(kph, 2, d) && std::lround(kph * 100.0) / 10 % 10 != 0;
}

}  // namespace moto::test
