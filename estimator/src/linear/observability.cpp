// PBH test, scaled observability Gramian and decoupled-state removal. Overview, thresholds and
// references: docs/linear_algebra.md ("Observability").
#include "moto/estimator/linear/observability.hpp"

#include "moto/estimator/linear/discretize.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/SVD>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace moto::linear {
namespace {

using cd = std::complex<double>;

void require(bool ok, const std::string& msg) {
  if (!ok) throw std::invalid_argument(msg);
}

/// Returns the scale vector (ones if empty) after checking size and positivity.
Eigen::VectorXd scale_or_ones(const Eigen::VectorXd& s, Eigen::Index size, const char* who,
                              const char* name) {
  if (s.size() == 0) return Eigen::VectorXd::Ones(size);
  require(s.size() == size, std::string(who) + ": " + name + " has the wrong size");
  require(s.allFinite() && (s.array() > 0.0).all(),
          std::string(who) + ": " + name + " entries must be finite and > 0");
  return s;
}

/// Unit 2-norm, phase fixed so that the largest-magnitude entry is real and positive.
Eigen::VectorXcd normalise_phase(Eigen::VectorXcd v) {
  const double nv = v.norm();
  if (nv == 0.0) return v;
  v /= nv;
  Eigen::Index imax = 0;
  v.cwiseAbs().maxCoeff(&imax);
  const cd z = v(imax);
  if (std::abs(z) > 0.0) v *= std::conj(z) / std::abs(z);
  return v;
}

}  // namespace

PbhReport pbh_test(const Eigen::MatrixXd& A, const Eigen::MatrixXd& C, const PbhOptions& opt) {
  const Eigen::Index n = A.rows(), p = C.rows();
  require(A.cols() == n && C.cols() == n, "pbh_test: A must be n x n and C p x n");
  require(A.allFinite() && C.allFinite(), "pbh_test: A or C has non-finite entries");
  require(std::isfinite(opt.rel_threshold) && opt.rel_threshold >= 0.0,
          "pbh_test: rel_threshold must be finite and >= 0");
  const Eigen::VectorXd N = scale_or_ones(opt.state_scale, n, "pbh_test", "state_scale");
  const Eigen::VectorXd Ny = scale_or_ones(opt.output_scale, p, "pbh_test", "output_scale");

  // Scaled pair: x = N x~, y = Ny y~  =>  A~ = N^-1 A N, C~ = Ny^-1 C N.
  const Eigen::MatrixXd As = N.cwiseInverse().asDiagonal() * A * N.asDiagonal();
  const Eigen::MatrixXd Cs = Ny.cwiseInverse().asDiagonal() * C * N.asDiagonal();

  PbhReport rep;
  rep.threshold = opt.rel_threshold;
  if (n == 0) return rep;
  Eigen::MatrixXd AC(n + p, n);
  AC << As, Cs;
  rep.norm = Eigen::JacobiSVD<Eigen::MatrixXd>(AC).singularValues()(0);  // ||[A~; C~]||_2
  const double tau = opt.rel_threshold;
  const double lam_tol = tau * rep.norm;  // absolute eigenvalue uncertainty used below

  const Eigen::VectorXcd lambdas = Eigen::EigenSolver<Eigen::MatrixXd>(As, false).eigenvalues();
  const Eigen::MatrixXcd ACc = AC.cast<cd>();
  for (Eigen::Index k = 0; k < n; ++k) {
    PbhMode mode;
    mode.eigenvalue = lambdas(k);
    Eigen::MatrixXcd M = ACc;
    M.topRows(n).diagonal().array() -= lambdas(k);
    // Full V (n x n; M has n columns): right singular vectors, singular values descending.
    Eigen::JacobiSVD<Eigen::MatrixXcd> svd(M, Eigen::ComputeFullV);
    const Eigen::VectorXd sv = svd.singularValues();
    const Eigen::VectorXd svn = rep.norm > 0.0 ? Eigen::VectorXd(sv / rep.norm)
                                               : Eigen::VectorXd::Zero(n);
    mode.sigma_min = svn(n - 1);
    Eigen::Index nullity = 0;
    for (Eigen::Index i = 0; i < n; ++i)
      if (svn(i) <= tau) ++nullity;
    mode.observable = nullity == 0;
    mode.detectable = mode.observable || mode.eigenvalue.real() < -lam_tol;
    mode.null_vectors.resize(n, nullity);
    for (Eigen::Index j = 0; j < nullity; ++j) {
      // Back to physical coordinates: x = N x~.
      const Eigen::VectorXcd v = N.cast<cd>().asDiagonal() * svd.matrixV().col(n - nullity + j);
      mode.null_vectors.col(j) = normalise_phase(v);
    }
    rep.modes.push_back(mode);
  }

  for (const PbhMode& m : rep.modes) {
    if (m.observable) continue;
    rep.observable = false;
    if (!m.detectable) rep.detectable = false;
    if (!(std::abs(m.eigenvalue) < 1.0 - lam_tol)) rep.detectable_discrete = false;
    // Merge repeats of one eigenvalue (computed copies agree to within the eigenvalue error).
    bool merged = false;
    for (PbhMode& e : rep.unobservable) {
      if (std::abs(e.eigenvalue - m.eigenvalue) <= lam_tol) {
        const bool detectable = e.detectable && m.detectable;  // one copy not stable: the merged mode is not
        if (m.null_vectors.cols() > e.null_vectors.cols()) e = m;
        e.detectable = detectable;
        merged = true;
        break;
      }
    }
    if (!merged) rep.unobservable.push_back(m);
  }
  return rep;
}

