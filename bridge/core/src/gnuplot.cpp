#include "moto/bridge/gnuplot.hpp"

#include <atomic>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <sys/wait.h>
#include <unistd.h>
#include <utility>
#include <vector>

#include "gnuplot_session.hpp"
#include "moto/io/atomic_file.hpp"

namespace moto::bridge {

namespace fs = std::filesystem;

std::string gnuplot_quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("''") : std::string(1, c);
  return q + "'";
}

std::string svg_path(const std::string& png) { return fs::path(png).replace_extension(".svg").string(); }

namespace {

/// One output of a script: gnuplot writes `tmp`, which becomes `target`.
struct Output {
  std::string tmp, target;
};

/// How a script file is run: gnuplot's status (0: success) and everything it printed.
struct Ran {
  int status = -1;
  std::string messages;
};

/// [s] The bound on a figure's gnuplot (set_figure_timeout), read by every drawing thread.
std::atomic<double> g_figure_timeout{kFigureTimeoutDefault};

std::string killed_after(double timeout_s) {
  std::ostringstream os;
  os << "gnuplot killed after " << timeout_s << " s without finishing the figure (the bound set_figure_timeout() sets)";
  return os.str();
}

/// A gnuplot process of its own for `script` (draw_png: its caller's setup sets the terminal), under
/// coreutils' timeout: killed (SIGKILL; timeout's exit status 137) at the figure's bound; --foreground
/// keeps gnuplot in the caller's process group, so a Ctrl-C still reaches it.
Ran run_alone(const std::string& script) {
  Ran r;
  const double bound = g_figure_timeout.load();
  std::ostringstream cmd;
  cmd.precision(17);
  cmd << "timeout --foreground --signal=KILL " << bound << " gnuplot " << gnuplot_quote(script) << " 2>&1";
  if (FILE* p = ::popen(cmd.str().c_str(), "r")) {
    char buf[512];
    while (std::fgets(buf, sizeof buf, p)) r.messages += buf;
    r.status = ::pclose(p);
    if (WIFEXITED(r.status) && WEXITSTATUS(r.status) == 137) r.messages = killed_after(bound) + (r.messages.empty() ? "" : "; " + r.messages);
  }
  return r;
}

/// The calling thread's long-lived gnuplot (gnuplot_session.hpp), started on first use and
/// dropped after a failure (a failed script may leave it in any state; the next one starts anew).
thread_local std::unique_ptr<detail::GnuplotSession> t_session;

/// `script` in the calling thread's gnuplot; status: gnuplot's error number (GPVAL_ERRNO), or
/// its wait status when it died, or 127 (as a shell's) when it cannot be started.
Ran run_in_session(const std::string& script) {
  Ran r;
  try {
    if (!t_session) t_session = std::make_unique<detail::GnuplotSession>();
  } catch (const std::runtime_error& e) {
    r.status = 127;
    r.messages = e.what();
    return r;
  }
  int died_status = 0;
  bool timed_out = false;
  const double bound = g_figure_timeout.load();
  try {
    r.status = t_session->run(script, r.messages, died_status, bound, timed_out);
  } catch (...) {  // a session in an unknown state is never reused
    t_session.reset();
    throw;
  }
  if (r.status < 0) {
    r.status = died_status != 0 ? died_status : -1;
    r.messages = (timed_out ? killed_after(bound) : "gnuplot ended during the figure (wait status " + std::to_string(r.status) + ")") +
                 (r.messages.empty() ? std::string() : "; " + r.messages);
  }
  if (r.status != 0) t_session.reset();
  return r;
}

/// Runs `script_text` (written to a temporary script next to `first`, the figure named in
/// messages) by `runner`; then moves every output's temporary to its target through the atomic
/// writer. Temporaries are removed on every path.
void run_gnuplot(const std::string& first, const std::string& script_text, const std::vector<Output>& outputs,
                 Ran (*runner)(const std::string&)) {
  const std::string script = first + ".tmp." + std::to_string(::getpid()) + ".gp";
  std::error_code ec;
  auto remove_tmps = [&] {
    for (const Output& o : outputs) fs::remove(o.tmp, ec);
  };
  {
    std::ofstream gp(script);
    if (!gp) throw std::runtime_error("cannot write the gnuplot script " + script);
    gp << script_text;
    if (!gp) {
      gp.close();
      fs::remove(script, ec);
      throw std::runtime_error("cannot write the gnuplot script " + script);
    }
  }
  Ran r;
  try {
    r = runner(script);
  } catch (...) {
    fs::remove(script, ec);
    remove_tmps();
    throw;
  }
  fs::remove(script, ec);
  bool all = true;
  for (const Output& o : outputs) all = all && fs::exists(o.tmp);
  if (r.status != 0 || !all) {
    remove_tmps();
    throw std::runtime_error("gnuplot failed (status " + std::to_string(r.status) + ") drawing " + first +
                             (r.messages.empty() ? std::string() : ": " + r.messages) +
                             (r.status == 127 || (WIFEXITED(r.status) && WEXITSTATUS(r.status) == 127)  // not started (a shell's 127)
                                  ? "; install gnuplot (Debian package gnuplot-nox; scripts/setup.sh does)"
                                  : ""));
  }
  // gnuplot's own outputs are the temporaries; the figures reach their targets through the one atomic writer.
  try {
    for (const Output& o : outputs) {
      std::string bytes;
      {
        std::ifstream in(o.tmp, std::ios::binary);
        bytes.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
      }
      io::write_file_atomic(o.target, [&bytes](std::ostream& os) { os.write(bytes.data(), static_cast<std::streamsize>(bytes.size())); });
    }
  } catch (...) {
    remove_tmps();
    throw;
  }
  remove_tmps();
}

std::string tmp_name(const std::string& target, const char* ext) {
  return target + ".tmp." + std::to_string(::getpid()) + ext;
}

}  // namespace

