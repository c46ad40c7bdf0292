// Disturbance kinds and the augmented pair (docs/observer.md sec. 11). See augmentation.hpp.
#include "moto/estimator/observer/augmentation.hpp"
#include "moto/estimator/observer/resistance_prior.hpp"

#include <cmath>
#include <stdexcept>

#include "moto/estimator/dynamics/algorithms.hpp"
#include "moto/estimator/dynamics/model.hpp"
#include "moto/estimator/dynamics/spd_solve.hpp"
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

/// Force state F_kx and weight of each share of a unit resistance: one tyre, or both split as the
/// static loads of eq. (10).
struct Share {
  int j;
  double w;
};
int resistance_shares(const VehicleParams& p, Disturbance k, Share out[2]) {
  if (k == Disturbance::resistance_front || k == Disturbance::resistance_rear) {
    out[0] = {k == Disturbance::resistance_front ? ix::F_fx : ix::F_rx, 1.0};
    return 1;
  }
  const StaticLoads loads = static_loads(p);
  const double wf = loads.F_fz / (loads.F_fz + loads.F_rz), wr = 1.0 - wf;
  out[0] = {ix::F_fx, wf};
  out[1] = {ix::F_rx, wr};
  return 2;
}

/// State column of a unit resistance d = 1 N at the tyre of F_x state j (F_fx or F_rx): the
/// rolling-resistance-like moment -R_k d on wheel k about its axle, reaction on the ground
/// (docs/model.md sec. 8.6, rolling resistance): M^-1 G_M(:, k) (-R_k) on the speed rows, none on
/// the angle and force-rate rows (h is affine in the moment with M, G_M functions of q only).
State resistance_state_column(const Model& m, const Data<double>& d, int j) {
  const int k = j == ix::F_fx ? kFront : kRear;
  State e = State::Zero();
  e.segment<7>(ix::v0) = cholesky_solve(d.L, Vec7<double>(d.G_M.col(k))) * -m.tyre[k].wheel.radius;
  return e;
}

/// The model pass the resistance columns read at X (M's factor and G_M; u does not enter them).
Data<double> resistance_pass(const Model& m, const State& X) {
  Data<double> d;
  h<double>(m, d, X, Input::Zero());
  return d;
}

/// Output column f = dg/dX_dot e of that state column e, exact through the output map at X.
Eigen::VectorXd resistance_output_column(const VehicleParams& p, const ModelConfig& cfg, const SensorSet& set,
                                         const State& X, int j, const State& e) {
  Linearization with, without;
  with.A.setZero();
  with.A.col(j) = e;
  with.B.setZero();
  with.h0.setZero();
  without = with;
  without.A.setZero();
  const OutputLinearization a = outputs_from_linearization(p, cfg, set, X, with);
  const OutputLinearization b = outputs_from_linearization(p, cfg, set, X, without);
  return a.C.col(j) - b.C.col(j);
}

}  // namespace

const char* to_string(Disturbance k) { return info(k).name; }
const char* unit_of(Disturbance k) { return info(k).unit; }
double nominal_scale(Disturbance k) { return info(k).scale; }

bool Augmentation::has_prior() const {
  if (states.empty()) return false;
  for (const DisturbanceSpec& s : states)
    if (!(s.prior_std > 0.0)) return false;
  return true;
}

bool resistance_prior_acts(const VehicleParams& p, const Augmentation& a) {
  // docs/observer.md sec. 11.7: the prior is the total f_r, used only where the file gives none.
  return a.resistance_prior.on() && p.front_wheel.rolling_resistance == 0.0 && p.rear_wheel.rolling_resistance == 0.0;
}

Augmentation prior_as_applied(const VehicleParams& p, Augmentation a) {
  if (!resistance_prior_acts(p, a)) a.resistance_prior = ResistancePrior{};
  return a;
}

VehicleParams with_resistance_prior(const VehicleParams& p, const Augmentation& a) {
  VehicleParams m = p;
  if (!resistance_prior_acts(p, a)) return m;
  // docs/observer.md sec. 11.7: d0 = f_r0 (F_fz + F_rz) split as the static loads is the model's own
  // rolling resistance f_r0 on each wheel (augmentation.hpp, ResistancePrior), in place of the 0 of p.
  m.front_wheel.rolling_resistance = a.resistance_prior.rolling_resistance;
  m.rear_wheel.rolling_resistance = a.resistance_prior.rolling_resistance;
  return m;
}

