// The run report of `moto estimate` (EST.report.md beside --out, README "Offline estimation"):
// what was read (gain kind and form, vehicle check, unit conversions, resampling, ignored input
// columns), what the unmeasured inputs cost (unmeasured_inputs.hpp) and, with --truth, the error
// metrics in display units (truth_compare.hpp). Markdown, deterministic (no time stamps).
#pragma once

#include <string>
#include <vector>

#include "moto/bridge/offline_estimate.hpp"
#include "moto/bridge/truth_compare.hpp"
#include "moto/bridge/unmeasured_inputs.hpp"

namespace moto::bridge {

/// The report text. `files`: the run's inputs and --out; `unmeasured`: analyze_unmeasured_inputs
/// of the run (empty: every input measured); `truth`: the comparison, or null without --truth.
std::string estimate_report_markdown(const EstimateFiles& files, const EstimateRun& run,
                                     const std::vector<InputConsequence>& unmeasured, const TruthComparison* truth,
                                     const std::string& truth_file);

}  // namespace moto::bridge
