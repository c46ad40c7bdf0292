// Sensor signals from the realistic plant's own Simbody kinematics (docs/model.md sec. 12): the IMU
// fixed in the free rear body (pitch and heave included), the paper channels as exact derivatives
// of the v_x, v_y that RealisticPlant::get_X reports. Conventions and frames: plant_sensors.hpp.
// Compiled into moto::realistic_sim (the matched overload and the shared assembly are in
// plant_sensors.cpp, moto::reference_sim).
#include <cmath>

#include "moto/simbody/plant_sensors.hpp"
#include "moto/simbody/realistic_plant.hpp"

namespace moto::sim {

Eigen::VectorXd measure(const RealisticPlant& plant, const SimTK::State& s, const SensorSet& set) {
  const bool accel = set.has_acceleration_channels();
  plant.system().realize(s, accel ? SimTK::Stage::Acceleration : SimTK::Stage::Velocity);
  const State X = plant.get_X(s);
  const SimTK::MobilizedBody& rear = plant.matter().getMobilizedBody(plant.bodies().rear_body);
  double vx_dot = 0.0, vy_dot = 0.0;
  if (accel) {
    // get_X: v_x = v_OGro_O . x_h, v_y = v_OGro_O . y_h, x_h = (cos psi, sin psi, 0), y_h = z x x_h,
    // psi the yaw of R_OGr = Rz(psi) Rx(phi) Ry(mu). Product rule with d x_h/dt = psi_dot y_h,
    // d y_h/dt = -psi_dot x_h; psi_dot = w3 - mu_dot sin(phi) is the exact d psi/dt of that
    // attitude (omega = psi' z + phi' x_h + mu' Rz Rx y, realistic_plant.hpp), i.e. X's psi_dot.
    const double psi = X(ix::psi);
    const SimTK::Vec3 x_h(std::cos(psi), std::sin(psi), 0), y_h(-std::sin(psi), std::cos(psi), 0);
    const SimTK::Vec3& a_OGro_O = rear.getBodyOriginAcceleration(s);
    vx_dot = SimTK::dot(a_OGro_O, x_h) + X(ix::psi_dot) * X(ix::v_y);
    vy_dot = SimTK::dot(a_OGro_O, y_h) - X(ix::psi_dot) * X(ix::v_x);
  }
  // G_r = [0, 0, h] of the rear-body frame: the Table 1 rear-body mass centre (plant_sensors.hpp).
  const VehicleParams& v = plant.params().vehicle;
  return detail::assemble_measurement(set, rear, s, SimTK::Vec3(0, 0, v.h), v.g, X, vx_dot, vy_dot);
}

}  // namespace moto::sim
