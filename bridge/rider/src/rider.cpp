#include "moto/estimator/units.hpp"
#include "moto/rider/rider.hpp"

#include "moto/estimator/equilibrium.hpp"
#include "moto/estimator/linear/care.hpp"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

namespace moto::rider {

namespace {

// X indices of the lateral design states 0..8 (ilat order); e_y and its integral are appended.
constexpr int kLatFromX[9] = {ix::psi, ix::phi, ix::delta, ix::v_y, ix::psi_dot, ix::phi_dot, ix::delta_dot, ix::F_fy,
                              ix::F_ry};

// A sample index is taken as reached when t f_s is within this fraction of a period below it, so that
// t_k = k * dt computed with round-off (k up to ~1e6) never falls into the previous sample.
constexpr double kSampleSlack = 1e-6;

void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("moto::rider: " + what);
}

void check_options(const RiderOptions& o) {
  auto pos = [](double x) { return std::isfinite(x) && x > 0.0; };
  require(pos(o.sample_rate), "sample_rate must be > 0 Hz");
  require(pos(o.speed_bandwidth), "speed_bandwidth must be > 0 rad/s");
  require(std::isfinite(o.speed_integral_ratio) && o.speed_integral_ratio >= 0.0, "speed_integral_ratio must be >= 0");
  require(std::isfinite(o.speed_integral_start), "speed_integral_start must be finite");
  require(pos(o.drive_torque_limit) && pos(o.brake_torque_limit), "torque limits must be > 0 N m");
  require(pos(o.lateral_error_scale) && pos(o.heading_error_scale) && pos(o.roll_error_scale) &&
              pos(o.lateral_integral_scale) && pos(o.steer_torque_scale),
          "LQR scales must be > 0");
  require(pos(o.steer_torque_limit), "steer_torque_limit must be > 0 N m");
  require(std::isfinite(o.preview_time) && o.preview_time >= 0.0, "preview_time must be >= 0 s");
  require(pos(o.schedule_step), "schedule_step must be > 0 m/s");
  // The grid's linearizations need the straight-running equilibrium (docs/model.md sec. 11), defined on this range.
  const double slack = 1e-9;
  require(o.schedule_min_speed >= kMinEquilibriumSpeed - slack && o.schedule_max_speed <= kMaxEquilibriumSpeed + slack &&
              o.schedule_min_speed < o.schedule_max_speed,
          "schedule speeds must satisfy 10 km/h <= min < max <= 250 km/h");
}

ModelConfig body_config(ModelConfig c) {
  c.formulation = Formulation::body;  // heading-invariant: the lateral reduction below needs it
  return c;
}

/// The LQR design and steady turn of lateral model m at speed V [m/s] with the Bryson weights Q (11 x 11)
/// and R (1 x 1) (bryson_weights).
SteeringDesign solve_design(const LateralModel& m, const Eigen::MatrixXd& Q, const Eigen::MatrixXd& R, double V) {
  SteeringDesign d;
  d.speed = V;
  const linear::RiccatiResult res = linear::solve_care_control(m.A, m.B, Q, R);
  d.K = res.G;
  d.closed_loop_eigenvalues = res.closed_loop_eigenvalues;
  d.riccati_residual = res.residual;

  // Steady turn of the linear model at unit path curvature: rows phi..F_ry of A z + B tau = 0
  // (they do not involve the heading) and psi_dot = V kappa; unknowns z = (phi..F_ry), tau.
  Eigen::Matrix<double, 9, 9> M = Eigen::Matrix<double, 9, 9>::Zero();
  Eigen::Matrix<double, 9, 1> rhs = Eigen::Matrix<double, 9, 1>::Zero();
  for (int i = 0; i < 8; ++i) {
    for (int j = 0; j < 8; ++j) M(i, j) = m.A(1 + i, 1 + j);
    M(i, 8) = m.B(1 + i);
  }
  M(8, ilat::psi_dot - 1) = 1.0;
  rhs(8) = V;
  const Eigen::Matrix<double, 9, 1> w = M.fullPivLu().solve(rhs);
  d.x_per_kappa.setZero();
  for (int i = 0; i < 8; ++i) d.x_per_kappa(1 + i) = w(i);
  // Path-frame steady state: e_y' = V e_psi + v_y = 0, i.e. the heading lags the path by the sideslip.
  d.x_per_kappa(ilat::e_psi) = -w(ilat::v_y - 1) / V;
  d.tau_per_kappa = w(8);
  return d;
}

/// The Bryson weights of the steering LQR (docs/rider.md): each state's cost is 1 at its acceptable
/// excursion, the torque's at its scale. Q: 11 x 11, R: 1 x 1.
struct Weights {
  Eigen::MatrixXd Q, R;
};
Weights bryson_weights(const RiderOptions& o) {
  Weights w{Eigen::MatrixXd::Zero(ilat::n, ilat::n), Eigen::MatrixXd(1, 1)};
  w.Q(ilat::e_psi, ilat::e_psi) = 1.0 / (o.heading_error_scale * o.heading_error_scale);
  w.Q(ilat::phi, ilat::phi) = 1.0 / (o.roll_error_scale * o.roll_error_scale);
  w.Q(ilat::e_y, ilat::e_y) = 1.0 / (o.lateral_error_scale * o.lateral_error_scale);
  w.Q(ilat::int_e_y, ilat::int_e_y) = 1.0 / (o.lateral_integral_scale * o.lateral_integral_scale);
  w.R(0, 0) = 1.0 / (o.steer_torque_scale * o.steer_torque_scale);
  return w;
}

/// The lateral models of the schedule's grid (10..250 km/h every schedule_step by default; the last
/// point is schedule_max_speed), in grid order; checks opt first (throws std::invalid_argument).
std::vector<LateralModel> grid_models(const VehicleParams& p, const ModelConfig& design_cfg, const RiderOptions& opt) {
  check_options(opt);
  const ModelConfig cfg = body_config(design_cfg);
  const double span = opt.schedule_max_speed - opt.schedule_min_speed;
  const int n = std::max(1, static_cast<int>(std::ceil(span / opt.schedule_step - 1e-9))) + 1;
  std::vector<LateralModel> models;
  for (int i = 0; i < n; ++i) {
    const double V = (i == n - 1) ? opt.schedule_max_speed : opt.schedule_min_speed + i * opt.schedule_step;
    models.push_back(lateral_model(p, cfg, V));
  }
  return models;
}

/// The schedule's designs, one per grid model (solve_design).
std::vector<SteeringDesign> design_grid(const std::vector<LateralModel>& models, const Weights& w) {
  std::vector<SteeringDesign> grid;
  for (const LateralModel& m : models) grid.push_back(solve_design(m, w.Q, w.R, m.speed));
  return grid;
}

}  // namespace

