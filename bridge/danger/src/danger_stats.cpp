// Per-class statistics and summary.json of the danger benchmark (danger_internal.hpp).
#include <algorithm>

#include <nlohmann/json.hpp>

#include "danger_internal.hpp"
#include "moto/io/atomic_file.hpp"

namespace moto::danger {

ClassStats class_stats(const DangerResult& r, EventClass cls, bool held_out, bool ideal) {
  ClassStats s;
  std::vector<double> leads;
  for (const DangerRun& x : r.runs) {
    if (x.truth.label != cls || x.scenario.danger.held_out != held_out) continue;
    const Detection& d = ideal ? x.ideal : x.estimated;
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
  for (const DangerRun& x : r.runs)
    runs.push_back({{"scenario", x.scenario.name}, {"expect", x.scenario.danger.expect},
                    {"split", x.scenario.danger.held_out ? "held_out" : "tuning"},
                    {"label", to_string(x.truth.label)}, {"t_impact_s", x.truth.t_impact},
                    {"riding_time_s", x.riding_time}, {"estimate", detection_json(x.estimated)},
                    {"truth_states", detection_json(x.ideal)}});
  const nlohmann::json j = {{"observer", r.observer}, {"runs", runs}};  // no timing: deterministic
  io::write_file_atomic(path, [&](std::ostream& os) { os << j.dump(2) << "\n"; });
}

}  // namespace moto::danger
