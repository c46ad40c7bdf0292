#include "moto/estimator/observer/weights.hpp"

#include <cmath>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <tuple>

namespace moto::obs {

namespace {
std::string fmt(double x) {
  std::ostringstream os;
  os.precision(6);
  os << x;
  return os.str();
}
}  // namespace

void validate_sensor_set(const SensorSet& set) {
  if (set.channels.empty()) throw std::invalid_argument("sensor set '" + set.name + "' has no channels");
  std::set<Channel> seen;
  for (const ChannelSpec& c : set.channels) {
    const std::string name = to_string(c.channel);
    if (!std::isfinite(c.noise_density) || c.noise_density < 0.0)
      throw std::invalid_argument("sensor set '" + set.name + "': channel '" + name + "' has noise density " +
                                  fmt(c.noise_density) + "; allowed: finite and >= 0 " +
                                  unit_of(c.channel) + "/sqrt(Hz)");
    if (!std::isfinite(c.bias))
      throw std::invalid_argument("sensor set '" + set.name + "': channel '" + name + "' has a non-finite bias");
    if (!seen.insert(c.channel).second)
      throw std::invalid_argument("sensor set '" + set.name + "': channel '" + name + "' appears twice");
  }
  if (!std::isfinite(set.rate_hz) || set.rate_hz <= 0.0)
    throw std::invalid_argument("sensor set '" + set.name + "': rate_hz must be finite and > 0");
}

Eigen::MatrixXd process_weights(const DesignWeights& w) {
  for (int i = 0; i < ix::n; ++i)
    if (!std::isfinite(w.q(i)) || w.q(i) < 0.0)
      throw std::invalid_argument("weights '" + w.name + "': process weight of " + kStateNames[i] + " is " +
                                  fmt(w.q(i)) + "; allowed: finite and >= 0");
  return Eigen::MatrixXd(w.q.asDiagonal());
}

Eigen::MatrixXd measurement_weights(const DesignWeights& w, const SensorSet& set) {
  validate_sensor_set(set);
  if (!std::isfinite(w.r_scale) || w.r_scale <= 0.0)
    throw std::invalid_argument("weights '" + w.name + "': measurement scale must be finite and > 0");
  const int m = set.size();
  Eigen::VectorXd r(m);
  std::vector<bool> overridden(m, false);
  for (int i = 0; i < m; ++i) r(i) = w.r_scale * set.channels[i].noise_density * set.channels[i].noise_density;
  for (const auto& [ch, value] : w.r_override) {
    int k = -1;
    for (int i = 0; i < m; ++i)
      if (set.channels[i].channel == ch) k = i;
    if (k < 0)
      throw std::invalid_argument("weights '" + w.name + "': measurement weight for channel '" + to_string(ch) +
                                  "', which sensor set '" + set.name + "' does not have");
    if (!std::isfinite(value) || value <= 0.0)
      throw std::invalid_argument("weights '" + w.name + "': measurement weight of '" + to_string(ch) +
                                  "' must be finite and > 0");
    r(k) = value;
    overridden[k] = true;
  }
  for (int i = 0; i < m; ++i)
    if (!(r(i) > 0.0))  // also catches underflow of a tiny density squared
      throw std::invalid_argument(
          "sensor set '" + set.name + "': channel '" + to_string(set.channels[i].channel) +
          "' has noise density " + fmt(set.channels[i].noise_density) +
          " and no measurement-weight override: R would be singular (the observer design needs R > 0; give the "
          "channel a positive noise_density or a [measurement] weight)");
  return Eigen::MatrixXd(r.asDiagonal());
}

VehicleParams kalman_vehicle(const VehicleParams& p, const DesignWeights& w) {
  VehicleParams k = p;
  const std::tuple<double, WheelParams*, const char*> wheels[] = {
      {w.crown_radius_front, &k.front_wheel, "model.crown_radius_front"},
      {w.crown_radius_rear, &k.rear_wheel, "model.crown_radius_rear"}};
  for (const auto& [r_c, wheel, key] : wheels) {
    if (!(r_c >= 0.0)) continue;  // < 0: the vehicle file's own
    if (!(r_c < wheel->radius))
      throw std::invalid_argument("weights '" + w.name + "': " + key + " = " + fmt(r_c) + " m; allowed: 0 <= " + key +
                                  " < " + fmt(wheel->radius) + " m (the wheel's radius)");
    wheel->crown_radius = r_c;
  }
  return k;
}

}  // namespace moto::obs
