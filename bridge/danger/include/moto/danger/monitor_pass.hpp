// One pass of the danger monitor over a run (docs/danger.md, "Benchmark"): the monitor stepped on
// a state sequence (the observer's estimates, or the plant's truth) with the IMU samples, and what
// its warnings did against the run's event truth.
#pragma once

#include <array>
#include <vector>

#include <Eigen/Core>

#include "moto/danger/event_truth.hpp"
#include "moto/estimator/danger/monitor.hpp"
#include "moto/estimator/sensors.hpp"
#include "moto/runs/run_record.hpp"

namespace moto::danger {

/// Per-sample record of a pass.
struct MonitorTrace {
  std::vector<DangerIndicators> indicators;
  std::vector<std::array<bool, kNumWarnings>> warnings;
};

/// What the warnings did. Warnings before arm_time are ignored (observer convergence). On a
/// dangerous run with a cause onset t_c (cause_onset.hpp), a warning raised before t_c warns of a
/// danger that does not exist yet: it is a false warning (`early`), never a detection nor a class
/// error; the detection is the first warning of the true class at or after t_c, so lead <= t_impact - t_c.
struct Detection {
  bool detected = false;       ///< a warning of the true class was raised in [t_c, t_impact) (dangerous runs)
  double lead = -1.0;          ///< [s] impact time minus the first warning of the true class in [t_c, t_impact)
  double first_warning = -1.0; ///< [s] first warning of any class at or after t_c (< 0: none)
  int first_class = -1;        ///< Warning of the first warning (-1: none)
  bool wrong_class = false;    ///< a warning of another class was raised in [t_c, t_impact) (or at all on a safe run)
  int onsets = 0;              ///< warnings raised (rising edges, every class) before the impact or the end
  int early = 0;               ///< of those, raised before the cause onset t_c (dangerous runs): false warnings
  double first_early = -1.0;   ///< [s] the first of them (< 0: none)
};

/// The IMU part of a measurement row of `set` (channels f_x..w_z by name; absent ones stay zero).
ImuSample imu_of(const SensorSet& set, const Eigen::VectorXd& y);

/// Steps a fresh monitor over X[k], imu[k] (same length as t); with `tyres` (same length), each
/// sample's tyre loads, slips and camber are tyres[k] instead of the monitor's own reading.
MonitorTrace monitor_pass(const DangerModel& m, const std::vector<State>& X, const std::vector<ImuSample>& imu,
                          const std::vector<TyreReading>* tyres = nullptr);
/// The plant's own tyre quantities of each sample of a record with the contact columns
/// (runs::icontact: loads, slips, camber; run_record.hpp): what a perfect estimator would give.
std::vector<TyreReading> plant_tyres(const runs::RunRecord& rec);
/// Judges a pass against `truth` (t: the sample times [s]; arm_time [s]; t_cause [s]: the run's cause
/// onset, < 0 when it has none, and then every warning after arm_time counts as before).
Detection judge(const MonitorTrace& tr, const std::vector<double>& t, const EventTruth& truth, double arm_time,
                double t_cause = -1.0);

}  // namespace moto::danger
