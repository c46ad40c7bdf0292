// A plant run as the observer benchmark sees it (issue 5): the truth X_k, the inputs u_k applied
// from t_k on, and the clean (noise-free) measurements y_k of a sensor set computed by the plant
// from its own state at (X_k, u_k). Plants: the Jourdain model here (`jourdain`); the Simbody
// `matched` and `realistic` plants in moto::engines (they fill the same record).
#pragma once

#include <functional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "moto/estimator/sensors.hpp"
#include "moto/rider/scenario.hpp"

namespace moto::bridge {

struct PlantRecord {
  std::string plant;                   ///< "jourdain", "matched", "realistic"
  std::vector<rider::TruthRow> rows;   ///< truth log rows: t, X (14), x, y, u, loads, slips
  std::vector<Eigen::VectorXd> y;      ///< clean measurements of `sensors`, one per row
  SensorSet sensors;                   ///< channel order of y
  rider::RunStatus status;
  /// Writes the plant's own truth log and status sidecar to a path (the realistic plant's log
  /// carries extra columns: pitch, heave, suspension travel). Empty: the standard 29-column log
  /// of `rows` (rider::write_run).
  std::function<void(const std::string& log_path)> write_truth;
};

/// The channels of `a` followed by those of `b`, with b's mount and rate: one plant pass then
/// measures both sets (paper channels do not depend on the mount). Throws std::invalid_argument
/// if a channel appears in both.
SensorSet merged_sensor_set(const SensorSet& a, const SensorSet& b);

/// Rows [offset, offset + set.size()) of each y: the measurements of one part of a merged set.
std::vector<Eigen::VectorXd> channel_slice(const std::vector<Eigen::VectorXd>& y, int offset, int count);

/// Runs the scenario on the Jourdain model (corrected profile, body speeds: the model the Simbody
/// `matched` plant reproduces) and measures `sensors` with moto::measure (y = g(X, h(X, u))).
PlantRecord record_jourdain(const rider::Scenario& s, const SensorSet& sensors);

}  // namespace moto::bridge
