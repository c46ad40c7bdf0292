// The merged draws per (scenario, plant, setting): src/report_data.hpp.
#include "report_data.hpp"

#include <cmath>

namespace moto::campaign::detail {

const std::array<int, 4> kKeyStates{ix::v_x, ix::v_y, ix::F_fy, ix::F_ry};

namespace {

Series& series_of(Table& t, const std::string& sc, const std::string& pl, const std::string& se) {
  for (Series& s : t.series)
    if (s.scenario == sc && s.plant == pl && s.setting == se) return s;
  t.series.push_back({sc, pl, se, {}, {}, {}, {}});
  return t.series.back();
}

}  // namespace

Table tabulate(const Merged& m) {
  Table t;
  for (const auto& p : m.manifest["parameters"]) {
    t.parameters.push_back(p["name"]);
    t.units.push_back(p["unit"]);
  }
  for (const nlohmann::json& d : m.draws) {
    const std::size_t row = t.draw.size();
    t.draw.push_back(d["draw"]);
    std::vector<double> v;
    for (const std::string& p : t.parameters) v.push_back(d["parameters"][p]);
    t.values.push_back(v);
    for (const nlohmann::json& r : d["runs"]) {
      const std::string where = "draw " + d["draw"].dump() + ": " + r["scenario"].get<std::string>() + " on " +
                                r["plant"].get<std::string>();
      if (r.contains("error")) {
        t.problems.push_back(where + ": error: " + r["error"].get<std::string>());
        continue;
      }
      if (r["status"] != "completed" && r["setting"] == m.manifest["settings"][0])
        t.problems.push_back(where + ": " + r["status"].get<std::string>() + " at t = " + r["t_end"].dump() + " s");
      Series& s = series_of(t, r["scenario"], r["plant"], r["setting"]);
      s.row.push_back(row);
      for (int i = 0; i < ix::n; ++i) {
        const nlohmann::json& x = r["states"][kStateNames[i]];
        s.abs_static[i].push_back(std::abs(x[0].get<double>()));
        s.rmse[i].push_back(x[1]);
        s.peak[i].push_back(x[2]);
      }
    }
  }
  return t;
}

std::vector<double> column(const Table& t, const Series& s, std::size_t p) {
  std::vector<double> c;
  for (std::size_t r : s.row) c.push_back(t.values[r][p]);
  return c;
}

}  // namespace moto::campaign::detail
