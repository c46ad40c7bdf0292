// Readers of the suite reports' Markdown tables for the suite tests (tests/bridge/paper_suite_test.cpp):
// sections, tables and their cells, and the check of a per-scenario table's state cells against
// the scenario's metrics.json (docs/paper_suite.md, "Per-scenario tables" and "Numbers").
#pragma once

#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "moto/bridge/display_units.hpp"
#include "moto/estimator/state.hpp"

namespace moto::test {

/// The cells of a markdown table row "| a | b |" (trimmed of the spaces around them, which pad the
/// claims summary's columns to line up).
inline std::vector<std::string> cells(const std::string& row) {
  std::vector<std::string> out;
  std::istringstream in(row.substr(1));
  for (std::string c; std::getline(in, c, '|');) {
    const auto b = c.find_first_not_of(' '), e = c.find_last_not_of(' ');
    out.push_back(b == std::string::npos ? "" : c.substr(b, e - b + 1));
  }
  return out;
}

/// The section of `scenario` in a report: from its "## " heading to the next one.
inline std::string section(const std::string& report, const std::string& scenario) {
  const auto sec = report.find("## " + scenario + "\n");
  BOOST_REQUIRE_MESSAGE(sec != std::string::npos, "no section " << scenario);
  return report.substr(sec, report.find("\n## ", sec + 1) - sec);
}

/// The rows (cells) of the first table of `text` whose header starts with `head`, header first,
/// separator dropped.
inline std::vector<std::vector<std::string>> table_of(const std::string& text, const std::string& head) {
  const auto pos = text.find("\n" + head);
  BOOST_REQUIRE_MESSAGE(pos != std::string::npos, "no table " << head);
  std::istringstream in(text.substr(pos + 1));
  std::vector<std::vector<std::string>> rows;
  for (std::string line; std::getline(in, line) && line.rfind("|", 0) == 0;)
    if (line.rfind("|---", 0) != 0) rows.push_back(cells(line));
  return rows;
}

/// The entry of plant / setting in a scenario's metrics.json.
inline const nlohmann::json& run_of(const nlohmann::json& all, const std::string& plant, const std::string& setting) {
  const auto m = std::find_if(all.begin(), all.end(), [&](const nlohmann::json& j) {
    return j["plant"].get<std::string>() == plant && j["setting"].get<std::string>() == setting;
  });
  BOOST_REQUIRE_MESSAGE(m != all.end(), plant << " / " << setting);
  return *m;
}

/// "%.3g", the report's 3 significant digits.
inline std::string g3(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.3g", v);
  return buf;
}

/// The states of a per-scenario table, from its column headers "<state> <figure> [<unit>]" (in
/// column order, each once); every header's unit must be the state's display unit and every state
/// must carry every figure of `figures`.
inline std::vector<std::string> table_states(const std::vector<std::string>& head, const std::vector<std::string>& figures) {
  std::vector<std::string> states;
  for (const std::string& h : head)
    for (int i = 0; i < ix::n; ++i)
      if (h.rfind(std::string(kStateNames[i]) + ' ', 0) == 0 && h.find(" change [%]") == std::string::npos) {
        // (the rider-mass tables' "<state> change [%]" columns repeat the states: not error figures)
        BOOST_CHECK_MESSAGE(h.substr(h.find('[')) == std::string("[") + bridge::display_unit(i).unit + "]", h);
        if (states.empty() || states.back() != kStateNames[i]) states.push_back(kStateNames[i]);
      }
  for (const std::string& st : states)
    for (const std::string& f : figures)
      BOOST_CHECK_MESSAGE(std::count_if(head.begin(), head.end(),
                                        [&](const std::string& h) { return h.rfind(st + ' ' + f + " [", 0) == 0; }) == 1,
                          st << " " << f);
  return states;
}

/// The state cells of a per-scenario table against metrics.json (SI): a cell is "< 1e-9" exactly
/// when |figure| < 1e-9 of the state's scale (the numerical floor, bridge/suite/src/suite_internal.hpp,
/// docs/paper_suite.md "Numbers"); otherwise its leading number is the figure in the display unit,
/// a speed in km/h also carries its value in m/s (every figure), and the figures of `rel_figures` carry the
/// relative figure in per cent exactly for speeds, wheel spins and forces (not angles and angular
/// rates). Values within 5e-3 relative: the rounding of "%.3g" is at most 5e-3. Returns the
/// number of floored cells.
inline int check_state_cells(const std::vector<std::vector<std::string>>& table, const nlohmann::json& all,
                      const std::vector<std::string>& rel_figures) {
  const std::vector<std::string>& head = table.front();
  BOOST_CHECK_EQUAL(table.size(), 1 + all.size());  // a row per run
  int floored = 0;
  for (std::size_t row = 1; row < table.size(); ++row) {
    const std::vector<std::string>& c = table[row];
    BOOST_REQUIRE_EQUAL(c.size(), head.size());
    const nlohmann::json& m = run_of(all, c[0], c[1]);
    for (std::size_t k = 2; k < c.size(); ++k)
      for (int i = 0; i < ix::n; ++i) {
        const std::string name = kStateNames[i];
        if (head[k].rfind(name + ' ', 0) != 0 || head[k].find(" change [%]") != std::string::npos) continue;
        const std::string figure = head[k].substr(name.size() + 1, head[k].find(" [") - name.size() - 1);
        const std::string key = figure == "static" ? "static_error" : figure == "RMSE" ? "rmse" : "peak_error";
        const nlohmann::json& st = m["states"][name];
        const double v = st[key].get<double>(), scale = st["scale"].get<double>();
        const bridge::DisplayUnit& u = bridge::display_unit(i);
        const bool below = std::abs(v) < 1e-9 * scale;
        BOOST_CHECK_MESSAGE(below == (c[k] == "< 1e-9"), name << " " << figure << " " << c[0] << "/" << c[1] << ": " << c[k] << " vs " << v);
        floored += below ? 1 : 0;
        if (below) continue;
        BOOST_CHECK_CLOSE_FRACTION(std::stod(c[k]), v * u.factor, 5e-3);
        const bool angle = std::string(u.unit) == "deg" || std::string(u.unit) == "deg/s";
        const bool rel = !angle && std::find(rel_figures.begin(), rel_figures.end(), figure) != rel_figures.end();
        BOOST_CHECK_MESSAGE(rel == (c[k].find(" %)") != std::string::npos), name << " " << figure << ": " << c[k]);
        if (rel) {
          const auto p = c[k].find_last_of("(,");  // "x (z %)" or "x (y m/s, z %)"
          BOOST_CHECK_CLOSE_FRACTION(std::stod(c[k].substr(p + 1)), 100.0 * st[key + "_rel"].get<double>(), 5e-3);
        }
        if (std::string(u.unit) == "km/h") {  // "x (y m/s, z %)" or "x (y m/s)": y is v in SI
          BOOST_REQUIRE_MESSAGE(c[k].find(rel ? " m/s, " : " m/s)") != std::string::npos, name << " " << figure << ": " << c[k]);
          BOOST_CHECK_CLOSE_FRACTION(std::stod(c[k].substr(c[k].find('(') + 1)), v, 5e-3);
        }
      }
  }
  return floored;
}

/// The names of a key path segment of the metrics pointer line: "{a, b}" -> a, b; "name" -> name.
inline std::vector<std::string> segment_names(const std::string& seg) {
  if (seg.empty() || seg.front() != '{') return {seg};
  std::vector<std::string> out;
  std::istringstream in(seg.substr(1, seg.size() - 2));
  for (std::string n; std::getline(in, n, ',');) out.push_back(n.substr(n.find_first_not_of(' ')));
  return out;
}

/// Whether key path `segs` (from position k) names exactly what `v` holds: a "{a, b}" segment the
/// object's whole key set, "<state>" every one of the 14 states, "<input>" every key of a
/// non-empty object (the input files of the run's observer), a name an existing key.
inline bool path_holds(const nlohmann::json& v, const std::vector<std::string>& segs, std::size_t k) {
  if (k == segs.size()) return !v.is_object();
  if (!v.is_object()) return false;
  std::vector<std::string> names = segment_names(segs[k]), keys;
  for (const auto& [key, x] : v.items()) keys.push_back(key);
  if (segs[k] == "<input>") return !keys.empty() && std::all_of(keys.begin(), keys.end(), [&](const std::string& n) {
    return path_holds(v[n], segs, k + 1);
  });
  if (segs[k] == "<state>") names = keys;
  if (segs[k] == "<state>" && keys.size() != static_cast<std::size_t>(ix::n)) return false;
  if (segs[k].front() == '{' || segs[k] == "<state>") {
    std::vector<std::string> a = names, b = keys;
    std::sort(a.begin(), a.end());
    std::sort(b.begin(), b.end());
    if (a != b) return false;
  }
  for (const std::string& n : names)
    if (!v.contains(n) || !path_holds(v[n], segs, k + 1)) return false;
  return true;
}

/// The line of a scenario's section that points to its metrics.json names exactly the keys its
/// runs have (docs/paper_suite.md, "Outputs"): each `key.path` exists in the runs it is said to be
/// in ("(settings a, b only)", "(runs p / s only)", else every run) with exactly the sub-keys it
/// lists, is absent from the others, and every top-level key of every run is named.
inline void check_metrics_pointer(const std::string& sec, const std::string& scenario, const nlohmann::json& all) {
  const std::string lead = "All numbers of this scenario: `" + scenario + "/metrics.json`";
  const auto at = sec.find(lead);
  BOOST_REQUIRE_MESSAGE(at != std::string::npos, "no metrics.json line in " << scenario);
  const std::string line = sec.substr(at + lead.size(), sec.find('\n', at) - at - lead.size());
  std::vector<std::string> named;
  for (auto b = line.find('`'); b != std::string::npos; b = line.find('`', line.find('`', b + 1) + 1)) {
    const auto e = line.find('`', b + 1);
    const std::string path = line.substr(b + 1, e - b - 1);
    const std::string after = line.substr(e + 1, line.find('`', e + 1) - e - 1);  // qualifier up to the next key
    std::vector<std::string> segs;
    for (std::size_t p = 0, depth = 0, s0 = 0; p <= path.size(); ++p) {
      if (p < path.size() && path[p] == '{') ++depth;
      if (p < path.size() && path[p] == '}') --depth;
      if (p == path.size() || (path[p] == '.' && depth == 0)) segs.push_back(path.substr(s0, p - s0)), s0 = p + 1;
    }
    named.push_back(segs.front());
    const auto q = after.find(" only)");
    const std::string only = q == std::string::npos ? "" : after.substr(after.find('(') + 1, q - after.find('(') - 1);
    for (const auto& m : all) {
      const std::string setting = m["setting"].get<std::string>(), run = m["plant"].get<std::string>() + " / " + setting;
      const bool said = only.empty() || (only.rfind("settings ", 0) == 0 && (", " + only.substr(9) + ",").find(" " + setting + ",") != std::string::npos) ||
                        (only.rfind("runs ", 0) == 0 && (", " + only.substr(5) + ",").find(" " + run + ",") != std::string::npos);
      BOOST_CHECK_MESSAGE(m.contains(segs.front()) == said, scenario << " " << run << ": `" << path << "`" << after);
      if (said && m.contains(segs.front()))
        BOOST_CHECK_MESSAGE(path_holds(m, segs, 0) || (segs.size() == 1 && !m[segs.front()].is_object()),
                            scenario << " " << run << ": `" << path << "`");
    }
  }
  for (const auto& m : all)
    for (const auto& [key, v] : m.items())
      BOOST_CHECK_MESSAGE(std::find(named.begin(), named.end(), key) != named.end(), scenario << ": `" << key << "` not named");
}

/// The rider-mass claim's states of each run, computed from the two scenarios' metrics.json
/// (all: the scenario's, refs: the reference's; independently of report_claims.cpp): the state (but psi) of the largest |change of the static
/// estimate| / scale against the reference run and that of the largest change of the static
/// truth, each where the change is above the numerical floor (1e-9), once, in eq. (3e) order.
/// Key: "plant / setting".
using RunStates = std::map<std::string, std::vector<std::string>>;
inline RunStates rider_mass_states(const nlohmann::json& all, const nlohmann::json& refs) {
  RunStates states;
  for (const auto& m : all) {
    const nlohmann::json& r = run_of(refs, m["plant"].get<std::string>(), m["setting"].get<std::string>());
    std::vector<bool> in(ix::n, false);
    for (const char* key : {"static_estimate", "static_truth"}) {
      double worst = 0.0;
      int at = -1;
      for (int i = 0; i < ix::n; ++i) {
        if (i == ix::psi) continue;
        const nlohmann::json &a = m["states"][kStateNames[i]], &b = r["states"][kStateNames[i]];
        const double d = std::abs(a[key].get<double>() - b[key].get<double>()) / a["scale"].get<double>();
        if (d > worst) worst = d, at = i;
      }
      if (at >= 0 && worst >= 1e-9) in[at] = true;
    }
    std::vector<std::string>& run = states[m["plant"].get<std::string>() + " / " + m["setting"].get<std::string>()];
    for (int i = 0; i < ix::n; ++i)
      if (in[i]) run.push_back(kStateNames[i]);
  }
  return states;
}

/// The union of the runs' states, eq. (3e) order: the columns of the scenario's table.
inline std::vector<std::string> union_of(const RunStates& runs) {
  std::vector<std::string> out;
  for (const char* name : kStateNames)
    for (const auto& [run, states] : runs)
      if (std::find(states.begin(), states.end(), name) != states.end() &&
          std::find(out.begin(), out.end(), name) == out.end())
        out.push_back(name);
  return out;
}

/// The rider-mass table's "<state> change [%]" columns: per run |change of the static estimate| /
/// scale against the reference run from the two metrics.json (3 significant digits, or "< 1e-9"
/// below the floor), and the claim's sentence quotes the cell of the state it names ("estimates
/// change <cell> % (<state>)"; "estimates change < 1e-9" when every cell is floored). Returns the
/// number of cells checked.
inline int check_change_columns(const std::string& report, const std::string& scenario, const nlohmann::json& all,
                                const nlohmann::json& refs) {
  const auto table = table_of(section(report, scenario), "| plant | setting | claim |");
  int checked = 0;
  for (std::size_t row = 1; row < table.size(); ++row) {
    const nlohmann::json &m = run_of(all, table[row][0], table[row][1]), &r = run_of(refs, table[row][0], table[row][1]);
    const std::string detail = m["claim"]["detail"].get<std::string>();
    bool all_floored = true, quoted = false;
    for (std::size_t k = 3; k < table[row].size(); ++k) {
      const std::string& h = table.front()[k];
      if (h.find(" change [%]") == std::string::npos) continue;
      const std::string name = h.substr(0, h.find(' '));
      const double d = std::abs(m["states"][name]["static_estimate"].get<double>() -
                                r["states"][name]["static_estimate"].get<double>()) /
                       m["states"][name]["scale"].get<double>();
      const std::string& cell = table[row][k];
      BOOST_CHECK_EQUAL(cell, d < 1e-9 ? std::string("< 1e-9") : g3(100.0 * d));
      all_floored = all_floored && cell == "< 1e-9";
      quoted = quoted || detail.rfind("estimates change " + cell + " % (" + name + ")", 0) == 0;
      ++checked;
    }
    BOOST_CHECK_MESSAGE(all_floored ? detail.rfind("estimates change < 1e-9", 0) == 0 : quoted, detail);
    if (!all_floored)
      BOOST_CHECK_MESSAGE(detail.rfind("estimates change " + g3(m["claim"]["figure"].get<double>()) + " % (", 0) == 0, detail);
  }
  return checked;
}

}  // namespace moto::test
