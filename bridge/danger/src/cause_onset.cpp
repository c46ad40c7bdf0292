// Cause onset of a run (cause_onset.hpp, docs/danger.md "Physical lead bound").
#include "moto/danger/cause_onset.hpp"

#include "moto/rider/travelled_station.hpp"
#include "record_column.hpp"

namespace moto::danger {

std::vector<double> action_starts(const runs::RunRecord& rec, const io::ScenarioSpec& s) {
  std::vector<double> t(s.input_events.size(), -1.0);
  rider::TravelledStation station;  // rider::with_input_events's
  for (const runs::Sample& x : rec.samples) {
    const double at = station.add(x.Z[ifull::x], x.Z[ifull::y]);
    for (std::size_t i = 0; i < t.size(); ++i)
      if (t[i] < 0.0 && at >= s.input_events[i].station) t[i] = x.t;
  }
  return t;
}

double cause_onset(const runs::RunRecord& rec, const io::ScenarioSpec& s) {
  const bool patches = !s.road.patches.empty();
  const int c_f = patches ? record_column(rec, "road_mu_f", "cause onset") : -1;
  const int c_r = patches ? record_column(rec, "road_mu_r", "cause onset") : -1;
  // The first action that changes its input (adding 0 changes nothing: no cause); the station only
  // grows, so the earliest start is the first sample at which any such action's station is reached.
  double t_c = -1.0;
  const std::vector<double> starts = action_starts(rec, s);
  for (std::size_t i = 0; i < starts.size(); ++i)
    if (!(s.input_events[i].add && s.input_events[i].value == 0.0) && starts[i] >= 0.0 && (t_c < 0.0 || starts[i] < t_c))
      t_c = starts[i];
  if (patches)
    for (const runs::Sample& x : rec.samples) {
      if (t_c >= 0.0 && x.t >= t_c) break;  // the action came first
      if (x.extras(c_f) != s.road.friction || x.extras(c_r) != s.road.friction) return x.t;
    }
  return t_c;
}

}  // namespace moto::danger