std::shared_ptr<const SteeringSchedule> ScheduleCache::get(const VehicleParams& p, const ModelConfig& design_cfg,
                                                           const RiderOptions& opt) {
  const std::vector<LateralModel> models = grid_models(p, design_cfg, opt);
  const Weights w = bryson_weights(opt);
  // The key: every input of design_grid, as bit patterns (exact: no two doubles that differ share one).
  std::vector<std::uint64_t> key;
  key.reserve(models.size() * (1 + ilat::n * ilat::n + ilat::n) + ilat::n * ilat::n + 1);
  auto put = [&key](double x) {
    std::uint64_t b = 0;
    std::memcpy(&b, &x, sizeof b);
    key.push_back(b);
  };
  for (const LateralModel& m : models) {
    put(m.speed);
    for (int j = 0; j < ilat::n; ++j)
      for (int i = 0; i < ilat::n; ++i) put(m.A(i, j));
    for (int i = 0; i < ilat::n; ++i) put(m.B(i));
  }
  for (int j = 0; j < ilat::n; ++j)
    for (int i = 0; i < ilat::n; ++i) put(w.Q(i, j));
  put(w.R(0, 0));
  {
    std::lock_guard<std::mutex> lock(mutex_);
    const auto it = schedules_.find(key);
    if (it != schedules_.end()) {
      ++hits_;
      return it->second;
    }
  }
  // Designed outside the lock (a CARE failure throws before anything is stored). Two threads missing
  // the same key design the same schedule; the first stored is the one both get.
  std::shared_ptr<const SteeringSchedule> made(new SteeringSchedule(design_grid(models, w)));
  std::lock_guard<std::mutex> lock(mutex_);
  return schedules_.emplace(std::move(key), std::move(made)).first->second;
}

