// Scalar helpers shared by double and the forward-mode AD types of dual.hpp, so that model code
// is written once as templates and differentiated exactly (docs/model.md sec. 5: no finite differences in the model).
#pragma once

#include <cmath>

namespace moto {

/// Value part of a scalar (identity for double; dual.hpp overloads it for AD types).
inline double value_of(double x) { return x; }

/// sgn(x) with sgn(0) = 0, as in the MF-MC formulas; derivative zero (piecewise constant).
template <class T> double sgn_of(const T& x) {
  const double v = value_of(x);
  return (v > 0.0) - (v < 0.0);
}

/// min/max by value; the derivative follows the selected branch.
template <class T> T min_of(const T& a, const T& b) { return value_of(a) <= value_of(b) ? a : b; }
template <class T> T max_of(const T& a, const T& b) { return value_of(a) >= value_of(b) ? a : b; }

}  // namespace moto
