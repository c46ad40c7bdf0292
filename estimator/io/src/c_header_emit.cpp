// Shared emitters of the C observer headers (c_header_emit.hpp; docs/observer.md sec. 7).
#include "c_header_emit.hpp"

#include <cctype>
#include <cmath>
#include <cstdio>
#include <iomanip>
#include <ostream>
#include <sstream>
#include <stdexcept>

#include "moto/estimator/state.hpp"
#include "moto/estimator/units.hpp"
#include "moto/io/input_error.hpp"

namespace moto::io::cheader {

std::string num(double x) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", x);
  return buf;
}

Labels state_labels() {
  Labels l;
  for (int i = 0; i < ix::n; ++i) {
    l.name.push_back(kStateNames[static_cast<std::size_t>(i)]);
    l.unit.push_back(kStateUnits[static_cast<std::size_t>(i)]);
  }
  return l;
}

Labels augmented_state_labels(const obs::Augmentation& a) {
  Labels l = state_labels();
  for (const obs::DisturbanceSpec& s : a.states) {
    l.name.push_back(std::string("d_") + obs::to_string(s.kind));
    l.unit.push_back(obs::unit_of(s.kind));
  }
  return l;
}

std::string augmentation_note(const obs::Augmentation& a) {
  std::string out;
  if (a.resistance_prior.on()) {
    std::ostringstream os;  // the file's values, as written there (6 digits); the design's numbers below are exact
    os << std::setprecision(6) << " * Rolling-resistance prior f_r0 = " << a.resistance_prior.rolling_resistance << " (range "
       << a.resistance_prior.low << ".." << a.resistance_prior.high
       << ") in the design's model: X*, u*, y* and the matrices include it, and resistance_total is the resistance\n"
          " * beyond f_r0 (F_fz + F_rz) (docs/observer.md sec. 11.7).\n";
    out = os.str();
  }
  if (!a.has_prior()) {
    if (a.calibration.on()) {  // the steady gain's calibration is its start alone (sec. 11.12)
      std::ostringstream os;
      os << " * The standstill gyro calibration ([calibration], sec. 11.9, 11.12) is not in this header: the calling\n"
            " * code starts the gyro-bias entries of z at its own mean of the gyro channels over "
         << a.calibration.standstill_s << " s\n * of standstill (ignition on, machine still) before sample 0.\n";
      out += os.str();
    }
    return out;
  }
  out += std::string(" * Steady gain L only: the time-varying (Riccati) start from the augmentation's prior_std"
                     " (docs/observer.md sec. 11.1)") +
         (a.adaptation.on() ? " and its adaptive process-noise scale (sec. 11.2) are" : " is") +
         " not representable in this header.\n";
  if (a.calibration.on())
    out += " * Nor is the standstill gyro calibration ([calibration], sec. 11.9): the calling code may start the\n"
           " * gyro-bias entries of z at its own standstill mean of the gyro channels.\n";
  return out;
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

Labels speed_labels(const std::vector<double>& speeds, const std::string& unit) {
  Labels l;
  for (double v : speeds) {
    l.name.push_back(num(units::mps_to_kph(v)) + " km/h");
    l.unit.push_back(unit);
  }
  return l;
}

void check_prefix(const std::string& P) {
  bool ok = !P.empty() && !std::isdigit(static_cast<unsigned char>(P.front()));
  for (char c : P) ok = ok && (std::isalnum(static_cast<unsigned char>(c)) || c == '_');
  if (!ok) throw std::invalid_argument("gain header: prefix '" + P + "' is not a C identifier");
}

StepPoint precompose(double speed, const Eigen::VectorXd& X_star, const Eigen::VectorXd& u_star,
                     const Eigen::VectorXd& y_star, const Eigen::MatrixXd& Ad, const Eigen::MatrixXd& Bd,
                     const Eigen::MatrixXd& L, const Eigen::MatrixXd& C, const Eigen::MatrixXd& D) {
  StepPoint p;
  p.speed = speed;
  p.X_star = X_star;
  p.u_star = u_star;
  p.y_star = y_star;
  // The expressions of augmented_observer.cpp's precompose (and DiscreteObserver's), so the
  // entries are bit for bit those the C++ runtime steps with.
  p.ILC = Eigen::MatrixXd::Identity(Ad.rows(), Ad.rows()) - L * C;
  p.PHI = p.ILC * Ad;
  p.GAMMA_U = p.ILC * Bd;
  p.L = L;
  p.LD = L * D;
  return p;
}

// ---------------------------------------------------------------- arrays

void ArrayWriter::check_finite(const std::string& name, const Eigen::MatrixXd& M, int k) const {
  for (Eigen::Index i = 0; i < M.rows(); ++i)
    for (Eigen::Index j = 0; j < M.cols(); ++j)
      if (!std::isfinite(M(i, j)))
        throw InputError(source_, P_ + "_" + name + (k >= 0 ? "[" + std::to_string(k) + "]" : "") + "[" +
                                      std::to_string(i) + "][" + std::to_string(j) + "]",
                         "non-finite entry " + num(M(i, j)) + "; a header carries finite numbers only");
}

void ArrayWriter::header(const std::string& what, const std::string& dims, const Labels& cols, const std::string& unit_rule) {
  os_ << "/* " << what << " " << dims << ", row-major.\n * Units: " << unit_rule << ".\n * Columns:";
  for (std::size_t j = 0; j < cols.name.size(); ++j)
    os_ << (j % 6 == 0 ? "\n *  " : " ") << j << " " << cols.name[j] << " [" << cols.unit[j] << "]"
        << (j + 1 < cols.name.size() ? "," : "");
  os_ << "\n */\n";
}

void ArrayWriter::rows(const Eigen::MatrixXd& M, const Labels& r, const std::string& indent) {
  for (Eigen::Index i = 0; i < M.rows(); ++i) {
    os_ << indent << "{";
    for (Eigen::Index j = 0; j < M.cols(); ++j) os_ << num(M(i, j)) << (j + 1 < M.cols() ? ", " : "");
    const bool last = i + 1 == M.rows();
    os_ << "}" << (last ? " " : ",") << "  /* " << r.name[static_cast<std::size_t>(i)] << " ["
        << r.unit[static_cast<std::size_t>(i)] << "] */\n";
  }
  doubles_ += static_cast<long>(M.size());
}

void ArrayWriter::vector(const std::string& name, const Eigen::VectorXd& v, const Labels& r, const std::string& what) {
  check_finite(name, v, -1);
  os_ << "/* " << what << " [" << v.size() << "] */\n";
  os_ << "static const double " << P_ << "_" << name << "[" << v.size() << "] = {\n";
  for (Eigen::Index i = 0; i < v.size(); ++i)
    os_ << "  " << num(v(i)) << (i + 1 < v.size() ? "," : " ") << "  /* " << r.name[static_cast<std::size_t>(i)]
        << " [" << r.unit[static_cast<std::size_t>(i)] << "] */\n";
  os_ << "};\n\n";
  doubles_ += static_cast<long>(v.size());
}

void ArrayWriter::matrix(const std::string& name, const Eigen::MatrixXd& M, const Labels& r, const Labels& cols,
                         const std::string& what, const std::string& unit_rule) {
  check_finite(name, M, -1);
  const std::string dims = "[" + std::to_string(M.rows()) + "][" + std::to_string(M.cols()) + "]";
  header(what, dims, cols, unit_rule);
  os_ << "static const double " << P_ << "_" << name << dims << " = {\n";
  rows(M, r, "  ");
  os_ << "};\n\n";
}

void ArrayWriter::stack(const std::string& name, const std::vector<Eigen::MatrixXd>& Ms, const Labels& grid,
                        const Labels& r, const Labels& cols, const std::string& what, const std::string& unit_rule) {
  for (std::size_t k = 0; k < Ms.size(); ++k) check_finite(name, Ms[k], static_cast<int>(k));
  const std::string dims = "[" + std::to_string(Ms.size()) + "][" + std::to_string(Ms.front().rows()) + "][" +
                           std::to_string(Ms.front().cols()) + "]";
  header(what + ", one matrix per grid speed", dims, cols, unit_rule);
  os_ << "static const double " << P_ << "_" << name << dims << " = {\n";
  for (std::size_t k = 0; k < Ms.size(); ++k) {
    os_ << "  { /* [" << k << "] " << grid.name[k] << " */\n";
    rows(Ms[k], r, "    ");
    os_ << "  }" << (k + 1 < Ms.size() ? "," : "") << "\n";
  }
  os_ << "};\n\n";
}

// ---------------------------------------------------------------- C step

void emit_row_loop(std::ostream& os, const std::string& P, const std::function<std::string(const std::string&)>& e,
                   const std::string& combine) {
  const std::string NZ = P + "_NZ", NU = P + "_NU", NY = P + "_NY";
  os << "  for (i = 0; i < " << NZ << "; ++i) {\n"
     << "    double sx = 0.0, sp = 0.0, sy = 0.0, su = 0.0;\n"
     << "    for (j = 0; j < " << NZ << "; ++j) sx += " << e("M") << " * z[j];\n"
     << "    if (u_prev)\n"
     << "      for (j = 0; j < " << NU << "; ++j) sp += " << e("GAMMA_U") << " * dup[j];\n"
     << "    for (j = 0; j < " << NY << "; ++j) sy += " << e("L") << " * dy[j];\n"
     << "    for (j = 0; j < " << NU << "; ++j) su += " << e("LD") << " * du[j];\n"
     << "    zn[i] = " << combine << ";\n"
     << "  }\n";
}

std::string cost_comment(const Dims& d, long array_doubles, bool scheduled) {
  const long E = d.step_entries(), nz = d.nz();
  const long step_doubles = d.ns * (2 * nz * nz + nz * (2 * d.nu + d.ny) + d.nx + d.nu + d.ny) + (scheduled ? d.ns : 0);
  const long stack = scheduled ? d.nx + 2 * d.nu + d.ny + 2 * nz : 2 * d.nu + d.ny + nz;
  const long op_vectors = d.nx + d.nu + d.ny;  // X*, u*, y* entries blended per step
  // 3 per row combining its four sums; du, du_prev, dy; X_hat = X* + z (scheduled: also z = X_hat - X*).
  const long adds = 3 * nz + 2 * d.nu + d.ny + (scheduled ? 2 : 1) * d.nx;
  std::ostringstream os;
  os << " * Memory: constant arrays " << array_doubles << " doubles = " << 8 * array_doubles << " bytes";
  if (array_doubles == step_doubles)
    os << ", all read by the step.\n";
  else
    os << "; the step reads " << step_doubles << " doubles = " << 8 * step_doubles
       << " bytes of them\n *   (X_STAR, U_STAR, Y_STAR, PHI, ILC, GAMMA_U, L, LD; the others are reference data and may be"
       << " left out).\n";
  os << " * State kept by the caller: " << nz << " doubles = " << 8 * nz << " bytes; stack per call: " << stack
     << " doubles = " << 8 * stack << " bytes.\n"
     << " * Cost per step (k >= 1): " << E << " multiply-adds (" << nz << " x (" << nz << " + 2 x " << d.nu << " + "
     << d.ny << ")) and " << adds << " additions (row sums, deviations, X_hat)";
  if (scheduled)
    os << ";\n *   plus the blend of every entry read, (1 - w) a + w b: " << E + op_vectors << " blends of 2 multiplies"
       << " and 1 addition,\n *   1 division for the weight and at most " << d.ns - 1 << " comparisons for the bracket";
  os << ". Sample 0: " << nz * (nz + d.nu + d.ny) << " multiply-adds (no GAMMA_U).\n";
  return os.str();
}

}  // namespace moto::io::cheader
