// The danger-library tables of a scenario file: [road], [[input]], [danger] (scenario_danger_keys.hpp).
#include "scenario_danger_keys.hpp"

#include <cmath>
#include <string>

#include "moto/estimator/state.hpp"
#include "moto/estimator/units.hpp"
#include "moto/io/number_format.hpp"

namespace moto::io {

double read_turn_entry_duration(const TomlReader& m, double speed, double radius) {
  const double T = m.number_or("entry_duration", 0.0, Range::non_negative(), "s");
  if (speed * T > 2.0 * radius)
    m.fail("entry_duration", format_short(T, 6) + " s gives a clothoid of " + format_short(speed * T, 6) +
                                 " m; allowed: at most 2 radius (" + format_short(2.0 * radius, 6) +
                                 " m, a clothoid turning at most 1 rad)");
  return T;
}

SlalomSpec read_slalom(const TomlReader& m, double max_lean) {
  SlalomSpec sl;
  sl.offset = m.number("offset", Range::closed(-20.0, 20.0), "m");
  if (sl.offset == 0.0) m.fail("offset", "0 m; allowed: a nonzero offset in [-20, 20] m (> 0 first to the left)");
  sl.start_time = m.number("start_time", Range::non_negative(), "s");
  sl.period = m.number("period", Range::positive(), "s");
  // Peak lateral acceleration: |offset| S''_max / (period / 2)^2, S''_max = 10 / sqrt 3 (quintic).
  const double a = std::abs(sl.offset) * (10.0 / std::sqrt(3.0)) * 4.0 / (sl.period * sl.period);  // [m/s^2]
  const double g = 9.81;
  if (std::atan(a / g) > max_lean)
    m.fail("period", format_short(sl.period, 6) + " s for " + format_short(sl.offset, 6) +
                         " m needs a peak lateral acceleration of " + format_short(a, 6) + " m/s^2 (lean " +
                         format_short(std::atan(a / g) / units::kDeg, 6) + " deg); allowed: a lean of at most " +
                         format_short(max_lean / units::kDeg, 6) + " deg");
  return sl;
}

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

DangerSpec read_danger(const TomlReader& root) {
  DangerSpec d;
  const auto t = root.optional_table("danger");
  if (!t) return d;
  d.present = true;
  d.expect = t->choice("expect", {"lowside", "highside", "fall", "safe"});
  d.held_out = t->choice("split", {"tuning", "held_out"}) == "held_out";
  d.description = t->string_or("description", "");
  return d;
}

}  // namespace moto::io
