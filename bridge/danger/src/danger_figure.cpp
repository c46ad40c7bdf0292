// The figure of one danger-benchmark run (danger_internal.hpp, docs/danger.md "Run figures"), on the
// project's figure layout (moto/bridge/figure_layout.hpp) and drawn as PNG and SVG by one gnuplot
// process (moto/bridge/gnuplot.hpp): the verdict of every pass in the title; the lean phi (plant
// truth on top of each observer's estimate), the lean error, the friction utilisation of each tyre
// (plant truth, each estimate pass and the truth-state pass, saturation level 1 marked) and the
// warnings of each pass; the impact and each pass's first warning of the true class as vertical
// lines through every panel. Curves go to gnuplot as their per-pixel-column envelope.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <stdexcept>

#include "danger_internal.hpp"
#include "moto/bridge/display_units.hpp"
#include "moto/bridge/figure_layout.hpp"
#include "moto/bridge/gnuplot.hpp"

namespace moto::danger {

namespace {

using bridge::gnuplot_quote;
using bridge::plot_number;

const char* const kWarningNames[kNumWarnings] = {"lowside", "highside", "fall"};
// Warning onset markers per class (gnuplot point types: filled triangle down, triangle up, square).
const int kWarningPoint[kNumWarnings] = {11, 9, 5};
// Danger marks (impact, saturation level): dark red, outside the series palette.
const char* const kImpactStyle = "lw 2.5 lc rgb '#B00000' dt 1";
const char* const kSaturationStyle = "lw 1.5 lc rgb '#B00000' dt 3";
// Utilisation above this is drawn at it (a locked or lifted tyre reaches any value; the panel
// shows at most 2, twice the saturation level).
constexpr double kUtilisationClip = 9.0, kUtilisationAxisMax = 2.0;

std::string ms(double s) { return std::to_string(static_cast<long>(std::lround(s * 1000.0))); }
/// A time [s] to the millisecond (the monitor's sample step is 5 ms).
std::string seconds(double s) {
  char b[32];
  std::snprintf(b, sizeof b, "%.3f", s);
  return b;
}

/// What pass `name` did, for the title: on a dangerous run the class and lead of its detection (or
/// why not), on a safe run its false warning.
std::string verdict(const std::string& name, const Detection& d, EventClass label) {
  const std::string first = d.first_class < 0 ? "no warning" : std::string("first warning ") + kWarningNames[d.first_class];
  if (label == EventClass::safe)
    return name + ": " + (d.first_class < 0 ? "no warning" : "FALSE " + std::string(kWarningNames[d.first_class]) + " at " +
                                                                   seconds(d.first_warning) + " s");
  if (!d.detected) return name + ": MISSED (" + first + ")";
  return name + ": " + to_string(label) + ", lead " + ms(d.lead) + " ms" + (d.wrong_class ? " (also a wrong class)" : "");
}

/// The title: the verdicts of the passes first (wrapped to lines of at most `chars` characters),
/// then the run: scenario, split, truth label and impact.
std::string title_of(const DangerRun& r, const std::vector<NamedPass>& passes, std::size_t chars) {
  std::vector<std::string> parts;
  for (std::size_t i = 0; i + 1 < passes.size(); ++i) parts.push_back(verdict(passes[i].name, r.estimated[i], r.truth.label));
  parts.push_back(verdict("truth states", r.ideal, r.truth.label));
  std::string title, line;
  for (const std::string& p : parts) {
    if (!line.empty() && line.size() + 3 + p.size() > chars) title += line + "\n", line.clear();
    line += (line.empty() ? "" : " | ") + p;
  }
  title += line + "\n" + r.scenario.name + " (" + (r.scenario.danger.held_out ? "held-out" : "tuning") + "): truth " +
           to_string(r.truth.label);
  if (r.truth.t_impact >= 0.0) title += ", impact at " + seconds(r.truth.t_impact) + " s";
  return title;
}

/// Datablock $w<i>: one row "t_on lane duration class" per interval over which pass i raised a
/// warning (to the next sample; lane: i's row of the warnings panel, offset by class).
std::string warning_block(std::size_t i, double lane, const std::vector<double>& t, const MonitorTrace& tr) {
  std::ostringstream b;
  b << "$w" << i << " << EOD\n";
  for (int w = 0; w < kNumWarnings; ++w)
    for (std::size_t k = 0; k < t.size(); ++k) {
      if (!tr.warnings[k][w] || (k > 0 && tr.warnings[k - 1][w])) continue;
      std::size_t e = k;
      while (e + 1 < t.size() && tr.warnings[e + 1][w]) ++e;
      const double t_off = t[std::min(e + 1, t.size() - 1)];
      b << plot_number(t[k]) << " " << plot_number(lane + 0.22 * (w - 1)) << " " << plot_number(t_off - t[k]) << " " << w
        << "\n";
    }
  return b.str() + "EOD\n";
}

/// Every datablock of the figure; lo / hi: the ranges [deg] of the lean and the lean error, u_max
/// the largest utilisation drawn.
struct Blocks {
  std::string text;
  double phi_lo = HUGE_VAL, phi_hi = -HUGE_VAL, err_lo = HUGE_VAL, err_hi = -HUGE_VAL, u_max = 0.0;
};
Blocks datablocks(const std::vector<double>& t, const EventTruth& truth, const std::vector<NamedPass>& passes,
                  std::size_t buckets) {
  const double f = bridge::display_unit(ix::phi).factor;  // [deg/rad]
  const std::size_t n = t.size(), n_est = passes.size() - 1;
  const std::vector<State>& X = *passes.back().X;  // the truth states
  Blocks b;
  std::vector<double> phi(n), err(n), u(n);
  for (std::size_t k = 0; k < n; ++k) phi[k] = f * X[k](ix::phi), b.phi_lo = std::min(b.phi_lo, phi[k]), b.phi_hi = std::max(b.phi_hi, phi[k]);
  b.text += bridge::envelope_block("$phi_t", t, phi, buckets);
  auto utilisation = [&](const std::string& name, auto&& at) {
    for (std::size_t k = 0; k < n; ++k) {
      const double v = at(k);
      u[k] = std::isfinite(v) ? std::min(v, kUtilisationClip) : kUtilisationClip;
      b.u_max = std::max(b.u_max, u[k]);
    }
    b.text += bridge::envelope_block(name, t, u, buckets);
  };
  for (int w = 0; w < 2; ++w) {
    const std::vector<double>& u_truth = w == 0 ? truth.utilisation_f : truth.utilisation_r;
    if (u_truth.size() != n) throw std::invalid_argument("danger figure: the event truth has a wrong length");
    utilisation("$u" + std::to_string(w) + "_t", [&](std::size_t k) { return u_truth[k]; });
    for (std::size_t i = 0; i < passes.size(); ++i)
      utilisation("$u" + std::to_string(w) + "_" + std::to_string(i),
                  [&](std::size_t k) { return passes[i].trace->indicators[k].utilisation[w]; });
  }
  for (std::size_t i = 0; i < n_est; ++i) {
    for (std::size_t k = 0; k < n; ++k) {
      const double v = (*passes[i].X)[k](ix::phi);
      phi[k] = f * v, err[k] = f * (v - X[k](ix::phi));  // error formed in rad, then displayed
      b.phi_lo = std::min(b.phi_lo, phi[k]), b.phi_hi = std::max(b.phi_hi, phi[k]);
      b.err_lo = std::min(b.err_lo, err[k]), b.err_hi = std::max(b.err_hi, err[k]);
    }
    b.text += bridge::envelope_block("$phi_" + std::to_string(i), t, phi, buckets) +
              bridge::envelope_block("$err_" + std::to_string(i), t, err, buckets);
  }
  for (std::size_t i = 0; i < passes.size(); ++i)
    b.text += warning_block(i, static_cast<double>(passes.size() - i), t, *passes[i].trace);
  return b;
}

/// Style of pass i: the estimates translucent (noisy IMU), the truth-state pass (last) opaque.
std::string pass_style(std::size_t i, std::size_t n_passes) { return bridge::estimate_style(i, i + 1 < n_passes); }

/// The legend: truth, every pass, the marks (the impact on a dangerous run), the warning classes' markers.
std::vector<bridge::LegendEntry> legend_of(const DangerRun& r, const std::vector<NamedPass>& passes) {
  std::vector<bridge::LegendEntry> l{{"plant truth", bridge::truth_style()}};
  for (std::size_t i = 0; i + 1 < passes.size(); ++i) l.push_back({passes[i].name + " estimate", bridge::series_style(i)});
  l.push_back({"monitor on the truth states", pass_style(passes.size() - 1, passes.size())});
  if (r.truth.t_impact >= 0.0) l.push_back({"impact", kImpactStyle});
  l.push_back({"saturation (utilisation 1)", kSaturationStyle});
  for (int w = 0; w < kNumWarnings; ++w)
    l.push_back({std::string(kWarningNames[w]) + " warning", "pt " + std::to_string(kWarningPoint[w]) + " ps 1.4 lc rgb 'black'",
                 "points"});
  return l;
}

/// The vertical lines through every panel: the impact, each pass's first warning of the true
/// class (in the pass's style), labelled in the first panel (set label 1..; "unset label" ends them).
std::string marks(const DangerRun& r, const std::vector<NamedPass>& passes) {
  std::ostringstream s;
  int tag = 1;
  if (r.truth.t_impact >= 0.0)
    s << bridge::vertical_line(r.truth.t_impact, kImpactStyle) << "set label " << tag++ << " 'impact' at first "
      << plot_number(r.truth.t_impact) << ", graph 0.92 right offset -0.5,0 front tc rgb '#B00000'\n";
  for (std::size_t i = 0; i < passes.size(); ++i) {
    const Detection& d = i + 1 < passes.size() ? r.estimated[i] : r.ideal;
    if (!d.detected) continue;
    const double x = r.truth.t_impact - d.lead;
    s << bridge::vertical_line(x, bridge::series_style(i, 1.5)) << "set label " << tag++ << " "
      << gnuplot_quote((i + 1 < passes.size() ? passes[i].name : std::string("truth states")) + " warns") << " at first "
      << plot_number(x) << ", graph " << plot_number(0.80 - 0.1 * static_cast<double>(i)) << " right offset -0.5,0 front tc rgb '"
      << bridge::series_colour(i) << "'\n";
  }
  return s.str();
}

}  // namespace

bool needs_figure(const DangerRun& r) {
  if (r.truth.label != EventClass::safe) return true;
  bool warned = r.ideal.first_class >= 0;
  for (const Detection& d : r.estimated) warned = warned || d.first_class >= 0;
  return warned;
}

void plot_run(const std::string& png, const DangerRun& r, const std::vector<double>& t, const std::vector<NamedPass>& passes,
              double arm_time) {
  if (passes.size() < 2 || passes.size() != r.estimated.size() + 1 || t.size() < 2)
    throw std::invalid_argument("danger figure: needs every estimate pass and the truth-state pass");
  const std::size_t np = passes.size(), n_est = np - 1;
  // lean (value over error), front and rear utilisation, warnings (a lane of 0.4 per pass) with the time axis.
  const std::vector<bridge::GridRow> rows{
      {2.0, 2.2, 0.4}, {1.1, 0.4, 0.5}, {1.4, 2.0, 0.5}, {1.4, 2.0, 0.5}, {0.4 + 0.4 * static_cast<double>(np), 2.0, 3.4}};
  const std::vector<bridge::LegendEntry> legend = legend_of(r, passes);
  bridge::FigureCanvas canvas;
  canvas.width = 1300;
  // Title lines of at most as many characters as the title font (font_pt + 3, ~0.6 em wide) fits.
  const std::size_t chars = static_cast<std::size_t>(canvas.width / (0.6 * (canvas.font_pt + 3) * 4.0 / 3.0));
  const std::string title = title_of(r, passes, chars);
  const int title_lines = 1 + static_cast<int>(std::count(title.begin(), title.end(), '\n'));
  canvas.height = bridge::canvas_height(canvas.width, canvas.font_pt, rows, 115.0, legend, title_lines);
  const bridge::PanelGrid grid(canvas, rows, 1, legend, title_lines);
  const Blocks b = datablocks(t, r.truth, passes, static_cast<std::size_t>(canvas.width));
  std::ostringstream gp;
  // One left margin for every panel (one plot area width): the lane label "truth states" fits.
  gp << grid.begin(title) << "set lmargin 14\nset xrange [" << plot_number(t.front()) << ":" << plot_number(t.back()) << "]\n"
     << marks(r, passes);
  gp << grid.place(0, 0) << "set title 'lean phi (plant truth on top of each estimate)'\n" << bridge::y_axis(b.phi_lo, b.phi_hi)
     << "set ylabel 'phi [deg]'\nset format x ''\nplot ";
  for (std::size_t i = 0; i < n_est; ++i) gp << "$phi_" << i << " using 1:2 with lines " << pass_style(i, np) << " notitle, ";
  gp << "$phi_t using 1:2 with lines " << bridge::truth_style() << " notitle\nunset label\n";
  gp << grid.place(1, 0) << "unset title\n" << bridge::y_axis(b.err_lo, b.err_hi, 4) << "set ylabel 'error [deg]'\nplot ";
  for (std::size_t i = 0; i < n_est; ++i) gp << "$err_" << i << " using 1:2 with lines " << pass_style(i, np) << " notitle, ";
  gp << "0 with lines " << bridge::truth_style() << " notitle\n";  // the truth's place: zero error
  for (int w = 0; w < 2; ++w) {
    gp << grid.place(2 + w, 0) << "set title " << gnuplot_quote(std::string(w == 0 ? "front" : "rear") + " tyre friction utilisation")
       << "\n" << bridge::y_axis(0.0, std::clamp(b.u_max, 1.0, kUtilisationAxisMax)) << "set ylabel 'utilisation [-]'\nplot ";
    for (std::size_t i = 0; i < np; ++i) gp << "$u" << w << "_" << i << " using 1:2 with lines " << pass_style(i, np) << " notitle, ";
    gp << "$u" << w << "_t using 1:2 with lines " << bridge::truth_style() << " notitle, 1 with lines " << kSaturationStyle << " notitle\n";
  }
  gp << grid.place(4, 0) << "set title " << gnuplot_quote("warnings of each pass (marker at the onset, bar while raised; grey: before " +
                                                          plot_number(arm_time) + " s, ignored)")
     << "\nset yrange [0.5:" << np + 0.5 << "]\nset ytics (";
  for (std::size_t i = 0; i < np; ++i)
    gp << (i ? ", " : "") << gnuplot_quote(i < n_est ? passes[i].name : std::string("truth states")) << " " << np - i;
  gp << ")\nset ylabel ''\nset xlabel 'time [s]'\nset format x '%g'\n"
     << "set object 1 rect from graph 0, graph 0 to first " << plot_number(arm_time) << ", graph 1 behind fc rgb '#e8e8e8' fs solid noborder\nplot ";
  for (std::size_t i = 0; i < np; ++i) {
    const std::string c = "lc rgb '" + bridge::series_colour(i) + "'";
    gp << "$w" << i << " using 1:2:3:(0) with vectors nohead lw 5 " << c << " notitle, ";
    for (int w = 0; w < kNumWarnings; ++w)
      gp << "$w" << i << " using 1:($4 == " << w << " ? $2 : NaN) with points pt " << kWarningPoint[w] << " ps 1.4 " << c << " notitle, ";
  }
  gp << "NaN notitle\nunset object 1\nunset arrow\n" << bridge::PanelGrid::end();
  try {
    bridge::draw_png_and_svg(png, canvas, b.text, gp.str());
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(std::string(e.what()) + ", or run with --no-figures");
  }
}

}  // namespace moto::danger
