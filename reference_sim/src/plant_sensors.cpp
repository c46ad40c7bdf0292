// Sensor signals from the matched plant's own Simbody kinematics (docs/model.md sec. 12), and the
// channel assembly shared with the realistic plant (realistic_plant_sensors.cpp). Conventions and
// frames: plant_sensors.hpp.
#include "moto/simbody/plant_sensors.hpp"

#include "moto/simbody/plant.hpp"
#include "simtk_convert.hpp"

namespace moto::sim {

namespace detail {

Eigen::VectorXd assemble_measurement(const SensorSet& set, const SimTK::MobilizedBody& rear, const SimTK::State& s,
                                     const SimTK::Vec3& p_GroGr_Gr, double g, const State& X, double vx_dot,
                                     double vy_dot) {
  bool need_f = false, need_w = false;
  for (const auto& c : set.channels) {
    need_f |= (c.channel >= Channel::f_x && c.channel <= Channel::f_z);
    need_w |= (c.channel >= Channel::w_x && c.channel <= Channel::w_z);
  }
  SimTK::Vec3 f_S(0), w_S(0);
  if (need_f || need_w) {
    const SimTK::Rotation& R_OGr = rear.getBodyRotation(s);  // rear-body axes to ground
    // R_OS = R_OGr R_GrS: sensor axes to ground (sensors.hpp: R_GrS maps sensor to rear-body axes).
    const SimTK::Mat33 R_OS = R_OGr.asMat33() * to_mat33(set.R_GrS);
    if (need_f) {
      // S is a station of the rear body: Simbody's station acceleration contains the lever-arm
      // (alpha x r) and centripetal (w x (w x r)) terms exactly. Specific force = a_S - g_vec with
      // g_vec = -g z (docs/model.md sec. 1), as output_map: at rest upright f_z = +g.
      const SimTK::Vec3 p_GroS_Gr = p_GroGr_Gr + to_vec3(set.p_GrS_Gr);
      const SimTK::Vec3 a_S = rear.findStationAccelerationInGround(s, p_GroS_Gr);  // a_OS_O
      f_S = ~R_OS * (a_S + SimTK::Vec3(0, 0, g));
    }
    if (need_w) w_S = ~R_OS * rear.getBodyAngularVelocity(s);  // R_OS^T w_OGr_O, the same at every point
  }
  Eigen::VectorXd y(set.size());
  for (int i = 0; i < set.size(); ++i) {
    switch (set.channels[static_cast<std::size_t>(i)].channel) {
      case Channel::v_x_dot: y(i) = vx_dot; break;
      case Channel::v_y_dot: y(i) = vy_dot; break;
      case Channel::psi_dot: y(i) = X(ix::psi_dot); break;
      case Channel::phi_dot: y(i) = X(ix::phi_dot); break;
      case Channel::f_x: y(i) = f_S[0]; break;
      case Channel::f_y: y(i) = f_S[1]; break;
      case Channel::f_z: y(i) = f_S[2]; break;
      case Channel::w_x: y(i) = w_S[0]; break;
      case Channel::w_y: y(i) = w_S[1]; break;
      case Channel::w_z: y(i) = w_S[2]; break;
      case Channel::wheel_speed_front: y(i) = X(ix::thf_dot); break;
      case Channel::wheel_speed_rear: y(i) = X(ix::thr_dot); break;
      case Channel::steer_angle: y(i) = X(ix::delta); break;
    }
  }
  return y;
}

}  // namespace detail

Eigen::VectorXd measure(const Plant& plant, const SimTK::State& s, const SensorSet& set) {
  const bool accel = set.has_acceleration_channels();
  plant.system().realize(s, accel ? SimTK::Stage::Acceleration : SimTK::Stage::Velocity);
  const State X = plant.get_X(s);
  // Paper channels: the plant's own derivative of its `body` speeds (Plant::v_dot, plant.hpp:
  // v_x_dot = cos psi x_ddot + sin psi y_ddot + psi_dot v_y, ...), computed only when needed.
  double vx_dot = 0.0, vy_dot = 0.0;
  if (accel) {
    const Vec7<double> vd = plant.v_dot(s);
    vx_dot = vd[iq::x];
    vy_dot = vd[iq::y];
  }
  const SimTK::MobilizedBody& rear = plant.matter().getMobilizedBody(plant.bodies().rear_body);
  // G_r = [0, 0, h] in the rear-body frame (origin Gro = V upright; it rolls about K, plant.hpp topology).
  return detail::assemble_measurement(set, rear, s, SimTK::Vec3(0, 0, plant.params().h), plant.params().g, X,
                                      vx_dot, vy_dot);
}

}  // namespace moto::sim
