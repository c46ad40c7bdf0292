// Timed input actions on top of the rider (input_events.hpp).
#include "moto/rider/input_events.hpp"

#include <cmath>
#include <limits>
#include <memory>
#include <string>

#include "moto/estimator/state.hpp"

namespace moto::rider {

using io::Range;
using io::TomlReader;

std::vector<InputEvent> read_input_events(const TomlReader& root, double speed) {
  std::vector<InputEvent> out;
  const std::vector<std::string> names{"tau", "tau_D", "tau_Bf", "tau_Br"};  // iu order
  for (const TomlReader& t : root.table_array("input")) {
    InputEvent e;
    const std::string name = t.choice("input", names);
    for (int i = 0; i < iu::n; ++i)
      if (name == names[i]) e.input = i;
    e.station = speed * t.number("at_time", Range::non_negative(), "s");
    e.duration = t.number("duration", Range::positive(), "s");
    e.value = t.number("value", Range::closed(-5000.0, 5000.0), "N m");
    e.ramp = t.number_or("ramp", 0.0, Range::non_negative(), "s");
    e.add = t.choice_or("mode", "set", {"set", "add"}) == "add";
    if ((e.input == iu::tau_Bf || e.input == iu::tau_Br || e.input == iu::tau_D) && !e.add && e.value < 0.0)
      t.fail("value", "a brake or drive torque is >= 0; allowed: value >= 0 with mode = \"set\"");
    out.push_back(e);
  }
  return out;
}

namespace {
struct EventState {
  bool started = false;
  double x = 0.0, y = 0.0;  ///< [m] V at the previous call
  double station = 0.0;     ///< [m] travelled station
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
    const double x = Z[ifull::x], y = Z[ifull::y];
    if (!st->started) {
      st->started = true;
      st->station = x;
    } else {
      st->station += std::hypot(x - st->x, y - st->y);
    }
    st->x = x;
    st->y = y;
    for (std::size_t i = 0; i < events.size(); ++i) {
      const InputEvent& e = events[i];
      if (std::isnan(st->t_start[i]) && st->station >= e.station) st->t_start[i] = t;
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
