// Per-run file monitor.csv of the danger benchmark (danger_internal.hpp); the figure: danger_figure.cpp.
#include <algorithm>
#include <cmath>

#include "danger_internal.hpp"
#include "moto/io/atomic_file.hpp"
#include "moto/io/number_format.hpp"

namespace moto::danger {

namespace {
/// ",v" with v as "%.17g" (io::append_number), and ",0" / ",1" of a flag, appended to a row.
void put(std::string& row, double v) {
  row += ',';
  io::append_number(row, v);
}
void put_flag(std::string& row, bool b) { row += b ? ",1" : ",0"; }

/// The values of one pass at sample k, in the column order of pass_header, appended to the row.
void put_pass(std::string& row, const MonitorTrace& tr, std::size_t k) {
  const DangerIndicators& in = tr.indicators[k];
  for (double v : {in.utilisation[0], in.utilisation[1], in.grip_deficit[0], in.grip_deficit[1], in.phi, in.phi_imu, in.phi_ss,
                   in.roll_imbalance, std::min(in.time_to_impact, 99.0), in.force_imbalance, in.kappa_r, in.phi_dot, in.roll_accel})
    put(row, v);
  for (bool b : {in.saturated[0], in.saturated[1], in.lean_from_imu, in.stops_beyond_impact}) put_flag(row, b);
  for (int w = 0; w < kNumWarnings; ++w) put_flag(row, tr.warnings[k][w]);
}
std::string pass_header(const std::string& p) {
  return "," + p + "u_f [-]," + p + "u_r [-]," + p + "deficit_f [-]," + p + "deficit_r [-]," + p + "phi [rad]," + p + "phi_imu [rad]," + p +
         "phi_ss [rad]," + p + "roll_imbalance [rad]," + p + "time_to_impact [s]," + p + "force_imbalance [rad]," + p + "kappa_r [-]," + p + "phi_dot [rad/s]," + p + "roll_accel [rad/s^2]," + p + "saturated_f [-]," + p + "saturated_r [-]," + p +
         "lean_from_imu [-]," + p + "stops_beyond_impact [-]," + p + "warn_lowside [-]," + p +
         "warn_highside [-]," + p + "warn_fall [-]";
}
}  // namespace

void write_monitor_csv(const std::string& path, const std::vector<double>& t, const std::vector<NamedPass>& passes) {
  io::write_file_atomic(path, [&](std::ostream& os) {
    os << "time [s]";
    for (const NamedPass& p : passes) os << pass_header(p.name + "_");
    // Last, after every pass's block (the columns before keep their places): each pass's speed that
    // slip_min_speed gates, max(|v_x|, wheel rim speeds) of the states it read (docs/danger_history.md, "Monitor rules chosen on 128 runs").
    for (const NamedPass& p : passes) os << "," << p.name << "_speed [m/s]";
    os << "\n";
    std::string row;  // one row, written at once
    for (std::size_t k = 0; k < t.size(); ++k) {
      row.clear();
      io::append_number(row, t[k]);
      for (const NamedPass& p : passes) put_pass(row, *p.trace, k);
      for (const NamedPass& p : passes) put(row, p.trace->indicators[k].slip_speed);
      row += '\n';
      os << row;
    }
  });
}

void write_health_csv(const std::string& path, const std::vector<double>& t, const std::vector<std::string>& names,
                      const std::vector<const EstimatePass*>& est) {
  io::write_file_atomic(path, [&](std::ostream& os) {
    os << "time [s]";
    for (const std::string& p : names)
      os << "," << p << "_nis [-]," << p << "_nis_window [-]," << p << "_nis_bound [-]," << p << "_unhealthy [-]";
    os << "\n";
    std::string row;
    for (std::size_t k = 0; k < t.size(); ++k) {
      row.clear();
      io::append_number(row, t[k]);
      for (const EstimatePass* e : est) {
        for (double v : {e->nis[k], e->nis_window[k], e->nis_bound[k]}) put(row, v);
        put_flag(row, e->unhealthy[k] != 0);
      }
      row += '\n';
      os << row;
    }
  });
}

}  // namespace moto::danger
