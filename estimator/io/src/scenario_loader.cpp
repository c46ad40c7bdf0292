// The scenario loader (scenario_loader.hpp): the TOML tables of docs/scenario_file.md into
// ScenarioSpec, with the plausibility checks of the manoeuvres and the replay record's sample grid.
#include "moto/io/scenario_loader.hpp"

#include "moto/estimator/equilibrium.hpp"
#include "moto/estimator/units.hpp"
#include "moto/io/input_error.hpp"
#include "moto/io/input_record.hpp"
#include "moto/io/number_format.hpp"
#include "moto/io/path_resolve.hpp"
#include "moto/io/toml_reader.hpp"
#include "moto/io/vehicle_loader.hpp"
#include "scenario_danger_keys.hpp"

#include <cmath>
#include <filesystem>

namespace moto::io {

namespace fs = std::filesystem;

namespace {

// Manoeuvres asking for more than this steady lean (point-mass estimate atan(a / g)) are refused:
// past it the MF-MC tyres (docs/model.md sec. 8.4) are near saturation and the 60 deg fall threshold is close.
constexpr double kMaxLean = 45.0 * units::kDeg;
// Peak |S''(s)| of the lane-change shapes (moto/rider/path.hpp): quintic 10/sqrt(3) at s = 1/2 -+ 1/(2 sqrt 3),
// cosine pi^2/2 at the ends.
const double kQuinticPeakS2 = 10.0 / std::sqrt(3.0);
const double kCosinePeakS2 = units::kPi * units::kPi / 2.0;
// Replay times must lie on the scenario's sample grid to this fraction of a period.
constexpr double kGridSlack = 1e-6;

std::string fmt(double x) { return format_short(x, 6); }  // a value quoted in a message

/// Relative paths: base_dir, then each parent in turn (find_upwards, path_resolve.hpp). Fails on the key
/// with the places tried.
std::string resolve(const TomlReader& t, const char* key, const std::string& given, const fs::path& base_dir) {
  const PathLookup l = find_upwards(given, base_dir.string());
  if (l.found) return *l.found;
  if (fs::path(given).is_absolute()) t.fail(key, "file '" + given + "' not found");
  t.fail(key, "file '" + given + "' not found relative to the scenario's directory or any parent; tried " +
                  tried_list(l));
}

/// The [rider] table as given (the rider layer applies it over moto::rider::RiderOptions' defaults).
RiderTuning read_rider_tuning(const TomlReader& r) {
  const Range pos = Range::positive();
  RiderTuning o;
  o.present = true;
  o.preview_time = r.optional_number("preview_time", Range::closed(0.0, 5.0), "s");
  o.lateral_error_scale = r.optional_number("lateral_error_scale", pos, "m");
  o.heading_error_scale_deg = r.optional_number("heading_error_scale_deg", Range::open(0.0, 180.0), "deg");
  o.roll_error_scale_deg = r.optional_number("roll_error_scale_deg", Range::open(0.0, 90.0), "deg");
  o.lateral_integral_scale = r.optional_number("lateral_integral_scale", pos, "m s");
  o.steer_torque_scale = r.optional_number("steer_torque_scale", pos, "N m");
  o.steer_torque_limit = r.optional_number("steer_torque_limit", pos, "N m");
  o.speed_bandwidth = r.optional_number("speed_bandwidth", Range::open(0.0, 100.0), "rad/s");
  o.speed_integral_ratio = r.optional_number("speed_integral_ratio", Range::closed(0.0, 10.0));
  o.drive_torque_limit = r.optional_number("drive_torque_limit", pos, "N m");
  o.brake_torque_limit = r.optional_number("brake_torque_limit", pos, "N m");
  return o;
}

/// The [manoeuvre] table into s (type and its parameters, plausibility of the lean it needs).
void read_manoeuvre(const TomlReader& m, ScenarioSpec& s, const fs::path& base_dir) {
  const std::string type = m.choice("type", {"straight", "lane_change", "turn", "replay", "slalom"});
  const double g = 9.81;
  if (type == "straight") {
    s.type = ManoeuvreType::straight;
  } else if (type == "lane_change") {
    s.type = ManoeuvreType::lane_change;
    LaneChangeSpec& lc = s.lane_change;
    lc.offset = m.number("offset", Range::closed(-20.0, 20.0), "m");
    if (lc.offset == 0.0) m.fail("offset", "0 m; allowed: a nonzero offset in [-20, 20] m (> 0 to the left)");
    lc.start_time = m.number("start_time", Range::non_negative(), "s");
    lc.duration = m.number("duration", Range::positive(), "s");
    lc.shape = m.choice_or("shape", "quintic", {"quintic", "cosine"}) == "quintic" ? LaneChangeShape::quintic
                                                                                   : LaneChangeShape::cosine;
    const double peak = lc.shape == LaneChangeShape::quintic ? kQuinticPeakS2 : kCosinePeakS2;
    const double a = std::abs(lc.offset) * peak / (lc.duration * lc.duration);  // [m/s^2] peak lateral
    if (std::atan(a / g) > kMaxLean)
      m.fail("duration", fmt(lc.duration) + " s for " + fmt(lc.offset) + " m needs a peak lateral acceleration of " +
                             fmt(a) + " m/s^2 (lean " + fmt(std::atan(a / g) / units::kDeg) +
                             " deg); allowed: a lean of at most 45 deg");
  } else if (type == "turn") {
    s.type = ManoeuvreType::turn;
    TurnSpec& tu = s.turn;
    tu.entry_time = m.number("entry_time", Range::non_negative(), "s");
    tu.radius = m.number("radius", Range::closed(1.0, 1e5), "m");
    tu.direction = m.choice("direction", {"left", "right"}) == "left" ? 1 : -1;
    tu.entry_duration = read_turn_entry_duration(m, s.speed, tu.radius);  // docs/danger.md, scenario keys
    const double a = s.speed * s.speed / tu.radius;
    if (std::atan(a / g) > kMaxLean)
      m.fail("radius", fmt(tu.radius) + " m at " + fmt(units::mps_to_kph(s.speed)) + " km/h needs a lateral acceleration of " +
                           fmt(a) + " m/s^2 (lean " + fmt(std::atan(a / g) / units::kDeg) +
                           " deg); allowed: a lean of at most 45 deg");
  } else if (type == "slalom") {
    s.type = ManoeuvreType::slalom;
    s.slalom = read_slalom(m, kMaxLean);  // docs/danger.md, scenario keys
  } else {
    s.type = ManoeuvreType::replay;
    s.replay.file = resolve(m, "file", m.string("file"), base_dir);
    s.replay.record = read_input_record(s.replay.file);
    const auto& t = s.replay.record.t;
    for (std::size_t k = 0; k < t.size(); ++k) {
      const double n = t[k] * s.sample_rate;
      if (std::abs(n - std::round(n)) > kGridSlack)
        m.fail("file", "sample time " + format_number(t[k]) + " s of " + s.replay.file +
                           " is not on the scenario's sample grid (1/" + fmt(s.sample_rate) +
                           " s); allowed: a record made at the same sample rate");
    }
    if (std::abs(t.front()) > kGridSlack / s.sample_rate)
      m.fail("file", "record starts at " + format_number(t.front()) + " s; allowed: a record starting at 0 s");
    if (t.back() < s.duration - kGridSlack / s.sample_rate)
      m.fail("file", "record ends at " + format_number(t.back()) + " s, before the scenario's duration " +
                         fmt(s.duration) + " s");
  }

}

/// The optional [estimation] table into s.estimation (observer benchmark settings and claim).
void read_estimation(const TomlReader& e, ScenarioSpec& s) {
  EstimationSpec& es = s.estimation;
  es.present = true;
  const Range kph_range = Range::closed(units::mps_to_kph(kMinEquilibriumSpeed), units::mps_to_kph(kMaxEquilibriumSpeed));
  es.design_speed =
      units::kph_to_mps(e.number_or("design_speed_kph", units::mps_to_kph(s.speed), kph_range, "km/h"));
  es.rider_mass_change = e.number_or("rider_mass_change", 0.0, Range::closed(-0.9, 2.0));
  es.rider_mass = e.number_or("rider_mass", es.rider_mass, Range::closed(20.0, 200.0), "kg");
  es.rider_height = e.number_or("rider_height", es.rider_height, Range::closed(-0.5, 1.5), "m");
  es.final_window = e.number_or("final_window", es.final_window, Range::positive(), "s");
  if (es.final_window > s.duration)
    e.fail("final_window", fmt(es.final_window) + " s is longer than the run (" + fmt(s.duration) +
                                " s); allowed: (0, duration]");
  const std::string claim = e.choice_or("claim", "none", {"none", "design_speed", "off_design", "rider_mass"});
  es.claim = claim == "design_speed" ? PaperClaim::design_speed
             : claim == "off_design" ? PaperClaim::off_design
             : claim == "rider_mass" ? PaperClaim::rider_mass
                                     : PaperClaim::none;
  if (es.claim != PaperClaim::none) es.claim_value = e.number("claim_value", Range::positive());
  es.reference = e.string_or("reference", "");
  if (es.claim == PaperClaim::rider_mass && es.reference.empty())
    e.fail("reference", "missing; allowed: the name of the nominal-mass scenario the rider-mass claim compares with");
  if (es.claim == PaperClaim::rider_mass && es.rider_mass_change == 0.0)
    e.fail("rider_mass_change", "0 with claim = \"rider_mass\"; allowed: a nonzero relative change");
  es.description = e.string_or("description", "");
}

ScenarioSpec load(const TomlReader& root, const std::string& file, const fs::path& base_dir) {
  ScenarioSpec s;
  s.file = file;

  const TomlReader sc = root.table("scenario");
  s.name = sc.string_or("name", fs::path(file).stem().string());
  const std::string vehicle = sc.string("vehicle");
  const Range kph_range = Range::closed(units::mps_to_kph(kMinEquilibriumSpeed), units::mps_to_kph(kMaxEquilibriumSpeed));
  s.speed = units::kph_to_mps(sc.number("speed_kph", kph_range, "km/h"));
  s.duration = sc.number("duration", Range{0.0, 3600.0, false, true}, "s");
  s.sample_rate = sc.number("sample_rate", Range{0.0, 10000.0, false, true}, "Hz");
  s.fall_roll = sc.number_or("fall_roll_deg", 60.0, Range::open(0.0, 90.0), "deg") * units::kDeg;
  if (s.duration * s.sample_rate < 1.0)
    sc.fail("duration", "duration " + fmt(s.duration) + " s is shorter than one sample period " +
                            fmt(1.0 / s.sample_rate) + " s; allowed: at least one period");

  if (auto in = root.optional_table("integrator")) {
    s.rel_tol = in->number_or("rel_tol", s.rel_tol, Range{0.0, 1e-3, false, true});
    s.abs_tol = in->number_or("abs_tol", s.abs_tol, Range{0.0, 1e-3, false, true}, "state units");
  }

  read_manoeuvre(root.table("manoeuvre"), s, base_dir);

  if (auto e = root.optional_table("estimation")) read_estimation(*e, s);
  s.road = read_road(root);                               // docs/danger.md, scenario keys
  s.input_events = read_input_events(root, s.speed);      // docs/danger.md, scenario keys
  s.danger = read_danger(root);                           // docs/danger.md, scenario keys

  if (auto r = root.optional_table("rider")) {
    if (s.type == ManoeuvreType::replay)
      root.fail("rider", "a replay is open loop; allowed: no [rider] table with type = \"replay\"");
    s.rider_tuning = read_rider_tuning(*r);
  }
  root.reject_unknown_keys();

  // The vehicle last: its own errors name the vehicle file.
  s.vehicle_file = resolve(sc, "vehicle", vehicle, base_dir);
  s.nominal_vehicle = load_vehicle(s.vehicle_file);
  s.vehicle = s.estimation.rider_mass_change == 0.0
                  ? s.nominal_vehicle
                  : with_rider_mass_change(s.nominal_vehicle, s.estimation.rider_mass_change * s.estimation.rider_mass,
                                           s.estimation.rider_height);
  return s;
}

}  // namespace

const char* to_string(PaperClaim c) {
  switch (c) {
    case PaperClaim::design_speed: return "design_speed";
    case PaperClaim::off_design: return "off_design";
    case PaperClaim::rider_mass: return "rider_mass";
    default: return "none";
  }
}

const char* to_string(ManoeuvreType t) {
  switch (t) {
    case ManoeuvreType::straight: return "straight";
    case ManoeuvreType::lane_change: return "lane_change";
    case ManoeuvreType::turn: return "turn";
    case ManoeuvreType::slalom: return "slalom";
    default: return "replay";
  }
}

SimOptions ScenarioSpec::sim_options() const {
  SimOptions o;
  o.duration = duration;
  o.sample_dt = 1.0 / sample_rate;
  o.rel_tol = rel_tol;
  o.abs_tol = abs_tol;
  o.fall_roll = fall_roll;
  return o;
}

ScenarioSpec load_scenario_spec(const std::string& path) {
  const TomlReader root = TomlReader::from_file(path);
  return load(root, path, fs::absolute(fs::path(path)).parent_path());
}

ScenarioSpec load_scenario_spec_from_string(const std::string& text, const std::string& source_name,
                                            const std::string& base_dir) {
  const TomlReader root = TomlReader::from_string(text, source_name);
  return load(root, source_name, fs::path(base_dir));
}

}  // namespace moto::io
