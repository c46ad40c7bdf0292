// report.md of the paper suite: the claims summary (report_claims.cpp), what ran, the statements
// a reader needs to interpret it (model mismatch or not, noise), then per scenario the paper's
// claim, one table of ours (a row per plant and observer setting: the claim's verdict, the static
// error and RMSE of the states the claim is about), the line naming where every other number is in
// metrics.json, and the figures (docs/paper_suite.md, "Outputs").
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <ostream>
#include <sstream>

#include "moto/bridge/display_units.hpp"
#include "moto/bridge/gnuplot.hpp"
#include "moto/estimator/state.hpp"
#include "moto/estimator/units.hpp"
#include "report_claims.hpp"
#include "report_tables.hpp"
#include "settings.hpp"  // input_key
#include "suite_internal.hpp"

namespace moto::suite {

std::string num(double v, int digits) {
  if (!std::isfinite(v)) return "n/a";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*g", digits, v);
  return buf;
}
std::string pct(double rel) { return num(100.0 * rel, 3) + " %"; }

std::string num_floored(double v, double scale, double factor) {
  return std::abs(v) < kNumericalFloor * scale ? kBelowFloor : num(v * factor);
}
std::string pct_floored(double rel) { return std::abs(rel) < kNumericalFloor ? kBelowFloor : pct(rel); }
std::string value_and_rel(double v, double rel, double scale, const bridge::DisplayUnit& u) {
  if (std::abs(v) < kNumericalFloor * scale) return kBelowFloor;
  const std::string unit = u.unit;
  if (unit == "deg" || unit == "deg/s") return num(v * u.factor);  // scale 1 rad or V / 1 m: no reference
  if (unit == "km/h") return num(v * u.factor) + " (" + num(v) + " m/s, " + pct(rel) + ")";  // v in SI: m/s
  return num(v * u.factor) + " (" + pct(rel) + ")";
}

std::string figure_link(const std::string& png) {
  return "![" + png + "](" + png + ")\n\n([SVG](" + bridge::svg_path(png) + "))\n\n";
}

std::string inputs_line(const SuiteResult& res) {
  std::string line = "Input files (option files: path as given; scenario, vehicle and realistic-companion files: "
                     "relative to the working directory when below it; FNV-1a 64 of the bytes; each run's `metrics.json` names those of its "
                     "observer, its scenario and vehicle under `inputs`):";
  const auto item = [](const InputFile& f) { return f.key + " `" + f.file + "` (" + f.fnv1a64 + ")"; };
  for (std::size_t i = 0; i < res.inputs.size(); ++i) line += std::string(i ? "; " : " ") + item(res.inputs[i]);
  for (const ScenarioOutcome& so : res.scenarios) {  // ScenarioOutcome::inputs (scenario_inputs)
    line += "; scenario " + so.scenario.name + ":";
    for (std::size_t i = 0; i < so.inputs.size(); ++i) line += std::string(i ? ", " : " ") + item(so.inputs[i]);
  }
  return line + ".";
}

std::string input_file(const SuiteResult& res, const std::string& key) {
  for (const InputFile& f : res.inputs)
    if (f.key == key) return f.file;
  return "(not read)";
}

std::string vehicles_line(const SuiteResult& res) {
  std::vector<std::string> files;
  std::string line = "Vehicle:";
  for (const ScenarioOutcome& so : res.scenarios) {
    const std::string& f = so.scenario.vehicle_file;
    if (std::find(files.begin(), files.end(), f) != files.end()) continue;
    line += std::string(files.empty() ? " " : "; ") + "**" + so.scenario.nominal_vehicle.name + "** (`" +
            reported_path(f) + "`)";
    files.push_back(f);
  }
  return line;
}

namespace {

/// The state figures of the per-scenario table: static error and RMSE, relative in brackets.
const std::vector<StateFigure>& static_and_rmse() {
  static const std::vector<StateFigure> f{
      {"static", [](const bridge::ErrorMetrics& m, const bridge::DisplayUnit& u) {
         return value_and_rel(m.static_error, m.static_error_rel, m.scale, u);
       }},
      {"RMSE", [](const bridge::ErrorMetrics& m, const bridge::DisplayUnit& u) {
         return value_and_rel(m.rmse, m.rmse_rel, m.scale, u);
       }}};
  return f;
}

/// "a, b and c" of the state names.
std::string state_list(const std::vector<int>& states) {
  std::string out;
  for (std::size_t k = 0; k < states.size(); ++k)
    out += std::string(k == 0 ? "" : k + 1 == states.size() ? " and " : ", ") + kStateNames[states[k]];
  return out;
}

/// The rider-mass claim's own figure per claimed state, "<state> change [%]": |change of the
/// static estimate| / scale against the reference run (estimate_change, the number the claim
/// maximises and its sentence quotes), or "n/a" without the reference run.
std::vector<RunColumn> change_columns(const SuiteResult& res, const rider::EstimationSpec& e,
                                      const std::vector<int>& states) {
  std::vector<RunColumn> out;
  for (const int i : states)
    out.push_back({std::string(kStateNames[i]) + " change [%]", [&res, &e, i](const RunSummary& r) {
                     const RunSummary* ref = reference_run(res, e, r);
                     if (!ref) return std::string("n/a");
                     const double d = estimate_change(r, *ref, i);
                     return d < kNumericalFloor ? std::string(kBelowFloor) : num(100.0 * d);
                   }});
  return out;
}

/// One scenario: what ran, the paper's claim, the table of the claimed states (rows plant /
/// setting, columns our claim verdict and each claimed state's static error and RMSE), the line
/// pointing to metrics.json for everything else, the figures.
void scenario_section(std::ostream& md, const SuiteResult& res, const ScenarioOutcome& so) {
  const rider::Scenario& s = so.scenario;
  const rider::EstimationSpec& e = s.estimation;
  md << "## " << s.name << "\n\n";
  if (!e.description.empty()) md << e.description << "\n\n";
  md << "Manoeuvre `" << rider::to_string(s.type) << "` at " << num(units::mps_to_kph(s.speed), 4) << " km/h ("
     << num(s.speed, 4) << " m/s) for " << num(s.duration) << " s, samples at " << num(s.sample_rate)
     << " Hz; fixed gain (setting `paper`) at " << num(units::mps_to_kph(e.design_speed), 4) << " km/h";
  if (e.rider_mass_change != 0.0)
    md << "; rider mass changed by " << pct(e.rider_mass_change) << " of " << num(e.rider_mass) << " kg in the plant only";
  md << "; static window: last " << num(e.final_window) << " s.\n\n";
  for (const auto& r : so.runs)
    if (r.plant_status.status != SimStatus::completed && r.setting == Setting::paper)
      md << "**" << r.plant << " plant run ended early: " << to_string(r.plant_status.status) << " — "
         << r.plant_status.message << "** (metrics cover the samples up to there)\n\n";
  md << "**Paper claim** (BikeSim): " << claim_text(e) << ".\n\n";
  if (e.claim == rider::PaperClaim::none) {
    metrics_pointer(md, so, "No table: the paper shows this scenario in figures only (below, all " +
                                    std::to_string(ix::n) + " states).");
  } else {
    const std::vector<int> states = claimed_states(so);
    metrics_pointer(md, so, "The table: per plant and setting our claim verdict, and the static error and RMSE "
                                "(estimate - truth; relative in brackets) of the states the claim is about, " +
                                    (states.empty() ? std::string("none") : state_list(states)) +
                                    (e.claim == rider::PaperClaim::rider_mass
                                         ? ", and each one's change of the static estimate against `" + e.reference +
                                               "` (|change| / scale, the claim's figure)."
                                         : std::string(".")));
    std::vector<RunColumn> columns{{"claim", [&e](const RunSummary& r) { return claim_cell(e, r); }}};
    for (RunColumn& c : state_columns(states, static_and_rmse())) columns.push_back(std::move(c));
    if (e.claim == rider::PaperClaim::rider_mass)
      for (RunColumn& c : change_columns(res, e, states)) columns.push_back(std::move(c));
    run_table(md, so.runs, "setting", columns);
  }
  for (const auto& f : so.figures) md << figure_link(f);
}

}  // namespace

std::string report_markdown(const SuiteResult& res, const SuiteOptions& opt) {
  std::ostringstream md;
  md << "# moto paper — the observer benchmark of arXiv:2410.07973, section 5\n\n" << vehicles_line(res) << ".\n\n";
  claims_summary(md, res, opt);
  md << "Generated by `moto paper`. " << res.scenarios.size() << " scenarios x " << res.plants.size()
     << " plants x " << opt.settings.size() << " observer settings, " << num(res.wall_seconds, 3) << " s wall on " << res.jobs
     << " threads. Scenario files: `" << opt.scenario_dir << "`; every number below is in the run's "
     << "`metrics.json` and every curve in its `estimate.csv`.\n\n" << inputs_line(res) << "\n\n";
  md << "## How to read this report\n\n"
     << "- **Plants.** `matched`: the Simbody plant built from the same four bodies, joints and tyre forces as "
        "the observer's model (`corrected` force profile, static loads, no pitch, no suspension). **The `matched` "
        "plant has no model mismatch with the `corrected` and `imu` observers: their numbers against it test the "
        "observer design (gain, schedule, initialisation, noise), not the model.** "
        "`realistic`: free rear body, suspension, compliant toroidal tyres with dynamic loads (assumptions A3 and "
        "A4 of the paper dropped), our counterpart of the paper's BikeSim. `jourdain`: the observer's own model "
        "as plant (no mismatch at all).\n"
     << "- **Settings.** `paper`: the paper's sensor set [v_x_dot, v_y_dot, psi_dot, phi_dot], the paper's force "
        "profile (docs/model.md sec. 6: the paper's literal, erroneous forces; so this observer HAS a model mismatch against "
        "every plant), the scenario's fixed gain, continuous observer, noise-free. `corrected`: paper sensors, "
        "corrected profile, gain schedule, noise-free. `imu`: a real 6-axis IMU plus wheel speeds with noise and "
        "bias (" << res.imu_noise_summary << "), corrected profile, gain schedule. `ekf`, `ukf`: the extended and square-root unscented Kalman "
        "filters on the Jourdain model (corrected profile) with the same IMU stream, Q and R from the Kalman weights file "
        "(--kalman-weights; docs/observer.md sec. 10.7); they estimate no bias, so IMU biases show as static errors. "
        "`paper+aug`: the corrected observer with the disturbance states of `" << input_file(res, input_key(in_paper_augmentation))
     << "` (" << res.paper_aug_states << "); `imu+aug`: the imu observer with those of `" << input_file(res, input_key(in_imu_augmentation))
     << "` (" << res.imu_aug_states << ")" << res.imu_aug_runtime << ", designed with `" << input_file(res, input_key(in_imu_aug_weights))
     << "` (docs/observer.md sec. 11). `ekf+aug`, `ukf+aug`: the filters with random-walk states for "
     << res.kalman_aug_states << " (`" << input_file(res, input_key(in_kalman_bias_augmentation))
     << "`; docs/observer.md sec. 10.8).\n"
     << "- **Initial estimate** (paper sec. 5): no slip, v_x = V = theta_f_dot R_f = theta_r_dot R_r at the "
        "scenario's speed, all other states zero (tyre forces included). The plant starts at its own "
        "straight-running steady state.\n"
     << "- **Metrics.** error = estimate - truth. Static error: mean over the final window (per scenario); "
        "RMSE and peak over the whole run; relative figures (speeds, wheel spins, forces) divide by the state's nominal "
        "scale (V, V / R, static load); angles and angular rates have none (their scales, 1 rad and V / 1 m, are no "
        "reference). **Units**: angles in deg, angular rates in deg/s (wheel spins in rad/s), "
        "v_x in km/h (its errors also in m/s), v_y in m/s, forces in N; `metrics.json` keeps SI. **`< 1e-9`**: below the numerical floor, "
        "1e-9 of the state's nominal scale (the plants integrate to a relative 1e-8; docs/paper_suite.md, "
        "\"Numbers\"). Per scenario, the table shows only the states the paper's claim is about; all states "
        "are in the scenario's `metrics.json`. Heading psi is undetectable with every set (docs/observer.md) and is "
        "propagated open loop.\n"
     << "- **Paper claims** are BikeSim-based; the paper attributes its errors to A3 and A4, which only the "
        "`realistic` plant reproduces.\n\n";

  for (const ScenarioOutcome& so : res.scenarios) scenario_section(md, res, so);
  md << "## Limitations\n\n"
     << "- The `realistic` plant runs with its own vehicle file (data/vehicles/gsxr1000_realistic.toml); the "
        "observers are designed on the scenario's vehicle file.\n"
     << "- The Luenberger settings run continuous observers on the sample stream (sample k-1 held over "
        "[t_{k-1}, t_k]); the Kalman filters are discrete (prediction, then the update with y_k); the timing of "
        "every observer is the sample record of docs/observer.md sec. 5.\n";
  // A rolling-resistance prior that acted on a plant whose own f_r is outside its range (report_claims.cpp,
  // at_prior_only): said once per plant, since its claims then carry that model mismatch.
  std::vector<std::string> said;
  for (const auto& so : res.scenarios)
    for (const auto& r : so.runs) {
      const RunSummary::ResistancePrior& rp = r.resistance_prior;
      if (!rp.given || !rp.plant_outside() || std::find(said.begin(), said.end(), r.plant) != said.end()) continue;
      said.push_back(r.plant);
      md << "- On the `" << r.plant << "` plant, the `" << to_string(r.setting) << "` observer's rolling-resistance prior f_r0 = "
         << rp.value << " (the model's total f_r, used because the vehicle file gives none) meets a plant f_r of "
         << rp.plant_front << " / " << rp.plant_rear << " (front / rear), outside the prior's range " << rp.low << ".."
         << rp.high << ": a model mismatch that its longitudinal figures carry (docs/observer.md sec. 11.7).\n";
    }
  return md.str();
}

}  // namespace moto::suite
