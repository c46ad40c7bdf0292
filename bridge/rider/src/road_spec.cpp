// The station of a ground point along a path (road_spec.hpp); the `[road]` table is read by moto/io/scenario_loader.hpp.
#include "moto/rider/road_spec.hpp"

namespace moto::rider {

std::function<double(double, double)> station_function(std::shared_ptr<const Path> path) {
  auto guess = std::make_shared<double>(0.0);
  auto started = std::make_shared<bool>(false);
  return [path, guess, started](double x, double y) {
    if (!*started) {
      *guess = path->initial_station(x, y);
      *started = true;
    }
    const PathError e = project(*path, x, y, 0.0, *guess);
    *guess = e.point.station;
    return e.point.station;
  };
}

}  // namespace moto::rider
