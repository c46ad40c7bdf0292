// data/danger/thresholds.toml (thresholds_loader.hpp).
#include "moto/danger/thresholds_loader.hpp"

#include "moto/estimator/units.hpp"
#include "moto/io/toml_reader.hpp"

namespace moto::danger {

DangerThresholds load_thresholds(const std::string& path) {
  using io::Range;
  const io::TomlReader root = io::TomlReader::from_file(path);
  DangerThresholds t;
  const io::TomlReader f = root.table("friction");
  t.mu_nominal = f.number("mu_nominal", Range::closed(0.05, 1.5));
  t.utilisation_sat = f.number("utilisation_sat", Range{0.0, 2.0, false, true});
  t.deficit_sat = f.number("deficit_sat", Range{0.0, 2.0, false, true});
  t.deficit_max_lag = f.number("deficit_max_lag", Range::positive(), "s");
  t.lift_fraction = f.number("lift_fraction", Range::closed(0.0, 1.0));
  t.peak_slip_step = f.number("peak_slip_step", Range{0.0, 0.1, false, true});
  // Key of "Monitor rules chosen on 128 runs": optional, absent = 0 = off.
  t.slip_min_speed = f.number_or("slip_min_speed", 0.0, Range::closed(0.0, 10.0), "m/s");
  const io::TomlReader r = root.table("roll");
  t.lean_min = r.number("lean_min_deg", Range::closed(0.0, 60.0), "deg") * units::kDeg;
  t.lean_filter_tau = r.number("lean_filter_tau", Range::positive(), "s");
  t.lean_disagree = r.number("lean_disagree_deg", Range::open(0.0, 90.0), "deg") * units::kDeg;
  const std::string ref = r.choice("turn_reference", {"yaw_rate", "course_rate", "tyre_forces", "specific_force"});
  t.turn_reference = ref == "course_rate"      ? TurnReference::course_rate
                     : ref == "tyre_forces"    ? TurnReference::tyre_forces
                     : ref == "specific_force" ? TurnReference::specific_force
                                               : TurnReference::yaw_rate;
  t.sideslip_rate_tau = r.number("sideslip_rate_tau", Range::non_negative(), "s");
  t.roll_imbalance = r.number("roll_imbalance_deg", Range::closed(0.0, 60.0), "deg") * units::kDeg;
  t.front_force_imbalance = r.number("front_force_imbalance_deg", Range::closed(-90.0, 90.0), "deg") * units::kDeg;
  t.roll_rate = r.number("roll_rate_deg_s", Range::positive(), "deg/s") * units::kDeg;
  t.front_slide_roll_rate = r.number("front_slide_roll_rate_deg_s", Range::closed(0.0, 1000.0), "deg/s") * units::kDeg;
  // Keys of "Monitor rules chosen on 193 runs": optional, absent = 0 = off.
  t.rear_lock_roll_rate = r.number_or("rear_lock_roll_rate_deg_s", 0.0, Range::closed(0.0, 1000.0), "deg/s") * units::kDeg;
  // Candidate key RL of docs/danger.md, "Warnings" (not adopted): optional, absent = 0 = off.
  t.rear_lock_lean = r.number_or("rear_lock_lean_deg", 0.0, Range::closed(0.0, 89.0), "deg") * units::kDeg;
  t.roll_accel_tau = r.number("roll_accel_tau", Range::non_negative(), "s");
  t.highside_roll_rate = r.number("highside_roll_rate_deg_s", Range::closed(0.0, 1000.0), "deg/s") * units::kDeg;
  // Keys of "Monitor rules chosen on 85 runs": optional, absent = 0 = off (an older file keeps its monitor).
  t.fall_stop_imbalance = r.number_or("fall_stop_imbalance_deg", 0.0, Range::closed(0.0, 60.0), "deg") * units::kDeg;
  // Candidate keys of docs/danger.md, "Warnings" (FS and H, not adopted): optional, absent = off.
  t.fall_needs_stops_beyond_impact = r.boolean_or("fall_needs_stops_beyond_impact", false);
  t.horizon = r.number("horizon", Range::positive(), "s");
  t.impact_roll = r.number("impact_roll_deg", Range::open(0.0, 90.0), "deg") * units::kDeg;
  t.kappa_lock = f.number("kappa_lock", Range::positive());
  t.kappa_spin = f.number("kappa_spin", Range::positive());
  const io::TomlReader m = root.table("timing");
  t.memory = m.number("memory", Range::non_negative(), "s");
  t.rear_slide_min = m.number_or("rear_slide_min", 0.0, Range::closed(0.0, 1.0), "s");
  t.front_slide_min = m.number_or("front_slide_min", 0.0, Range::closed(0.0, 1.0), "s");  // 128 runs
  t.rear_slide_lowside_memory = m.number_or("rear_slide_lowside_memory", 0.0, Range::closed(0.0, 10.0), "s");
  t.rear_slide_lowside = m.number("rear_slide_lowside", Range::non_negative(), "s");
  t.rear_lock_lowside = m.number("rear_lock_lowside", Range::non_negative(), "s");
  t.rear_lock_class_bound = m.number_or("rear_lock_class_bound", 0.0, Range::closed(0.0, 10.0), "s");  // 193 runs
  t.common_slide = m.number("common_slide", Range::non_negative(), "s");
  t.latency = m.number("latency", Range::non_negative(), "s");
  t.fall_latency = m.number("fall_latency", Range::non_negative(), "s");
  t.fall_turn_latency = m.number_or("fall_turn_latency", 0.0, Range::closed(0.0, 2.0), "s");
  t.fall_saturation_min = m.number_or("fall_saturation_min", 0.0, Range::closed(0.0, 1.0), "s");  // 193 runs
  t.release = m.number("release", Range::non_negative(), "s");
  t.class_hold = m.number_or("class_hold", 0.0, Range::closed(0.0, 10.0), "s");
  // Candidate key LO of docs/danger.md, "Warnings" (not adopted): optional, absent = 0 = off.
  t.rear_lock_onset_lean = r.number_or("rear_lock_onset_lean_deg", 0.0, Range::closed(0.0, 89.0), "deg") * units::kDeg;
  // Candidate key LS of docs/danger.md, "Warnings" (not adopted): optional, absent = -90 = off. It gates
  // LO's onset, so alone it would be read and silently do nothing.
  t.rear_lock_onset_imbalance =
      r.number_or("rear_lock_onset_imbalance_deg", -90.0, Range::closed(-90.0, 60.0), "deg") * units::kDeg;
  if (t.rear_lock_onset_imbalance > -90.0 * units::kDeg && t.rear_lock_onset_lean == 0.0)
    r.fail("rear_lock_onset_imbalance_deg",
           "above -90 with roll.rear_lock_onset_lean_deg 0 or absent; allowed: with roll.rear_lock_onset_lean_deg "
           "above 0 (LO), or -90 or absent (off)");

  // Candidate keys SC of docs/danger.md, "Warnings" (not adopted): optional, absent = 0 = off.
  t.slow_capsize_speed = r.number_or("slow_capsize_speed", 0.0, Range::closed(0.0, 30.0), "m/s");
  t.slow_capsize_latency = m.number_or("slow_capsize_latency", 0.0, Range::closed(0.0, 2.0), "s");
  // SC's latency acts only with its speed: alone it would be read and silently do nothing.
  if (t.slow_capsize_latency > 0.0 && t.slow_capsize_speed == 0.0)
    m.fail("slow_capsize_latency", "set without roll.slow_capsize_speed; allowed: with it (SC), or absent");
  // Candidate key FL of docs/danger.md, "Warnings" (not adopted): optional, absent = 0 = off.
  t.fall_lean_follow = r.number_or("fall_lean_follow", 0.0, Range::closed(0.0, 1.0));
  // Candidate key CL of docs/danger.md, "Warnings" (not adopted): optional, absent = 0 = off.
  t.highside_hold = m.number_or("highside_hold", 0.0, Range::closed(0.0, 10.0), "s");
  root.reject_unknown_keys();
  return t;
}

}  // namespace moto::danger
