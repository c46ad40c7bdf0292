// Sensor sets and the nonlinear output map y = g(X, X_dot, u) with its exact linearization (docs/model.md sec. 12).
//  - `paper` channels: v_x_dot, v_y_dot (derivatives of the generalized speeds) and psi_dot, phi_dot
//    (sec. 4: C = [H A; F], D = [H B; 0]; the printed F selects psi_dot then phi_dot, kept).
//  - `imu` channels: specific force and angular rate at a mount point S fixed in the rear body,
//    in sensor axes (mount rotation R_GrS from rear-body axes), exact kinematics: gravity projection,
//    centripetal and lever-arm terms included; optional wheel speeds and steer angle.
#pragma once

#include <string>
#include <vector>

#include "moto/estimator/jourdain.hpp"

namespace moto {

enum class Channel {
  v_x_dot, v_y_dot, psi_dot, phi_dot,             ///< paper set [m/s^2, m/s^2, rad/s, rad/s]
  f_x, f_y, f_z,                                  ///< IMU specific force, sensor axes [m/s^2]
  w_x, w_y, w_z,                                  ///< IMU angular rate, sensor axes [rad/s]
  wheel_speed_front, wheel_speed_rear,            ///< theta_f_dot, theta_r_dot [rad/s]
  steer_angle                                     ///< delta [rad]
};
const char* to_string(Channel);
const char* unit_of(Channel);
/// Parse a channel name; throws std::invalid_argument listing the allowed names.
Channel parse_channel(const std::string& name);
/// All channel names, for messages.
std::string channel_names();

struct ChannelSpec {
  Channel channel;
  double noise_density = 0.0;  ///< [unit/sqrt(Hz)] white-noise amplitude spectral density (>= 0)
  double bias = 0.0;           ///< [unit] constant bias, used when synthesizing measurements
};

/// A sensor set: which channels, their noise, and the IMU mount (data, loaded from TOML).
struct SensorSet {
  std::string name;
  std::vector<ChannelSpec> channels;
  Eigen::Vector3d p_GrS_Gr = Eigen::Vector3d::Zero();   ///< [m] mount point from G_r, rear-body axes
  Eigen::Matrix3d R_GrS = Eigen::Matrix3d::Identity();  ///< sensor axes to rear-body axes
  double rate_hz = 200.0;                                ///< [Hz] sample rate of the sensor stream

  int size() const { return static_cast<int>(channels.size()); }
  /// True when the set contains an acceleration channel (v_x_dot, v_y_dot, f_x, f_y, f_z): what a
  /// plant must realize its accelerations for (the plants' gyros read velocities only).
  bool has_acceleration_channels() const;
  /// True when the model's output map g(X, X_dot) of this set depends on X_dot under cfg: an
  /// acceleration channel, or a gyro channel (w_x, w_y, w_z) with cfg.pitch_compliance != 0 (the
  /// pitch rate theta_dot reads the force and speed rates, suspension_pitch.hpp).
  bool needs_state_derivative(const ModelConfig& cfg) const;
};

/// The paper's sensor set (sec. 4): [v_x_dot, v_y_dot, psi_dot, phi_dot], noise densities given.
SensorSet paper_sensor_set(double accel_noise = 0.01, double rate_noise = 0.001);

template <class T> using VecX = Eigen::Matrix<T, Eigen::Dynamic, 1>;

/// y = g(X, X_dot) (no direct input feed-through besides through X_dot). Size = set.size().
template <class T>
VecX<T> output_map(const VehicleParams& p, const ModelConfig& cfg, const SensorSet& set, const StateT<T>& X,
                   const StateT<T>& X_dot);

/// The IMU's specific force per unit of the suspension heave (docs/observer.md sec. 12.4): the rear
/// body lowered by a travel s along its own z axis moves the sensor by -s z_Gr, whose acceleration
/// -(s'' z_Gr + 2 s' z_Gr' + s z_Gr'') adds to the specific force. In sensor axes, on the rear body
/// without the quasi-static pitch (R_OS = R_OGr R_GrS), that is -M (s, s', s''), with
/// M = R_OS^T [z_Gr'', 2 z_Gr', z_Gr] (3 x 3 [1/s^2, 1/s, -]) at (X, X_dot) (14 each, eq. (3e) order).
template <class T>
Mat3<T> imu_heave_directions(const VehicleParams& p, const ModelConfig& cfg, const SensorSet& set, const StateT<T>& X,
                             const StateT<T>& X_dot);

/// Output with X_dot = h(X, u).
Eigen::VectorXd measure(const VehicleParams& p, const ModelConfig& cfg, const SensorSet& set, const State& X,
                        const Input& u);

/// Exact linearization of y = g(X, h(X, u)) at (X, u): y ~ y0 + C dX + D du.
struct OutputLinearization {
  Eigen::VectorXd y0;  ///< m
  Eigen::MatrixXd C;   ///< m x 14
  Eigen::MatrixXd D;   ///< m x 4
};
OutputLinearization linearize_outputs(const VehicleParams& p, const ModelConfig& cfg, const SensorSet& set,
                                      const State& X, const Input& u);

}  // namespace moto
