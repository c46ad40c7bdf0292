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
  /// longitudinal specific-force offset, then the wheel-speed scale factors, e.g. "front and rear
  /// resistances, the w_x, w_z, f_y biases and the longitudinal specific-force offset, f_x bias
  /// plus g times a static pitch" (data/augmentation/imu_aug.toml); "" for no state.
  std::string states;
  /// "" without prior_std (the steady-state gain); else ", time-varying gain (...)" followed by
  /// ", adaptive process noise (...)" when adaptation.on() and ", steering-torque trigger (...)"
  /// when adaptation.input_trigger() (docs/observer.md sec. 11.1 to 11.3).
  std::string runtime;
};

/// The description of `a` (any file the loader accepts; the states in any order give the same text).
AugmentationText describe(const Augmentation& a);

}  // namespace moto::obs
