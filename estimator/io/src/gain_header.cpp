// C header export of a fixed-speed observer design, 14-state or augmented (gain_io.hpp,
// gain_header.hpp; docs/observer.md sec. 7, "C header"). Shared emitters: c_header_emit.hpp.
#include "moto/io/gain_header.hpp"

#include <ostream>
#include <sstream>

#include "c_header_emit.hpp"
#include "moto/estimator/units.hpp"
#include "moto/io/atomic_file.hpp"
#include "moto/io/gain_io.hpp"

namespace moto::io {

namespace {

using cheader::Labels;

/// What a fixed-speed header carries: the 14-state design or an augmented one (nz = 14 + n_a).
struct FixedView {
  std::string intro;           ///< provenance comment lines, each " * ...\n"
  Labels S, U, Y;              ///< nz states, 4 inputs, m outputs
  cheader::Dims dims;
  double speed = 0.0;          ///< [m/s]
  const Eigen::MatrixXd *A, *B, *C, *D, *G;  ///< continuous model and gain (nz rows / columns)
  double dt = 0.0;             ///< [s], 0: no discrete part
  const Eigen::MatrixXd *Ad = nullptr, *Bd = nullptr;
  cheader::StepPoint pt;       ///< X*, u*, y* and, with dt > 0, the precomposed step
};

/// Self-contained C99 runtime of the discrete observer (current-estimate form), the arithmetic
/// of obs::DiscreteObserver / obs::AugmentedDiscreteObserver (observer.hpp, augmented_observer.hpp;
/// sample timing of docs/observer.md sec. 5):
///   sample 0:  z <- ILC z + L dy_0 - LD du_0
///   k >= 1:    z <- PHI z + GAMMA_U du_{k-1} + L dy_k - LD du_k,   X_hat = X_STAR + z[0..NX).
void emit_fixed_step(std::ostream& os, const std::string& P) {
  const std::string NX = P + "_NX", NZ = P + "_NZ", NU = P + "_NU", NY = P + "_NY";
  os << "/* Shared body of " << P << "_start and " << P << "_step: z <- M z [+ GAMMA_U du_prev] + L dy - LD du. */\n"
     << "static inline void " << P << "_update_(const double M[" << NZ << "][" << NZ << "], double z[" << NZ
     << "],\n    const double* u_prev, const double u[" << NU << "], const double y[" << NY << "], double X_hat["
     << NX << "]) {\n"
     << "  double dup[" << NU << "], du[" << NU << "], dy[" << NY << "], zn[" << NZ << "];\n"
     << "  int i, j;\n"
     << "  for (j = 0; j < " << NU << "; ++j) {\n"
     << "    du[j] = u[j] - " << P << "_U_STAR[j];\n"
     << "    dup[j] = u_prev ? u_prev[j] - " << P << "_U_STAR[j] : 0.0;\n"
     << "  }\n"
     << "  for (j = 0; j < " << NY << "; ++j) dy[j] = y[j] - " << P << "_Y_STAR[j];\n";
  // C++: z = M z; z += Nb du_prev; z += L dy; z -= LD du (augmented_observer.cpp, observer.hpp).
  cheader::emit_row_loop(os, P, [&](const std::string& a) { return (a == "M" ? "M" : P + "_" + a) + "[i][j]"; },
                         "sx + sp + sy - su");
  os << "  for (i = 0; i < " << NZ << "; ++i) z[i] = zn[i];\n"
     << "  if (X_hat)\n"
     << "    for (i = 0; i < " << NX << "; ++i) X_hat[i] = " << P << "_X_STAR[i] + zn[i];\n"
     << "}\n\n"
     << "/* The observer's runtime, one call per sample every " << P << "_DT seconds (C99, no allocation, no\n"
     << " * library calls). z: deviation estimate [" << NZ << "] = [X_hat - X_STAR; d], updated in place; set\n"
     << " * it to the prior's deviation (0: X_hat = X_STAR, d = 0) before sample 0. u: the inputs recorded\n"
     << " * with the sample [" << NU << "] (N m), applied from this sample on; u_prev: those of the previous\n"
     << " * sample; y: the measurements of the sample, read with u in force [" << NY << "] (channel order\n"
     << " * and units of " << P << "_Y_STAR). X_hat: the estimate at the sample [" << NX << "], may be NULL;\n"
     << " * the disturbance estimates d are z[" << NX << " .. " << NZ << "). */\n"
     << "static inline void " << P << "_start(double z[" << NZ << "], const double u[" << NU
     << "], const double y[" << NY << "],\n    double X_hat[" << NX << "]) {\n"
     << "  " << P << "_update_(" << P << "_ILC, z, 0, u, y, X_hat);\n"
     << "}\n"
     << "static inline void " << P << "_step(double z[" << NZ << "], const double u_prev[" << NU
     << "], const double u[" << NU << "],\n    const double y[" << NY << "], double X_hat[" << NX << "]) {\n"
     << "  " << P << "_update_(" << P << "_PHI, z, u_prev, u, y, X_hat);\n"
     << "}\n\n";
}

/// The arrays of a fixed-speed header (continuous model and gain, then the discrete part).
void emit_fixed_arrays(cheader::ArrayWriter& w, const FixedView& v) {
  const Labels S14 = cheader::state_labels(), &S = v.S, &U = v.U, &Y = v.Y;
  w.vector("X_STAR", v.pt.X_star, S14, "X*: equilibrium state");
  w.vector("U_STAR", v.pt.u_star, U, "u*: equilibrium input");
  w.vector("Y_STAR", v.pt.y_star, Y, "y*: equilibrium output");
  const std::string dx = "row i is d(state i)/dt [row unit / s] per unit of column j";
  const std::string per = "row unit per unit of column j";
  w.matrix("A", *v.A, S, S, "A = dh/dX at (X*, u*)", dx);
  w.matrix("B", *v.B, S, U, "B = dh/du at (X*, u*)", dx);
  w.matrix("C", *v.C, Y, S, "C: dy = C z + D du", per);
  w.matrix("D", *v.D, Y, U, "D: dy = C z + D du", per);
  w.matrix("G", *v.G, S, Y, "G: continuous observer gain (eq. 50a)", "[row unit / s] per unit of column (output) j");
  if (v.dt <= 0.0) return;
  w.matrix("AD", *v.Ad, S, S, "AD = expm(A DT) (ZOH)", per);
  w.matrix("BD", *v.Bd, S, U, "BD: ZOH input matrix", per);
  w.matrix("L", v.pt.L, S, Y, "L: discrete current-estimate gain", per);
  w.matrix("PHI", v.pt.PHI, S, S, "PHI = (I - L C) AD", per);
  w.matrix("ILC", v.pt.ILC, S, S, "ILC = I - L C (the update of sample 0)", per);
  w.matrix("GAMMA_U", v.pt.GAMMA_U, S, U, "GAMMA_U = (I - L C) BD, applied to du_{k-1}", per);
  w.matrix("LD", v.pt.LD, S, U, "LD = L D, applied to du_k (y_k is read with u_k in force)", per);
}

std::string render_fixed(const FixedView& v, const std::string& P, const std::string& source) {
  cheader::check_prefix(P);
  cheader::ArrayWriter w(P, source);
  emit_fixed_arrays(w, v);
  const bool disc = v.dt > 0.0;
  std::ostringstream os;
  os << v.intro << " * Deviation coordinates: z = [X - X_STAR; d], du = u - U_STAR, dy = y - Y_STAR.\n"
     << " * Continuous (eq. 50a): dz/dt = (A - G C) z + G dy + (B - G D) du.\n";
  if (disc)
    os << " * Discrete, current-estimate form, every DT seconds (u_k applied from sample k on, y_k read\n"
       << " * with u_k in force): z_0 = ILC z_prior + L dy_0 - LD du_0, then\n"
       << " *   z_k = PHI z_{k-1} + GAMMA_U du_{k-1} + L dy_k - LD du_k,\n"
       << " *   PHI = (I - L C) AD,  GAMMA_U = (I - L C) BD,  LD = L D,  ILC = I - L C.\n"
       << cheader::cost_comment(v.dims, w.doubles(), false);
  else
    os << " * Memory: constant arrays " << w.doubles() << " doubles = " << 8 * w.doubles() << " bytes (no discrete part, no step).\n";
  os << " */\n";
  const std::string guard = P + "_GAIN_H";
  os << "#ifndef " << guard << "\n#define " << guard << "\n\n"
     << "#define " << P << "_NX " << v.dims.nx << "  /* estimated states X */\n"
     << "#define " << P << "_NA " << v.dims.na << "  /* disturbance states d */\n"
     << "#define " << P << "_NZ " << v.dims.nz() << "  /* observer states z = [X - X*; d] */\n"
     << "#define " << P << "_NU " << v.dims.nu << "  /* inputs */\n"
     << "#define " << P << "_NY " << v.dims.ny << "  /* outputs */\n"
     << "#define " << P << "_HAS_DISCRETE " << (disc ? 1 : 0) << "\n\n"
     << "static const double " << P << "_SPEED = " << cheader::num(v.speed) << ";  /* [m/s] design speed */\n";
  if (disc) os << "static const double " << P << "_DT = " << cheader::num(v.dt) << ";  /* [s] sample time */\n";
  os << "\n" << w.text();
  if (disc) emit_fixed_step(os, P);
  os << "#endif /* " << guard << " */\n";
  return os.str();
}

std::string design_intro(const obs::ObserverDesign& d) {
  std::ostringstream os;
  os << " * Vehicle '" << d.vehicle_name << "', straight running at " << cheader::num(d.speed) << " m/s ("
     << cheader::num(units::mps_to_kph(d.speed)) << " km/h); model " << to_string(d.cfg.formulation) << "/"
     << to_string(d.cfg.profile) << "/" << to_string(d.cfg.contact) << "/" << to_string(d.cfg.tyre_law) << ".\n"
     << " * Sensor set '" << d.sensors.name << "', weights '" << d.weights_name << "'. CARE residual "
     << cheader::num(d.riccati_residual) << ", slowest observer pole " << cheader::num(d.slowest_pole()) << " 1/s.\n"
     << " * Undetectable states (no gain, propagated open loop):";
  for (int s : d.undetectable_states) os << " " << kStateNames[static_cast<std::size_t>(s)];
  if (d.undetectable_states.empty()) os << " none";
  os << ".\n";
  return os.str();
}

}  // namespace

std::string gain_header(const obs::ObserverDesign& d, const std::string& P) {
  FixedView v;
  v.intro = "/* Observer gain exported by moto (paper eq. (50a), docs/observer.md sec. 2). Generated file: do not edit.\n" +
            design_intro(d) + " * No disturbance states (NA = 0, z = X - X_STAR).\n";
  v.S = cheader::state_labels();
  v.U = cheader::input_labels();
  v.Y = cheader::output_labels(d.sensors);
  v.dims.ny = d.outputs();
  v.speed = d.speed;
  v.A = &d.A, v.B = &d.B, v.C = &d.C, v.D = &d.D, v.G = &d.G;
  if (d.discrete) {
    const obs::DiscreteDesign& dd = *d.discrete;
    v.dt = dd.dt, v.Ad = &dd.Ad, v.Bd = &dd.Bd;
    v.pt = cheader::precompose(d.speed, d.X_star, d.u_star, d.y_star, dd.Ad, dd.Bd, dd.L, d.C, d.D);
  } else {
    v.pt.X_star = d.X_star, v.pt.u_star = d.u_star, v.pt.y_star = d.y_star;
  }
  return render_fixed(v, P, "C header");
}

void write_gain_header(const std::string& path, const obs::ObserverDesign& d, const std::string& prefix) {
  require_finite_design(path, d);
  const std::string text = gain_header(d, prefix);
  write_file_atomic(path, [&](std::ostream& os) { os << text; });
}

std::string augmented_gain_header(const obs::AugmentedDesign& d, const std::string& P, const std::string& source) {
  FixedView v;
  std::ostringstream intro;
  intro << "/* Augmented observer '" << d.augmentation.name << "' exported by moto (docs/observer.md sec. 11). Generated"
        << " file: do not edit.\n"
        << design_intro(d.base) << " * Disturbance states d (z[" << ix::n << " ..]), each a random walk or a"
        << " Gauss-Markov process:";
  for (const obs::DisturbanceSpec& s : d.augmentation.states)
    intro << "\n *   " << obs::to_string(s.kind) << " [" << obs::unit_of(s.kind) << "]"
          << (s.time_constant > 0.0 ? ", tau " + cheader::num(s.time_constant) + " s" : ", random walk");
  intro << ".\n * Augmented slowest observer pole " << cheader::num(d.slowest_pole()) << " 1/s.\n"
        << cheader::augmentation_note(d.augmentation);
  v.intro = intro.str();
  v.S = cheader::augmented_state_labels(d.augmentation);
  v.U = cheader::input_labels();
  v.Y = cheader::output_labels(d.base.sensors);
  v.dims.ny = d.base.outputs();
  v.dims.na = d.augmentation.size();
  v.speed = d.base.speed;
  v.A = &d.model.A, v.B = &d.model.B, v.C = &d.model.C, v.D = &d.model.D, v.G = &d.G;
  if (d.dt > 0.0) {
    v.dt = d.dt, v.Ad = &d.Ad, v.Bd = &d.Bd;
    v.pt = cheader::precompose(d.base.speed, d.base.X_star, d.base.u_star, d.base.y_star, d.Ad, d.Bd, d.L, d.model.C,
                               d.model.D);
  } else {
    v.pt.X_star = d.base.X_star, v.pt.u_star = d.base.u_star, v.pt.y_star = d.base.y_star;
  }
  return render_fixed(v, P, source);
}

void write_augmented_gain_header(const std::string& path, const obs::AugmentedDesign& d, const std::string& prefix) {
  const std::string text = augmented_gain_header(d, prefix, path);
  write_file_atomic(path, [&](std::ostream& os) { os << text; });
}

}  // namespace moto::io
