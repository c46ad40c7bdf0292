// State figures of the suite, in the style of the paper's Figs. 10-13 and 73: per state a value
// panel (plant truth drawn on top of every estimate) over an error panel (estimate - truth), in
// the units a reader uses (moto/bridge/display_units.hpp), one legend for the figure, PNG and SVG
// from one gnuplot process (moto/bridge/gnuplot.hpp, moto/bridge/figure_layout.hpp). The numbers
// are the run's (truth.csv, estimate.csv) to 7 significant digits (below a pixel), each curve as
// its per-pixel-column envelope (docs/paper_suite.md, "Figures").
#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "moto/bridge/display_units.hpp"
#include "moto/bridge/figure_layout.hpp"
#include "moto/bridge/gnuplot.hpp"
#include "moto/estimator/state.hpp"
#include "settings.hpp"
#include "suite_internal.hpp"

namespace moto::suite {

namespace {

using bridge::gnuplot_quote;

/// Datablock `kind` (0: value, 1: error) of curve `curve` (0: the truth, 1 + j: estimate j) of a
/// state of a data column.
std::string block_name(std::size_t data, int state, std::size_t curve, int kind = 0) {
  return "$d" + std::to_string(data) + "_" + std::to_string(state) + "_" + std::to_string(curve) + (kind ? "e" : "");
}

/// The datablocks of one state of one column, display units, one per curve and kind so that
/// every plot command parses only its own two columns (a wide shared block costs gnuplot about
/// three times the CPU): the truth, each estimate and each error (estimate - truth, formed in
/// double before rounding).
std::string datablocks(std::size_t data, int state, const FigureColumn& c, std::size_t buckets) {
  const double f = bridge::display_unit(state).factor;
  std::ostringstream gp;
  std::vector<double> z(c.t->size()), x(c.t->size()), e(c.t->size());
  for (std::size_t k = 0; k < z.size(); ++k) z[k] = f * (*c.truth)[k](state);
  gp << bridge::envelope_block(block_name(data, state, 0), *c.t, z, buckets);
  for (std::size_t j = 0; j < c.estimates.size(); ++j) {
    for (std::size_t k = 0; k < z.size(); ++k) {
      const double v = (*c.estimates[j].X)[k](state);
      x[k] = f * v, e[k] = f * (v - (*c.truth)[k](state));
    }
    gp << bridge::envelope_block(block_name(data, state, 1 + j), *c.t, x, buckets)
       << bridge::envelope_block(block_name(data, state, 1 + j, 1), *c.t, e, buckets);
  }
  return gp.str();
}

/// Whether the curve's setting has noisy IMU measurements (settings table).
bool noisy(const Curve& c) {
  const SettingSpec* s = find_setting(c.label);
  return s && s->imu;
}

/// Estimates back to front: the noisy settings first, so the noise-free curves and the truth
/// (drawn last) stay visible over them.
std::vector<std::size_t> drawing_order(const std::vector<Curve>& curves) {
  std::vector<std::size_t> order;
  for (int pass = 0; pass < 2; ++pass)
    for (std::size_t e = 0; e < curves.size(); ++e)
      if (noisy(curves[e]) == (pass == 0)) order.push_back(e);
  return order;
}

/// A curve's style: noisy ones thinner and translucent (several blend instead of hiding each other).
std::string curve_style(const std::vector<Curve>& curves, std::size_t e) { return bridge::estimate_style(e, noisy(curves[e])); }

/// [min, max] of the state (value panel: truth and estimates; error panel: the errors) in display units.
std::pair<double, double> data_range(const FigureColumn& c, int state, bool errors) {
  const double f = bridge::display_unit(state).factor;
  double lo = HUGE_VAL, hi = -HUGE_VAL;
  auto take = [&](double v) { lo = std::min(lo, f * v), hi = std::max(hi, f * v); };
  for (std::size_t k = 0; k < c.t->size(); ++k) {
    const double z = (*c.truth)[k](state);
    if (!errors) take(z);
    for (const Curve& e : c.estimates) take(errors ? (*e.X)[k](state) - z : (*e.X)[k](state));
  }
  return {lo, hi};
}

/// The value panel and, below it, the error panel of one state of one column.
void state_panels(std::ostream& gp, const bridge::PanelGrid& grid, const PanelSpec& p, const FigureColumn& c) {
  const bridge::DisplayUnit& u = bridge::display_unit(p.state);
  const std::vector<std::size_t> order = drawing_order(c.estimates);
  const std::string name = kStateNames[p.state];
  const auto val = data_range(c, p.state, false), err = data_range(c, p.state, true);
  gp << grid.place(2 * p.row, p.col) << "set title " << gnuplot_quote(c.heading + u.quantity + " " + name) << "\n"
     << bridge::y_axis(val.first, val.second)
     << "set ylabel " << gnuplot_quote(name + " [" + u.unit + "]") << "\nunset xlabel\nset format x ''\nplot ";
  for (const std::size_t e : order)
    gp << block_name(p.data, p.state, 1 + e) << " using 1:2 with lines " << curve_style(c.estimates, e) << " notitle, ";
  gp << block_name(p.data, p.state, 0) << " using 1:2 with lines " << bridge::truth_style() << " notitle\n";
  gp << grid.place(2 * p.row + 1, p.col) << bridge::y_axis(err.first, err.second, 3) << "unset title\nset ylabel "
     << gnuplot_quote("error [" + std::string(u.unit) + "]") << "\nset xlabel 'time [s]'\nset format x '%g'\nplot ";
  for (const std::size_t e : order)
    gp << block_name(p.data, p.state, 1 + e, 1) << " using 1:2 with lines " << curve_style(c.estimates, e) << " notitle, ";
  gp << "0 with lines " << bridge::truth_style() << " notitle\n";  // the truth's place: zero error
}

}  // namespace

void draw_state_figure(const std::string& png, const std::string& title, const std::vector<FigureColumn>& data,
                       const std::vector<PanelSpec>& panels, int rows, int cols) {
  if (data.empty() || panels.empty()) throw std::invalid_argument("draw_state_figure: nothing to draw");
  for (const FigureColumn& c : data) {
    if (!c.t || !c.truth || c.truth->size() != c.t->size())
      throw std::invalid_argument("draw_state_figure: truth has a wrong length");
    for (const Curve& e : c.estimates)
      if (!e.X || e.X->size() != c.t->size()) throw std::invalid_argument("draw_state_figure: curve '" + e.label + "' has a wrong length");
    if (c.estimates.size() != data.front().estimates.size())
      throw std::invalid_argument("draw_state_figure: every column needs the same estimates (one legend)");
  }
  // Every state: a value panel (weight 2) over its error panel (weight 1.2), 110 px per weight.
  std::vector<bridge::GridRow> grid_rows;
  for (int r = 0; r < rows; ++r) {
    grid_rows.push_back({2.0, 2.2, 0.4});
    grid_rows.push_back({1.2, 0.4, 3.4});
  }
  std::vector<bridge::LegendEntry> legend{{"plant truth", bridge::truth_style()}};
  for (std::size_t e = 0; e < data.front().estimates.size(); ++e)
    legend.push_back({data.front().estimates[e].label, bridge::series_style(e)});
  bridge::FigureCanvas canvas;
  canvas.width = std::max(440 * cols, 1000);  // a 2-column figure keeps its legend on one or two lines
  canvas.height = bridge::canvas_height(canvas.width, canvas.font_pt, grid_rows, 110.0, legend);
  const bridge::PanelGrid grid(canvas, grid_rows, cols, legend);

  std::string blocks;
  // One envelope bucket per pixel column of a panel (the plot area is narrower still).
  const std::size_t buckets = static_cast<std::size_t>(canvas.width / cols);
  for (const PanelSpec& p : panels) blocks += datablocks(p.data, p.state, data.at(p.data), buckets);
  std::ostringstream gp;
  gp << grid.begin(title + "   (error = estimate - plant truth)");
  for (const PanelSpec& p : panels) state_panels(gp, grid, p, data.at(p.data));
  gp << bridge::PanelGrid::end();
  try {
    bridge::draw_png_and_svg(png, canvas, blocks, gp.str());
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(std::string(e.what()) + ", or run with --no-figures");
  }
}

void plot_states(const std::string& png, const std::string& title, const std::vector<double>& t,
                 const std::vector<State>& truth, const std::vector<Curve>& estimates, const std::vector<int>& states) {
  // The paper's groups (Figs. 73): lateral angles; longitudinal dynamics; lateral rates; tyre
  // forces; one row each, the requested states only.
  static const std::vector<std::vector<int>> kGroups = {{ix::psi, ix::phi, ix::delta},
                                                        {ix::v_x, ix::thf_dot, ix::thr_dot},
                                                        {ix::v_y, ix::psi_dot, ix::phi_dot, ix::delta_dot},
                                                        {ix::F_fx, ix::F_rx, ix::F_fy, ix::F_ry}};
  std::vector<PanelSpec> panels;
  int row = 0, cols = 1;
  for (const std::vector<int>& g : kGroups) {
    int col = 0;
    for (const int i : g)
      if (std::find(states.begin(), states.end(), i) != states.end()) panels.push_back({0, i, row, col++});
    cols = std::max(cols, col);
    row += col > 0 ? 1 : 0;
  }
  if (panels.size() != states.size()) throw std::invalid_argument("plot_states: a state index out of range or repeated");
  draw_state_figure(png, title, {{"", &t, &truth, estimates}}, panels, row, cols);
}

}  // namespace moto::suite
