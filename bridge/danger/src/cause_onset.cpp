// Cause onset of a run (cause_onset.hpp, docs/danger.md "Physical lead bound").
#include "moto/danger/cause_onset.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace moto::danger {

namespace {
int road_column(const runs::RunRecord& rec, const std::string& name) {
  for (std::size_t i = 0; i < rec.extra_columns.size(); ++i)
    if (rec.extra_columns[i].name == name) return static_cast<int>(i);
  throw std::invalid_argument("cause onset: the record has no column '" + name + "' (a realistic-plant record is needed)");
}
}  // namespace

double cause_onset(const runs::RunRecord& rec, const io::ScenarioSpec& s) {
  const bool patches = !s.road.patches.empty();
  const int c_f = patches ? road_column(rec, "road_mu_f") : -1, c_r = patches ? road_column(rec, "road_mu_r") : -1;
  double station = 0.0;  // [m] travelled station (rider::with_input_events)
  for (std::size_t k = 0; k < rec.samples.size(); ++k) {
    const runs::Sample& x = rec.samples[k];
    station = k == 0 ? x.Z[ifull::x]
                     : station + std::hypot(x.Z[ifull::x] - rec.samples[k - 1].Z[ifull::x],
                                            x.Z[ifull::y] - rec.samples[k - 1].Z[ifull::y]);
    for (const io::InputEvent& e : s.input_events)
      if (station >= e.station) return x.t;
    if (patches && (x.extras(c_f) != s.road.friction || x.extras(c_r) != s.road.friction)) return x.t;
  }
  return -1.0;
}

}  // namespace moto::danger
