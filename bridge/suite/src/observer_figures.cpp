// The figure of `moto observers` per scenario: every observer of the settings table's run list
// on v_x, phi, F_fy, F_ry (the summary table's states), a column per plant, value panels over
// error panels (figures.cpp). Drawn after all runs, from the runs' estimate.csv: the estimate
// and the error (estimate - truth, formed in double) of each state, so truth = estimate - error.
#include <filesystem>
#include <map>
#include <stdexcept>

#include "moto/estimator/state.hpp"
#include "moto/io/log_csv.hpp"
#include "suite_internal.hpp"

namespace moto::suite {

namespace {

namespace fs = std::filesystem;

constexpr int kStates[] = {ix::v_x, ix::phi, ix::F_fy, ix::F_ry};

/// One run read back: sample times [s], estimates and truth (14 states each).
struct RunCurves {
  std::vector<double> t;
  std::vector<State> X_hat, truth;
};

RunCurves read_run(const fs::path& estimate_csv) {
  std::vector<io::ColumnSpec> cols;
  for (int i = 0; i < ix::n; ++i) cols.push_back({kStateNames[i], kStateUnits[i]});
  for (int i = 0; i < ix::n; ++i) cols.push_back({std::string("e_") + kStateNames[i], kStateUnits[i]});
  const io::LogTable tab = io::read_log_csv(estimate_csv.string(), cols);
  RunCurves r;
  r.t = tab.time;
  r.X_hat.assign(r.t.size(), State::Zero());
  r.truth.assign(r.t.size(), State::Zero());
  for (std::size_t k = 0; k < r.t.size(); ++k)
    for (int i = 0; i < ix::n; ++i) {
      r.X_hat[k](i) = tab.columns[i][k];
      r.truth[k](i) = tab.columns[i][k] - tab.columns[ix::n + i][k];
    }
  return r;
}

void draw_scenario(ScenarioOutcome& so, const std::vector<std::string>& plants, const fs::path& out) {
  std::map<std::string, std::vector<RunCurves>> runs;  // per plant, in the order of so.runs
  std::map<std::string, std::vector<std::string>> labels;
  for (const RunSummary& r : so.runs) {
    runs[r.plant].push_back(read_run(out / r.dir / "estimate.csv"));
    labels[r.plant].push_back(to_string(r.setting));
  }
  std::vector<FigureColumn> data;
  std::vector<PanelSpec> panels;
  for (const std::string& plant : plants) {
    const std::vector<RunCurves>& rc = runs.at(plant);
    FigureColumn c{plant + ": ", &rc.front().t, &rc.front().truth, {}};
    for (std::size_t k = 0; k < rc.size(); ++k) {
      if (rc[k].t != rc.front().t) throw std::runtime_error("observer figure: runs of " + plant + " differ in their samples");
      c.estimates.push_back({labels.at(plant)[k], &rc[k].X_hat});
    }
    for (int row = 0; row < 4; ++row) panels.push_back({data.size(), kStates[row], row, static_cast<int>(data.size())});
    data.push_back(c);
  }
  const std::string rel = (fs::path(so.scenario.name) / "observers.png").string();
  draw_state_figure((out / rel).string(), so.scenario.name + ": the observers on every plant", data, panels, 4,
                    static_cast<int>(plants.size()));
  so.figures = {rel};
}

}  // namespace

void draw_observer_figures(SuiteResult& r, const std::string& out_dir) {
  for (ScenarioOutcome& so : r.scenarios) draw_scenario(so, r.plants, fs::path(out_dir));
}

}  // namespace moto::suite