bool is_resistance(Disturbance k) {
  return k == Disturbance::resistance_front || k == Disturbance::resistance_rear || k == Disturbance::resistance_total;
}
bool is_gyro_bias(Disturbance k) {
  return k == Disturbance::gyro_bias_x || k == Disturbance::gyro_bias_y || k == Disturbance::gyro_bias_z;
}

double resistance_moment(const VehicleParams& p, const Augmentation& a, const Eigen::VectorXd& d) {
  double sum = 0.0;  // [N m]
  for (int i = 0; i < a.size(); ++i) {
    const Disturbance k = a.states[static_cast<std::size_t>(i)].kind;
    if (!is_resistance(k)) continue;
    Share sh[2] = {{ix::F_fx, 0.0}, {ix::F_rx, 0.0}};
    const int n = resistance_shares(p, k, sh);
    for (int s = 0; s < n; ++s)
      sum += d(i) * sh[s].w * (sh[s].j == ix::F_fx ? p.front_wheel.radius : p.rear_wheel.radius);  // R_k of the share's wheel
  }
  return sum;
}

int disturbance_channel(const SensorSet& set, Disturbance k) {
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

namespace {
/// Column e of `kind` from the pass d at X on m (zero for a bias or scale factor).
State state_column_of(const VehicleParams& p, const Model& m, const Data<double>& d, Disturbance kind) {
  if (!is_resistance(kind)) return State::Zero();
  Share sh[2] = {{ix::F_fx, 0.0}, {ix::F_rx, 0.0}};
  const int n = resistance_shares(p, kind, sh);
  State e = sh[0].w * resistance_state_column(m, d, sh[0].j);
  if (n == 2) e += sh[1].w * resistance_state_column(m, d, sh[1].j);
  return e;
}
}  // namespace

Eigen::Matrix<double, ix::n, 1> disturbance_state_column(const VehicleParams& p, const ModelConfig& cfg,
                                                         Disturbance kind, const State& X) {
  if (!is_resistance(kind)) return State::Zero();
  const Model m(p, cfg);
  return state_column_of(p, m, resistance_pass(m, X), kind);
}

Eigen::Matrix<double, ix::n, Eigen::Dynamic> disturbance_state_columns(const VehicleParams& p, const Model& m,
                                                                       const Augmentation& aug, const State& X) {
  Eigen::Matrix<double, ix::n, Eigen::Dynamic> E = Eigen::Matrix<double, ix::n, Eigen::Dynamic>::Zero(ix::n, aug.size());
  bool any = false;
  for (const DisturbanceSpec& s : aug.states) any = any || is_resistance(s.kind);
  if (!any) return E;
  const Data<double> d = resistance_pass(m, X);  // one pass for every column
  for (int i = 0; i < aug.size(); ++i) E.col(i) = state_column_of(p, m, d, aug.states[static_cast<std::size_t>(i)].kind);
  return E;
}

Eigen::VectorXd disturbance_output_column(const VehicleParams& p, const ModelConfig& cfg, const SensorSet& set,
                                          const State& X, Disturbance kind, const Eigen::VectorXd& y) {
  Eigen::VectorXd f = Eigen::VectorXd::Zero(set.size());
  if (is_resistance(kind))  // dg/dX_dot e: g is affine in X_dot, so of the column e itself
    return resistance_output_column(p, cfg, set, X, ix::F_fx, disturbance_state_column(p, cfg, kind, X));
  const int row = disturbance_channel(set, kind);
  if (row < 0)
    throw std::invalid_argument(std::string("augmentation: ") + to_string(kind) + " has no channel in sensor set '" +
                                set.name + "'");
  const bool scale = kind == Disturbance::wheel_scale_front || kind == Disturbance::wheel_scale_rear;
  f(row) = scale ? y(row) : 1.0;  // y = (1 + s) y_i, or y + b
  return f;
}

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
    const State e = disturbance_state_column(p, d.cfg, s.kind, d.X_star);  // docs/observer.md sec. 11, table
    const Eigen::VectorXd f = disturbance_output_column(p, d.cfg, d.sensors, d.X_star, s.kind, d.y_star);
    a.A.block(0, c, n0, 1) = e;
    a.C.col(c) = f;
  }
  return a;
}

}  // namespace moto::obs
