// The `jourdain` plant: the scenario on the Jourdain model itself (moto::simulate at the
// scenario's tolerances, with RunOptions' integrator, default Odeint dopri5, and budgets), measured
// with moto::measure (y_k = g(X_k, h(X_k, u_k))). No Simbody needed. Its ModelConfig is also the
// rider's design model. Optionally with seeded process noise (JourdainProcessNoise): the
// consistency run of the Kalman filters.
#pragma once

#include <cstdint>

#include <Eigen/Core>

#include "moto/estimator/model_config.hpp"
#include "moto/estimator/simulate.hpp"
#include "moto/estimator/vehicle_params.hpp"
#include "moto/runs/plant.hpp"

namespace moto::runs {

/// Seeded process noise of the jourdain plant: per sample interval, the flow of eq. (40c) over
/// [t_k, t_k+1) with u_k held (moto::simulate, the scenario's tolerances), then
/// X_{k+1} += w_k, w_k ~ N(0, Qd(X_k, u_k)), Qd = int_0^dt e^{A s} Q e^{A^T s} ds, A = dh/dX at
/// (X_k, u_k), Q = diag(q): the Kalman filters' own discrete process noise (kalman_model.hpp) at
/// intensity q. The positions x, y get none. Standard normals: Box-Muller on std::mt19937_64(seed).
struct JourdainProcessNoise {
  State q = State::Zero();  ///< [state unit^2 / s] intensity per state; all zero: no noise (the default)
  std::uint64_t seed = 0;
  bool enabled() const { return (q.array() > 0.0).any(); }
};

namespace detail {
/// The integrator options of a jourdain-plant run: the scenario's grid, duration, tolerances and
/// fall bound (rider::Scenario::sim_options), opt's budgets and integrator.
SimOptions jourdain_sim_options(const rider::Scenario& s, const RunOptions& opt);
/// The scenario's trajectory with process noise (noise.enabled()), sampled as moto::simulate, with
/// the options `so` (jourdain_sim_options); the step and wall budgets hold for the whole run.
Trajectory simulate_with_process_noise(const rider::Scenario& s, const ModelConfig& cfg,
                                       const JourdainProcessNoise& noise, const SimOptions& so);
}  // namespace detail

class JourdainPlant final : public Plant {
 public:
  /// cfg: the model (default: corrected profile, exact contact, body speeds, the model the
  /// Simbody `matched` plant reproduces); Z is read in cfg.formulation. noise: none by default.
  explicit JourdainPlant(const ModelConfig& cfg = {}, const JourdainProcessNoise& noise = {})
      : cfg_(cfg), noise_(noise) {}
  PlantKind kind() const override { return PlantKind::jourdain; }
  RunRecord run(const rider::Scenario& s, const RunOptions& opt) const override;
  const ModelConfig& config() const { return cfg_; }

 private:
  ModelConfig cfg_;
  JourdainProcessNoise noise_;
};

/// The contact columns (icontact order, size icontact::n) of the Jourdain model at (Z, u):
/// loads and slips from evaluate_model (docs/model.md sec. 4, 5.3). cfg.formulation tells how Z's
/// v_x, v_y are to be read.
Eigen::VectorXd jourdain_contacts(const VehicleParams& p, const ModelConfig& cfg, const FullState& Z, const Input& u);

}  // namespace moto::runs
