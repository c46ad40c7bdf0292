// One long-lived gnuplot process, fed figure scripts one after the other (moto/bridge/gnuplot.hpp,
// draw_png_and_svg): it saves each figure a gnuplot start-up (process, 82 shared libraries, fonts)
// and the page faults of a fresh heap (docs/benchmarks.md, "One gnuplot per worker thread").
// A script must itself bring gnuplot to the state a fresh process has (gnuplot.cpp's preamble):
// the session only runs it and says whether gnuplot reported an error.
#pragma once

#include <string>
#include <sys/types.h>

namespace moto::bridge::detail {

class GnuplotSession {
 public:
  /// Starts `gnuplot` (found on PATH) reading commands from a socket. Throws std::runtime_error
  /// (its message: why, e.g. no gnuplot on PATH) when it cannot be started.
  GnuplotSession();
  /// Closes gnuplot's input (it exits at the end of it) and reaps the process.
  ~GnuplotSession();
  GnuplotSession(const GnuplotSession&) = delete;
  GnuplotSession& operator=(const GnuplotSession&) = delete;

  /// Runs the script file `script` (`load`) and waits until gnuplot has finished it. Returns
  /// gnuplot's error number after it (GPVAL_ERRNO: 0 when no command failed; -1 when gnuplot
  /// died, its wait status in `died_status`); `messages` gets everything gnuplot printed meanwhile.
  /// A gnuplot that has not finished the script within `timeout_s` seconds is killed (SIGKILL):
  /// -1 too, `timed_out` set.
  int run(const std::string& script, std::string& messages, int& died_status, double timeout_s, bool& timed_out);

 private:
  pid_t pid_ = -1;
  int in_ = -1;   // our end of gnuplot's stdin (a socket: writes to a dead gnuplot fail, no SIGPIPE)
  int out_ = -1;  // our end of gnuplot's stdout and stderr (one pipe; stdout is block-buffered, so its
                  // text may come after the end marker: messages are for people, never parsed)
  unsigned long scripts_ = 0;  // scripts run: each end marker is unique
  std::string pending_;        // bytes read past the last complete line
};

}  // namespace moto::bridge::detail
