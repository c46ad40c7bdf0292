// The paper's claims of the suite (docs/paper_suite.md, "Claims summary"): evaluated once per run
// after every run finished, then read by report.md (summary table and per-scenario rows) and by
// metrics.json ("claim").
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

#include "moto/suite/paper_suite.hpp"

namespace moto::suite {

/// Fills RunSummary::claim of every run of `res` (the rider-mass claim compares a run with the run
/// of the same plant and setting in the reference scenario, so all scenarios must be present).
void evaluate_claims(SuiteResult& res);

/// The rider-mass claim's figure of state i: |static estimate of r - that of ref| / scale of r
/// (fraction; the claim's figure is its maximum over the states but psi, in per cent).
double estimate_change(const RunSummary& r, const RunSummary& ref, int i);

/// The run of the same plant and setting in the reference scenario of a rider-mass claim, or
/// nullptr (no rider-mass claim, or the reference run is not in `res`).
const RunSummary* reference_run(const SuiteResult& res, const rider::EstimationSpec& e, const RunSummary& r);

/// The states the scenario's claim is about (union of RunSummary::claim.states over its runs,
/// ascending eq. (3e) order): the columns of the report's per-scenario table. Empty without a claim.
std::vector<int> claimed_states(const ScenarioOutcome& so);

/// The per-scenario table's claim cell of one run: "met" / "**not met**" with the measured figure
/// (rider mass: the whole sentence, which names the worst states), or "n/a: why".
std::string claim_cell(const rider::EstimationSpec& e, const RunSummary& r);

/// The paper's claim of a scenario in words (report's per-scenario "Paper claim" table).
std::string claim_text(const rider::EstimationSpec& e);

/// The one-line verdict (claims met per plant) and the table (plant / setting) x claim, each cell
/// "met" or "**no**", the marks of the numbered notes its verdict rests on (ClaimResult::reasons,
/// each written once under the table) and the measured figure; then the claims of the columns.
/// Nothing if no scenario has a claim (docs/paper_suite.md, "Claims summary").
void claims_summary(std::ostream& md, const SuiteResult& res, const SuiteOptions& opt);

}  // namespace moto::suite
