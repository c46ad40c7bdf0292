// Thresholds of the danger monitor (docs/danger.md, "Monitor"), read from data/danger/thresholds.toml
// by moto::danger::load_thresholds (bridge/danger). Every value states its physical meaning; all
// were set on tuning runs of scenarios/danger (which runs for each key: the data file's header).
#pragma once

#include "moto/estimator/units.hpp"

namespace moto::danger {

/// The lateral acceleration a the steady-turn lean phi_ss is taken at (docs/danger_history.md, "A rear-slide
/// steady-turn reference"): the yaw rate's v_x psi_dot, the path's v_x psi_dot + dv_y/dt (the
/// course rate), the estimate's lateral tyre forces (F_fy + F_ry) / m, or the accelerometer's specific
/// force rotated into the horizontal (docs/danger_history.md, "Leads and false warnings on the 35 tuning runs").
enum class TurnReference { yaw_rate, course_rate, tyre_forces, specific_force };

struct DangerThresholds {
  double mu_nominal = 1.0;       ///< [-] road friction factor the utilisation is judged against (1: the tyre data's road)
  double utilisation_sat = 1.25;  ///< [-] combined friction utilisation at which a tyre counts as saturated (1 + load-estimate error)
  double deficit_sat = 0.25;     ///< [-] grip deficit (law force at the estimated slips minus the estimate, / peak) of a sliding tyre
  double deficit_max_lag = 0.03;  ///< [s] the grip deficit counts only while the relaxation lag sigma_y / |v_x| is within this
  double lift_fraction = 0.15;    ///< [-] a wheel below this fraction of its static load is lifting, never saturated
  double peak_slip_step = 1e-3;   ///< [-, rad] slip increase of the peak test (tyre_peak.hpp), as the event truth's
  /// [m/s] below this speed of the reading (DangerIndicators::slip_speed, the largest of |v_x| and the wheels' rim speeds)
  /// the slip-based tests (past the peak, locked, spinning) are not read: a wheel-speed
  /// error dv is a slip error dv / max(|v_x|, v_min = 1 m/s); 3 x 0.042 m/s noise / 0.1 peak slip = 1.26 m/s of |v_x| (the
  /// rim-speed terms a heuristic: docs/danger_history.md, "Monitor rules chosen on 128 runs", S'), the data file's
  /// value (0: read at every speed, the monitor before docs/danger_history.md "Monitor rules chosen on 128 runs")
  double slip_min_speed = 0.0;
  double lean_min = 0.17;        ///< [rad] lean below which a saturated tyre is not a lowside threat (upright braking)
  double lean_filter_tau = 0.5;  ///< [s] time constant pulling the gyro-integrated lean to the steady-turn lean
  double lean_disagree = 1.5533430342749535;  ///< [rad] the estimate's lean is replaced by the IMU's when they differ by more (89 deg: never, as the data file)
  TurnReference turn_reference = TurnReference::course_rate;  ///< the lateral acceleration of phi_ss (the data file's)
  double sideslip_rate_tau = 0.05;  ///< [s] low-pass time constant of the estimate's sideslip rate dv_y/dt (course_rate)
  double roll_imbalance = 0.17;  ///< [rad] |phi - phi_ss| in the direction of the roll rate: lean not carried by the turn
  /// [rad] a front saturation is a lowside only while the lean exceeds what the ground's force carries
  /// by this, to the side leaned at the onset (-pi/2 or below: always, the monitor before the 35-run section)
  double front_force_imbalance = -1.5707963267948966;
  double roll_rate = 0.35;       ///< [rad/s] roll rate away from the steady turn that counts as diverging
  /// [rad/s] inward roll rate of a front slide: a saturated front while the machine rolls in this fast
  /// (to the side leaned at the onset), and the roll, slowing at its present rate, would stop beyond
  /// the impact lean, is a lowside whatever the force imbalance (0: off, the monitor before "Monitor
  /// rules chosen on 55 runs")
  double front_slide_roll_rate = 0.0;
  /// [rad/s] K of docs/danger_history.md, "Monitor rules chosen on 193 runs": the lowside of a rear wheel
  /// locked for rear_lock_lowside is deferred to rear_lock_class_bound unless the machine rolls in (to
  /// the side leaned at the lock's onset) this fast: decided while the rate holds (every sample, not
  /// latched) or once the lock has lasted the bound (0: off, every lock of rear_lock_lowside rolling
  /// in is a lowside, the monitor before that section)
  double rear_lock_roll_rate = 0.0;
  double roll_accel_tau = 0.02;  ///< [s] low-pass time constant of the roll acceleration (the gyro's w_x differenced)
  /// [rad/s] outward roll rate of a highside's snap: a rear slide's outward roll counts as a highside
  /// only at this rate or faster (0: any rate, the monitor before "Monitor rules chosen on 55 runs")
  double highside_roll_rate = 0.0;
  /// [rad] capsize out of a steady turn: a growing lean, rolling without saturation, whose roll would
  /// stop only at or beyond the impact lean (stops_beyond_impact), is a fall once its roll imbalance
  /// reaches this and the condition has held fall_turn_latency (0: off, the monitor before "Monitor
  /// rules chosen on 85 runs")
  double fall_stop_imbalance = 0.0;
  /// FS of docs/danger.md, "Warnings" (a candidate, not adopted): the fall rule's divergence branch
  /// also asks stops_beyond_impact, a roll that, slowing as it does now, would not stop before the
  /// impact lean (a turn-in's or a lane change's roll is arrested before its lean; false: off, the
  /// shipped monitor)
  bool fall_needs_stops_beyond_impact = false;
  double horizon = 1.0;          ///< [s] warn when the roll at this rate reaches the impact lean within this time
  double impact_roll = 1.0471975511965976;  ///< [rad] lean of the impact (60 deg)
  /// [-] a loaded rear wheel with kappa <= -kappa_lock is locked (2: never, the monitor before the
  /// 35-run section), with kappa >= kappa_spin spinning (1e9: never); docs/danger.md, "Warnings"
  double kappa_lock = 2.0, kappa_spin = 1e9;
  double memory = 1.5;           ///< [s] a saturation is remembered this long (a slide's consequence follows within it)
  /// [s] a rear saturation shorter than this is no rear slide of its own: it does not block the front
  /// branches nor lead to a highside (0: every one is, the monitor before "Monitor rules chosen on 85 runs")
  double rear_slide_min = 0.0;
  /// [s] a front saturation counts in the rear-slide judgement (common_slide, and a rear onset within
  /// memory of a front saturation) only once one unbroken saturation of it has lasted this long (0:
  /// every one does, the monitor before "Monitor rules chosen on 128 runs")
  double front_slide_min = 0.0;
  /// [s] the long rear slide's inward divergence is a lowside only within this time of the rear's last
  /// saturated sample (0: within memory, the monitor before "Monitor rules chosen on 85 runs")
  double rear_slide_lowside_memory = 0.0;
  double rear_slide_lowside = 0.3;  ///< [s] a rear slide this long no longer recovers into a highside: its inward roll is a lowside
  double rear_lock_lowside = 0.25;  ///< [s] a rear wheel locked this long is not released into a highside: its inward roll is a lowside
  /// [s] with rear_lock_roll_rate > 0: a lock held this long is a held brake, a lowside at any inward
  /// roll rate (the bound on the class's delay; 0: no bound, the roll rate alone decides)
  double rear_lock_class_bound = 0.0;
  /// [rad] RL of docs/danger.md, "Warnings" (a candidate, not adopted): a lean on the lock's side at which a
  /// locked rear can no longer be released into a highside or a recovery (the regripped tyre cannot
  /// carry the lean back up). With it > 0 the rear-lock lowside is also decided once the lean reaches
  /// it, and a rear wheel's lock is judged by the lock's rules alone: while the rear is locked the
  /// long rear slide's lowside is not read, and its slide time counts from the lock's release (the
  /// released wheel's regrip is a new slide). 0: off, the shipped monitor
  double rear_lock_lean = 0.0;
  double common_slide = 0.1;     ///< [s] a front saturating this soon after a rear slide's onset makes both tyres slide: a lowside
  double latency = 0.02;         ///< [s] a saturation condition must hold this long before its warning is raised
  double fall_latency = 0.15;    ///< [s] a divergence without saturation must hold this long (counter-steer transients are shorter; the data file's value)
  /// [s] the capsize condition (fall_stop_imbalance) must hold this long; below fall_latency it holds fall_latency
  double fall_turn_latency = 0.0;
  /// [s] G of docs/danger_history.md, "Monitor rules chosen on 193 runs": a tyre saturation bars the fall
  /// rules ("no tyre saturated within memory") only once one unbroken saturation of it has lasted
  /// this long (0: every saturated sample does, the monitor before that section)
  double fall_saturation_min = 0.0;
  double release = 0.5;          ///< [s] a raised warning stays until its condition has been false this long
  /// [s] H of docs/danger.md, "Warnings" (a candidate, not adopted): one event, one class. For this
  /// long after the last sample a warning was up, only that warning's class may be raised again (the
  /// fall or slide of a thrown machine is its highside's consequence, not a new event; 0: off, the
  /// shipped monitor)
  double class_hold = 0.0;
  /// [rad] LO of docs/danger.md, "Warnings" (a candidate, not adopted): a rear lock whose first locked
  /// sample reads at least this lean, the machine rolling in to the lean's side, is a held lean's lock
  /// (a lock at a lean the regripped rear could not carry back up): its lowside waits neither
  /// rear_lock_lowside nor K's deferral (0: off, the shipped monitor)
  double rear_lock_onset_lean = 0.0;
  /// [rad] LS of docs/danger.md, "Warnings" (a candidate, not adopted; read only with rear_lock_onset_lean
  /// > 0): LO decides a lock at its onset only if that sample's roll imbalance (the lean beyond the
  /// steady-turn lean phi_ss on the lock's side, the machine rolling in) is at least this. A lean beyond
  /// the steady turn's is one the turn no longer carries (the machine falls in, a held lean's lock); a
  /// lean short of it is one the turn is still ahead of (a lane change's or slalom's swing, whose lock
  /// is released into a highside). At -90 deg or below: off, every LO onset decides (the candidate LO)
  double rear_lock_onset_imbalance = -90.0 * units::kDeg;

