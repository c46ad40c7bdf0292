#include "moto/simbody/realistic_start.hpp"

#include "moto/reference_sim/initial_state.hpp"

namespace moto::sim {

RealisticStart realistic_straight_start(const RealisticPlant& plant, double V) {
  RealisticStart r;
  if (V > 0.0) {
    const StartCondition sc = straight_running_start(plant.params().vehicle, plant.config().model, V);
    r.Z = sc.Z;
    r.u = sc.u;
  } else {
    r.Z = FullState::Zero();
    r.u = Input::Zero();
  }
  r.pose = plant.settled_pose();
  return r;
}

}  // namespace moto::sim
