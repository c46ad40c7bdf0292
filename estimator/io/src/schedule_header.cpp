// C header export of a scheduled discrete observer, 14-state or augmented (gain_header.hpp;
// docs/observer.md sec. 6, 7 "C header" and 11). Shared emitters: c_header_emit.hpp.
#include <cmath>
#include <ostream>
#include <sstream>
#include <stdexcept>

#include "c_header_emit.hpp"
#include "moto/estimator/model_config.hpp"
#include "moto/estimator/units.hpp"
#include "moto/io/atomic_file.hpp"
#include "moto/io/gain_header.hpp"

namespace moto::io {

namespace {

using cheader::Labels;

/// What a scheduled header carries: the precomposed discrete observer at every grid speed.
struct ScheduleView {
  std::string intro;                   ///< provenance comment lines, each " * ...\n"
  Labels S, U, Y;                      ///< nz states, 4 inputs, m outputs
  cheader::Dims dims;                  ///< ns = grid size
  double dt = 0.0;                     ///< [s] the one sample time
  std::vector<cheader::StepPoint> pts;  ///< ascending speed
};

/// C99 runtime of obs::AugmentedScheduledObserver (augmented_observer.cpp, docs/observer.md
/// sec. 6 and 11), the 14-state schedule being the case NA = 0: at the clamped v_x of the
/// previous estimate, the bracket [a, b] and weight w of b, every array blended entry by entry
/// as (1 - w) P[a] + w P[b], then
///   z = [X_hat - X*; d],  z <- M z + GAMMA_U du_prev + L dy - LD du  (sample 0: ILC z + L dy - LD du),
///   X_hat = X* + z[0..NX), d = z[NX..NZ), with du, dy deviations from the blended u*, y*.
void emit_sched_step(std::ostream& os, const std::string& P) {
  const std::string NX = P + "_NX", NZ = P + "_NZ", NU = P + "_NU", NY = P + "_NY", NS = P + "_NS";
  const std::string SP = P + "_SPEEDS";
  os << "/* Shared body of " << P << "_start (u_prev NULL: ILC, no GAMMA_U) and " << P << "_step. */\n"
     << "static inline double " << P << "_update_(double xs[" << NZ << "], const double* u_prev, const double u["
     << NU << "],\n    const double y[" << NY << "]) {\n"
     << "  double v = xs[" << P << "_IX_VX], w, w0;\n"
     << "  double Xs[" << NX << "], dup[" << NU << "], du[" << NU << "], dy[" << NY << "], z[" << NZ << "], zn[" << NZ
     << "];\n"
     << "  const double (*Ma)[" << NZ << "];\n"
     << "  const double (*Mb)[" << NZ << "];\n"
     << "  int a = 0, b, i, j;\n"
     << "  /* v_x clamped to the grid (std::clamp), bracket a (b = a + 1) and weight w of b */\n"
     << "  v = v < " << SP << "[0] ? " << SP << "[0] : (" << SP << "[" << NS << " - 1] < v ? " << SP << "[" << NS
     << " - 1] : v);\n"
     << "  while (a + 2 < " << NS << " && v > " << SP << "[a + 1]) ++a;\n"
     << "  b = " << NS << " > 1 ? a + 1 : a;\n"
     << "  w = " << SP << "[b] > " << SP << "[a] ? (v - " << SP << "[a]) / (" << SP << "[b] - " << SP << "[a]) : 0.0;\n"
     << "  w0 = 1.0 - w;\n"
     << "  Ma = u_prev ? " << P << "_PHI[a] : " << P << "_ILC[a];\n"
     << "  Mb = u_prev ? " << P << "_PHI[b] : " << P << "_ILC[b];\n"
     << "  for (j = 0; j < " << NX << "; ++j) {\n"
     << "    Xs[j] = w0 * " << P << "_X_STAR[a][j] + w * " << P << "_X_STAR[b][j];\n"
     << "    z[j] = xs[j] - Xs[j];\n"
     << "  }\n"
     << "  for (j = " << NX << "; j < " << NZ << "; ++j) z[j] = xs[j];\n"
     << "  for (j = 0; j < " << NU << "; ++j) {\n"
     << "    const double us = w0 * " << P << "_U_STAR[a][j] + w * " << P << "_U_STAR[b][j];\n"
     << "    du[j] = u[j] - us;\n"
     << "    dup[j] = u_prev ? u_prev[j] - us : 0.0;\n"
     << "  }\n"
     << "  for (j = 0; j < " << NY << "; ++j) dy[j] = y[j] - (w0 * " << P << "_Y_STAR[a][j] + w * " << P
     << "_Y_STAR[b][j]);\n";
  // C++: zn = L dy - LD du; zn += M z + Nb du_prev (AugmentedScheduledObserver::step).
  cheader::emit_row_loop(
      os, P,
      [&](const std::string& n) {
        return n == "M" ? std::string("(w0 * Ma[i][j] + w * Mb[i][j])")
                        : "(w0 * " + P + "_" + n + "[a][i][j] + w * " + P + "_" + n + "[b][i][j])";
      },
      "(sy - su) + (sx + sp)");
  os << "  for (i = 0; i < " << NX << "; ++i) xs[i] = Xs[i] + zn[i];\n"
     << "  for (i = " << NX << "; i < " << NZ << "; ++i) xs[i] = zn[i];\n"
     << "  return v;\n"
     << "}\n\n"
     << "/* The scheduled observer's runtime, one call per sample every " << P << "_DT seconds (C99, no\n"
     << " * allocation, no library calls). xs = [X_hat; d] [" << NZ << "]: the estimate itself (not its deviation:\n"
     << " * X* moves with the speed) and the disturbance estimates, updated in place; set it to the\n"
     << " * prior before sample 0 (e.g. X_STAR[k] and d = 0). u: the inputs of the sample [" << NU << "] (N m),\n"
     << " * applied from this sample on; u_prev: those of the previous sample; y: the measurements of the\n"
     << " * sample, read with u in force [" << NY << "] (channel order and units of Y_STAR). Returns the speed\n"
     << " * the gains were blended at [m/s]: v_x of xs on entry, clamped to the grid. */\n"
     << "static inline double " << P << "_start(double xs[" << NZ << "], const double u[" << NU << "], const double y["
     << NY << "]) {\n"
     << "  return " << P << "_update_(xs, 0, u, y);\n"
     << "}\n"
     << "static inline double " << P << "_step(double xs[" << NZ << "], const double u_prev[" << NU
     << "], const double u[" << NU << "],\n    const double y[" << NY << "]) {\n"
     << "  return " << P << "_update_(xs, u_prev, u, y);\n"
     << "}\n\n";
}

void emit_sched_arrays(cheader::ArrayWriter& w, const ScheduleView& v) {
  std::vector<double> speeds;
  Eigen::MatrixXd Xs(v.dims.ns, v.dims.nx), Us(v.dims.ns, v.dims.nu), Ys(v.dims.ns, v.dims.ny);
  std::vector<Eigen::MatrixXd> PHI, ILC, GAMMA_U, L, LD;
  for (std::size_t k = 0; k < v.pts.size(); ++k) {
    const cheader::StepPoint& p = v.pts[k];
    const Eigen::Index r = static_cast<Eigen::Index>(k);
    speeds.push_back(p.speed);
    Xs.row(r) = p.X_star.transpose(), Us.row(r) = p.u_star.transpose(), Ys.row(r) = p.y_star.transpose();
    PHI.push_back(p.PHI), ILC.push_back(p.ILC), GAMMA_U.push_back(p.GAMMA_U), L.push_back(p.L), LD.push_back(p.LD);
  }
  const Labels grid = cheader::speed_labels(speeds, "the columns' units"), S14 = cheader::state_labels();
  const Eigen::Map<const Eigen::VectorXd> sv(speeds.data(), static_cast<Eigen::Index>(speeds.size()));
  w.vector("SPEEDS", sv, cheader::speed_labels(speeds, "m/s"), "grid speeds [m/s], ascending");
  w.matrix("X_STAR", Xs, grid, S14, "X*: equilibrium state at each grid speed", "those of the columns");
  w.matrix("U_STAR", Us, grid, v.U, "u*: equilibrium input at each grid speed", "those of the columns");
  w.matrix("Y_STAR", Ys, grid, v.Y, "y*: equilibrium output at each grid speed", "those of the columns");
  const std::string per = "row unit per unit of column j";
  w.stack("PHI", PHI, grid, v.S, v.S, "PHI = (I - L C) AD", per);
  w.stack("ILC", ILC, grid, v.S, v.S, "ILC = I - L C (the update of sample 0)", per);
  w.stack("GAMMA_U", GAMMA_U, grid, v.S, v.U, "GAMMA_U = (I - L C) BD, applied to du_{k-1}", per);
  w.stack("L", L, grid, v.S, v.Y, "L: discrete current-estimate gain", per);
  w.stack("LD", LD, grid, v.S, v.U, "LD = L D, applied to du_k (y_k is read with u_k in force)", per);
}

std::string render_schedule(const ScheduleView& v, const std::string& P, const std::string& source) {
  cheader::check_prefix(P);
  cheader::ArrayWriter w(P, source);
  emit_sched_arrays(w, v);
  std::ostringstream os;
  os << v.intro
     << " * Scheduling (docs/observer.md sec. 6 and 11, obs::AugmentedScheduledObserver): at every sample, v_x of\n"
     << " * the previous estimate (the prior for sample 0), clamped to [SPEEDS[0], SPEEDS[NS-1]], selects the\n"
     << " * bracket a, b = a + 1 and the weight w = (v - SPEEDS[a]) / (SPEEDS[b] - SPEEDS[a]); X*, u*, y*,\n"
     << " * PHI, ILC, GAMMA_U, L and LD are blended entry by entry, (1 - w) P[a] + w P[b] (gains and the\n"
     << " * linearization point alike), and held for the step:\n"
     << " *   z = [X_hat - X*; d],  z <- PHI z + GAMMA_U du_{k-1} + L dy_k - LD du_k (sample 0: ILC z + L dy_0 - LD du_0),\n"
     << " *   X_hat = X* + z[0..NX), d = z[NX..NZ); du = u - u*, dy = y - y* at the blended point.\n"
     << cheader::cost_comment(v.dims, w.doubles(), true) << " */\n";
  const std::string guard = P + "_SCHEDULE_H";
  os << "#ifndef " << guard << "\n#define " << guard << "\n\n"
     << "#define " << P << "_NS " << v.dims.ns << "  /* grid speeds */\n"
     << "#define " << P << "_NX " << v.dims.nx << "  /* estimated states X */\n"
     << "#define " << P << "_NA " << v.dims.na << "  /* disturbance states d */\n"
     << "#define " << P << "_NZ " << v.dims.nz() << "  /* observer states [X; d] */\n"
     << "#define " << P << "_NU " << v.dims.nu << "  /* inputs */\n"
     << "#define " << P << "_NY " << v.dims.ny << "  /* outputs */\n"
     << "#define " << P << "_IX_VX " << ix::v_x << "  /* index of v_x in X: the scheduling variable */\n\n"
     << "static const double " << P << "_DT = " << cheader::num(v.dt) << ";  /* [s] sample time */\n\n"
     << w.text();
  emit_sched_step(os, P);
  os << "#endif /* " << guard << " */\n";
  return os.str();
}

/// Throws unless the speeds ascend strictly and every design has a discrete part at one dt
/// (the C++ runtime's check: relative 1e-12).
void check_grid(const std::vector<double>& speeds, const std::vector<double>& dts) {
  if (speeds.empty()) throw std::invalid_argument("schedule header: no designs");
  for (std::size_t k = 0; k < speeds.size(); ++k) {
    if (!(dts[k] > 0.0)) throw std::invalid_argument("schedule header: a design without a discrete part (rate 0)");
    if (std::abs(dts[k] - dts[0]) > 1e-12 * dts[0])
      throw std::invalid_argument("schedule header: all designs need the same sample time");
    if (k > 0 && !(speeds[k] > speeds[k - 1])) throw std::invalid_argument("schedule header: speeds must ascend");
  }
}

std::string grid_intro(const std::string& what, const obs::ObserverDesign& d0, const std::vector<double>& speeds) {
  std::ostringstream os;
  os << "/* " << what << " exported by moto (docs/observer.md sec. 6). Generated file: do not edit.\n"
     << " * Vehicle '" << d0.vehicle_name << "', sensor set '" << d0.sensors.name << "', weights '" << d0.weights_name
     << "'; designs at";
  for (double v : speeds) os << " " << cheader::num(units::mps_to_kph(v)) << " km/h";
  os << "; model " << to_string(d0.cfg.formulation) << "/" << to_string(d0.cfg.profile) << "/"
     << to_string(d0.cfg.contact) << "/" << to_string(d0.cfg.tyre_law) << " (as the fixed header's).\n";
  return os.str();
}

}  // namespace

std::string schedule_gain_header(const obs::GainSchedule& s, const std::string& P, const std::string& source) {
  s.validate();
  ScheduleView v;
  std::vector<double> speeds, dts;
  for (const obs::ObserverDesign& d : s.designs) {
    speeds.push_back(d.speed);
    dts.push_back(d.discrete ? d.discrete->dt : 0.0);
  }
  check_grid(speeds, dts);
  const obs::ObserverDesign& d0 = s.designs.front();
  v.intro = grid_intro("Gain schedule of the discrete observer", d0, speeds) + " * No disturbance states (NA = 0).\n";
  v.S = cheader::state_labels(), v.U = cheader::input_labels(), v.Y = cheader::output_labels(d0.sensors);
  v.dims.ny = d0.outputs(), v.dims.ns = static_cast<int>(speeds.size());
  v.dt = dts.front();
  for (const obs::ObserverDesign& d : s.designs)
    v.pts.push_back(cheader::precompose(d.speed, d.X_star, d.u_star, d.y_star, d.discrete->Ad, d.discrete->Bd,
                                        d.discrete->L, d.C, d.D));
  return render_schedule(v, P, source);
}

std::string schedule_gain_header(const std::vector<obs::AugmentedDesign>& s, const std::string& P,
                                 const std::string& source) {
  ScheduleView v;
  std::vector<double> speeds, dts;
  for (const obs::AugmentedDesign& d : s) {
    speeds.push_back(d.base.speed);
    dts.push_back(d.L.size() > 0 ? d.dt : 0.0);
    if (d.states() != s.front().states() || d.base.outputs() != s.front().base.outputs())
      throw std::invalid_argument("schedule header: all designs need the same states and outputs");
  }
  check_grid(speeds, dts);
  const obs::AugmentedDesign& d0 = s.front();
  v.intro = grid_intro("Gain schedule of the augmented discrete observer '" + d0.augmentation.name + "'", d0.base, speeds) +
            cheader::augmentation_note(d0.augmentation);
  v.S = cheader::augmented_state_labels(d0.augmentation), v.U = cheader::input_labels();
  v.Y = cheader::output_labels(d0.base.sensors);
  v.dims.ny = d0.base.outputs(), v.dims.na = d0.augmentation.size(), v.dims.ns = static_cast<int>(speeds.size());
  v.dt = dts.front();
  for (const obs::AugmentedDesign& d : s)
    v.pts.push_back(cheader::precompose(d.base.speed, d.base.X_star, d.base.u_star, d.base.y_star, d.Ad, d.Bd, d.L,
                                        d.model.C, d.model.D));
  return render_schedule(v, P, source);
}

void write_schedule_gain_header(const std::string& path, const obs::GainSchedule& s, const std::string& prefix) {
  const std::string text = schedule_gain_header(s, prefix, path);
  write_file_atomic(path, [&](std::ostream& os) { os << text; });
}

void write_schedule_gain_header(const std::string& path, const std::vector<obs::AugmentedDesign>& s,
                                const std::string& prefix) {
  const std::string text = schedule_gain_header(s, prefix, path);
  write_file_atomic(path, [&](std::ostream& os) { os << text; });
}

}  // namespace moto::io
