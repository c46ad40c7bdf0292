// Open/closed-loop simulation of the Jourdain model: full ODE [X; x; y] (16) integrated with
// Boost.Odeint's adaptive Dormand-Prince 5(4) (default) or, for stiff vehicles, Odeint's
// Rosenbrock 4(3) with the exact Jacobian (full_jacobian.hpp) at a user-set tolerance
// (docs/reliability.md, "Bounded runs"). Inputs are sampled-data:
// the input callback is called at each sample time and the input is held constant until the next,
// so a recorded input series replays exactly and the integrator never steps across a jump.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "moto/estimator/jourdain.hpp"
#include "moto/estimator/units.hpp"

namespace moto {

/// Integration method of simulate (docs/reliability.md, "Stiff integrator").
///  - rk45: explicit adaptive Dormand-Prince 5(4) (Odeint runge_kutta_dopri5, max-norm error
///    control); cheap per step, but its step is bounded by the fastest eigenvalue.
///  - rosenbrock: linearly implicit, L-stable Rosenbrock 4(3) (Odeint rosenbrock4, Shampine's
///    coefficients, RMS-norm error control) with the exact Jacobian d(full_derivative)/dZ and
///    d/dt = 0 (the input is held over a sample interval); its step follows the accuracy of the slow
///    motion, not the stiff modes. Per step: 6 model evaluations, one Jacobian, one 16x16 LU.
enum class Integrator { rk45, rosenbrock };
const char* to_string(Integrator);
/// "rk45" | "rosenbrock" (std::invalid_argument otherwise).
Integrator parse_integrator(const std::string& name);

struct SimOptions {
  double duration = 1.0;    ///< [s]
  double sample_dt = 0.01;  ///< [s] input hold and output sample period
  double rel_tol = 1e-8;    ///< [-] integrator relative tolerance
  double abs_tol = 1e-10;   ///< [state units] integrator absolute tolerance
  double fall_roll = 60.0 * units::kPi / 180.0;  ///< [rad] |phi| beyond this ends the run
  Integrator integrator = Integrator::rk45;       ///< method (default: explicit Dormand-Prince)

  // Budgets (docs/reliability.md, "Bounded runs"): a run that exceeds one ends as
  // integrator_failure with a message saying which budget and why (never runs unbounded).
  /// [evaluations per simulated second] stiffness guard: one sample interval may use at most
  /// max(kMinIntervalEvaluations, this x sample_dt) model evaluations. A non-stiff run of the
  /// shipped vehicles needs ~2e3 /s at rel_tol 1e-8 and ~4e4 /s at 1e-14 (dopri5 steps scale with
  /// tol^(1/5)); a stiff one (steering damper 1e9 N m s/rad: |lambda| ~ 1e10 1/s) ~1e10 /s.
  double max_evaluations_per_second = 1e6;
  long max_evaluations = 100'000'000;  ///< total step budget (model evaluations) of the run
  double max_wall_seconds = 600.0;     ///< [s] wall-clock budget of the run
  /// Called about every progress_interval wall seconds with (t [s], evaluations so far, wall [s]);
  /// empty: silent. The CLI prints it on stderr.
  std::function<void(double, long, double)> progress;
  double progress_interval = 2.0;  ///< [s] wall time between progress calls
};

/// Evaluations one sample interval may always use, whatever its length (an adaptive step needs
/// 6 evaluations, a few rejected trials included: 1000 leaves ~150 steps per interval).
constexpr long kMinIntervalEvaluations = 1000;

/// Input at sample time t given the current full state; held until the next sample.
using InputPolicy = std::function<Input(double t, const FullState& Z)>;

enum class SimStatus { completed, fall, integrator_failure };
const char* to_string(SimStatus);

struct Trajectory {
  std::vector<double> t;      ///< [s] sample times
  std::vector<FullState> Z;   ///< full state at t
  std::vector<Input> u;       ///< input applied from t (held)
  SimStatus status = SimStatus::completed;
  std::string message;        ///< why the run ended early, if it did
  long rhs_evaluations = 0;   ///< model evaluations: calls of full_derivative plus (rosenbrock) Jacobians
  long jacobian_evaluations = 0;  ///< of these, exact Jacobians (rosenbrock only; each counts as one)
  bool budget_exceeded = false;  ///< ended by a budget of SimOptions (status integrator_failure)
};

/// Integrates from Z0 for opt.duration with the input policy; ends early on a fall, a non-finite
/// state, an integrator exception or an exceeded budget (status and message say which).
Trajectory simulate(const VehicleParams& p, const ModelConfig& cfg, const FullState& Z0, const InputPolicy& input,
                    const SimOptions& opt);

}  // namespace moto
