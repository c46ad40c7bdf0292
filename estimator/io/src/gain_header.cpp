// C header export of an observer design (gain_io.hpp; docs/observer.md, "C header").
#include "moto/io/gain_io.hpp"

#include <cctype>
#include <cstdio>
#include <sstream>
#include <stdexcept>

#include "moto/estimator/units.hpp"
#include "moto/io/atomic_file.hpp"

namespace moto::io {

namespace {

std::string num(double x) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", x);
  return buf;
}

struct Labels {
  std::vector<std::string> name, unit;
};

Labels state_labels() {
  Labels l;
  for (int i = 0; i < ix::n; ++i) {
    l.name.push_back(kStateNames[static_cast<std::size_t>(i)]);
    l.unit.push_back(kStateUnits[static_cast<std::size_t>(i)]);
  }
  return l;
}
Labels input_labels() {
  Labels l;
  for (int i = 0; i < iu::n; ++i) {
    l.name.push_back(kInputNames[static_cast<std::size_t>(i)]);
    l.unit.push_back("N m");
  }
  return l;
}
Labels output_labels(const SensorSet& s) {
  Labels l;
  for (const ChannelSpec& c : s.channels) {
    l.name.push_back(to_string(c.channel));
    l.unit.push_back(unit_of(c.channel));
  }
  return l;
}

void emit_vector(std::ostream& os, const std::string& name, const Eigen::VectorXd& v, const Labels& lab,
                 const std::string& what) {
  os << "/* " << what << " [" << v.size() << "] */\n";
  os << "static const double " << name << "[" << v.size() << "] = {\n";
  for (Eigen::Index i = 0; i < v.size(); ++i)
    os << "  " << num(v(i)) << (i + 1 < v.size() ? "," : " ") << "  /* " << lab.name[static_cast<std::size_t>(i)]
       << " [" << lab.unit[static_cast<std::size_t>(i)] << "] */\n";
  os << "};\n\n";
}

void emit_matrix(std::ostream& os, const std::string& name, const Eigen::MatrixXd& M, const Labels& rows,
                 const Labels& cols, const std::string& what, const std::string& unit_rule) {
  os << "/* " << what << " [" << M.rows() << "][" << M.cols() << "], row-major.\n"
     << " * Units: " << unit_rule << ".\n * Columns:";
  for (std::size_t j = 0; j < cols.name.size(); ++j)
    os << (j % 6 == 0 ? "\n *  " : " ") << j << " " << cols.name[j] << " [" << cols.unit[j] << "]" << (j + 1 < cols.name.size() ? "," : "");
  os << "\n */\n";
  os << "static const double " << name << "[" << M.rows() << "][" << M.cols() << "] = {\n";
  for (Eigen::Index i = 0; i < M.rows(); ++i) {
    os << "  {";
    for (Eigen::Index j = 0; j < M.cols(); ++j) os << num(M(i, j)) << (j + 1 < M.cols() ? ", " : "");
    os << "}" << (i + 1 < M.rows() ? "," : " ") << "  /* " << rows.name[static_cast<std::size_t>(i)] << " ["
       << rows.unit[static_cast<std::size_t>(i)] << "] */\n";
  }
  os << "};\n\n";
}

/// Self-contained C99 runtime of the discrete observer (current-estimate form), appended to the
/// header when the design has a discrete part. Same arithmetic, in the same order, as
/// obs::DiscreteObserver (observer.hpp; sample timing of docs/observer.md sec. 5):
///   sample 0:  x <- ILC x + L dy_0 - LD du_0
///   k >= 1:    x <- PHI x + GAMMA_U du_{k-1} + L dy_k - LD du_k,   X_hat = X_STAR + x.
void emit_c_step(std::ostream& os, const std::string& P) {
  const std::string NX = P + "_NX", NU = P + "_NU", NY = P + "_NY";
  os << "/* Shared body of " << P << "_start and " << P << "_step: x <- M x [+ GAMMA_U du_prev] + L dy - LD du. */\n"
     << "static inline void " << P << "_update_(const double M[" << NX << "][" << NX << "], double x[" << NX
     << "],\n    const double* u_prev, const double u[" << NU << "], const double y[" << NY << "], double X_hat["
     << NX << "]) {\n"
     << "  double dup[" << NU << "], du[" << NU << "], dy[" << NY << "], xn[" << NX << "];\n"
     << "  int i, j;\n"
     << "  for (j = 0; j < " << NU << "; ++j) {\n"
     << "    du[j] = u[j] - " << P << "_U_STAR[j];\n"
     << "    dup[j] = u_prev ? u_prev[j] - " << P << "_U_STAR[j] : 0.0;\n"
     << "  }\n"
     << "  for (j = 0; j < " << NY << "; ++j) dy[j] = y[j] - " << P << "_Y_STAR[j];\n"
     << "  for (i = 0; i < " << NX << "; ++i) {\n"
     << "    double s = 0.0;\n"
     << "    for (j = 0; j < " << NX << "; ++j) s += M[i][j] * x[j];\n"
     << "    if (u_prev)\n"
     << "      for (j = 0; j < " << NU << "; ++j) s += " << P << "_GAMMA_U[i][j] * dup[j];\n"
     << "    for (j = 0; j < " << NY << "; ++j) s += " << P << "_L[i][j] * dy[j];\n"
     << "    for (j = 0; j < " << NU << "; ++j) s -= " << P << "_LD[i][j] * du[j];\n"
     << "    xn[i] = s;\n"
     << "  }\n"
     << "  for (i = 0; i < " << NX << "; ++i) {\n"
     << "    x[i] = xn[i];\n"
     << "    if (X_hat) X_hat[i] = " << P << "_X_STAR[i] + xn[i];\n"
     << "  }\n"
     << "}\n\n"
     << "/* The observer's runtime, one call per sample every " << P << "_DT seconds (C99, no allocation, no\n"
     << " * library calls). x: deviation estimate x = X_hat - X_STAR [" << NX << "], updated in place; set\n"
     << " * it to the prior's deviation (0: X_hat = X_STAR) before sample 0. u: the inputs recorded with\n"
     << " * the sample [" << NU << "] (N m), applied from this sample on; u_prev: those of the previous\n"
     << " * sample; y: the measurements of the sample, read with u in force [" << NY << "] (channel order\n"
     << " * and units of " << P << "_Y_STAR). X_hat: the estimate at the sample [" << NX << "], may be NULL. */\n"
     << "static inline void " << P << "_start(double x[" << NX << "], const double u[" << NU
     << "], const double y[" << NY << "],\n    double X_hat[" << NX << "]) {\n"
     << "  " << P << "_update_(" << P << "_ILC, x, 0, u, y, X_hat);\n"
     << "}\n"
     << "static inline void " << P << "_step(double x[" << NX << "], const double u_prev[" << NU
     << "], const double u[" << NU << "],\n    const double y[" << NY << "], double X_hat[" << NX << "]) {\n"
     << "  " << P << "_update_(" << P << "_PHI, x, u_prev, u, y, X_hat);\n"
     << "}\n\n";
}

}  // namespace

