// The plant side of one draw: moto/campaign/perturb.hpp, docs/campaigns.md "Parameters".
#include "moto/campaign/perturb.hpp"

#include <cmath>
#include <stdexcept>

#include <Eigen/Geometry>

#include "moto/estimator/units.hpp"

namespace moto::campaign {

namespace {

void for_each_tyre(VehicleParams& p, void (*f)(WheelParams&, double), double x) {
  f(p.front_wheel, x);
  f(p.rear_wheel, x);
}

void require_positive(const std::string& name, double x) {
  if (!(x > 0.0)) throw std::invalid_argument("campaign parameter " + name + ": gives " + std::to_string(x) + " (must be > 0)");
}

/// One vehicle parameter; returns false when `name` is not a vehicle parameter.
bool apply_vehicle(const std::string& name, io::ApplyMode m, double v, const rider::Scenario& s, VehicleParams& p) {
  if (name == "total_mass") {
    const double f = m == io::ApplyMode::factor ? v : v / p.total_mass();
    for (RigidBodyParams* b : {&p.rear_body, &p.front_assembly, &p.front_wheel.body, &p.rear_wheel.body}) {
      b->mass *= f;
      b->I_Bcm_B *= f;  // same shapes, heavier material
    }
  } else if (name == "rider_mass") {
    const double m_r = s.estimation.rider_mass;  // [kg] nominal rider
    p = with_rider_mass_change(p, applied(m, m_r, v) - m_r, s.estimation.rider_height);
  } else if (name == "gr_height") {
    p.h = applied(m, p.h, v);
  } else if (name == "gr_x") {
    p = with_rear_body_shift(p, v);
  } else if (name == "rear_inertia") {
    p.rear_body.I_Bcm_B *= v;
  } else if (name == "cornering_stiffness") {
    for_each_tyre(p, [](WheelParams& w, double f) { w.mfmc.pky1 *= f; w.linear.C_beta *= f; }, v);  // K_y, tyre.hpp
  } else if (name == "camber_stiffness") {
    for_each_tyre(p, [](WheelParams& w, double f) { w.mfmc.pky6 *= f; w.mfmc.pky7 *= f; w.linear.C_gamma *= f; }, v);  // K_gamma
  } else if (name == "longitudinal_stiffness") {
    for_each_tyre(p, [](WheelParams& w, double f) { w.mfmc.pkx1 *= f; w.mfmc.pkx2 *= f; w.linear.C_kappa *= f; }, v);  // K_x
  } else if (name == "relaxation_lateral") {
    p.front_wheel.sigma_y = applied(m, p.front_wheel.sigma_y, v);
    p.rear_wheel.sigma_y = applied(m, p.rear_wheel.sigma_y, v);
  } else if (name == "relaxation_longitudinal") {
    p.front_wheel.sigma_x = applied(m, p.front_wheel.sigma_x, v);
    p.rear_wheel.sigma_x = applied(m, p.rear_wheel.sigma_x, v);
  } else {
    return false;
  }
  return true;
}

/// The channel of the set with that name, or nullptr.
ChannelSpec* channel(SensorSet& set, Channel c) {
  for (auto& ch : set.channels)
    if (ch.channel == c) return &ch;
  return nullptr;
}

}  // namespace

double applied(io::ApplyMode mode, double nominal, double v) {
  switch (mode) {
    case io::ApplyMode::factor: return nominal * v;
    case io::ApplyMode::absolute: return v;
    default: return nominal + v;
  }
}

VehicleParams with_rear_body_shift(const VehicleParams& p, double dx) {
  VehicleParams q = p;
  const double ce = std::cos(p.eps), se = std::sin(p.eps);
  q.l_f = p.l_f - dx;
  q.l_r = p.l_r + dx;
  q.a = p.a - dx * ce;  // head point H' = a' R2 x on the steering axis through the old H
  q.s = p.s - dx * se;  // H moved by t = -dx sin eps along the axis: wheel centre H + c x_H - s z_H kept
  q.f = p.f + dx * se;  // G_f = H + e x_H + f z_H kept
  return q;
}

void perturb_scenario(const io::Campaign& c, const std::vector<double>& values, rider::Scenario& s) {
  for (std::size_t i = 0; i < c.parameters.size(); ++i) {
    const io::UncertainParameter& u = c.parameters[i];
    if (apply_vehicle(u.name, u.mode, values[i], s, s.vehicle)) continue;
    if (u.name == "speed")  // km/h for absolute and offset values
      s.speed = u.mode == io::ApplyMode::factor ? s.speed * values[i]
                                                : applied(u.mode, s.speed, units::kph_to_mps(values[i]));
  }
  require_positive("speed", s.speed);
  require_positive("h", s.vehicle.h);
  for (const RigidBodyParams* b : {&s.vehicle.rear_body, &s.vehicle.front_assembly})
    require_positive("mass", b->mass);
}

void perturb_sensors(const io::Campaign& c, const std::vector<double>& values, SensorSet& set) {
  static const Channel accel[3] = {Channel::f_x, Channel::f_y, Channel::f_z};
  static const Channel gyro[3] = {Channel::w_x, Channel::w_y, Channel::w_z};
  Eigen::Vector3d misalignment_deg = Eigen::Vector3d::Zero();  // roll, pitch, yaw of the mount [deg]
  for (std::size_t i = 0; i < c.parameters.size(); ++i) {
    const std::string& n = c.parameters[i].name;
    const double v = values[i];
    const io::ApplyMode m = c.parameters[i].mode;
    for (int k = 0; k < 3; ++k) {
      const char axis = "xyz"[k];
      if (n == std::string("imu_") + axis) set.p_GrS_Gr(k) += v;
      if (n == std::string(k == 0 ? "imu_roll" : k == 1 ? "imu_pitch" : "imu_yaw")) misalignment_deg(k) += v;
      if (ChannelSpec* ch = channel(set, accel[k])) {
        if (n == "accel_noise") ch->noise_density *= v;
        if (n == std::string("accel_bias_") + axis) ch->bias = applied(m, ch->bias, v);
      }
      if (ChannelSpec* ch = channel(set, gyro[k])) {
        if (n == "gyro_noise") ch->noise_density *= v;
        if (n == std::string("gyro_bias_") + axis) ch->bias = applied(m, ch->bias, v);
      }
    }
  }
  // The sensor axes turned by Rz(yaw) Ry(pitch) Rx(roll) in the nominal sensor frame.
  const Eigen::Vector3d r = misalignment_deg * units::kDeg;
  set.R_GrS = set.R_GrS * (Eigen::AngleAxisd(r(2), Eigen::Vector3d::UnitZ()) *
                           Eigen::AngleAxisd(r(1), Eigen::Vector3d::UnitY()) *
                           Eigen::AngleAxisd(r(0), Eigen::Vector3d::UnitX())).toRotationMatrix();
}

void perturb_road(const io::Campaign& c, const std::vector<double>& values, io::RoadSpec& road) {
  for (std::size_t i = 0; i < c.parameters.size(); ++i) {
    const io::UncertainParameter& u = c.parameters[i];
    if (u.name != "road_friction") continue;
    const double f = u.mode == io::ApplyMode::factor ? values[i] : values[i] / road.friction;  // on lambda_mu
    require_positive("road_friction", f);
    road.friction *= f;
    for (io::RoadPatchSpec& p : road.patches) p.friction *= f;
  }
}

#ifdef MOTO_HAVE_SIMBODY
void perturb_realistic(const io::Campaign& c, const std::vector<double>& values, sim::RealisticParams& p) {
  for (std::size_t i = 0; i < c.parameters.size(); ++i) {
    const io::UncertainParameter& u = c.parameters[i];
    if (u.name == "rolling_resistance") {
      p.front_tyre.rolling_resistance = applied(u.mode, p.front_tyre.rolling_resistance, values[i]);
      p.rear_tyre.rolling_resistance = applied(u.mode, p.rear_tyre.rolling_resistance, values[i]);
    } else if (u.name == "fork_stiffness") {
      p.fork.stiffness = applied(u.mode, p.fork.stiffness, values[i]);
    } else if (u.name == "shock_stiffness") {
      p.swing_arm.stiffness = applied(u.mode, p.swing_arm.stiffness, values[i]);
    }
  }
}
#endif

}  // namespace moto::campaign
