// Integrator settings of the `realistic` plant (docs/simbody.md sec. 5, docs/benchmarks.md
// "Realistic plant: fewer realizations"): RK-Merson at a loose accuracy with the internal step
// capped at a third of the control period. Free of Simbody types.
//
// Why the cap: the rider changes the inputs at every control instant (100 Hz lane change: 1099
// times in 11 s) and the integrator is reinitialized there. Uncapped, the step controller grows
// the step within a control interval (to 6.8-8.5 ms at accuracy 1e-4, 2.3 ms at 1e-6), keeps that
// size across the instant, and the first step after the input change is rejected: one rejection
// per control interval (1,198 of 6,176 attempts at 1e-6). Capped at T_c / 3, the steps of an
// interval end on the next instant without a sliver step, and the carried step fails less often
// after the input change (611 rejections at 5e-6, 58 at 1e-4). Simbody 3.7 exposes no limit on
// the growth after a rejection (its AbstractIntegratorRep::adjustStepSize constants are fixed),
// and its initial step size applies at initialize() only, not after reinitialize().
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
// Measured against RK-Merson at accuracy 1e-10 (lane change) and 1e-9 (danger scenarios), max
// over the run of |delta| (docs/benchmarks.md, "Realistic plant: fewer realizations"): at 5e-6 with
// the cap, lane change F_rx 9.9e-4 N, lean 2.2e-8 deg; danger slips <= 6.8e-6 (safe_brake_09g);
// danger lean <= 1.9e-5 deg; impact times <= 0.85 ms (the impact and lead times are measured, not
// re-checked by a test). Looser settings break the slip bound on the 0.9 g braking run (1e-5:
// 2.9e-5, 1e-4: 2.0e-4). Cost: 22,998 realizations for the 11 s lane change instead of 29,681.
#pragma once

#include "moto/reference_sim/sim_types.hpp"  // SimulatorOptions

namespace moto::sim {

/// [-] Default Simbody accuracy (relative local error target) of the realistic plant's runs
/// (moto::runs::RealisticSettings::accuracy); the bound above.
inline constexpr double kRealisticAccuracy = 5e-6;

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
