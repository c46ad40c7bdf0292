// The paper's claims evaluated on the suite's runs, and the one-screen summary at the top of
// report.md (docs/paper_suite.md, "Claims summary").
#include "report_claims.hpp"

#include <algorithm>
#include <cmath>
#include <ostream>
#include <string>
#include <tuple>
#include <vector>

#include "moto/estimator/state.hpp"
#include "moto/estimator/units.hpp"
#include "suite_internal.hpp"

namespace moto::suite {

namespace {

const RunSummary* find_run(const std::vector<ScenarioOutcome>& all, const std::string& scenario,
                           const std::string& plant, Setting setting) {
  for (const auto& so : all)
    if (so.scenario.name == scenario)
      for (const auto& r : so.runs)
        if (r.plant == plant && r.setting == setting) return &r;
  return nullptr;
}

const char* within(bool met) { return met ? "within" : "NOT within"; }

}  // namespace

double estimate_change(const RunSummary& r, const RunSummary& ref, int i) {
  return std::abs(r.static_estimate(i) - ref.static_estimate(i)) / r.scales(i);
}

const RunSummary* reference_run(const SuiteResult& res, const rider::EstimationSpec& e, const RunSummary& r) {
  return e.claim == rider::PaperClaim::rider_mass ? find_run(res.scenarios, e.reference, r.plant, r.setting) : nullptr;
}

namespace {

/// The rider-mass claim: the paper compares the estimates with changed and nominal mass. The
/// plant's own steady state moves too (loads, tyre compression), so the change of the estimation
/// error is given beside it: a small estimate change with a large truth change would be a failure
/// to track. Figure: max over the states but psi of |change of the static estimate| / scale [%].
ClaimResult rider_mass_claim(const rider::EstimationSpec& e, const RunSummary& r, const RunSummary& ref) {
  double de = 0.0, dt = 0.0, derr = 0.0;
  int worst = 0, worst_truth = 0;
  for (int i = 0; i < ix::n; ++i) {
    if (i == ix::psi) continue;  // heading: undetectable, open loop (reported in the per-state tables)
    const double d = estimate_change(r, ref, i);
    if (d > de) de = d, worst = i;
    const double d_truth = std::abs(r.static_truth(i) - ref.static_truth(i)) / r.scales(i);
    if (d_truth > dt) dt = d_truth, worst_truth = i;
    derr = std::max(derr, std::abs(r.metrics[i].static_error - ref.metrics[i].static_error) / r.scales(i));
  }
  ClaimResult c{true, de < e.claim_value, 100.0 * de, "%", "", {}, {}};
  // A state is named (in the sentence and in c.states, the report's table) only where its change
  // is a result, i.e. above the numerical floor; below it the worst state is rounding's choice.
  if (de >= kNumericalFloor) c.states.push_back(worst);
  // The truth's worst state is named too, unless it is the estimate's, already named.
  if (dt >= kNumericalFloor && (de < kNumericalFloor || worst_truth != worst)) c.states.push_back(worst_truth);
  std::sort(c.states.begin(), c.states.end());
  const auto named = [](double d, int i) {
    return pct_floored(d) + (d >= kNumericalFloor ? std::string(" (") + kStateNames[i] + ")" : "");
  };
  c.detail = "estimates change " + named(de, worst) + ": " + within(c.met) + "; plant truth changes " +
             named(dt, worst_truth) + ", static error changes " + pct_floored(derr);
  return c;
}

/// A claim met by a run whose observer's rolling-resistance prior acted is not counted as met
/// (docs/observer.md sec. 11.7): the only settings with a prior (paper+aug) have no speed or wheel-speed
/// sensor, so the resistance is undetectable and the figure is the prior's; it holds where the plant's f_r
/// is f_r0, not over the range the prior stands for (the nominal realistic plant sits at the prior). The
/// rule checks only that a prior acted. A plant whose own f_r lies outside the prior's range is named in
/// the detail and the cell, met or not: the prior is then a model mismatch of its own.
ClaimResult at_prior_only(ClaimResult c, const RunSummary& r) {
  const RunSummary::ResistancePrior& rp = r.resistance_prior;
  if (rp.given && rp.plant_outside()) {
    const std::string f = rp.plant_front == rp.plant_rear ? num(rp.plant_front)
                                                         : num(rp.plant_front) + " / " + num(rp.plant_rear);
    c.reasons.push_back("prior f_r0 = " + num(rp.value) + " against the plant's f_r = " + f + ", outside " +
                        num(rp.low) + ".." + num(rp.high) + ": a model mismatch, docs/observer.md sec. 11.7");
    c.detail += " (" + c.reasons.back() + ")";
  }
  if (!c.met || !rp.given) return c;
  c.met = false;
  c.reasons.insert(c.reasons.begin(), "met only at the prior's value");
  c.detail += " at the prior's rolling resistance f_r0 = " + num(r.resistance_prior.value) +
              " only, which the resistance being undetectable with these sensors makes the figure's source: not met "
              "over the prior's range " + num(r.resistance_prior.low) + ".." + num(r.resistance_prior.high) +
              " (docs/observer.md sec. 11.7)";
  return c;
}

/// The scenario's claim on one run; evaluated == false without a claim or without the reference run.
ClaimResult evaluate(const SuiteResult& res, const rider::EstimationSpec& e, const RunSummary& r) {
  switch (e.claim) {
    case rider::PaperClaim::design_speed: {  // |F_fx|, |F_rx| static error below claim_value [N]
      const double a = std::abs(r.metrics[ix::F_fx].static_error), b = std::abs(r.metrics[ix::F_rx].static_error);
      ClaimResult c{true, std::max(a, b) < e.claim_value, std::max(a, b), "N", "", {ix::F_fx, ix::F_rx}, {}};
      c.detail = "F_fx " + num_floored(a, r.scales(ix::F_fx)) + " N, F_rx " + num_floored(b, r.scales(ix::F_rx)) +
                 " N: " + within(c.met);
      return at_prior_only(c, r);
    }
    case rider::PaperClaim::off_design: {  // met: |v_x static error| no larger than the paper's
      const double a = std::abs(r.metrics[ix::v_x].static_error_rel);
      ClaimResult c{true, a <= e.claim_value, 100.0 * a, "%", "", {ix::v_x}, {}};
      c.detail = "v_x " + pct_floored(a) + " (paper: " + pct(e.claim_value) + ")";
      return at_prior_only(c, r);
    }
    case rider::PaperClaim::rider_mass: {
      const RunSummary* ref = reference_run(res, e, r);
      if (ref) return at_prior_only(rider_mass_claim(e, r, *ref), r);
      ClaimResult c;
      c.detail = "reference `" + e.reference + "` not in this run";
      return c;
    }
    default: return ClaimResult{false, false, 0.0, "", "—", {}, {}};
  }
}

/// The claim's measured figure with its unit, or kBelowFloor: a force [N] against the floor of
/// the longitudinal forces' scale, a per-cent figure as the relative figure it is.
std::string claim_figure(const RunSummary& r) {
  const double floor = r.claim.unit == "N" ? kNumericalFloor * std::min(r.scales(ix::F_fx), r.scales(ix::F_rx))
                                           : 100.0 * kNumericalFloor;
  if (std::abs(r.claim.figure) < floor) return kBelowFloor;
  return num(r.claim.figure) + ' ' + r.claim.unit;
}

/// Short row label of a claim (the full sentence is in the scenario's section).
std::string claim_label(const rider::Scenario& s) {
  const rider::EstimationSpec& e = s.estimation;
  std::string label = "`" + s.name + "`: ";
  switch (e.claim) {
    case rider::PaperClaim::design_speed: return label + "F_fx, F_rx static error < " + num(e.claim_value) + " N";
    case rider::PaperClaim::off_design:
      return label + "v_x static error <= " + pct(e.claim_value) + " (gain at " + num(units::mps_to_kph(e.design_speed)) +
             " km/h)";
    case rider::PaperClaim::rider_mass: return label + "estimates change < " + pct(e.claim_value) + " vs `" + e.reference + "`";
    default: return label + "none";
  }
}

/// The verdict word of a per-scenario claim cell: "met", "**not met**", or "**not met** (reasons)" when
/// the verdict rests on ClaimResult::reasons (at_prior_only), joined by "; ".
std::string claim_verdict(const ClaimResult& c) {
  if (c.met) return "met";
  std::string why;
  for (const std::string& r : c.reasons) why += (why.empty() ? "" : "; ") + r;
  return "**not met**" + (why.empty() ? "" : " (" + why + ")");
}

/// The summary table's column header of a claim: its quantity and the scenario's case in a few
/// characters ("F_x 50", "v_x gain80@100", "mass -30 %"); claim_label, under the table, says the rest.
std::string claim_column(const rider::Scenario& s) {
  const rider::EstimationSpec& e = s.estimation;
  const std::string kph = num(units::mps_to_kph(s.speed));
  switch (e.claim) {
    case rider::PaperClaim::design_speed: return "F_x " + kph;
    case rider::PaperClaim::off_design: return "v_x gain" + num(units::mps_to_kph(e.design_speed)) + "@" + kph;
    case rider::PaperClaim::rider_mass:
      return std::string("mass ") + (e.rider_mass_change < 0.0 ? "-" : "+") + num(100.0 * std::abs(e.rider_mass_change)) +
             " %";
    default: return s.name;
  }
}

/// Order of the summary table's columns: by claim, then speed, rider-mass change and gain speed
/// (the name last, so that the order is total and the table deterministic).
bool column_before(const ScenarioOutcome* a, const ScenarioOutcome* b) {
  const rider::EstimationSpec &ea = a->scenario.estimation, &eb = b->scenario.estimation;
  return std::tie(ea.claim, a->scenario.speed, ea.rider_mass_change, ea.design_speed, a->scenario.name) <
         std::tie(eb.claim, b->scenario.speed, eb.rider_mass_change, eb.design_speed, b->scenario.name);
}

/// n in superscript digits (UTF-8): a note mark.
std::string superscript(std::size_t n) {
  static const char* const digit[] = {"⁰", "¹", "²", "³", "⁴", "⁵", "⁶", "⁷", "⁸", "⁹"};
  std::string out;
  for (char ch : std::to_string(n)) out += digit[ch - '0'];
  return out;
}

/// Characters (UTF-8 code points) of s: its width in a monospaced font (the report's marks and
/// dashes are one column each).
std::size_t width(const std::string& s) {
  return static_cast<std::size_t>(
      std::count_if(s.begin(), s.end(), [](char ch) { return (static_cast<unsigned char>(ch) & 0xC0) != 0x80; }));
}

/// One row of a Markdown table with its cells padded to `widths`, so the columns line up in the text too.
void table_row(std::ostream& md, const std::vector<std::string>& row, const std::vector<std::size_t>& widths) {
  md << '|';
  for (std::size_t k = 0; k < row.size(); ++k) md << ' ' << row[k] << std::string(widths[k] - width(row[k]), ' ') << " |";
  md << '\n';
}

}  // namespace

void evaluate_claims(SuiteResult& res) {
  for (ScenarioOutcome& so : res.scenarios)
    for (RunSummary& r : so.runs) r.claim = evaluate(res, so.scenario.estimation, r);
}

std::vector<int> claimed_states(const ScenarioOutcome& so) {
  std::vector<int> out;
  for (const RunSummary& r : so.runs) out.insert(out.end(), r.claim.states.begin(), r.claim.states.end());
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

std::string claim_cell(const rider::EstimationSpec& e, const RunSummary& r) {
  if (!r.claim.evaluated) return "n/a: " + r.claim.detail;
  const std::string verdict = claim_verdict(r.claim);
  // The rider-mass sentence names the worst states and the plant's own change: more than the figure.
  return verdict + ", " + (e.claim == rider::PaperClaim::rider_mass ? r.claim.detail : claim_figure(r));
}

std::string claim_text(const rider::EstimationSpec& e) {
  switch (e.claim) {
    case rider::PaperClaim::design_speed:
      return "longitudinal tyre forces reconstructed with an absolute static error below " + num(e.claim_value) + " N";
    case rider::PaperClaim::off_design:
      return num(100.0 * e.claim_value) + " % static error on the linear velocities (gain designed at " +
             num(units::mps_to_kph(e.design_speed)) + " km/h)";
    case rider::PaperClaim::rider_mass:
      return "estimates change by less than " + pct(e.claim_value) + " against the nominal-mass run `" + e.reference +
             "` (max over the states but psi of |change of the static estimate| / scale)";
    default: return "none";
  }
}

void claims_summary(std::ostream& md, const SuiteResult& res, const SuiteOptions& opt) {
  std::vector<const ScenarioOutcome*> claimed;
  for (const ScenarioOutcome& so : res.scenarios)
    if (so.scenario.estimation.claim != rider::PaperClaim::none) claimed.push_back(&so);
  if (claimed.empty()) return;
  std::sort(claimed.begin(), claimed.end(), column_before);
  md << "**Verdict** (paper claims met, of claim x observer setting):";
  for (std::size_t p = 0; p < res.plants.size(); ++p) {
    int met = 0, all = 0;
    for (const ScenarioOutcome* so : claimed)
      for (const RunSummary& r : so->runs)
        if (r.plant == res.plants[p] && r.claim.evaluated) met += r.claim.met ? 1 : 0, ++all;
    md << (p ? "; " : " ") << "`" << res.plants[p] << "` " << met << " of " << all;
  }
  md << ".\n\n";
  // The table: a row per plant / setting, a column per claim; a cell is the verdict ("met" or "**no**"),
  // the marks of its reasons (each reason a note, numbered in reading order) and the claim's figure.
  std::vector<std::string> header{"plant", "setting"};
  for (const ScenarioOutcome* so : claimed) header.push_back(claim_column(so->scenario));
  for (std::size_t k = 2; k < header.size(); ++k)  // two claims of one header (same claim and case): the names
    if (std::count(header.begin() + 2, header.end(), header[k]) > 1) header[k] = "`" + claimed[k - 2]->scenario.name + "`";
  std::vector<std::vector<std::string>> rows{header};
  std::vector<std::string> notes;
  for (const std::string& plant : res.plants)
    for (Setting s : opt.settings) {
      std::vector<std::string> row{plant, to_string(s)};
      for (const ScenarioOutcome* so : claimed) {
        const RunSummary* r = find_run(res.scenarios, so->scenario.name, plant, s);
        if (!r || !r->claim.evaluated) {
          row.push_back("n/a");
          continue;
        }
        std::vector<std::size_t> numbers;
        for (const std::string& why : r->claim.reasons) {
          numbers.push_back(static_cast<std::size_t>(std::find(notes.begin(), notes.end(), why) - notes.begin()) + 1);
          if (numbers.back() > notes.size()) notes.push_back(why);
        }
        std::sort(numbers.begin(), numbers.end());
        std::string marks;
        for (std::size_t n : numbers) marks += (marks.empty() ? "" : ",") + superscript(n);
        row.push_back((r->claim.met ? "met" : "**no**") + marks + ' ' + claim_figure(*r));
      }
      rows.push_back(row);
    }
  std::vector<std::size_t> widths(header.size(), 3);  // 3: the separator's "---"
  for (const auto& row : rows)
    for (std::size_t k = 0; k < row.size(); ++k) widths[k] = std::max(widths[k], width(row[k]));
  table_row(md, rows.front(), widths);
  md << '|';
  for (std::size_t w : widths) md << std::string(w + 2, '-') << '|';
  md << '\n';
  for (std::size_t i = 1; i < rows.size(); ++i) table_row(md, rows[i], widths);
  md << '\n';
  for (std::size_t k = 0; k < notes.size(); ++k) md << "- " << superscript(k + 1) << ' ' << notes[k] << '\n';
  md << (notes.empty() ? "" : "\n") << "Columns (each scenario's section below has the claim in full):";
  for (std::size_t k = 0; k < claimed.size(); ++k)
    md << (k ? "; " : " ") << '`' << header[k + 2] << "` = " << claim_label(claimed[k]->scenario);
  md << ".\n\nMet: `met`, below the paper's bound (off-design: a static v_x error no larger than the paper's); "
        "`**no**`: not met; a superscript: the numbered notes under the table, which the verdict rests on. \"met only at "
        "the prior's value\": within the bound in a run whose observer's rolling-resistance prior acted, not "
        "counted (the paper sensors cannot see the resistance, docs/observer.md sec. 11.7); `< 1e-9`: "
        "below the numerical floor (1e-9 of the state's scale). "
        "Per scenario below: the claimed states' static error and RMSE per plant and setting; every "
        "other number in the scenario's `metrics.json`.\n\n";
}

}  // namespace moto::suite
