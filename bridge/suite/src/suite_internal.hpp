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

/// One curve set of a figure: a label and the 14 states at each sample time.
struct Curve {
  std::string label;
  const std::vector<State>* X = nullptr;
};

/// Writes `png` (path) with gnuplot: one panel per state of `states` (indices, eq. (3e) order),
/// three per row, the truth in black and each estimate. t [s] and every curve have the same
/// length. Throws std::runtime_error naming gnuplot's exit status if it fails.
void plot_states(const std::string& png, const std::string& title, const std::vector<double>& t,
                 const std::vector<State>& truth, const std::vector<Curve>& estimates, const std::vector<int>& states);

}  // namespace moto::suite
