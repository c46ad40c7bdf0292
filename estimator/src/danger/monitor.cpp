// The danger monitor (monitor.hpp, docs/danger.md "Monitor").
#include "moto/estimator/danger/monitor.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "moto/estimator/danger/tyre_peak.hpp"
#include "moto/estimator/dynamics/algorithms.hpp"
#include "moto/estimator/tyre.hpp"
#include "moto/estimator/units.hpp"

namespace moto::danger {

namespace {

double sgn(double x) { return x > 0.0 ? 1.0 : (x < 0.0 ? -1.0 : 0.0); }

int samples_of(double seconds, double dt) { return std::max(1, static_cast<int>(std::lround(seconds / dt))); }

/// [samples] DangerData::since_warning stops counting here: far beyond any class_hold the reader allows
/// (10 s at 1 kHz), and no overflow on an endless stream.
constexpr int kSinceCap = 1 << 30;

/// Peak factors D_x, D_y [N] of the MF-MC law at load Fz [N] (tyre.hpp), times mu.
Eigen::Vector2d peaks(const MfmcCoeffs& c, double Fz, double mu) {
  const double dfz = (Fz - c.Fz0) / c.Fz0;
  return {mu * (c.pdx1 + c.pdx2 * dfz) * Fz, mu * c.pdy1 * Fz};
}

/// docs/danger.md, "Indicators": the steady-turn lean [rad] of a machine on round tyres rolling
/// about its crown line at the lateral acceleration a [m/s^2] (phi > 0 leans right) with the vertical
/// specific force g_v [m/s^2] (g in a level turn): the ground force through the contact line passes
/// through the CoM, g_v (h_m - r_c) sin(phi) = a (r_c + (h_m - r_c) cos(phi)), i.e.
/// phi_ss = atan(a / g_v) + asin(a r_c / ((h_m - r_c) sqrt(g_v^2 + a^2))); r_c = 0: tan(phi_ss) = a / g_v.
double steady_lean(const DangerModel& m, double a, double g_v) {
  return std::atan(a / g_v) + std::asin(std::clamp(a * m.crown_ss / ((m.h_m - m.crown_ss) * std::hypot(g_v, a)), -1.0, 1.0));
}

/// docs/danger_history.md, "Leads and false warnings on the 35 tuning runs": the lean [rad] the ground's
/// force carries. The specific force f_S is the ground's force on the machine per unit mass; rotated
/// by the lean phi [rad] into the horizontal (V axes) it is a = f_z sin(phi) - f_y cos(phi) across
/// and f_v = f_y sin(phi) + f_z cos(phi) up, and steady_lean at (a, f_v) is the lean at which that
/// force passes through the CoM. On thin discs phi minus it is atan(f_y / f_z): phi drops out. The
/// IMU's lever arm from the CoM is neglected.
double force_lean(const DangerModel& m, double phi, const ImuSample& imu) {
  const double s = std::sin(phi), c = std::cos(phi);
  const double g_v = std::max(imu.f_S.y() * s + imu.f_S.z() * c, 0.1 * m.g);  // [m/s^2] floor: airborne, no balance
  return steady_lean(m, imu.f_S.z() * s - imu.f_S.y() * c, g_v);
}

/// docs/danger.md, "Indicators", roll stability: the monitor's own lean from the IMU, the lean
/// used (the estimate's, or the IMU's when they disagree), steady-turn lean, imbalance, time to impact.
void roll_indicators(const DangerModel& m, DangerData& dd, const State& X, const ImuSample& imu) {
  DangerIndicators& in = dd.ind;
  const DangerThresholds& t = m.thr;
  // Yaw rate from the gyros: the vertical rate psi_dot seen in the rolled rear-body axes is
  // (0, psi_dot sin phi, psi_dot cos phi) at small pitch, so |psi_dot| = hypot(w_y, w_z), its sign
  // that of w_z (|phi| < 90 deg): no estimated state enters.
  const double psi_dot = std::copysign(std::hypot(imu.w_S.y(), imu.w_S.z()), imu.w_S.z());
  // docs/danger_history.md, "A rear-slide steady-turn reference": the sideslip rate dv_y/dt of the
  // estimate (v_y of point V in V axes, docs/model.md sec. 2), the sample difference low-passed with
  // the time constant sideslip_rate_tau (backward Euler: r += dt / (tau + dt) (dv_y / dt - r), the
  // gain set by reset); 0 at the first sample after a reset. docs/danger_history.md, "Monitor rules chosen
  // on 55 runs": the roll acceleration, the gyro's w_x differenced and low-passed the same way with
  // roll_accel_tau. Only finite samples come here (danger_step skips the others, "Monitor rules
  // chosen on 85 runs"), so the difference is to the last finite sample.
  const double dv_y = dd.have_prev ? X(ix::v_y) - dd.v_y_prev : 0.0;
  in.v_y_rate += (dv_y / m.dt - in.v_y_rate) * dd.gain_v_y_rate;
  const double dw_x = dd.have_prev ? imu.w_S.x() - dd.w_x_prev : 0.0;
  in.roll_accel += (dw_x / m.dt - in.roll_accel) * dd.gain_roll_accel;
  dd.v_y_prev = X(ix::v_y);
  dd.w_x_prev = imu.w_S.x();
  dd.have_prev = true;
  // docs/danger.md, "Indicators": the steady-turn lean of a machine on round tyres at the lateral
  // acceleration a (phi > 0 leans right), rolling about its crown line:
  // phi_ss = atan(a / g) + asin(a r_c / ((h_m - r_c) sqrt(g^2 + a^2))); r_c = 0: tan(phi_ss) = a / g.
  // a (docs/danger_history.md, "A rear-slide steady-turn reference"): yaw_rate -v_x psi_dot; course_rate
  // the path's centripetal acceleration -(v_x psi_dot + dv_y/dt) (the lateral acceleration of V in
  // V axes, v times the course rate psi_dot + d(beta)/dt); tyre_forces -(F_fy + F_ry) / m, the
  // lateral acceleration of the centre of mass by Newton's law (the ground's lateral forces are the
  // only lateral forces; the front force's steer angle at the ground, a few degrees, neglected).
  const double a_yaw = -X(ix::v_x) * psi_dot;
  if (t.turn_reference == TurnReference::specific_force) {
    in.phi_ss = force_lean(m, X(ix::phi), imu);
  } else {
    const double a = t.turn_reference == TurnReference::course_rate ? a_yaw - in.v_y_rate
                     : t.turn_reference == TurnReference::tyre_forces
                         ? -(X(ix::F_fy) + X(ix::F_ry)) / m.model.loads.m
                         : a_yaw;
    in.phi_ss = steady_lean(m, a, m.g);
  }
  // Complementary lean: the gyro's roll rate, pulled towards the steady-turn lean with the time
  // constant lean_filter_tau (explicit Euler at the sample period): phi_c' = w_x + (phi_ss - phi_c) / tau.
  dd.phi_c += m.dt * (imu.w_S.x() + (in.phi_ss - dd.phi_c) / t.lean_filter_tau);
  in.phi_imu = dd.phi_c;
  in.lean_from_imu = std::abs(X(ix::phi) - in.phi_imu) > t.lean_disagree;
  in.phi = in.lean_from_imu ? in.phi_imu : X(ix::phi);
  in.phi_dot = imu.w_S.x();  // rear-body x rate = phi_dot at small pitch, without the observer's lag
  const double dir = sgn(in.phi_dot);
  in.roll_imbalance = (in.phi - in.phi_ss) * dir;
  in.force_imbalance = in.phi - force_lean(m, in.phi, imu);
  const double rate = std::abs(in.phi_dot);
  in.time_to_impact = rate > 1e-9 ? std::max(0.0, t.impact_roll - in.phi * dir) / rate : 1e9;
  in.rolling = rate >= t.roll_rate && in.time_to_impact <= t.horizon;
  // Constant deceleration a = -roll_accel sgn(phi_dot) stops the roll after phi_dot^2 / (2 a) more
  // lean: at or beyond the impact lean when phi_dot^2 >= 2 a (impact_roll - phi sgn(phi_dot)); a roll
  // that does not slow (a <= 0) never stops (docs/danger_history.md, "Monitor rules chosen on 55 runs").
  const double decel = -in.roll_accel * dir;
  in.stops_beyond_impact = rate * rate >= 2.0 * std::max(decel, 0.0) * (t.impact_roll - in.phi * dir);
  in.diverging = in.rolling && in.roll_imbalance >= t.roll_imbalance;
}

/// docs/danger.md, "Indicators": the monitor's own reading of the tyres at an estimate — loads
/// from the IMU's vertical specific force and longitudinal load transfer, slips from the
/// estimator's contact kinematics (docs/model.md sec. 8). roll_indicators must have run (the lean).
TyreReading estimated_tyres(const DangerModel& m, DangerData& dd, const State& X, const ImuSample& imu) {
  TyreReading r;
  // Total load m f_v from the vertical specific force f_v = f_y sin(phi) + f_z cos(phi) (rear-body
  // axes rolled by phi, small pitch), shared as the eq. (10) loads, plus the longitudinal load
  // transfer m h a_x / L (a_x ~ f_x at small pitch).
  const double phi = dd.ind.phi;
  const double n = std::clamp((imu.f_S.y() * std::sin(phi) + imu.f_S.z() * std::cos(phi)) / m.g, 0.0, 3.0);
  const double dF = m.model.loads.m * m.model.loads.h_m * imu.f_S.x() / m.wheelbase;
  r.Fz = {std::max(0.0, n * m.model.loads.F_fz - dF), std::max(0.0, n * m.model.loads.F_rz + dF)};
  // The slips only (compute_contacts): the model's own forces at its static loads are not read.
  compute_kinematics<double>(m.model, dd.d, coordinates_of<double>(X, 0.0, 0.0), X.segment<7>(ix::v0));
  compute_contacts<double>(m.model, dd.d);
  for (int k = 0; k < 2; ++k) {
    const TyreState<double>& ts = dd.d.tyre[k];
    r.kappa[k] = ts.kappa;
    r.beta[k] = ts.beta;
    r.gamma[k] = ts.gamma;
  }
  return r;
}

/// docs/danger.md, "Indicators": utilisation, grip deficit, past the peak and saturation of each
/// tyre from its reading and X's relaxed forces.
void tyre_indicators(const DangerModel& m, DangerData& dd, const State& X, const TyreReading& r) {
  DangerIndicators& in = dd.ind;
  const DangerThresholds& t = m.thr;
  in.Fz = r.Fz;
  // docs/danger_history.md, "Monitor rules chosen on 128 runs" (S): the slip is (omega R - v) / max(|v_x|, v_min), v_min = 1 m/s, so a
  // wheel-speed error dv (0.042 m/s per sample) is a slip error dv / max(|v_x|, 1 m/s): three sigma stay below the 0.1 peak slip
  // only above 1.26 m/s (the data file's value); below slip_min_speed the slip-based tests are not read. 0: off.
  // That derivation is for |v_x|. The speed gated is the largest of v_x and the two wheels' rim speeds omega R
  // (R the upright radius: at lean it overstates the crowned tyre's rolling radius, by 7 / 10 % front / rear at
  // 45 deg): a heuristic added after the 128-run variants (docs/danger_history.md, "Monitor rules chosen on 128 runs", S'),
  // so that the gate means "the machine is at walking pace", all three speeds low, and a filter whose v_x
  // collapses while its wheel speeds hold (the EKF's slalom divergence) keeps the slips it read before the gate
  // existed; those slips are that diverged filter's, no measurement.
  in.slip_speed = std::max({std::abs(X(ix::v_x)), std::abs(X(ix::thf_dot)) * m.wheel[0].radius,
                            std::abs(X(ix::thr_dot)) * m.wheel[1].radius});
  const bool slips_read = t.slip_min_speed <= 0.0 || in.slip_speed >= t.slip_min_speed;
  for (int k = 0; k < 2; ++k) {
    const double Fz = std::max(in.Fz[k], 1.0);  // [N] floor: the ratios stay finite when a wheel lifts
    const Eigen::Vector2d D = peaks(m.wheel[k].mfmc, Fz, t.mu_nominal);
    const double Fx = X(ix::F_fx + k), Fy = X(ix::F_fy + k);
    in.utilisation[k] = std::hypot(Fx / D.x(), Fy / D.y());
    const TyreForce<double> law =
        steady_state_force<double>(m.wheel[k], TyreLaw::mfmc, true, Fz, r.kappa[k], r.beta[k], r.gamma[k]);
    const Eigen::Vector2d D1 = peaks(m.wheel[k].mfmc, Fz, 1.0);  // the law's own road
    in.grip_deficit[k] = std::hypot(law.Fx / D1.x(), law.Fy / D1.y()) - std::hypot(Fx / D1.x(), Fy / D1.y());
    // The deficit compares the steady-state law with the relaxed force: it means lost grip only
    // when the relaxation lag sigma_y / |v_x| is short against the motion (at walking pace a
    // fast-growing camber force lags its law by a large part of it: docs/danger.md, "Indicators").
    in.deficit_valid[k] = m.wheel[k].sigma_y <= t.deficit_max_lag * std::abs(X(ix::v_x));
    in.past_peak[k] = slips_read && past_peak(m.wheel[k], Fz, law, r.kappa[k], r.beta[k], r.gamma[k], t.peak_slip_step);
    // A wheel below lift_fraction of its static load is lifting (a stoppie, a wheelie), not sliding:
    // its force ratios divide by a vanishing load.
    const double F_static = k == 0 ? m.model.loads.F_fz : m.model.loads.F_rz;
    const bool loaded = in.Fz[k] >= t.lift_fraction * F_static;
    in.saturated[k] = loaded && (in.utilisation[k] >= t.utilisation_sat ||
                                 (in.deficit_valid[k] && in.grip_deficit[k] >= t.deficit_sat) || in.past_peak[k]);
    if (k == 1) {  // docs/danger.md, "Warnings": a rear wheel locked by its brake or spun by the drive
      in.kappa_r = r.kappa[1];
      in.rear_locked = loaded && slips_read && r.kappa[1] <= -t.kappa_lock;
      in.rear_spinning = loaded && slips_read && r.kappa[1] >= t.kappa_spin;
    }
  }
}

/// LO (docs/danger.md, "Warnings"; a candidate, off at rear_lock_onset_lean 0): a lock's first locked
/// sample at rear_lock_onset_lean or more of lean, the machine rolling in to that side. The regripped
/// rear carries at most about atan(mu) of steady lean (45 deg at mu 1), and a machine already at 40
/// deg rolling in passes it within the time a release takes to regrip: a lock that starts there is
/// a held lean's (docs/danger_history.md, "The locked rear's onset lean").
bool steep_lock_onset(const DangerThresholds& t, const DangerIndicators& in) {
  return t.rear_lock_onset_lean > 0.0 && std::abs(in.phi) >= t.rear_lock_onset_lean && in.phi_dot * sgn(in.phi) > 0.0;
}

/// LS (docs/danger.md, "Warnings"; a candidate, off at rear_lock_onset_imbalance -90 deg or below): LO's
/// steep onset is a held lean's only if the lean is beyond the steady turn's by rear_lock_onset_imbalance
/// (roll_imbalance: (phi - phi_ss) sgn(phi_dot), the lock's side while rolling in). Beyond it gravity's
/// roll moment exceeds the turn's and the machine falls in; short of it the turn is ahead of the lean,
/// a swing's roll-in, whose lock may be released into a highside (docs/danger_history.md, "Steep rear
/// locks against the steady turn").
bool steep_lock_beyond_turn(const DangerThresholds& t, const DangerIndicators& in) {
  return t.rear_lock_onset_imbalance <= -90.0 * units::kDeg || in.roll_imbalance >= t.rear_lock_onset_imbalance;
}

/// SC (docs/danger.md, "Warnings"; a candidate, off at slow_capsize_speed 0): below slow_capsize_speed
/// the free machine is not self-stable and its steady-turn lean follows its lean, so no roll imbalance
/// is asked: a growing lean, rolling, that would stop only at or beyond the impact lean, with no tyre
/// saturated within memory (base: leaning, growing and unsaturated), held slow_capsize_latency, is a
/// fall. Counts its condition's samples in a row; true once they raise the fall condition.
bool slow_capsize(const DangerModel& m, DangerData& dd, bool base) {
  const DangerIndicators& in = dd.ind;
  if (m.thr.slow_capsize_speed <= 0.0) return false;
  const bool cond = base && in.slip_speed < m.thr.slow_capsize_speed && in.rolling && in.stops_beyond_impact;
  dd.slow_capsize_samples = cond ? dd.slow_capsize_samples + 1 : 0;
  return dd.slow_capsize_samples >= dd.slow_capsize_needed;
}

/// FL (docs/danger.md, "Warnings"; a candidate, off at fall_lean_follow 0): a falling machine's lean grows
/// by its roll (w_x = phi_dot at small pitch); an estimate whose lean, over the fall's latency, grows by
/// less than fall_lean_follow of the roll its gyro measures is correcting its lean against its other
/// measurements. Both rates are low-passed on every sample, whatever the rule's state.
bool fall_lean_follows(const DangerModel& m, DangerData& dd) {
  const DangerIndicators& in = dd.ind;
  if (m.thr.fall_lean_follow <= 0.0) return true;
  if (dd.follow_have_prev) {
    dd.follow_lean_rate += dd.gain_follow * ((in.phi - dd.follow_phi_prev) / m.dt - dd.follow_lean_rate);
    dd.follow_roll_rate += dd.gain_follow * (in.phi_dot - dd.follow_roll_rate);
  }
  dd.follow_phi_prev = in.phi;
  dd.follow_have_prev = true;
  const double s = sgn(in.phi_dot);
  return dd.follow_lean_rate * s >= m.thr.fall_lean_follow * dd.follow_roll_rate * s;
}

/// CL (docs/danger.md, "Warnings"; a candidate, off at highside_hold 0): within highside_hold of the last
/// sample a highside warning was up (last_class, since_warning: counted on every step), with none up
/// (`any` false), the thrown machine's way to the ground is that highside's: only the highside may be
/// raised (docs/danger_history.md, "Class errors on the seen runs and a highside's second stage").
bool highside_thrown(const DangerModel& m, const DangerData& dd, bool any) {
  return m.thr.highside_hold > 0.0 && !any && dd.last_class == kHighside && dd.since_warning <= dd.highside_hold_needed;
}

/// docs/danger.md, "Warnings": saturation memory, the three conditions and their latches.
void warnings(const DangerModel& m, DangerData& dd) {
  const DangerIndicators& in = dd.ind;
  const DangerThresholds& t = m.thr;
  // docs/danger_history.md, "Monitor rules chosen on 128 runs" (F): with front_slide_min > 0 a front
  // saturation enters the rear-slide judgement only once one unbroken saturation of it has lasted
  // front_slide_min (since_front_slide); a shorter flag neither cancels a rear slide (common_slide)
  // nor makes a rear onset within memory of it "not alone". 0: every front saturation does, as before.
  const bool front_min_on = t.front_slide_min > 0.0;
  for (int k = 0; k < 2; ++k) {
    const bool onset = in.saturated[k] && dd.since_saturation[k] > 0.0;
    if (onset) {
      dd.saturation_side = static_cast<int>(sgn(in.phi));
      dd.slide_time[k] = 0.0;
      // A rear slide of its own: the front neither saturated now nor within the memory.
      if (k == 1)
        dd.rear_alone = front_min_on ? dd.since_front_slide > t.memory
                                     : !in.saturated[0] && dd.since_saturation[0] > t.memory;
      // A rear re-saturation within memory of its last saturated sample continues that slide: the
      // slide stays "recent" (recent_r) over a gap of up to memory, so its rear_slide_min, once
      // reached, holds over the re-saturation too (docs/danger_history.md, "Monitor rules chosen on 85 runs").
      if (k == 1 && dd.since_saturation[1] > t.memory) dd.rear_slide_held = false;
    }
    // The front saturating within common_slide of a rear slide's onset: both tyres lost their grip
    // together (the road did), the machine slides out (a lowside), not a rear slide that may regain
    // grip; a front saturating later is the slide's consequence (docs/danger.md, "Warnings").
    if (k == 0 && !front_min_on && in.saturated[0] && in.saturated[1] && dd.slide_time[1] <= t.common_slide)
      dd.rear_alone = false;
    if (in.saturated[k]) dd.slide_time[k] += m.dt;
    if (k == 0 && front_min_on) {
      // The front's unbroken saturation, this sample included, has lasted front_slide_min (half a
      // sample of slack: slide_time sums dt, so n samples compare as n whatever the rounding). Its
      // onset lies slide_time[0] - dt after the rear's onset minus the rear's duration before this
      // sample (slide_time[1], the rear not yet updated): both within common_slide is a common slide.
      const bool front_slide = in.saturated[0] && dd.slide_time[0] >= t.front_slide_min - 0.5 * m.dt;
      if (front_slide && in.saturated[1] && dd.slide_time[1] - dd.slide_time[0] + m.dt <= t.common_slide)
        dd.rear_alone = false;
      dd.since_front_slide = front_slide ? 0.0 : dd.since_front_slide + m.dt;
    }
    if (k == 1 && in.saturated[1] && dd.slide_time[1] >= t.rear_slide_min) dd.rear_slide_held = true;
    // RL (docs/danger.md, "Warnings"; a candidate, off at rear_lock_lean 0): the rear's slide time
    // since its lock's release, restarted at every rear onset as slide_time.
    if (k == 1)
      dd.unlocked_slide_time = in.rear_locked ? 0.0
                                              : (onset ? 0.0 : dd.unlocked_slide_time) + (in.saturated[1] ? m.dt : 0.0);
    dd.since_saturation[k] = in.saturated[k] ? 0.0 : dd.since_saturation[k] + m.dt;
    // docs/danger_history.md, "Monitor rules chosen on 193 runs" (G): the tyre's unbroken saturation, this
    // sample included, has lasted fall_saturation_min (half a sample of slack, as front_slide_min's).
    const bool fall_bar = in.saturated[k] && dd.slide_time[k] >= t.fall_saturation_min - 0.5 * m.dt;
    dd.since_fall_bar[k] = fall_bar ? 0.0 : dd.since_fall_bar[k] + m.dt;
  }
  dd.lock_samples = in.rear_locked ? dd.lock_samples + 1 : 0;
  dd.spin_samples = in.rear_spinning ? dd.spin_samples + 1 : 0;
  // The side the machine leaned when the rear let go (its lock's or spin's onset): the side it rolls
  // in to, whatever tyre saturated last and when (docs/danger.md, "Warnings").
  if (dd.lock_samples == 1 || dd.spin_samples == 1) dd.rear_side = static_cast<int>(sgn(in.phi));
  // LO: judged once, at the lock's first locked sample; it lasts while the lock does.
  if (dd.lock_samples <= 1)
    dd.lock_onset_steep = dd.lock_samples == 1 && steep_lock_onset(t, in) && steep_lock_beyond_turn(t, in);  // LO, LS
  const bool leaning = std::abs(in.phi) >= t.lean_min;
  const bool recent_f = dd.since_saturation[0] <= t.memory, recent_r = dd.since_saturation[1] <= t.memory;
  const int dir = static_cast<int>(sgn(in.phi_dot));
  const bool inward = dir != 0 && dir == dd.saturation_side, outward = dir != 0 && dir == -dd.saturation_side;
  // docs/danger.md, "Warnings". A rear slide of its own (within the memory) ends in one of two
  // ways: the rear regains grip while the machine rolls to the other side (a highside), or the
  // machine, sliding for rear_slide_lowside or longer, diverges to the side it leaned (a lowside).
  // Outside a rear slide a front tyre saturated in a lean, or a divergence to the side the machine
  // leaned when the front saturated, is a lowside; a divergence without saturation is a fall.
  // A rear saturation shorter than rear_slide_min is no slide of its own (docs/danger_history.md, "Monitor
  // rules chosen on 85 runs": the rear unloading under a hard front brake crosses the filters'
  // saturation for a sample or two; 0: every one is). One unbroken saturation of the slide, its
  // re-saturations within memory included, must have lasted it (rear_slide_held). The long slide's
  // inward divergence follows the slide within rear_slide_lowside_memory (0: within memory).
  const bool rear_slide = recent_r && dd.rear_alone && dd.rear_slide_held;
  // RL (docs/danger.md, "Warnings"; off at rear_lock_lean 0): a locked rear is judged by the lock's
  // rules alone, and a released lock's slide is timed from the release (unlocked_slide_time is 0 while locked).
  const bool lock_lean_on = t.rear_lock_lean > 0.0;
  const double rear_slide_time = lock_lean_on ? dd.unlocked_slide_time : dd.slide_time[1];
  const bool long_rear_slide = recent_r && rear_slide_time >= t.rear_slide_lowside &&
                               (t.rear_slide_lowside_memory <= 0.0 || dd.since_saturation[1] <= t.rear_slide_lowside_memory);
  // A front saturation is a lowside only while the ground's force leaves the lean uncarried by
  // front_force_imbalance to the side leaned at the onset (docs/danger_history.md, "Leads and false warnings
  // on the 35 tuning runs": a short patch saturates the front and the machine recovers).
  // At -90 deg (or below) the gate is off: every saturation counts, as before the gate.
  const bool uncarried = t.front_force_imbalance <= -90.0 * units::kDeg ||
                         in.force_imbalance * dd.saturation_side >= t.front_force_imbalance;
  // A rear wheel spinning under the drive, or locked longer than rear_lock_lowside, cannot regain
  // its lateral grip while the drive or the brake acts (the highside's snap needs that grip): the
  // machine rolling in towards the impact lean, to the side it leaned when the rear let go, is a
  // lowside (docs/danger.md, "Warnings").
  // docs/danger_history.md, "Monitor rules chosen on 193 runs" (K): a lock of rear_lock_lowside reads the
  // same whether the brake will be held (a lowside) or released while the rear slides (a highside);
  // with rear_lock_roll_rate > 0 the lock branch is deferred to rear_lock_class_bound unless the
  // machine rolls in that fast: decided while the rate holds (read on every sample, not latched) or
  // once the lock has lasted the bound.
  const bool lock_class_on = t.rear_lock_roll_rate > 0.0;
  const bool lock_decided = !lock_class_on || std::abs(in.phi_dot) >= t.rear_lock_roll_rate ||
                            (t.rear_lock_class_bound > 0.0 && dd.lock_samples >= dd.lock_bound_needed) ||
                            (lock_lean_on && in.phi * dd.rear_side >= t.rear_lock_lean);
  // LO (off at rear_lock_onset_lean 0): a lock begun at a steep lean, rolling in, is decided from its onset.
  const bool rear_held = in.rear_spinning || (dd.lock_samples >= dd.lock_needed && lock_decided) || dd.lock_onset_steep;
  const bool rear_inward = dir != 0 && dir == dd.rear_side;
  // A front slide below the gate's lean (docs/danger_history.md, "Monitor rules chosen on 55 runs"): the
  // saturated front has no lateral force left to arrest a fast inward roll, and the roll, slowing
  // as it does now, would not stop before the impact lean. Off at front_slide_roll_rate 0.
  const bool front_slide = t.front_slide_roll_rate > 0.0 && in.saturated[0] && inward && in.rolling &&
                           std::abs(in.phi_dot) >= t.front_slide_roll_rate && in.stops_beyond_impact;
  const bool lowside = leaning && ((!rear_slide && ((uncarried && (in.saturated[0] || (in.diverging && inward && recent_f))) || front_slide)) ||
                                   (in.diverging && inward && long_rear_slide) || (in.rolling && rear_inward && rear_held));
  // The snap of a highside: after the rear slide the roll reverses to the outside; the rear is
  // then at its lateral peak throwing the machine over, so its saturation is not asked. The throw
  // rolls the machine out at highside_roll_rate or faster; a regrip the rider survives stands the
  // machine up more slowly (docs/danger_history.md, "Monitor rules chosen on 55 runs").
  const bool highside = rear_slide && in.rolling && outward && std::abs(in.phi_dot) >= t.highside_roll_rate;
  // A fall is a growing lean: the roll away from upright (a lane change's counter-roll diverges from
  // the steady-turn lean while rolling towards upright and through it).
  const bool growing = in.phi * in.phi_dot > 0.0;
  // "No tyre saturated within memory" of the fall rules; with fall_saturation_min > 0 only
  // saturations that lasted it count (docs/danger_history.md, "Monitor rules chosen on 193 runs", G).
  const bool fall_min_on = t.fall_saturation_min > 0.0;
  const bool unsaturated = fall_min_on ? dd.since_fall_bar[0] > t.memory && dd.since_fall_bar[1] > t.memory
                                       : !recent_f && !recent_r;
  // A capsize out of a steady turn (docs/danger_history.md, "Monitor rules chosen on 85 runs"): the turn's
  // steady lean follows the lean a few degrees behind, so the roll imbalance stays below its
  // threshold; the roll growing, away from upright, that would not stop before the impact lean
  // (stops_beyond_impact), beyond fall_stop_imbalance for fall_turn_latency, is a fall. Off at 0.
  const bool capsize = t.fall_stop_imbalance > 0.0 && leaning && growing && in.rolling && in.stops_beyond_impact &&
                       in.roll_imbalance >= t.fall_stop_imbalance && unsaturated;
  dd.capsize_samples = capsize ? dd.capsize_samples + 1 : 0;
  // FS (docs/danger.md, "Warnings"; a candidate, off by default): the divergence branch also asks
  // that the roll, slowing as it does now, would not stop before the impact lean.
  const bool fall_diverging = in.diverging && (!t.fall_needs_stops_beyond_impact || in.stops_beyond_impact);
  const bool slow_capsized = slow_capsize(m, dd, leaning && growing && unsaturated);  // counted on every sample
  const bool lean_follows = fall_lean_follows(m, dd);  // FL: low-passed on every sample
  const bool fall = leaning && growing && unsaturated && lean_follows &&
                    (fall_diverging || dd.capsize_samples >= dd.capsize_needed || slow_capsized);
  // The first class raised holds: while one warning is up, the others are not raised (one event).
  // H (docs/danger.md, "Warnings"; a candidate, off at class_hold 0): and, with none up, within
  // class_hold of the last sample one was up, only that one's class may be raised.
  const bool cond[kNumWarnings] = {lowside && !highside, highside, fall};
  const bool any = dd.warning[kLowside] || dd.warning[kHighside] || dd.warning[kFall];
  if (dd.since_warning < kSinceCap) ++dd.since_warning;
  const int held = t.class_hold > 0.0 && !any && dd.last_class >= 0 && dd.since_warning <= dd.hold_needed
                       ? dd.last_class
                       : -1;
  const bool thrown = highside_thrown(m, dd, any);  // CL
  for (int w = 0; w < kNumWarnings; ++w)
    dd.warning[w] =
        dd.latch[w].update(cond[w] && (!any || dd.warning[w]) && (held < 0 || w == held) && (!thrown || w == kHighside));
  for (int w = 0; w < kNumWarnings; ++w)
    if (dd.warning[w]) {
      dd.last_class = w;
      dd.since_warning = 0;
    }
}

}  // namespace

DangerModel::DangerModel(const VehicleParams& p, const DangerThresholds& thr_, double sample_rate_hz)
    : model(p, ModelConfig{}), wheel{{p.front_wheel, p.rear_wheel}}, thr(thr_), dt(1.0 / sample_rate_hz),
      wheelbase(p.l_f + p.l_r), g(p.g),
      // The contact line's lateral offset at the CoM's station: the crowns interpolated by the CoM's
      // position between the wheels, i.e. weighted by the static loads (docs/danger.md, "Indicators").
      crown_ss((model.loads.F_fz * p.front_wheel.crown_radius + model.loads.F_rz * p.rear_wheel.crown_radius) /
               (model.loads.F_fz + model.loads.F_rz)),
      h_m(model.loads.h_m) {
  // phi_ss's asin argument is below r_c / (h_m - r_c) in magnitude for every a, so below 1 for
  // every lateral acceleration if and only if r_c < h_m / 2 (docs/danger.md, "Indicators").
  if (!(crown_ss >= 0.0 && crown_ss < 0.5 * h_m))
    throw std::invalid_argument("DangerModel: the load-weighted crown radius " + std::to_string(crown_ss) +
                                " m of the steady-turn lean must be in [0, h_m / 2) = [0, " +
                                std::to_string(0.5 * h_m) + ") m (docs/danger.md, \"Indicators\")");
}

DangerData::DangerData(const DangerModel& m) { reset(m); }

void DangerData::reset(const DangerModel& m) {
  d.want_force_directions = false;  // the monitor reads slips and forces only
  for (WarningLatch& l : latch) {
    l.on_samples = samples_of(&l == &latch[kFall] ? m.thr.fall_latency : m.thr.latency, m.dt);
    l.off_samples = samples_of(m.thr.release, m.dt);
    l.reset();
  }
  since_saturation = {1e9, 1e9};
  since_front_slide = 1e9;
  slide_time = {0.0, 0.0};
  lock_samples = 0;
  unlocked_slide_time = 0.0;
  lock_needed = samples_of(m.thr.rear_lock_lowside, m.dt);
  lock_bound_needed = samples_of(m.thr.rear_lock_class_bound, m.dt);
  since_fall_bar = {1e9, 1e9};
  // The capsize condition raises the fall condition after capsize_needed samples, and the fall latch
  // after its own on_samples more, counted from the same first sample: fall_turn_latency in all.
  capsize_samples = 0;
  capsize_needed = std::max(1, samples_of(m.thr.fall_turn_latency, m.dt) - latch[kFall].on_samples + 1);
  // SC (docs/danger.md, "Warnings"): counted from the same first sample as the fall latch, as the capsize's.
  slow_capsize_samples = 0;
  slow_capsize_needed = std::max(1, samples_of(m.thr.slow_capsize_latency, m.dt) - latch[kFall].on_samples + 1);
  gain_v_y_rate = m.dt / (m.thr.sideslip_rate_tau + m.dt);
  gain_roll_accel = m.dt / (m.thr.roll_accel_tau + m.dt);
  spin_samples = 0;
  rear_side = 0;
  rear_alone = false;
  rear_slide_held = false;
  saturation_side = 0;
  phi_c = 0.0;
  v_y_prev = 0.0;
  w_x_prev = 0.0;
  have_prev = false;
  last_class = -1;
  since_warning = kSinceCap;
  hold_needed = samples_of(m.thr.class_hold, m.dt);
  highside_hold_needed = samples_of(m.thr.highside_hold, m.dt);  // CL
  lock_onset_steep = false;
  // FL: the rates' low-pass over the fall's latency, as the roll acceleration's gain.
  gain_follow = m.dt / (m.thr.fall_latency + m.dt);
  follow_lean_rate = 0.0;
  follow_roll_rate = 0.0;
  follow_phi_prev = 0.0;
  follow_have_prev = false;
  warning = {};
  ind = DangerIndicators{};
}

namespace {
/// docs/danger_history.md, "Monitor rules chosen on 85 runs": a sample with a non-finite estimate or IMU
/// reading carries no evidence for the monitor; it updates nothing (filters, indicators, counters,
/// saturation times and latches hold, as if it had not come).
bool finite_sample(const State& X, const ImuSample& imu) {
  return X.allFinite() && imu.w_S.allFinite() && imu.f_S.allFinite();
}
}  // namespace

void danger_step(const DangerModel& m, DangerData& dd, const State& X_hat, const ImuSample& imu) {
  if (!finite_sample(X_hat, imu)) return;
  roll_indicators(m, dd, X_hat, imu);  // the lean first: the load factor needs it
  tyre_indicators(m, dd, X_hat, estimated_tyres(m, dd, X_hat, imu));
  warnings(m, dd);
}

void danger_step(const DangerModel& m, DangerData& dd, const State& X_hat, const ImuSample& imu,
                 const TyreReading& tyres) {
  if (!finite_sample(X_hat, imu)) return;
  roll_indicators(m, dd, X_hat, imu);
  tyre_indicators(m, dd, X_hat, tyres);
  warnings(m, dd);
}

}  // namespace moto::danger
