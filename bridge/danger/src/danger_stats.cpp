// Per-class statistics and summary.json of the danger benchmark (danger_internal.hpp).
#include <algorithm>
#include <stdexcept>
#include <string>

#include <nlohmann/json.hpp>

#include "danger_internal.hpp"
#include "moto/estimator/units.hpp"
#include "moto/io/atomic_file.hpp"

namespace moto::danger {

double median_of(std::vector<double> v) {
  if (v.empty()) return -1.0;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

ClassStats class_stats(const DangerResult& r, EventClass cls, bool held_out, int pass) {
  ClassStats s;
  std::vector<double> leads, bounds;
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
    if (x.lead_bound >= 0.0) bounds.push_back(x.lead_bound);
    if (d.detected) {
      ++s.detected;
      leads.push_back(d.lead);
    }
    s.wrong_class += d.wrong_class;
  }
  s.lead_median = median_of(leads);
  s.lead_min = leads.empty() ? -1.0 : *std::min_element(leads.begin(), leads.end());
  s.bound_median = median_of(bounds);
  s.bound_min = bounds.empty() ? -1.0 : *std::min_element(bounds.begin(), bounds.end());
  return s;
}

namespace {
nlohmann::json detection_json(const Detection& d) {
  return {{"detected", d.detected},       {"lead_s", d.lead},   {"first_warning_s", d.first_warning},
          {"first_class", d.first_class}, {"wrong_class", d.wrong_class}, {"onsets", d.onsets},
          {"early", d.early},             {"first_early_s", d.first_early}};
}
/// A time [s] that is absent when negative: null in the JSON.
nlohmann::json or_null(double s) { return s < 0.0 ? nlohmann::json(nullptr) : nlohmann::json(s); }

/// No detection beats the physical lead bound (monitor_pass.hpp, Detection: judged from the cause onset).
void check_bound(const DangerRun& x, const Detection& d, const std::string& pass) {
  if (x.lead_bound >= 0.0 && d.detected && d.lead > x.lead_bound)
    throw std::logic_error("danger summary: " + x.scenario.name + ", pass " + pass + ": lead " + std::to_string(d.lead) +
                           " s beyond the physical lead bound " + std::to_string(x.lead_bound) + " s");
}
}  // namespace

void write_summary_json(const std::string& path, const DangerResult& r) {
  nlohmann::json runs = nlohmann::json::array();
  for (const DangerRun& x : r.runs) {
    for (std::size_t i = 0; i < r.observer_names.size(); ++i) check_bound(x, x.estimated[i], r.observer_names[i]);
    check_bound(x, x.ideal, "truth");
    nlohmann::json est = nlohmann::json::object();
    for (std::size_t i = 0; i < r.observer_names.size(); ++i) {
      nlohmann::json d = detection_json(x.estimated[i]);
      d["t_failure_s"] = x.t_failure[i];  // when the observer threw or went non-finite (< 0: never)
      d["lean_error_max_deg"] = x.lean_error_max[i] / units::kDeg;
      if (i < x.has_health.size() && x.has_health[i]) {  // Kalman filters: the health flag after the arm time (nis_health.hpp)
        d["unhealthy_samples"] = x.unhealthy_samples[i];
        d["t_unhealthy_s"] = x.t_unhealthy[i];
      }
      est[r.observer_names[i]] = d;
    }
    nlohmann::json inputs = nlohmann::json::object();  // which file the scenario and vehicle were (suite::InputFile)
    for (const suite::InputFile& f : x.inputs) inputs[f.key] = {{"file", f.file}, {"fnv1a64", f.fnv1a64}};
    runs.push_back({{"scenario", x.scenario.name}, {"expect", x.scenario.danger.expect},
                    {"split", x.scenario.danger.held_out ? "held_out" : "tuning"},
                    {"label", to_string(x.truth.label)}, {"t_impact_s", x.truth.t_impact},
                    {"t_cause_s", or_null(x.t_cause)}, {"lead_bound_s", or_null(x.lead_bound)},
                    {"t_saturation_s", or_null(x.truth.t_saturation)}, {"saturated_tyre", x.truth.saturated_tyre},
                    {"cause_after_impact", x.cause_after_impact},
                    {"riding_time_s", x.riding_time}, {"estimates", est}, {"truth_states", detection_json(x.ideal)},
                    {"inputs", inputs}});
  }
  nlohmann::json obs = nlohmann::json::array();
  for (std::size_t i = 0; i < r.observer_names.size(); ++i)
    obs.push_back({{"name", r.observer_names[i]}, {"description", r.observers[i]}});
  const nlohmann::json j = {{"observers", obs}, {"runs", runs}};  // no timing: deterministic
  io::write_file_atomic(path, [&](std::ostream& os) { os << j.dump(2) << "\n"; });
}

}  // namespace moto::danger