  /// [m/s] SC of docs/danger.md, "Warnings" (a candidate, not adopted): below this speed of the reading
  /// (DangerIndicators::slip_speed) the free machine is not self-stable (the weave is unstable below 7.97
  /// m/s, docs/modes.md "Results"), its steady-turn lean follows its lean and the roll imbalance closes: a
  /// growing lean, rolling, whose roll would stop only at or beyond the impact lean (stops_beyond_impact),
  /// with no tyre saturated within memory, is a fall at any roll imbalance once it has held
  /// slow_capsize_latency (0: off, the shipped monitor)
  double slow_capsize_speed = 0.0;
  /// [s] SC: the slow capsize's condition must hold this long (below fall_latency it holds fall_latency)
  double slow_capsize_latency = 0.0;

  /// [-] FL of docs/danger.md, "Warnings" (a candidate, not adopted): a fall's lean grows with its roll
  /// (w_x = phi_dot at small pitch, docs/danger.md "Indicators"). The fall condition (every branch) holds
  /// only while the lean's rate, low-passed over fall_latency, is in the roll's direction at least this
  /// fraction of the gyro's roll rate low-passed the same way: a lean that lags its own measured roll is
  /// an estimate correcting its lean, not a machine falling (0: off, the shipped monitor)
  double fall_lean_follow = 0.0;

  /// [s] CL of docs/danger.md, "Warnings" (a candidate, not adopted): a highside's throw is one event to
  /// the ground. For this long after the last sample a highside warning was up, with no warning up, no
  /// lowside or fall is raised: the thrown machine's slide, spin or fall to the ground (straight, or
  /// after the throw is caught near upright) is the highside's consequence (0: off, the shipped monitor)
  double highside_hold = 0.0;
};

}  // namespace moto::danger
