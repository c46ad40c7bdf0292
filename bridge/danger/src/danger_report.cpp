// report.md of the danger benchmark (danger_bench.hpp): summary table first, then the musts,
// every run, the figures.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <utility>

#include "danger_internal.hpp"
#include "moto/estimator/units.hpp"

namespace moto::danger {

namespace {

std::string ms(double s) { return s < 0.0 ? "-" : std::to_string(static_cast<long>(s * 1000.0 + 0.5)); }

/// [s] The lead-time musts the report judges (docs/danger.md, "Where it stands"): minimum and median
/// over the detected held-out dangerous runs.
constexpr double kLeadMinMust = 0.150, kLeadMedianMust = 0.300;

/// [s] A lead is a difference of two times of order 10 s: a lead of a whole number of 5 ms samples
/// comes out up to a few 1e-16 s short of it (5.5 - 5.2 = 0.29999999999999982), so leads are judged
/// and printed with this much added, far below any lead that matters (the sample is 5e-3 s, the
/// fall instant is localized to 1e-6 s).
constexpr double kLeadSlack = 1e-9;

/// Whether a lead s [s] meets the must [s].
bool meets(double s, double must) { return s + kLeadSlack >= must; }

/// s [s] in ms, truncated to 0.01 ms ("-" when negative): the musts line's figures, truncated so that
/// a lead below its must (299.96 or 299.996 ms) is never printed as the must itself.
std::string ms_fine(double s) {
  if (s < 0.0) return "-";
  char b[32];
  std::snprintf(b, sizeof b, "%.2f", std::floor((s + kLeadSlack) * 1e5) / 100.0);
  return b;
}

/// "met" or "NOT met", as the unrounded figure stands against its must.
const char* verdict(bool met) { return met ? "met" : "NOT met"; }
/// The cause onset [s] and physical lead bound [ms] of a run ("-": none).
std::string cause_cell(const DangerRun& x) {
  if (x.t_cause < 0.0) return "- / -";
  return std::to_string(x.t_cause) + " / " + (x.cause_after_impact ? std::string("after impact") : ms(x.lead_bound));
}

std::string class_cells(const ClassStats& s) {
  std::ostringstream os;
  os << s.detected << "/" << s.runs << " | " << ms(s.lead_median) << " / " << ms(s.lead_min) << " | " << s.wrong_class
     << " | " << ms(s.bound_median) << " / " << ms(s.bound_min);
  return os.str();
}

std::string safe_cells(const ClassStats& s) {
  std::ostringstream os;
  os.precision(3);
  os << s.false_warnings << " (" << s.runs_with_warning << "/" << s.runs << " runs) | "
     << (s.hours > 0.0 ? s.false_warnings / s.hours : 0.0) << " | " << s.hours * 60.0;
  return os.str();
}

/// The passes of the report: every estimate column, then the truth states.
std::vector<std::pair<int, std::string>> passes(const DangerResult& r) {
  std::vector<std::pair<int, std::string>> p;
  for (std::size_t i = 0; i < r.observer_names.size(); ++i) p.emplace_back(static_cast<int>(i), r.observer_names[i]);
  p.emplace_back(kTruthPass, "truth states");
  return p;
}

void summary(std::ostream& os, const DangerResult& r) {
  os << "## Summary\n\n"
     << "Dangerous runs, per monitor pass (an observer's estimates, or the plant's truth states): detected with the "
        "correct class / runs, lead time (impact minus the first correct warning) median / minimum [ms], runs with a "
        "wrong-class warning before the impact (a warning raised before the run's cause onset is a false warning, "
        "never a detection nor a class error), physical lead bound (impact minus the onset of the cause: an input "
        "action starting or a tyre reaching a patch; no causal estimator can beat it) median / minimum [ms] over "
        "the runs of the class and split that have a cause onset.\n\n"
     << "| pass | class | split | detected | lead med / min [ms] | wrong class | physical bound med / min [ms] |\n"
        "|---|---|---|---|---|---|---|\n";
  for (const auto& [pass, name] : passes(r))
    for (EventClass c : {EventClass::lowside, EventClass::highside, EventClass::fall})
      for (bool h : {false, true})
        os << "| " << name << " | " << to_string(c) << " | " << (h ? "held-out" : "tuning") << " | "
           << class_cells(class_stats(r, c, h, pass)) << " |\n";
  int after = 0;
  for (const DangerRun& x : r.runs) after += x.cause_after_impact;
  os << "\nDangerous runs whose cause onset comes after the impact (no physical bound; judged as runs without a "
        "cause onset): "
     << after << "\n";
  os << "\nSafe runs: warnings raised (runs with one), false-alarm rate [1/h] and riding time [min].\n\n"
     << "| pass | split | false warnings | rate [1/h] | riding [min] |\n|---|---|---|---|---|\n";
  for (const auto& [pass, name] : passes(r))
    for (bool h : {false, true})
      os << "| " << name << " | " << (h ? "held-out" : "tuning") << " | "
         << safe_cells(class_stats(r, EventClass::safe, h, pass)) << " |\n";
}

/// The musts of one estimate column on the held-out split.
void musts_of(std::ostream& os, const DangerResult& r, int pass) {
  bool all = true;
  std::vector<double> leads, bounds;
  for (EventClass c : {EventClass::lowside, EventClass::highside, EventClass::fall}) {
    const ClassStats s = class_stats(r, c, true, pass);
    all = all && s.detected == s.runs && s.wrong_class == 0;
  }
  for (const DangerRun& x : r.runs) {
    const Detection& d = x.estimated[static_cast<std::size_t>(pass)];
    if (!x.scenario.danger.held_out || x.truth.label == EventClass::safe) continue;
    if (d.detected) leads.push_back(d.lead);
    if (x.lead_bound >= 0.0) bounds.push_back(x.lead_bound);
  }
  const double med = median_of(leads), bound_med = median_of(bounds);
  const double lead_min = leads.empty() ? -1.0 : *std::min_element(leads.begin(), leads.end());
  int fw = 0, early = 0;  // false warnings: every one on a safe run, and those before the cause on a dangerous run
  for (const DangerRun& x : r.runs) {
    const Detection& d = x.estimated[static_cast<std::size_t>(pass)];
    if (x.truth.label == EventClass::safe) fw += d.onsets;
    else early += d.early;
  }
  os << "- **" << r.observer_names[static_cast<std::size_t>(pass)]
     << "**: held-out dangerous runs all detected and correctly classed: " << (all ? "yes" : "NO")
     << "; held-out lead time minimum " << ms_fine(lead_min) << " ms (must >= 150: "
     << verdict(meets(lead_min, kLeadMinMust)) << "), median " << ms_fine(med) << " ms (must >= 300: "
     << verdict(meets(med, kLeadMedianMust)) << "; the held-out physical lead bound's median "
     << (bound_med < 0.0 ? std::string("none") : ms(bound_med) + " ms") << "); false warnings on all safe runs: " << fw
     << " (must 0: " << verdict(fw == 0) << "); on dangerous runs before the cause onset: " << early << "\n";
}

void musts(std::ostream& os, const DangerResult& r) {
  os << "\n## Musts (estimate columns)\n\n";
  for (std::size_t i = 0; i < r.observer_names.size(); ++i) musts_of(os, r, static_cast<int>(i));
}

std::string detection_cell(const Detection& d) {
  static const char* kNames[] = {"lowside", "highside", "fall"};
  std::ostringstream c;
  c.precision(4);
  if (d.first_class < 0 && d.early == 0) return "none";
  if (d.first_class < 0) c << "none";
  else c << d.first_warning << " / " << kNames[d.first_class] << " / " << ms(d.lead) << (d.wrong_class ? " (wrong class)" : "");
  if (d.early > 0) c << "; " << d.early << " false before the cause (first at " << d.first_early << " s)";
  return c.str();
}

void runs_table(std::ostream& os, const DangerResult& r) {
  os << "\n## Runs\n\nPer pass: first warning [s] / class / lead [ms]; per observer also the largest lean error "
        "|phi_hat - phi| from the arm time to the impact (or the end); an observer that failed (a filter's "
        "factorization, a non-finite estimate) holds its last estimate from the stated time; a Kalman filter whose "
        "windowed normalised innovation squared was above its chi-square bound (health.csv) is marked \"NIS over "
        "bound\" with the flagged samples and the first one: a diagnostic, not yet a health verdict (on the "
        "realistic plant it is up on every run, docs/danger_history.md \"Filter health and the roll-reversal divergence\")"
        ".\n\n"
     << "| scenario | split | expected | truth label | impact [s] | saturation | cause [s] / bound [ms] |";
  for (const auto& pn : passes(r)) os << " " << pn.second << " |";
  os << "\n|---|---|---|---|---|---|---|";
  for (std::size_t i = 0; i < passes(r).size(); ++i) os << "---|";
  os << "\n";
  for (const DangerRun& x : r.runs) {
    std::ostringstream sat;
    sat.precision(4);
    if (x.truth.saturated_tyre >= 0) sat << (x.truth.saturated_tyre == 0 ? "front" : "rear") << " at " << x.truth.t_saturation << " s";
    else sat << "-";
    os << "| " << x.scenario.name << " | " << (x.scenario.danger.held_out ? "held-out" : "tuning") << " | "
       << x.scenario.danger.expect << " | " << to_string(x.truth.label) << " | "
       << (x.truth.t_impact < 0.0 ? std::string("-") : std::to_string(x.truth.t_impact)) << " | " << sat.str() << " | "
       << cause_cell(x) << " |";
    for (std::size_t i = 0; i < x.estimated.size(); ++i) {
      std::ostringstream f;
      f.precision(4);
      f << "; lean error " << static_cast<long>(std::lround(x.lean_error_max[i] / units::kDeg)) << " deg";
      if (x.t_failure[i] >= 0.0) f << " (failed at " << x.t_failure[i] << " s)";
      if (i < x.unhealthy_samples.size() && x.unhealthy_samples[i] > 0)
        f << "; NIS over bound " << x.unhealthy_samples[i] << " samples from " << x.t_unhealthy[i] << " s";
      os << " " << detection_cell(x.estimated[i]) << f.str() << " |";
    }
    os << " " << detection_cell(x.ideal) << " |\n";
  }
}

}  // namespace

std::string danger_report(const DangerResult& r, const DangerOptions& opt) {
  std::ostringstream os;
  os << "# moto danger\n\n";
  summary(os, r);
  musts(os, r);
  os << "\nEstimate columns:\n\n";
  for (std::size_t i = 0; i < r.observer_names.size(); ++i) {
    double cpu = 0.0, samples = 0.0;
    for (const DangerRun& x : r.runs) {
      cpu += x.cpu_seconds[i];
      samples += static_cast<double>(x.truth.utilisation_f.size());
    }
    os.precision(4);
    os << "- " << r.observer_names[i] << ": " << r.observers[i] << "; update loop " << cpu << " s CPU over all runs ("
       << (samples > 0.0 ? 1e6 * cpu / samples : 0.0) << " us per sample)";
    if (!r.runs.empty() && i < r.runs.front().has_health.size() && r.runs.front().has_health[i]) {
      int flagged = 0, flagged_safe = 0, safe = 0;
      for (const DangerRun& x : r.runs) {
        const bool is_safe = x.truth.label == EventClass::safe;
        safe += is_safe ? 1 : 0;
        if (i < x.unhealthy_samples.size() && x.unhealthy_samples[i] > 0) ++flagged, flagged_safe += is_safe ? 1 : 0;
      }
      os << "; NIS over its bound (windowed, a diagnostic: docs/danger.md \"Filter health "
            "record\") after the arm time in "
         << flagged << " of " << r.runs.size() << " runs (" << flagged_safe << " of " << safe << " safe runs)";
    }
    os << "\n";
  }
  os << "\nWeights: Luenberger designs " << opt.weights << ", Kalman filters' Q and R " << opt.kalman_weights
     << " (docs/danger.md, \"Kalman filters beyond the linear tyre range\"). Warnings before " << opt.arm_time
     << " s ignored (observer convergence from the paper's initial estimate). Truth-state column: the same monitor on "
        "the plant's truth states, the clean IMU and the plant's own tyre loads, slips and camber, its steady-turn "
        "lean on the plant's crown radii (the best any estimator could do). Thresholds: "
     << opt.thresholds << "; event truth and monitor: docs/danger.md. " << r.runs.size() << " runs on " << r.jobs
     << " threads in " << r.wall_seconds << " s.\n";
  runs_table(os, r);
  os << "\n## Figures\n\n";
  for (const DangerRun& x : r.runs)
    if (!x.figure.empty()) os << "![" << x.scenario.name << "](" << x.figure << ")\n";
  return os.str();
}

}  // namespace moto::danger
