// Scenario runs on the Simbody `matched` plant with the same rider as the Jourdain engine, and the
// trajectory cross-check of issue 3 between the two engines.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "moto/estimator/sensors.hpp"
#include "moto/rider/scenario.hpp"

namespace moto::engines {

struct SimbodyRunOptions {
  double accuracy = 1e-8;  ///< [-] Simbody integrator accuracy (RK-Merson)
  /// When set, SimbodyRun::y holds the clean measurements of this set at every row, synthesized
  /// from the plant's own Simbody kinematics (moto::sim::measure, plant_sensors.hpp). Not owned;
  /// must outlive the call.
  const SensorSet* sensors = nullptr;
};

struct SimbodyRun {
  std::vector<rider::TruthRow> rows;  ///< one per scenario sample (same format as the Jourdain log)
  std::vector<FullState> Z;           ///< [X; x; y] per row, `body` speeds
  /// Clean measurements per row (empty unless SimbodyRunOptions::sensors): y[k] (size
  /// sensors->size()) at the row's state with the row's input u_k (the one applied from t_k on),
  /// i.e. sim::measure(plant, plant.make_state(X_k, u_k, pose_k), *sensors).
  std::vector<Eigen::VectorXd> y;
  /// The plant's own dX/dt (Plant::x_dot, 14) per row at the same state and input as y. Always filled.
  std::vector<State> X_dot;
  rider::RunStatus status;
  long steps_taken = 0;               ///< integrator statistics
  long realizations = 0;
};

/// Runs the scenario on the Simbody plant: initial straight-running state (spec 7), the
/// scenario's rider or replay at its sample rate, fall detection |phi| > fall_roll (the run stops
/// at the first sample beyond it with status `fall`, the log is kept), integrator failures caught.
SimbodyRun run_simbody(const rider::Scenario& s, const SimbodyRunOptions& opt = {});

/// Scales of the trajectory comparison (issue 3): 1 rad for angles, the initial speed for speeds,
/// initial speed / wheel radius for wheel rates, V / 1 m for yaw/roll/steer rates, the static load
/// for tyre forces (moto::nominal_scales, state_scales.hpp); for positions (x, y) the distance
/// scale V * 1 s.
FullState trajectory_scales(const VehicleParams& p, double speed);

struct TrajectoryCheck {
  double max_rel_error = 0.0;  ///< max over samples and states of |a - b| / scale
  int worst_state = -1;        ///< index in FullState
  double worst_time = 0.0;     ///< [s]
  size_t samples = 0;
};
/// Compares two logs sample by sample (same times required).
TrajectoryCheck compare_trajectories(const std::vector<double>& t, const std::vector<FullState>& a,
                                     const std::vector<FullState>& b, const FullState& scale);

}  // namespace moto::engines
