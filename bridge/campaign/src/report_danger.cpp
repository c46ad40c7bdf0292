// "## Danger warnings" of a campaign report (src/report_data.hpp, docs/campaigns.md "Danger
// campaigns"): per setting, over the draws of the danger scenarios, the detection rate of the
// dangerous runs and the lead-time distribution (median, 5th percentile, worst), and the false
// warnings of the safe runs. Which runs are dangerous is the event truth of each draw's plant run
// (bridge/danger, event_truth), not the scenario file's expectation: a drawn speed or friction can
// turn a planned lowside into a safe run and the other way round.
#include <algorithm>
#include <cstdio>
#include <map>
#include <ostream>

#include "moto/campaign/statistics.hpp"
#include "report_data.hpp"

namespace moto::campaign::detail {

namespace {

/// One setting's danger scoring over a set of runs.
struct Tally {
  int dangerous = 0, detected = 0, wrong_class = 0;
  std::vector<double> leads;  ///< [s] lead times of the detected dangerous runs
  int safe = 0, safe_warned = 0, safe_onsets = 0;
  double safe_hours = 0.0;    ///< [h] riding time of the safe runs
  int unexpected = 0;         ///< runs whose truth differs from the file's [danger] expect
};

void add(Tally& t, const nlohmann::json& run) {
  const nlohmann::json& tr = run["danger"];
  const nlohmann::json& d = run["detection"];
  if (tr["label"] != tr["expect"]) ++t.unexpected;
  if (tr["label"] == "safe") {
    ++t.safe;
    t.safe_warned += d["first_warning"].get<double>() >= 0.0 ? 1 : 0;
    t.safe_onsets += d["onsets"].get<int>();
    t.safe_hours += tr["riding_time"].get<double>() / 3600.0;
    return;
  }
  ++t.dangerous;
  t.wrong_class += d["wrong_class"].get<bool>() ? 1 : 0;
  if (d["detected"].get<bool>()) {
    ++t.detected;
    t.leads.push_back(d["lead"]);
  }
}

std::string g3(double x) {
  char b[32];
  std::snprintf(b, sizeof b, "%.3g", x);
  return b;
}
std::string rate(int k, int n) { return n == 0 ? "-" : std::to_string(k) + "/" + std::to_string(n) + " (" + g3(100.0 * k / n) + " %)"; }

void row(std::ostream& md, const std::string& what, const std::string& setting, Tally t) {
  std::sort(t.leads.begin(), t.leads.end());
  const bool any = !t.leads.empty();
  md << "| " << what << " | " << setting << " | " << rate(t.detected, t.dangerous) << " | "
     << (any ? g3(quantile(t.leads, 0.5)) : "-") << " | " << (any ? g3(quantile(t.leads, 0.05)) : "-") << " | "
     << (any ? g3(t.leads.front()) : "-") << " | " << t.wrong_class << " | " << rate(t.safe_warned, t.safe) << " | "
     << (t.safe_hours > 0.0 ? g3(t.safe_onsets / t.safe_hours) : "-") << " | " << t.unexpected << " |\n";
}

}  // namespace

void danger_section(std::ostream& md, const Merged& m) {
  std::map<std::string, Tally> all;                                   // key: setting
  std::map<std::pair<std::string, std::string>, Tally> per_scenario;  // key: scenario, setting
  std::vector<std::string> scenarios;
  for (const nlohmann::json& d : m.draws)
    for (const nlohmann::json& r : d["runs"]) {
      if (!r.contains("detection")) continue;  // not a danger scenario, or the run failed
      add(all[r["setting"]], r);
      add(per_scenario[{r["scenario"], r["setting"]}], r);
      if (std::find(scenarios.begin(), scenarios.end(), r["scenario"]) == scenarios.end()) scenarios.push_back(r["scenario"]);
    }
  if (all.empty()) return;
  md << "\n## Danger warnings\n\nThe danger monitor (docs/danger.md) on each setting's estimates and noisy IMU, "
        "judged against the event truth of each draw's plant run (bridge/danger: event_truth, judge; warnings in "
        "the first second ignored). Dangerous runs: detected = a warning of the true class before the impact, "
        "lead = impact time - first such warning [s] over the detected runs (median, 5th percentile, worst = "
        "shortest), wrong = runs with a warning of another class. Safe runs: warned = runs with any warning, "
        "onsets per hour of safe riding. unexpected = runs whose truth is not the file's `expect`.\n\n"
        "| scenarios | setting | detected | lead median | lead p5 | lead worst | wrong | safe runs warned | "
        "warnings / h | unexpected |\n|---|---|---|---|---|---|---|---|---|---|\n";
  const std::vector<std::string>& settings = m.manifest["settings"];
  for (const std::string& se : settings)
    if (all.count(se)) row(md, "all", se, all[se]);
  for (const std::string& sc : scenarios)
    for (const std::string& se : settings)
      if (per_scenario.count({sc, se})) row(md, sc, se, per_scenario[{sc, se}]);
}

}  // namespace moto::campaign::detail
