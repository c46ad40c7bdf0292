// The implementation object of the two facades MatchedSimulation and RealisticSimulation (private
// to reference_sim): a plant and the simulator that integrates it, built from the plant's data,
// its configuration and the simulator options.
#pragma once

#include "moto/reference_sim/sim_types.hpp"  // SimulatorOptions

namespace moto::sim::detail {

template <class PlantT, class SimulatorT>
struct PlantWithSimulator {
  PlantT plant;
  SimulatorT simulator;  // refers to `plant`, which the object keeps at a fixed address (held by unique_ptr)

  template <class Params, class Config>
  PlantWithSimulator(const Params& p, const Config& cfg, const SimulatorOptions& opt)
      : plant(p, cfg), simulator(plant, opt) {}
};

}  // namespace moto::sim::detail
