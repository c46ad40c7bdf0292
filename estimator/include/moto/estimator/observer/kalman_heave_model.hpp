// The Jourdain Kalman model with the suspension's heave mode (heave_mode.hpp; docs/observer.md sec.
// 12.4): the 14 states of eq. (3e) followed by z = (s, s'), the travel of the sprung body along the
// rear body's z axis [m] and its rate [m/s], n = 16, for the EKF and UKF (ekf.hpp, ukf.hpp) unchanged.
//
//   X' = h(X, u) + w_X                     (the base model: z does not act on the dynamics)
//   z' = F z + b omega^2 s_0 (n(X) - 1) + w_z,   F = [0 1; -omega^2 -2 zeta omega], b = (0, 1)
//   y  = g(X, h(X, u)) - S M(X, h) (s, s', s''(z, X))   (sensors.hpp, imu_heave_directions)
//
// with S the selection of the set's f_x, f_y, f_z rows (sensor axes 0, 1, 2) and w ~ white of
// intensity blkdiag(Q, diag(q_s, q_s_dot)). Sampling (dt, u held):
//  - X: the base model's exact-ZOH step, Phi and Qd (JourdainKalmanModel, sec. 10.6), one Jacobian
//    evaluation per step;
//  - z: the exact step of its linear mode with the forcing held at n(X_k) over the sample (as u is):
//    z_{k+1} = Phi_z z_k + gamma omega^2 s_0 (n(X_k) - 1), Phi_z = e^{F dt}, gamma = int_0^dt e^{F t} b dt,
//    Qd_z the Van Loan integral of diag(q_s, q_s_dot), all three constant (computed once);
//  - Phi = [[Phi_X, 0], [gamma omega^2 s_0 dn/dX, Phi_z]] (exact for this step), Qd = blkdiag(Qd_X, Qd_z)
//    (the base noise's passage into z within one sample, O(dt^2) through dn/dX, is omitted).
// Output Jacobian C = [C_X - S d(M (s, s', s''))/dX, -S M (e_1 - omega^2 e_3), -S M (e_2 - 2 zeta omega e_3)]
// (exact: forward AD through X and X_dot = h as the base's C, docs/model.md sec. 15.3).
// Sigma points (UKF): X as the base model (one h per point with the mean's Gamma), z by its exact
// step at each point's own n, y at each point's own X_dot.
#pragma once

#include "moto/estimator/observer/heave_mode.hpp"
#include "moto/estimator/observer/kalman_model.hpp"

namespace moto::obs {

class HeaveKalmanModel final : public KalmanModel {
 public:
  static constexpr int kStates = ix::n + 2;  ///< X, s, s'
  /// As JourdainKalmanModel (p, cfg, set, weights, dt) with weights.heave (on, validated: else
  /// std::invalid_argument).
  HeaveKalmanModel(const VehicleParams& p, const ModelConfig& cfg, const SensorSet& set, const DesignWeights& weights,
                   double dt = -1.0);
  int states() const override { return kStates; }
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

  const JourdainKalmanModel& base() const { return base_; }
  const HeaveMode& mode() const { return mode_; }
  const Eigen::Matrix2d& Phi_z() const { return Phi_z_; }    ///< e^{F dt} [-]
  const Eigen::Vector2d& gamma() const { return gamma_; }    ///< int_0^dt e^{F t} b dt [s^2, s]
  const Eigen::Matrix2d& Qd_z() const { return Qd_z_; }      ///< [m^2, m^2/s; ., (m/s)^2]
  /// z_{k+1} (2: [m, m/s]) from z (2) at the load factor n [-] (the header's held step).
  Eigen::Vector2d heave_step(const Eigen::Vector2d& z, double n) const;
  double weight() const { return weight_; }  ///< m g [N] of the load factor

 private:
  /// y += -S M (s, s', s'') at (X, Xd) [output units], y m.
  void add_heave_outputs(const State& X, const State& Xd, double s, double s_dot, Eigen::VectorXd& y) const;
  /// C (m x 16, the base's C in its first 14 columns) and D (m x 4) += the heave rows' Jacobians at
  /// X with the base's linearization lin (X_dot = h and its derivatives); with y, y += the rows' values.
  void add_heave_jacobian(const State& X, const Linearization& lin, double s, double s_dot, Eigen::MatrixXd& C,
                          Eigen::MatrixXd& D, Eigen::VectorXd* y) const;

  JourdainKalmanModel base_;
  HeaveMode mode_;
  double weight_;            ///< [N] m g, static_loads of the filters' vehicle
  int rows_[3] = {-1, -1, -1};  ///< the set's rows of f_x, f_y, f_z (-1: absent)
  Eigen::Matrix2d Phi_z_, Qd_z_;
  Eigen::Vector2d gamma_;
};

/// Prior standard deviations of (s, s') [m, m/s]: the travel of a tenth of a g of load factor,
/// 0.1 s_0, and that travel's rate at the mode's frequency, 0.1 s_0 omega (docs/observer.md sec. 12.4).
Eigen::Vector2d heave_prior_scale(const HeaveMode& h);

}  // namespace moto::obs
