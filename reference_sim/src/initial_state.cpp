// Straight-running start (docs/model.md sec. 11) from the Jourdain equilibrium: the only use of the Jourdain code
// by the plant library besides the cross-check, and only for initial conditions.
#include "moto/reference_sim/initial_state.hpp"

#include "moto/estimator/equilibrium.hpp"

namespace moto::sim {

StartCondition straight_running_start(const VehicleParams& p, const ModelConfig& cfg, double V) {
  const Equilibrium eq = straight_running_equilibrium(p, cfg, V);
  StartCondition sc;
  sc.Z = FullState::Zero();
  sc.Z.head<ix::n>() = eq.X;
  sc.u = eq.u;
  return sc;
}

}  // namespace moto::sim
