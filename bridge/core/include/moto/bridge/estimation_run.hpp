// One observer pass over a run record (moto/runs/run_record.hpp): measurements corrupted by SensorNoise, fed
// with the true inputs to a runtime observer sample by sample, and the per-state error metrics.
//
// Lockstep: the observer does not act on the plant (the rider uses the plant's truth), so
// stepping it over the recorded samples after the plant run gives exactly the numbers a
// simultaneous run would; the loop below is the lockstep loop.
//
// Timing: sample k of the record becomes one obs::SensorSample (t_k, u_k, y_k + noise; sample.hpp:
// y_k read at t_k with u_k, as the plants sample it) and X_hat_k = obs.update(sample_k) is the
// estimate at t_k, whatever the observer's form (observer.hpp: a continuous form integrates over
// [t_{k-1}, t_k] with sample k-1 held, a discrete one updates with y_k). The observer is reset to
// X_hat_0 (its prior at t_0) first.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "moto/bridge/metrics.hpp"
#include "moto/bridge/channel_sets.hpp"
#include "moto/bridge/sensor_noise.hpp"
#include "moto/estimator/state_scales.hpp"
#include "moto/estimator/observer/observer.hpp"
#include "moto/runs/run_record.hpp"

namespace moto::bridge {

struct EstimationResult {
  std::vector<double> t;                  ///< [s] the record's sample times
  std::vector<State> X_hat;               ///< estimate at each t_k
  std::vector<Eigen::VectorXd> y;         ///< measurements as fed (noise and bias included)
  std::array<ErrorMetrics, ix::n> metrics;
  State static_estimate = State::Zero();  ///< mean of X_hat over the final window
  State static_truth = State::Zero();     ///< mean of X over the final window
  double final_window = 0.0;              ///< [s]
  /// NEES e_k^T P_k^-1 e_k of every sample (e = X_hat - X, 14 states) when the observer carries a
  /// covariance (Observer::covariance, the Kalman filters); empty otherwise.
  std::vector<double> nees;
  double cpu_per_update = 0.0;            ///< [s] thread CPU time of the update loop / samples
};

/// Runs `obs` (already constructed from its design) over `rec` with measurements y_clean (one
/// per row, the observer's channels) through `noise`, from the prior X_hat_0. Metrics over the
/// whole record, static figures over [t_end - final_window, t_end], relative to `scales`.
/// Throws std::invalid_argument on size mismatches or a record with fewer than 2 rows.
EstimationResult run_estimation(const runs::RunRecord& rec, const std::vector<Eigen::VectorXd>& y_clean,
                                obs::Observer& obs, SensorNoise& noise, const State& X_hat_0,
                                double final_window, const State& scales);

}  // namespace moto::bridge
