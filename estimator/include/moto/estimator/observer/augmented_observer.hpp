// Runtimes of augmented observers (docs/observer.md sec. 11): the Observer interface of
// observer.hpp on the 14 states, plus the disturbance estimates d (Augmentation::states order,
// units of unit_of(kind)). Deviation coordinates as the base observers: z = [X - X*; d].
// Timing as their non-augmented counterparts (observer.hpp): the discrete and scheduled forms
// are SampleUse::current like DiscreteObserver, the continuous form SampleUse::held like
// LinearObserver. reset(X_hat_0) sets the 14-state part of the prior; the disturbance prior is
// d = 0 at construction (or set_disturbances) and is kept by reset.
#pragma once

#include <vector>

#include "moto/estimator/observer/augmentation.hpp"
#include "moto/estimator/observer/observer.hpp"

namespace moto::obs {

/// Discrete augmented observer, current-estimate form as DiscreteObserver (observer.hpp):
///   k >= 1:  z_{k|k-1} = A_d z_{k-1|k-1} + B_d du_{k-1}
///   k >= 0:  z_{k|k}   = z_{k|k-1} + L (dy_k - C_a z_{k|k-1} - D du_k)
/// precomposed to z_{k|k} = M z_{k-1|k-1} + Nb du_{k-1} + L dy_k - LD du_k with M = (I - L C_a) A_d,
/// Nb = (I - L C_a) B_d, LD = L D. t_k - t_{k-1} must equal the design's dt (relative 1e-9).
/// No allocation in update().
class AugmentedDiscreteObserver final : public Observer {
 public:
  explicit AugmentedDiscreteObserver(const AugmentedDesign& d);
  const State& estimate() const override { return X_hat_; }
  double gain_speed() const override { return speed_; }
  int outputs() const override { return static_cast<int>(y_star_.size()); }
  SampleUse sample_use() const override { return SampleUse::current; }
  /// Disturbance estimates d (k entries).
  Eigen::VectorXd disturbances() const { return z_.tail(z_.size() - ix::n); }
  void set_disturbances(const Eigen::VectorXd& d) { z_.tail(z_.size() - ix::n) = d; }
  double dt() const { return dt_; }

  // Precomposed matrices (for export and tests).
  const Eigen::MatrixXd& M() const { return M_; }
  const Eigen::MatrixXd& Nb() const { return Nb_; }
  const Eigen::MatrixXd& L() const { return L_; }

 private:
  void start(const SensorSample& s) override;
  void advance(const SensorSample& prev, const SensorSample& s, double dt) override;
  void restart(const State& X_hat_0) override;
  double speed_, dt_;
  State X_star_;
  Input u_star_;
  Eigen::VectorXd y_star_;
  Eigen::MatrixXd M_, ILC_, Nb_, LD_, L_;  ///< (I - L C_a) A_d, I - L C_a, (I - L C_a) B_d, L D, L
  Eigen::VectorXd z_, tmp_;  ///< deviation estimate and step buffer (n)
  State X_hat_;
};

/// Continuous augmented observer: z' = (A_a - G C_a) z + (B_a - G D) du + G dy, integrated exactly
/// over [t_{k-1}, t_k] with (u_{k-1}, y_{k-1}) held as LinearObserver (ZOH, cached for the last dt).
/// Any dt > 0. SampleUse::held.
class AugmentedLinearObserver final : public Observer {
 public:
  explicit AugmentedLinearObserver(const AugmentedDesign& d);
  const State& estimate() const override { return X_hat_; }
  double gain_speed() const override { return speed_; }
  int outputs() const override { return static_cast<int>(y_star_.size()); }
  SampleUse sample_use() const override { return SampleUse::held; }
  Eigen::VectorXd disturbances() const { return z_.tail(z_.size() - ix::n); }

 private:
  void start(const SensorSample&) override {}
  void advance(const SensorSample& prev, const SensorSample& s, double dt) override;
  void restart(const State& X_hat_0) override;
  double speed_;
  State X_star_;
  Input u_star_;
  Eigen::VectorXd y_star_;
  HeldZohStep step_;  ///< F = A_a - G C_a, Bw = [B_a - G D, G] and the cached step map
  Eigen::VectorXd z_;
  State X_hat_;
};

/// Scheduled discrete augmented observer: designs at ascending speeds with one sample time. The
/// recursion of AugmentedDiscreteObserver with M, Nb, LD, L (and I - L C_a for sample 0), X*, u*,
/// y* interpolated linearly at the estimated v_x of X_hat_{k-1} (the prior for sample 0), clamped
/// to the grid, and held for the step (as ScheduledObserver). The disturbance part of z is common
/// to all points. SampleUse::current; t_k - t_{k-1} must equal the designs' dt (relative 1e-9).
class AugmentedScheduledObserver final : public Observer, public DisturbanceStates {
 public:
  explicit AugmentedScheduledObserver(const std::vector<AugmentedDesign>& designs);
  const State& estimate() const override { return X_hat_; }
  double gain_speed() const override { return speed_; }
  int outputs() const override { return static_cast<int>(points_.front().y_star.size()); }
  SampleUse sample_use() const override { return SampleUse::current; }
  const DisturbanceStates* disturbance_states() const override { return this; }
  Eigen::VectorXd disturbances() const override { return d_; }
  /// Sets the disturbance prior d (k entries, units of the augmentation; kept by reset), e.g. a
  /// standstill calibration's means (docs/observer.md sec. 11.9). Throws std::invalid_argument for another size.
  void set_disturbances(const Eigen::VectorXd& d);
  const Augmentation& augmentation() const override { return aug_; }

 private:
  struct Point {
    double speed;
    State X_star;
    Input u_star;
    Eigen::VectorXd y_star;
    Eigen::MatrixXd M, ILC, Nb, LD, L;
  };
  void start(const SensorSample& s) override;
  void advance(const SensorSample& prev, const SensorSample& s, double dt) override;
  void restart(const State& X_hat_0) override { X_hat_ = X_hat_0; }
  /// The recursion at the speed of X_hat_: z = M z + Nb du_{k-1} + L dy_k - LD du_k; for sample 0
  /// (prev null) the update alone, z = (I - L C_a) z + L dy_0 - LD du_0.
  void step(const SensorSample* prev, const SensorSample& s);
  std::vector<Point> points_;
  Augmentation aug_;
  double dt_, speed_;
  Eigen::VectorXd d_;
  State X_hat_;
};

}  // namespace moto::obs
