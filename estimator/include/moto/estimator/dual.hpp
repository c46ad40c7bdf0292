// Forward-mode automatic differentiation types (docs/model.md sec. 5: partial velocities and residual
// accelerations by exact means; docs/model.md sec. 12: A = dh/dX, B = dh/du exact).
//  - Dual<T, N>: value plus N first-order directional derivatives.
//  - Jet<T>:     value, first and second derivative along one parameter (time), for residual
//                accelerations a_R = d^2 r / dt^2 at v_dot = 0.
// Both nest (T may itself be a Dual), which is how the linearization differentiates the model.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cmath>
#include <type_traits>

#include "moto/estimator/scalar.hpp"

namespace moto {

template <class T, int N> struct Dual {
  T v{};                 ///< value
  std::array<T, N> d{};  ///< d[k] = derivative along direction k

  Dual() = default;
  Dual(double x) : v(x) { d.fill(T(0.0)); }  // NOLINT: implicit by design (constants)
  template <class U, std::enable_if_t<std::is_same_v<U, T> && !std::is_same_v<T, double>, int> = 0>
  Dual(const U& x) : v(x) { d.fill(T(0.0)); }  // NOLINT
  /// Independent variable: value x, unit derivative in direction k.
  static Dual variable(const T& x, int k) {
    Dual r(x);
    r.d[k] = T(1.0);
    return r;
  }

  Dual& operator+=(const Dual& b) { v += b.v; for (int k = 0; k < N; ++k) d[k] += b.d[k]; return *this; }
  Dual& operator-=(const Dual& b) { v -= b.v; for (int k = 0; k < N; ++k) d[k] -= b.d[k]; return *this; }
  Dual& operator*=(const Dual& b) { *this = *this * b; return *this; }
  Dual& operator/=(const Dual& b) { *this = *this / b; return *this; }

  friend Dual operator-(const Dual& a) { Dual r; r.v = -a.v; for (int k = 0; k < N; ++k) r.d[k] = -a.d[k]; return r; }
  friend Dual operator+(const Dual& a, const Dual& b) { Dual r = a; r += b; return r; }
  friend Dual operator-(const Dual& a, const Dual& b) { Dual r = a; r -= b; return r; }
  friend Dual operator*(const Dual& a, const Dual& b) {
    Dual r; r.v = a.v * b.v;
    for (int k = 0; k < N; ++k) r.d[k] = a.d[k] * b.v + a.v * b.d[k];
    return r;
  }
  friend Dual operator/(const Dual& a, const Dual& b) {
    Dual r; const T inv = T(1.0) / b.v; r.v = a.v * inv;
    for (int k = 0; k < N; ++k) r.d[k] = (a.d[k] - r.v * b.d[k]) * inv;
    return r;
  }
  friend Dual operator+(const Dual& a, double b) { Dual r = a; r.v += b; return r; }
  friend Dual operator+(double b, const Dual& a) { return a + b; }
  friend Dual operator-(const Dual& a, double b) { Dual r = a; r.v -= b; return r; }
  friend Dual operator-(double b, const Dual& a) { Dual r = -a; r.v += b; return r; }
  friend Dual operator*(const Dual& a, double b) { Dual r; r.v = a.v * b; for (int k = 0; k < N; ++k) r.d[k] = a.d[k] * b; return r; }
  friend Dual operator*(double b, const Dual& a) { return a * b; }
  friend Dual operator/(const Dual& a, double b) { return a * (1.0 / b); }
  friend Dual operator/(double b, const Dual& a) {
    Dual r; const T inv = T(1.0) / a.v; r.v = b * inv; const T f = -r.v * inv;
    for (int k = 0; k < N; ++k) r.d[k] = f * a.d[k];
    return r;
  }
  friend bool operator<(const Dual& a, const Dual& b) { return value_of(a) < value_of(b); }
  friend bool operator>(const Dual& a, const Dual& b) { return value_of(a) > value_of(b); }
  friend bool operator<=(const Dual& a, const Dual& b) { return value_of(a) <= value_of(b); }
  friend bool operator>=(const Dual& a, const Dual& b) { return value_of(a) >= value_of(b); }
  friend bool operator==(const Dual& a, const Dual& b) { return value_of(a) == value_of(b); }
  friend bool operator!=(const Dual& a, const Dual& b) { return value_of(a) != value_of(b); }

  /// Chain rule helper: f(v) with f'(v) = df.
  friend Dual chain(const Dual& a, const T& f, const T& df) {
    Dual r; r.v = f; for (int k = 0; k < N; ++k) r.d[k] = df * a.d[k];
    return r;
  }
  friend Dual sin(const Dual& a) { using std::sin; using std::cos; return chain(a, sin(a.v), cos(a.v)); }
  friend Dual cos(const Dual& a) { using std::sin; using std::cos; return chain(a, cos(a.v), -sin(a.v)); }
  friend Dual atan(const Dual& a) { using std::atan; return chain(a, atan(a.v), T(1.0) / (T(1.0) + a.v * a.v)); }
  friend Dual exp(const Dual& a) { using std::exp; const T e = exp(a.v); return chain(a, e, e); }
  friend Dual sqrt(const Dual& a) { using std::sqrt; const T s = sqrt(a.v); return chain(a, s, T(0.5) / s); }
  friend Dual tanh(const Dual& a) { using std::tanh; const T t = tanh(a.v); return chain(a, t, T(1.0) - t * t); }
  friend Dual asin(const Dual& a) { using std::asin; using std::sqrt; return chain(a, asin(a.v), T(1.0) / sqrt(T(1.0) - a.v * a.v)); }
  friend Dual abs(const Dual& a) { return value_of(a.v) < 0.0 ? -a : a; }
  friend Dual atan2(const Dual& y, const Dual& x) {
    using std::atan2;
    Dual r; r.v = atan2(y.v, x.v); const T den = T(1.0) / (x.v * x.v + y.v * y.v);
    for (int k = 0; k < N; ++k) r.d[k] = (x.v * y.d[k] - y.v * x.d[k]) * den;
    return r;
  }
  friend double value_of(const Dual& a) { return value_of(a.v); }
};

/// Second-order Taylor jet along one parameter t: (f, df/dt, d2f/dt2).
template <class T> struct Jet {
  T f{}, f1{}, f2{};

  Jet() = default;
  Jet(double x) : f(x), f1(0.0), f2(0.0) {}  // NOLINT
  template <class U, std::enable_if_t<std::is_same_v<U, T> && !std::is_same_v<T, double>, int> = 0>
  Jet(const U& x) : f(x), f1(0.0), f2(0.0) {}  // NOLINT
  Jet(const T& a, const T& b, const T& c) : f(a), f1(b), f2(c) {}

  Jet& operator+=(const Jet& b) { f += b.f; f1 += b.f1; f2 += b.f2; return *this; }
  Jet& operator-=(const Jet& b) { f -= b.f; f1 -= b.f1; f2 -= b.f2; return *this; }
  Jet& operator*=(const Jet& b) { *this = *this * b; return *this; }
  Jet& operator/=(const Jet& b) { *this = *this / b; return *this; }
  friend Jet operator-(const Jet& a) { return {-a.f, -a.f1, -a.f2}; }
  friend Jet operator+(const Jet& a, const Jet& b) { return {a.f + b.f, a.f1 + b.f1, a.f2 + b.f2}; }
  friend Jet operator-(const Jet& a, const Jet& b) { return {a.f - b.f, a.f1 - b.f1, a.f2 - b.f2}; }
  friend Jet operator*(const Jet& a, const Jet& b) {
    return {a.f * b.f, a.f1 * b.f + a.f * b.f1, a.f2 * b.f + T(2.0) * a.f1 * b.f1 + a.f * b.f2};
  }
  friend Jet operator/(const Jet& a, const Jet& b) {
    // q = a/b: q' = (a' - q b')/b, q'' = (a'' - 2 q' b' - q b'')/b
    const T inv = T(1.0) / b.f;
    const T q = a.f * inv;
    const T q1 = (a.f1 - q * b.f1) * inv;
    const T q2 = (a.f2 - T(2.0) * q1 * b.f1 - q * b.f2) * inv;
    return {q, q1, q2};
  }
  friend Jet operator+(const Jet& a, double b) { return {a.f + b, a.f1, a.f2}; }
  friend Jet operator+(double b, const Jet& a) { return a + b; }
  friend Jet operator-(const Jet& a, double b) { return {a.f - b, a.f1, a.f2}; }
  friend Jet operator-(double b, const Jet& a) { return {b - a.f, -a.f1, -a.f2}; }
  friend Jet operator*(const Jet& a, double b) { return {a.f * b, a.f1 * b, a.f2 * b}; }
  friend Jet operator*(double b, const Jet& a) { return a * b; }
  friend Jet operator/(const Jet& a, double b) { return a * (1.0 / b); }
  friend Jet operator/(double b, const Jet& a) { return Jet(b) / a; }
  friend bool operator<(const Jet& a, const Jet& b) { return value_of(a) < value_of(b); }
  friend bool operator>(const Jet& a, const Jet& b) { return value_of(a) > value_of(b); }
  friend bool operator<=(const Jet& a, const Jet& b) { return value_of(a) <= value_of(b); }
  friend bool operator>=(const Jet& a, const Jet& b) { return value_of(a) >= value_of(b); }
  friend bool operator==(const Jet& a, const Jet& b) { return value_of(a) == value_of(b); }
  friend bool operator!=(const Jet& a, const Jet& b) { return value_of(a) != value_of(b); }

  /// g(f(t)) with g, g', g'' at f: (g)' = g' f', (g)'' = g'' f'^2 + g' f''.
  friend Jet chain2(const Jet& a, const T& g, const T& g1, const T& g2) {
    return {g, g1 * a.f1, g2 * a.f1 * a.f1 + g1 * a.f2};
  }
  friend Jet sin(const Jet& a) { using std::sin; using std::cos; const T s = sin(a.f), c = cos(a.f); return chain2(a, s, c, -s); }
  friend Jet cos(const Jet& a) { using std::sin; using std::cos; const T s = sin(a.f), c = cos(a.f); return chain2(a, c, -s, -c); }
  friend Jet sqrt(const Jet& a) {
    using std::sqrt; const T s = sqrt(a.f); const T g1 = T(0.5) / s;
    return chain2(a, s, g1, -g1 / (T(2.0) * a.f));
  }
  friend double value_of(const Jet& a) { return value_of(a.f); }
};

}  // namespace moto

