// Observability report (docs/observer.md sec. 4). See observability_report.hpp and docs/observer.md.
#include "moto/estimator/observer/observability_report.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/SVD>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "moto/estimator/linear/observability.hpp"
#include "dominant_states.hpp"

namespace moto::obs {

namespace {
using cd = std::complex<double>;

/// sigma_min([A - lambda I; C]) for the (already scaled) pair.
double sigma_min(const Eigen::MatrixXd& A, const Eigen::MatrixXd& C, cd lambda) {
  const Eigen::Index n = A.rows(), m = C.rows();
  Eigen::MatrixXcd M(n + m, n);
  M.topRows(n) = A.cast<cd>();
  M.topRows(n).diagonal().array() -= lambda;
  M.bottomRows(m) = C.cast<cd>();
  return Eigen::JacobiSVD<Eigen::MatrixXcd>(M).singularValues().minCoeff();
}

double spectral_norm(const Eigen::MatrixXd& A, const Eigen::MatrixXd& C) {
  Eigen::MatrixXd AC(A.rows() + C.rows(), A.cols());
  AC << A, C;
  return Eigen::JacobiSVD<Eigen::MatrixXd>(AC).singularValues()(0);
}

using detail::dominant;

void add_unique(std::vector<int>& to, const std::vector<int>& from) {
  for (int i : from)
    if (std::find(to.begin(), to.end(), i) == to.end()) to.push_back(i);
}

/// Throws std::invalid_argument unless A is 14 x 14, C m x 14, R m x m (m > 0), all finite,
/// diag(R) > 0 and the Gramian horizon finite and > 0.
void check_inputs(const Eigen::MatrixXd& A, const Eigen::MatrixXd& C, const Eigen::MatrixXd& R,
                  const ObservabilityOptions& opt) {
  const Eigen::Index n = ix::n, m = C.rows();
  if (A.rows() != n || A.cols() != n || C.cols() != n || R.rows() != m || R.cols() != m || m == 0)
    throw std::invalid_argument("analyze_observability: A must be 14 x 14, C m x 14 and R m x m (m > 0)");
  if (!A.allFinite() || !C.allFinite() || !R.allFinite())
    throw std::invalid_argument("analyze_observability: A, C or R has non-finite entries");
  if (!(R.diagonal().array() > 0.0).all())
    throw std::invalid_argument("analyze_observability: R must have a positive diagonal");
  if (!(opt.horizon > 0.0) || !std::isfinite(opt.horizon))
    throw std::invalid_argument("observability horizon (--horizon) must be finite and > 0 s");
}

/// The pair scaled by the state and output scales (full and with the decoupled states removed)
/// and the spectral norms ||[A; C]||_2 that normalize the PBH margins.
struct ScaledPairs {
  const Eigen::MatrixXd& As;   // [14 x 14]
  const Eigen::MatrixXd& Cs;   // [m x 14]
  double norm_full;            // [-]
  const Eigen::MatrixXd& Ars;  // [nr x nr]
  const Eigen::MatrixXd& Crs;  // [m x nr]
  double norm_red;             // [-]
};

/// rep.modes (sorted by real part, descending) and the unobservable and weak states they name.
void add_modes(const Eigen::MatrixXd& A, const linear::ReducedSystem& red, const ScaledPairs& sp,
               const ObservabilityOptions& opt, ObservabilityReport& rep) {
  // Modes: eigenvalues of the reduced A plus A(j, j) of each removed state (A is block
  // triangular after a permutation, so these are exactly the eigenvalues of A).
  for (Eigen::Index j : red.removed) {
    ModeInfo mi;
    mi.eigenvalue = A(j, j);
    mi.decoupled = true;
    mi.pbh_sigma = sigma_min(sp.As, sp.Cs, mi.eigenvalue) / sp.norm_full;
    mi.observable = mi.pbh_sigma > opt.pbh_threshold;
    mi.dominant_states = {static_cast<int>(j)};
    rep.modes.push_back(mi);
  }
  const Eigen::Index nr = red.A.rows();
  if (nr > 0) {
    const Eigen::EigenSolver<Eigen::MatrixXd> es(sp.Ars, true);
    for (Eigen::Index k = 0; k < nr; ++k) {
      ModeInfo mi;
      mi.eigenvalue = es.eigenvalues()(k);
      Eigen::VectorXcd v = es.eigenvectors().col(k);
      v /= v.norm();
      mi.pbh_sigma = sigma_min(sp.As, sp.Cs, mi.eigenvalue) / sp.norm_full;
      mi.pbh_sigma_reduced = sigma_min(sp.Ars, sp.Crs, mi.eigenvalue) / sp.norm_red;
      mi.observable = mi.pbh_sigma > opt.pbh_threshold && mi.pbh_sigma_reduced > opt.pbh_threshold;
      mi.information_rate = (sp.Crs.cast<cd>() * v).squaredNorm();
      mi.weak = mi.observable && mi.information_rate < opt.weak_information_rate;
      mi.dominant_states = dominant(v, red.kept, opt.dominant_share);
      rep.modes.push_back(mi);
    }
  }
  std::stable_sort(rep.modes.begin(), rep.modes.end(), [](const ModeInfo& a, const ModeInfo& b) {
    if (a.eigenvalue.real() != b.eigenvalue.real()) return a.eigenvalue.real() > b.eigenvalue.real();
    return a.eigenvalue.imag() > b.eigenvalue.imag();
  });
  for (const ModeInfo& mi : rep.modes) {
    if (!mi.observable) add_unique(rep.unobservable_states, mi.dominant_states);
    if (mi.weak) add_unique(rep.weak_states, mi.dominant_states);
  }
}

}  // namespace

namespace {
// Output scales Ny [m] of the report (ObservabilityReport::output_scale).
Eigen::VectorXd balanced_output_scale(const State& N, const Eigen::MatrixXd& A, const Eigen::MatrixXd& C,
                                      const Eigen::MatrixXd& R) {
  // Output i is scaled by its noise sqrt(R_ii); a row of the scaled C = Ny^-1 C N longer than
  // ||N^-1 A N||_2 is shortened to that length. Row scaling of C leaves the rank of
  // [A - lambda I; C] unchanged, so this changes no exact verdict; it only stops one very precise
  // sensor (tiny noise density) from inflating ||[A~; C~]||, which normalises every PBH margin,
  // until all other modes look unobservable.
  const Eigen::MatrixXd As = N.cwiseInverse().asDiagonal() * A * N.asDiagonal();
  const double normA = Eigen::JacobiSVD<Eigen::MatrixXd>(As).singularValues()(0);
  Eigen::VectorXd Ny = R.diagonal().cwiseSqrt();
  for (Eigen::Index i = 0; i < C.rows(); ++i) {
    const double row = (C.row(i) * N.asDiagonal()).norm();  // [output unit]
    if (normA > 0.0 && row > normA * Ny(i)) Ny(i) = row / normA;
  }
  return Ny;
}
}  // namespace

State nominal_state_scale(const VehicleParams& p) {
  State N;
  N(ix::psi) = N(ix::phi) = N(ix::delta) = 0.1;                     // rad
  N(ix::v_x) = 1.0;                                                 // m/s
  N(ix::v_y) = 0.1;                                                 // m/s
  N(ix::psi_dot) = N(ix::phi_dot) = N(ix::delta_dot) = 0.1;         // rad/s
  N(ix::thf_dot) = 1.0 / p.front_wheel.radius;                      // rad/s: 1 m/s of rim speed
  N(ix::thr_dot) = 1.0 / p.rear_wheel.radius;                       // rad/s
  N(ix::F_fx) = N(ix::F_rx) = N(ix::F_fy) = N(ix::F_ry) = 100.0;    // N
  return N;
}

std::string state_list(const std::vector<int>& states) {
  std::string s;
  for (int i : states) s += (s.empty() ? "" : ", ") + std::string(kStateNames[static_cast<std::size_t>(i)]);
  return s.empty() ? "none" : s;
}

ObservabilityReport analyze_observability(const VehicleParams& p, const Eigen::MatrixXd& A,
                                          const Eigen::MatrixXd& C, const Eigen::MatrixXd& R,
                                          const ObservabilityOptions& opt) {
  check_inputs(A, C, R, opt);
  const Eigen::Index n = ix::n, m = C.rows();
  ObservabilityReport rep;
  rep.state_scale = opt.state_scale.isZero() ? nominal_state_scale(p) : opt.state_scale;
  if (!(rep.state_scale.array() > 0.0).all() || !rep.state_scale.allFinite())
    throw std::invalid_argument("analyze_observability: state scales must be finite and > 0");
  rep.output_scale = balanced_output_scale(rep.state_scale, A, C, R);
  rep.pbh_threshold = opt.pbh_threshold;
  rep.weak_information_rate = opt.weak_information_rate;
  rep.horizon = opt.horizon;
  const Eigen::VectorXd N = rep.state_scale, Ny = rep.output_scale;

  // Full pair: verdict and detectability (linear::pbh_test), scaled.
  linear::PbhOptions po;
  po.rel_threshold = opt.pbh_threshold;
  po.state_scale = N;
  po.output_scale = Ny;
  const linear::PbhReport full = linear::pbh_test(A, C, po);
  rep.detectable = full.detectable;
  const Eigen::MatrixXd As = N.cwiseInverse().asDiagonal() * A * N.asDiagonal();
  const Eigen::MatrixXd Cs = Ny.cwiseInverse().asDiagonal() * C * N.asDiagonal();
  const double norm_full = spectral_norm(As, Cs);

  // Reduced pair: decoupled states removed (they are left out of the design).
  const linear::ReducedSystem red = linear::remove_decoupled_states(
      A, Eigen::MatrixXd::Zero(n, 1), C, Eigen::MatrixXd::Zero(m, 1), opt.decoupled_tol, opt.decoupled_rel_tol);
  for (Eigen::Index j : red.removed) rep.decoupled_states.push_back(static_cast<int>(j));
  const Eigen::Index nr = red.A.rows();
  Eigen::VectorXd Nr(nr);
  for (Eigen::Index i = 0; i < nr; ++i) Nr(i) = N(red.kept[static_cast<std::size_t>(i)]);
  const Eigen::MatrixXd Ars = Nr.cwiseInverse().asDiagonal() * red.A * Nr.asDiagonal();
  const Eigen::MatrixXd Crs = Ny.cwiseInverse().asDiagonal() * red.C * Nr.asDiagonal();
  const double norm_red = nr > 0 ? spectral_norm(Ars, Crs) : 0.0;
  if (nr > 0) {
    linear::PbhOptions pr = po;
    pr.state_scale = Nr;
    rep.detectable_reduced = linear::pbh_test(red.A, red.C, pr).detectable;
  } else {
    rep.detectable_reduced = true;
  }

  add_modes(A, red, ScaledPairs{As, Cs, norm_full, Ars, Crs, norm_red}, opt, rep);

  // Scaled Gramian of the reduced pair over [0, T].
  if (nr > 0) {
    const linear::GramianReport g = linear::observability_gramian(red.A, red.C, opt.horizon, Nr, Ny);
    rep.gramian_lambda_min = g.lambda_min;
    rep.gramian_lambda_max = g.lambda_max;
    rep.gramian_condition = g.condition;
    for (Eigen::Index i = 0; i < nr; ++i)
      rep.gramian_weakest_direction(red.kept[static_cast<std::size_t>(i)]) = g.weakest_direction(i);
    rep.gramian_weakest_states = dominant(g.weakest_direction, red.kept, opt.dominant_share);
  }
  return rep;
}

}  // namespace moto::obs
