// Plain data of the Simbody plants' simulators, free of Simbody types so that the layers above
// reference_sim (moto::runs, the suite, the CLI) use them without Simbody headers and without the
// -UNDEBUG those need (docs/architecture.md, "NDEBUG boundary"): integrator options and counters,
// the matched plant's samples and pose, the sampled-data rider, a per-wheel contact summary.
#pragma once

#include <Eigen/Core>
#include <functional>
#include <string>

#include "moto/estimator/state.hpp"

namespace moto::sim {

enum class IntegratorKind { runge_kutta_merson, runge_kutta_feldberg, runge_kutta_3, cpodes };
const char* to_string(IntegratorKind);
/// Parses "rk_merson", "rk_feldberg", "rk3", "cpodes"; throws std::invalid_argument otherwise.
IntegratorKind parse_integrator_kind(const std::string&);

struct SimulatorOptions {
  IntegratorKind integrator = IntegratorKind::runge_kutta_merson;
  double accuracy = 1e-8;        ///< [-] Simbody's relative local error target
  double sample_period = 0.01;   ///< [s] output sampling
  double control_period = 0.01;  ///< [s] rider period (100 Hz)
  double max_step = 0.0;         ///< [s] upper bound on internal steps; 0 = integrator default
  // Budgets of a run (docs/reliability.md sec. 2, the same three as the Jourdain engine's
  // SimOptions; an evaluation is one Simbody realization, Integrator::getNumRealizations): exceeding
  // one stops the run with an error naming the budget and its `moto simulate` option.
  /// Stiffness guard: realizations allowed in one sample interval, max(1000, this x sample_period).
  double max_evaluations_per_second = 1e6;
  long max_evaluations = 100'000'000;  ///< step budget: realizations since initialize()
  double max_wall_seconds = 600.0;     ///< [s] wall-clock budget since initialize()
};

/// Integrator statistics since the last initialize() (Simbody's counters).
struct IntegratorStats {
  long steps_taken = 0;
  long steps_attempted = 0;
  long realizations = 0;
  long error_test_failures = 0;
  long convergence_test_failures = 0;
  long reinitializations = 0;  ///< input changes applied at control instants
};

/// Generalized coordinates of the matched plant that X does not carry: position of V and wheel
/// spin angles.
struct PlantPose {
  double x = 0.0, y = 0.0;              ///< [m] point V in O
  double theta_f = 0.0, theta_r = 0.0;  ///< [rad] wheel spin angles relative to their carriers
};

/// One sample of the matched plant's simulator.
struct Sample {
  double t = 0.0;   ///< [s]
  FullState X;      ///< [X; x; y]
  Input u;          ///< inputs in force from t on
  PlantPose pose;   ///< includes wheel angles
};

/// Rider: (t, [X; x; y], inputs now) -> inputs for [t, t + control_period).
using Rider = std::function<Input(double t, const FullState& Z, const Input& u_now)>;

/// The slip and load summary of one tyre at one state (the truth log's contact columns), taken
/// from the plant's full contact record (moto/simbody/tyre_force_element.hpp, realistic_tyre_element.hpp).
struct ContactSummary {
  Eigen::Vector3d p_OP_O = Eigen::Vector3d::Zero();  ///< [m] contact point P, ground axes
  double Fz = 0.0;     ///< [N] normal load (eq. (10) on `matched`, from the penetration on `realistic`)
  double kappa = 0.0;  ///< [-] longitudinal slip
  double beta = 0.0;   ///< [rad] sideslip
  double gamma = 0.0;  ///< [rad] camber
  double road_factor = 1.0;  ///< [-] road friction lambda_mu under P (road_friction.hpp; 1 on `matched`)
};

}  // namespace moto::sim
