// Instantaneous cross-check: the Jourdain model (moto::evaluate_model, docs/model.md sec. 4) and the
// Simbody plant evaluated at the same random states must agree on the mass matrix (in `body`
// speeds), the accelerations v_dot and the tyre-force derivatives to round-off.
// Deliberately free of Simbody types so that a CLI can call it without Simbody headers.
#pragma once

#include <cstdint>
#include <random>
#include <string>

#include "moto/estimator/model_config.hpp"
#include "moto/estimator/state.hpp"
#include "moto/estimator/vehicle_params.hpp"

namespace moto::sim {

/// One random test case: state X, inputs u, position of V and wheel angles (which neither model
/// should depend on: the motion is heading/position invariant and the wheels are axisymmetric).
struct RandomCase {
  State X;
  Input u;
  double x = 0, y = 0;              ///< [m]
  double theta_f = 0, theta_r = 0;  ///< [rad]
};

/// Draws a physically plausible case (ranges in crosscheck.cpp: |phi| <= 45 deg, |delta| <= 20
/// deg, v_x in [5, 70] m/s, rates, slips and tyre forces in physical ranges, all four inputs
/// non-zero). F_fz, F_rz [N] scale the tyre forces. Uses its own uniform map of the raw 64-bit
/// draws, so a seed gives the same cases on every standard library.
RandomCase random_case(std::mt19937_64& rng, const VehicleParams& p, double F_fz, double F_rz);

/// Worst error of one compared quantity over all cases, and where it occurred.
struct WorstError {
  double error = 0.0;  ///< dimensionless, see CrosscheckResult
  int case_index = -1;
  int row = -1, col = -1;  ///< component (col only for the mass matrix)
};

struct CrosscheckResult {
  int n_states = 0;
  std::uint64_t seed = 0;
  /// max_ij |M_sim - M_jou|_ij / sqrt(M_jou_ii M_jou_jj): the mass-matrix error in the metric
  /// of the kinetic energy; dimensionless and independent of the units of v.
  WorstError mass_matrix;
  /// max_i sqrt(M_ii) |a_i - b_i| / (max_j sqrt(M_jj) |b_j| + sqrt(m) g): every component is
  /// scaled to sqrt(kg) m/s^2 by the mass metric (unit-consistent), the floor is the whole
  /// machine accelerating at 1 g.
  WorstError v_dot;
  /// max_k |a_k - b_k| / (max_k |b_k| + F_z,min v_min / sigma_max) [N/s over N/s]: the floor is
  /// the slowest physical relaxation rate of a force of the size of the smaller static load.
  WorstError tyre_rates;
  /// Diagnostics (not part of the pass criterion): worst absolute differences of the contact
  /// point [m] and of the slips kappa [-], beta, gamma [rad] between the two models.
  WorstError contact_point, slips;
  double max_condition_M = 0.0;  ///< largest 2-norm condition number of M met
  double bound = 1e-9;           ///< pass bound on the three errors above (see crosscheck.cpp)
  bool passed() const { return mass_matrix.error <= bound && v_dot.error <= bound && tyre_rates.error <= bound; }
  std::string summary() const;  ///< multi-line human-readable report
};

/// Evaluates both models at n_states random cases drawn with `seed`. cfg must be the `corrected`
/// profile with `exact` contact (the plant models only these); its formulation is forced to
/// `body` (the plant reports `body` speeds). Throws what the Plant constructor throws.
CrosscheckResult crosscheck_instant(const VehicleParams& p, int n_states = 200, std::uint64_t seed = 20241010,
                                    const ModelConfig& cfg = ModelConfig{});

/// As above with different data on the two sides: shows that the norms see a modelling
/// difference (sensitivity tests). The random cases are scaled with the plant's loads.
CrosscheckResult crosscheck_instant(const VehicleParams& p_jourdain, const VehicleParams& p_plant, int n_states,
                                    std::uint64_t seed, const ModelConfig& cfg);

}  // namespace moto::sim
