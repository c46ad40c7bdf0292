// Histogram figure of a campaign's errors (src/report_data.hpp, docs/campaigns.md "Report"),
// through the project's one gnuplot driver (moto/bridge/gnuplot.hpp). The counts are made here, so
// the figure's data depend on the draws only.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "moto/bridge/gnuplot.hpp"
#include "report_data.hpp"

namespace moto::campaign::detail {

namespace {

std::string num(double x) {
  char b[32];
  std::snprintf(b, sizeof b, "%.7g", x);  // 7 significant digits are below a pixel
  return b;
}

/// Common bins of one state over every setting: ceil(sqrt(n)) of them (n: the largest sample),
/// 5..40, spanning [min, max] of all samples (widened to 1e-12 when every sample is equal).
struct Bins {
  double lo = 0.0, width = 1.0;
  int count = 5;
};
Bins bins_of(const std::vector<const Series*>& ss, int state) {
  double lo = INFINITY, hi = -INFINITY;
  std::size_t n = 0;
  for (const Series* s : ss) {
    for (double v : s->rmse[state]) lo = std::min(lo, v), hi = std::max(hi, v);
    n = std::max(n, s->rmse[state].size());
  }
  Bins b;
  b.count = std::clamp(static_cast<int>(std::ceil(std::sqrt(static_cast<double>(n)))), 5, 40);
  b.lo = lo;
  b.width = std::max(hi - lo, 1e-12) / b.count;
  return b;
}

}  // namespace

void histogram(const std::string& png, const std::string& name, const std::vector<const Series*>& ss) {
  std::ostringstream setup, body;
  std::vector<Bins> bins;
  for (std::size_t i = 0; i < kKeyStates.size(); ++i) {
    const Bins b = bins_of(ss, kKeyStates[i]);
    bins.push_back(b);
    for (std::size_t k = 0; k < ss.size(); ++k) {
      const std::vector<double>& v = ss[k]->rmse[kKeyStates[i]];
      std::vector<int> count(b.count, 0);
      for (double x : v) ++count[std::min(b.count - 1, static_cast<int>((x - b.lo) / b.width))];  // max: last bin
      setup << "$h" << k << "_" << i << " << EOD\n";
      for (int j = 0; j < b.count; ++j)  // bin centre, fraction of the setting's draws
        setup << num(b.lo + (j + 0.5) * b.width) << " " << num(v.empty() ? 0.0 : count[j] / double(v.size())) << "\n";
      setup << "EOD\n";
    }
  }
  setup << "set terminal pngcairo size 1200,900 font ',9'\n";
  body << "set grid\nset key top right noenhanced\nset ylabel 'fraction of draws'\nset yrange [0:*]\n"
       << "set multiplot layout 2,2 title " << bridge::gnuplot_quote(name + ": histogram of the RMSE") << " noenhanced\n";
  for (std::size_t i = 0; i < kKeyStates.size(); ++i) {
    const int st = kKeyStates[i];
    body << "set xlabel " << bridge::gnuplot_quote(std::string("RMSE of ") + kStateNames[st] + " [" + kStateUnits[st] + "]")
         << " noenhanced\nset xrange [" << num(bins[i].lo) << ":" << num(bins[i].lo + bins[i].count * bins[i].width)
         << "]\nplot ";  // the bins' span: histeps draws each bin over its whole width
    for (std::size_t k = 0; k < ss.size(); ++k)
      body << (k ? ", " : "") << "$h" << k << "_" << i << " using 1:2 with histeps lw 2 title "
           << bridge::gnuplot_quote(ss[k]->setting);
    body << "\n";
  }
  body << "unset multiplot\n";
  bridge::draw_png(png, setup.str(), body.str());
}

}  // namespace moto::campaign::detail
