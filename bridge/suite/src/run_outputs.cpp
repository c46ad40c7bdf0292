#include "run_outputs.hpp"

#include <ostream>
#include <vector>

#include "moto/io/atomic_file.hpp"
#include "moto/io/number_format.hpp"

namespace moto::suite {

void write_estimate_csv(const std::string& path, const runs::RunRecord& rec, const bridge::EstimationResult& r) {
  io::write_file_atomic(path, [&](std::ostream& os) {
    os << "time [s]";
    for (int i = 0; i < ix::n; ++i) os << ',' << kStateNames[i] << " [" << kStateUnits[i] << ']';
    for (int i = 0; i < ix::n; ++i) os << ",e_" << kStateNames[i] << " [" << kStateUnits[i] << ']';
    os << '\n';
    for (std::size_t k = 0; k < r.t.size(); ++k) {
      os << io::format_number(r.t[k]);
      for (int i = 0; i < ix::n; ++i) os << ',' << io::format_number(r.X_hat[k](i));
      for (int i = 0; i < ix::n; ++i) os << ',' << io::format_number(r.X_hat[k](i) - rec.samples[k].Z(i));
      os << '\n';
    }
  });
}

nlohmann::json metrics_json(const RunSummary& s) {
  nlohmann::json j;
  j["scenario"] = s.scenario;
  j["plant"] = s.plant;
  j["observer"] = s.observer;
  j["setting"] = to_string(s.setting);
  j["plant_status"] = to_string(s.plant_status.status);
  j["plant_status_message"] = s.plant_status.message;
  j["final_window_s"] = s.final_window;
  if (s.has_nees) {
    j["nees_inside_95"] = s.nees_inside;
    j["nees_mean"] = s.nees_mean;
  }
  nlohmann::json st = nlohmann::json::object();
  for (int i = 0; i < ix::n; ++i) {
    const bridge::ErrorMetrics& m = s.metrics[i];
    st[kStateNames[i]] = {{"unit", kStateUnits[i]},
                          {"static_error", m.static_error},
                          {"rmse", m.rmse},
                          {"peak_error", m.peak_error},
                          {"static_error_rel", m.static_error_rel},
                          {"rmse_rel", m.rmse_rel},
                          {"peak_error_rel", m.peak_error_rel},
                          {"scale", m.scale},
                          {"static_estimate", s.static_estimate(i)},
                          {"static_truth", s.static_truth(i)}};
  }
  j["states"] = st;
  // Normal loads (docs/observer.md sec. 12): estimate - plant truth; relative to the truth's static value.
  nlohmann::json loads = nlohmann::json::object();
  const char* load_names[2] = {"F_fz", "F_rz"};
  for (int w = 0; w < 2; ++w)
    loads[load_names[w]] = {{"unit", "N"},
                            {"static_error", s.load_static_error(w)},
                            {"static_truth", s.load_static_truth(w)},
                            {"static_error_rel", s.load_static_truth(w) != 0.0 ? s.load_static_error(w) / s.load_static_truth(w) : 0.0},
                            {"rmse", s.load_rmse(w)}};
  j["normal_loads"] = loads;
  if (s.static_disturbances.size() > 0)
    j["static_disturbances"] = std::vector<double>(s.static_disturbances.data(),
                                                   s.static_disturbances.data() + s.static_disturbances.size());
  if (s.adaptation.alarms >= 0)  // the opt-in adaptive process noise (docs/observer.md sec. 11.2)
    j["adaptation"] = {{"alarms", s.adaptation.alarms},
                       {"resets", s.adaptation.resets},  // all; by cause below (RunSummary::Adaptation)
                       {"nis_resets", s.adaptation.resets - s.adaptation.input_resets},
                       {"input_resets", s.adaptation.input_resets},
                       {"last_alarm_s", s.adaptation.last_alarm},
                       {"final_window_at_floor", s.adaptation.final_window_at_floor}};
  nlohmann::json inputs = nlohmann::json::object();  // which file each input of the run's observer was (InputFile)
  for (const InputFile& f : s.inputs) inputs[f.key] = {{"file", f.file}, {"fnv1a64", f.fnv1a64}};
  j["inputs"] = inputs;
  if (s.plant_rolling_resistance)  // the plant's f_r override, the observers' model keeping the file's (SuiteOptions)
    j["plant_rolling_resistance"] = *s.plant_rolling_resistance;
  if (s.resistance_prior.given)  // the observer's rolling-resistance prior, where it acted (docs/observer.md sec. 11.7)
    j["resistance_prior"] = {{"rolling_resistance", s.resistance_prior.value},
                             {"range", {s.resistance_prior.low, s.resistance_prior.high}},
                             {"plant_rolling_resistance", {s.resistance_prior.plant_front, s.resistance_prior.plant_rear}}};
  if (s.claim.evaluated) {  // the scenario's paper claim on this run (report_claims.cpp)
    std::vector<std::string> states;
    for (const int i : s.claim.states) states.push_back(kStateNames[i]);
    j["claim"] = {{"met", s.claim.met},       {"figure", s.claim.figure}, {"unit", s.claim.unit},
                  {"detail", s.claim.detail}, {"states", states}};
  }
  return j;
}

void write_json(const std::string& path, const nlohmann::json& j) {
  io::write_file_atomic(path, [&](std::ostream& os) { os << j.dump(2) << '\n'; });
}

}  // namespace moto::suite
