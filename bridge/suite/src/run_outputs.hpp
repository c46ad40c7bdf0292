// Files of one suite run (internal to moto::suite): estimate CSV and metrics JSON.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "moto/bridge/estimation_run.hpp"
#include "moto/suite/paper_suite.hpp"

namespace moto::suite {

/// `time [s]`, the 14 estimates `name [unit]`, the 14 errors `e_name [unit]` (estimate - truth);
/// written atomically.
void write_estimate_csv(const std::string& path, const runs::RunRecord& rec, const bridge::EstimationResult& r);

/// {"scenario", "plant", "observer", "setting", "plant_status", "final_window_s", ["nees_inside_95",
/// "nees_mean": Kalman filters only], "states": {name:
/// {static_error, rmse, peak_error, static_error_rel, rmse_rel, peak_error_rel, scale, unit,
/// static_estimate, static_truth}}, "normal_loads": {F_fz, F_rz: {unit, static_error, static_truth,
/// static_error_rel, rmse}}, ["static_disturbances": augmented settings], ["adaptation": {alarms,
/// resets, nis_resets, input_resets, last_alarm_s, final_window_at_floor}: the opt-in adaptive process noise; resets
/// = nis_resets + input_resets, the last two added without a version change (readers of the others unaffected)],
/// ["claim": {met, figure,
/// unit, detail, states}: the scenario's paper claim, when evaluated], "inputs": {key: {file, fnv1a64}}: the
/// input files of the run's observer (RunSummary::inputs)}. Deterministic (no timing: the CPU time per update is in the
/// report only).
nlohmann::json metrics_json(const RunSummary& s);

/// Atomic write of a JSON value (2-space indent, trailing newline).
void write_json(const std::string& path, const nlohmann::json& j);

}  // namespace moto::suite
