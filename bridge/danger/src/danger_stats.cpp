// Per-class statistics and summary.json of the danger benchmark (danger_internal.hpp).
#include <algorithm>

#include <nlohmann/json.hpp>

#include "danger_internal.hpp"
#include "moto/estimator/units.hpp"
#include "moto/io/atomic_file.hpp"

namespace moto::danger {

ClassStats class_stats(const DangerResult& r, EventClass cls, bool held_out, int pass) {
  ClassStats s;
  std::vector<double> leads;
  for (const DangerRun& x : r.runs) {
    if (x.truth.label != cls || x.scenario.danger.held_out != held_out) continue;
    const Detection& d = pass == kTruthPass ? x.ideal : x.estimated.at(static_cast<std::size_t>(pass));
    ++s.runs;
    if (cls == EventClass::safe) {
      s.false_warnings += d.onsets;
      s.runs_with_warning += d.onsets > 0;
      s.hours += x.riding_time / 3600.0;
      continue;
    }
    if (d.detected) {
      ++s.detected;
      leads.push_back(d.lead);
    }
    s.wrong_class += d.wrong_class;
  }
  if (!leads.empty()) {
    std::sort(leads.begin(), leads.end());
    const std::size_t n = leads.size();
    s.lead_median = n % 2 ? leads[n / 2] : 0.5 * (leads[n / 2 - 1] + leads[n / 2]);
    s.lead_min = leads.front();
  }
  return s;
}

namespace {
nlohmann::json detection_json(const Detection& d) {
  return {{"detected", d.detected}, {"lead_s", d.lead}, {"first_warning_s", d.first_warning},
          {"first_class", d.first_class}, {"wrong_class", d.wrong_class}, {"onsets", d.onsets}};
}
}  // namespace

void write_summary_json(const std::string& path, const DangerResult& r) {
  nlohmann::json runs = nlohmann::json::array();
  for (const DangerRun& x : r.runs) {
    nlohmann::json est = nlohmann::json::object();
    for (std::size_t i = 0; i < r.observer_names.size(); ++i) {
      nlohmann::json d = detection_json(x.estimated[i]);
      d["t_failure_s"] = x.t_failure[i];  // when the observer threw or went non-finite (< 0: never)
      d["lean_error_max_deg"] = x.lean_error_max[i] / units::kDeg;
      est[r.observer_names[i]] = d;
    }
    runs.push_back({{"scenario", x.scenario.name}, {"expect", x.scenario.danger.expect},
                    {"split", x.scenario.danger.held_out ? "held_out" : "tuning"},
                    {"label", to_string(x.truth.label)}, {"t_impact_s", x.truth.t_impact},
                    {"riding_time_s", x.riding_time}, {"estimates", est}, {"truth_states", detection_json(x.ideal)}});
  }
  nlohmann::json obs = nlohmann::json::array();
  for (std::size_t i = 0; i < r.observer_names.size(); ++i)
    obs.push_back({{"name", r.observer_names[i]}, {"description", r.observers[i]}});
  const nlohmann::json j = {{"observers", obs}, {"runs", runs}};  // no timing: deterministic
  io::write_file_atomic(path, [&](std::ostream& os) { os << j.dump(2) << "\n"; });
}

}  // namespace moto::danger
