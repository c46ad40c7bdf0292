// The printed description of an augmentation (docs/observer.md sec. 11): which disturbance states
// it appends and which runtime its prior_std and [adaptation] select. THE one place the report,
// the suite's observer descriptions and `moto estimate` take these words from, so that every text
// describes the file actually loaded, not the default one.
#pragma once

#include <string>

#include "moto/estimator/observer/augmentation.hpp"

namespace moto::obs {

struct AugmentationText {
  /// The disturbance kinds, resistances first, then the biases in Disturbance order, then the
  /// longitudinal specific-force offset (IMU set only), then the wheel-speed scale factors, e.g.
  /// "front and rear resistances, the w_x, w_z, f_y biases and the longitudinal specific-force
  /// offset, f_x bias plus g times a static pitch" (data/augmentation/imu_aug.toml on the IMU set);
  /// "" for no state.
  std::string states;
  /// "" without prior_std (the steady-state gain); else ", time-varying gain (...)" followed by
  /// ", adaptive process noise (...)" when adaptation.on() and ", steering-torque trigger (...)"
  /// when adaptation.input_trigger() (docs/observer.md sec. 11.1 to 11.3), and `calibration` last.
  std::string runtime;
  /// ", gyro biases from a T s standstill calibration before the ride (sec. 11.9)" when calibration.on(),
  /// else "" (also said by the Kalman filters on such a file, docs/observer.md sec. 10.8).
  std::string calibration;
};

/// The description of `a` on the sensor set `set` it is designed for (any file the loader accepts;
/// the states in any order give the same text). Each bias is named by the channel of `set` it acts
/// on (disturbance_channel: paper set phi_dot, psi_dot, v_x_dot, v_y_dot; IMU set w_x, ..., f_z), and
/// the static-pitch sentence is said only when accel_bias_x acts on the IMU's f_x.
AugmentationText describe(const Augmentation& a, const SensorSet& set);

/// What a runtime that uses neither prior_std nor [adaptation] drops of `a`: "" without prior_std,
/// else "; prior_std not used (<form>)" or "; prior_std and adaptation not used (<form>)" when
/// adaptation.on(); `form` names that runtime, e.g. "continuous form", "steady gain".
std::string unused_text(const Augmentation& a, const std::string& form);

}  // namespace moto::obs
