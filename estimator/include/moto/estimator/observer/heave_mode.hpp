// The suspension's heave mode of the Kalman filters (docs/observer.md sec. 12.4): a second-order
// mode of the sprung body's travel s along the rear body's z axis, driven by the body-axis load
// factor n of the filter's own state,
//
//   s'' = -2 zeta omega s' - omega^2 (s - s_0 (n - 1)),
//   n   = ((F_fz + F_rz) cos(phi) - (F_fy + F_ry) sin(phi)) / (m g) = cos(phi) - (F_fy + F_ry) sin(phi) / (m g),
//
// the model's transferred loads summing to the weight m g (sec. 12.1). s > 0 compresses (the body
// lowered); the IMU sees the travel's acceleration (sensors.hpp, imu_heave_directions). The mode
// does not feed back into the 14-state dynamics: the tyre loads and h are unchanged.
#pragma once

#include "moto/estimator/state.hpp"

namespace moto::obs {

/// The mode's constants and noise (all > 0 when on; DesignWeights::heave, [model] heave_* keys).
struct HeaveMode {
  bool on = false;
  double omega = 0.0;     ///< [rad/s] undamped frequency
  double zeta = 0.0;      ///< [-] damping ratio
  double s_0 = 0.0;       ///< [m] quasi-static travel per unit load factor (g / omega^2 for a linear spring)
  double q_s = 0.0;       ///< [m^2/s] intensity of a white process noise on ds/dt
  double q_s_dot = 0.0;   ///< [(m/s)^2/s] intensity of a white process noise on ds_dot/dt
};

/// n of the header at X (14 [state units]); weight = m g [N] (> 0).
template <class T> T heave_load_factor(const StateT<T>& X, double weight) {
  using std::cos; using std::sin;
  return cos(X(ix::phi)) - (X(ix::F_fy) + X(ix::F_ry)) * sin(X(ix::phi)) / weight;
}

/// s'' of the header [m/s^2] at the travel s [m], its rate s_dot [m/s] and the load factor n [-].
template <class T> T heave_acceleration(const HeaveMode& h, const T& s, const T& s_dot, const T& n) {
  return -2.0 * h.zeta * h.omega * s_dot - h.omega * h.omega * (s - h.s_0 * (n - 1.0));
}

/// Throws std::invalid_argument naming the field unless every constant is finite and > 0 (when on).
void validate(const HeaveMode& h);

}  // namespace moto::obs