namespace Eigen {
template <class T, int N> struct NumTraits<moto::Dual<T, N>> : NumTraits<double> {
  using Real = moto::Dual<T, N>;
  using NonInteger = moto::Dual<T, N>;
  using Nested = moto::Dual<T, N>;
  using Literal = moto::Dual<T, N>;
  enum { IsComplex = 0, IsInteger = 0, IsSigned = 1, RequireInitialization = 1, ReadCost = 1, AddCost = 3 * (N + 1), MulCost = 3 * (N + 1) };
};
template <class T> struct NumTraits<moto::Jet<T>> : NumTraits<double> {
  using Real = moto::Jet<T>;
  using NonInteger = moto::Jet<T>;
  using Nested = moto::Jet<T>;
  using Literal = moto::Jet<T>;
  enum { IsComplex = 0, IsInteger = 0, IsSigned = 1, RequireInitialization = 1, ReadCost = 1, AddCost = 9, MulCost = 9 };
};
template <class T, int N, typename Op> struct ScalarBinaryOpTraits<moto::Dual<T, N>, double, Op> { using ReturnType = moto::Dual<T, N>; };
template <class T, int N, typename Op> struct ScalarBinaryOpTraits<double, moto::Dual<T, N>, Op> { using ReturnType = moto::Dual<T, N>; };
template <class T, typename Op> struct ScalarBinaryOpTraits<moto::Jet<T>, double, Op> { using ReturnType = moto::Jet<T>; };
template <class T, typename Op> struct ScalarBinaryOpTraits<double, moto::Jet<T>, Op> { using ReturnType = moto::Jet<T>; };
}  // namespace Eigen
