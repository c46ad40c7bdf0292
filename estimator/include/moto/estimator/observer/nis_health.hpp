// Filter health by the normalised innovation squared over a sliding window: a per-step flag that a
// Kalman filter's innovations are larger than its own covariance explains. docs/observer.md sec.
// "Filter health" and docs/danger.md "Filter health record".
//
// Equation, per update k (k = 0 the first after construction or reset):
//   e_k = nu_k^T S_k^-1 nu_k      nu_k = y_k - g(x_{k|k-1}, u_k) the innovation, S_k its covariance
//                                 (EKF: C P_{k|k-1} C^T + Rd; UKF: the sigma-point S_y S_y^T)
//   E_k = sum of the last c = min(k + 1, N) values e_j,   N = max(1, round(T_w / dt))
//   unhealthy_k = E_k > chi2_{1-alpha}(c m)
// For a consistent filter (linear-Gaussian, right model) the e_k are independent chi-square
// variables with m degrees of freedom, so E_k is chi-square with c m degrees of freedom and the flag
// is up with probability alpha at every sample (a per-test level, as the adaptive noise of the
// time-varying augmented observer, augmented_tv_observer.hpp; the quantile by Wilson-Hilferty,
// chi_square_upper there: < 0.3 % above the exact value at c m >= 24, conservative).
//   alpha = kNisFalseAlarm = 1e-3: one flagged sample in 1000 (5 s at 200 Hz) on a consistent filter
//     (the Wilson-Hilferty bound at c m = 160 is the exact quantile of level 0.99e-3);
//   T_w = kHealthWindow = 0.1 s: the window over which the flag integrates. It is as long as the
//     monitor's common_slide (0.1 s) and shorter than its fall latency (0.15 s); its latency (0.02 s)
//     and rear_slide_min (0.03 s) are shorter: a lowside or highside may rest on less than 0.1 s,
//     while c m averages over samples: with the IMU set (m = 8: 6 inertial channels, 2 wheel speeds)
//     N = 20 at 200 Hz, c m = 160, the bound 221.1 lies 61.1 above the mean 160, and one outlier
//     sample of e = 40 (mean 8) lifts E by 32 only: it alone does not flag.
// Inputs: m >= 1 outputs, dt > 0 [s], window T_w > 0 [s]; push(e) e >= 0 [-] (a NaN or infinite e
//   flags). Outputs: nis() = e_k, window_sum() = E_k, bound() = chi2_{1-alpha}(c m), unhealthy().
// No allocation after construction (ring buffer and bounds sized there); reset() empties the window.
#pragma once

#include <Eigen/Core>

namespace moto::obs {

/// [s] the health window T_w (header).
inline constexpr double kHealthWindow = 0.1;

class NisHealth {
 public:
  NisHealth() = default;  ///< empty: window() 0, push() throws std::logic_error
  /// m >= 1 outputs, dt > 0 [s], window > 0 [s]; throws std::invalid_argument otherwise.
  NisHealth(int m, double dt, double window = kHealthWindow);
  /// Adds e_k [-]; returns unhealthy_k.
  bool push(double e);
  void reset();
  double nis() const { return nis_; }           ///< e_k of the last push [-]
  double window_sum() const { return sum_; }    ///< E_k [-]
  double bound() const { return count_ > 0 ? bound_(count_ - 1) : 0.0; }  ///< chi2_{1-alpha}(c m) [-]
  bool unhealthy() const { return unhealthy_; }
  int window() const { return static_cast<int>(buf_.size()); }  ///< N [samples]
  int outputs() const { return m_; }

 private:
  int m_ = 0;
  Eigen::VectorXd buf_;    ///< the last N values e_j (ring)
  Eigen::VectorXd bound_;  ///< chi2_{1-alpha}(c m), c = 1..N
  int head_ = 0, count_ = 0;
  double nis_ = 0.0, sum_ = 0.0;
  bool unhealthy_ = false;
};

}  // namespace moto::obs
