// Sensor sets the plant tests share (SensorSet: moto/estimator/sensors.hpp).
#pragma once

#include <Eigen/Geometry>

#include "moto/estimator/sensors.hpp"

namespace moto::test {
/// Every channel (accelerations included), with a mount that exercises the lever-arm and rotation
/// terms: S 0.30 m ahead, 0.10 m to the right and 0.25 m above G_r; sensor axes turned 0.7 rad about
/// the skew axis (1, 2, 3).
inline SensorSet all_channels_offset_mount() {
  SensorSet s;
  s.name = "all channels, offset and rotated mount";
  for (Channel c : {Channel::v_x_dot, Channel::v_y_dot, Channel::psi_dot, Channel::phi_dot, Channel::f_x, Channel::f_y,
                    Channel::f_z, Channel::w_x, Channel::w_y, Channel::w_z, Channel::wheel_speed_front,
                    Channel::wheel_speed_rear, Channel::steer_angle})
    s.channels.push_back({c, 0.0, 0.0});
  s.p_GrS_Gr = Eigen::Vector3d(0.30, -0.10, 0.25);
  s.R_GrS = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  return s;
}
}  // namespace moto::test
