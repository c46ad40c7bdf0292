// Integrator settings of the `realistic` plant (docs/simbody.md sec. 5, docs/benchmarks.md
// "Realistic plant: fewer realizations", "The realistic plant's integration at 200 Hz" and "The
// impact instant localized within the step"): RK-Merson with the internal step capped at a third of
// the control period; the logged run at accuracy 5e-6 (kRealisticAccuracy: the registry's plant, the
// suite, the benchmarks), the danger truth's logged run at 1e-6 (kDangerTruthAccuracy: its slip and
// lean items need it) with steps up to the 200 Hz control period (kDangerTruthMaxStep, 5 ms);
// the settling before a log (runs::RealisticSettings::settle_time) at a looser 1e-4 with steps up to
// 5 ms, switched to the logged setting at the log's start. Free of Simbody types.
//
// Why the cap: the rider changes the inputs at every control instant (100 Hz lane change: 1099
// times in 11 s) and the integrator is reinitialized there. Uncapped, the step controller grows
// the step within a control interval (to 6.8-8.5 ms at accuracy 1e-4, 2.3 ms at 1e-6), keeps that
// size across the instant, and the first step after the input change is rejected: one rejection
// per control interval (1,198 of 6,176 attempts at 1e-6). Capped at T_c / 3, the steps of an
// interval end on the next instant without a sliver step, and the carried step fails less often
// after the input change (611 rejections at 5e-6, 58 at 1e-4). Simbody 3.7 exposes no limit on
// the growth after a rejection (its AbstractIntegratorRep::adjustStepSize constants are fixed),
// and its initial step size applies at initialize() only, not after reinitialize(). At 200 Hz
// (every danger run) a larger cap saves 11 % of the realizations (2.5 ms or 5 ms at 5e-6); it moved
// the impact times by up to 1.9 ms (2.5 ms) or 3.4 ms (5 ms) while the run ended at the end of the
// step the fall happened on. The fall instant is now localized within that step to 1e-6 s
// (docs/simbody.md sec. 5), and the cap no longer moves it: at 1e-6 the impact times stay within
// 0.9 us of the reference at T_c / 3, 2.5 ms and 5 ms alike.
//
// The budget the accuracy was chosen against, by measurement on the runs named below (not an a
// priori derivation): the integration error of the truth must stay below 1 % of the smallest
// figure the suite and the danger benchmark judge on:
//   - tyre forces of the paper suite: 1 % of the 5 N design-speed claim (docs/paper_suite.md,
//     "Claims summary"): 0.05 N;
//   - tyre slips of the danger truth: 1 % of the 0.001 slip increment of the saturation test
//     (docs/danger.md, "Event truth"): 1e-5;
//   - lean: 1e-4 deg, 1 % of the 0.01 deg static-lean goal of the imu+aug setting (docs/observer.md
//     sec. 12);
//   - impact and lead times of the danger benchmark: 1.5 ms, 1 % of the 150 ms minimum-lead must
//     (docs/danger.md, "Benchmark").
// Measured on all 295 danger runs and the 16 suite scenarios at 200 Hz, plant only, against
// RK-Merson at accuracy 1e-9 uncapped, max over the run of |delta| (for a fall up to 0.5 s before
// the impact; docs/benchmarks.md "The realistic plant's integration at 200 Hz"): 5e-6 breaks
// the budget on three runs, all of them items of the danger truth (slip 1.6e-5 on
// safe_brake_116kph at the end of its braking, lean 2.8e-4 deg on safe_patch_rear_brake_65kph,
// impact 1.53 ms on highside_rear_lock_37kph_right), 2e-6 on one (slip 1.9e-5); 1e-6 with the
// loose settling meets all four on every run: slips <= 2.5e-6, lean <= 6.9e-6 deg, impact times
// <= 1.34 ms (0.79 us with the localized fall), every label, cause and side unchanged, at 11.16 M
// realizations for the library
// against 10.87 M at 5e-6 without the loose settling (+2.7 %; the settling at 1e-4 and 5 ms saves
// 1.25 M of them, 1e-6 in the log costs 1.55 M more). The suite's items hold at 5e-6 on every
// suite run (200 Hz tyre forces within 1.5e-4 N, the 100 Hz lane change 9.9e-4 N in the study of
// 2026-12-15, against 0.05 N; with the loose settling 0.026 N, its share: the log's start moves by
// that much), where 1e-6 would cost a run without settling 36 % more realizations (the 8 s lane
// change: 26,419 against 19,458, BM_RealisticLaneChange's 20x must). Hence two constants: kRealisticAccuracy
// for every realistic run, kDangerTruthAccuracy for the danger truth only (runs::danger_truth_settings).
// With the localized fall (the study "The impact instant localized within the step"), the cap at the
// control period (5 ms) meets all four on every run at 1e-6 (slips <= 4.7e-6, lean <= 9.0e-6 deg,
// impact times <= 0.86 us; 10.44 M realizations) and at 2e-6 (slips <= 7.3e-6 on
// fall_stop_no_foot_26_5kph, lean <= 1.6e-5 deg, impact times <= 0.86 us; every label, cause and side
// unchanged; 9.43 M realizations, -15.5 % against 1e-6 with T_c / 3), where 2e-6 with T_c / 3 broke the
// slip item (1.9e-5): the slip error depends on the pattern of the steps, not on the cap alone, and
// 2e-6 with 5 ms keeps only 27 % of the slip item in hand, where every cap measured at 1e-6 keeps at
// least 53 % (T_c / 3, 2.5 ms, 5 ms). A setting whose neighbours break the budget would pass on these
// 311 runs by the luck of its steps, not by a margin a new scenario can rely on. Hence the danger
// truth logs at 1e-6 (kDangerTruthAccuracy) with kDangerTruthMaxStep: -6.5 % realizations against
// 1e-6 with T_c / 3. The plant's own cap stays T_c / 3 (the suite's
// runs at 5e-6 and the 100 Hz lane change were not re-judged on a larger one).
#pragma once

