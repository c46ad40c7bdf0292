// Observability diagnostics for the observer design (docs/observer.md sec. 4): the PBH rank test per eigenvalue,
// detectability, a scaled finite-horizon observability Gramian, and removal of structurally
// decoupled states (heading psi in the `body` formulation). The Kalman rank test
// rank [C; CA; ...; CA^{n-1}] is deliberately absent: with eigenvalues from 1e-2 to 1e3 1/s its
// singular values span ~1e-43 and the rank is numerically meaningless (docs/observer.md sec. 4).
// Algorithms, thresholds and references: docs/linear_algebra.md, section "Observability".
#pragma once

#include <Eigen/Dense>

#include <complex>
#include <vector>

namespace moto::linear {

/// Options of pbh_test().
struct PbhOptions {
  /// Relative threshold tau on the normalised smallest singular value
  /// sigma_min([A - lambda I; C]) / ||[A; C]||_2. Default sqrt(eps) = 1.49e-8: a computed simple
  /// eigenvalue is in error by ~kappa(lambda) eps ||A||, a double defective one by ~sqrt(eps) ||A||,
  /// so an unobservable mode shows sigma at or below that level, while a genuinely (even weakly)
  /// observable mode of a well-scaled model sits far above it. See docs/linear_algebra.md.
  double rel_threshold = 1.4901161193847656e-08;
  /// Optional nominal state magnitudes N (n entries, > 0): the test is run on
  /// (N^-1 A N, Ny^-1 C N), i.e. on states measured in units of their nominal size. Empty = 1.
  Eigen::VectorXd state_scale;
  /// Optional nominal output magnitudes Ny (p entries, > 0), e.g. sensor noise std. Empty = 1.
  Eigen::VectorXd output_scale;
};

/// One eigenvalue of A under the PBH test.
struct PbhMode {
  std::complex<double> eigenvalue;  ///< lambda [1/s for continuous A]
  /// sigma_min([A - lambda I; C]) / ||[A; C]||_2 in the scaled coordinates (dimensionless).
  double sigma_min = 0.0;
  bool observable = true;  ///< sigma_min > rel_threshold
  /// Continuous-time detectability of this mode: observable, or Re lambda < -tau ||[A; C]||_2 (an
  /// unobservable eigenvalue within the eigenvalue error bound of the imaginary axis counts as not
  /// stable). PbhReport::detectable is true when every mode's is.
  bool detectable = true;
  /// Unobservable directions, n x k (k = number of normalised singular values <= threshold; k = 0
  /// when observable): right singular vectors of [A - lambda I; C], mapped back to physical
  /// coordinates (N v), unit 2-norm, phase fixed so the largest-magnitude entry is real positive.
  /// For an unobservable simple eigenvalue this is its eigenvector with C v = 0.
  Eigen::MatrixXcd null_vectors;
};

/// Result of pbh_test().
struct PbhReport {
  std::vector<PbhMode> modes;         ///< one per eigenvalue of A (with multiplicity)
  std::vector<PbhMode> unobservable;  ///< unobservable modes; repeats of one eigenvalue merged
  bool observable = true;             ///< no unobservable mode
  /// Continuous-time detectability: every unobservable lambda has Re lambda < -tau ||[A; C]||_2
  /// (an eigenvalue within the eigenvalue error bound of the imaginary axis counts as not stable).
  bool detectable = true;
  /// Discrete-time detectability (A a transition matrix): every unobservable |lambda| < 1 - tau ||[A; C]||_2.
  bool detectable_discrete = true;
  double threshold = 0.0;  ///< tau used
  double norm = 0.0;       ///< ||[A; C]||_2 of the scaled pair (normalisation)
};

/// PBH (Popov-Belevitch-Hautus) test (Hautus 1969; Paige 1981, "Properties of numerical
/// algorithms related to computing controllability", IEEE TAC 26(1)): for every eigenvalue
/// lambda of A, the SVD of the complex (n+p) x n matrix [A - lambda I; C].
/// A: n x n, C: p x n. Throws std::invalid_argument on bad shapes / non-finite data / bad scales.
PbhReport pbh_test(const Eigen::MatrixXd& A, const Eigen::MatrixXd& C, const PbhOptions& opt = {});

/// Scaled finite-horizon observability Gramian.
struct GramianReport {
  /// n x n, W~ = int_0^T e^{A~^T t} C~^T C~ e^{A~ t} dt for A~ = N^-1 A N, C~ = Ny^-1 C N,
  /// equal to N W N (W the physical Gramian). Units: seconds (states and outputs normalised).
  Eigen::MatrixXd W;
  Eigen::VectorXd eigenvalues;  ///< of W, ascending
  double lambda_min = 0.0;      ///< smallest eigenvalue of W (may be ~0 or slightly < 0 by rounding)
  double lambda_max = 0.0;      ///< largest eigenvalue of W
  double condition = 0.0;       ///< lambda_max / lambda_min, +inf if lambda_min <= 0
  /// Unit eigenvector of W for lambda_min, in scaled coordinates: the weakest observable direction.
  Eigen::VectorXd weakest_direction;
  /// The same direction in physical state coordinates, N * weakest_direction, unit 2-norm.
  Eigen::VectorXd weakest_direction_physical;
};

/// Observability Gramian over [0, T] by Van Loan's block exponential (van_loan() in
/// discretize.hpp applied to (A~^T, C~^T C~)), with states scaled by the nominal magnitudes
/// `state_scale` (n entries > 0, empty = 1) and outputs by `output_scale` (p entries > 0,
/// empty = 1). A: n x n [1/s], C: p x n, T > 0 [s].
GramianReport observability_gramian(const Eigen::MatrixXd& A, const Eigen::MatrixXd& C, double T,
                                    const Eigen::VectorXd& state_scale = Eigen::VectorXd(),
                                    const Eigen::VectorXd& output_scale = Eigen::VectorXd());

/// Structurally decoupled states: indices j (ascending) such that, among the states not yet
/// removed, no other state's derivative depends on x_j (|A(i, j)| <= tol for i != j; A(j, j) may
/// be anything) and no output does (|C(:, j)| <= tol). Applied repeatedly until nothing changes,
/// so a state that only feeds an already-decoupled state is decoupled too. Such states cannot be
/// seen by the sensors and do not influence anything the sensors see: they are left out of the
/// observer design and propagated open loop (heading psi in the `body` formulation, docs/observer.md sec. 4).
/// tol >= 0 is an absolute threshold (default 0: exact zeros, as produced by AD Jacobians);
/// rel_tol >= 0 adds rel_tol times the largest |entry| of the same row of A (or of C): an entry
/// is treated as zero when |A(i, j)| <= tol + rel_tol max_k |A(i, k)|. The relative part absorbs
/// AD derivatives of expressions that are mathematically independent of x_j but whose terms
/// cancel only to rounding (seen for psi at some speeds: ~1e-17 of the row).
std::vector<Eigen::Index> find_decoupled_states(const Eigen::MatrixXd& A, const Eigen::MatrixXd& C,
                                                double tol = 0.0, double rel_tol = 0.0);

/// A system with decoupled states deleted, plus the map back to the full state.
struct ReducedSystem {
  Eigen::MatrixXd A;  ///< nr x nr
  Eigen::MatrixXd B;  ///< nr x m
  Eigen::MatrixXd C;  ///< p x nr
  Eigen::MatrixXd D;  ///< p x m (unchanged)
  std::vector<Eigen::Index> kept;     ///< kept[i] = full-state index of reduced state i (ascending)
  std::vector<Eigen::Index> removed;  ///< full-state indices of the deleted (decoupled) states
  Eigen::Index full_size = 0;         ///< n
};

/// Deletes the states found by find_decoupled_states(A, C, tol, rel_tol) from (A, B, C, D).
/// A: n x n, B: n x m, C: p x n, D: p x m.
ReducedSystem remove_decoupled_states(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                                      const Eigen::MatrixXd& C, const Eigen::MatrixXd& D,
                                      double tol = 0.0, double rel_tol = 0.0);

/// Maps an nr x k matrix on the reduced states (e.g. an observer gain) to n x k on the full state,
/// with rows of removed states set to `fill` (0: those states get no correction: open loop).
Eigen::MatrixXd expand_rows(const ReducedSystem& r, const Eigen::MatrixXd& reduced, double fill = 0.0);

}  // namespace moto::linear
