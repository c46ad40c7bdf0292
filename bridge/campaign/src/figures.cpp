// Campaign figures (src/report_data.hpp, docs/campaigns.md "Report") on the project's figure layout
// (moto/bridge/figure_layout.hpp), PNG and SVG from one gnuplot process (moto/bridge/gnuplot.hpp):
// per (scenario, plant) and key state the distribution of the RMSE over the draws, a CDF panel
// with each setting's 95th and 99th percentile marked over its histogram (histogram.cpp), in the
// units a reader uses; and the Spearman sensitivities (sensitivity.cpp).
#include <algorithm>
#include <filesystem>
#include <sstream>
#include <stdexcept>

#include "moto/bridge/display_units.hpp"
#include "moto/bridge/figure_layout.hpp"
#include "moto/bridge/gnuplot.hpp"
#include "moto/campaign/statistics.hpp"
#include "report_data.hpp"

namespace moto::campaign::detail {

namespace fs = std::filesystem;
using bridge::gnuplot_quote;
using bridge::plot_number;

namespace {

/// The series of one (scenario, plant), in setting order.
std::vector<const Series*> of_pair(const Table& t, const std::string& sc, const std::string& pl) {
  std::vector<const Series*> v;
  for (const Series& s : t.series)
    if (s.scenario == sc && s.plant == pl) v.push_back(&s);
  return v;
}

// The percentiles marked on the CDF, each with its marker (filled circle, filled triangle).
constexpr double kMarked[] = {0.95, 0.99};
constexpr int kMarkedPoint[] = {7, 9};
const char* const kMarkedNames[] = {"95th percentile", "99th percentile"};

/// The CDF panel of one key state: datablocks $c<k> (the empirical CDF of setting k: the sorted
/// RMSE [display unit] with k/n, from 0 at the smallest) and $q<k> (its 95th and 99th percentile,
/// type 7 as report.md's table), then the plot command.
Panel cdf_panel(const std::vector<const Series*>& ss, int state) {
  const double f = bridge::display_unit(state).factor;
  Panel p;
  std::ostringstream data, plot;
  plot << "set yrange [0:1.03]\nset ytics 0.2\nset ylabel 'fraction of draws <= RMSE'\nplot ";
  for (std::size_t k = 0; k < ss.size(); ++k) {
    std::vector<double> v = ss[k]->rmse[state];
    std::sort(v.begin(), v.end());
    data << "$c" << k << " << EOD\n" << plot_number(f * v.front()) << " 0\n";
    for (std::size_t j = 0; j < v.size(); ++j) data << plot_number(f * v[j]) << " " << plot_number((j + 1.0) / v.size()) << "\n";
    data << "EOD\n$q" << k << " << EOD\n";
    for (int m = 0; m < 2; ++m) data << plot_number(f * quantile(v, kMarked[m])) << " " << kMarked[m] << " " << m << "\n";
    data << "EOD\n";
    const std::string c = "lc rgb '" + bridge::series_colour(k) + "'";
    plot << "$c" << k << " using 1:2 with steps " << bridge::series_style(k) << " notitle, ";
    for (int m = 0; m < 2; ++m)
      plot << "$q" << k << " using 1:($3 == " << m << " ? $2 : NaN) with points pt " << kMarkedPoint[m] << " ps 1.6 " << c
           << " notitle, ";
  }
  // The percentile levels, thin grey: a marker on a curve is read off at its level.
  plot << "0.95 with lines lw 1 lc rgb '#999999' dt 3 notitle, 0.99 with lines lw 1 lc rgb '#999999' dt 3 notitle\n";
  p.data = data.str();
  p.plot = plot.str();
  return p;
}

/// cdf_<stem>_<state>.png and .svg: the CDF panel over the histogram panel of one key state, one x range.
void distribution_figure(const std::string& png, const std::string& name, const std::vector<const Series*>& ss, int state) {
  const bridge::DisplayUnit& u = bridge::display_unit(state);
  std::vector<bridge::LegendEntry> legend;
  for (std::size_t k = 0; k < ss.size(); ++k) legend.push_back({ss[k]->setting, bridge::series_style(k)});
  for (int m = 0; m < 2; ++m)
    legend.push_back({kMarkedNames[m], "pt " + std::to_string(kMarkedPoint[m]) + " ps 1.6 lc rgb 'black'", "points"});
  const std::vector<bridge::GridRow> rows{{2.0, 2.2, 0.6}, {1.4, 2.0, 3.4}};
  bridge::FigureCanvas canvas;
  canvas.width = 1100;
  canvas.height = bridge::canvas_height(canvas.width, canvas.font_pt, rows, 150.0, legend);
  const bridge::PanelGrid grid(canvas, rows, 1, legend);
  const Panel cdf = cdf_panel(ss, state), hist = histogram_panel(ss, state);
  std::size_t draws = 0;
  for (const Series* s : ss) draws = std::max(draws, s->row.size());
  const std::string x = std::string("RMSE of ") + u.quantity + " " + kStateNames[state] + " [" + u.unit + "]";
  std::ostringstream gp;
  gp << grid.begin(name + ": " + x + " over " + std::to_string(draws) + " draws") << "set xrange [" << plot_number(hist.lo)
     << ":" << plot_number(hist.hi) << "]\n"
     << grid.place(0, 0) << "set title 'cumulative distribution (markers: each setting''s 95th and 99th percentile)'\n"
     << "set format x ''\n" << cdf.plot << grid.place(1, 0) << "set title 'histogram'\nset format x '%g'\nset xlabel "
     << gnuplot_quote(x) << "\n" << hist.plot << bridge::PanelGrid::end();
  bridge::draw_png_and_svg(png, canvas, cdf.data + hist.data, gp.str());
}

}  // namespace

std::vector<std::string> draw_figures(const Table& t, const std::string& out_dir) {
  std::vector<std::string> files;
  std::vector<std::pair<std::string, std::string>> pairs;
  for (const Series& s : t.series)
    if (std::find(pairs.begin(), pairs.end(), std::make_pair(s.scenario, s.plant)) == pairs.end())
      pairs.emplace_back(s.scenario, s.plant);
  try {
    for (const auto& [sc, pl] : pairs) {
      const std::vector<const Series*> ss = of_pair(t, sc, pl);
      const std::string name = sc + " on " + pl, stem = sc + "_" + pl;
      for (const int state : kKeyStates) {
        const std::string f = "cdf_" + stem + "_" + kStateNames[state] + ".png";
        distribution_figure((fs::path(out_dir) / f).string(), name, ss, state);
        files.push_back(f);
      }
      if (!t.parameters.empty()) {
        sensitivity_figure((fs::path(out_dir) / ("sensitivity_" + stem + ".png")).string(), name, t, ss);
        files.push_back("sensitivity_" + stem + ".png");
      }
    }
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(std::string(e.what()) + ", or run with --no-figures");
  }
  return files;
}

}  // namespace moto::campaign::detail
