// Layout of the project's multi-panel figures (drawn by moto/bridge/gnuplot.hpp): a header strip
// (title and one legend for the whole figure, so no legend covers data) above a grid of panels
// placed at explicit screen fractions (set origin / set size) with fixed margins, so every panel
// of a column has the same plot area whatever its tick labels; and the series styles (colour and
// dash) shared by every figure.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "moto/bridge/gnuplot.hpp"

namespace moto::bridge {

/// Style of series k ("lw .. lc rgb '#..' dt .."): the colour-blind-safe Okabe-Ito palette (7
/// colours, yellow left out: invisible on white) and dash patterns 2..5 cycling beside it, so two
/// series of one figure differ in colour and in dash up to 7 x 4 series.
/// `translucent`: the colour at 45 % opacity (ARGB, pngcairo and svg), for noisy series, so that
/// several noisy curves over each other blend instead of the last one hiding the others.
std::string series_style(std::size_t k, double line_width = 2.0, bool translucent = false);
/// The reference curve (plant truth): black, solid, thinner than the series, drawn last (on top),
/// so an estimate on the truth shows as a coloured fringe around it.
std::string truth_style();
/// Colour of series k alone ("#rrggbb"), for points and markers.
std::string series_colour(std::size_t k);
/// Style of estimate k: series_style(k); from noisy measurements (IMU noise and bias) thinner (lw
/// 1.3) and translucent, to be drawn first (at the back) so the clean ones and the truth stay visible.
std::string estimate_style(std::size_t k, bool noisy);

/// x with 7 significant digits ("%.7g": below a pixel of any figure), the number format of datablocks.
std::string plot_number(double x);
/// Datablock `name` ("$..") with the rows "x y" of the samples of y worth drawing `buckets` pixel
/// columns wide (envelope_samples: the same raster, a fraction of the points). x, y: same length.
std::string envelope_block(const std::string& name, const std::vector<double>& x, const std::vector<double>& y,
                           std::size_t buckets);
/// A vertical line at x [the panel's x unit] over the whole height of every following panel, in
/// front of the data, in line style `style` ("set arrow"; "unset arrow" ends all of them).
std::string vertical_line(double x, const std::string& style);

/// One row of panels: relative height and the top / bottom margins [character heights] (e.g. a
/// value panel with its title over an error panel with the time axis).
struct GridRow {
  double weight = 1.0;
  double tmargin = 1.8, bmargin = 2.6;
};

/// One legend entry: its text and the series style it shows, drawn `with` lines (or points, for
/// a marker: style "pt .. ps .. lc rgb ..").
struct LegendEntry {
  std::string title, style;
  std::string with = "lines";
};

/// The header strip and the panel grid of one figure on `canvas`.
class PanelGrid {
 public:
  /// rows top to bottom, `cols` equal columns, `legend` in the header (its height follows from how
  /// many entries of the longest text fit in a line of the canvas width), a title of `title_lines` lines.
  PanelGrid(const FigureCanvas& canvas, std::vector<GridRow> rows, int cols, std::vector<LegendEntry> legend,
            int title_lines = 1);
  /// "set multiplot", then the header strip with `title` (its lines separated by '\n') and the
  /// legend, then the panel defaults (grid, x range = data range, y range = data range + 5 % each
  /// side, fixed left / right margins).
  std::string begin(const std::string& title) const;
  /// Origin, size and margins of panel (row, col).
  std::string place(int row, int col) const;
  /// "unset multiplot".
  static std::string end();

 private:
  FigureCanvas canvas_;
  std::vector<GridRow> rows_;
  int cols_;
  std::vector<LegendEntry> legend_;
  int title_lines_;
  double header_;  ///< screen fraction of the header strip
};

/// "set yrange [..]" and "set ytics .." for data in [lo, hi]: the range padded by 5 % each side
/// (never widened to 0), a 1-2-2.5-5 tic step giving at most `max_tics` + 1 labels, so a short panel
/// is not crowded. A degenerate range (hi - lo below 1e-12 of the magnitude, e.g. all zero) is
/// widened to +-1e-3 of max(|lo|, 1) around its middle.
std::string y_axis(double lo, double hi, int max_tics = 5);

/// The samples of y worth drawing in a plot `buckets` pixel columns wide: the first, the last
/// and, per bucket of consecutive samples (n / buckets of them), the one with the smallest and
/// the one with the largest value, in increasing order. A line through them covers in every
/// pixel column the vertical extent of the line through all samples (its envelope), so the
/// raster image is the same, with 2 buckets' worth of points instead of n. All samples when
/// n <= 2 buckets.
std::vector<std::size_t> envelope_samples(const std::vector<double>& y, std::size_t buckets);

/// The smallest canvas height [px] giving each grid row `px_per_weight` pixels per unit weight,
/// plus the header with `legend` and a title of `title_lines` lines on a canvas `width` px wide
/// with `font_pt` text.
int canvas_height(int width, int font_pt, const std::vector<GridRow>& rows, double px_per_weight,
                  const std::vector<LegendEntry>& legend, int title_lines = 1);

}  // namespace moto::bridge
