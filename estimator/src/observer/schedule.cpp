// Gain schedule over speed (docs/observer.md sec. 2). See schedule.hpp and docs/observer.md.
#include "moto/estimator/observer/schedule.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace moto::obs {

void GainSchedule::validate() const {
  if (designs.empty()) throw std::invalid_argument("gain schedule: no designs");
  const ObserverDesign& d0 = designs.front();
  for (std::size_t k = 0; k < designs.size(); ++k) {
    const ObserverDesign& d = designs[k];
    if (k > 0 && !(d.speed > designs[k - 1].speed))
      throw std::invalid_argument("gain schedule: speeds must be strictly increasing");
    if (d.sensors.size() != d0.sensors.size() || d.C.rows() != d0.C.rows())
      throw std::invalid_argument("gain schedule: designs with different sensor channels");
    for (int i = 0; i < d.sensors.size(); ++i)
      if (d.sensors.channels[static_cast<std::size_t>(i)].channel != d0.sensors.channels[static_cast<std::size_t>(i)].channel)
        throw std::invalid_argument("gain schedule: designs with different sensor channels");
    if (d.undetectable_states != d0.undetectable_states)
      throw std::invalid_argument("gain schedule: designs with different undetectable states");
    if (d.cfg.formulation != d0.cfg.formulation || d.cfg.profile != d0.cfg.profile ||
        d.cfg.contact != d0.cfg.contact || d.cfg.tyre_law != d0.cfg.tyre_law ||
        d.cfg.combined_slip != d0.cfg.combined_slip)
      throw std::invalid_argument("gain schedule: designs with different model configurations");
  }
}

GainSchedule design_schedule(const VehicleParams& p, const ModelConfig& cfg, const SensorSet& set,
                             std::vector<double> speeds, const DesignWeights& weights, const DesignOptions& opt) {
  if (speeds.empty()) throw std::invalid_argument("gain schedule: empty speed grid");
  std::sort(speeds.begin(), speeds.end());
  if (std::adjacent_find(speeds.begin(), speeds.end()) != speeds.end())
    throw std::invalid_argument("gain schedule: duplicate speed in the grid");
  GainSchedule s;
  for (double v : speeds) s.designs.push_back(design_observer(p, cfg, set, v, weights, opt));
  s.validate();
  return s;
}

void interpolate_into(const GainSchedule& s, double speed, ScheduledPoint& out) {
  const std::vector<ObserverDesign>& d = s.designs;
  if (d.empty()) throw std::invalid_argument("gain schedule: no designs");
  if (!std::isfinite(speed)) throw std::invalid_argument("gain schedule: non-finite speed");
  const double v = std::clamp(speed, s.min_speed(), s.max_speed());
  // lower = last grid index with speed <= v (so a grid speed gives weight exactly 0).
  std::size_t lo = 0;
  while (lo + 1 < d.size() && d[lo + 1].speed <= v) ++lo;
  out.speed = v;
  out.lower = static_cast<int>(lo);
  const ObserverDesign& a = d[lo];
  if (lo + 1 == d.size() || v == a.speed) {
    out.weight = 0.0;
    out.X_star = a.X_star;
    out.u_star = a.u_star;
    out.y_star = a.y_star;
    out.A = a.A;
    out.B = a.B;
    out.C = a.C;
    out.D = a.D;
    out.G = a.G;
    return;
  }
  const ObserverDesign& b = d[lo + 1];
  const double t = (v - a.speed) / (b.speed - a.speed);  // in (0, 1)
  out.weight = t;
  out.X_star = (1.0 - t) * a.X_star + t * b.X_star;
  out.u_star = (1.0 - t) * a.u_star + t * b.u_star;
  out.y_star = (1.0 - t) * a.y_star + t * b.y_star;
  out.A = (1.0 - t) * a.A + t * b.A;
  out.B = (1.0 - t) * a.B + t * b.B;
  out.C = (1.0 - t) * a.C + t * b.C;
  out.D = (1.0 - t) * a.D + t * b.D;
  out.G = (1.0 - t) * a.G + t * b.G;
}

ScheduledPoint interpolate(const GainSchedule& s, double speed) {
  ScheduledPoint p;
  interpolate_into(s, speed, p);
  return p;
}

}  // namespace moto::obs
