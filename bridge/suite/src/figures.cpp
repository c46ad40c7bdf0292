// Figures like the paper's Fig. 10-13: one panel per state, plant truth against each observer
// setting, drawn by the gnuplot driver (moto/bridge/gnuplot.hpp) from the run's data (the same
// numbers as truth.csv and estimate.csv, to 7 digits).
#include <cstdio>
#include <sstream>
#include <stdexcept>

#include "moto/bridge/gnuplot.hpp"
#include "moto/estimator/state.hpp"
#include "suite_internal.hpp"

namespace moto::suite {

namespace {

using bridge::gnuplot_quote;

/// The datablock $data: column 1 time, then 14 truth columns, then 14 per estimate; 7 significant
/// digits are below a pixel.
std::string datablock(const std::vector<double>& t, const std::vector<State>& truth,
                      const std::vector<Curve>& estimates) {
  std::ostringstream gp;
  gp << "$data << EOD\n";
  char buf[32];
  auto put = [&](const State& X) {
    for (int i = 0; i < ix::n; ++i) {
      std::snprintf(buf, sizeof buf, " %.7g", X(i));
      gp << buf;
    }
  };
  for (std::size_t k = 0; k < t.size(); ++k) {
    std::snprintf(buf, sizeof buf, "%.7g", t[k]);
    gp << buf;
    put(truth[k]);
    for (const Curve& c : estimates) put((*c.X)[k]);
    gp << '\n';
  }
  gp << "EOD\n";
  return gp.str();
}

}  // namespace

void plot_states(const std::string& png, const std::string& title, const std::vector<double>& t,
                 const std::vector<State>& truth, const std::vector<Curve>& estimates, const std::vector<int>& states) {
  for (const Curve& c : estimates)
    if (!c.X || c.X->size() != t.size()) throw std::invalid_argument("plot_states: curve '" + c.label + "' has a wrong length");
  if (truth.size() != t.size()) throw std::invalid_argument("plot_states: truth has a wrong length");
  const int cols = states.size() < 3 ? static_cast<int>(states.size()) : (states.size() == 4 ? 2 : 3);
  const int rows = static_cast<int>((states.size() + cols - 1) / cols);
  const std::string setup = datablock(t, truth, estimates) + "set terminal pngcairo size " + std::to_string(500 * cols) +
                            "," + std::to_string(350 * rows) + " font ',9'\n";
  std::ostringstream gp;
  gp << "set key top right invert font ',8'\n"  // plotted back to front, listed front to back
     << "set grid\n"
     << "set xlabel 'time [s]'\n"
     << "set multiplot layout " << rows << "," << cols << " title " << gnuplot_quote(title + " (black: plant truth)") << " noenhanced\n";
  static const char* kColors[] = {"#d62728", "#1f77b4", "#2ca02c", "#9467bd", "#ff7f0e", "#8c564b"};
  for (const int i : states) {
    // Estimates first, the last setting at the back, so the noise-free settings and the truth
    // (drawn last) stay visible over the noisy IMU curve.
    gp << "set title " << gnuplot_quote(std::string(kStateNames[i]) + " [" + kStateUnits[i] + "]") << " noenhanced\n"
       << "plot ";
    for (std::size_t e = estimates.size(); e-- > 0;)
      gp << "$data using 1:" << (2 + ix::n * (1 + e) + i) << " with lines dt " << (e + 2) << " lw 1.5 lc rgb '"
         << kColors[e % 6] << "' title " << gnuplot_quote(estimates[e].label) << " noenhanced, ";
    gp << "$data using 1:" << (2 + i) << " with lines lw 2 lc rgb 'black' title 'plant'\n";
  }
  gp << "unset multiplot\n";
  try {
    bridge::draw_png(png, setup, gp.str());
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(std::string(e.what()) + ", or run with --no-figures");
  }
}

}  // namespace moto::suite