std::size_t ScheduleCache::size() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return schedules_.size();
}

long ScheduleCache::hits() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return hits_;
}

LateralModel lateral_model(const VehicleParams& p, const ModelConfig& design_cfg, double V) {
  const ModelConfig cfg = body_config(design_cfg);
  const Equilibrium eq = straight_running_equilibrium(p, cfg, V);
  const Linearization L = linearize(p, cfg, eq.X, eq.u);
  LateralModel m;
  m.speed = V;
  m.A.setZero();
  m.B.setZero();
  for (int i = 0; i < 9; ++i) {
    m.B(i) = L.B(kLatFromX[i], iu::tau);
    for (int j = 0; j < 9; ++j) m.A(i, j) = L.A(kLatFromX[i], kLatFromX[j]);
  }
  m.A(ilat::e_y, ilat::e_psi) = V;  // y' = sin(psi) v_x + cos(psi) v_y, linearized at psi = 0
  m.A(ilat::e_y, ilat::v_y) = 1.0;
  m.A(ilat::int_e_y, ilat::e_y) = 1.0;
  return m;
}

SteeringSchedule::SteeringSchedule(const VehicleParams& p, const ModelConfig& design_cfg, const RiderOptions& opt)
    : grid_(design_grid(grid_models(p, design_cfg, opt), bryson_weights(opt))) {}

SteeringDesign SteeringSchedule::at(double v) const {
  if (v <= grid_.front().speed) return grid_.front();
  if (v >= grid_.back().speed) return grid_.back();
  const auto hi = std::upper_bound(grid_.begin(), grid_.end(), v,
                                   [](double s, const SteeringDesign& d) { return s < d.speed; });
  const SteeringDesign& b = *hi;
  const SteeringDesign& a = *(hi - 1);
  const double w = (v - a.speed) / (b.speed - a.speed);
  SteeringDesign d = (w < 0.5) ? a : b;
  d.speed = v;
  d.K = (1.0 - w) * a.K + w * b.K;
  d.x_per_kappa = (1.0 - w) * a.x_per_kappa + w * b.x_per_kappa;
  d.tau_per_kappa = (1.0 - w) * a.tau_per_kappa + w * b.tau_per_kappa;
  return d;
}

Eigen::Vector2d body_speeds(const FullState& Z, Formulation f) {
  if (f == Formulation::body) return Eigen::Vector2d(Z(ix::v_x), Z(ix::v_y));
  const double c = std::cos(Z(ix::psi)), s = std::sin(Z(ix::psi));
  // inertial: X holds x_dot, y_dot (docs/model.md sec. 2); rotate into V axes.
  return Eigen::Vector2d(c * Z(ix::v_x) + s * Z(ix::v_y), -s * Z(ix::v_x) + c * Z(ix::v_y));
}

double drive_feed_forward(const VehicleParams& p, const ModelConfig& design_cfg, double speed) {
  return straight_running_equilibrium(p, body_config(design_cfg), speed).u(iu::tau_D);
}

