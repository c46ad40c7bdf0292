// Tests of the figure helpers (bridge/core/include/moto/bridge/figure_layout.hpp): the envelope
// decimation keeps every bucket's extremes exactly, y axes pad the data's range by 5 % each side
// and never reach to 0 on their own, series styles differ pairwise; datablocks, multi-line titles
// and legend markers of the header.
#define BOOST_TEST_MODULE figure_layout_test
#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "moto/bridge/display_units.hpp"
#include "moto/bridge/figure_layout.hpp"
#include "moto/estimator/state.hpp"

using namespace moto;

BOOST_AUTO_TEST_CASE(envelope_keeps_every_bucket_extreme) {
  std::mt19937 rng(7);
  std::normal_distribution<double> noise(0.0, 1.0);
  const std::size_t n = 3001, buckets = 440;
  std::vector<double> y(n);
  for (std::size_t k = 0; k < n; ++k) y[k] = std::sin(0.01 * static_cast<double>(k)) + noise(rng);
  const std::vector<std::size_t> keep = bridge::envelope_samples(y, buckets);
  BOOST_REQUIRE(!keep.empty());
  BOOST_CHECK_EQUAL(keep.front(), 0u);
  BOOST_CHECK_EQUAL(keep.back(), n - 1);
  BOOST_CHECK(std::is_sorted(keep.begin(), keep.end()) && std::adjacent_find(keep.begin(), keep.end()) == keep.end());
  BOOST_CHECK_LE(keep.size(), 2 * buckets + 2);  // two per bucket, plus the ends
  // Per bucket (the function's own split), the kept samples reach the bucket's min and max: the
  // drawn line covers the same vertical extent in every pixel column.
  for (std::size_t b = 0; b < buckets; ++b) {
    const std::size_t lo = b * n / buckets, hi = (b + 1) * n / buckets;
    double kmin = HUGE_VAL, kmax = -HUGE_VAL;
    for (const std::size_t k : keep)
      if (k >= lo && k < hi) kmin = std::min(kmin, y[k]), kmax = std::max(kmax, y[k]);
    BOOST_CHECK_EQUAL(kmin, *std::min_element(y.begin() + lo, y.begin() + hi));
    BOOST_CHECK_EQUAL(kmax, *std::max_element(y.begin() + lo, y.begin() + hi));
  }
  // Short series are kept whole.
  BOOST_CHECK_EQUAL(bridge::envelope_samples(std::vector<double>(10, 1.0), 440).size(), 10u);
}

BOOST_AUTO_TEST_CASE(y_axis_is_the_data_range_padded) {
  double lo = 0, hi = 0, step = 0;
  // F_rx of a run: 140..160 N. The axis is [139, 161] (5 % of 20 N each side), not from 0.
  BOOST_REQUIRE_EQUAL(std::sscanf(bridge::y_axis(140.0, 160.0).c_str(), "set yrange [%lf:%lf]\nset ytics %lf", &lo, &hi, &step), 3);
  BOOST_CHECK_CLOSE(lo, 139.0, 1e-9);
  BOOST_CHECK_CLOSE(hi, 161.0, 1e-9);
  BOOST_CHECK_CLOSE(step, 5.0, 1e-9);  // 22 N / 5 tics = 4.4 -> the next of 1, 2, 2.5, 5 x 10^n
  // All-zero data: a small symmetric range, no empty range for gnuplot.
  BOOST_REQUIRE_EQUAL(std::sscanf(bridge::y_axis(0.0, 0.0).c_str(), "set yrange [%lf:%lf]", &lo, &hi), 2);
  BOOST_CHECK_CLOSE(lo, -1e-3, 1e-9);
  BOOST_CHECK_CLOSE(hi, 1e-3, 1e-9);
}

BOOST_AUTO_TEST_CASE(styles_and_units) {
  std::set<std::string> styles;
  for (std::size_t k = 0; k < 7; ++k) styles.insert(bridge::series_style(k));
  BOOST_CHECK_EQUAL(styles.size(), 7u);
  BOOST_CHECK(bridge::series_style(0, 2.0, true).find("'#8C0072B2'") != std::string::npos);  // ARGB, 45 % opaque
  BOOST_CHECK(styles.count(bridge::truth_style()) == 0);
  // Display units: lean in deg, v_x in km/h, forces in N.
  BOOST_CHECK_EQUAL(std::string(bridge::display_unit(ix::phi).unit), "deg");
  BOOST_CHECK_CLOSE(bridge::display_unit(ix::phi).factor * 3.14159265358979323846, 180.0, 1e-12);
  BOOST_CHECK_EQUAL(std::string(bridge::display_unit(ix::v_x).unit), "km/h");
  BOOST_CHECK_EQUAL(bridge::display_unit(ix::v_x).factor, 3.6);
  BOOST_CHECK_EQUAL(std::string(bridge::display_unit(ix::F_ry).unit), "N");
  BOOST_CHECK_THROW(bridge::display_unit(ix::n), std::out_of_range);
}

BOOST_AUTO_TEST_CASE(datablocks_titles_and_markers) {
  // envelope_block: the rows "x y" of envelope_samples at 7 significant digits, between the
  // datablock's delimiters.
  std::vector<double> x, y;
  for (int k = 0; k < 1000; ++k) x.push_back(0.005 * k), y.push_back(std::sin(0.05 * k));
  const std::vector<std::size_t> keep = bridge::envelope_samples(y, 100);
  std::string expect = "$b << EOD\n";
  for (const std::size_t k : keep) expect += bridge::plot_number(x[k]) + " " + bridge::plot_number(y[k]) + "\n";
  BOOST_CHECK_EQUAL(bridge::envelope_block("$b", x, y, 100), expect + "EOD\n");
  BOOST_CHECK_EQUAL(bridge::plot_number(1.0 / 3.0), "0.3333333");
  BOOST_CHECK_THROW(bridge::envelope_block("$b", x, {1.0}, 100), std::invalid_argument);
  // A title of two lines: one gnuplot string expression joined by a newline, and a header one
  // title line (22 px) taller; a marker entry drawn with points.
  const bridge::FigureCanvas canvas;
  const std::vector<bridge::GridRow> rows{{1.0, 2.0, 3.0}};
  const std::vector<bridge::LegendEntry> legend{{"a", bridge::truth_style()}, {"m", "pt 7 lc rgb 'black'", "points"}};
  const std::string head = bridge::PanelGrid(canvas, rows, 1, legend, 2).begin("one\ntwo");
  BOOST_CHECK(head.find("set title 'one'.\"\\n\".'two'") != std::string::npos);
  BOOST_CHECK(head.find("2 with points pt 7 lc rgb 'black' title 'm'") != std::string::npos);
  BOOST_CHECK(head.find("2 with lines " + bridge::truth_style() + " title 'a'") != std::string::npos);
  BOOST_CHECK_EQUAL(bridge::canvas_height(1200, 11, rows, 100.0, legend, 2) - bridge::canvas_height(1200, 11, rows, 100.0, legend), 22);
  // Estimates from noisy measurements: translucent and thinner; clean ones the series style.
  BOOST_CHECK_EQUAL(bridge::estimate_style(1, false), bridge::series_style(1));
  BOOST_CHECK_EQUAL(bridge::estimate_style(1, true), bridge::series_style(1, 1.3, true));
  BOOST_CHECK_EQUAL(bridge::vertical_line(2.5, "lw 1"), "set arrow from first 2.5, graph 0 to first 2.5, graph 1 nohead front lw 1\n");
}
