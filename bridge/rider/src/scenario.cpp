// Scenarios (scenario.hpp): the io layer's ScenarioSpec into the rider's options and policy.
#include "moto/rider/scenario.hpp"

#include "moto/estimator/equilibrium.hpp"
#include "moto/estimator/units.hpp"
#include "moto/io/scenario_loader.hpp"

#include <memory>
#include <stdexcept>
#include <utility>

namespace moto::rider {

namespace {

/// The [rider] keys over the defaults in o, as the file gives them (angles in deg).
void apply_tuning(const io::RiderTuning& t, RiderOptions& o) {
  o.preview_time = t.preview_time.value_or(o.preview_time);
  o.lateral_error_scale = t.lateral_error_scale.value_or(o.lateral_error_scale);
  // deg in the file; the default goes through the same deg round trip as a given value
  o.heading_error_scale = t.heading_error_scale_deg.value_or(o.heading_error_scale / units::kDeg) * units::kDeg;
  o.roll_error_scale = t.roll_error_scale_deg.value_or(o.roll_error_scale / units::kDeg) * units::kDeg;
  o.lateral_integral_scale = t.lateral_integral_scale.value_or(o.lateral_integral_scale);
  o.steer_torque_scale = t.steer_torque_scale.value_or(o.steer_torque_scale);
  o.steer_torque_limit = t.steer_torque_limit.value_or(o.steer_torque_limit);
  o.speed_bandwidth = t.speed_bandwidth.value_or(o.speed_bandwidth);
  o.speed_integral_ratio = t.speed_integral_ratio.value_or(o.speed_integral_ratio);
  o.drive_torque_limit = t.drive_torque_limit.value_or(o.drive_torque_limit);
  o.brake_torque_limit = t.brake_torque_limit.value_or(o.brake_torque_limit);
}

}  // namespace

Scenario make_scenario(io::ScenarioSpec spec) {
  Scenario s;
  static_cast<io::ScenarioSpec&>(s) = std::move(spec);
  s.rider.sample_rate = s.sample_rate;
  if (s.rider_tuning.present) apply_tuning(s.rider_tuning, s.rider);
  return s;
}

Scenario load_scenario(const std::string& path) { return make_scenario(io::load_scenario_spec(path)); }

Scenario load_scenario_from_string(const std::string& text, const std::string& source_name,
                                   const std::string& base_dir) {
  return make_scenario(io::load_scenario_spec_from_string(text, source_name, base_dir));
}

FullState initial_state(const Scenario& s, const ModelConfig& cfg) {
  const Equilibrium eq = straight_running_equilibrium(s.vehicle, cfg, s.speed);
  FullState Z = FullState::Zero();
  Z.head<ix::n>() = eq.X;  // psi = 0: inertial and body speeds coincide
  return Z;
}

RiderTarget rider_target(const Scenario& s) {
  RiderTarget t;
  t.speed = s.speed;
  switch (s.type) {
    case ManoeuvreType::straight: t.path = make_straight_path(); break;
    case ManoeuvreType::lane_change:
      t.path = make_lane_change_path(s.speed * s.lane_change.start_time, s.speed * s.lane_change.duration,
                                     s.lane_change.offset, s.lane_change.shape);
      break;
    case ManoeuvreType::turn:
      t.path = make_clothoid_turn_path(s.speed * s.turn.entry_time, s.turn.radius, s.turn.direction,
                                       s.speed * s.turn.entry_duration);
      break;
    case ManoeuvreType::slalom:
      t.path = make_slalom_path(s.speed * s.slalom.start_time, s.speed * s.slalom.period, s.slalom.offset);
      break;
    default: throw std::invalid_argument("moto::rider::rider_target: a replay scenario has no rider target");
  }
  return t;
}

InputPolicy make_policy(const Scenario& s, const ModelConfig& design_cfg) {
  if (s.type == ManoeuvreType::replay) {
    auto rep = std::make_shared<Replay>(s.replay.record);
    return [rep](double t, const FullState& Z) { return (*rep)(t, Z); };
  }
  RiderOptions o = s.rider;
  o.state_formulation = design_cfg.formulation;
  return with_input_events(as_policy(std::make_shared<Rider>(s.vehicle, design_cfg, rider_target(s), o, s.schedule_cache.get())),
                           s.input_events);
}

}  // namespace moto::rider
