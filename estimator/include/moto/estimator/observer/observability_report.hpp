// Observability report of a linearized model (docs/observer.md sec. 4): PBH test per eigenvalue, modal information
// rates (which modes the sensors see only weakly), structurally decoupled states, a scaled
// finite-horizon observability Gramian with its condition number, and detectability. Built on
// moto/estimator/linear/observability.hpp; definitions and thresholds: docs/observer.md.
#pragma once

#include <complex>
#include <string>
#include <limits>
#include <vector>

#include "moto/estimator/vehicle_params.hpp"
#include "moto/estimator/state.hpp"

namespace moto::obs {

/// Nominal magnitudes N of the 14 states used to scale A and C before any rank-type test, so that
/// the test asks "is a state excursion of its typical size visible above the sensor noise?":
/// angles 0.1 rad, v_x 1 m/s, v_y 0.1 m/s, body rates 0.1 rad/s, wheel spin rates (1 m/s)/R,
/// tyre forces 100 N. Outputs are scaled by sqrt(R_ii) (by default the noise densities).
State nominal_state_scale(const VehicleParams& p);

struct ObservabilityOptions {
  /// State scaling N (> 0); all zeros (the default) means nominal_state_scale(p).
  State state_scale = State::Zero();
  double horizon = 5.0;  ///< [s] Gramian horizon T (> 0)
  /// PBH threshold on sigma_min([A - lambda I; C]) / ||[A; C]||_2 in scaled coordinates
  /// (linear::PbhOptions::rel_threshold, default sqrt(eps)).
  double pbh_threshold = 1.4901161193847656e-08;
  /// A PBH-observable mode is reported weakly observable when its information rate
  /// ||C~ v||^2 (v: unit eigenvector in scaled states, C~ = R^-1/2 C N) is below this [1/s]:
  /// the sensors then need more than 1/rate seconds to resolve a nominal-size excursion of the
  /// mode at their noise level. Default 10 1/s (0.1 s).
  double weak_information_rate = 10.0;
  /// A state is listed as dominant in a mode (or Gramian direction) when its share |v_i|^2 of the
  /// unit scaled vector exceeds this.
  double dominant_share = 0.1;
  /// Absolute tolerance of linear::find_decoupled_states (0: exact zeros of the AD Jacobians).
  double decoupled_tol = 0.0;
  /// Relative part of that tolerance (times the row's largest |entry| of A or C). AD Jacobians of
  /// psi-free expressions are not always exact zeros: at 125 and 130 km/h the psi column of A holds
  /// rounding residues up to 7e-13 (row delta_dot, ~1e-16 of the row's largest entry) and the
  /// design refused heading as "undetectable but coupled". 1e-12 is 4500 eps: far above rounding
  /// (a few eps of the row), and a physical coupling that small would change the state's
  /// derivative by less than 1e-12 of its largest term, below what any sensor resolves.
  double decoupled_rel_tol = 1e-12;
};

struct ModeInfo {
  std::complex<double> eigenvalue;  ///< of A [1/s]
  /// PBH sigma_min / ||[A; C]||_2 (scaled) on the full pair (A, C). Caution: for |lambda| small
  /// this is bounded by |lambda| / ||[A; C]|| whenever a zero-eigenvalue unobservable state
  /// (psi) exists, so it is quoted for the verdict only; see pbh_sigma_reduced.
  double pbh_sigma = 0.0;
  /// The same on the pair with the decoupled states removed (NaN for a removed state's mode).
  double pbh_sigma_reduced = std::numeric_limits<double>::quiet_NaN();
  /// ||C~ v||^2 [1/s] for the unit scaled eigenvector v of the reduced pair (NaN if removed).
  double information_rate = std::numeric_limits<double>::quiet_NaN();
  bool observable = true;  ///< PBH verdict on the full pair
  bool weak = false;       ///< observable, information_rate < weak_information_rate
  bool decoupled = false;  ///< the mode of a removed (decoupled) state
  std::vector<int> dominant_states;  ///< X indices with share > dominant_share, descending share
};

struct ObservabilityReport {
  std::vector<ModeInfo> modes;          ///< all 14 eigenvalues of A, sorted by real part, slowest first
  std::vector<int> unobservable_states;  ///< dominant states of the PBH-unobservable modes
  std::vector<int> decoupled_states;     ///< left out of the design, propagated open loop
  std::vector<int> weak_states;          ///< dominant states of the weakly observable modes
  bool detectable = false;          ///< (A, C), continuous time, full state
  bool detectable_reduced = false;  ///< after removing the decoupled states
  // Scaled observability Gramian of the reduced pair over [0, horizon] (the full pair's is
  // singular whenever a decoupled state exists: lambda_min = 0).
  double horizon = 0.0;          ///< [s]
  double gramian_lambda_min = 0.0;  ///< [s] (states and outputs normalised)
  double gramian_lambda_max = 0.0;  ///< [s]
  double gramian_condition = 0.0;   ///< lambda_max / lambda_min
  State gramian_weakest_direction = State::Zero();  ///< scaled coordinates, unit norm, 0 on removed states
  std::vector<int> gramian_weakest_states;          ///< its dominant states
  State state_scale = State::Ones();  ///< N used
  Eigen::VectorXd output_scale;       ///< sqrt(R_ii) used [output unit s^1/2]
  double pbh_threshold = 0.0;
  double weak_information_rate = 0.0;
};

/// A: 14 x 14 [1/s], C: m x 14, R: m x m diagonal positive (its sqrt scales the outputs).
/// state_scale from opt (or nominal_state_scale(p)). Throws std::invalid_argument on bad shapes,
/// non-positive R or scales, horizon <= 0.
ObservabilityReport analyze_observability(const VehicleParams& p, const Eigen::MatrixXd& A,
                                          const Eigen::MatrixXd& C, const Eigen::MatrixXd& R,
                                          const ObservabilityOptions& opt = {});

/// "psi, v_x" for a list of state indices.
std::string state_list(const std::vector<int>& states);

}  // namespace moto::obs
