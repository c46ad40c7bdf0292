#include "moto/estimator/kinematics.hpp"

namespace moto {
const std::array<const char*, kNumBodies> kBodyNames = {"G_r", "R_r", "G_f", "R_f"};

UprightGeometry upright_geometry(const VehicleParams& p) {
  const BodyPoses<double> P = body_poses<double>(p, Vec7<double>::Zero().eval());
  UprightGeometry g;
  g.p_VCf_V = P.p_OBcm_O[kFrontWheel];
  g.p_VCr_V = P.p_OBcm_O[kRearWheel];
  // Upright discs touch the ground straight below their centres (docs/model.md sec. 8.1).
  g.wheelbase = g.p_VCf_V.x() - g.p_VCr_V.x();
  // Steering axis through R2 [a, 0, 0] along (-sin eps, 0, cos eps) meets z = 0 at x = a / cos eps.
  g.trail = p.a / std::cos(p.eps) - g.p_VCf_V.x();
  return g;
}
}  // namespace moto
