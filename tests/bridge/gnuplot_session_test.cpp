// Tests of the gnuplot driver's long-lived process (bridge/core/src/gnuplot.cpp, draw_png_and_svg;
// gnuplot_session.hpp): a figure drawn after another one in the same gnuplot has the bytes (PNG and
// SVG) of the same figure drawn by a fresh gnuplot, in both orders of two figures of different
// kinds; a failing script throws one error naming the figure, leaves no file behind, and the next
// figure of the thread is drawn as by a fresh gnuplot; the figure header's legend, sampled at two
// points (figure_layout.cpp, PanelGrid::begin), has the bytes of the legend sampled at gnuplot's
// 100, and the panels after it are sampled at 100 again. Each std::thread has a gnuplot of its own,
// so a figure drawn first in a new thread is a figure drawn alone.
#define BOOST_TEST_MODULE gnuplot_session_test
#include <boost/test/unit_test.hpp>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <thread>
#include <unistd.h>
#include <utility>
#include <vector>

#include "../support/figure_files.hpp"
#include "moto/bridge/figure_layout.hpp"
#include "moto/bridge/gnuplot.hpp"

namespace fs = std::filesystem;
using moto::test::file_bytes;

namespace {

/// One figure: its datablocks and body (the driver's arguments), drawn to `<dir>/<name>.png`.
struct Figure {
  std::string name, data, body;
  moto::bridge::FigureCanvas canvas;
};

/// A danger-like figure: two panels of a multiplot, translucent rgb curves, dashed lines, labels
/// in colour, an arrow, markers, a shaded rectangle; everything it sets stays set at its end.
Figure panels() {
  Figure f;
  f.name = "panels";
  f.canvas.width = 700, f.canvas.height = 500;
  f.data = "$a << EOD\n0 0\n1 0.8\n2 0.2\n3 1.5\n4 -0.3\nEOD\n$w << EOD\n1 1 0.5 0\n2.5 1 1 1\nEOD\n";
  f.body =
      "set termoption noenhanced\nset multiplot\n"
      "set origin 0,0.5\nset size 1,0.5\nset title 'lean phi' font ',14'\nset xrange [0:4]\n"
      "set arrow from first 2, graph 0 to first 2, graph 1 nohead front lw 2.5 lc rgb '#B00000' dt 1\n"
      "set label 1 'impact' at first 2, graph 0.9 right front tc rgb '#B00000'\n"
      "plot $a using 1:2 with lines lw 1.3 lc rgb '#8C0072B2' dt 2 notitle, 1 with lines lw 1.5 lc rgb '#B00000' dt 3 notitle\n"
      "unset label\nset origin 0,0\nset size 1,0.5\nset yrange [0.5:1.5]\nset ytics ('imu' 1)\n"
      "set object 1 rect from graph 0, graph 0 to first 1, graph 1 behind fc rgb '#e8e8e8' fs solid noborder\n"
      "plot $w using 1:2:3:(0) with vectors nohead lw 5 lc rgb '#0072B2' notitle, "
      "$w using 1:2 with points pt 11 ps 1.4 lc rgb '#0072B2' notitle\n"
      "unset multiplot\n";
  return f;
}

/// A figure of another kind, meant to leave gnuplot's state as unlike a fresh one as a body may:
/// enhanced text, a rotated right-aligned boxed rgba label, default line-type colours (its last
/// curve's a line type's, not an rgb one), a filled pattern, wide dashed lines, changed terminal
/// options (line width, dash length, font scale), axis settings and a wide translucent dashed
/// arrow in front, all left set.
Figure other_kind() {
  Figure f;
  f.name = "other";
  f.data = "$b << EOD\n0 1\n1 3\n2 2\nEOD\n";
  f.body =
      "set termoption linewidth 2\nset termoption dashlength 2\nset termoption fontscale 1.3\n"
      "set xlabel 'x_{1}^2' enhanced\nset logscale y\nset grid\nset key top left box\n"
      "set label 2 'R^2' at graph 0.5, graph 0.5 right rotate by 90 tc rgb '#80FF0000' front boxed\n"
      "set arrow 3 from graph 0, graph 0 to graph 1, graph 1 nohead front lw 3 lc rgb '#40FF8000' dt 2\n"
      "plot $b using 1:2 with filledcurves y1=1 fs pattern 3 title 'fill', $b using 1:2 with linespoints lw 3 dt 4 pt 7 title 'a_b', "
      "x + 1 title 'line'\n";
  return f;
}

/// The PNG and SVG bytes of `figures` drawn in this order by one new thread (one gnuplot) in `dir`.
std::vector<std::pair<std::string, std::string>> draw_in_one_gnuplot(const fs::path& dir, const std::vector<Figure>& figures) {
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::vector<std::pair<std::string, std::string>> bytes;
  std::string error;
  std::thread t([&] {
    try {
      for (const Figure& f : figures) {
        const std::string png = (dir / (f.name + ".png")).string();
        moto::bridge::draw_png_and_svg(png, f.canvas, f.data, f.body);
        bytes.emplace_back(file_bytes(png), file_bytes(moto::bridge::svg_path(png)));
      }
    } catch (const std::exception& e) {
      error = e.what();
    }
  });
  t.join();
  BOOST_REQUIRE_MESSAGE(error.empty(), error);
  return bytes;
}

/// The PNG and SVG bytes of `f` drawn by a fresh gnuplot process from the driver's script of one
/// process per figure (the datablocks, then per terminal: terminal, output, body, "set output"),
/// without any preamble: the bytes every figure had before the driver reused its gnuplot.
std::pair<std::string, std::string> draw_by_fresh_gnuplot(const fs::path& dir, const Figure& f) {
  fs::create_directories(dir);
  const std::string size = " size " + std::to_string(f.canvas.width) + "," + std::to_string(f.canvas.height);
  const std::string font = " font 'sans," + std::to_string(f.canvas.font_pt) + "'\n";
  const fs::path png = dir / (f.name + ".png"), svg = dir / (f.name + ".svg"), gp = dir / (f.name + ".gp");
  {
    std::ofstream s(gp);
    s << f.data << "set terminal pngcairo" << size << font << "set output " << moto::bridge::gnuplot_quote(png.string()) << "\n"
      << f.body << "set output\nset terminal svg" << size << " fixed" << font << "set output "
      << moto::bridge::gnuplot_quote(svg.string()) << "\n" << f.body << "set output\n";
  }
  BOOST_REQUIRE(std::system(("gnuplot " + moto::bridge::gnuplot_quote(gp.string()) + " 2> /dev/null").c_str()) == 0);
  return {file_bytes(png), file_bytes(svg)};
}

bool have_gnuplot() { return std::system("command -v gnuplot > /dev/null 2>&1") == 0; }

const fs::path kDir = fs::temp_directory_path() / ("moto_gnuplot_session_test_" + std::to_string(::getpid()));

}  // namespace

