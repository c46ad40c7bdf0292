// Modal analysis of straight running: eigenvalues of the lateral and longitudinal
// subsystems of A = dh/dX at the straight-running equilibrium, over a speed grid, tracked across
// speeds and named (capsize, weave, wobble, tyre relaxation, wheel spin, speed, heading).
// docs/modes.md describes the scaling, the naming rules and the tracker.
#pragma once

#include <Eigen/Core>
#include <array>
#include <complex>
#include <string>
#include <vector>

#include "moto/estimator/equilibrium.hpp"

namespace moto {

/// The two decoupled subsystems of A at straight running (mirror symmetry about the x-z plane).
enum class Subsystem { lateral, longitudinal };
const char* to_string(Subsystem);

/// States of each subsystem, indices into X (ix::). The lateral list excludes psi: psi's column
/// of A is exactly zero in the body formulation, so psi only adds the structural eigenvalue 0
/// (the heading integrator), handled apart from the eigensolver.
extern const std::array<int, 8> kLateralStates;       ///< phi, delta, v_y, psi_dot, phi_dot, delta_dot, F_fy, F_ry
extern const std::array<int, 5> kLongitudinalStates;  ///< v_x, thf_dot, thr_dot, F_fx, F_rx

/// Scale of each state of X at forward speed V [m/s], 14x1, in the state's unit: angles 1 rad,
/// v_x and v_y V, body rates (psi_dot, phi_dot, delta_dot) 1 rad/s, wheel spins V/R, tyre forces
/// the static load of their wheel (docs/model.md sec. 7). Eigenvectors are divided by these before comparing.
State modal_state_scales(const VehicleParams& p, double V);

/// Frequency [Hz] of an eigenvalue lambda [1/s]: |Im lambda| / (2 pi).
double frequency_hz(std::complex<double> lambda);
/// Damping ratio [-]: -Re lambda / |lambda|; +1 for a stable real root, -1 for an unstable one,
/// 0 for lambda = 0 (the heading integrator: neutral).
double damping_ratio(std::complex<double> lambda);

/// Eigenpairs of one subsystem at one speed. vectors: n x n, column j belongs to values(j),
/// scaled by modal_state_scales (state i divided by its scale) and normalised to unit 2-norm.
struct EigenPairs {
  Eigen::VectorXcd values;   ///< [1/s], n
  Eigen::MatrixXcd vectors;  ///< [-], n x n, unit columns
};

/// Eigenpairs of the sub-block A(states, states) (Eigen::EigenSolver), eigenvectors scaled by
/// `scales` (full 14-vector, indexed through `states`) and normalised.
EigenPairs subsystem_eigenpairs(const Eigen::Matrix<double, ix::n, ix::n>& A, const std::vector<int>& states,
                                const State& scales);

/// Optimal assignment (Hungarian / Kuhn-Munkres, O(n^3)) for a square cost matrix: returns
/// col[r], the column assigned to row r, minimising sum_r cost(r, col[r]).
std::vector<int> hungarian_assignment(const Eigen::MatrixXd& cost);

/// Cost of continuing branch state (predicted eigenvalue `predicted`, previous eigenvalue `prev`,
/// previous scaled eigenvector `w`) with candidate (mu, z):
///   |predicted - mu| / max(|prev|, |mu|, 1 1/s) + (1 - |w^H z|).
/// Both terms are dimensionless and of order 0..2; docs/modes.md explains the choice.
double tracking_cost(std::complex<double> predicted, std::complex<double> prev, const Eigen::VectorXcd& w,
                     std::complex<double> mu, const Eigen::VectorXcd& z);

/// Follows eigenvalues across a speed grid. spectra[k] holds the eigenpairs at speeds[k] (all of
/// the same size n, any order). Returns perm with perm[k][b] = index in spectra[k] of branch b.
/// Branches are numbered by the order of the first speed sorted by (|lambda|, -Im lambda), so the
/// result does not depend on the input order. Between neighbouring speeds the branches are matched
/// by hungarian_assignment on tracking_cost, with the eigenvalue predicted by linear extrapolation
/// from the two previous speeds.
std::vector<std::vector<int>> track_branches(const std::vector<double>& speeds, const std::vector<EigenPairs>& spectra);

/// One tracked mode over the speed grid.
struct TrackedMode {
  std::string name;                                  ///< e.g. "weave"; unique within an analysis
  Subsystem subsystem = Subsystem::lateral;
  /// [1/s], one per speed. For a two-root mode: the root with Im > 0 where the pair is complex,
  /// where it is real, one real root (the branch that continues the Im > 0 root).
  std::vector<std::complex<double>> eigenvalues;
  /// Two-root modes (two branches that are complex conjugates at more than half of the speeds, e.g.
  /// weave): the other root at each speed, conj(eigenvalues[k]) where complex. Empty otherwise.
  std::vector<std::complex<double>> partner;
  std::vector<std::string> labels;                   ///< per-speed label of the naming rules (before the vote), one per speed
  bool two_root() const { return !partner.empty(); }
};

/// Result of modal_analysis.
struct ModalAnalysis {
  std::vector<double> speeds;       ///< [m/s]
  std::vector<TrackedMode> modes;   ///< lateral modes first, then longitudinal; see docs/modes.md for the order
  /// Largest |A_ij| coupling the two subsystems over the grid, each entry divided by
  /// scale_i / scale_j (a dimensionless rate [1/s]); zero up to round-off at straight running.
  double max_coupling = 0.0;
};

/// Modal analysis at each speed [m/s] of `speeds` (strictly increasing, each inside
/// [kMinEquilibriumSpeed, kMaxEquilibriumSpeed]; std::invalid_argument otherwise, naming the range).
/// The equilibrium and A are computed in the body formulation whatever cfg.formulation says: the
/// spectrum is invariant under the change of generalized speeds, and only there the heading
/// integrator decouples exactly.
ModalAnalysis modal_analysis(const VehicleParams& p, const ModelConfig& cfg, const std::vector<double>& speeds);

/// Parses "start:stop:step" [m/s] (stop included when reached to 1e-9 of a step) or a single
/// speed "V". Throws std::invalid_argument for malformed text, step <= 0, stop < start, more
/// than 10000 speeds, or any speed outside the equilibrium solver's range (message names the
/// range in m/s and km/h).
std::vector<double> parse_speed_grid(const std::string& text);

}  // namespace moto