std::string gain_header(const obs::ObserverDesign& d, const std::string& P) {
  for (char c : P)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_'))
      throw std::invalid_argument("gain header: prefix '" + P + "' is not a C identifier");
  const Labels S = state_labels(), U = input_labels(), Y = output_labels(d.sensors);
  std::ostringstream os;
  os << "/* Observer gain exported by moto (paper eq. (50a), docs/observer.md sec. 2). Generated file: do not edit.\n"
     << " * Vehicle '" << d.vehicle_name << "', straight running at " << num(d.speed) << " m/s ("
     << num(units::mps_to_kph(d.speed)) << " km/h); model " << to_string(d.cfg.formulation) << "/" << to_string(d.cfg.profile)
     << "/" << to_string(d.cfg.contact) << "/" << to_string(d.cfg.tyre_law) << ".\n"
     << " * Sensor set '" << d.sensors.name << "', weights '" << d.weights_name << "'. CARE residual "
     << num(d.riccati_residual) << ", slowest observer pole " << num(d.slowest_pole()) << " 1/s.\n"
     << " * Deviation coordinates: x = X - X_STAR, du = u - U_STAR, dy = y - Y_STAR.\n"
     << " * Continuous (eq. 50a): dx/dt = (A - G C) x + G dy + (B - G D) du.\n";
  if (d.discrete)
    os << " * Discrete, current-estimate form, every DT seconds (u_k applied from sample k on, y_k read\n"
       << " * with u_k in force): x_0 = ILC x_prior + L dy_0 - LD du_0, then\n"
       << " *   x_k = PHI x_{k-1} + GAMMA_U du_{k-1} + L dy_k - LD du_k,\n"
       << " *   PHI = (I - L C) AD,  GAMMA_U = (I - L C) BD,  LD = L D,  ILC = I - L C.\n";
  os << " * Undetectable states (no gain, propagated open loop):";
  for (int s : d.undetectable_states) os << " " << kStateNames[static_cast<std::size_t>(s)];
  if (d.undetectable_states.empty()) os << " none";
  os << ".\n */\n";
  const std::string guard = P + "_GAIN_H";
  os << "#ifndef " << guard << "\n#define " << guard << "\n\n";
  os << "#define " << P << "_NX " << ix::n << "  /* states */\n";
  os << "#define " << P << "_NU " << iu::n << "  /* inputs */\n";
  os << "#define " << P << "_NY " << d.outputs() << "  /* outputs */\n";
  os << "#define " << P << "_HAS_DISCRETE " << (d.discrete ? 1 : 0) << "\n\n";
  os << "static const double " << P << "_SPEED = " << num(d.speed) << ";  /* [m/s] design speed */\n";
  if (d.discrete) os << "static const double " << P << "_DT = " << num(d.discrete->dt) << ";  /* [s] sample time */\n";
  os << "\n";
  emit_vector(os, P + "_X_STAR", d.X_star, S, "X*: equilibrium state");
  emit_vector(os, P + "_U_STAR", d.u_star, U, "u*: equilibrium input");
  emit_vector(os, P + "_Y_STAR", d.y_star, Y, "y*: equilibrium output");
  const std::string dx = "row i is d(state i)/dt [row unit / s] per unit of column j";
  emit_matrix(os, P + "_A", d.A, S, S, "A = dh/dX at (X*, u*)", dx);
  emit_matrix(os, P + "_B", d.B, S, U, "B = dh/du at (X*, u*)", dx);
  emit_matrix(os, P + "_C", d.C, Y, S, "C: dy = C x + D du", "row unit per unit of column j");
  emit_matrix(os, P + "_D", d.D, Y, U, "D: dy = C x + D du", "row unit per unit of column j");
  emit_matrix(os, P + "_G", d.G, S, Y, "G: continuous observer gain (eq. 50a)",
              "[row unit / s] per unit of column (output) j");
  if (d.discrete) {
    const obs::DiscreteDesign& dd = *d.discrete;
    const Eigen::MatrixXd ILC = Eigen::MatrixXd::Identity(ix::n, ix::n) - dd.L * d.C;
    emit_matrix(os, P + "_AD", dd.Ad, S, S, "AD = expm(A DT) (ZOH)", "row unit per unit of column j");
    emit_matrix(os, P + "_BD", dd.Bd, S, U, "BD: ZOH input matrix", "row unit per unit of column j");
    emit_matrix(os, P + "_L", dd.L, S, Y, "L: discrete current-estimate gain", "row unit per unit of column j");
    emit_matrix(os, P + "_PHI", ILC * dd.Ad, S, S, "PHI = (I - L C) AD", "row unit per unit of column j");
    emit_matrix(os, P + "_ILC", ILC, S, S, "ILC = I - L C (the update of sample 0)", "row unit per unit of column j");
    emit_matrix(os, P + "_GAMMA_U", ILC * dd.Bd, S, U, "GAMMA_U = (I - L C) BD, applied to du_{k-1}",
                "row unit per unit of column j");
    emit_matrix(os, P + "_LD", dd.L * d.D, S, U, "LD = L D, applied to du_k (y_k is read with u_k in force)",
                "row unit per unit of column j");
  }
  if (d.discrete) emit_c_step(os, P);
  os << "#endif /* " << guard << " */\n";
  return os.str();
}

void write_gain_header(const std::string& path, const obs::ObserverDesign& d, const std::string& prefix) {
  require_finite_design(path, d);
  const std::string text = gain_header(d, prefix);
  write_file_atomic(path, [&](std::ostream& os) { os << text; });
}

}  // namespace moto::io