BOOST_AUTO_TEST_CASE(a_figure_after_another_has_the_bytes_of_the_figure_drawn_alone) {
  // scripts/setup.sh installs gnuplot; a machine without it fails here rather than passing unseen.
  BOOST_REQUIRE_MESSAGE(have_gnuplot(), "no gnuplot on PATH (Debian package gnuplot-nox)");
  const Figure a = panels(), b = other_kind();
  const auto a_alone = draw_in_one_gnuplot(kDir / "a", {a}), b_alone = draw_in_one_gnuplot(kDir / "b", {b});
  // Drawn first by the driver's gnuplot: as by a fresh gnuplot without the driver's preamble.
  BOOST_TEST((a_alone[0] == draw_by_fresh_gnuplot(kDir / "fresh", a)));
  BOOST_TEST((b_alone[0] == draw_by_fresh_gnuplot(kDir / "fresh", b)));
  BOOST_REQUIRE(moto::test::is_png(a_alone[0].first) && moto::test::is_svg(a_alone[0].second));
  BOOST_REQUIRE(moto::test::is_png(b_alone[0].first) && moto::test::is_svg(b_alone[0].second));
  BOOST_REQUIRE(a_alone[0].second != b_alone[0].second);  // two different figures
  const auto ab = draw_in_one_gnuplot(kDir / "ab", {a, b}), ba = draw_in_one_gnuplot(kDir / "ba", {b, a});
  // Exact bytes: the outputs must not depend on what the process drew before (--jobs, --only).
  BOOST_TEST((ab[1].first == b_alone[0].first), "PNG of the other kind after the panels");
  BOOST_TEST((ab[1].second == b_alone[0].second), "SVG of the other kind after the panels");
  BOOST_TEST((ba[1].first == a_alone[0].first), "PNG of the panels after the other kind");
  BOOST_TEST((ba[1].second == a_alone[0].second), "SVG of the panels after the other kind");
  // The same figure twice in one gnuplot: the second as the first.
  const auto aa = draw_in_one_gnuplot(kDir / "aa", {a, a});
  BOOST_TEST((aa[1] == a_alone[0]));
  // No temporary (script, outputs) left next to the figures.
  for (const char* d : {"a", "b", "ab", "ba", "aa"})
    for (const auto& e : fs::directory_iterator(kDir / d))
      BOOST_TEST(e.path().string().find(".tmp.") == std::string::npos, e.path().string());
  fs::remove_all(kDir);
}

