// The one gnuplot driver of moto (figures of `moto paper`, `moto observers`, `moto modes --plot`,
// the danger and campaign benchmarks): a script is run by gnuplot (Debian package gnuplot-nox,
// installed by scripts/setup.sh; its pngcairo and svg terminals are used) with each output going to
// a temporary file next to its target, which is written to the target (moto::io::write_file_atomic)
// only when gnuplot succeeded, so a figure on disk is complete.
// Data travel inside the script as datablocks ($name << EOD ... EOD), parsed once by gnuplot.
// draw_png_and_svg runs its figures in one long-lived gnuplot per calling thread (a worker draws
// all its figures in one process: half a figure's gnuplot CPU is a process's start-up), each
// after a preamble that brings gnuplot to a fresh process's state, so a figure's bytes do not
// depend on what its process drew before (docs/benchmarks.md, "One gnuplot per worker thread");
// draw_png, whose caller sets the terminal, runs a gnuplot of its own.
#pragma once

#include <string>

namespace moto::bridge {

/// [s] Default bound on one figure's gnuplot (draw_png, draw_png_and_svg): a gnuplot that has not
/// finished the figure by then is killed (SIGKILL) and the figure fails as any failed figure. The
/// costliest figures, the paper suite's, take about 0.5 s of gnuplot CPU (docs/paper_suite.md,
/// "Figures"; a danger figure 0.12 s, docs/benchmarks.md); 16 runnable jobs on 2 cores stretch that
/// 8-fold to 4 s of wall: 60 s is 15 times that, so only a hung gnuplot reaches it, and no worker is
/// blocked for longer.
inline constexpr double kFigureTimeoutDefault = 60.0;

/// [s] The largest bound set_figure_timeout takes: a day (the poll's millisecond count stays an int).
inline constexpr double kFigureTimeoutMax = 86400.0;

/// Sets the bound [s] on each figure's gnuplot drawn after the call, in every thread (seconds in
/// (0, kFigureTimeoutMax]; kFigureTimeoutDefault until set). Throws std::invalid_argument otherwise.
void set_figure_timeout(double seconds);
/// The bound [s] in force.
double figure_timeout();

/// s as a gnuplot single-quoted string ('' stands for one quote).
std::string gnuplot_quote(const std::string& s);

/// Draws `png`: writes `setup` (datablocks, terminal: everything before the output is set), then
/// "set output <temporary png>", `body`, "set output" to a temporary script next to png and runs
/// gnuplot on it. Temporaries are removed on every path. Throws std::runtime_error naming png,
/// gnuplot's exit status and its messages when gnuplot is missing or fails, or is killed after
/// figure_timeout() seconds without finishing (the message says so).
void draw_png(const std::string& png, const std::string& setup, const std::string& body);

/// Canvas of a figure: size [px] (the SVG's size in its own pixel units) and the base font size [pt].
struct FigureCanvas {
  int width = 1200, height = 800;
  int font_pt = 11;
};

/// `png` with its extension replaced by ".svg" (the SVG drawn beside the PNG).
std::string svg_path(const std::string& png);

/// Draws the same `body` to `png` (pngcairo) and to svg_path(png) (svg) in the calling thread's
/// gnuplot: `data` (datablocks) is parsed once, then per terminal: terminal, output, `body`,
/// "set output". The body must not set the terminal nor the svg background (`set termoption`
/// of anything else is undone for the next figure), nor what `reset session` leaves for the next
/// figure: `set linetype`, `set encoding`, `set decimalsign`, `set locale`, `set fit`,
/// `set loadpath`, `cd`, or a `set table` left open. Both files are written atomically after
/// gnuplot succeeded; errors as draw_png, the status being gnuplot's error number, 127 when it
/// cannot be started or its wait status when it ended during the figure (a failed figure's gnuplot is ended, the thread's next
/// figure starts a new one).
void draw_png_and_svg(const std::string& png, const FigureCanvas& canvas, const std::string& data,
                      const std::string& body);

}  // namespace moto::bridge
