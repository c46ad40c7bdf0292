// Internal to moto::campaign: the merged draws rearranged per (scenario, plant, setting) for the
// report and its figures.
#pragma once

#include <array>
#include <cstdint>
#include <iosfwd>
#include <string>
#include <vector>

#include "moto/campaign/report.hpp"
#include "moto/estimator/state.hpp"

namespace moto::campaign::detail {

/// One (scenario, plant, setting) over the draws whose run gave metrics.
struct Series {
  std::string scenario, plant, setting;
  std::vector<std::size_t> row;  ///< index into Table::draw of each sample
  std::array<std::vector<double>, ix::n> abs_static, rmse, peak;  ///< [state unit]
};

struct Table {
  std::vector<std::string> parameters, units;     ///< manifest order
  std::vector<std::uint64_t> draw;                ///< draw index per row
  std::vector<std::vector<double>> values;        ///< per row, one per parameter
  std::vector<Series> series;
  std::vector<std::string> problems;              ///< "draw k: scenario on plant: status/error"
};

Table tabulate(const Merged& m);

/// Parameter values of the series' samples (Table::values column p restricted to s.row).
std::vector<double> column(const Table& t, const Series& s, std::size_t p);

/// The key states of the figures: v_x, v_y, F_fy, F_ry (speeds and lateral forces, paper sec. 5).
extern const std::array<int, 4> kKeyStates;

/// out_dir/hist_<scenario>_<plant>.png (png): histogram of the key states' RMSE per setting, common
/// bins per state (histogram.cpp).
void histogram(const std::string& png, const std::string& name, const std::vector<const Series*>& ss);

/// "## Danger warnings" of report.md when the campaign has danger scenarios (report_danger.cpp);
/// nothing otherwise.
void danger_section(std::ostream& md, const Merged& m);

/// out_dir/cdf_<scenario>_<plant>.png, hist_<scenario>_<plant>.png and sensitivity_<scenario>_<plant>.png for each pair;
/// returns the file names written (relative to out_dir).
std::vector<std::string> draw_figures(const Table& t, const std::string& out_dir);

}  // namespace moto::campaign::detail
