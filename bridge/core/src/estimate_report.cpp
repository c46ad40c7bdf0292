// Run report of `moto estimate` (estimate_report.hpp).
#include "moto/bridge/estimate_report.hpp"

#include <sstream>

#include "moto/bridge/display_units.hpp"

namespace moto::bridge {

namespace {
const char* kind_name(GainFile::Kind k) {
  return k == GainFile::Kind::plain ? "gains JSON" : k == GainFile::Kind::schedule ? "gain schedule" : "augmented gains JSON";
}

void inputs_section(std::ostringstream& os, const EstimateFiles& f, const EstimateRun& r) {
  const SensorLog& log = r.log;
  os << "## Inputs\n\n"
     << "- vehicle: " << f.vehicle << " ('" << r.p.name << "')\n"
     << "- gain: " << f.gain << " (" << kind_name(r.gain.kind) << ", sensor set '" << r.gain.design.sensors.name
     << "', vehicle_hash " << (r.gain.vehicle_hash.empty() ? "absent" : r.gain.vehicle_hash) << ")\n";
  if (!r.vehicle_warning.empty()) os << "- warning: " << r.vehicle_warning << "\n";
  os << "- log: " << f.log << ", " << log.raw_samples << " samples, median period " << log.raw_dt
     << " s, largest period deviation " << 100.0 * log.raw_max_relative_jitter << " %\n";
  if (log.resample_hz > 0.0)
    os << "- resampled onto " << log.resample_hz << " Hz (" << log.t.size()
       << " samples): measurements linearly interpolated, inputs zero-order held\n";
  for (const std::string& c : log.conversions) os << "- unit converted: " << c << "\n";
  std::string unmeasured, ignored;
  for (int i = 0; i < iu::n; ++i) {
    const auto ii = static_cast<std::size_t>(i);
    if (!log.input_measured[ii]) unmeasured += (unmeasured.empty() ? "" : ", ") + std::string(kInputNames[ii]);
    if (log.input_column_ignored[ii]) ignored += (ignored.empty() ? "" : ", ") + std::string(kInputNames[ii]);
  }
  os << "- unmeasured inputs (held at u*): " << (unmeasured.empty() ? "none" : unmeasured) << "\n";
  if (!ignored.empty()) os << "- input columns present but ignored (declared unmeasured): " << ignored << "\n";
  os << "- observer: " << r.series.form_reason << "\n";
  if (r.standstill)  // docs/observer.md sec. 11.9
    os << "- standstill calibration: " << describe(*r.standstill, r.gain.augmented.augmentation, r.gain.augmented.augmentation.has_prior())
       << "\n";
  os
     << "- initial estimate: the paper's at " << display_speed(r.series.initial_speed) << " km/h\n"
     << "- estimate: " << f.out << ", " << r.series.t.size() << " rows\n";
}

void truth_section(std::ostringstream& os, const TruthComparison& c, const std::string& truth_file) {
  os << "\n## Error against the truth\n\n"
     << "Truth " << truth_file << "; static error = mean of estimate - truth over the last " << c.final_window
     << " s; RMSE and peak over the whole run.\n\n"
     << "| state | static error | RMSE | peak | unit |\n|---|---|---|---|---|\n";
  for (int i = 0; i < ix::n; ++i) {
    const ErrorMetrics& m = c.metrics[static_cast<std::size_t>(i)];
    const DisplayValue f = display_scale(i);
    os << "| " << kStateNames[static_cast<std::size_t>(i)] << " | " << f.value * m.static_error << " | " << f.value * m.rmse
       << " | " << f.value * m.peak_error << " | " << f.unit << " |\n";
  }
}
}  // namespace

std::string estimate_report_markdown(const EstimateFiles& files, const EstimateRun& run,
                                     const std::vector<InputConsequence>& unmeasured, const TruthComparison* truth,
                                     const std::string& truth_file) {
  std::ostringstream os;
  os.precision(4);
  os << "# moto estimate\n\n";
  inputs_section(os, files, run);
  if (!unmeasured.empty()) {
    os << "\n" << unmeasured_inputs_markdown(run.p, unmeasured, run.gain.design);
    if (run.gain.kind == GainFile::Kind::augmented)
      os << "\nThe figures above are of the augmented file's base design (its 14-state gain), not of the augmented gain.\n";
    if (run.gain.kind == GainFile::Kind::schedule)
      os << "\nThe figures above are of the schedule's design nearest the initial speed.\n";
  }
  if (truth) truth_section(os, *truth, truth_file);
  return os.str();
}

}  // namespace moto::bridge
