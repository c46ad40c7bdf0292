// Gain schedule: observer designs on a grid of straight-running speeds, interpolated at run time
// by the estimated forward speed (docs/observer.md sec. 2). Constant data.
//
// Interpolation: piecewise linear in speed, entry by entry, of G, X*, u*, y* and of A, B, C, D
// (the linear scheduled observer needs its model at the same point); the speed is clamped to the
// grid range. Limits (docs/observer.md, "Gain schedule"): an entry-wise blend of two stabilizing
// gains is not guaranteed to stabilize the model in between (check a grid fine enough for the
// speed dependence, e.g. by the closed-loop eigenvalues of interpolated() at midpoints); the
// blended G is not the Riccati gain of the blended model; and the schedule variable is itself an
// estimate (v_x is the weakly observable state with the paper's sensors), so a speed error also
// selects a slightly wrong gain.
#pragma once

#include <vector>

#include "moto/estimator/observer/design.hpp"

namespace moto::obs {

struct GainSchedule {
  std::vector<ObserverDesign> designs;  ///< strictly increasing speed, same sensor channels

  double min_speed() const { return designs.front().speed; }  ///< [m/s]
  double max_speed() const { return designs.back().speed; }   ///< [m/s]
  /// Throws std::invalid_argument unless non-empty, speeds strictly increasing, all designs with
  /// the same sensor channels, undetectable states and model configuration.
  void validate() const;
};

/// Designs at each speed in `speeds` [m/s] (sorted, duplicates refused).
GainSchedule design_schedule(const VehicleParams& p, const ModelConfig& cfg, const SensorSet& set,
                             std::vector<double> speeds, const DesignWeights& weights = {},
                             const DesignOptions& opt = {});

/// Interpolated design point.
struct ScheduledPoint {
  double speed = 0.0;    ///< [m/s] the (clamped) speed the point is for
  int lower = 0;         ///< index of the grid design below (or at) speed
  double weight = 0.0;   ///< blend: point = (1 - weight) designs[lower] + weight designs[lower + 1]
  State X_star;
  Input u_star;
  Eigen::VectorXd y_star;     ///< m
  Eigen::MatrixXd A, B, C, D;  ///< 14x14, 14x4, mx14, mx4
  Eigen::MatrixXd G;           ///< 14 x m
};

/// Linear interpolation at `speed` [m/s], clamped to [min_speed, max_speed]. At a grid speed the
/// result equals that design's data exactly (weight 0).
ScheduledPoint interpolate(const GainSchedule& s, double speed);

/// The same into an existing point (no allocation once sized): the runtime path.
void interpolate_into(const GainSchedule& s, double speed, ScheduledPoint& out);

}  // namespace moto::obs
