// Disturbance kinds and the augmented pair (docs/observer.md sec. 11). See augmentation.hpp.
#include "moto/estimator/observer/augmentation.hpp"

#include <cmath>
#include <stdexcept>

#include "moto/estimator/dynamics/model.hpp"
#include "moto/estimator/dynamics/output_jacobian.hpp"

namespace moto::obs {

namespace {

struct KindInfo {
  Disturbance kind;
  const char* name;
  const char* unit;
  double scale;
};
constexpr KindInfo kKinds[] = {
    {Disturbance::resistance_front, "resistance_front", "N", 100.0},
    {Disturbance::resistance_rear, "resistance_rear", "N", 100.0},
    {Disturbance::resistance_total, "resistance_total", "N", 100.0},
    {Disturbance::gyro_bias_x, "gyro_bias_x", "rad/s", 0.01},
    {Disturbance::gyro_bias_y, "gyro_bias_y", "rad/s", 0.01},
    {Disturbance::gyro_bias_z, "gyro_bias_z", "rad/s", 0.01},
    {Disturbance::accel_bias_x, "accel_bias_x", "m/s^2", 0.1},
    {Disturbance::accel_bias_y, "accel_bias_y", "m/s^2", 0.1},
    {Disturbance::accel_bias_z, "accel_bias_z", "m/s^2", 0.1},
    {Disturbance::wheel_scale_front, "wheel_scale_front", "-", 0.01},
    {Disturbance::wheel_scale_rear, "wheel_scale_rear", "-", 0.01},
};

const KindInfo& info(Disturbance k) {
  for (const KindInfo& i : kKinds)
    if (i.kind == k) return i;
  throw std::invalid_argument("unknown disturbance kind");
}

/// Output row of the channel a bias or scale factor acts on, -1 if the set has none.
int channel_row(const SensorSet& set, Disturbance k) {
  auto find = [&](Channel a, Channel b) {
    for (int i = 0; i < set.size(); ++i)
      if (set.channels[static_cast<std::size_t>(i)].channel == a || set.channels[static_cast<std::size_t>(i)].channel == b)
        return i;
    return -1;
  };
  switch (k) {
    case Disturbance::gyro_bias_x: return find(Channel::w_x, Channel::phi_dot);
    case Disturbance::gyro_bias_y: return find(Channel::w_y, Channel::w_y);
    case Disturbance::gyro_bias_z: return find(Channel::w_z, Channel::psi_dot);
    case Disturbance::accel_bias_x: return find(Channel::f_x, Channel::v_x_dot);
    case Disturbance::accel_bias_y: return find(Channel::f_y, Channel::v_y_dot);
    case Disturbance::accel_bias_z: return find(Channel::f_z, Channel::f_z);
    case Disturbance::wheel_scale_front: return find(Channel::wheel_speed_front, Channel::wheel_speed_front);
    case Disturbance::wheel_scale_rear: return find(Channel::wheel_speed_rear, Channel::wheel_speed_rear);
    default: return -1;
  }
}

/// State column e and output column f of a unit resistance force at tyre F_x state j (F_fx or
/// F_rx): -A(:, j) on the speed rows (the force acts where F_j acts, along t, in both profiles at
/// straight running), none on the force-rate rows; f = dg/dX_dot e, exact through the output map.
void resistance_columns(const VehicleParams& p, const ObserverDesign& d, int j, Eigen::VectorXd& e,
                        Eigen::VectorXd& f) {
  e = -d.A.col(j);
  e.segment<4>(ix::F_fx).setZero();
  Linearization with, without;
  with.A.setZero();
  with.A.col(j) = e;
  with.B.setZero();
  with.h0.setZero();
  without = with;
  without.A.setZero();
  const OutputLinearization a = outputs_from_linearization(p, d.cfg, d.sensors, d.X_star, with);
  const OutputLinearization b = outputs_from_linearization(p, d.cfg, d.sensors, d.X_star, without);
  f = a.C.col(j) - b.C.col(j);
}

}  // namespace

const char* to_string(Disturbance k) { return info(k).name; }
const char* unit_of(Disturbance k) { return info(k).unit; }
double nominal_scale(Disturbance k) { return info(k).scale; }

Disturbance parse_disturbance(const std::string& name) {
  std::string all;
  for (const KindInfo& i : kKinds) {
    if (name == i.name) return i.kind;
    all += (all.empty() ? "" : ", ") + std::string(i.name);
  }
  throw std::invalid_argument("disturbance '" + name + "': allowed: " + all);
}

AugmentedModel augment(const VehicleParams& p, const ObserverDesign& d, const Augmentation& aug) {
  const int n0 = ix::n, k = aug.size(), n = n0 + k, m = d.outputs();
  AugmentedModel a;
  a.A = Eigen::MatrixXd::Zero(n, n);
  a.A.topLeftCorner(n0, n0) = d.A;
  a.B = Eigen::MatrixXd::Zero(n, iu::n);
  a.B.topRows(n0) = d.B;
  a.C = Eigen::MatrixXd::Zero(m, n);
  a.C.leftCols(n0) = d.C;
  a.D = d.D;
  a.Q = Eigen::MatrixXd::Zero(n, n);
  a.Q.topLeftCorner(n0, n0) = d.Q;
  a.state_scale.resize(n);
  a.state_scale.head(n0) = nominal_state_scale(p);
  const StaticLoads loads = static_loads(p);
  for (int i = 0; i < k; ++i) {
    const DisturbanceSpec& s = aug.states[static_cast<std::size_t>(i)];
    const int c = n0 + i;
    if (!(s.process_weight > 0.0) || !std::isfinite(s.process_weight))
      throw std::invalid_argument(std::string("augmentation: ") + to_string(s.kind) + " process_weight must be > 0");
    if (!(s.time_constant >= 0.0) || !std::isfinite(s.time_constant))
      throw std::invalid_argument(std::string("augmentation: ") + to_string(s.kind) + " time_constant must be >= 0");
    a.A(c, c) = s.time_constant > 0.0 ? -1.0 / s.time_constant : 0.0;  // Gauss-Markov or random walk
    a.Q(c, c) = s.process_weight;
    a.state_scale(c) = nominal_scale(s.kind);
    Eigen::VectorXd e = Eigen::VectorXd::Zero(n0), f = Eigen::VectorXd::Zero(m);
    if (s.kind == Disturbance::resistance_front || s.kind == Disturbance::resistance_rear) {
      resistance_columns(p, d, s.kind == Disturbance::resistance_front ? ix::F_fx : ix::F_rx, e, f);
    } else if (s.kind == Disturbance::resistance_total) {  // split as the static loads, eq. (10)
      Eigen::VectorXd ef, ff, er, fr;
      resistance_columns(p, d, ix::F_fx, ef, ff);
      resistance_columns(p, d, ix::F_rx, er, fr);
      const double wf = loads.F_fz / (loads.F_fz + loads.F_rz), wr = 1.0 - wf;
      e = wf * ef + wr * er;
      f = wf * ff + wr * fr;
    } else {
      const int row = channel_row(d.sensors, s.kind);
      if (row < 0)
        throw std::invalid_argument(std::string("augmentation: ") + to_string(s.kind) + " has no channel in sensor set '" +
                                    d.sensors.name + "'");
      const bool scale = s.kind == Disturbance::wheel_scale_front || s.kind == Disturbance::wheel_scale_rear;
      f(row) = scale ? d.y_star(row) : 1.0;  // y = (1 + s) y* linearized, or y + b
    }
    a.A.block(0, c, n0, 1) = e;
    a.C.col(c) = f;
  }
  return a;
}

}  // namespace moto::obs
