// Figures like the paper's Fig. 10-13: one panel per state, plant truth against each observer
// setting, drawn by gnuplot (Debian package gnuplot-nox, pngcairo terminal) from the run's data
// (the same numbers as truth.csv and estimate.csv, to 7 digits). The script and the PNG go to
// temporary names and the PNG is renamed when gnuplot succeeded, so a figure on disk is complete.
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <unistd.h>

#include "moto/estimator/state.hpp"
#include "suite_internal.hpp"

namespace moto::suite {

namespace {
/// gnuplot single-quoted string: only ' needs escaping (as '').
std::string quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("''") : std::string(1, c);
  return q + "'";
}
}  // namespace

void plot_states(const std::string& png, const std::string& title, const std::vector<double>& t,
                 const std::vector<State>& truth, const std::vector<Curve>& estimates) {
  namespace fs = std::filesystem;
  for (const Curve& c : estimates)
    if (!c.X || c.X->size() != t.size()) throw std::invalid_argument("plot_states: curve '" + c.label + "' has a wrong length");
  if (truth.size() != t.size()) throw std::invalid_argument("plot_states: truth has a wrong length");
  const std::string tag = ".tmp." + std::to_string(::getpid());
  const std::string tmp_png = png + tag + ".png";
  const std::string script = png + tag + ".gp";
  {
    std::ofstream gp(script);
    if (!gp) throw std::runtime_error("cannot write the gnuplot script " + script);
    // The data go into the script once as a datablock (column 1: time; then 14 truth columns,
    // then 14 per estimate), parsed once by gnuplot; 7 significant digits are below a pixel.
    gp << "$data << EOD\n";
    char buf[32];
    for (std::size_t k = 0; k < t.size(); ++k) {
      std::snprintf(buf, sizeof buf, "%.7g", t[k]);
      gp << buf;
      auto put = [&](const State& X) {
        for (int i = 0; i < ix::n; ++i) {
          std::snprintf(buf, sizeof buf, " %.7g", X(i));
          gp << buf;
        }
      };
      put(truth[k]);
      for (const Curve& c : estimates) put((*c.X)[k]);
      gp << '\n';
    }
    gp << "EOD\n"
       << "set terminal pngcairo size 1500,1750 font ',9'\n"
       << "set output " << quote(tmp_png) << "\n"
       << "set key top right invert font ',8'\n"  // plotted back to front, listed front to back
       << "set grid\n"
       << "set xlabel 'time [s]'\n"
       << "set multiplot layout 5,3 title " << quote(title + " (black: plant truth)") << " noenhanced\n";
    static const char* kColors[] = {"#d62728", "#1f77b4", "#2ca02c", "#9467bd"};
    for (int i = 0; i < ix::n; ++i) {
      // Estimates first, the last setting at the back, so the noise-free settings and the truth
      // (drawn last) stay visible over the noisy IMU curve.
      gp << "set title " << quote(std::string(kStateNames[i]) + " [" + kStateUnits[i] + "]") << " noenhanced\n"
         << "plot ";
      for (std::size_t e = estimates.size(); e-- > 0;)
        gp << "$data using 1:" << (2 + ix::n * (1 + e) + i) << " with lines dt " << (e + 2) << " lw 1.5 lc rgb '"
           << kColors[e % 4] << "' title " << quote(estimates[e].label) << " noenhanced, ";
      gp << "$data using 1:" << (2 + i) << " with lines lw 2 lc rgb 'black' title 'plant'\n";
    }
    gp << "unset multiplot\nset output\n";
    if (!gp) throw std::runtime_error("cannot write the gnuplot script " + script);
  }
  const std::string cmd = "gnuplot " + quote(script) + " 2>&1";
  std::string out;
  int status = -1;
  if (FILE* p = ::popen(cmd.c_str(), "r")) {
    char buf[512];
    while (std::fgets(buf, sizeof buf, p)) out += buf;
    status = ::pclose(p);
  }
  std::error_code ec;
  fs::remove(script, ec);
  if (status != 0 || !fs::exists(tmp_png)) {
    fs::remove(tmp_png, ec);
    throw std::runtime_error("gnuplot failed (status " + std::to_string(status) + ") drawing " + png +
                             (out.empty() ? std::string() : ": " + out) +
                             "; install gnuplot (scripts/setup.sh does) or run with --no-figures");
  }
  fs::rename(tmp_png, png);
}

}  // namespace moto::suite