GramianReport observability_gramian(const Eigen::MatrixXd& A, const Eigen::MatrixXd& C, double T,
                                    const Eigen::VectorXd& state_scale,
                                    const Eigen::VectorXd& output_scale) {
  const Eigen::Index n = A.rows(), p = C.rows();
  require(A.cols() == n && C.cols() == n, "observability_gramian: A must be n x n and C p x n");
  require(A.allFinite() && C.allFinite(), "observability_gramian: non-finite A or C");
  require(std::isfinite(T) && T > 0.0, "observability_gramian: T must be finite and > 0");
  require(n > 0, "observability_gramian: empty system");
  const Eigen::VectorXd N = scale_or_ones(state_scale, n, "observability_gramian", "state_scale");
  const Eigen::VectorXd Ny = scale_or_ones(output_scale, p, "observability_gramian", "output_scale");
  const Eigen::MatrixXd As = N.cwiseInverse().asDiagonal() * A * N.asDiagonal();
  const Eigen::MatrixXd Cs = Ny.cwiseInverse().asDiagonal() * C * N.asDiagonal();

  // W~ = int_0^T e^{A~^T t} C~^T C~ e^{A~ t} dt = van_loan(A~^T, C~^T C~, T).W
  GramianReport g;
  g.W = van_loan(As.transpose(), Cs.transpose() * Cs, T).W;
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(g.W);
  if (es.info() != Eigen::Success)
    throw std::runtime_error("observability_gramian: symmetric eigensolver failed");
  g.eigenvalues = es.eigenvalues();  // ascending
  g.lambda_min = g.eigenvalues(0);
  g.lambda_max = g.eigenvalues(n - 1);
  g.condition = g.lambda_min > 0.0 ? g.lambda_max / g.lambda_min
                                   : std::numeric_limits<double>::infinity();
  g.weakest_direction = es.eigenvectors().col(0);
  Eigen::Index imax = 0;
  g.weakest_direction.cwiseAbs().maxCoeff(&imax);
  if (g.weakest_direction(imax) < 0.0) g.weakest_direction = -g.weakest_direction;  // sign fix
  g.weakest_direction_physical = (N.asDiagonal() * g.weakest_direction).normalized();
  return g;
}

