// Cost of the danger monitor (docs/danger.md "Monitor"): one danger_step (indicators, conditions,
// latches) at a leaning state with IMU sample; requirement <= 2 us per sample, no allocation. Two
// vehicles: the nominal one (thin-disc tyres, crown_ss = 0: the steady-turn lean's asin term is
// asin(0)) and the Kalman filters' (data/danger/kalman.toml: crowns 0.06 / 0.09 m, the round-tyre
// steady-turn lean the benchmark's Kalman columns run, docs/danger.md "Indicators"). Built with the
// realistic plant (MOTO_BENCH_DANGER_FILE), three more run the shipped data/danger/thresholds.toml
// (every rule on): the leaning state above, a saturated front rolling in at 2.3 rad/s (the
// front-slide rule's branch and its stopping-lean test decide the lowside) and a rear sliding alone
// while the machine rolls out at 4 rad/s (the highside's snap-rate branch decides); and a capsize out
// of a steady turn (no tyre saturated, the roll imbalance 7 deg: the capsize branch of "Monitor rules
// chosen on 85 runs" decides the fall). The last four again with the candidate keys FS, H and C100
// (docs/danger.md, "Warnings"), paired with them in one run; and the leaning state and a held rear lock
// on the shipped file with and without the candidate key RL (rear_lock_lean_deg 52), paired; and the
// same two with the candidate key LO (rear_lock_onset_lean_deg), paired; and the leaning state, the
// capsize and a slow fall (5 m/s) with the candidate keys SC, paired with the shipped file; and LO's two
// with the candidate key LS (rear_lock_onset_imbalance_deg) on LO, paired with LO's; the leaning state and
// the capsize on the candidate file FW2 (the shipped file with FS), paired with the shipped file's; and the
// leaning state and the snap with the candidate key CL (highside_hold), paired with the shipped file's.
#include <benchmark/benchmark.h>

#include <string>

#include "moto/estimator/danger/monitor.hpp"
#include "moto/estimator/equilibrium.hpp"
#include "moto/estimator/observer/weights.hpp"
#include "moto/estimator/units.hpp"
#include "moto/io/vehicle_loader.hpp"
#include "moto/io/weights_loader.hpp"
#ifdef MOTO_BENCH_DANGER_FILE
#include "moto/danger/thresholds_loader.hpp"
#endif

