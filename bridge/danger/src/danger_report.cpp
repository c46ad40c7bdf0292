// report.md of the danger benchmark (danger_bench.hpp): summary table first, then the musts,
// every run, the figures.
#include <sstream>

#include "danger_internal.hpp"
#include "moto/estimator/units.hpp"

namespace moto::danger {

namespace {

std::string ms(double s) { return s < 0.0 ? "-" : std::to_string(static_cast<long>(s * 1000.0 + 0.5)); }

std::string class_cells(const ClassStats& s) {
  std::ostringstream os;
  os << s.detected << "/" << s.runs << " | " << ms(s.lead_median) << " / " << ms(s.lead_min) << " | " << s.wrong_class;
  return os.str();
}

std::string safe_cells(const ClassStats& s) {
  std::ostringstream os;
  os.precision(3);
  os << s.false_warnings << " (" << s.runs_with_warning << "/" << s.runs << " runs) | "
     << (s.hours > 0.0 ? s.false_warnings / s.hours : 0.0) << " | " << s.hours * 60.0;
  return os.str();
}

void summary(std::ostream& os, const DangerResult& r) {
  os << "## Summary\n\n"
     << "Dangerous runs: detected with the correct class / runs, lead time (impact minus the first correct warning) "
        "median / minimum [ms], runs with a wrong-class warning before the impact.\n\n"
     << "| class | split | estimate: detected | lead med / min [ms] | wrong class | truth states: detected | lead med / "
        "min [ms] | wrong class |\n|---|---|---|---|---|---|---|---|\n";
  for (EventClass c : {EventClass::lowside, EventClass::highside, EventClass::fall})
    for (bool h : {false, true})
      os << "| " << to_string(c) << " | " << (h ? "held-out" : "tuning") << " | "
         << class_cells(class_stats(r, c, h, false)) << " | " << class_cells(class_stats(r, c, h, true)) << " |\n";
  os << "\nSafe runs: warnings raised (runs with one), false-alarm rate [1/h] and riding time [min].\n\n"
     << "| split | estimate: false warnings | rate [1/h] | riding [min] | truth states: false warnings | rate [1/h] | "
        "riding [min] |\n|---|---|---|---|---|---|---|\n";
  for (bool h : {false, true})
    os << "| " << (h ? "held-out" : "tuning") << " | " << safe_cells(class_stats(r, EventClass::safe, h, false)) << " | "
       << safe_cells(class_stats(r, EventClass::safe, h, true)) << " |\n";
}

void musts(std::ostream& os, const DangerResult& r) {
  bool all = true;
  double lmin = 1e9;
  std::vector<double> leads;
  for (EventClass c : {EventClass::lowside, EventClass::highside, EventClass::fall}) {
    const ClassStats s = class_stats(r, c, true, false);
    all = all && s.detected == s.runs && s.wrong_class == 0;
  }
  for (const DangerRun& x : r.runs)
    if (x.scenario.danger.held_out && x.truth.label != EventClass::safe && x.estimated.detected) {
      leads.push_back(x.estimated.lead);
      lmin = std::min(lmin, x.estimated.lead);
    }
  std::sort(leads.begin(), leads.end());
  const double med = leads.empty() ? -1.0 : (leads.size() % 2 ? leads[leads.size() / 2]
                                                                : 0.5 * (leads[leads.size() / 2 - 1] + leads[leads.size() / 2]));
  int fw = 0;
  for (const DangerRun& x : r.runs)
    if (x.truth.label == EventClass::safe) fw += x.estimated.onsets;
  os << "\n## Musts (estimate column)\n\n"
     << "- held-out dangerous runs all detected and correctly classed: " << (all ? "yes" : "NO") << "\n"
     << "- held-out lead time: minimum " << ms(leads.empty() ? -1.0 : lmin) << " ms (must >= 150), median " << ms(med)
     << " ms (must >= 300)\n"
     << "- false warnings on all safe runs: " << fw << " (must 0)\n";
}

void runs_table(std::ostream& os, const DangerResult& r) {
  os << "\n## Runs\n\n| scenario | split | expected | truth label | impact [s] | saturation | estimate: first warning "
        "[s] / class / lead [ms] | truth states: first warning [s] / class / lead [ms] |\n|---|---|---|---|---|---|---|---|\n";
  static const char* kNames[] = {"lowside", "highside", "fall"};
  auto cell = [](const Detection& d) {
    std::ostringstream c;
    c.precision(4);
    if (d.first_class < 0) return std::string("none");
    c << d.first_warning << " / " << kNames[d.first_class] << " / " << ms(d.lead) << (d.wrong_class ? " (wrong class)" : "");
    return c.str();
  };
  for (const DangerRun& x : r.runs) {
    std::ostringstream sat;
    sat.precision(4);
    if (x.truth.saturated_tyre >= 0) sat << (x.truth.saturated_tyre == 0 ? "front" : "rear") << " at " << x.truth.t_saturation << " s";
    else sat << "-";
    os << "| " << x.scenario.name << " | " << (x.scenario.danger.held_out ? "held-out" : "tuning") << " | "
       << x.scenario.danger.expect << " | " << to_string(x.truth.label) << " | "
       << (x.truth.t_impact < 0.0 ? std::string("-") : std::to_string(x.truth.t_impact)) << " | " << sat.str() << " | "
       << cell(x.estimated) << " | " << cell(x.ideal) << " |\n";
  }
}

}  // namespace

std::string danger_report(const DangerResult& r, const DangerOptions& opt) {
  std::ostringstream os;
  os << "# moto danger\n\n";
  summary(os, r);
  musts(os, r);
  os << "\nEstimate column: " << r.observer << "; warnings before " << opt.arm_time
     << " s ignored (observer convergence from the paper's initial estimate). Truth-state column: the same monitor on "
        "the plant's truth states and the clean IMU (the best any estimator could do). Thresholds: "
     << opt.thresholds << "; event truth and monitor: docs/danger.md. " << r.runs.size() << " runs on " << r.jobs
     << " threads in " << r.wall_seconds << " s.\n";
  runs_table(os, r);
  os << "\n## Figures\n\n";
  for (const DangerRun& x : r.runs)
    if (!x.figure.empty()) os << "![" << x.scenario.name << "](" << x.figure << ")\n";
  return os.str();
}

}  // namespace moto::danger
