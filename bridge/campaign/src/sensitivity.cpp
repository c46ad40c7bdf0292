// The sensitivity chart of a campaign (src/report_data.hpp, docs/campaigns.md "Report"): per key
// state a panel of horizontal bars, Spearman's rank correlation of its RMSE with each uncertain
// parameter (labelled with its name and unit), one bar per setting, the band |rho| < 2/sqrt(draws)
// (indistinguishable from 0) shaded; on the project's figure layout, PNG and SVG.
#include <algorithm>
#include <cmath>
#include <sstream>

#include "moto/bridge/display_units.hpp"
#include "moto/bridge/figure_layout.hpp"
#include "moto/bridge/gnuplot.hpp"
#include "moto/campaign/statistics.hpp"
#include "report_data.hpp"

namespace moto::campaign::detail {

namespace {

using bridge::gnuplot_quote;
using bridge::plot_number;

/// Datablock $s<i>_<k>: per parameter p the bar of setting k, "rho_lo rho_hi y_lo y_hi" (row p at
/// y = P - p from the top, the settings' bars side by side within 0.8 of it).
std::string bars_block(const Table& t, const Series& s, int state, std::size_t i, std::size_t k, std::size_t n_settings) {
  const std::size_t P = t.parameters.size();
  const double h = 0.8 / static_cast<double>(n_settings);
  std::ostringstream b;
  b << "$s" << i << "_" << k << " << EOD\n";
  for (std::size_t p = 0; p < P; ++p) {
    const double rho = s.row.size() >= 2 ? spearman(column(t, s, p), s.rmse[state]) : 0.0;
    const double top = static_cast<double>(P - p) + 0.4 - h * static_cast<double>(k);
    b << plot_number(std::min(rho, 0.0)) << " " << plot_number(std::max(rho, 0.0)) << " " << plot_number(top - h) << " "
      << plot_number(top) << "\n";
  }
  return b.str() + "EOD\n";
}

}  // namespace

void sensitivity_figure(const std::string& png, const std::string& name, const Table& t, const std::vector<const Series*>& ss) {
  const std::size_t P = t.parameters.size();
  std::vector<bridge::LegendEntry> legend;
  for (std::size_t k = 0; k < ss.size(); ++k)
    legend.push_back({ss[k]->setting, "lw 10 lc rgb '" + bridge::series_colour(k) + "'"});
  legend.push_back({"|rho| < 2/sqrt(draws): indistinguishable from 0", "lw 10 lc rgb '#e0e0e0'"});
  std::size_t draws = SIZE_MAX, label = 0;
  for (const Series* s : ss) draws = std::min(draws, s->row.size());
  std::ostringstream tics;
  for (std::size_t p = 0; p < P; ++p) {
    const std::string l = t.parameters[p] + " [" + t.units[p] + "]";
    label = std::max(label, l.size());
    tics << (p ? ", " : "") << gnuplot_quote(l) << " " << P - p;
  }
  // Two rows of two panels, each parameter 16 px per setting bar and at least 30 px.
  const double row_px = 110.0 + static_cast<double>(P) * std::max(30.0, 16.0 * static_cast<double>(ss.size()));
  const std::vector<bridge::GridRow> rows{{1.0, 2.2, 3.4}, {1.0, 2.2, 3.4}};
  bridge::FigureCanvas canvas;
  canvas.width = 1300;
  canvas.height = bridge::canvas_height(canvas.width, canvas.font_pt, rows, row_px, legend);
  const bridge::PanelGrid grid(canvas, rows, 2, legend);
  const double band = draws >= 2 ? std::min(1.0, 2.0 / std::sqrt(static_cast<double>(draws))) : 1.0;
  std::string data;
  std::ostringstream gp;
  gp << grid.begin(name + ": sensitivity of the RMSE to the uncertain parameters (" + std::to_string(draws) + " draws)")
     << "set xrange [-1:1]\nset xtics 0.5\nset yrange [0.5:" << P + 0.5 << "]\nset ytics (" << tics.str() << ")\nunset grid\n"
     << "set grid xtics\nset xlabel 'Spearman rank correlation rho [-]'\n"
     << "set object 1 rect from first " << plot_number(-band) << ", graph 0 to first " << plot_number(band)
     << ", graph 1 behind fc rgb '#e0e0e0' fs solid noborder\n" << bridge::vertical_line(0.0, "lw 1 lc rgb 'black'");
  for (std::size_t i = 0; i < kKeyStates.size(); ++i) {
    const int state = kKeyStates[i];
    const bridge::DisplayUnit& u = bridge::display_unit(state);
    gp << grid.place(static_cast<int>(i / 2), static_cast<int>(i % 2)) << "set lmargin " << label + 2 << "\nset title "
       << gnuplot_quote(std::string("RMSE of ") + u.quantity + " " + kStateNames[state]) << "\nplot ";
    for (std::size_t k = 0; k < ss.size(); ++k) {
      data += bars_block(t, *ss[k], state, i, k, ss.size());
      gp << "$s" << i << "_" << k << " using (($1+$2)/2):(($3+$4)/2):1:2:3:4 with boxxyerror fs solid 0.85 noborder lc rgb '"
         << bridge::series_colour(k) << "' notitle, ";
    }
    gp << "NaN notitle\n";
  }
  gp << "unset object 1\nunset arrow\n" << bridge::PanelGrid::end();
  bridge::draw_png_and_svg(png, canvas, data, gp.str());
}

}  // namespace moto::campaign::detail
