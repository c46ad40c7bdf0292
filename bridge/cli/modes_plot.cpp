#include "modes_plot.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>
#include <stdexcept>

#include "moto/bridge/figure_layout.hpp"
#include "moto/bridge/gnuplot.hpp"
#include "moto/estimator/units.hpp"

namespace moto::cli {

namespace {

using bridge::gnuplot_quote;

/// The lateral modes (heading excluded) of an analysis.
std::vector<const TrackedMode*> lateral_modes(const ModalAnalysis& r) {
  std::vector<const TrackedMode*> lat;
  for (const TrackedMode& m : r.modes)
    if (m.subsystem == Subsystem::lateral && m.name != "heading") lat.push_back(&m);
  return lat;
}

/// Both roots of mode m at speed k (the partner of a two-root mode, else the root twice).
std::complex<double> root(const TrackedMode& m, std::size_t k, int which) {
  return which == 0 || !m.two_root() ? m.eigenvalues[k] : m.partner[k];
}

/// Datablock $m<v>: speed [km/h], then per lateral mode re, freq [Hz], im of its first root and
/// re, freq, im of its second (the partner of a two-root mode, else the first again).
std::string datablock(std::size_t v, const ModalAnalysis& r, const std::vector<const TrackedMode*>& lat) {
  std::ostringstream d;
  d << std::setprecision(10) << "$m" << v << " << EOD\n";
  for (std::size_t k = 0; k < r.speeds.size(); ++k) {
    d << units::mps_to_kph(r.speeds[k]);
    for (const TrackedMode* m : lat)
      for (int w = 0; w < 2; ++w) {
        const std::complex<double> z = root(*m, k, w);
        d << " " << z.real() << " " << frequency_hz(z) << " " << z.imag();
      }
    d << "\n";
  }
  d << "EOD\n";
  return d.str();
}

/// Column of quantity q (0 re, 1 freq, 2 im) of root w of the i-th lateral mode in $m<v>.
int column(std::size_t i, int w, int q) { return 2 + 6 * static_cast<int>(i) + 3 * w + q; }

// Real-part axis: the fast tyre roots (-V/sigma, hundreds of 1/s) would flatten the slow modes,
// so the axis reaches down to twice the most negative real part of the two-root (oscillatory)
// modes, at least -5 1/s, and is marked as clipped when a root lies below it.
struct ReAxis {
  double lo = 0.0, hi = 0.0;
  bool clipped = false;
};
ReAxis re_axis(const std::vector<ModesPlotRun>& runs) {
  double re_min = 0.0, re_max = 0.0, osc_min = 0.0;
  for (const ModesPlotRun& run : runs)
    for (const TrackedMode* m : lateral_modes(run.analysis))
      for (std::size_t k = 0; k < run.analysis.speeds.size(); ++k)
        for (int w = 0; w < 2; ++w) {
          const double x = root(*m, k, w).real();
          re_min = std::min(re_min, x), re_max = std::max(re_max, x);
          if (m->two_root()) osc_min = std::min(osc_min, x);
        }
  ReAxis a;
  a.lo = std::max(re_min, std::min(-5.0, 2.0 * osc_min)) * 1.05;
  a.hi = re_max + 0.05 * (re_max - a.lo) + 0.1;
  a.clipped = re_min < a.lo;
  return a;
}

/// One colour per mode name, in order of first appearance over the vehicles.
struct Styles {
  std::vector<std::string> names;
  std::size_t colour(const std::string& name) const {
    return static_cast<std::size_t>(std::find(names.begin(), names.end(), name) - names.begin());
  }
  /// Mode colour; vehicle v's dash (solid for the first vehicle).
  static std::string style(std::size_t colour, std::size_t v) {
    return "lw 2 lc rgb '" + bridge::series_colour(colour) + "' dt " + std::to_string(1 + v % 5);
  }
};

/// The plot command of one panel: x = column quantity xq (-1: speed), y = quantity yq, every
/// vehicle and lateral mode, both roots in the mode's style (they are one mode). freq panel:
/// only the modes that oscillate somewhere on the grid. `extra` ends the command (more curves).
void panel(std::ostream& s, const std::vector<ModesPlotRun>& runs, const Styles& st, int xq, int yq,
           const std::string& extra = "") {
  const char* with = runs.front().analysis.speeds.size() == 1 ? "linespoints pt 7" : "lines";
  bool first = true;
  s << "plot ";
  for (std::size_t v = 0; v < runs.size(); ++v) {
    const std::vector<const TrackedMode*> lat = lateral_modes(runs[v].analysis);
    for (std::size_t i = 0; i < lat.size(); ++i) {
      const bool oscillates = std::any_of(lat[i]->eigenvalues.begin(), lat[i]->eigenvalues.end(),
                                          [](std::complex<double> z) { return z.imag() != 0.0; });
      if (yq == 1 && !oscillates) continue;
      for (int w = 0; w < (lat[i]->two_root() ? 2 : 1); ++w) {
        s << (first ? "" : ", \\\n     ") << "$m" << v << " using " << (xq < 0 ? 1 : column(i, w, xq)) << ":"
          << column(i, w, yq) << " with " << with << " " << Styles::style(st.colour(lat[i]->name), v) << " notitle";
        first = false;
      }
    }
  }
  if (first) s << "0 with lines lc rgb 'black' notitle";
  s << extra << "\n";
}

/// Speed labels [km/h] along the root locus: 5 per mode of the first vehicle, at the grid points
/// nearest to 0, 1/4, ... 1 of the grid, where the root is complex (real roots would pile their
/// labels on the axis) and inside the Re axis.
std::string locus_labels(const ModalAnalysis& r, const ReAxis& ax) {
  std::ostringstream d;
  d << std::setprecision(6) << "$labels << EOD\n";
  const std::size_t n = r.speeds.size();
  for (const TrackedMode* m : lateral_modes(r))
    for (int j = 0; j <= 4 && n > 1; ++j) {
      const std::size_t k = static_cast<std::size_t>(std::lround(j * (n - 1) / 4.0));
      const std::complex<double> z = m->eigenvalues[k];
      if (z.real() >= ax.lo && z.imag() != 0.0) d << z.real() << " " << z.imag() << " " << std::lround(units::mps_to_kph(r.speeds[k])) << "\n";
    }
  d << "0 0 \"\"\nEOD\n";
  return d.str();
}

/// The Re = 0 line (stability boundary) and the unstable side shaded, on axis "x" or "y".
std::string stability_boundary(const char* axis) {
  std::ostringstream s;
  if (std::string(axis) == "y")
    s << "set object 1 rect from graph 0, first 0 to graph 1, graph 1 behind fc rgb '#fbe3e0' fs solid noborder\n"
      << "set arrow 1 from graph 0, first 0 to graph 1, first 0 nohead front lw 2 lc rgb '#B00000'\n"
      << "set label 1 'unstable (Re > 0)' at graph 0.01, graph 0.95 front tc rgb '#B00000'\n";
  else
    s << "set object 1 rect from first 0, graph 0 to graph 1, graph 1 behind fc rgb '#fbe3e0' fs solid noborder\n"
      << "set arrow 1 from first 0, graph 0 to first 0, graph 1 nohead front lw 2 lc rgb '#B00000'\n"
      << "set label 1 'unstable' at first 0, graph 0.95 offset 0.5,0 front tc rgb '#B00000'\n";
  return s.str();
}

}  // namespace

void write_modes_plot(const std::string& png, const std::vector<ModesPlotRun>& runs, const std::string& config) {
  Styles st;
  std::vector<bridge::LegendEntry> legend;
  std::string data;
  for (std::size_t v = 0; v < runs.size(); ++v) {
    const std::vector<const TrackedMode*> lat = lateral_modes(runs[v].analysis);
    if (lat.empty()) throw std::runtime_error("--plot: no lateral modes to plot");
    for (const TrackedMode* m : lat)
      if (st.colour(m->name) == st.names.size()) {
        st.names.push_back(m->name);
        legend.push_back({m->name, Styles::style(st.names.size() - 1, 0)});
      }
    data += datablock(v, runs[v].analysis, lat);
  }
  if (runs.size() > 1)
    for (std::size_t v = 0; v < runs.size(); ++v) legend.push_back({runs[v].vehicle, "lw 2 lc rgb 'black' dt " + std::to_string(1 + v % 5)});
  const ReAxis ax = re_axis(runs);
  data += locus_labels(runs.front().analysis, ax);
  const std::vector<double>& V = runs.front().analysis.speeds;
  const std::vector<bridge::GridRow> rows{{1.0, 2.0, 3.0}, {1.0, 2.0, 3.0}, {1.3, 2.0, 3.0}};
  bridge::FigureCanvas canvas;
  canvas.width = 1100;
  canvas.height = bridge::canvas_height(canvas.width, canvas.font_pt, rows, 330.0, legend);
  const bridge::PanelGrid grid(canvas, rows, 1, legend);
  std::string title = "moto modes: " + runs.front().vehicle;
  for (std::size_t v = 1; v < runs.size(); ++v) title += " / " + runs[v].vehicle;
  std::ostringstream s;
  s << std::setprecision(8) << grid.begin(title + " (" + config + ")");
  const double v_lo = units::mps_to_kph(V.front()), v_hi = units::mps_to_kph(V.back()) + (V.size() == 1 ? 1.0 : 0.0);
  s << grid.place(0, 0) << "set xrange [" << v_lo << ":" << v_hi << "]\nset xlabel 'speed [km/h]'\n"
    << "set title 'real part against speed: stable below the red line'\n"
    << "set ylabel 'Re(lambda) [1/s]" << (ax.clipped ? " (clipped: faster roots off scale)" : "") << "'\n"
    << "set yrange [" << ax.lo << ":" << ax.hi << "]\n" << stability_boundary("y");
  panel(s, runs, st, -1, 0);
  s << "unset object 1\nunset arrow 1\nunset label 1\n"
    << grid.place(1, 0) << "set title 'frequency |Im(lambda)|/2pi of the oscillatory modes'\n"
    << "set ylabel 'frequency [Hz]'\nset yrange [0:*]\n";
  panel(s, runs, st, -1, 1);
  s << grid.place(2, 0) << "set title " << gnuplot_quote("root locus (speed as the parameter, labels in km/h)")
    << "\nset xlabel 'Re(lambda) [1/s]'\nset ylabel 'Im(lambda) [1/s]'\nset xrange [" << ax.lo << ":" << ax.hi
    << "]\nset yrange [*:*]\n" << stability_boundary("x");
  panel(s, runs, st, 0, 2, ", $labels using 1:2:3 with labels offset 0.8,0.6 font ',9' notitle");
  s << bridge::PanelGrid::end();
  try {
    bridge::draw_png_and_svg(png, canvas, data, s.str());
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(std::string("--plot: ") + e.what());
  }
}

}  // namespace moto::cli
