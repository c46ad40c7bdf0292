// The per-scenario tables of both suite reports. See report_tables.hpp.
#include "report_tables.hpp"

#include <algorithm>
#include <ostream>

#include "moto/estimator/state.hpp"
#include "run_outputs.hpp"
#include "suite_internal.hpp"

namespace moto::suite {

std::vector<RunColumn> state_columns(const std::vector<int>& states, const std::vector<StateFigure>& figures) {
  std::vector<RunColumn> out;
  for (const int i : states) {
    const bridge::DisplayUnit& u = bridge::display_unit(i);
    for (const StateFigure& f : figures)
      out.push_back({std::string(kStateNames[i]) + ' ' + f.label + " [" + u.unit + ']',
                     [i, u = &u, cell = f.cell](const RunSummary& r) { return cell(r.metrics[i], *u); }});
  }
  return out;
}

void run_table(std::ostream& md, const std::vector<RunSummary>& runs, const char* setting_header,
               const std::vector<RunColumn>& columns) {
  md << "| plant | " << setting_header << " |";
  for (const RunColumn& c : columns) md << ' ' << c.header << " |";
  md << "\n|---|---|";
  for (std::size_t k = 0; k < columns.size(); ++k) md << "---|";
  md << "\n";
  for (const RunSummary& r : runs) {
    md << "| " << r.plant << " | " << to_string(r.setting) << " |";
    for (const RunColumn& c : columns) md << ' ' << c.cell(r) << " |";
    md << "\n";
  }
  md << "\n";
}

std::string value_with_si(double v, double scale, const bridge::DisplayUnit& u) {
  const std::string cell = num_floored(v, scale, u.factor);
  if (cell == kBelowFloor || std::string(u.unit) != "km/h") return cell;
  return cell + " (" + num(v) + " m/s)";  // v in SI: m/s
}

namespace {

/// The key path of a top-level metrics.json entry as the pointer line names it: `key` (a number,
/// string or array), `key.{a, b}` (an object of values), `key.{a, b}.{c, d}` (an object of objects
/// with the keys of its first), `states.<state>.{c, d}` (the 14 states, one object each).
std::string key_path(const std::string& key, const nlohmann::json& v) {
  const auto names = [](const nlohmann::json& o) {
    std::string out;
    for (const auto& [k, x] : o.items()) out += (out.empty() ? "" : ", ") + k;
    return "{" + out + "}";
  };
  if (!v.is_object() || v.empty()) return key;
  if (!v.begin()->is_object()) return key + "." + names(v);
  // The states: all 14 in every run; the inputs: the keys of the run's observer's files (settings.cpp).
  const std::string each = key == "states" ? "<state>" : key == "inputs" ? "<input>" : names(v);
  return key + "." + each + "." + names(*v.begin());
}

/// " (plant / setting, ...)" of the runs whose entry has `key`, by setting when every run of those
/// settings has it; empty when every run has it.
std::string runs_with(const std::vector<RunSummary>& runs, const std::vector<nlohmann::json>& entries,
                      const std::string& key) {
  std::vector<std::string> settings, pairs;
  bool by_setting = true;
  for (std::size_t k = 0; k < runs.size(); ++k) {
    const std::string s = to_string(runs[k].setting);
    const bool has = entries[k].contains(key);
    if (has) pairs.push_back(runs[k].plant + " / " + s);
    if (has && std::find(settings.begin(), settings.end(), s) == settings.end()) settings.push_back(s);
  }
  if (pairs.size() == runs.size()) return "";
  for (std::size_t k = 0; k < runs.size(); ++k)
    if (!entries[k].contains(key) &&
        std::find(settings.begin(), settings.end(), to_string(runs[k].setting)) != settings.end())
      by_setting = false;
  const std::vector<std::string>& list = by_setting ? settings : pairs;
  std::string out;
  for (const std::string& x : list) out += (out.empty() ? "" : ", ") + x;
  return std::string(" (") + (by_setting ? "settings " : "runs ") + out + " only)";
}

}  // namespace

void metrics_pointer(std::ostream& md, const ScenarioOutcome& so, const std::string& lead) {
  std::vector<nlohmann::json> entries;
  for (const RunSummary& r : so.runs) entries.push_back(metrics_json(r));
  std::vector<std::string> keys;  // union of the top-level keys, in the order of their first run
  for (const nlohmann::json& j : entries)
    for (const auto& [k, v] : j.items())
      if (std::find(keys.begin(), keys.end(), k) == keys.end()) keys.push_back(k);
  md << lead << " All numbers of this scenario: `" << so.scenario.name
     << "/metrics.json` (SI units), one object per run with the keys";
  for (std::size_t n = 0; n < keys.size(); ++n) {
    const auto j = std::find_if(entries.begin(), entries.end(), [&](const nlohmann::json& x) { return x.contains(keys[n]); });
    md << (n == 0 ? " " : n + 1 == keys.size() ? " and " : ", ") << '`' << key_path(keys[n], (*j)[keys[n]]) << '`';
    if (keys[n] == "states") md << " (all " << (*j)["states"].size() << " states)";
    md << runs_with(so.runs, entries, keys[n]);
  }
  md << ".\n\n";
}

}  // namespace moto::suite
