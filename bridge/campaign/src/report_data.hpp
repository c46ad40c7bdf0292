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

/// One panel of a figure: its datablocks and the commands that draw it (axes, labels, plot), and
/// the x range [lo, hi] of its data.
struct Panel {
  std::string data, plot;
  double lo = 0.0, hi = 1.0;
};

/// The histogram panel of key state `state`'s RMSE [display unit, moto/bridge/display_units.hpp]:
/// datablocks $h<k> with the fraction of setting k's draws per bin, common bins per state over the
/// settings, ceil(sqrt(draws)) of them, 5..40, spanning [min, max] (histogram.cpp).
Panel histogram_panel(const std::vector<const Series*>& ss, int state);

/// png and its SVG: per key state a panel of Spearman's rho of its RMSE with each parameter of t,
/// a bar per setting of ss (sensitivity.cpp).
void sensitivity_figure(const std::string& png, const std::string& name, const Table& t, const std::vector<const Series*>& ss);

/// "## Danger warnings" of report.md when the campaign has danger scenarios (report_danger.cpp);
/// nothing otherwise.
void danger_section(std::ostream& md, const Merged& m);

/// For each (scenario, plant): out_dir/cdf_<scenario>_<plant>_<state>.png per key state (the CDF of
/// its RMSE per setting, 95th and 99th percentile marked, over its histogram) and, with uncertain
/// parameters, sensitivity_<scenario>_<plant>.png, each with its SVG (figures.cpp); returns the
/// PNG names written (relative to out_dir), the SVG beside each.
std::vector<std::string> draw_figures(const Table& t, const std::string& out_dir);

}  // namespace moto::campaign::detail
