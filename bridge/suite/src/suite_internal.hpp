// Internal interfaces of moto::suite between orchestration, report and figures.
#pragma once

#include <functional>
#include <iosfwd>
#include <string>
#include <vector>

#include "moto/bridge/display_units.hpp"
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

/// The numerical floor of a printed error figure, relative to the state's nominal scale (docs/paper_suite.md,
/// "Numbers"): the plants integrate with a relative local error target of 1e-8 (Simbody accuracy
/// of the matched plant, rel_tol of the Jourdain plant; the realistic plant 5e-6, realistic_integration.hpp), so the truth is
/// not known better than ~1e-8 of a state's scale; the floor sits one decade below that, so a
/// figure at the tolerance still prints, and everything under it (integration error, rounding at
/// 1e-16 of the magnitude, e.g. the lateral states of a straight run) prints as "< 1e-9".
inline constexpr double kNumericalFloor = 1e-9;
inline constexpr const char* kBelowFloor = "< 1e-9";
/// num(v * factor), or kBelowFloor when |v| < kNumericalFloor * scale (v, scale in SI units).
std::string num_floored(double v, double scale, double factor = 1.0);
/// pct(rel), or kBelowFloor when |rel| < kNumericalFloor.
std::string pct_floored(double rel);
/// "value (relative %)" in display unit u, or kBelowFloor when |v| is below the floor. The relative
/// figure only where the nominal scale is a physical reference (V, V / R, the static load: speeds,
/// wheel spins, forces); angles and angular rates (scales 1 rad, V / 1 m) get the value alone; a
/// speed in km/h also gets its value in m/s: "value (value_SI m/s, relative %)".
std::string value_and_rel(double v, double rel, double scale, const bridge::DisplayUnit& u);
/// The report's image of a figure (PNG path relative to the report) and a link to its SVG.
std::string figure_link(const std::string& png);
/// "Vehicle: name (file)" for every distinct vehicle file of the scenarios, one line.
std::string vehicles_line(const SuiteResult& r);
/// "Input files ...": every SuiteResult::inputs entry, key, path as given and hash, one line.
std::string inputs_line(const SuiteResult& r);
/// The path as given of the input `key` of SuiteResult::inputs, "(not read)" when the suite did not read it.
std::string input_file(const SuiteResult& r, const std::string& key);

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
