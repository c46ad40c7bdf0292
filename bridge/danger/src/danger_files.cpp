// Per-run files of the danger benchmark: monitor.csv and the figure danger.png (danger_internal.hpp),
// drawn by the project's gnuplot driver (moto/bridge/gnuplot.hpp).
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
  for (double v : {in.utilisation[0], in.utilisation[1], in.grip_deficit[0], in.grip_deficit[1], in.phi, in.phi_ss,
                   in.roll_imbalance, std::min(in.time_to_impact, 99.0)})
    os << ',' << io::format_number(v);
  for (int w = 0; w < kNumWarnings; ++w) os << ',' << (tr.warnings[k][w] ? 1 : 0);
}
std::string pass_header(const std::string& p) {
  return "," + p + "u_f [-]," + p + "u_r [-]," + p + "deficit_f [-]," + p + "deficit_r [-]," + p + "phi [rad]," + p +
         "phi_ss [rad]," + p + "roll_imbalance [rad]," + p + "time_to_impact [s]," + p + "warn_lowside [-]," + p +
         "warn_highside [-]," + p + "warn_fall [-]";
}
}  // namespace

void write_monitor_csv(const std::string& path, const std::vector<double>& t, const MonitorTrace& est,
                       const MonitorTrace& ideal) {
  io::write_file_atomic(path, [&](std::ostream& os) {
    os << "time [s]" << pass_header("est_") << pass_header("truth_") << "\n";
    for (std::size_t k = 0; k < t.size(); ++k) {
      os << io::format_number(t[k]);
      put_pass(os, est, k);
      put_pass(os, ideal, k);
      os << "\n";
    }
  });
}

void plot_run(const std::string& png, const std::string& title, const std::vector<double>& t,
              const std::vector<State>& X_true, const std::vector<State>& X_hat, const EventTruth& truth,
              const MonitorTrace& est, const MonitorTrace& ideal) {
  std::ostringstream gp;
  gp << "$data << EOD\n";
  char buf[256];
  for (std::size_t k = 0; k < t.size(); ++k) {
    const auto& we = est.warnings[k];
    const auto& wi = ideal.warnings[k];
    // 1 t, 2 phi truth, 3 phi est [deg], 4-5 u_f u_r est, 6-7 u_f u_r truth, 8-10 warnings est, 11-13 truth
    std::snprintf(buf, sizeof buf, "%.7g %.5g %.5g %.4g %.4g %.4g %.4g %d %d %d %d %d %d\n", t[k],
                  X_true[k](ix::phi) / units::kDeg, X_hat[k](ix::phi) / units::kDeg, est.indicators[k].utilisation[0],
                  est.indicators[k].utilisation[1], truth.utilisation_f[k], truth.utilisation_r[k], we[0], we[1], we[2],
                  wi[0], wi[1], wi[2]);
    gp << buf;
  }
  gp << "EOD\nset terminal pngcairo size 1100,900 font ',9'\n";
  const std::string setup = gp.str();
  std::ostringstream b;
  b << "set grid\nset xlabel 'time [s]'\nset key top left font ',8'\n";
  if (truth.t_impact >= 0.0) b << "set arrow from " << truth.t_impact << ", graph 0 to " << truth.t_impact
                               << ", graph 1 nohead lw 2 lc rgb 'red'\n";
  b << "set multiplot layout 3,1 title " << bridge::gnuplot_quote(title + " - " + to_string(truth.label) +
                                                                  " (red line: impact)") << " noenhanced\n"
    << "set title 'lean [deg]'\nplot $data u 1:2 w l lw 2 lc rgb 'black' t 'truth', $data u 1:3 w l lc rgb '#d62728' t 'estimate'\n"
    << "set title 'friction utilisation [-] (clipped at 2)'\nset yrange [0:2]\nplot $data u 1:4 w l lc rgb '#1f77b4' t 'front (estimate)', $data u 1:5 w l lc rgb "
       "'#2ca02c' t 'rear (estimate)', $data u 1:6 w l dt 2 lc rgb '#1f77b4' t 'front (truth)', $data u 1:7 w l dt 2 lc rgb "
       "'#2ca02c' t 'rear (truth)'\n"
    << "set title 'warnings (estimate solid, truth states dashed; lowside 1, highside 2, fall 3)'\nset yrange [-0.2:3.8]\n"
    << "plot $data u 1:($8*1) w steps lw 2 lc rgb '#1f77b4' t 'lowside', $data u 1:($9*2) w steps lw 2 lc rgb '#ff7f0e' t "
       "'highside', $data u 1:($10*3) w steps lw 2 lc rgb '#9467bd' t 'fall', $data u 1:($11*1.1) w steps dt 2 lc rgb "
       "'#1f77b4' notitle, $data u 1:($12*2.1) w steps dt 2 lc rgb '#ff7f0e' notitle, $data u 1:($13*3.1) w steps dt 2 "
       "lc rgb '#9467bd' notitle\n"
    << "unset multiplot\n";
  bridge::draw_png(png, setup, b.str());
}

}  // namespace moto::danger
