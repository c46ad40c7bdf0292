// A warning with latency and hysteresis (docs/danger.md, "Warnings"): raised when its condition has
// held for on_samples consecutive samples, released when it has been false for off_samples.
#pragma once

namespace moto::danger {

struct WarningLatch {
  int on_samples = 1;   ///< latency in samples (>= 1): raised at the on_samples-th true sample
  int off_samples = 1;  ///< release in samples (>= 1)
  int run = 0;          ///< consecutive samples of the current condition value
  bool active = false;  ///< the warning's state

  /// One sample of the condition; returns the warning's state after it.
  bool update(bool condition) {
    if (condition != active) {
      ++run;
      if (run >= (condition ? on_samples : off_samples)) {
        active = condition;
        run = 0;
      }
    } else {
      run = 0;
    }
    return active;
  }
  void reset() { run = 0; active = false; }
};

}  // namespace moto::danger
