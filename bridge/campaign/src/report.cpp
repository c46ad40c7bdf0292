// report.md of a merged campaign: moto/campaign/report.hpp, docs/campaigns.md "Report".
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <sstream>
#include <stdexcept>

#include "moto/campaign/statistics.hpp"
#include "moto/io/atomic_file.hpp"
#include "report_data.hpp"

namespace moto::campaign {

namespace fs = std::filesystem;
using detail::Series;
using detail::Table;

namespace {

std::string g4(double x) {
  char b[32];
  std::snprintf(b, sizeof b, "%.4g", x);
  return b;
}

/// "median / p95 / p99" of v.
std::string spread(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return g4(quantile(v, 0.5)) + " / " + g4(quantile(v, 0.95)) + " / " + g4(quantile(v, 0.99));
}

/// Row of the largest element (the first of equal ones).
std::size_t argmax(const std::vector<double>& v) { return static_cast<std::size_t>(std::max_element(v.begin(), v.end()) - v.begin()); }

std::string title(const Series& s) { return s.scenario + " on " + s.plant + ", setting " + s.setting; }

void summary(std::ostream& md, const Table& t, std::vector<std::uint64_t>& worst) {
  md << "## Summary\n\nPer state over the draws: |static error| (mean over the final window), RMSE and peak error "
        "over the run, each as median / 95th / 99th percentile [state unit]; worst draw: largest RMSE.\n";
  for (const Series& s : t.series) {
    md << "\n### " << title(s) << " (" << s.row.size() << " draws)\n\n"
       << "| state | unit | abs static error | RMSE | peak error | worst draw |\n|---|---|---|---|---|---|\n";
    for (int i = 0; i < ix::n; ++i) {
      const std::uint64_t w = t.draw[s.row[argmax(s.rmse[i])]];
      worst.push_back(w);
      md << "| " << kStateNames[i] << " | " << kStateUnits[i] << " | " << spread(s.abs_static[i]) << " | "
         << spread(s.rmse[i]) << " | " << spread(s.peak[i]) << " | " << w << " |\n";
    }
  }
}

void worst_draws(std::ostream& md, const Table& t, std::vector<std::uint64_t> worst) {
  std::sort(worst.begin(), worst.end());
  worst.erase(std::unique(worst.begin(), worst.end()), worst.end());
  md << "\n## Worst draws and their parameters\n\n| draw |";
  for (std::size_t p = 0; p < t.parameters.size(); ++p) md << " " << t.parameters[p] << " [" << t.units[p] << "] |";
  md << "\n|---|";
  for (std::size_t p = 0; p < t.parameters.size(); ++p) md << "---|";
  md << "\n";
  for (std::uint64_t w : worst) {
    const std::size_t row = static_cast<std::size_t>(std::find(t.draw.begin(), t.draw.end(), w) - t.draw.begin());
    md << "| " << w << " |";
    for (double v : t.values[row]) md << " " << g4(v) << " |";
    md << "\n";
  }
}

void sensitivity(std::ostream& md, const Table& t) {
  md << "\n## Sensitivity\n\nSpearman rank correlation of each error with each drawn parameter (+1: the error "
        "grows monotonically with the parameter; |rho| below ~2/sqrt(draws) is indistinguishable from 0).\n";
  if (t.parameters.empty()) return void(md << "\nNo uncertain parameters.\n");
  for (const char* metric : {"RMSE", "abs static error"}) {
    for (const Series& s : t.series) {
      if (s.row.size() < 2) continue;
      md << "\n### " << metric << ": " << title(s) << "\n\n| state |";
      for (const auto& p : t.parameters) md << " " << p << " |";
      md << "\n|---|";
      for (std::size_t p = 0; p < t.parameters.size(); ++p) md << "---|";
      md << "\n";
      for (int i = 0; i < ix::n; ++i) {
        md << "| " << kStateNames[i] << " |";
        const auto& y = std::string(metric) == "RMSE" ? s.rmse[i] : s.abs_static[i];
        for (std::size_t p = 0; p < t.parameters.size(); ++p) md << " " << g4(spearman(detail::column(t, s, p), y)) << " |";
        md << "\n";
      }
    }
  }
}

std::string header(const Merged& m, const Table& t) {
  std::ostringstream md;
  const auto& man = m.manifest;
  md << "# Campaign " << man["campaign"].get<std::string>() << "\n\n"
     << "File `" << man["file"].get<std::string>() << "` (content hash " << man["campaign_hash"].get<std::string>()
     << "), master seed " << man["seed"] << ", " << m.draws.size() << " of " << man["draws"] << " draws merged"
     << (m.missing.empty() ? "" : "; missing draws: " + index_ranges(m.missing)) << ".\n"
     << "Scenarios " << man["scenarios"].dump() << ", plants " << man["plants"].dump() << ", settings "
     << man["settings"].dump() << "; the observers keep the nominal vehicle and sensors (docs/campaigns.md).\n";
  md << "\nRuns that did not complete: " << t.problems.size() << (t.problems.empty() ? ".\n" : "\n\n");
  for (const auto& p : t.problems) md << "- " << p << "\n";
  return md.str();
}

}  // namespace

ReportSummary write_report(const ReportOptions& opt) {
  const Merged m = merge_results(opt.dirs);
  if (!m.missing.empty() && !opt.allow_missing)
    throw std::runtime_error(std::to_string(m.missing.size()) + " draws missing: " +
                             index_ranges(m.missing) + " (a shard not run or not finished; rerun it, or --allow-missing)");
  if (m.draws.empty()) throw std::runtime_error("no complete draw to report");
  const Table t = detail::tabulate(m);
  if (opt.commit_out_dir) opt.commit_out_dir();
  else fs::create_directories(opt.out_dir);
  fs::remove(fs::path(opt.out_dir) / "report.md");  // a failed rerun must not leave an old, complete-looking report
  std::ostringstream md;
  md << header(m, t) << "\n";
  std::vector<std::uint64_t> worst;
  summary(md, t, worst);
  worst_draws(md, t, worst);
  sensitivity(md, t);
  detail::danger_section(md, m);
  if (opt.figures) {
    md << "\n## Figures\n\nCDF and histogram of the RMSE of the key states per setting, and their Spearman "
          "sensitivities.\n\n";
    for (const std::string& f : detail::draw_figures(t, opt.out_dir)) md << "![" << f << "](" << f << ")\n";
  }
  ReportSummary r;
  r.draws = m.draws.size();
  r.report = (fs::path(opt.out_dir) / "report.md").string();
  const std::string text = md.str();
  io::write_file_atomic(r.report, [&](std::ostream& os) { os << text; });
  return r;
}

}  // namespace moto::campaign
