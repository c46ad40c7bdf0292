// The jourdain plant with seeded process noise (jourdain_plant.hpp, JourdainProcessNoise): the
// consistency run of the Kalman filters (docs/observer.md sec. 10.7).
#include <chrono>
#include <cmath>
#include <cstdint>
#include <random>
#include <sstream>
#include <string>

#include "moto/estimator/equilibrium.hpp"
#include "moto/estimator/linear/discretize.hpp"
#include "moto/estimator/observer/ukf.hpp"
#include "moto/runs/jourdain_plant.hpp"

namespace moto::runs::detail {

namespace {
/// n standard normal numbers by Box-Muller on 53-bit uniforms of mt19937_64 (std::normal_distribution
/// is implementation-defined: the same seed must give the same run with every standard library).
Eigen::VectorXd standard_normal(std::mt19937_64& rng, int n) {
  Eigen::VectorXd xi(n);
  constexpr double kTwoPi = 6.283185307179586476925286766559, k53 = 1.0 / 9007199254740992.0;
  for (int i = 0; i < n; i += 2) {
    const double u1 = (static_cast<double>(rng() >> 11) + 1.0) * k53;  // (0, 1]
    const double u2 = static_cast<double>(rng() >> 11) * k53;
    const double r = std::sqrt(-2.0 * std::log(u1));
    xi(i) = r * std::cos(kTwoPi * u2);
    if (i + 1 < n) xi(i + 1) = r * std::sin(kTwoPi * u2);
  }
  return xi;
}

/// The run's step and wall budgets (each interval's own simulate call checks them per interval
/// only): "" while within them, else the message of moto::simulate's budgets at time t [s].
std::string run_budget_exceeded(const SimOptions& so, long evaluations, std::chrono::steady_clock::time_point start,
                                double t) {
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();  // [s]
  std::ostringstream os;
  if (evaluations > so.max_evaluations)
    os << "step budget exceeded at t = " << t << " s: " << evaluations << " model evaluations (--max-evals "
       << so.max_evaluations << ")";
  else if (wall > so.max_wall_seconds)
    os << "wall-clock budget exceeded at t = " << t << " s: " << wall << " s (--max-wall-seconds "
       << so.max_wall_seconds << ")";
  return os.str();
}
}  // namespace

Trajectory simulate_with_process_noise(const rider::Scenario& s, const ModelConfig& cfg,
                                       const JourdainProcessNoise& noise, const SimOptions& so) {
  const double dt = so.sample_dt;  // [s] 1 / f_s
  const long N = std::lround(so.duration / dt);
  SimOptions one = so;
  one.duration = dt;  // one sample interval per call, u_k held
  const InputPolicy policy = rider::make_policy(s, cfg);
  const Eigen::MatrixXd Q = noise.q.asDiagonal();  // [state unit^2 / s]
  std::mt19937_64 rng(noise.seed);
  Trajectory tr;
  FullState Z = rider::initial_state(s, cfg);
  const auto start = std::chrono::steady_clock::now();
  for (long k = 0;; ++k) {
    const double t = static_cast<double>(k) * dt;
    const Input u = policy(t, Z);
    tr.t.push_back(t);
    tr.Z.push_back(Z);
    tr.u.push_back(u);
    if (k == N) break;
    const Trajectory step = simulate(s.vehicle, cfg, Z, [&u](double, const FullState&) { return u; }, one);
    tr.rhs_evaluations += step.rhs_evaluations;
    std::string message = step.status == SimStatus::completed ? run_budget_exceeded(so, tr.rhs_evaluations, start, t + dt)
                                                              : step.message + " (after t = " + std::to_string(t) + " s)";
    if (!message.empty()) {
      tr.status = step.status == SimStatus::completed ? SimStatus::integrator_failure : step.status;
      tr.budget_exceeded = step.budget_exceeded || step.status == SimStatus::completed;
      tr.message = std::move(message);
      break;
    }
    // w_k ~ N(0, Qd(X_k, u_k)), Qd = int_0^dt e^{A s} Q e^{A^T s} ds at A = dh/dX (X_k, u_k): the
    // Kalman filters' own discrete process noise (kalman_model.hpp). Positions x, y: none.
    const State X = Z.head<ix::n>();
    const Eigen::MatrixXd A = linearize(s.vehicle, cfg, X, u).A;
    const Eigen::MatrixXd F = obs::detail::psd_factor(linear::van_loan(A, Q, dt).W);
    Z = step.Z.back();
    Z.head<ix::n>() += F * standard_normal(rng, ix::n);
  }
  return tr;
}

}  // namespace moto::runs::detail
