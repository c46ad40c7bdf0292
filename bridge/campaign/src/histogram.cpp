// The histogram panel of a campaign's distribution figures (src/report_data.hpp, docs/campaigns.md
// "Report"): the fraction of each setting's draws per bin of one key state's RMSE, common bins over
// the settings, in the units a reader uses (moto/bridge/display_units.hpp). The counts are made
// here, so the figure's data depend on the draws only.
#include <algorithm>
#include <cmath>
#include <sstream>

#include "moto/bridge/display_units.hpp"
#include "moto/bridge/figure_layout.hpp"
#include "report_data.hpp"

namespace moto::campaign::detail {

namespace {

using bridge::plot_number;

/// Common bins of one state over every setting: ceil(sqrt(n)) of them (n: the largest sample),
/// 5..40, spanning [min, max] of all samples [display unit] (widened to 1e-12 when every sample is equal).
struct Bins {
  double lo = 0.0, width = 1.0;
  int count = 5;
};
Bins bins_of(const std::vector<const Series*>& ss, int state, double f) {
  double lo = INFINITY, hi = -INFINITY;
  std::size_t n = 0;
  for (const Series* s : ss) {
    for (double v : s->rmse[state]) lo = std::min(lo, f * v), hi = std::max(hi, f * v);
    n = std::max(n, s->rmse[state].size());
  }
  Bins b;
  b.count = std::clamp(static_cast<int>(std::ceil(std::sqrt(static_cast<double>(n)))), 5, 40);
  b.lo = lo;
  b.width = std::max(hi - lo, 1e-12) / b.count;
  return b;
}

}  // namespace

Panel histogram_panel(const std::vector<const Series*>& ss, int state) {
  const double f = bridge::display_unit(state).factor;
  const Bins b = bins_of(ss, state, f);
  Panel p;
  p.lo = b.lo, p.hi = b.lo + b.count * b.width;  // the bins' span: histeps draws each bin over its whole width
  std::ostringstream data, plot;
  double top = 0.0;
  plot << "plot ";
  for (std::size_t k = 0; k < ss.size(); ++k) {
    const std::vector<double>& v = ss[k]->rmse[state];
    std::vector<int> count(b.count, 0);
    for (double x : v) ++count[std::clamp(static_cast<int>((f * x - b.lo) / b.width), 0, b.count - 1)];  // max: last bin
    data << "$h" << k << " << EOD\n";
    for (int j = 0; j < b.count; ++j) {  // bin centre, fraction of the setting's draws
      const double frac = v.empty() ? 0.0 : count[j] / static_cast<double>(v.size());
      top = std::max(top, frac);
      data << plot_number(b.lo + (j + 0.5) * b.width) << " " << plot_number(frac) << "\n";
    }
    data << "EOD\n";
    plot << (k ? ", " : "") << "$h" << k << " using 1:2 with histeps " << bridge::series_style(k) << " notitle";
  }
  p.data = data.str();
  p.plot = bridge::y_axis(0.0, top, 4) + "set ylabel 'fraction of draws'\n" + plot.str() + "\n";
  return p;
}

}  // namespace moto::campaign::detail
