// Internal interfaces of moto::suite between orchestration, report and figures.
#pragma once

#include <functional>
#include <iosfwd>
#include <string>
#include <vector>

#include "moto/estimator/state.hpp"

#include "moto/suite/paper_suite.hpp"

namespace moto::suite {

/// Markdown report of a finished suite (report.md), Report::paper.
std::string report_markdown(const SuiteResult& r, const SuiteOptions& opt);
/// Markdown report of the observer benchmark (report.md), Report::observers.
std::string observers_report_markdown(const SuiteResult& r, const SuiteOptions& opt);

/// Helpers shared by both reports: a number to `digits` significant digits ("n/a" if not finite),
/// a relative figure in per cent.
std::string num(double v, int digits = 3);
std::string pct(double rel);
/// "### title" and one row per state (name, unit, value(metrics) per run; columns "plant / setting").
void state_table(std::ostream& md, const char* title, const std::vector<RunSummary>& runs,
                 const std::function<std::string(const bridge::ErrorMetrics&)>& value);

/// One curve set of a figure: a label (a setting's name: settings with noisy IMU measurements are
/// drawn first, at the back) and the 14 states at each sample time.
struct Curve {
  std::string label;
  const std::vector<State>* X = nullptr;
};

/// One column of data of a state figure: a plant run's truth and estimates; `heading` prefixes
/// its panels' titles ("matched: "), empty for a figure of one run.
struct FigureColumn {
  std::string heading;
  const std::vector<double>* t = nullptr;  ///< [s] sample times
  const std::vector<State>* truth = nullptr;
  std::vector<Curve> estimates;
};

/// One state of a state figure: data column, state index (eq. (3e) order), grid position (its
/// value panel is grid row 2 row, its error panel 2 row + 1).
struct PanelSpec {
  std::size_t data = 0;
  int state = 0;
  int row = 0, col = 0;
};

/// Writes `png` and its SVG (figures.cpp): per panel the value of the state (estimates back to
/// front, the plant truth on top) over its error (estimate - truth), display units, one legend.
/// Every column has the same estimate labels. Throws std::runtime_error if gnuplot fails.
void draw_state_figure(const std::string& png, const std::string& title, const std::vector<FigureColumn>& data,
                       const std::vector<PanelSpec>& panels, int rows, int cols);

/// The figure of one run (`moto paper`): the states of `states` (indices, eq. (3e) order) in the
/// paper's groups, one row each (lateral angles; v_x and the wheel spins; lateral rates; tyre
/// forces). t [s] and every curve have the same length.
void plot_states(const std::string& png, const std::string& title, const std::vector<double>& t,
                 const std::vector<State>& truth, const std::vector<Curve>& estimates, const std::vector<int>& states);

/// The figure of `moto observers` per scenario (observer_figures.cpp): the observers side by side
/// on v_x, phi, F_fy, F_ry, a column per plant, read back from the runs' estimate.csv (truth =
/// estimate - error); sets every ScenarioOutcome::figures to "<scenario>/observers.png".
void draw_observer_figures(SuiteResult& r, const std::string& out_dir);

}  // namespace moto::suite
