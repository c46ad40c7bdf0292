// The danger monitor (docs/danger.md, "Monitor"): per sample, from the observer's estimate X_hat
// (states and relaxed tyre forces) and the raw IMU sample, the per-tyre friction utilisation and
// grip deficit, the roll-stability indicators, and the lowside, highside and fall warnings with
// latency and hysteresis. Real time: (const DangerModel&, DangerData&, inputs), no allocation
// per step (DangerData owns every workspace).
#pragma once

#include <array>

#include <Eigen/Core>

#include "moto/estimator/danger/thresholds.hpp"
#include "moto/estimator/danger/warning_latch.hpp"
#include "moto/estimator/dynamics/model.hpp"
#include "moto/estimator/dynamics/model_data.hpp"
#include "moto/estimator/state.hpp"
#include "moto/estimator/vehicle_params.hpp"

namespace moto::danger {

/// The raw IMU sample the monitor reads (sensor axes = rear-body axes, data/sensors/imu.toml).
struct ImuSample {
  Eigen::Vector3d f_S = Eigen::Vector3d::Zero();  ///< [m/s^2] specific force
  Eigen::Vector3d w_S = Eigen::Vector3d::Zero();  ///< [rad/s] angular rate
};

/// The tyre quantities the monitor judges, per tyre (front 0, rear 1). From an estimate they are
/// the monitor's own (normal loads from the IMU, slips from the estimator's contact kinematics);
/// a perfect estimator would give the plant's own (the truth log's loads, slips and camber:
/// docs/danger.md, "Benchmark", the truth-state column).
struct TyreReading {
  std::array<double, 2> Fz{};     ///< [N] normal loads
  std::array<double, 2> kappa{};  ///< [-] longitudinal slips
  std::array<double, 2> beta{};   ///< [rad] lateral slips
  std::array<double, 2> gamma{};  ///< [rad] cambers
};

enum Warning : int { kLowside = 0, kHighside = 1, kFall = 2, kNumWarnings = 3 };

/// Constants of the monitor (built once).
struct DangerModel {
  Model model;                   ///< the estimator's model (corrected profile): slips at the estimate
  std::array<WheelParams, 2> wheel;  ///< front, rear tyre data
  DangerThresholds thr;
  double dt = 0.005;             ///< [s] sample period
  double wheelbase = 0.0;        ///< [m] l_f + l_r
  double g = 9.81;               ///< [m/s^2]
  /// [m] crown radius of the steady-turn lean phi_ss (docs/danger.md, "Indicators"): the wheels'
  /// crown radii weighted by the static loads (0: thin disc), and the CoM height h_m [m] above the
  /// ground, upright (the machine rolls about its crown line)
  double crown_ss = 0.0, h_m = 0.0;

