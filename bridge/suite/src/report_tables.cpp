// The per-scenario tables of both suite reports. See report_tables.hpp.
#include "report_tables.hpp"

#include <ostream>

#include "moto/estimator/state.hpp"

namespace moto::suite {

std::vector<RunColumn> state_columns(const std::vector<int>& states, const std::vector<StateFigure>& figures) {
  std::vector<RunColumn> out;
  for (const int i : states) {
    const bridge::DisplayUnit& u = bridge::display_unit(i);
    for (const StateFigure& f : figures)
      out.push_back({std::string(kStateNames[i]) + ' ' + f.label + " [" + u.unit + ']',
                     [i, u = &u, cell = f.cell](const RunSummary& r) { return cell(r.metrics[i], *u); }});
  }
  return out;
}

void run_table(std::ostream& md, const std::vector<RunSummary>& runs, const char* setting_header,
               const std::vector<RunColumn>& columns) {
  md << "| plant | " << setting_header << " |";
  for (const RunColumn& c : columns) md << ' ' << c.header << " |";
  md << "\n|---|---|";
  for (std::size_t k = 0; k < columns.size(); ++k) md << "---|";
  md << "\n";
  for (const RunSummary& r : runs) {
    md << "| " << r.plant << " | " << to_string(r.setting) << " |";
    for (const RunColumn& c : columns) md << ' ' << c.cell(r) << " |";
    md << "\n";
  }
  md << "\n";
}

void metrics_pointer(std::ostream& md, const std::string& scenario, const std::string& lead) {
  md << lead << " All numbers of this scenario: `" << scenario
     << "/metrics.json` (SI units), one object per run (`plant`, `setting`) with `states.<state>.{static_error, rmse, "
        "peak_error, static_error_rel, rmse_rel, peak_error_rel, scale, static_estimate, static_truth}` (all "
     << ix::n << " states), `normal_loads.{F_fz, F_rz}`, `static_disturbances` (augmented settings), `nees_inside_95` "
        "and `nees_mean` (Kalman filters) and `claim`.\n\n";
}

}  // namespace moto::suite
