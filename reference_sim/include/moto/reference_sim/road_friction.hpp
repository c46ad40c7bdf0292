// Road friction of the realistic plant (docs/danger.md, "Road friction"): a factor lambda_mu on the
// peak coefficients of the MF-MC law (Magic Formula scaling of mu_x, mu_y), constant along the road
// or changed in patches (a wet or oily stretch) with a smooth transition at each edge. The factor is
// a function of the road station s [m] (distance along the path); the plant asks `station` for the
// station of each tyre's contact point, so the field follows the scenario's path in any shape.
#pragma once

#include <functional>
#include <vector>

#include "moto/estimator/vehicle_params.hpp"

namespace moto::sim {

/// One patch: factor `friction` on [start, end] of the station, reached through a quintic
/// smoothstep over `RoadFriction::transition` inside each edge (so the base value holds outside).
struct FrictionPatch {
  double start = 0.0;     ///< [m] station where the transition into the patch begins
  double end = 0.0;       ///< [m] station where the transition out of the patch ends
  double friction = 1.0;  ///< [-] lambda_mu on the patch (between its two transitions)
};

struct RoadFriction {
  double base = 1.0;        ///< [-] lambda_mu outside every patch (1: the tyre data's own road)
  double transition = 1.0;  ///< [m] length of each edge's smooth transition (> 0)
  std::vector<FrictionPatch> patches;  ///< disjoint, each at least 2 transitions long
  /// Station [m] of a ground point (x, y) [m]; empty: s = x (a straight road along +x).
  std::function<double(double x, double y)> station;

  /// lambda_mu [-] at station s [m]: base + sum_p (f_p - base) S((s - start_p)/L) S((end_p - s)/L),
  /// S(x) = 10x^3 - 15x^4 + 6x^5 clamped to [0, 1] (C2: force rates stay continuous).
  double factor_at_station(double s) const;
  /// lambda_mu [-] under a ground point (x, y) [m].
  double factor_at(double x, double y) const;
  /// True when every factor is 1 and there are no patches (the plant skips the field).
  bool is_nominal() const { return base == 1.0 && patches.empty(); }
};

/// The MF-MC data of a wheel on a road of friction factor lambda_mu [-] (> 0): the peak factors
/// D_x = (pdx1 + pdx2 dfz) F_z and D_y = pdy1 F_z scaled by lambda_mu, the slip stiffnesses K_x,
/// K_y, K_gamma unchanged (B = K/(C D) follows), as the Magic Formula's lambda_mu scaling
/// (Pacejka 2002 sec. 4.3.2). The `linear` law has no peak and is returned unchanged.
WheelParams with_road_friction(const WheelParams& w, double lambda_mu);

}  // namespace moto::sim
