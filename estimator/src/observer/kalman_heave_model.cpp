// The Jourdain Kalman model with the suspension's heave mode (kalman_heave_model.hpp; docs/observer.md
// sec. 12.4).
#include "moto/estimator/observer/kalman_heave_model.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "sigma_order.hpp"
#include "moto/estimator/dynamics/h_workspace.hpp"
#include "moto/estimator/dynamics/model_data.hpp"
#include "moto/estimator/dynamics/output_jacobian.hpp"
#include "moto/estimator/linear/discretize.hpp"

namespace moto::obs {

void validate(const HeaveMode& h) {
  const auto positive = [](double v, const char* what) {
    if (!(v > 0.0) || !std::isfinite(v))
      throw std::invalid_argument(std::string("heave mode: ") + what + " must be finite and > 0 (docs/observer.md sec. 12.4)");
  };
  positive(h.omega, "omega");
  positive(h.zeta, "zeta");
  positive(h.s_0, "s_0");
  positive(h.q_s, "q_s");
  positive(h.q_s_dot, "q_s_dot");
}

HeaveKalmanModel::HeaveKalmanModel(const VehicleParams& p, const ModelConfig& cfg, const SensorSet& set,
                                   const DesignWeights& weights, double dt)
    : base_(p, cfg, set, weights, dt), mode_(weights.heave) {
  if (!mode_.on) throw std::invalid_argument("HeaveKalmanModel: the weights have no heave mode");
  validate(mode_);
  weight_ = base_.model_.loads.m * base_.p_.g;  // m g of eq. (10), the filters' vehicle
  for (int i = 0; i < set.size(); ++i) {
    const Channel ch = set.channels[static_cast<std::size_t>(i)].channel;
    if (ch == Channel::f_x) rows_[0] = i;
    if (ch == Channel::f_y) rows_[1] = i;
    if (ch == Channel::f_z) rows_[2] = i;
  }
  // z' = F z + b a: Phi_z and gamma from the exact ZOH of (F, b), Qd_z by Van Loan (constant).
  const double w = mode_.omega, zeta = mode_.zeta;
  Eigen::MatrixXd F(2, 2), b(2, 1), Qc = Eigen::MatrixXd::Zero(2, 2);
  F << 0.0, 1.0, -w * w, -2.0 * zeta * w;
  b << 0.0, 1.0;
  Qc(0, 0) = mode_.q_s;
  Qc(1, 1) = mode_.q_s_dot;
  const linear::ZohResult z = linear::zoh(F, b, base_.dt());
  Phi_z_ = z.Ad;
  gamma_ = z.Bd.col(0);
  Qd_z_ = linear::van_loan(F, Qc, base_.dt()).W;
}

Eigen::Vector2d HeaveKalmanModel::heave_step(const Eigen::Vector2d& z, double n) const {
  return Phi_z_ * z + gamma_ * (mode_.omega * mode_.omega * mode_.s_0 * (n - 1.0));  // header: forcing held at n
}

namespace {
/// dn/dX of heave_load_factor (1 x 14): phi, F_fy, F_ry only.
Eigen::Matrix<double, 1, ix::n> load_factor_row(const State& X, double weight) {
  Eigen::Matrix<double, 1, ix::n> r = Eigen::Matrix<double, 1, ix::n>::Zero();
  const double F_y = X(ix::F_fy) + X(ix::F_ry), c = std::cos(X(ix::phi)), s = std::sin(X(ix::phi));
  r(ix::phi) = -s - F_y * c / weight;
  r(ix::F_fy) = r(ix::F_ry) = -s / weight;
  return r;
}
}  // namespace

Eigen::VectorXd HeaveKalmanModel::propagate(const Eigen::VectorXd& x, const Eigen::VectorXd& u) const {
  const State X = x.head<ix::n>();
  Eigen::VectorXd out(kStates);
  out.head<ix::n>() = base_.propagate(X, u);
  out.tail<2>() = heave_step(x.tail<2>(), heave_load_factor<double>(X, weight_));
  return out;
}

KalmanTransition HeaveKalmanModel::transition(const Eigen::VectorXd& x, const Eigen::VectorXd& u) const {
  const State X = x.head<ix::n>();
  const KalmanTransition b = base_.transition(X, u);
  KalmanTransition t{Eigen::MatrixXd::Zero(kStates, kStates), Eigen::MatrixXd::Zero(kStates, kStates)};
  t.Phi.topLeftCorner<ix::n, ix::n>() = b.Phi;
  t.Phi.bottomRightCorner<2, 2>() = Phi_z_;
  t.Phi.bottomLeftCorner<2, ix::n>() =
      gamma_ * (mode_.omega * mode_.omega * mode_.s_0) * load_factor_row(X, weight_);  // d z_{k+1} / dX
  t.Qd.topLeftCorner<ix::n, ix::n>() = b.Qd;
  t.Qd.bottomRightCorner<2, 2>() = Qd_z_;
  return t;
}

Eigen::MatrixXd HeaveKalmanModel::process_covariance(const Eigen::VectorXd& x, const Eigen::VectorXd& u) const {
  return transition(x, u).Qd;
}

void HeaveKalmanModel::add_heave_outputs(const State& X, const State& Xd, double s, double s_dot,
                                         Eigen::VectorXd& y) const {
  const Mat3<double> M = imu_heave_directions<double>(base_.p_, base_.cfg_, base_.set_, X, Xd);
  const double s_dd = heave_acceleration<double>(mode_, s, s_dot, heave_load_factor<double>(X, weight_));
  const Eigen::Vector3d df = -(M.col(0) * s + M.col(1) * s_dot + M.col(2) * s_dd);  // sensor axes [m/s^2]
  for (int a = 0; a < 3; ++a)
    if (rows_[a] >= 0) y(rows_[a]) += df(a);
}

void HeaveKalmanModel::add_heave_jacobian(const State& X, const Linearization& lin, double s, double s_dot,
                                          Eigen::MatrixXd& C, Eigen::MatrixXd& D, Eigen::VectorXd* y) const {
  StateT<LinScalar> Xs, Xds;
  seed_state_and_rate(X, lin, base_.set_.needs_state_derivative(base_.cfg_), Xs, Xds);
  const Mat3<LinScalar> M = imu_heave_directions<LinScalar>(base_.p_, base_.cfg_, base_.set_, Xs, Xds);
  const LinScalar s_dd = heave_acceleration<LinScalar>(mode_, LinScalar(s), LinScalar(s_dot),
                                                       heave_load_factor<LinScalar>(Xs, weight_));
  const double w = mode_.omega;
  for (int a = 0; a < 3; ++a) {
    const int r = rows_[a];
    if (r < 0) continue;
    const LinScalar df = -(M(a, 0) * s + M(a, 1) * s_dot + M(a, 2) * s_dd);  // sensor axis a [m/s^2]
    if (y != nullptr) (*y)(r) += df.v;
    for (int c = 0; c < ix::n; ++c) C(r, c) += df.d[c];
    for (int c = 0; c < iu::n; ++c) D(r, c) += df.d[ix::n + c];
    C(r, ix::n) = -(M(a, 0).v - w * w * M(a, 2).v);                       // d/ds, s'' = ... - omega^2 s
    C(r, ix::n + 1) = -(M(a, 1).v - 2.0 * mode_.zeta * w * M(a, 2).v);  // d/ds', s'' = -2 zeta omega s' ...
  }
}

Eigen::VectorXd HeaveKalmanModel::measure(const Eigen::VectorXd& x, const Eigen::VectorXd& u) const {
  const State X = x.head<ix::n>();
  HWorkspace w;
  w.d.want_force_directions = false;  // h only: no G_F, no load-transfer chain (the Jacobian pass has its own)
  State Xd;
  Eigen::VectorXd y = base_.measure_on(w, X, Input(u), Xd);
  add_heave_outputs(X, Xd, x(ix::n), x(ix::n + 1), y);
  return y;
}

KalmanOutput HeaveKalmanModel::output(const Eigen::VectorXd& x, const Eigen::VectorXd& u) const {
  const State X = x.head<ix::n>();
  Linearization lin;
  OutputLinearization o;
  base_.jacobian_pass(X, Input(u), lin, &o);
  KalmanOutput out{o.y0, Eigen::MatrixXd::Zero(outputs(), kStates), o.D};
  out.C.leftCols<ix::n>() = o.C;
  add_heave_jacobian(X, lin, x(ix::n), x(ix::n + 1), out.C, out.D, &out.y0);
  return out;
}

void HeaveKalmanModel::linearize(const Eigen::VectorXd& x, const Eigen::VectorXd& u, KalmanLinearization& out) const {
  thread_local KalmanLinearization b;  // the base's 14-state part, reused (no allocation once sized)
  Linearization lin;
  const State X = x.head<ix::n>();
  base_.linearize_at(X, Input(u), b, lin);
  const Eigen::Index m = outputs();
  out.x_next.resize(kStates);
  out.x_next.head<ix::n>() = b.x_next;
  out.x_next.tail<2>() = heave_step(x.tail<2>(), heave_load_factor<double>(X, weight_));
  out.Phi.setZero(kStates, kStates);
  out.Phi.topLeftCorner<ix::n, ix::n>() = b.Phi;
  out.Phi.bottomRightCorner<2, 2>() = Phi_z_;
  out.Phi.bottomLeftCorner<2, ix::n>() = gamma_ * (mode_.omega * mode_.omega * mode_.s_0) * load_factor_row(X, weight_);
  out.Qd.setZero(kStates, kStates);
  out.Qd.topLeftCorner<ix::n, ix::n>() = b.Qd;
  out.Qd.bottomRightCorner<2, 2>() = Qd_z_;
  out.C.setZero(m, kStates);
  out.C.leftCols<ix::n>() = b.C;
  out.D = b.D;
  add_heave_jacobian(X, lin, x(ix::n), x(ix::n + 1), out.C, out.D, nullptr);
}

void HeaveKalmanModel::propagate_points(const Eigen::MatrixXd& X, const Eigen::VectorXd& x, const Eigen::VectorXd& u,
                                        Eigen::MatrixXd& Y, Eigen::MatrixXd& Qd) const {
  thread_local Eigen::MatrixXd Qd_X;  // 14 x 14, reused
  Y.resize(X.rows(), X.cols());
  base_.propagate_points_at(X, x, Input(u), Y, Qd_X);  // the states' rows, in the 16-state sigma order
  for (Eigen::Index i = 0; i < X.cols(); ++i)
    Y.col(i).tail<2>() = heave_step(X.col(i).tail<2>(), heave_load_factor<double>(State(X.col(i).head<ix::n>()), weight_));
  Qd.setZero(kStates, kStates);
  Qd.topLeftCorner<ix::n, ix::n>() = Qd_X;
  Qd.bottomRightCorner<2, 2>() = Qd_z_;
}

void HeaveKalmanModel::measure_points(const Eigen::MatrixXd& X, const Eigen::VectorXd& u, Eigen::MatrixXd& Z) const {
  const Input uu = u;
  Z.resize(outputs(), X.cols());
  HWorkspace w;  // one workspace for every point: its stages kept across equal (psi, phi, delta) and speeds
  w.d.want_force_directions = false;  // h only: no G_F, no load-transfer chain (the Jacobian pass has its own)
  for (Eigen::Index c = 0; c < X.cols(); ++c) {
    const Eigen::Index i = detail::sigma_column(c, X.rows(), X.cols());  // pairs sharing stages in a row (sigma_order.hpp)
    const State chi = X.col(i).head<ix::n>();
    State Xd;
    Eigen::VectorXd y = base_.measure_on(w, chi, uu, Xd);
    add_heave_outputs(chi, Xd, X(ix::n, i), X(ix::n + 1, i), y);
    Z.col(i) = y;
  }
}

Eigen::Vector2d heave_prior_scale(const HeaveMode& h) { return Eigen::Vector2d(0.1 * h.s_0, 0.1 * h.s_0 * h.omega); }

}  // namespace moto::obs
