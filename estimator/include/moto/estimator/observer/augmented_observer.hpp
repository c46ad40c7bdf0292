// Runtimes of augmented observers (docs/observer.md sec. 11): the Observer interface of
// observer.hpp on the 14 states, plus the disturbance estimates d (Augmentation::states order,
// units of unit_of(kind)). Deviation coordinates as the base observers: z = [X - X*; d].
#pragma once

#include <vector>

#include "moto/estimator/observer/augmentation.hpp"
#include "moto/estimator/observer/observer.hpp"

namespace moto::obs {

/// Discrete augmented observer, current-estimate form: z_k = M z_{k-1} + N du_k + L dy_k with
/// M = (I - L C_a) A_d, N = (I - L C_a) B_d - L D. No allocation in step().
class AugmentedDiscreteObserver final : public Observer {
 public:
  explicit AugmentedDiscreteObserver(const AugmentedDesign& d);
  const State& step(const Input& u, const Eigen::Ref<const Eigen::VectorXd>& y, double dt) override;
  const State& estimate() const override { return X_hat_; }
  void set_estimate(const State& X_hat) override;
  double gain_speed() const override { return speed_; }
  int outputs() const override { return static_cast<int>(y_star_.size()); }
  /// Disturbance estimates d (k entries).
  Eigen::VectorXd disturbances() const { return z_.tail(z_.size() - ix::n); }
  void set_disturbances(const Eigen::VectorXd& d) { z_.tail(z_.size() - ix::n) = d; }
  double dt() const { return dt_; }

  // Precomposed matrices (for export and tests).
  const Eigen::MatrixXd& M() const { return M_; }
  const Eigen::MatrixXd& N() const { return N_; }
  const Eigen::MatrixXd& L() const { return L_; }

 private:
  double speed_, dt_;
  State X_star_;
  Input u_star_;
  Eigen::VectorXd y_star_;
  Eigen::MatrixXd M_, N_, L_;
  Eigen::VectorXd z_, tmp_;  ///< deviation estimate and step buffer (n)
  State X_hat_;
};

/// Continuous augmented observer: z' = (A_a - G C_a) z + (B_a - G D) du + G dy, integrated exactly
/// for u, y held over the step (ZOH, cached for the last dt).
class AugmentedLinearObserver final : public Observer {
 public:
  explicit AugmentedLinearObserver(const AugmentedDesign& d);
  const State& step(const Input& u, const Eigen::Ref<const Eigen::VectorXd>& y, double dt) override;
  const State& estimate() const override { return X_hat_; }
  void set_estimate(const State& X_hat) override;
  double gain_speed() const override { return speed_; }
  int outputs() const override { return static_cast<int>(y_star_.size()); }
  Eigen::VectorXd disturbances() const { return z_.tail(z_.size() - ix::n); }

 private:
  double speed_;
  State X_star_;
  Input u_star_;
  Eigen::VectorXd y_star_;
  Eigen::MatrixXd F_, Bw_;  ///< A_a - G C_a; [B_a - G D, G]
  double dt_cached_ = 0.0;
  Eigen::MatrixXd Phi_, Gamma_;
  Eigen::VectorXd z_, w_;
  State X_hat_;
};

/// Scheduled discrete augmented observer: designs at ascending speeds with one sample time; at
/// each step M, N, L, X*, u*, y* are interpolated linearly at the estimated v_x (clamped to the
/// grid) and held for the step. The disturbance part of z is common to all points.
class AugmentedScheduledObserver final : public Observer {
 public:
  explicit AugmentedScheduledObserver(const std::vector<AugmentedDesign>& designs);
  const State& step(const Input& u, const Eigen::Ref<const Eigen::VectorXd>& y, double dt) override;
  const State& estimate() const override { return X_hat_; }
  void set_estimate(const State& X_hat) override { X_hat_ = X_hat; }
  double gain_speed() const override { return speed_; }
  int outputs() const override { return static_cast<int>(points_.front().y_star.size()); }
  Eigen::VectorXd disturbances() const { return d_; }
  const Augmentation& augmentation() const { return aug_; }

 private:
  struct Point {
    double speed;
    State X_star;
    Input u_star;
    Eigen::VectorXd y_star;
    Eigen::MatrixXd M, N, L;
  };
  std::vector<Point> points_;
  Augmentation aug_;
  double dt_, speed_;
  Eigen::VectorXd d_;
  State X_hat_;
};

}  // namespace moto::obs