BOOST_AUTO_TEST_CASE(a_failing_script_names_the_figure_and_the_next_figure_is_drawn_as_alone) {
  // scripts/setup.sh installs gnuplot; a machine without it fails here rather than passing unseen.
  BOOST_REQUIRE_MESSAGE(have_gnuplot(), "no gnuplot on PATH (Debian package gnuplot-nox)");
  const Figure a = panels();
  const auto a_alone = draw_in_one_gnuplot(kDir / "a", {a});
  const fs::path dir = kDir / "fail";
  fs::create_directories(dir);
  std::string error;
  std::pair<std::string, std::string> after;
  std::thread t([&] {
    const std::string bad = (dir / "bad.png").string();
    try {
      // Half a multiplot, then an undefined variable: gnuplot stops the script there.
      moto::bridge::draw_png_and_svg(bad, a.canvas, a.data, "set multiplot\nplot $a using 1:2 with lines\nplot no_such_variable\n");
    } catch (const std::runtime_error& e) {
      error = e.what();
    }
    try {  // an exception must not escape the thread (std::terminate); an empty `after` fails below
      const std::string png = (dir / "panels.png").string();
      moto::bridge::draw_png_and_svg(png, a.canvas, a.data, a.body);
      after = {file_bytes(png), file_bytes(moto::bridge::svg_path(png))};
    } catch (const std::exception& e) {
      BOOST_TEST_MESSAGE(std::string("the figure after the failure threw: ") + e.what());
    }
  });
  t.join();
  BOOST_TEST(error.find("gnuplot failed") != std::string::npos, error);
  BOOST_TEST(error.find((dir / "bad.png").string()) != std::string::npos, error);  // names the figure
  BOOST_TEST(error.find("no_such_variable") != std::string::npos, error);          // and gnuplot's message
  BOOST_TEST(!fs::exists(dir / "bad.png"));
  BOOST_TEST(!fs::exists(dir / "bad.svg"));
  for (const auto& e : fs::directory_iterator(dir))
    BOOST_TEST(e.path().string().find(".tmp.") == std::string::npos, e.path().string());
  BOOST_TEST((after == a_alone[0]));
  fs::remove_all(kDir);
}

BOOST_AUTO_TEST_CASE(the_legend_sampled_at_two_points_has_the_bytes_of_the_legend_sampled_at_100) {
  // scripts/setup.sh installs gnuplot; a machine without it fails here rather than passing unseen.
  BOOST_REQUIRE_MESSAGE(have_gnuplot(), "no gnuplot on PATH (Debian package gnuplot-nox)");
  Figure f;
  f.name = "legend";
  f.canvas.width = 700, f.canvas.height = 500;
  f.data = "$a << EOD\n0 0.2\n1 0.8\n2 0.4\nEOD\n";
  // A legend of both kinds of entry (a dashed line, a marker) over one panel whose constant
  // function is in range: its path has one point per sample, so the panel's SVG shows the sampling.
  const std::vector<moto::bridge::LegendEntry> legend{{"a dashed curve", "lw 2 lc rgb '#0072B2' dt 2"},
                                                      {"a marker", "pt 11 ps 1.4 lc rgb 'black'", "points"}};
  const moto::bridge::PanelGrid grid(f.canvas, {moto::bridge::GridRow{}}, 1, legend);
  f.body = grid.begin("legend over one panel") + grid.place(0, 0) +
           "plot $a using 1:2 with lines notitle, 0.5 with lines lw 1.5 lc rgb '#B00000' dt 3 notitle\n" +
           moto::bridge::PanelGrid::end();
  // The same figure with gnuplot's sampling (100) throughout, every `set samples` line taken out:
  // the header as it was drawn before.
  BOOST_REQUIRE(f.body.find("set samples 2\n") != std::string::npos);
  Figure at_100 = f;
  for (std::size_t at; (at = at_100.body.find("set samples ")) != std::string::npos;)
    at_100.body.erase(at, at_100.body.find('\n', at) + 1 - at);
  const auto drawn = draw_in_one_gnuplot(kDir / "legend", {f});
  BOOST_REQUIRE(moto::test::is_png(drawn[0].first) && moto::test::is_svg(drawn[0].second));
  const auto fresh = draw_by_fresh_gnuplot(kDir / "fresh", at_100);
  BOOST_TEST((drawn[0].first == fresh.first), "PNG");
  BOOST_TEST((drawn[0].second == fresh.second), "SVG");
  fs::remove_all(kDir);
}

