// Model construction (docs/model.md sec. 15) and the static loads of eq. (10).
#include "moto/estimator/dynamics/model.hpp"

#include <stdexcept>

namespace moto {

namespace {
const RigidBodyParams& body_params(const VehicleParams& p, int b) {
  switch (b) {
    case kRearBody: return p.rear_body;
    case kRearWheel: return p.rear_wheel.body;
    case kFrontAssembly: return p.front_assembly;
    default: return p.front_wheel.body;
  }
}
}  // namespace

StaticLoads static_loads(const VehicleParams& p) {
  const BodyPoses<double> poses = body_poses(p, Vec7<double>::Zero().eval());
  StaticLoads s;
  s.m = p.total_mass();
  double mx = 0.0, mz = 0.0;
  for (int b = 0; b < kNumBodies; ++b) {
    mx += body_params(p, b).mass * poses.p_OBcm_O[b](0);
    mz += body_params(p, b).mass * poses.p_OBcm_O[b](2);
  }
  s.l_m = mx / s.m;
  s.h_m = mz / s.m;
  const double wheelbase = p.l_r + p.l_f;
  s.F_fz = s.m * p.g * (p.l_r + s.l_m) / wheelbase;  // eq. (10)
  s.F_rz = s.m * p.g * (p.l_f - s.l_m) / wheelbase;
  return s;
}

Model::Model(const VehicleParams& p, const ModelConfig& config) : cfg(config), loads(static_loads(p)) {
  for (const WheelParams* w : {&p.front_wheel, &p.rear_wheel})  // docs/model.md sec. 8.1: 0 <= r_c < R
    if (!(w->crown_radius >= 0.0 && w->crown_radius < w->radius))
      throw std::invalid_argument("Model: a wheel's crown radius must be in [0, radius) m (docs/model.md sec. 8.1)");
  geometry.R_VH0 = R2(p.eps);
  geometry.a = p.a;
  geometry.h = p.h;
  geometry.x_Cr = -p.l_r;
  geometry.z_Cr = p.rear_wheel.radius;
  geometry.z_K = p.rear_wheel.crown_radius;  // the rear roll line (docs/model.md sec. 3)
  geometry.e = p.e;
  geometry.f = p.f;
  geometry.c = p.c;
  geometry.s = p.s;
  for (int b = 0; b < kNumBodies; ++b) {
    mass[b] = body_params(p, b).mass;
    I_Bcm_B[b] = body_params(p, b).I_Bcm_B;
  }
  tyre[kFront] = {p.front_wheel, loads.F_fz, kFrontWheel, kFrontAssembly, iq::thf};
  tyre[kRear] = {p.rear_wheel, loads.F_rz, kRearWheel, kRearBody, iq::thr};
  g = p.g;
  K_delta = p.K_delta;
  drag_coefficient = 0.5 * p.rho_air * p.C_d * p.A_v;
  l_r = p.l_r;
  wheelbase = p.l_r + p.l_f;  // as static_loads (eq. (10))
}

}  // namespace moto