#include "moto/reference_sim/sim_types.hpp"  // SimulatorOptions

namespace moto::sim {

/// [-] Default Simbody accuracy (relative local error target) of the realistic plant's runs
/// (moto::runs::RealisticSettings::accuracy): the suite's items of the bound above.
inline constexpr double kRealisticAccuracy = 5e-6;

/// [-] Accuracy of the danger truth's logged run (runs::danger_truth_settings, `moto danger`), with
/// kDangerTruthMaxStep: the slip, lean and impact-time items above, which 5e-6 with T_c / 3 breaks
/// on three of the 295 danger runs; within them on every run at every cap measured (above).
inline constexpr double kDangerTruthAccuracy = 1e-6;

/// [s] Step cap of the danger truth's logged run (runs::danger_truth_settings): the 200 Hz control
/// period of every danger run, so the control instants end the steps (the same steps as uncapped); in
/// seconds, as kRealisticSettleMaxStep. Larger than the plant's own T_c / 3 now that a fall is
/// localized within its step: the impact time no longer moves with the step.
inline constexpr double kDangerTruthMaxStep = 5e-3;

/// [-] Accuracy of the settling before a log (runs::RealisticSettings::settle_accuracy): never
/// logged nor judged but through the state it ends in, which the budget above covers.
inline constexpr double kRealisticSettleAccuracy = 1e-4;

/// [s] Step cap of the settling (runs::RealisticSettings::settle_max_step): the 200 Hz control period
/// it was measured with, in seconds so that a 100 Hz run settles on the same steps.
inline constexpr double kRealisticSettleMaxStep = 5e-3;

/// Internal steps per control period at least: the realistic simulator caps the step at
/// control_period / kRealisticStepsPerControlPeriod unless SimulatorOptions::max_step is set.
inline constexpr int kRealisticStepsPerControlPeriod = 3;

/// The options the realistic simulator integrates with: `opt`, and max_step = control_period /
/// kRealisticStepsPerControlPeriod [s] when opt.max_step is 0 (an explicit max_step is kept).
inline SimulatorOptions realistic_integrator_options(SimulatorOptions opt) {
  if (opt.max_step == 0.0) opt.max_step = opt.control_period / kRealisticStepsPerControlPeriod;
  return opt;
}

}  // namespace moto::sim