  /// Throws std::invalid_argument unless 0 <= crown_ss < h_m / 2 (phi_ss defined at every lateral
  /// acceleration); p: the vehicle, thr: thresholds, sample_rate_hz [Hz].
  DangerModel(const VehicleParams& p, const DangerThresholds& thr, double sample_rate_hz);
};

/// Indicators of one sample (front 0, rear 1).
struct DangerIndicators {
  std::array<double, 2> Fz{};            ///< [N] normal loads: eq. (10) times f_v / g plus the load transfer of f_x
  std::array<double, 2> utilisation{};   ///< [-] hypot(F_x/(mu D_x), F_y/(mu D_y)) of the estimated forces
  std::array<double, 2> grip_deficit{};  ///< [-] (|F_law(slips)| - |F_est|) / D, ellipse norms, law at the estimated slips
  std::array<bool, 2> deficit_valid{};   ///< the wheel's relaxation lag sigma_y / |v_x| is within deficit_max_lag (its deficit counts)
  std::array<bool, 2> past_peak{};       ///< the law at the estimated slips is at or past its peak (tyre_peak.hpp)
  /// utilisation >= utilisation_sat, or a valid grip_deficit >= deficit_sat, or past_peak
  std::array<bool, 2> saturated{};
  double kappa_r = 0.0;                  ///< [-] the rear tyre's longitudinal slip read (the reading's kappa[1])
  /// [m/s] the speed slip_min_speed gates: max(|v_x|, |theta_f_dot| R_f, |theta_r_dot| R_r) of the states read (R upright)
  double slip_speed = 0.0;
  bool rear_locked = false;              ///< the rear wheel is loaded and kappa_r <= -kappa_lock
  bool rear_spinning = false;            ///< the rear wheel is loaded and kappa_r >= kappa_spin
  double phi_imu = 0.0;                  ///< [rad] the monitor's own lean: IMU roll rate pulled to phi_ss (complementary)
  bool lean_from_imu = false;            ///< |phi_hat - phi_imu| > lean_disagree: phi is phi_imu
  double phi = 0.0;                      ///< [rad] lean of the indicators: the estimate's, or phi_imu when they disagree
  double phi_dot = 0.0;                  ///< [rad/s] lean rate: the IMU's w_x
  /// [rad/s^2] roll acceleration: the sample difference of w_x low-passed with roll_accel_tau (0 at the first sample)
  double roll_accel = 0.0;
  /// the roll, slowing at its present deceleration -roll_accel sgn(phi_dot), stops at or beyond the
  /// impact lean: phi_dot^2 >= 2 max(0, deceleration) (impact_roll - phi sgn(phi_dot)); true when it does not slow
  /// and at phi_dot = 0 (no roll to stop; the rule that reads it asks front_slide_roll_rate first)
  bool stops_beyond_impact = false;
  /// [m/s^2] the estimate's sideslip rate dv_y/dt (v_y of point V in V axes), low-passed with sideslip_rate_tau
  double v_y_rate = 0.0;
  /// [rad] steady-turn lean of round tyres at the lateral acceleration of thr.turn_reference: -v_x psi_dot
  /// (psi_dot from the gyros), -(v_x psi_dot + v_y_rate) or -(F_fy + F_ry) / m
  double phi_ss = 0.0;
  double roll_imbalance = 0.0;           ///< [rad] (phi - phi_ss) sgn(phi_dot)
  /// [rad] the lean beyond what the ground's force carries: phi minus the steady lean at the
  /// specific force rotated by phi (docs/danger_history.md, "Leads and false warnings on the 35 tuning runs")
  double force_imbalance = 0.0;
  double time_to_impact = 1e9;           ///< [s] (impact_roll - phi sgn(phi_dot)) / |phi_dot| (1e9 when still)
  bool rolling = false;                  ///< roll rate beyond its threshold, impact lean within the horizon
  bool diverging = false;                ///< rolling, and the roll imbalance beyond its threshold
};

/// Workspace and state of one monitor (one per estimator stream).
struct DangerData {
  Data<double> d;                        ///< model workspace
  DangerIndicators ind;
  std::array<WarningLatch, kNumWarnings> latch;
  std::array<double, 2> since_saturation{{1e9, 1e9}};  ///< [s] time since each tyre was last saturated
  /// [s] time since the front's last sample in a saturation that had lasted front_slide_min (read only
  /// with front_slide_min > 0: docs/danger_history.md, "Monitor rules chosen on 128 runs")
  double since_front_slide = 1e9;
  std::array<double, 2> slide_time{};    ///< [s] duration of each tyre's current (or last) saturation
  /// [s] time since each tyre's last sample in a saturation that had lasted fall_saturation_min (read
  /// only with fall_saturation_min > 0: docs/danger_history.md, "Monitor rules chosen on 193 runs")
  std::array<double, 2> since_fall_bar{{1e9, 1e9}};
  int lock_samples = 0;                  ///< samples the rear wheel has been locked in a row (0 while it is not)
  int lock_needed = 1;                   ///< samples of rear_lock_lowside at the model's dt (set by reset, as the latches' counts)
  /// samples of rear_lock_class_bound (set by reset; read only with rear_lock_roll_rate > 0 and the bound > 0)
  int lock_bound_needed = 1;
  /// [s] duration of the rear's present saturation since its last locked sample (0 while locked; read
  /// only with rear_lock_lean > 0: docs/danger.md, "Warnings", RL)
  double unlocked_slide_time = 0.0;
  int spin_samples = 0;                  ///< samples the rear wheel has been spinning in a row (0 while it is not)
  int rear_side = 0;                     ///< sgn(phi) at the onset of the rear's last lock or spin (the side it rolls in to)
  int capsize_samples = 0;               ///< samples the capsize condition (fall_stop_imbalance) has held in a row
  int capsize_needed = 1;                ///< samples of it that raise the fall condition (set by reset from fall_turn_latency)
  /// SC (docs/danger.md, "Warnings"; read only with slow_capsize_speed > 0): samples the slow capsize's
  /// condition has held in a row, and the samples of it that raise the fall condition (set by reset)
  int slow_capsize_samples = 0;
  int slow_capsize_needed = 1;
  /// [-] backward-Euler gains dt / (tau + dt) of the sideslip-rate and roll-acceleration low-passes (set by reset)
  double gain_v_y_rate = 1.0, gain_roll_accel = 1.0;
  double phi_c = 0.0;                    ///< [rad] state of the complementary lean filter
  double v_y_prev = 0.0;                 ///< [m/s] the previous sample's v_y (the sideslip rate's difference)
  double w_x_prev = 0.0;                 ///< [rad/s] the previous sample's w_x (the roll acceleration's difference)
  bool have_prev = false;                ///< v_y_prev and w_x_prev hold a sample (false after reset: the first rates are 0)
  int saturation_side = 0;               ///< sgn(phi) at the last saturation onset
  bool rear_alone = false;               ///< the last rear saturation began with the front unsaturated (a rear slide)
  /// one unbroken rear saturation of the present rear slide lasted rear_slide_min; the slide is the
  /// rear's saturations with gaps of at most memory between them (docs/danger_history.md, "Monitor rules
  /// chosen on 85 runs"). Only this flag carries over a re-saturation within memory: its onset still
  /// re-judges rear_alone (the front unsaturated now and within memory), restarts slide_time[1] and
  /// re-sets saturation_side, as every rear onset does
  bool rear_slide_held = false;
  /// class_hold (H): the class of the last warning up (-1: none since reset), the samples since the
  /// last step a warning was up (counted on finite samples only, capped), and class_hold in samples
  /// (set by reset; read only with class_hold > 0)
  int last_class = -1;
  int since_warning = 0;
  int hold_needed = 1;
  /// CL (docs/danger.md, "Warnings"; read only with highside_hold > 0): highside_hold in samples (set by
  /// reset); it reads last_class and since_warning, which every step keeps
  int highside_hold_needed = 1;
  /// LO (docs/danger.md, "Warnings"; read only with rear_lock_onset_lean > 0): the present lock's first
  /// locked sample read a lean of rear_lock_onset_lean or more, rolling in to its side (false while unlocked)
  bool lock_onset_steep = false;
  /// FL (docs/danger.md, "Warnings"; read only with fall_lean_follow > 0): the indicators' lean rate
  /// [rad/s] and the gyro's roll rate w_x [rad/s], each low-passed by backward Euler over fall_latency
  /// (gain dt / (fall_latency + dt) [-], set by reset), the previous sample's lean phi [rad], and whether
  /// there is one (false after reset: both low-passes stay 0 at the first sample)
  double follow_lean_rate = 0.0, follow_roll_rate = 0.0, gain_follow = 1.0, follow_phi_prev = 0.0;
  bool follow_have_prev = false;
  std::array<bool, kNumWarnings> warning{};  ///< latched warnings after the last step

  explicit DangerData(const DangerModel& m);
  void reset(const DangerModel& m);
};

/// One sample: indicators (docs/danger.md, "Indicators"), conditions and latches ("Warnings"). The
/// tyres' loads come from the IMU and their slips from the estimator's kinematics at X_hat.
/// A sample with a non-finite X_hat or IMU reading is skipped as if it had not come: the filters, the
/// roll and tyre indicators, saturation times, counters and latches keep the last finite sample's
/// values, and the next finite sample's differences are to that sample (docs/danger_history.md, "Monitor
/// rules chosen on 85 runs").
void danger_step(const DangerModel& m, DangerData& dd, const State& X_hat, const ImuSample& imu);
/// The same with the tyres' loads, slips and camber given (`tyres`, e.g. the plant's truth); the
/// forces are X_hat's relaxed forces F_fx..F_ry, the lean and speed X_hat's.
void danger_step(const DangerModel& m, DangerData& dd, const State& X_hat, const ImuSample& imu,
                 const TyreReading& tyres);

}  // namespace moto::danger
