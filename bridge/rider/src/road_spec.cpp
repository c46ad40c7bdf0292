// `[road]` table of a scenario and the station of a ground point (road_spec.hpp).
#include "moto/rider/road_spec.hpp"

#include <algorithm>
#include <string>

namespace moto::rider {

using io::Range;
using io::TomlReader;

RoadSpec read_road(const TomlReader& root) {
  RoadSpec r;
  const auto t = root.optional_table("road");
  if (!t) return r;
  const Range mu_range = Range{0.05, 1.5, true, true};  // wet ice .. racing slick on a warm track
  r.friction = t->number_or("friction", 1.0, mu_range);
  r.transition = t->number_or("transition_m", 1.0, Range{0.01, 100.0, true, true}, "m");
  for (const TomlReader& p : t->table_array("patch")) {
    RoadPatchSpec x;
    x.start = p.number("start_m", Range::any(), "m");
    x.end = p.number("end_m", Range::any(), "m");
    x.friction = p.number("friction", mu_range);
    if (!(x.end - x.start >= 2.0 * r.transition))
      p.fail("end_m", "patch [" + std::to_string(x.start) + ", " + std::to_string(x.end) +
                          "] m is shorter than its two transitions (2 transition_m); allowed: end_m >= start_m + 2 transition_m");
    if (!r.patches.empty() && x.start < r.patches.back().end)
      p.fail("start_m", "patch overlaps the previous one; allowed: disjoint patches in increasing order");
    r.patches.push_back(x);
  }
  return r;
}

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
