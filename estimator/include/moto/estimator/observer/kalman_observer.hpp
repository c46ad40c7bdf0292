// The Kalman filters (ekf.hpp, ukf.hpp) as runtime observers (observer.hpp): the same sample record
// and clock as every other observer, so the suite and the CLI run them through one interface.
// docs/observer.md sec. 5 and 10.
//
// Equation: the filter's own recursion on its KalmanModel (ekf.hpp / ukf.hpp), the 14 states of
// eq. (3e) followed by k >= 0 augmentation states (kalman_augmented_model.hpp), 4 inputs [N m]:
//   k = 0:   x_{0|0} = update of the prior (X_hat_0, P0) with y_0 (modelled with u_0)
//   k >= 1:  prediction over [t_{k-1}, t_k) with u_{k-1}, update with y_k modelled with u_k
// Inputs: SensorSample (t_k, u_k, y_k); t_k - t_{k-1} must equal the model's dt to kRelJitter.
// Outputs: estimate() = the 14 states of x_{k|k}; covariance() = their 14 x 14 block of P_{k|k}
//   [state units^2] (the run loop's NEES has 14 dof for every filter); disturbances() = the k
//   augmentation states; gain_speed() = the estimated v_x [m/s] (relinearized every sample).
// health(): the filter-consistency flag of the last update (nis_health.hpp): the filter's e_k = nu^T
//   S^-1 nu summed over the last kHealthWindow against its chi-square bound; it reads only the
//   filter's innovation and changes nothing in the estimate.
// reset(X_hat_0): the prior [X_hat_0; d_0] with the construction's P0 and disturbance prior d_0, and
//   an empty health window.
// Timing: SampleUse::current (observer.hpp).
// Copy semantics: the filter shares its constant model (shared_ptr); a copy forks the estimate,
//   the covariance and the clock.
#pragma once

#include <memory>

#include "moto/estimator/observer/ekf.hpp"
#include "moto/estimator/observer/nis_health.hpp"
#include "moto/estimator/observer/observer.hpp"
#include "moto/estimator/observer/ukf.hpp"

namespace moto::obs {

template <class Filter>
class KalmanObserver final : public Observer {
 public:
  /// Accepted |t_k - t_{k-1} - dt| / dt: the grid of a synthetic or recorded stream at the model's rate.
  static constexpr double kRelJitter = 1e-9;

  /// filter: constructed with its prior (x0 = [X_hat_0; d_0], P0); P0 and d_0 are kept for reset().
  /// The model must have 14 + k states (k >= 0) and 4 inputs. Throws std::invalid_argument otherwise.
  explicit KalmanObserver(Filter filter);
  const State& estimate() const override { return X_hat_; }
  double gain_speed() const override { return X_hat_(ix::v_x); }
  int outputs() const override { return outputs_; }
  SampleUse sample_use() const override { return SampleUse::current; }
  /// The 14 x 14 block of the filter's P_{k|k}, formed on the first call after an update (the UKF's
  /// is a product, S S^T, that a run not reading it need not pay per sample): the same matrix, bit
  /// for bit, as forming it at every update. Not for concurrent calls on one observer.
  const Eigen::MatrixXd* covariance() const override;
  const Filter& filter() const { return filter_; }
  const NisHealth& health() const { return health_; }  ///< of the last update (header)
  /// Augmentation-state estimates (k entries, units of the model's augmentation; empty for k = 0).
  Eigen::VectorXd disturbances() const { return filter_.estimate().tail(filter_.model().states() - ix::n); }

 private:
  void start(const SensorSample& s) override { step(s); }
  void advance(const SensorSample& prev, const SensorSample& s, double dt) override;
  void restart(const State& X_hat_0) override;
  void step(const SensorSample& s);

  Filter filter_;
  Eigen::MatrixXd P0_;  ///< prior covariance, n x n (n = 14 + k)
  Eigen::VectorXd d0_;  ///< prior of the k augmentation states
  double dt_;           ///< [s] the model's sample time
  int outputs_;
  State X_hat_;
  mutable Eigen::MatrixXd P_;   ///< 14 x 14 block of P_{k|k} (when not P_stale_)
  mutable bool P_stale_ = false;  ///< an update since P_ was formed (covariance() forms it)
  NisHealth health_;    ///< the window of the filter's e_k (m outputs, dt)
};

extern template class KalmanObserver<ExtendedKalmanFilter>;
extern template class KalmanObserver<UnscentedKalmanFilter>;

using EkfObserver = KalmanObserver<ExtendedKalmanFilter>;
using UkfObserver = KalmanObserver<UnscentedKalmanFilter>;

/// The health window of ob when it is a Kalman observer (EkfObserver, UkfObserver), else nullptr.
const NisHealth* kalman_health(const Observer& ob);

/// Two-sided 95 % band [lo, hi] of a chi-square variable with k degrees of freedom (the NEES of a
/// consistent filter with k states), by the Wilson-Hilferty approximation
/// (chi2_k / k)^(1/3) ~ N(1 - 2 / (9 k), 2 / (9 k)): k (1 - a -+ z sqrt(a))^3, a = 2 / (9 k),
/// z = 1.959964 (the 97.5 % normal quantile). k = 14: [5.609, 26.12] against the exact
/// [5.629, 26.119] (error < 0.4 %). Throws std::invalid_argument for k < 1.
struct ChiSquareBand {
  double lo, hi;
};
ChiSquareBand chi_square_band_95(int k);

}  // namespace moto::obs