Rider::Rider(const VehicleParams& p, const ModelConfig& design_cfg, RiderTarget target, const RiderOptions& opt,
             ScheduleCache* cache)
    : opt_(opt), target_(std::move(target)) {
  check_options(opt_);
  require(target_.path != nullptr, "target path is null");
  require(target_.speed >= kMinEquilibriumSpeed && target_.speed <= kMaxEquilibriumSpeed,
          "target speed " + std::to_string(units::mps_to_kph(target_.speed)) + " km/h outside " +
              std::to_string(std::lround(units::mps_to_kph(kMinEquilibriumSpeed))) + ".." +
              std::to_string(std::lround(units::mps_to_kph(kMaxEquilibriumSpeed))) + " km/h");
  schedule_ = cache ? cache->get(p, design_cfg, opt_) : std::make_shared<const SteeringSchedule>(p, design_cfg, opt_);
  dt_ = 1.0 / opt_.sample_rate;
  // Feed-forward: the drive torque that holds v_ref on a straight (docs/model.md sec. 11).
  tau_D_ff_ = drive_feed_forward(p, design_cfg, target_.speed);
  // Longitudinal plant for the PI: v_x' = tau_D / (m_eff R_r), m_eff including the wheels' spin
  // inertias reflected to the road (J/R^2). Kp puts the crossover at speed_bandwidth.
  const double Rr = p.rear_wheel.radius, Rf = p.front_wheel.radius;
  const double m_eff = p.total_mass() + p.front_wheel.body.I_Bcm_B(1, 1) / (Rf * Rf) +
                       p.rear_wheel.body.I_Bcm_B(1, 1) / (Rr * Rr);
  kp_ = m_eff * Rr * opt_.speed_bandwidth;
  ki_ = kp_ * opt_.speed_bandwidth * opt_.speed_integral_ratio;
  // Prefilter pole Ki/Kp [1/s] (exact discretization in operator()); without integral action there
  // is no zero to cancel: an infinitely fast prefilter, i.e. none.
  prefilter_rate_ = ki_ > 0.0 ? ki_ / kp_ : std::numeric_limits<double>::infinity();
  reset();
}

void Rider::reset() {
  started_ = false;
  k_last_ = 0;
  station_ = 0.0;
  int_e_y_ = 0.0;
  int_speed_ = opt_.speed_integral_start;
  rate_int_e_y_ = 0.0;
  rate_int_speed_ = 0.0;
  v_ref_ = target_.speed;
  u_held_.setZero();
  diag_ = RiderDiagnostics{};
}

namespace {
/// The steering design's state (ilat order) from the path errors, the true state Z and the body
/// lateral speed v_y [m/s]; int_e_y [m s] is the rider's integral of the lateral error.
LatVector lateral_state(const PathError& pe, const FullState& Z, double v_y, double int_e_y) {
  LatVector x;
  x(ilat::e_psi) = pe.heading;
  x(ilat::phi) = Z(ix::phi);
  x(ilat::delta) = Z(ix::delta);
  x(ilat::v_y) = v_y;
  x(ilat::psi_dot) = Z(ix::psi_dot);
  x(ilat::phi_dot) = Z(ix::phi_dot);
  x(ilat::delta_dot) = Z(ix::delta_dot);
  x(ilat::F_fy) = Z(ix::F_fy);
  x(ilat::F_ry) = Z(ix::F_ry);
  x(ilat::e_y) = pe.lateral;
  x(ilat::int_e_y) = int_e_y;
  return x;
}
}  // namespace

