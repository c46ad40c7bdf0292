// Design weights of the LQR observer (docs/observer.md sec. 3): process weights Q and measurement weights R of the
// dual LQR / steady-state Kalman problem A P + P A^T - P C^T R^-1 C P + Q = 0, G = P C^T R^-1.
// Constant data, loaded from a weights file (moto/io/weights_loader.hpp, data/weights/*.toml) or
// built in code. Format and defaults: docs/observer.md, section "Weights".
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "moto/estimator/observer/heave_mode.hpp"
#include "moto/estimator/sensors.hpp"
#include "moto/estimator/state.hpp"

namespace moto::obs {

/// Q = diag(q), R = diag(r) with r_i = r_scale * noise_density_i^2 unless overridden per channel.
struct DesignWeights {
  std::string name = "default";
  /// Diagonal of Q, one entry per state of X (eq. (3e) order), >= 0. Units: the intensity of a
  /// white process noise on that state's derivative [state unit^2 / s]. Default: identity, the
  /// reference weighting of docs/observer.md sec. 3 (it is what fixes the slowest observer pole near -0.6 1/s at
  /// 80 km/h with the paper's sensors).
  State q = State::Ones();
  /// Multiplies the default R_ii = noise_density_i^2 [unit^2 / Hz = unit^2 s]. > 0.
  double r_scale = 1.0;
  /// Per-channel R_ii overrides [unit^2 s], > 0; replace r_scale * noise_density^2 for that channel.
  std::vector<std::pair<Channel, double>> r_override;
  /// The Kalman filters' process model (ModelConfig::load_transfer of the filters built from this
  /// file, docs/observer.md sec. 12.1): tyre loads with quasi-static load transfer. Read by the
  /// builders of the Kalman models only; the Luenberger designs ignore it.
  bool load_transfer = false;
  /// The Kalman filters' IMU measurement model (ModelConfig::pitch_compliance, docs/observer.md
  /// sec. 12.2): c_theta [rad/N] of the quasi-static suspension pitch theta = c_theta dF_z; 0: none.
  double pitch_compliance = 0.0;
  /// The Kalman filters' tyre shape (docs/danger_history.md "Round tyres in the filters"): the crown radii r_c [m] (front,
  /// rear; WheelParams::crown_radius) of the toroidal tyres of the filters' Jourdain model; a value
  /// < 0 keeps the vehicle file's own. Read by the builders of the Kalman models only.
  double crown_radius_front = -1.0;
  double crown_radius_rear = -1.0;
  /// The Kalman filters' suspension heave mode (docs/observer.md sec. 12.4): two states appended to
  /// the 14 (HeaveKalmanModel); off by default. Read by the builders of the Kalman models only.
  HeaveMode heave;
};

/// The vehicle of the Kalman filters built from w: p with w's crown radii (those >= 0) on its
/// wheels. Throws std::invalid_argument when a crown radius is not below its wheel's radius.
VehicleParams kalman_vehicle(const VehicleParams& p, const DesignWeights& w);

/// Q, 14 x 14 diagonal [state^2/s]. Throws std::invalid_argument on a negative or non-finite entry.
Eigen::MatrixXd process_weights(const DesignWeights& w);

/// R, m x m diagonal (m = set.size(), rows in the set's channel order) [output^2 s].
/// Throws std::invalid_argument, naming the channel, for a negative or non-finite noise density,
/// and when an entry is zero (a zero noise density with no override would make R singular, and
/// the dual LQR problem needs R > 0), or when an override names a channel the set does not have.
Eigen::MatrixXd measurement_weights(const DesignWeights& w, const SensorSet& set);

/// Throws std::invalid_argument naming the channel on a negative or non-finite noise density or
/// bias, an empty set, or a channel listed twice.
void validate_sensor_set(const SensorSet& set);

}  // namespace moto::obs
