// Plant dispatch of the suite: runs a scenario on a named plant variant and returns the record the
// observer benchmark uses (truth rows and clean measurements of a sensor set from the plant's own
// state). `matched` and `realistic` need a Simbody build (MOTO_WITH_SIMBODY).
#pragma once

#include <string>
#include <vector>

#include "moto/bridge/plant_record.hpp"

namespace moto::suite {

/// [s] Settling of the realistic plant before its log starts (engines::RealisticRunOptions).
constexpr double kRealisticSettleTime = 3.0;

/// Throws std::invalid_argument naming the allowed plants for an unknown or unavailable name.
bridge::PlantRecord run_plant(const std::string& plant, const rider::Scenario& s, const SensorSet& sensors);

}  // namespace moto::suite
