// Road friction field and the MF-MC peak scaling (road_friction.hpp).
#include "moto/reference_sim/road_friction.hpp"

#include <algorithm>

namespace moto::sim {

namespace {
/// Quintic smoothstep 10x^3 - 15x^4 + 6x^5 of x clamped to [0, 1]: S(0) = 0, S(1) = 1, S', S'' = 0 at both ends.
double smoothstep(double x) {
  const double u = std::clamp(x, 0.0, 1.0);
  return u * u * u * (10.0 + u * (-15.0 + 6.0 * u));
}
}  // namespace

double RoadFriction::factor_at_station(double s) const {
  double f = base;
  for (const FrictionPatch& p : patches) {
    const double w = smoothstep((s - p.start) / transition) * smoothstep((p.end - s) / transition);
    f += (p.friction - base) * w;
  }
  return f;
}

double RoadFriction::factor_at(double x, double y) const {
  if (is_nominal()) return base;
  return factor_at_station(station ? station(x, y) : x);
}

WheelParams with_road_friction(const WheelParams& w, double lambda_mu) {
  WheelParams out = w;
  out.mfmc.pdx1 *= lambda_mu;  // D_x = (pdx1 + pdx2 dfz) F_z: both terms scale
  out.mfmc.pdx2 *= lambda_mu;
  out.mfmc.pdy1 *= lambda_mu;  // D_y = pdy1 F_z
  return out;
}

}  // namespace moto::sim
