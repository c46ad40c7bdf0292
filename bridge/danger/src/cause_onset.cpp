// Cause onset of a run (cause_onset.hpp, docs/danger.md "Physical lead bound").
#include "moto/danger/cause_onset.hpp"

#include "moto/rider/travelled_station.hpp"
#include "record_column.hpp"

namespace moto::danger {

double cause_onset(const runs::RunRecord& rec, const io::ScenarioSpec& s) {
  const bool patches = !s.road.patches.empty();
  const int c_f = patches ? record_column(rec, "road_mu_f", "cause onset") : -1;
  const int c_r = patches ? record_column(rec, "road_mu_r", "cause onset") : -1;
  rider::TravelledStation station;  // rider::with_input_events's
  for (const runs::Sample& x : rec.samples) {
    const double at = station.add(x.Z[ifull::x], x.Z[ifull::y]);
    for (const io::InputEvent& e : s.input_events)
      if (!(e.add && e.value == 0.0) && at >= e.station) return x.t;  // adding 0 changes nothing: no cause
    if (patches && (x.extras(c_f) != s.road.friction || x.extras(c_r) != s.road.friction)) return x.t;
  }
  return -1.0;
}

}  // namespace moto::danger