std::vector<Eigen::Index> find_decoupled_states(const Eigen::MatrixXd& A, const Eigen::MatrixXd& C,
                                                double tol, double rel_tol) {
  const Eigen::Index n = A.rows();
  require(A.cols() == n && C.cols() == n, "find_decoupled_states: A must be n x n and C p x n");
  require(std::isfinite(tol) && tol >= 0.0, "find_decoupled_states: tol must be finite and >= 0");
  require(std::isfinite(rel_tol) && rel_tol >= 0.0, "find_decoupled_states: rel_tol must be finite and >= 0");
  // Per-row thresholds: tol + rel_tol * largest |entry| of the row.
  Eigen::VectorXd a_tol(n), c_tol(C.rows());
  for (Eigen::Index i = 0; i < n; ++i) a_tol(i) = tol + rel_tol * (n > 0 ? A.row(i).cwiseAbs().maxCoeff() : 0.0);
  for (Eigen::Index k = 0; k < C.rows(); ++k) c_tol(k) = tol + rel_tol * C.row(k).cwiseAbs().maxCoeff();
  std::vector<bool> removed(static_cast<std::size_t>(n), false);
  for (bool changed = true; changed;) {
    changed = false;
    for (Eigen::Index j = 0; j < n; ++j) {
      if (removed[static_cast<std::size_t>(j)]) continue;
      bool decoupled = true;
      for (Eigen::Index k = 0; decoupled && k < C.rows(); ++k)
        if (!(std::abs(C(k, j)) <= c_tol(k))) decoupled = false;
      for (Eigen::Index i = 0; decoupled && i < n; ++i)
        if (i != j && !removed[static_cast<std::size_t>(i)] && !(std::abs(A(i, j)) <= a_tol(i)))
          decoupled = false;
      if (decoupled) {
        removed[static_cast<std::size_t>(j)] = true;
        changed = true;
      }
    }
  }
  std::vector<Eigen::Index> out;
  for (Eigen::Index j = 0; j < n; ++j)
    if (removed[static_cast<std::size_t>(j)]) out.push_back(j);
  return out;
}

ReducedSystem remove_decoupled_states(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                                      const Eigen::MatrixXd& C, const Eigen::MatrixXd& D,
                                      double tol, double rel_tol) {
  const Eigen::Index n = A.rows();
  require(B.rows() == n && D.rows() == C.rows() && D.cols() == B.cols(),
          "remove_decoupled_states: need A n x n, B n x m, C p x n, D p x m");
  ReducedSystem r;
  r.full_size = n;
  r.removed = find_decoupled_states(A, C, tol, rel_tol);
  std::vector<bool> gone(static_cast<std::size_t>(n), false);
  for (Eigen::Index j : r.removed) gone[static_cast<std::size_t>(j)] = true;
  for (Eigen::Index j = 0; j < n; ++j)
    if (!gone[static_cast<std::size_t>(j)]) r.kept.push_back(j);
  const Eigen::Index nr = static_cast<Eigen::Index>(r.kept.size());
  r.A.resize(nr, nr);
  r.B.resize(nr, B.cols());
  r.C.resize(C.rows(), nr);
  for (Eigen::Index i = 0; i < nr; ++i) {
    r.B.row(i) = B.row(r.kept[static_cast<std::size_t>(i)]);
    r.C.col(i) = C.col(r.kept[static_cast<std::size_t>(i)]);
    for (Eigen::Index j = 0; j < nr; ++j)
      r.A(i, j) = A(r.kept[static_cast<std::size_t>(i)], r.kept[static_cast<std::size_t>(j)]);
  }
  r.D = D;
  return r;
}

Eigen::MatrixXd expand_rows(const ReducedSystem& r, const Eigen::MatrixXd& reduced, double fill) {
  require(reduced.rows() == static_cast<Eigen::Index>(r.kept.size()),
          "expand_rows: matrix must have one row per kept state");
  Eigen::MatrixXd full = Eigen::MatrixXd::Constant(r.full_size, reduced.cols(), fill);
  for (std::size_t i = 0; i < r.kept.size(); ++i)
    full.row(r.kept[i]) = reduced.row(static_cast<Eigen::Index>(i));
  return full;
}

}  // namespace moto::linear
