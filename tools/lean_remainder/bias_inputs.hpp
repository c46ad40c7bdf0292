// How an IMU bias enters the linear prediction of the time-varying filter's static error
// (obs::time_varying_window_error, docs/observer.md sec. 11.10), and the root mean square over draws of
// rule E's expected error (sec. 11.11). One implementation for moto_lean_remainder's predict and expected
// modes and for lean_expected_test.
#pragma once

#include <cmath>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "moto/estimator/observer/augmentation.hpp"
#include "moto/estimator/state.hpp"

namespace moto::tools {

/// imu.toml's bias order: f_x, f_y, f_z [m/s^2], w_x, w_y, w_z [rad/s].
inline const char* const kBiasNames[6] = {"f_x", "f_y", "f_z", "w_x", "w_y", "w_z"};

/// The state index (ix::n + i) of disturbance k in d, or -1.
inline int aug_index(const obs::AugmentedDesign& d, obs::Disturbance k) {
  for (int i = 0; i < d.augmentation.size(); ++i)
    if (d.augmentation.states[static_cast<std::size_t>(i)].kind == k) return ix::n + i;
  return -1;
}
/// The output row of channel `name` in d's sensor set, or -1.
inline int channel_row(const obs::AugmentedDesign& d, const std::string& name) {
  for (int i = 0; i < d.base.sensors.size(); ++i)
    if (std::string(to_string(d.base.sensors.channels[static_cast<std::size_t>(i)].channel)) == name) return i;
  return -1;
}
/// The state of a bias channel (w_x -> gyro_bias_x, ...) or -1 (no state: an output offset).
inline int bias_state(const obs::AugmentedDesign& d, const std::string& ch) {
  using obs::Disturbance;
  static const std::map<std::string, Disturbance> m{
      {"f_x", Disturbance::accel_bias_x}, {"f_y", Disturbance::accel_bias_y}, {"f_z", Disturbance::accel_bias_z},
      {"w_x", Disturbance::gyro_bias_x},  {"w_y", Disturbance::gyro_bias_y},  {"w_z", Disturbance::gyro_bias_z}};
  return aug_index(d, m.at(ch));
}

/// Adds bias b of channel ch (kBiasNames) to the prediction's inputs (sec. 11.10, "The prediction"): a
/// state's start (0) minus its truth b into e0 (n [state units]); a calibrated state starts at b_hat, so
/// its share is the calibration residual, which the caller adds (nothing here); a channel without a
/// state is a constant output offset b in o (m [output units]). Returns whether the state is calibrated.
inline bool add_bias_input(const obs::AugmentedDesign& d, const std::string& ch, double b,
                           const std::vector<bool>& calibrated, Eigen::VectorXd& e0, Eigen::VectorXd& o) {
  const int s = bias_state(d, ch);
  const bool cal = s >= 0 && static_cast<std::size_t>(s) < calibrated.size() && calibrated[static_cast<std::size_t>(s)];
  if (s >= 0) {
    if (!cal) e0(s) -= b;
  } else {
    const int r = channel_row(d, ch);
    if (r < 0) throw std::runtime_error("add_bias_input: channel " + ch + " not in the design's set");
    o(r) += b;
  }
  return cal;
}

/// The root mean square over the draws, per component: sqrt(sum_i x_i^2 / M). x: M >= 1 entries, each
/// 3 [lean deg, F_fy N, F_ry N] (rule E's static errors).
inline Eigen::Vector3d rms_over_draws(const std::vector<Eigen::Vector3d>& x) {
  if (x.empty()) throw std::invalid_argument("rms_over_draws: no draws");
  Eigen::Vector3d s = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& v : x) s += v.cwiseProduct(v);
  return (s / static_cast<double>(x.size())).cwiseSqrt();
}

}  // namespace moto::tools
