// Internal interfaces of moto::suite between orchestration, report and figures.
#pragma once

#include <string>
#include <vector>

#include "moto/estimator/state.hpp"

#include "moto/suite/paper_suite.hpp"

namespace moto::suite {

/// Markdown report of a finished suite (report.md).
std::string report_markdown(const SuiteResult& r, const SuiteOptions& opt);

/// One curve set of a figure: a label and the 14 states at each sample time.
struct Curve {
  std::string label;
  const std::vector<State>* X = nullptr;
};

/// Writes `png` (path) with gnuplot: one panel per state, the truth in black and each estimate.
/// t [s] and every curve have the same length. Throws std::runtime_error naming gnuplot's exit
/// status if it fails.
void plot_states(const std::string& png, const std::string& title, const std::vector<double>& t,
                 const std::vector<State>& truth, const std::vector<Curve>& estimates);

}  // namespace moto::suite
