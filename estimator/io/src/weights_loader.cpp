// Weights file -> DesignWeights (format: weights_loader.hpp, docs/observer.md).
#include "moto/io/weights_loader.hpp"

#include <string>

#include "moto/io/toml_reader.hpp"

namespace moto::io {

namespace {
/// The [model] table's heave_* keys (docs/observer.md sec. 12.4): all five or none. The bounds are
/// sanity limits, far outside any road machine's suspension: 100 rad/s is a 16 Hz body mode,
/// zeta 5 a mode damped twentyfold beyond critical, 0.5 m of travel per g four times a fork's stroke.
void read_heave(const TomlReader& model, obs::HeaveMode& h) {
  struct Key {
    const char* name;
    double* value;
    Range range;
    const char* unit;
  };
  const Key keys[] = {{"heave_frequency", &h.omega, Range{0.0, 100.0, false, true}, "rad/s"},
                      {"heave_damping_ratio", &h.zeta, Range{0.0, 5.0, false, true}, ""},
                      {"heave_travel", &h.s_0, Range{0.0, 0.5, false, true}, "m"},
                      {"heave_q_travel", &h.q_s, Range{0.0, 1.0, false, true}, "m^2/s"},
                      {"heave_q_rate", &h.q_s_dot, Range{0.0, 100.0, false, true}, "(m/s)^2/s"}};
  const char* given = nullptr;
  const char* missing = nullptr;
  for (const Key& k : keys) {
    if (const auto v = model.optional_number(k.name, k.range, k.unit)) {
      *k.value = *v;
      if (given == nullptr) given = k.name;
    } else if (missing == nullptr) {
      missing = k.name;
    }
  }
  if (given == nullptr) return;  // off: today's filters
  if (missing != nullptr)
    model.fail(missing, std::string("missing: the heave mode needs all five keys heave_frequency, heave_damping_ratio, "
                                    "heave_travel, heave_q_travel, heave_q_rate (") + given + " is given)");
  h.on = true;
}

obs::DesignWeights read(const TomlReader& root) {
  obs::DesignWeights w;
  w.name = root.table("weights").string("name");
  if (const auto proc = root.optional_table("process")) {
    const double def = proc->number_or("default", 1.0, Range::non_negative(), "state^2/s");
    w.q.setConstant(def);
    for (int i = 0; i < ix::n; ++i)
      if (const auto q = proc->optional_number(kStateNames[static_cast<std::size_t>(i)], Range::non_negative(),
                                               std::string(kStateUnits[static_cast<std::size_t>(i)]) + "^2/s"))
        w.q(i) = *q;
  }
  if (const auto meas = root.optional_table("measurement")) {
    w.r_scale = meas->number_or("scale", 1.0, Range::positive(), "");
    // Every channel name is a possible key; reject_unknown_keys() below refuses the rest.
    for (const Channel ch : {Channel::v_x_dot, Channel::v_y_dot, Channel::psi_dot, Channel::phi_dot, Channel::f_x,
                             Channel::f_y, Channel::f_z, Channel::w_x, Channel::w_y, Channel::w_z,
                             Channel::wheel_speed_front, Channel::wheel_speed_rear, Channel::steer_angle})
      if (const auto r = meas->optional_number(to_string(ch), Range::positive(), std::string(unit_of(ch)) + "^2 s"))
        w.r_override.emplace_back(ch, *r);
  }
  if (const auto model = root.optional_table("model")) {
    w.load_transfer = model->boolean_or("load_transfer", false);
    // c_theta [rad/N]; 1e-3 rad/N is 57 deg of pitch per kN of transfer, beyond any suspension.
    w.pitch_compliance = model->number_or("pitch_compliance", 0.0, Range::closed(0.0, 1e-3), "rad/N");
    // The filters' toroidal tyres (docs/danger_history.md "Round tyres in the filters"); absent: the vehicle's own.
    // Below each wheel's radius: checked where the vehicle is known (obs::kalman_vehicle).
    w.crown_radius_front = model->number_or("crown_radius_front", -1.0, Range::non_negative(), "m");
    w.crown_radius_rear = model->number_or("crown_radius_rear", -1.0, Range::non_negative(), "m");
    read_heave(*model, w.heave);
  }
  root.reject_unknown_keys();
  return w;
}
}  // namespace

obs::DesignWeights load_weights(const std::string& path) { return read(TomlReader::from_file(path)); }
obs::DesignWeights load_weights_from_string(const std::string& text, const std::string& source_name) {
  return read(TomlReader::from_string(text, source_name));
}

}  // namespace moto::io
