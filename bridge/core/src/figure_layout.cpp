#include "moto/bridge/figure_layout.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>
#include <sstream>
#include <stdexcept>

namespace moto::bridge {

namespace {

// Okabe & Ito (2008), "Color Universal Design": distinguishable with the common colour-vision
// deficiencies; yellow (#F0E442) left out (too light on white).
const char* const kPalette[] = {"#0072B2", "#D55E00", "#009E73", "#CC79A7", "#56B4E9", "#7F7F7F", "#E69F00"};
constexpr std::size_t kColours = sizeof kPalette / sizeof kPalette[0];
constexpr std::size_t kDashes = 4;  // gnuplot dash types 2..5 (1 is solid, kept for the truth)

// Header geometry [px]: the title line, one legend line, padding; an entry is its sample and
// gaps (kEntryPx) plus its text at ~0.6 em per character, at least kMinEntryPx.
constexpr double kTitlePx = 40.0, kLegendLinePx = 22.0, kHeaderPadPx = 8.0, kEntryPx = 110.0, kMinEntryPx = 200.0;
// Each further title line: the title font (font_pt + 3, i.e. ~19 px at 11 pt) at 1.2 line spacing.
constexpr double kTitleLinePx = 22.0;

double title_px(int title_lines) { return kTitlePx + kTitleLinePx * std::max(0, title_lines - 1); }

std::size_t per_line(int width, int font_pt, const std::vector<LegendEntry>& legend) {
  std::size_t chars = 0;
  for (const LegendEntry& e : legend) chars = std::max(chars, e.title.size());
  const double entry = std::max(kMinEntryPx, kEntryPx + 0.6 * (font_pt * 4.0 / 3.0) * static_cast<double>(chars));
  return std::max<std::size_t>(1, static_cast<std::size_t>(width / entry));
}

std::size_t legend_lines(int width, int font_pt, const std::vector<LegendEntry>& legend) {
  const std::size_t n = per_line(width, font_pt, legend);
  return std::max<std::size_t>(1, (legend.size() + n - 1) / n);
}

double header_px(int width, int font_pt, const std::vector<LegendEntry>& legend, int title_lines) {
  return title_px(title_lines) + kLegendLinePx * static_cast<double>(legend_lines(width, font_pt, legend)) + kHeaderPadPx;
}

/// A title of several lines as one gnuplot string expression: 'line 1'."\n".'line 2'.
std::string quote_lines(const std::string& title) {
  std::string q;
  std::size_t from = 0;
  for (std::size_t nl; (nl = title.find('\n', from)) != std::string::npos; from = nl + 1)
    q += gnuplot_quote(title.substr(from, nl - from)) + ".\"\\n\".";
  return q + gnuplot_quote(title.substr(from));
}

std::string fixed(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.5f", v);
  return buf;
}

}  // namespace

std::string series_colour(std::size_t k) { return kPalette[k % kColours]; }

std::string series_style(std::size_t k, double lw, bool translucent) {
  std::ostringstream s;
  // gnuplot's ARGB: alpha 0x8C = 140 of 255 transparent, i.e. 45 % opaque.
  s << "lw " << lw << " lc rgb '" << (translucent ? "#8C" + series_colour(k).substr(1) : series_colour(k)) << "' dt "
    << 2 + k % kDashes;
  return s.str();
}

std::string truth_style() { return "lw 1.5 lc rgb 'black' dt 1"; }

std::string estimate_style(std::size_t k, bool noisy) { return noisy ? series_style(k, 1.3, true) : series_style(k); }

std::string plot_number(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.7g", x);
  return buf;
}

std::string envelope_block(const std::string& name, const std::vector<double>& x, const std::vector<double>& y,
                           std::size_t buckets) {
  if (x.size() != y.size()) throw std::invalid_argument("envelope_block " + name + ": x and y differ in length");
  std::string b = name + " << EOD\n";
  for (const std::size_t k : envelope_samples(y, buckets)) b += plot_number(x[k]) + " " + plot_number(y[k]) + "\n";
  return b + "EOD\n";
}

std::string vertical_line(double x, const std::string& style) {
  return "set arrow from first " + plot_number(x) + ", graph 0 to first " + plot_number(x) + ", graph 1 nohead front " +
         style + "\n";
}

PanelGrid::PanelGrid(const FigureCanvas& canvas, std::vector<GridRow> rows, int cols, std::vector<LegendEntry> legend,
                     int title_lines)
    : canvas_(canvas), rows_(std::move(rows)), cols_(cols), legend_(std::move(legend)), title_lines_(title_lines) {
  if (rows_.empty() || cols_ < 1) throw std::invalid_argument("PanelGrid: no panels");
  header_ = std::min(0.5, header_px(canvas.width, canvas.font_pt, legend_, title_lines_) / canvas.height);
}

std::string PanelGrid::begin(const std::string& title) const {
  const std::vector<LegendEntry>& legend = legend_;
  const std::size_t cols = per_line(canvas_.width, canvas_.font_pt, legend);
  std::ostringstream s;
  // Header: an empty plot (no border, no tics) whose key is the figure's legend; every entry is
  // the constant 2 on [0, 1]: outside the y range, so only its key sample is drawn. Sampled at 2
  // points instead of gnuplot's 100: a curve entirely outside the range draws nothing at any
  // sampling, so the bytes are the same, and each sample is an expression evaluation (three
  // system calls in gnuplot 5.4: about 9 % of a danger figure's gnuplot CPU; docs/benchmarks.md,
  // "Where a danger run's CPU goes"). Then back to 100, the start-up value (no figure sets it).
  s << "set termoption noenhanced\nset multiplot\n"
    << "set origin 0," << fixed(1.0 - header_) << "\nset size 1," << fixed(header_) << "\n"
    << "set lmargin 0\nset rmargin 0\nset bmargin 0\nset tmargin " << fixed(title_px(title_lines_) / (1.3 * canvas_.font_pt)) << "\n"
    << "unset border\nunset tics\nunset grid\nset xrange [0:1]\nset yrange [0:1]\n"
    << "set title " << quote_lines(title) << " noenhanced font '," << canvas_.font_pt + 3 << "'\n"
    << "set key inside center center horizontal maxcols " << cols
    << " samplen 5 spacing 1.2 noenhanced\n"
    << "set samples 2\nplot ";
  for (std::size_t i = 0; i < legend.size(); ++i)
    s << (i ? ", " : "") << "2 with " << legend[i].with << " " << legend[i].style << " title " << gnuplot_quote(legend[i].title);
  if (legend.empty()) s << "2 notitle";
  s << "\nset samples 100";
  // Panel defaults: x = the data's range, y = the data's range and 5 % of it each side (never
  // from 0 unless the data reach 0), no per-panel key.
  s << "\nunset key\nset border\nset tics\nset grid\nset title font ',' noenhanced\n"
    << "set xrange [*:*]\nset yrange [*:*]\nset autoscale xfix\nset autoscale yfix\nset offsets 0, 0, graph 0.05, graph 0.05\n"
    << "set lmargin 11\nset rmargin 2\n";
  return s.str();
}

std::string PanelGrid::place(int row, int col) const {
  if (row < 0 || row >= static_cast<int>(rows_.size()) || col < 0 || col >= cols_)
    throw std::invalid_argument("PanelGrid::place: no panel (" + std::to_string(row) + ", " + std::to_string(col) + ")");
  const double total = std::accumulate(rows_.begin(), rows_.end(), 0.0, [](double a, const GridRow& r) { return a + r.weight; });
  double above = 0.0;
  for (int r = 0; r < row; ++r) above += rows_[r].weight;
  const double body = 1.0 - header_;
  const double h = body * rows_[row].weight / total, w = 1.0 / cols_;
  const double y = body * (1.0 - (above + rows_[row].weight) / total);
  std::ostringstream s;
  s << "set origin " << fixed(w * col) << "," << fixed(y) << "\nset size " << fixed(w) << "," << fixed(h) << "\n"
    << "set tmargin " << rows_[row].tmargin << "\nset bmargin " << rows_[row].bmargin << "\n";
  return s.str();
}

std::string PanelGrid::end() { return "unset multiplot\n"; }

std::string y_axis(double lo, double hi, int max_tics) {
  if (!(lo <= hi)) lo = -1.0, hi = 1.0;  // no finite data: any range
  const double mag = std::max({std::abs(lo), std::abs(hi), 1.0});
  if (hi - lo <= 1e-12 * mag) {
    const double mid = 0.5 * (lo + hi), half = 1e-3 * std::max(std::abs(mid), 1.0);
    lo = mid - half, hi = mid + half;
  } else {
    const double pad = 0.05 * (hi - lo);
    lo -= pad, hi += pad;
  }
  const double raw = (hi - lo) / std::max(1, max_tics);
  const double p10 = std::pow(10.0, std::floor(std::log10(raw)));
  const double norm = raw / p10;
  const double step = (norm <= 1.0 ? 1.0 : norm <= 2.0 ? 2.0 : norm <= 2.5 ? 2.5 : norm <= 5.0 ? 5.0 : 10.0) * p10;
  char buf[128];
  std::snprintf(buf, sizeof buf, "set yrange [%.9g:%.9g]\nset ytics %.9g\n", lo, hi, step);
  return buf;
}

std::vector<std::size_t> envelope_samples(const std::vector<double>& y, std::size_t buckets) {
  const std::size_t n = y.size();
  std::vector<std::size_t> keep;
  if (n <= 2 * std::max<std::size_t>(buckets, 1)) {
    for (std::size_t k = 0; k < n; ++k) keep.push_back(k);
    return keep;
  }
  keep.push_back(0);
  for (std::size_t b = 0; b < buckets; ++b) {
    const std::size_t lo = b * n / buckets, hi = (b + 1) * n / buckets;  // [lo, hi), nonempty: n > buckets
    std::size_t i_min = lo, i_max = lo;
    for (std::size_t k = lo; k < hi; ++k) {
      if (y[k] < y[i_min]) i_min = k;
      if (y[k] > y[i_max]) i_max = k;
    }
    for (const std::size_t k : {std::min(i_min, i_max), std::max(i_min, i_max)})
      if (k > keep.back()) keep.push_back(k);
  }
  if (keep.back() != n - 1) keep.push_back(n - 1);
  return keep;
}

int canvas_height(int width, int font_pt, const std::vector<GridRow>& rows, double px_per_weight,
                  const std::vector<LegendEntry>& legend, int title_lines) {
  double body = 0.0;
  for (const GridRow& r : rows) body += r.weight * px_per_weight;
  return static_cast<int>(body + header_px(width, font_pt, legend, title_lines) + 0.5);
}

}  // namespace moto::bridge