namespace {

moto::VehicleParams nominal() {
  return moto::io::load_vehicle(std::string(MOTO_SOURCE_DIR) + "/data/vehicles/gsxr1000.toml");
}

/// The benchmark's leaning state: 25 m/s, phi = -0.4 rad (leaning left) with side slip and tyre forces.
moto::State leaning_state(const moto::VehicleParams& p) {
  moto::State X = moto::straight_running_equilibrium(p, moto::ModelConfig{}, 25.0).X;
  X(moto::ix::phi) = -0.4;
  X(moto::ix::v_y) = -0.2;
  X(moto::ix::psi_dot) = 0.2;
  X(moto::ix::F_fy) = -900.0;
  X(moto::ix::F_ry) = -1100.0;
  return X;
}

/// One danger_step per iteration at state X [docs/model.md state] and roll rate w_x [rad/s] on the
/// monitor of vehicle p with thresholds thr; expect >= 0: the warning (kLowside, kHighside, kFall) that must
/// be up after the loop, else the benchmark reports an error (its state did not drive that branch).
void danger_monitor_on(benchmark::State& st, const moto::VehicleParams& p, const moto::danger::DangerThresholds& thr,
                       const moto::State& X, double w_x, int expect) {
  const bool pin_lean = expect >= 0;
  const moto::danger::DangerModel m(p, thr, 200.0);
  moto::danger::DangerData dd(m);
  moto::danger::ImuSample imu;
  imu.f_S << -1.0, 0.3, 9.5;
  imu.w_S << w_x, 0.05, 0.2;
  // Past the latency before the timed loop (the library's first call may run one iteration only).
  for (int k = 0; k < (pin_lean ? 60 : 0); ++k) {  // 60 samples: past the capsize's 0.2 s too
    dd.phi_c = X(moto::ix::phi);
    moto::danger::danger_step(m, dd, X, imu);
  }
  for (auto _ : st) {
    imu.w_S.x() += 1e-12;  // a changing sample
    if (pin_lean) dd.phi_c = X(moto::ix::phi);  // the IMU lean held at the estimate's (a steady w_x winds it up)
    moto::danger::danger_step(m, dd, X, imu);
    benchmark::DoNotOptimize(dd.warning.data());
    benchmark::DoNotOptimize(dd.ind.utilisation.data());
  }
  if (expect >= 0 && !dd.warning[expect]) st.SkipWithError("the state did not raise the expected warning");
}

void danger_monitor_on(benchmark::State& st, const moto::VehicleParams& p) {
  danger_monitor_on(st, p, moto::danger::DangerThresholds{}, leaning_state(p), -0.1, -1);
}

/// BM_DangerMonitor: the nominal vehicle (thin discs).
void BM_DangerMonitor(benchmark::State& st) { danger_monitor_on(st, nominal()); }
BENCHMARK(BM_DangerMonitor);

/// BM_DangerMonitorKalman: the Kalman filters' vehicle (round tyres, crown_ss = 0.075 m).
void BM_DangerMonitorKalman(benchmark::State& st) {
  danger_monitor_on(st, moto::obs::kalman_vehicle(nominal(), moto::io::load_weights(std::string(MOTO_SOURCE_DIR) +
                                                                                      "/data/danger/kalman.toml")));
}
BENCHMARK(BM_DangerMonitorKalman);

#ifdef MOTO_BENCH_DANGER_FILE
moto::danger::DangerThresholds shipped() {
  return moto::danger::load_thresholds(std::string(MOTO_SOURCE_DIR) + "/data/danger/thresholds.toml");
}

/// BM_DangerMonitorShipped: the leaning state on the shipped thresholds (no warning raised).
void BM_DangerMonitorShipped(benchmark::State& st) {
  const moto::VehicleParams p = nominal();
  danger_monitor_on(st, p, shipped(), leaning_state(p), -0.1, -1);
}
BENCHMARK(BM_DangerMonitorShipped);

/// BM_DangerMonitorFrontSlide: the front saturated (F_fx = -2 F_fz, utilisation 2) while the machine
/// rolls in to the left at 2.3 rad/s, above front_slide_roll_rate (1.92 rad/s), the roll not slowing:
/// the front-slide rule latches the lowside (docs/danger_history.md, "Monitor rules chosen on 55 runs").
void BM_DangerMonitorFrontSlide(benchmark::State& st) {
  const moto::VehicleParams p = nominal();
  const moto::danger::DangerThresholds thr = shipped();
  moto::State X = leaning_state(p);
  X(moto::ix::F_fx) = -2.0 * moto::danger::DangerModel(p, thr, 200.0).model.loads.F_fz;
  danger_monitor_on(st, p, thr, X, -2.3, moto::danger::kLowside);
}
BENCHMARK(BM_DangerMonitorFrontSlide);

/// BM_DangerMonitorSnap: the rear saturated alone (F_rx = -2 F_rz) while the machine, leaning left,
/// rolls out at 4 rad/s, above highside_roll_rate (3.75 rad/s): the snap-rate branch latches the highside.
void BM_DangerMonitorSnap(benchmark::State& st) {
  const moto::VehicleParams p = nominal();
  const moto::danger::DangerThresholds thr = shipped();
  moto::State X = leaning_state(p);
  X(moto::ix::F_rx) = -2.0 * moto::danger::DangerModel(p, thr, 200.0).model.loads.F_rz;
  danger_monitor_on(st, p, thr, X, 4.0, moto::danger::kHighside);
}
BENCHMARK(BM_DangerMonitorSnap);

/// BM_DangerMonitorCapsize: the leaning state at 34 deg (phi = -0.6 rad; the gyros' yaw rate reads a
/// steady lean of about 27 deg) rolling on into the turn at 1 rad/s, no tyre saturated: the capsize
/// branch (fall_stop_imbalance, fall_turn_latency) latches the fall. FL off (fall_lean_follow 0): the
/// timed state holds its lean while the gyro rolls, which the shipped FL reads as no fall (that case is
/// BM_DangerMonitorCapsizeFL), so with FL on the branch would never latch here.
void BM_DangerMonitorCapsize(benchmark::State& st) {
  const moto::VehicleParams p = nominal();
  moto::State X = leaning_state(p);
  X(moto::ix::phi) = -0.6;
  moto::danger::DangerThresholds t = shipped();
  t.fall_lean_follow = 0.0;  // [-] FL off
  danger_monitor_on(st, p, t, X, -1.0, moto::danger::kFall);
}
BENCHMARK(BM_DangerMonitorCapsize);

/// The candidate keys of docs/danger.md, "Warnings" (FS, H and C100, not adopted) on the shipped file:
/// the four benchmarks above again with fall_needs_stops_beyond_impact, class_hold 1.5 s and
/// front_slide_roll_rate_deg_s 100, paired with them in one run (the cost of the keys as a ratio).
moto::danger::DangerThresholds with_keys() {
  moto::danger::DangerThresholds t = shipped();
  t.fall_needs_stops_beyond_impact = true;
  t.class_hold = 1.5;                                 // s
  t.front_slide_roll_rate = 100.0 * moto::units::kDeg;  // rad/s
  return t;
}

void BM_DangerMonitorShippedKeys(benchmark::State& st) {
  const moto::VehicleParams p = nominal();
  danger_monitor_on(st, p, with_keys(), leaning_state(p), -0.1, -1);
}
BENCHMARK(BM_DangerMonitorShippedKeys);

void BM_DangerMonitorFrontSlideKeys(benchmark::State& st) {
  const moto::VehicleParams p = nominal();
  const moto::danger::DangerThresholds thr = with_keys();
  moto::State X = leaning_state(p);
  X(moto::ix::F_fx) = -2.0 * moto::danger::DangerModel(p, thr, 200.0).model.loads.F_fz;
  danger_monitor_on(st, p, thr, X, -2.3, moto::danger::kLowside);
}
BENCHMARK(BM_DangerMonitorFrontSlideKeys);

void BM_DangerMonitorSnapKeys(benchmark::State& st) {
  const moto::VehicleParams p = nominal();
  const moto::danger::DangerThresholds thr = with_keys();
  moto::State X = leaning_state(p);
  X(moto::ix::F_rx) = -2.0 * moto::danger::DangerModel(p, thr, 200.0).model.loads.F_rz;
  danger_monitor_on(st, p, thr, X, 4.0, moto::danger::kHighside);
}
BENCHMARK(BM_DangerMonitorSnapKeys);

void BM_DangerMonitorCapsizeKeys(benchmark::State& st) {
  const moto::VehicleParams p = nominal();
  moto::State X = leaning_state(p);
  X(moto::ix::phi) = -0.6;
  danger_monitor_on(st, p, with_keys(), X, -1.0, moto::danger::kFall);
}
BENCHMARK(BM_DangerMonitorCapsizeKeys);

/// RL of docs/danger.md, "Warnings" (rear_lock_lean_deg 52, not adopted) on the shipped file.
moto::danger::DangerThresholds with_rl() {
  moto::danger::DangerThresholds t = shipped();
  t.rear_lock_lean = 52.0 * moto::units::kDeg;  // rad
  return t;
}

void BM_DangerMonitorShippedRL(benchmark::State& st) {
  const moto::VehicleParams p = nominal();
  danger_monitor_on(st, p, with_rl(), leaning_state(p), -0.1, -1);
}
BENCHMARK(BM_DangerMonitorShippedRL);

/// BM_DangerMonitorRearLock: the rear wheel stopped (locked, kappa_r = -1) at 34 deg (phi = -0.6 rad)
/// while the machine rolls in at 1 rad/s (57 deg/s, below K's rate): the lock's branch latches the lowside
/// at K's bound (100 samples) in the timed loop, with RL too (34 deg is below its 52 deg). No expected
/// warning is checked: the library's first call may run a single iteration, short of the bound.
void rear_lock_on(benchmark::State& st, const moto::danger::DangerThresholds& thr) {
  const moto::VehicleParams p = nominal();
  moto::State X = leaning_state(p);
  X(moto::ix::phi) = -0.6;
  X(moto::ix::thr_dot) = 0.0;
  danger_monitor_on(st, p, thr, X, -1.0, -1);
}
void BM_DangerMonitorRearLock(benchmark::State& st) { rear_lock_on(st, shipped()); }
BENCHMARK(BM_DangerMonitorRearLock);
void BM_DangerMonitorRearLockRL(benchmark::State& st) { rear_lock_on(st, with_rl()); }
BENCHMARK(BM_DangerMonitorRearLockRL);

/// LO of docs/danger.md, "Warnings" (rear_lock_onset_lean_deg 36, not adopted) on the shipped file: the
/// leaning state, and the held lock above at 34 deg with the key at 30 deg (the lock begun rolling in
/// at a lean above it: decided at its onset, the lowside latched after the latency).
moto::danger::DangerThresholds with_lo(double deg) {
  moto::danger::DangerThresholds t = shipped();
  t.rear_lock_onset_lean = deg * moto::units::kDeg;  // rad
  return t;
}
void BM_DangerMonitorShippedLO(benchmark::State& st) {
  const moto::VehicleParams p = nominal();
  danger_monitor_on(st, p, with_lo(36.0), leaning_state(p), -0.1, -1);
}
BENCHMARK(BM_DangerMonitorShippedLO);
void BM_DangerMonitorRearLockLO(benchmark::State& st) { rear_lock_on(st, with_lo(30.0)); }
BENCHMARK(BM_DangerMonitorRearLockLO);

/// SC of docs/danger.md, "Warnings" (slow_capsize_speed 6.7 m/s, slow_capsize_latency 0.25 s, the
/// candidate file data/danger/exploratory/thresholds_slow_fall.toml; not adopted) on the shipped file.
moto::danger::DangerThresholds with_sc() {
  moto::danger::DangerThresholds t = shipped();
  t.slow_capsize_speed = 6.7;  // m/s
  t.slow_capsize_latency = 0.25;  // s
  return t;
}

void BM_DangerMonitorShippedSC(benchmark::State& st) {
  const moto::VehicleParams p = nominal();
  danger_monitor_on(st, p, with_sc(), leaning_state(p), -0.1, -1);
}
BENCHMARK(BM_DangerMonitorShippedSC);

void BM_DangerMonitorCapsizeSC(benchmark::State& st) {
  const moto::VehicleParams p = nominal();
  moto::State X = leaning_state(p);
  X(moto::ix::phi) = -0.6;
  danger_monitor_on(st, p, with_sc(), X, -1.0, moto::danger::kFall);
}
BENCHMARK(BM_DangerMonitorCapsizeSC);

/// BM_DangerMonitorSlowFall: at 5 m/s (below SC's 6.7 m/s) and 34 deg of lean (phi = -0.6 rad), rolling
/// on into the lean at 1 rad/s with no tyre saturated: the fall is raised (the divergence branch; with SC
/// its count runs on every sample too), without and with SC, paired.
void slow_fall_on(benchmark::State& st, const moto::danger::DangerThresholds& thr) {
  const moto::VehicleParams p = nominal();
  moto::State X = moto::straight_running_equilibrium(p, moto::ModelConfig{}, 5.0).X;
  X(moto::ix::phi) = -0.6;
  danger_monitor_on(st, p, thr, X, -1.0, moto::danger::kFall);
}
void BM_DangerMonitorSlowFall(benchmark::State& st) { slow_fall_on(st, shipped()); }
BENCHMARK(BM_DangerMonitorSlowFall);
void BM_DangerMonitorSlowFallSC(benchmark::State& st) { slow_fall_on(st, with_sc()); }
BENCHMARK(BM_DangerMonitorSlowFallSC);

/// SG of docs/danger.md, "Warnings" (slip_min_speed 2.5 m/s instead of 1.26, the candidate file
/// data/danger/exploratory/thresholds_slip_gate.toml; not adopted) on the shipped file.
moto::danger::DangerThresholds with_sg() {
  moto::danger::DangerThresholds t = shipped();
  t.slip_min_speed = 2.5;  // m/s
  return t;
}

/// BM_DangerMonitorWalk: the leaning state at 2 m/s (between the shipped gate and SG's: the shipped file
/// reads the slip tests, SG does not), paired with SG; the leaning state at 25 m/s reads them in both.
void walk_on(benchmark::State& st, const moto::danger::DangerThresholds& thr) {
  const moto::VehicleParams p = nominal();
  // The equilibrium is defined from 10 km/h: the leaning state with its speeds scaled to 2 m/s (slips kept).
  moto::State X = leaning_state(p);
  const double k = 2.0 / X(moto::ix::v_x);
  for (int i : {moto::ix::v_x, moto::ix::thf_dot, moto::ix::thr_dot}) X(i) *= k;
  danger_monitor_on(st, p, thr, X, -0.1, -1);
}
void BM_DangerMonitorWalk(benchmark::State& st) { walk_on(st, shipped()); }
BENCHMARK(BM_DangerMonitorWalk);
void BM_DangerMonitorWalkSG(benchmark::State& st) { walk_on(st, with_sg()); }
BENCHMARK(BM_DangerMonitorWalkSG);
void BM_DangerMonitorShippedSG(benchmark::State& st) {
  const moto::VehicleParams p = nominal();
  danger_monitor_on(st, p, with_sg(), leaning_state(p), -0.1, -1);
}
BENCHMARK(BM_DangerMonitorShippedSG);
/// FL of docs/danger.md, "Warnings" (fall_lean_follow 0.5, first the candidate file
/// data/danger/exploratory/thresholds_false_warnings.toml; adopted at the tenth look, so the shipped file's
/// value too) set on the shipped file, paired with BM_DangerMonitorShipped and BM_DangerMonitorCapsize (FL off). In the capsize's state the estimate's lean is held
/// while the gyro rolls at 1 rad/s: the gate shuts the fall (a lean that does not follow its roll), so
/// no warning is expected; both low-passes run on every sample either way.
moto::danger::DangerThresholds with_fl() {
  moto::danger::DangerThresholds t = shipped();
  t.fall_lean_follow = 0.5;  // [-]
  return t;
}
void BM_DangerMonitorShippedFL(benchmark::State& st) {
  const moto::VehicleParams p = nominal();
  danger_monitor_on(st, p, with_fl(), leaning_state(p), -0.1, -1);
}
BENCHMARK(BM_DangerMonitorShippedFL);
void BM_DangerMonitorCapsizeFL(benchmark::State& st) {
  const moto::VehicleParams p = nominal();
  moto::State X = leaning_state(p);
  X(moto::ix::phi) = -0.6;
  danger_monitor_on(st, p, with_fl(), X, -1.0, -1);
}
BENCHMARK(BM_DangerMonitorCapsizeFL);


/// LS of docs/danger.md, "Warnings" (rear_lock_onset_imbalance_deg 0 on LO, the candidate file
/// data/danger/exploratory/thresholds_steep_lock.toml; not adopted): the leaning state and the held lock
/// of LO's pair, whose onset reads a lean 6 deg beyond its steady-turn lean (phi_ss of the gyros' yaw
/// rate 0.21 rad/s at 25 m/s: 28 deg), so the gate passes and LO decides it; paired with LO's.
moto::danger::DangerThresholds with_ls(double lo_deg) {
  moto::danger::DangerThresholds t = with_lo(lo_deg);
  t.rear_lock_onset_imbalance = 0.0;  // rad
  return t;
}
void BM_DangerMonitorShippedLS(benchmark::State& st) {
  const moto::VehicleParams p = nominal();
  danger_monitor_on(st, p, with_ls(36.0), leaning_state(p), -0.1, -1);
}
BENCHMARK(BM_DangerMonitorShippedLS);
void BM_DangerMonitorRearLockLS(benchmark::State& st) { rear_lock_on(st, with_ls(30.0)); }
BENCHMARK(BM_DangerMonitorRearLockLS);

/// FW2 (docs/danger_history.md, "The tuning runs' last false warnings"; adopted at the eleventh look, so the shipped
/// file now sets FS too and the pair measures the same rules twice): the candidate file
/// data/danger/exploratory/thresholds_fw2.toml as frozen (the shipped file with FS, fall_needs_stops_beyond_impact,
/// on), paired with BM_DangerMonitorShipped and BM_DangerMonitorCapsizeFL (the shipped file's FL 0.5 in the
/// capsize's state: its held lean shuts the fall, no warning expected). The capsize's roll does not slow, so its
/// stopping-lean test holds and FS changes nothing there.
moto::danger::DangerThresholds fw2() {
  return moto::danger::load_thresholds(std::string(MOTO_SOURCE_DIR) + "/data/danger/exploratory/thresholds_fw2.toml");
}
void BM_DangerMonitorShippedFW2(benchmark::State& st) {
  const moto::VehicleParams p = nominal();
  danger_monitor_on(st, p, fw2(), leaning_state(p), -0.1, -1);
}
BENCHMARK(BM_DangerMonitorShippedFW2);
void BM_DangerMonitorCapsizeFW2(benchmark::State& st) {
  const moto::VehicleParams p = nominal();
  moto::State X = leaning_state(p);
  X(moto::ix::phi) = -0.6;
  danger_monitor_on(st, p, fw2(), X, -1.0, -1);
}
BENCHMARK(BM_DangerMonitorCapsizeFW2);
/// CL of docs/danger.md, "Warnings" (highside_hold 0.5 s, the candidate file
/// data/danger/exploratory/thresholds_cl.toml; not adopted) on the shipped file: the leaning state (no
/// warning: the hold's test runs to its last term) and the snap (the highside up), paired with
/// BM_DangerMonitorShipped and BM_DangerMonitorSnap.
moto::danger::DangerThresholds with_cl() {
  moto::danger::DangerThresholds t = shipped();
  t.highside_hold = 0.5;  // s
  return t;
}
void BM_DangerMonitorShippedCL(benchmark::State& st) {
  const moto::VehicleParams p = nominal();
  danger_monitor_on(st, p, with_cl(), leaning_state(p), -0.1, -1);
}
BENCHMARK(BM_DangerMonitorShippedCL);
void BM_DangerMonitorSnapCL(benchmark::State& st) {
  const moto::VehicleParams p = nominal();
  const moto::danger::DangerThresholds thr = with_cl();
  moto::State X = leaning_state(p);
  X(moto::ix::F_rx) = -2.0 * moto::danger::DangerModel(p, thr, 200.0).model.loads.F_rz;
  danger_monitor_on(st, p, thr, X, 4.0, moto::danger::kHighside);
}
BENCHMARK(BM_DangerMonitorSnapCL);
#endif

}  // namespace
