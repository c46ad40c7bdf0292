// Root of a steady-turn roll residual by bisection, shared by the model's and the matched plant's
// round-tyre tests (one root finder, so the two leans they compare are found the same way).
#pragma once

#include <boost/test/unit_test.hpp>

namespace moto::test {

/// Lean [rad] where the roll residual f [N m] changes sign on (1e-3, 1.4) rad, by bisection to
/// 1e-13 rad (f must change sign once there; required).
template <class F>
double lean_root(F f) {
  double lo = 1e-3, hi = 1.4;
  const double f_lo = f(lo);
  BOOST_REQUIRE(f_lo * f(hi) < 0.0);
  while (hi - lo > 1e-13) {
    const double mid = 0.5 * (lo + hi);
    ((f(mid) > 0.0) == (f_lo > 0.0) ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

}  // namespace moto::test