Input Rider::operator()(double t, const FullState& Z) {
  const long k = static_cast<long>(std::floor(t * opt_.sample_rate + kSampleSlack));
  if (started_) {
    if (k == k_last_) return u_held_;
    if (k < k_last_)
      throw std::logic_error("moto::rider::Rider: time went back from sample " + std::to_string(k_last_) + " to " +
                             std::to_string(k) + "; call reset() before a new run");
  }
  const Eigen::Vector2d vb = body_speeds(Z, opt_.state_formulation);
  const double vx = vb.x();
  const Path& path = *target_.path;

  // --- advance the internal states over the samples since the last one (normally exactly one; a
  // plant that skipped samples held the last u for n periods, and the integrals see that) ---
  if (started_) {
    const double elapsed = static_cast<double>(k - k_last_) * dt_;
    int_e_y_ += rate_int_e_y_ * elapsed;
    int_speed_ += rate_int_speed_ * elapsed;
    v_ref_ += (target_.speed - v_ref_) * (1.0 - std::exp(-prefilter_rate_ * elapsed));
  } else {
    // Prefilter starts at the measured speed, so a run started at its target speed has no transient.
    v_ref_ = vx;
  }

  // --- path errors and preview ---
  const double guess = started_ ? station_ : path.initial_station(Z(ifull::x), Z(ifull::y));
  const PathError pe = project(path, Z(ifull::x), Z(ifull::y), Z(ix::psi), guess);
  station_ = pe.point.station;
  const double look = std::max(vx, 0.0) * opt_.preview_time;
  const double kappa_p = evaluate(path, station_ahead(pe.point, look)).curvature;

  // --- steering: tau = tau_ff - K (x - x_ref), all at the current speed ---
  const SteeringDesign d = schedule_->at(vx);
  const LatVector x = lateral_state(pe, Z, vb.y(), int_e_y_);
  const LatVector x_ref = kappa_p * d.x_per_kappa;  // e_y and its integral: reference 0
  const double tau_unsat = kappa_p * d.tau_per_kappa - d.K.dot(x - x_ref);
  const double tau = std::clamp(tau_unsat, -opt_.steer_torque_limit, opt_.steer_torque_limit);
  const bool steer_sat = tau != tau_unsat;
  // Conditional integration: hold the integral while saturated if integrating would push further out.
  const double dtau_int = -d.K(ilat::int_e_y) * pe.lateral;  // sign of the integral's effect on tau
  rate_int_e_y_ = (!steer_sat || (dtau_int * (tau_unsat - tau) < 0.0)) ? pe.lateral : 0.0;

  // --- speed: PI with feed-forward; negative demand -> rear brake magnitude ---
  // The reference v_ref_ is prefiltered by 1/(1 + s Kp/Ki), which cancels the PI zero (2-DOF): a
  // change of target speed is followed with the critically damped double pole, no overshoot.
  const double e_v = v_ref_ - vx;
  const double demand_unsat = tau_D_ff_ + kp_ * e_v + int_speed_;
  const double demand = std::clamp(demand_unsat, -opt_.brake_torque_limit, opt_.drive_torque_limit);
  const bool drive_sat = demand != demand_unsat;
  rate_int_speed_ = (!drive_sat || (e_v * (demand_unsat - demand) < 0.0)) ? ki_ * e_v : 0.0;

  Input u = Input::Zero();
  u(iu::tau) = tau;
  u(iu::tau_D) = std::max(demand, 0.0);
  u(iu::tau_Bf) = 0.0;
  u(iu::tau_Br) = std::max(-demand, 0.0);

  diag_.t = t;
  diag_.path = pe;
  diag_.preview_curvature = kappa_p;
  diag_.roll_reference = x_ref(ilat::phi);
  diag_.speed_reference = v_ref_;
  diag_.speed_error = e_v;
  diag_.steer_unsaturated = tau_unsat;
  diag_.drive_demand = demand;
  diag_.steer_saturated = steer_sat;
  diag_.drive_saturated = drive_sat;

  started_ = true;
  k_last_ = k;
  u_held_ = u;
  return u;
}

InputPolicy as_policy(std::shared_ptr<Rider> rider) {
  if (!rider) throw std::invalid_argument("moto::rider::as_policy: null rider");
  return [rider](double t, const FullState& Z) { return (*rider)(t, Z); };
}

}  // namespace moto::rider
