// The per-scenario tables of both suite reports (docs/paper_suite.md, "Outputs"): one row per run
// (plant, setting), the columns a report chooses (the claimed or plotted states x their error
// figures, the claim, NEES, CPU time), and the line that points to the scenario's metrics.json for
// every number the table leaves out.
#pragma once

#include <functional>
#include <iosfwd>
#include <string>
#include <vector>

#include "moto/bridge/display_units.hpp"
#include "moto/suite/paper_suite.hpp"

namespace moto::suite {

/// One column of a run table: its header and the cell of a run.
struct RunColumn {
  std::string header;
  std::function<std::string(const RunSummary&)> cell;
};

/// One error figure of a state ("static", "RMSE", "peak"): its label and its cell from the state's
/// metrics (SI) in display unit u (u.factor = display unit / SI unit).
struct StateFigure {
  const char* label;
  std::function<std::string(const bridge::ErrorMetrics&, const bridge::DisplayUnit&)> cell;
};

/// Columns "<state> <label> [display unit]" for every state of `states` (eq. (3e) indices) and
/// every figure, state-major (a state's figures side by side).
std::vector<RunColumn> state_columns(const std::vector<int>& states, const std::vector<StateFigure>& figures);

/// "| plant | <setting_header> | <columns> |", its separator and one row per run, then a blank line.
void run_table(std::ostream& md, const std::vector<RunSummary>& runs, const char* setting_header,
               const std::vector<RunColumn>& columns);

/// A figure cell of a state without its relative figure: num_floored(v, scale, u.factor) (v,
/// scale in SI), a speed in km/h also with its value in m/s: "value (value_SI m/s)".
std::string value_with_si(double v, double scale, const bridge::DisplayUnit& u);

/// One line: `lead` (a sentence saying what the scenario's table shows), then where every number
/// of the scenario is: `<scenario>/metrics.json` (SI) and the key paths its runs' entries have
/// (metrics_json of each run: the keys present, each qualified by the settings, or the runs, that
/// have it when not every run does).
void metrics_pointer(std::ostream& md, const ScenarioOutcome& so, const std::string& lead);

}  // namespace moto::suite