// A hung gnuplot (here a script looping for minutes: no child process, as a gnuplot stuck in its own
// code) is killed at the figure's bound, in the long-lived session (draw_png_and_svg) and in a gnuplot
// of its own (draw_png): the figure fails naming the bound, nothing is left half-written, and the
// thread's next figure is drawn as alone. The bound, 1 s here, is met within 1 s + 2 s of slack (the
// poll's millisecond rounding, the kill and the reap take milliseconds; a loaded machine's scheduling
// up to a second or two), far below the loop's minutes.
BOOST_AUTO_TEST_CASE(a_hung_gnuplot_is_killed_at_the_figure_bound) {
  BOOST_REQUIRE_MESSAGE(have_gnuplot(), "no gnuplot on PATH (Debian package gnuplot-nox)");
  BOOST_TEST(moto::bridge::figure_timeout() == moto::bridge::kFigureTimeoutDefault);
  BOOST_CHECK_THROW(moto::bridge::set_figure_timeout(0.0), std::invalid_argument);
  BOOST_CHECK_THROW(moto::bridge::set_figure_timeout(std::nan("")), std::invalid_argument);
  BOOST_CHECK_THROW(moto::bridge::set_figure_timeout(moto::bridge::kFigureTimeoutMax * 2), std::invalid_argument);
  const Figure a = panels();
  const auto a_alone = draw_in_one_gnuplot(kDir / "a", {a});
  const fs::path dir = kDir / "hung";
  fs::create_directories(dir);
  const std::string hang = "do for [i=1:2000000000] { x = i }\n";
  moto::bridge::set_figure_timeout(1.0);
  std::string session_error, alone_error;
  double session_s = 0.0, alone_s = 0.0;
  std::pair<std::string, std::string> after;
  std::thread t([&] {
    const auto t0 = std::chrono::steady_clock::now();
    try {
      moto::bridge::draw_png_and_svg((dir / "hung.png").string(), a.canvas, a.data, hang + a.body);
    } catch (const std::runtime_error& e) {
      session_error = e.what();
    }
    const auto t1 = std::chrono::steady_clock::now();
    try {
      moto::bridge::draw_png((dir / "alone.png").string(), "set terminal pngcairo size 100,100\n", hang + "plot x\n");
    } catch (const std::runtime_error& e) {
      alone_error = e.what();
    }
    const auto t2 = std::chrono::steady_clock::now();
    session_s = std::chrono::duration<double>(t1 - t0).count();
    alone_s = std::chrono::duration<double>(t2 - t1).count();
    moto::bridge::set_figure_timeout(moto::bridge::kFigureTimeoutDefault);
    try {
      const std::string png = (dir / "panels.png").string();
      moto::bridge::draw_png_and_svg(png, a.canvas, a.data, a.body);
      after = {file_bytes(png), file_bytes(moto::bridge::svg_path(png))};
    } catch (const std::exception& e) {
      BOOST_TEST_MESSAGE(std::string("the figure after the hung one threw: ") + e.what());
    }
  });
  t.join();
  moto::bridge::set_figure_timeout(moto::bridge::kFigureTimeoutDefault);
  for (const std::string* e : {&session_error, &alone_error}) {
    BOOST_TEST(e->find("gnuplot killed after 1 s") != std::string::npos, *e);
    BOOST_TEST(e->find("; Killed") == std::string::npos, *e);  // the shell's own line (timeout without --foreground)
    BOOST_TEST(e->find((dir).string()) != std::string::npos, *e);  // names the figure
  }
  BOOST_TEST(session_s < 3.0, session_s);
  BOOST_TEST(alone_s < 3.0, alone_s);
  for (const char* f : {"hung.png", "hung.svg", "alone.png"}) BOOST_TEST(!fs::exists(dir / f), f);
  for (const auto& e : fs::directory_iterator(dir))
    BOOST_TEST(e.path().string().find(".tmp.") == std::string::npos, e.path().string());
  BOOST_TEST((after == a_alone[0]));
  fs::remove_all(kDir);
}
