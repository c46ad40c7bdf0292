#include "moto/estimator/sensors.hpp"

#include <cmath>
#include <stdexcept>

#include "moto/estimator/dual.hpp"
#include "moto/estimator/dynamics/output_jacobian.hpp"
#include "moto/estimator/kinematics.hpp"
#include "moto/estimator/output_map_loads.hpp"
#include "moto/estimator/suspension_pitch.hpp"

namespace moto {

namespace {
struct ChannelInfo {
  Channel ch;
  const char* name;
  const char* unit;
};
constexpr ChannelInfo kChannels[] = {
    {Channel::v_x_dot, "v_x_dot", "m/s^2"}, {Channel::v_y_dot, "v_y_dot", "m/s^2"},
    {Channel::psi_dot, "psi_dot", "rad/s"}, {Channel::phi_dot, "phi_dot", "rad/s"},
    {Channel::f_x, "f_x", "m/s^2"},         {Channel::f_y, "f_y", "m/s^2"},
    {Channel::f_z, "f_z", "m/s^2"},         {Channel::w_x, "w_x", "rad/s"},
    {Channel::w_y, "w_y", "rad/s"},         {Channel::w_z, "w_z", "rad/s"},
    {Channel::wheel_speed_front, "wheel_speed_front", "rad/s"},
    {Channel::wheel_speed_rear, "wheel_speed_rear", "rad/s"},
    {Channel::steer_angle, "steer_angle", "rad"}};

/// The rear body's pose alone (the IMU is on it): the kRearBody entries of body_poses
/// (kinematics.hpp, Table 0 + eq. (1)) by the same operations, without the front assembly and
/// the wheels (q: 7 [m, rad]; R_OGr [-], p_OGr_O [m]).
template <class S> void rear_body_pose(const VehicleParams& p, const Vec7<S>& q, Mat3<S>& R_OGr, Vec3<S>& p_OGr_O) {
  using std::cos; using std::sin;
  const S cpsi = cos(q(iq::psi)), spsi = sin(q(iq::psi));
  const S cphi = cos(q(iq::phi)), sphi = sin(q(iq::phi));
  R_OGr = detail::rot_z_times(cpsi, spsi, detail::rot_x_times_const(cphi, sphi, Eigen::Matrix3d::Identity()));
  const double z_K = p.rear_wheel.crown_radius;  // roll point K = p_OV + z_K z_O (docs/model.md sec. 3)
  p_OGr_O = Vec3<S>(q(iq::x), q(iq::y), S(z_K)) + detail::times_xz(R_OGr, 0.0, p.h - z_K);
}

template <class T> Vec3<T> vee(const Mat3<T>& W) {
  return Vec3<T>(T(0.5) * (W(2, 1) - W(1, 2)), T(0.5) * (W(0, 2) - W(2, 0)), T(0.5) * (W(1, 0) - W(0, 1)));
}

/// The rear body's motion along (X, X_dot) (14 each): R_OGr and its first and second time
/// derivatives [-, 1/s, 1/s^2] and the acceleration of G_r a_G [m/s^2, O axes], from a second-order
/// jet of its pose along the actual motion (q, q_dot, q_ddot), so they include the v_dot-dependent
/// part, not only the residual one.
template <class T> struct RearBodyMotion {
  Mat3<T> R, R1d, R2d;
  Vec3<T> a_G;
};
template <class T>
RearBodyMotion<T> rear_body_motion(const VehicleParams& p, const ModelConfig& cfg, const StateT<T>& X,
                                   const StateT<T>& X_dot) {
  using std::cos; using std::sin;
  const Vec7<T> v = X.template segment<7>(ix::v0);
  const Vec7<T> vd = X_dot.template segment<7>(ix::v0);
  Vec7<T> qd = v, qdd = vd;
  if (cfg.formulation == Formulation::body) {  // x_dot = c v_x - s v_y, y_dot = s v_x + c v_y (docs/model.md sec. 2)
    const T c = cos(X(ix::psi)), s = sin(X(ix::psi)), r = v(iq::psi);
    qd(0) = c * v(0) - s * v(1);
    qd(1) = s * v(0) + c * v(1);
    qdd(0) = c * vd(0) - s * vd(1) - r * (s * v(0) + c * v(1));
    qdd(1) = s * vd(0) + c * vd(1) + r * (c * v(0) - s * v(1));
  }
  const Vec7<T> q = coordinates_of<T>(X, T(0.0), T(0.0));
  Vec7<Jet<T>> qj;
  for (int j = 0; j < 7; ++j) qj(j) = Jet<T>(q(j), qd(j), qdd(j));
  Mat3<Jet<T>> R_OGr;
  Vec3<Jet<T>> p_OGr_O;
  rear_body_pose(p, qj, R_OGr, p_OGr_O);  // only the rear body: a quarter of body_poses' work
  RearBodyMotion<T> m;
  for (int r = 0; r < 3; ++r) {
    m.a_G(r) = p_OGr_O(r).f2;
    for (int c = 0; c < 3; ++c) {
      m.R(r, c) = R_OGr(r, c).f;
      m.R1d(r, c) = R_OGr(r, c).f1;
      m.R2d(r, c) = R_OGr(r, c).f2;
    }
  }
  return m;
}

/// Specific force f_S [m/s^2] and angular rate w_S [rad/s] (sensor axes, 3 each) of the set's IMU at
/// (X, X_dot) (14 each), from the rear body's motion (rear_body_motion). With
/// cfg.pitch_compliance the rear body is pitched by theta about its y axis, R_OGr Ry(theta), and
/// turns at theta_dot more (docs/observer.md sec. 12.2).
/// loads: static_loads(p), or null to have the suspension pitch compute them.
template <class T>
void imu_kinematics(const VehicleParams& p, const StaticLoads* loads, const ModelConfig& cfg, const SensorSet& set,
                    const StateT<T>& X, const StateT<T>& X_dot, Vec3<T>& f_S, Vec3<T>& w_S) {
  using std::cos; using std::sin;
  const RearBodyMotion<T> mo = rear_body_motion<T>(p, cfg, X, X_dot);
  const Mat3<T>& R = mo.R;
  const Mat3<T>& R1d = mo.R1d;
  const Mat3<T>& R2d = mo.R2d;
  const Vec3<T>& a_G = mo.a_G;
  const Vec3<T> a_S = a_G + R2d * set.p_GrS_Gr.template cast<T>();  // d2/dt2 (R p_GrS), lever arm and centripetal
  const Mat3<T> R_GrS = set.R_GrS.template cast<T>();
  Mat3<T> R_OS = R * R_GrS;
  const bool pitched = cfg.pitch_compliance != 0.0;
  Vec3<T> w_pitch;  // [rad/s] pitch rate theta_dot y_Gr in sensor axes (pitched only)
  if (pitched) {  // docs/observer.md sec. 12.2: R_OGr Ry(theta), quasi-static
    const SuspensionPitch<T> sp =
        loads != nullptr ? suspension_pitch<T>(p, *loads, cfg, X, X_dot) : suspension_pitch<T>(p, cfg, X, X_dot);
    const T c = cos(sp.theta), s = sin(sp.theta);
    Mat3<T> Ry;
    Ry << c, T(0.0), s, T(0.0), T(1.0), T(0.0), -s, T(0.0), c;  // positive nose down (x towards -z)
    R_OS = R * Ry * R_GrS;
    w_pitch = R_GrS.transpose() * Vec3<T>(T(0.0), sp.theta_dot, T(0.0));
  }
  const Vec3<T> g_up(T(0.0), T(0.0), T(p.g));
  f_S = R_OS.transpose() * (a_S + g_up);            // specific force = a - gravity, gravity = -g z
  w_S = R_OS.transpose() * vee<T>(R1d * R.transpose());  // angular rate in sensor axes
  if (pitched) w_S += w_pitch;  // Ry^T w_Gr + theta_dot y_Gr: the pitched body's rate
}
}  // namespace

template <class T>
Mat3<T> imu_heave_directions(const VehicleParams& p, const ModelConfig& cfg, const SensorSet& set, const StateT<T>& X,
                             const StateT<T>& X_dot) {
  const RearBodyMotion<T> mo = rear_body_motion<T>(p, cfg, X, X_dot);
  const Mat3<T> R_OS = mo.R * set.R_GrS.template cast<T>();  // unpitched (sensors.hpp)
  Mat3<T> M;
  M.col(0) = R_OS.transpose() * mo.R2d.col(2);          // z_Gr'' per unit s
  M.col(1) = T(2.0) * (R_OS.transpose() * mo.R1d.col(2));  // 2 z_Gr' per unit s'
  M.col(2) = R_OS.transpose() * mo.R.col(2);            // z_Gr per unit s''
  return M;
}
template Mat3<double> imu_heave_directions<double>(const VehicleParams&, const ModelConfig&, const SensorSet&,
                                                   const State&, const State&);
template Mat3<LinScalar> imu_heave_directions<LinScalar>(const VehicleParams&, const ModelConfig&, const SensorSet&,
                                                         const StateT<LinScalar>&, const StateT<LinScalar>&);

const char* to_string(Channel c) {
  for (const auto& i : kChannels)
    if (i.ch == c) return i.name;
  return "?";
}
const char* unit_of(Channel c) {
  for (const auto& i : kChannels)
    if (i.ch == c) return i.unit;
  return "?";
}
std::string channel_names() {
  std::string s;
  for (const auto& i : kChannels) s += (s.empty() ? "" : ", ") + std::string(i.name);
  return s;
}
Channel parse_channel(const std::string& name) {
  for (const auto& i : kChannels)
    if (name == i.name) return i.ch;
  throw std::invalid_argument("unknown sensor channel '" + name + "'; allowed: " + channel_names());
}

bool SensorSet::has_acceleration_channels() const {
  for (const auto& c : channels)
    if (c.channel == Channel::v_x_dot || c.channel == Channel::v_y_dot ||
        (c.channel >= Channel::f_x && c.channel <= Channel::f_z))
      return true;
  return false;
}

bool SensorSet::needs_state_derivative(const ModelConfig& cfg) const {
  if (has_acceleration_channels()) return true;
  if (cfg.pitch_compliance == 0.0) return false;  // as imu_kinematics' `pitched`
  for (const auto& c : channels)
    if (c.channel >= Channel::w_x && c.channel <= Channel::w_z) return true;  // w_S += theta_dot y_Gr
  return false;
}

SensorSet paper_sensor_set(double accel_noise, double rate_noise) {
  SensorSet s;
  s.name = "paper";
  // Row order of C = [H A; F]: H selects v_x_dot, v_y_dot; the printed F selects psi_dot, phi_dot.
  s.channels = {{Channel::v_x_dot, accel_noise, 0.0}, {Channel::v_y_dot, accel_noise, 0.0},
                {Channel::psi_dot, rate_noise, 0.0}, {Channel::phi_dot, rate_noise, 0.0}};
  return s;
}

namespace {
/// output_map of the header; loads: static_loads(p), or null to compute them where needed.
template <class T>
VecX<T> output_map_on(const VehicleParams& p, const StaticLoads* loads, const ModelConfig& cfg, const SensorSet& set,
                      const StateT<T>& X, const StateT<T>& X_dot) {
  VecX<T> y(set.size());
  bool need_imu = false;
  for (const auto& c : set.channels) need_imu |= (c.channel >= Channel::f_x && c.channel <= Channel::w_z);
  Vec3<T> f_S = Vec3<T>::Zero(), w_S = Vec3<T>::Zero();  // set below when the set has IMU channels
  if (need_imu) imu_kinematics<T>(p, loads, cfg, set, X, X_dot, f_S, w_S);
  for (int i = 0; i < set.size(); ++i) {
    switch (set.channels[i].channel) {
      case Channel::v_x_dot: y(i) = X_dot(ix::v_x); break;
      case Channel::v_y_dot: y(i) = X_dot(ix::v_y); break;
      case Channel::psi_dot: y(i) = X(ix::psi_dot); break;
      case Channel::phi_dot: y(i) = X(ix::phi_dot); break;
      case Channel::f_x: y(i) = f_S(0); break;
      case Channel::f_y: y(i) = f_S(1); break;
      case Channel::f_z: y(i) = f_S(2); break;
      case Channel::w_x: y(i) = w_S(0); break;
      case Channel::w_y: y(i) = w_S(1); break;
      case Channel::w_z: y(i) = w_S(2); break;
      case Channel::wheel_speed_front: y(i) = X(ix::thf_dot); break;
      case Channel::wheel_speed_rear: y(i) = X(ix::thr_dot); break;
      case Channel::steer_angle: y(i) = X(ix::delta); break;
    }
  }
  return y;
}
}  // namespace

template <class T>
VecX<T> output_map(const VehicleParams& p, const ModelConfig& cfg, const SensorSet& set, const StateT<T>& X,
                   const StateT<T>& X_dot) {
  return output_map_on<T>(p, nullptr, cfg, set, X, X_dot);
}

template <class T>
VecX<T> output_map(const VehicleParams& p, const StaticLoads& loads, const ModelConfig& cfg, const SensorSet& set,
                   const StateT<T>& X, const StateT<T>& X_dot) {
  return output_map_on<T>(p, &loads, cfg, set, X, X_dot);
}

Eigen::VectorXd measure(const VehicleParams& p, const ModelConfig& cfg, const SensorSet& set, const State& X,
                        const Input& u) {
  const State Xd = set.needs_state_derivative(cfg) ? h<double>(p, cfg, X, u) : State::Zero().eval();
  return output_map<double>(p, cfg, set, X, Xd);
}

OutputLinearization linearize_outputs(const VehicleParams& p, const ModelConfig& cfg, const SensorSet& set,
                                      const State& X, const Input& u) {
  Linearization lin;  // A, B, h0: read only when the set needs X_dot (dynamics/output_jacobian.hpp)
  if (set.needs_state_derivative(cfg)) lin = linearize(p, cfg, X, u);
  return outputs_from_linearization(p, cfg, set, X, lin);
}

template VecX<double> output_map<double>(const VehicleParams&, const ModelConfig&, const SensorSet&, const State&, const State&);
template VecX<LinScalar> output_map<LinScalar>(const VehicleParams&, const ModelConfig&, const SensorSet&,
                                               const StateT<LinScalar>&, const StateT<LinScalar>&);
template VecX<double> output_map<double>(const VehicleParams&, const StaticLoads&, const ModelConfig&, const SensorSet&,
                                         const State&, const State&);
template VecX<LinScalar> output_map<LinScalar>(const VehicleParams&, const StaticLoads&, const ModelConfig&,
                                               const SensorSet&, const StateT<LinScalar>&, const StateT<LinScalar>&);

}  // namespace moto
