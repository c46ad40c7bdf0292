// The road of a scenario (table `[road]`, docs/scenario_file.md and docs/danger.md): its friction
// factor lambda_mu, constant or in patches along the path with a smooth transition at each edge.
// Plant-independent data; the realistic plant turns it into its friction field (the Jourdain and
// matched plants have the tyre data's own road, lambda_mu = 1, and refuse another road).
#pragma once

#include <functional>
#include <memory>
#include <vector>

#include "moto/io/toml_reader.hpp"
#include "moto/rider/path.hpp"

namespace moto::rider {

struct RoadPatchSpec {
  double start = 0.0;     ///< [m] path station where the transition into the patch begins
  double end = 0.0;       ///< [m] path station where the transition out of it ends
  double friction = 1.0;  ///< [-] lambda_mu on the patch
};

struct RoadSpec {
  double friction = 1.0;    ///< [-] lambda_mu of the road outside the patches
  double transition = 1.0;  ///< [m] length of each edge's smooth transition
  std::vector<RoadPatchSpec> patches;  ///< sorted by start, disjoint, each >= 2 transitions long

  bool is_nominal() const { return friction == 1.0 && patches.empty(); }
};

/// Reads the optional `[road]` table (keys friction, transition_m, [[road.patch]] start_m, end_m,
/// friction) of `root`; absent: the nominal road. InputError naming the key on a bad value.
RoadSpec read_road(const io::TomlReader& root);

/// The path station [m] of a ground point (x, y) [m]: the local projection onto `path`
/// (rider::project), each call starting from the previous result (so a contact point that moves
/// continuously keeps its lap on a closed path); starts on the initial straight.
std::function<double(double, double)> station_function(std::shared_ptr<const Path> path);

}  // namespace moto::rider
