// report.md of the observer benchmark (`moto observers`, Report::observers): one summary table at
// the top (per plant and observer: worst static error and RMSE over the scenarios on v_x, phi,
// F_fy, F_ry, NEES of the Kalman filters against the two-sided 95 % chi-square band, CPU time per
// update), how to read it, then per scenario one table (a row per plant and observer: NEES, CPU
// time, static error, RMSE and peak error of the plotted states v_x, phi, F_fy, F_ry), the line
// naming where every other number is in metrics.json, and the figure.
#include <algorithm>
#include <cmath>
#include <sstream>

#include "moto/estimator/observer/kalman_observer.hpp"
#include "moto/estimator/state.hpp"
#include "moto/estimator/units.hpp"
#include "report_tables.hpp"
#include "settings.hpp"  // input_key
#include "suite_internal.hpp"

namespace moto::suite {

namespace {

constexpr int kHeadline[] = {ix::v_x, ix::phi, ix::F_fy, ix::F_ry};

/// Aggregates of one plant / observer pair over the scenarios.
struct Aggregate {
  std::string plant;
  Setting setting = Setting::imu;
  double static_rel[4] = {0, 0, 0, 0}, rmse_rel[4] = {0, 0, 0, 0};  ///< max over scenarios, kHeadline order
  double nees_inside = 0.0, nees_mean = 0.0, cpu = 0.0;              ///< means over scenarios
  int n = 0;
  bool has_nees = false;
};

std::vector<Aggregate> aggregate(const SuiteResult& res) {
  std::vector<Aggregate> out;
  for (const ScenarioOutcome& so : res.scenarios)
    for (const RunSummary& r : so.runs) {
      auto it = std::find_if(out.begin(), out.end(),
                             [&](const Aggregate& a) { return a.plant == r.plant && a.setting == r.setting; });
      if (it == out.end()) it = out.insert(out.end(), Aggregate{r.plant, r.setting});
      for (int j = 0; j < 4; ++j) {
        it->static_rel[j] = std::max(it->static_rel[j], std::abs(r.metrics[kHeadline[j]].static_error_rel));
        it->rmse_rel[j] = std::max(it->rmse_rel[j], r.metrics[kHeadline[j]].rmse_rel);
      }
      it->has_nees = r.has_nees;
      it->nees_inside += r.nees_inside;
      it->nees_mean += r.nees_mean;
      it->cpu += r.cpu_per_update;
      ++it->n;
    }
  for (Aggregate& a : out) {
    a.nees_inside /= a.n;
    a.nees_mean /= a.n;
    a.cpu /= a.n;
  }
  return out;
}

void summary_table(std::ostringstream& md, const SuiteResult& res) {
  md << "## Summary\n\nWorst over the " << res.scenarios.size()
     << " scenarios of |static error| and of RMSE, relative to the state's nominal scale; NEES and CPU time: mean "
        "over the scenarios.\n\n| plant | observer |";
  for (const int i : kHeadline) md << " static " << kStateNames[i] << " |";
  for (const int i : kHeadline) md << " RMSE " << kStateNames[i] << " |";
  md << " NEES inside 95 % band | mean NEES | CPU per update [us] |\n|---|---|";
  for (int j = 0; j < 11; ++j) md << "---|";
  md << "\n";
  for (const Aggregate& a : aggregate(res)) {
    md << "| " << a.plant << " | " << to_string(a.setting) << " |";
    for (double v : a.static_rel) md << ' ' << pct_floored(v) << " |";
    for (double v : a.rmse_rel) md << ' ' << pct_floored(v) << " |";
    md << ' ' << (a.has_nees ? pct(a.nees_inside) : "—") << " | " << (a.has_nees ? num(a.nees_mean) : "—") << " | "
       << num(1e6 * a.cpu) << " |\n";
  }
  md << "\n";
}

void how_to_read(std::ostringstream& md, const SuiteResult& res) {
  const obs::ChiSquareBand band = obs::chi_square_band_95(ix::n);
  md << "## How to read this report\n\n"
     << "- **Observers** (all on the IMU set with its noise and bias, the same noise realisation for every observer "
        "of a run; " << res.imu_noise_summary << "): `fixed`: the scenario's fixed gain (designed at [estimation] "
        "design_speed_kph, corrected profile), continuous linear observer; `imu`: the gain schedule, linear "
        "scheduled observer; `extended`: the fixed gain with the nonlinear model and output map (RK4); `ekf`, `ukf`: "
        "the extended and square-root unscented Kalman filters on the Jourdain model, Q and R from the Kalman weights file "
        "(--kalman-weights; docs/observer.md sec. 10.7), prior P0 = diag(N^2); `ekf+aug`, `ukf+aug`: those filters with "
        "random-walk states for " << res.kalman_aug_states << " (`" << input_file(res, input_key(in_kalman_bias_augmentation))
     << "`; docs/observer.md sec. 10.8).\n"
     << "- **Metrics**: error = estimate - truth; static error: mean over the final window; RMSE and peak over the "
        "run; relative figures divide by the state's nominal scale. Units: angles in deg, angular rates in deg/s "
        "(wheel spins in rad/s), v_x in km/h (its errors also in m/s), v_y in m/s, forces in N (`metrics.json` keeps SI); `< 1e-9`: below the "
        "numerical floor, 1e-9 of the state's scale (docs/paper_suite.md, \"Numbers\"). The IMU biases are estimated by "
        "ekf+aug and ukf+aug only (those of their states), so they show as static errors in the others.\n"
     << "- **NEES** = e^T P^-1 e over the 14 states, P the filter's P_{k|k}; for a consistent filter it is "
        "chi-square with 14 degrees of freedom: inside [" << num(band.lo, 4) << ", " << num(band.hi, 4)
     << "] on 95 % of the samples. On the Simbody plants there is no process noise: the filters' Q is an allowance "
        "for model mismatch, and the unmodelled IMU biases make the error systematic, so a NEES far above the band "
        "means P is optimistic about those errors, not a faulty recursion (docs/observer.md sec. 10).\n"
     << "- **CPU time** per update: thread CPU time of the observer loop divided by the samples (the suite runs "
        "its jobs on parallel threads; other load on the machine inflates it).\n\n";
}

/// The per-scenario table's columns: NEES, CPU time, then static error, RMSE and peak error of the
/// plotted states kHeadline.
std::vector<RunColumn> scenario_columns() {
  std::vector<RunColumn> c{
      {"NEES inside 95 % band", [](const RunSummary& r) { return r.has_nees ? pct(r.nees_inside) : std::string("—"); }},
      {"mean NEES", [](const RunSummary& r) { return r.has_nees ? num(r.nees_mean) : std::string("—"); }},
      {"CPU per update [us]", [](const RunSummary& r) { return num(1e6 * r.cpu_per_update); }}};
  const std::vector<StateFigure> figures{
      {"static", [](const bridge::ErrorMetrics& m, const bridge::DisplayUnit& u) {
         return value_and_rel(m.static_error, m.static_error_rel, m.scale, u);
       }},
      {"RMSE", [](const bridge::ErrorMetrics& m, const bridge::DisplayUnit& u) { return value_with_si(m.rmse, m.scale, u); }},
      {"peak", [](const bridge::ErrorMetrics& m, const bridge::DisplayUnit& u) {
         return value_with_si(m.peak_error, m.scale, u);
       }}};
  for (RunColumn& x : state_columns({std::begin(kHeadline), std::end(kHeadline)}, figures)) c.push_back(std::move(x));
  return c;
}

}  // namespace

std::string observers_report_markdown(const SuiteResult& res, const SuiteOptions& opt) {
  std::ostringstream md;
  md << "# moto observers — Luenberger observers and Kalman filters side by side\n\n" << vehicles_line(res) << ".\n\n"
     << "Generated by `moto observers`. " << res.scenarios.size() << " scenarios x " << res.plants.size()
     << " plants x " << opt.settings.size() << " observers, " << num(res.wall_seconds, 3) << " s wall on " << res.jobs
     << " threads. Scenario files: `" << opt.scenario_dir << "`; every number below is in the run's "
     << "`metrics.json` and every curve in its `estimate.csv`.\n\n" << inputs_line(res) << "\n\n";
  summary_table(md, res);
  how_to_read(md, res);
  for (const ScenarioOutcome& so : res.scenarios) {
    const rider::Scenario& s = so.scenario;
    md << "## " << s.name << "\n\nManoeuvre `" << rider::to_string(s.type) << "` at " << num(units::mps_to_kph(s.speed), 4)
       << " km/h (" << num(s.speed, 4) << " m/s) for " << num(s.duration) << " s; fixed gains at " << num(units::mps_to_kph(s.estimation.design_speed), 4)
       << " km/h; static window: last " << num(s.estimation.final_window) << " s.\n\n";
    for (const auto& r : so.runs)
      if (r.plant_status.status != SimStatus::completed && r.setting == opt.settings.front())
        md << "**" << r.plant << " plant run ended early: " << to_string(r.plant_status.status) << " — "
           << r.plant_status.message << "**\n\n";
    metrics_pointer(md, so, "The table: per plant and observer the NEES, the CPU time (in the report only) and the "
                                "static error (relative in brackets), RMSE and peak error of the plotted states v_x, phi, "
                                "F_fy and F_ry.");
    run_table(md, so.runs, "observer", scenario_columns());
    for (const auto& f : so.figures) md << figure_link(f);
  }
  return md.str();
}

}  // namespace moto::suite
