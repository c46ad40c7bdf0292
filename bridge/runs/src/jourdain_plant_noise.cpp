// The jourdain plant with seeded process noise (jourdain_plant.hpp, JourdainProcessNoise): the
// consistency run of the Kalman filters (docs/observer.md sec. 10.7).
#include <cmath>
#include <cstdint>
#include <random>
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
}  // namespace

Trajectory simulate_with_process_noise(const rider::Scenario& s, const ModelConfig& cfg,
                                       const JourdainProcessNoise& noise) {
  const SimOptions so = s.sim_options();
  const double dt = so.sample_dt;  // [s] 1 / f_s
  const long N = std::lround(so.duration / dt);
  SimOptions one = so;
  one.duration = dt;  // one sample interval per call, u_k held
  const InputPolicy policy = rider::make_policy(s, cfg);
  const Eigen::MatrixXd Q = noise.q.asDiagonal();  // [state unit^2 / s]
  std::mt19937_64 rng(noise.seed);
  Trajectory tr;
  FullState Z = rider::initial_state(s, cfg);
  for (long k = 0;; ++k) {
    const double t = static_cast<double>(k) * dt;
    const Input u = policy(t, Z);
    tr.t.push_back(t);
    tr.Z.push_back(Z);
    tr.u.push_back(u);
    if (k == N) break;
    const Trajectory step = simulate(s.vehicle, cfg, Z, [&u](double, const FullState&) { return u; }, one);
    tr.rhs_evaluations += step.rhs_evaluations;
    if (step.status != SimStatus::completed) {
      tr.status = step.status;
      tr.message = step.message + " (after t = " + std::to_string(t) + " s)";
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