void set_figure_timeout(double seconds) {
  if (!(std::isfinite(seconds) && seconds > 0.0 && seconds <= kFigureTimeoutMax))
    throw std::invalid_argument("set_figure_timeout: seconds in (0, " + std::to_string(kFigureTimeoutMax) + "], got " +
                                std::to_string(seconds));
  g_figure_timeout.store(seconds);
}

double figure_timeout() { return g_figure_timeout.load(); }

void draw_png(const std::string& png, const std::string& setup, const std::string& body) {
  const Output o{tmp_name(png, ".png"), png};
  run_gnuplot(png, setup + "set output " + gnuplot_quote(o.tmp) + "\n" + body + "set output\n", {o}, run_alone);
}

namespace {

// What a figure drawn in a long-lived gnuplot (gnuplot_session.hpp) starts with, so that its bytes
// are those of the figure drawn by a fresh gnuplot whatever that gnuplot drew before (gnuplot
// 5.4's terminals keep state from one output to the next; docs/benchmarks.md, "One gnuplot per
// worker thread"; tests/bridge/gnuplot_session_test.cpp draws figures in both orders):
// - `reset session`: every setting, variable and datablock as at start-up, except what gnuplot's
//   `reset` leaves (the line types' other properties, encoding, decimal sign, locale, fit
//   settings, load path), the working directory and an open `set table`: no figure touches them
//   (the header's rule);
// - an empty svg page to /dev/null (`set multiplot` / `unset multiplot`: nothing drawn). The svg
//   terminal draws a page's first group in the colour mode the previous page ended with (an rgb
//   or line-type stroke instead of currentColor), and its page start sets the default mode: the
//   empty page leaves it at the default, as a fresh process has it. Its `set terminal svg` gives
//   every option the figure's own `set terminal svg` keeps from the terminal's previous use
//   (a body's `set termoption` included) at its default; the background excepted, which no
//   option resets: no figure may set it.
const char* const kFreshState =
    "reset session\n"
    "set terminal svg size 100,100 fixed font 'sans,11' enhanced butt linewidth 1 dashlength 1 fontscale 1\n"
    "set output '/dev/null'\nset multiplot\nunset multiplot\nset output\n";

// Every option of the png terminal at its default but the size and font: `set terminal` keeps an
// option it is not given from the terminal's previous use (a body's `set termoption` included).
const char* const kPngOptions = " enhanced color solid notransparent nocrop background '#ffffff' butt linewidth 1 dashlength 1 pointscale 1 fontscale 1";

}  // namespace

void draw_png_and_svg(const std::string& png, const FigureCanvas& c, const std::string& data, const std::string& body) {
  const Output p{tmp_name(png, ".png"), png}, s{tmp_name(png, ".svg"), svg_path(png)};
  const std::string size = " size " + std::to_string(c.width) + "," + std::to_string(c.height);
  const std::string font = " font 'sans," + std::to_string(c.font_pt) + "'";
  std::ostringstream gp;
  gp << kFreshState << data << "set terminal pngcairo" << size << font << kPngOptions << "\n"
     << "set output " << gnuplot_quote(p.tmp) << "\n" << body << "set output\n"
     // The svg terminal: fixed size (the PNG's), the same font; `body` is drawn again from the parsed data.
     << "set terminal svg" << size << " fixed" << font << "\n"
     << "set output " << gnuplot_quote(s.tmp) << "\n" << body << "set output\n";
  run_gnuplot(png, gp.str(), {p, s}, run_in_session);
}

}  // namespace moto::bridge
