// Per-run files of the danger benchmark: monitor.csv and the figure danger.png (danger_internal.hpp),
// drawn by the project's gnuplot driver (moto/bridge/gnuplot.hpp).
#include <algorithm>
#include <cstdio>
#include <sstream>

#include "danger_internal.hpp"
#include "moto/bridge/gnuplot.hpp"
#include "moto/estimator/units.hpp"
#include "moto/io/atomic_file.hpp"
#include "moto/io/number_format.hpp"

namespace moto::danger {

namespace {
/// The values of one pass at sample k, in the column order of pass_header.
void put_pass(std::ostream& os, const MonitorTrace& tr, std::size_t k) {
  const DangerIndicators& in = tr.indicators[k];
  for (double v : {in.utilisation[0], in.utilisation[1], in.grip_deficit[0], in.grip_deficit[1], in.phi, in.phi_imu, in.phi_ss,
                   in.roll_imbalance, std::min(in.time_to_impact, 99.0)})
    os << ',' << io::format_number(v);
  os << ',' << (in.saturated[0] ? 1 : 0) << ',' << (in.saturated[1] ? 1 : 0) << ',' << (in.lean_from_imu ? 1 : 0);
  for (int w = 0; w < kNumWarnings; ++w) os << ',' << (tr.warnings[k][w] ? 1 : 0);
}
std::string pass_header(const std::string& p) {
  return "," + p + "u_f [-]," + p + "u_r [-]," + p + "deficit_f [-]," + p + "deficit_r [-]," + p + "phi [rad]," + p + "phi_imu [rad]," + p +
         "phi_ss [rad]," + p + "roll_imbalance [rad]," + p + "time_to_impact [s]," + p + "saturated_f [-]," + p + "saturated_r [-]," + p +
         "lean_from_imu [-]," + p + "warn_lowside [-]," + p +
         "warn_highside [-]," + p + "warn_fall [-]";
}
}  // namespace

void write_monitor_csv(const std::string& path, const std::vector<double>& t, const std::vector<NamedPass>& passes) {
  io::write_file_atomic(path, [&](std::ostream& os) {
    os << "time [s]";
    for (const NamedPass& p : passes) os << pass_header(p.name + "_");
    os << "\n";
    for (std::size_t k = 0; k < t.size(); ++k) {
      os << io::format_number(t[k]);
      for (const NamedPass& p : passes) put_pass(os, *p.trace, k);
      os << "\n";
    }
  });
}

namespace {
/// The warning of pass `tr` at k as one level: 1 lowside, 2 highside, 3 fall, 0 none (one class at a time).
int warning_level(const MonitorTrace& tr, std::size_t k) {
  for (int w = 0; w < kNumWarnings; ++w)
    if (tr.warnings[k][w]) return w + 1;
  return 0;
}
const char* kColours[] = {"#d62728", "#1f77b4", "#2ca02c", "#ff7f0e", "#9467bd", "#8c564b"};
}  // namespace

void plot_run(const std::string& png, const std::string& title, const std::vector<double>& t, const EventTruth& truth,
              const std::vector<NamedPass>& passes) {
  // Columns: 1 t; per pass i (truth last) 2+4i phi [deg], 3+4i u_f, 4+4i u_r, 5+4i warning level + 0.08 i.
  std::ostringstream gp;
  gp << "$data << EOD\n";
  char buf[96];
  for (std::size_t k = 0; k < t.size(); ++k) {
    std::snprintf(buf, sizeof buf, "%.7g", t[k]);
    gp << buf;
    for (std::size_t i = 0; i < passes.size(); ++i) {
      const DangerIndicators& in = passes[i].trace->indicators[k];
      std::snprintf(buf, sizeof buf, " %.5g %.4g %.4g %.3g", (*passes[i].X)[k](ix::phi) / units::kDeg,
                    std::min(in.utilisation[0], 9.0), std::min(in.utilisation[1], 9.0),
                    warning_level(*passes[i].trace, k) + 0.08 * static_cast<double>(i));
      gp << buf;
    }
    gp << "\n";
  }
  gp << "EOD\nset terminal pngcairo size 1100,900 font ',9'\n";
  std::ostringstream lean, util, warn;
  for (std::size_t i = 0; i < passes.size(); ++i) {
    const bool is_truth = i + 1 == passes.size();
    const std::string c = is_truth ? "black" : kColours[i % 6];
    const std::string q = bridge::gnuplot_quote(passes[i].name);
    const std::string sep = i ? ", " : "plot ";
    const int col = 2 + 4 * static_cast<int>(i);
    lean << sep << "$data u 1:" << col << " w l lw " << (is_truth ? 2 : 1) << " lc rgb '" << c << "' t " << q;
    util << sep << "$data u 1:" << col + 1 << " w l lc rgb '" << c << "' t "
         << bridge::gnuplot_quote(passes[i].name + " front") << ", $data u 1:" << col + 2 << " w l dt 2 lc rgb '" << c
         << "' t " << bridge::gnuplot_quote(passes[i].name + " rear");
    warn << sep << "$data u 1:" << col + 3 << " w steps lw 2 lc rgb '" << c << "' t " << q;
  }
  std::ostringstream b;
  b << "set grid\nset xlabel 'time [s]'\nset key top left font ',8'\n";
  if (truth.t_impact >= 0.0) b << "set arrow from " << truth.t_impact << ", graph 0 to " << truth.t_impact
                               << ", graph 1 nohead lw 2 lc rgb 'red'\n";
  b << "set multiplot layout 3,1 title " << bridge::gnuplot_quote(title + " - " + to_string(truth.label) +
                                                                  " (red line: impact)") << " noenhanced\n"
    << "set title 'lean [deg] (truth black)'\n" << lean.str() << "\n"
    << "set title 'friction utilisation [-] (front solid, rear dashed; clipped at 2)'\nset yrange [0:2]\n" << util.str()
    << "\n"
    << "set title 'warnings (0 none, 1 lowside, 2 highside, 3 fall; passes offset by 0.08)'\nset yrange [-0.2:3.8]\n"
    << warn.str() << "\nunset multiplot\n";
  bridge::draw_png(png, gp.str(), b.str());
}

}  // namespace moto::danger
