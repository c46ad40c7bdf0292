// `moto campaign report`: merge the result directories of a campaign's shards (refusing mixed
// campaigns, duplicate draws, and - unless allowed - missing draws), then report.md: the summary
// table per scenario, plant, setting and state (median, 95th, 99th percentile, worst draw),
// the worst draws' parameters, Spearman sensitivities, for danger scenarios the detection rate,
// lead times and false warnings per setting, CDF, histogram and sensitivity figures.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace moto::campaign {

struct Merged {
  nlohmann::json manifest;               ///< campaign.json (runner.hpp, manifest())
  std::vector<nlohmann::json> draws;     ///< the complete draws in index order
  std::vector<std::uint64_t> missing;    ///< draw indices without a result file
};

/// Reads dirs/campaign.json and dirs/draws/draw_*.json. Throws moto::InputError naming the file
/// for: a missing or different manifest (mixed campaign files), a result of another campaign hash,
/// a draw index found twice (duplicate), an index out of range, an unreadable result.
Merged merge_results(const std::vector<std::string>& dirs);

/// "0-3, 7, 9-12": compact list of sorted indices.
std::string index_ranges(const std::vector<std::uint64_t>& v);

struct ReportOptions {
  std::vector<std::string> dirs;
  std::string out_dir;
  bool allow_missing = false;  ///< report a partial campaign instead of refusing
  bool figures = true;         ///< gnuplot figures (PNG and SVG)
  /// Called once the results are merged and checked, before out_dir is first written (the CLI's
  /// OutputDirectory::create). Empty: out_dir is made with create_directories.
  std::function<void()> commit_out_dir;
};
struct ReportSummary {
  std::size_t draws = 0;
  std::string report;  ///< path of report.md
};

/// Merges and writes out_dir/report.md (atomically) and, with figures, its PNGs and SVGs. Throws
/// moto::InputError for merge refusals, std::runtime_error listing the missing draws (unless
/// allow_missing) or when gnuplot fails.
ReportSummary write_report(const ReportOptions& opt);

}  // namespace moto::campaign
