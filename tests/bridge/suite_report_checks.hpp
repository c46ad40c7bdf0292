// Readers of the suite reports' Markdown tables for the suite tests (tests/bridge/paper_suite_test.cpp):
// sections, tables and their cells, and the check of a per-scenario table's state cells against
// the scenario's metrics.json (docs/paper_suite.md, "Per-scenario tables" and "Numbers").
#pragma once

#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "moto/bridge/display_units.hpp"
#include "moto/estimator/state.hpp"

namespace moto::test {

/// The cells of a markdown table row "| a | b |" (trimmed).
inline std::vector<std::string> cells(const std::string& row) {
  std::vector<std::string> out;
  std::istringstream in(row.substr(1));
  for (std::string c; std::getline(in, c, '|');) out.push_back(c.substr(1, c.size() - 2));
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
      if (h.rfind(std::string(kStateNames[i]) + ' ', 0) == 0) {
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
/// a speed in km/h also carries its value in m/s, and the figures of `rel_figures` carry the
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
        if (head[k].rfind(name + ' ', 0) != 0) continue;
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
        if (std::string(u.unit) == "km/h" && rel) {  // "x (y m/s, z %)": y is v in SI
          BOOST_REQUIRE(c[k].find(" m/s, ") != std::string::npos);
          BOOST_CHECK_CLOSE_FRACTION(std::stod(c[k].substr(c[k].find('(') + 1)), v, 5e-3);
        }
      }
  }
  return floored;
}

}  // namespace moto::test
