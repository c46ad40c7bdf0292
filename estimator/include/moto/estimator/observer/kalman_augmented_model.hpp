// The Jourdain Kalman model with augmentation states (docs/observer.md sec. 10.8 and 11): the 14
// states of eq. (3e) followed by the disturbance states d of an Augmentation (augmentation.hpp),
// n = 14 + k at runtime, for the EKF and UKF (ekf.hpp, ukf.hpp) unchanged.
//
// Continuous model, x = [X; d], u the 4 inputs [N m], with the ONE definition of each disturbance's
// effect (disturbance_state_column / disturbance_output_column of augmentation.hpp, the same the
// Luenberger design linearizes at X*):
//   X' = h(X, u) + E(X) d + w_X,    E(X) = [e_1(X) .. e_k(X)], e_i = disturbance_state_column(X)
//   d_i' = lambda_i d_i + w_i,      lambda_i = -1 / tau_i (Gauss-Markov) or 0 (random walk)
//   y = g(X, h(X, u) + E(X) d) + sum_{i not resistance} f_i(X) d_i + v
// with f_i = 1 on a bias's channel and y_i(X) on a scale factor's (y_i (1 + s), exact), w ~ white of
// intensity blkdiag(Q, diag(q_i)) (Q of the Kalman weights, q_i = the augmentation's
// process_weight: for the filters a physical intensity, data/augmentation/kalman_imu_bias.toml),
// v as the base model. A resistance (a moment -d R_k on wheel k about its axle) is exact in the
// state equation (the speed rows of h are affine in a wheel moment, with M and the moment's
// generalized direction G_M functions of q only) and enters y through X_dot.
// Sampling (dt, u held):
//  - no resistance state (E = 0): the blocks decouple exactly: the base model's exact-ZOH step,
//    Phi and Qd for X (JourdainKalmanModel, sec. 10.6), and per d_i the scalar exact step
//    d_i <- e^{lambda_i dt} d_i, Phi_ii = e^{lambda_i dt}, Qd_ii = q_i (e^{2 lambda_i dt} - 1) / (2 lambda_i)
//    (q_i dt for a random walk): one Jacobian evaluation per step, as the 14-state model;
//  - with a resistance state: the augmented linearization A_a = [[A, E], [0, diag(lambda)]] at x,
//    f(x) = x + Gamma_a a(x) (the exact ZOH step of the linearization, as the base model), Phi_a =
//    e^{A_a dt}, Qd_a by Van Loan, on dense (14 + k)-size matrices (linear/discretize.hpp).
//    Its Jacobian Phi_a omits the term d dE/dX (second order: the change of the wheel moment's
//    generalized direction and of M^-1 with the state, times the resistance).
// Output Jacobian C_a = [dg/dX (scale rows times 1 + s), F], F_i = f_i or dg/dX_dot e_i for a
// resistance (omitting d dE/dX as above). At X*, u*, d = 0 the linearization (A_a, C_a) is exactly
// augment()'s pair (kalman_augmented_model_test).
// Sigma points (UKF): as the base model (one h per point with the mean's Gamma), E(x) of the mean
// (column 0 of measure_points' X, the centre sigma point) for a resistance.
#pragma once

#include "moto/estimator/observer/augmentation.hpp"
#include "moto/estimator/observer/kalman_model.hpp"

namespace moto::obs {

class AugmentedJourdainKalmanModel final : public KalmanModel {
 public:
  /// As JourdainKalmanModel (p, cfg, set, weights, dt) with the augmentation `aug` (k >= 0 states;
  /// process_weight > 0 and time_constant >= 0 each, biases and scale factors with a channel in
  /// `set`; else std::invalid_argument).
  AugmentedJourdainKalmanModel(const VehicleParams& p, const ModelConfig& cfg, const SensorSet& set,
                               const DesignWeights& weights, const Augmentation& aug, double dt = -1.0);
  int states() const override { return ix::n + aug_.size(); }
  int inputs() const override { return iu::n; }
  int outputs() const override { return base_.outputs(); }
  double dt() const override { return base_.dt(); }
  Eigen::VectorXd propagate(const Eigen::VectorXd& x, const Eigen::VectorXd& u) const override;
  KalmanTransition transition(const Eigen::VectorXd& x, const Eigen::VectorXd& u) const override;
  Eigen::VectorXd measure(const Eigen::VectorXd& x, const Eigen::VectorXd& u) const override;
  KalmanOutput output(const Eigen::VectorXd& x, const Eigen::VectorXd& u) const override;
  Eigen::MatrixXd process_covariance(const Eigen::VectorXd& x, const Eigen::VectorXd& u) const override;
  const Eigen::MatrixXd& measurement_covariance() const override { return base_.measurement_covariance(); }
  void linearize(const Eigen::VectorXd& x, const Eigen::VectorXd& u, KalmanLinearization& out) const override;
  void propagate_points(const Eigen::MatrixXd& X, const Eigen::VectorXd& x, const Eigen::VectorXd& u,
                        Eigen::MatrixXd& Y, Eigen::MatrixXd& Qd) const override;
  void measure_points(const Eigen::MatrixXd& X, const Eigen::VectorXd& u, Eigen::MatrixXd& Z) const override;

  /// Continuous linearization at (x, u): A_a (n x n [1/s]) and C_a (m x n), for tests and reports.
  void continuous(const Eigen::VectorXd& x, const Eigen::VectorXd& u, Eigen::MatrixXd& A_a, Eigen::MatrixXd& C_a) const;
  const Augmentation& augmentation() const { return aug_; }
  const JourdainKalmanModel& base() const { return base_; }
  /// Whether a resistance state couples d into the state equation (the dense sampling path).
  bool coupled() const { return coupled_; }

 private:
  struct Point;  // one evaluation at (x, u): A, B, h0, E, X_dot (kalman_augmented_model.cpp)
  Point evaluate(const Eigen::VectorXd& x, const Eigen::VectorXd& u) const;
  void discretize(const Point& pt, const Eigen::VectorXd& x, KalmanLinearization& out, bool gamma_matrix,
                  Eigen::MatrixXd* Gamma) const;
  void outputs_at(const Point& pt, const Eigen::VectorXd& x, Eigen::VectorXd& y, Eigen::MatrixXd* C,
                  Eigen::MatrixXd* D) const;
  void add_output_disturbances(const Eigen::VectorXd& d, Eigen::VectorXd& y) const;

  JourdainKalmanModel base_;
  Augmentation aug_;
  VehicleParams p_;
  ModelConfig cfg_;
  SensorSet set_;
  bool coupled_ = false;
  Eigen::VectorXd lambda_;  ///< k [1/s], -1 / tau_i or 0
  Eigen::VectorXd phi_;     ///< k [-], e^{lambda_i dt}
  Eigen::VectorXd qd_;      ///< k [unit^2], sampled intensity of w_i over dt
  Eigen::MatrixXd Q_a_;     ///< n x n, blkdiag(Q, diag(q_i)) (dense path)
};

/// Prior standard deviations of the augmented filters [state units]: nominal_state_scale(p) for the
/// 14 states (the suite's P0 = diag(N^2), docs/observer.md sec. 10.7) followed, per disturbance, by the
/// file's prior_std when it gives one (Augmentation::has_prior(): every state has one), else
/// nominal_scale(kind) (augmentation.hpp: 100 N, 0.01 rad/s, 0.1 m/s^2, 0.01), the data-sheet bound
/// of an automotive MEMS part's zero offset as one standard deviation (docs/observer.md sec. 10.8).
Eigen::VectorXd augmented_prior_scale(const VehicleParams& p, const Augmentation& aug);

}  // namespace moto::obs
