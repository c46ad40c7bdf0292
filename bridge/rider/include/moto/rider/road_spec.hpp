// The road of a scenario (table `[road]`, docs/scenario_file.md and docs/danger.md): its friction
// factor lambda_mu, constant or in patches along the path with a smooth transition at each edge.
// Plain data read by the io layer (moto/io/scenario_loader.hpp); here the station along the path
// the realistic plant evaluates it at.
#pragma once

#include <functional>
#include <memory>
#include <vector>

#include "moto/io/scenario_spec.hpp"
#include "moto/rider/path.hpp"

namespace moto::rider {

// Plain data on the io layer (moto/io/scenario_spec.hpp; read by moto/io/scenario_loader.hpp).
using io::RoadPatchSpec;
using io::RoadSpec;

/// The path station [m] of a ground point (x, y) [m]: the local projection onto `path`
/// (rider::project), each call starting from the previous result (so a contact point that moves
/// continuously keeps its lap on a closed path); starts on the initial straight.
std::function<double(double, double)> station_function(std::shared_ptr<const Path> path);

}  // namespace moto::rider
