// Timed input actions on top of the rider (input_events.hpp).
#include "moto/rider/input_events.hpp"

#include <cmath>
#include <limits>
#include <memory>

#include "moto/estimator/state.hpp"
#include "moto/rider/travelled_station.hpp"

namespace moto::rider {

namespace {
struct EventState {
  TravelledStation station;  ///< of V's successive positions
  long k_last = -1;
  std::vector<double> t_start;  ///< [s] per event, NaN until it starts
};
}  // namespace

InputPolicy with_input_events(InputPolicy rider, const std::vector<InputEvent>& events) {
  if (events.empty()) return rider;
  auto st = std::make_shared<EventState>();
  st->t_start.assign(events.size(), std::numeric_limits<double>::quiet_NaN());
  return [rider = std::move(rider), events, st](double t, const FullState& Z) {
    Input u = rider(t, Z);
    const double station = st->station.add(Z[ifull::x], Z[ifull::y]);
    for (std::size_t i = 0; i < events.size(); ++i) {
      const InputEvent& e = events[i];
      if (std::isnan(st->t_start[i]) && station >= e.station) st->t_start[i] = t;
      const double age = t - st->t_start[i];  // NaN before the start: every comparison false
      if (!(age >= 0.0 && age < e.duration - 1e-9)) continue;
      const double w = e.ramp > 0.0 ? std::min(1.0, (age + 1e-9) / e.ramp) : 1.0;  // ramp fraction
      const double target = e.add ? u[e.input] + e.value : e.value;
      u[e.input] = (1.0 - w) * u[e.input] + w * target;
    }
    return u;
  };
}

}  // namespace moto::rider
