// The Jourdain Kalman model with augmentation states (kalman_augmented_model.hpp; docs/observer.md
// sec. 10.8 and 11).
#include "moto/estimator/observer/kalman_augmented_model.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "exp_discretize.hpp"
#include "sigma_order.hpp"
#include "moto/estimator/dynamics/algorithms.hpp"
#include "moto/estimator/dynamics/h_workspace.hpp"
#include "moto/estimator/dynamics/output_jacobian.hpp"
#include "moto/estimator/linear/discretize.hpp"
#include "moto/estimator/observer/observability_report.hpp"

namespace moto::obs {

/// One evaluation at (x, u): the base model's h, A = dh/dX, B (eq. (40c), exact AD) and the
/// disturbance state columns E (14 x k) with the rate X_dot = h0 + E d they give.
struct AugmentedJourdainKalmanModel::Point {
  Linearization lin;
  Eigen::Matrix<double, ix::n, Eigen::Dynamic> E;
  State Xd;
};

namespace {
bool is_scale(Disturbance k) { return k == Disturbance::wheel_scale_front || k == Disturbance::wheel_scale_rear; }
}  // namespace

AugmentedJourdainKalmanModel::AugmentedJourdainKalmanModel(const VehicleParams& p, const ModelConfig& cfg,
                                                           const SensorSet& set, const DesignWeights& weights,
                                                           const Augmentation& aug, double dt)
    : base_(p, cfg, set, weights, dt), aug_(aug), p_(kalman_vehicle(p, weights)), cfg_(cfg), set_(set) {
  const int k = aug.size(), n = ix::n + k;
  lambda_.resize(k);
  phi_.resize(k);
  qd_.resize(k);
  Q_a_ = Eigen::MatrixXd::Zero(n, n);
  Q_a_.topLeftCorner(ix::n, ix::n) = base_.Q_;
  const double h = base_.dt();
  for (int i = 0; i < k; ++i) {
    const DisturbanceSpec& s = aug.states[static_cast<std::size_t>(i)];
    const std::string who = std::string("augmented Kalman model: ") + to_string(s.kind);
    if (!(s.process_weight > 0.0) || !std::isfinite(s.process_weight))
      throw std::invalid_argument(who + " process_weight must be > 0");
    if (!(s.time_constant >= 0.0) || !std::isfinite(s.time_constant))
      throw std::invalid_argument(who + " time_constant must be >= 0");
    if (!is_resistance(s.kind) && disturbance_channel(set, s.kind) < 0)
      throw std::invalid_argument(who + " has no channel in sensor set '" + set.name + "'");
    if (is_resistance(s.kind) && cfg.load_transfer)  // the resistance's load chain is not modelled
      throw std::invalid_argument(who + " with load transfer is not supported (docs/observer.md sec. 12.1)");
    coupled_ = coupled_ || is_resistance(s.kind);
    const double l = s.time_constant > 0.0 ? -1.0 / s.time_constant : 0.0;  // Gauss-Markov or random walk
    lambda_(i) = l;
    phi_(i) = std::exp(l * h);                                                            // e^{lambda dt}
    qd_(i) = l != 0.0 ? s.process_weight * std::expm1(2.0 * l * h) / (2.0 * l) : s.process_weight * h;  // Van Loan, scalar
    Q_a_(ix::n + i, ix::n + i) = s.process_weight;
  }
}

AugmentedJourdainKalmanModel::Point AugmentedJourdainKalmanModel::evaluate(const Eigen::VectorXd& x,
                                                                          const Eigen::VectorXd& u) const {
  Point pt;
  base_.jacobian_pass(State(x.head<ix::n>()), Input(u), pt.lin, nullptr);  // A, B, h0: eq. (40c)
  pt.E = Eigen::Matrix<double, ix::n, Eigen::Dynamic>::Zero(ix::n, aug_.size());
  pt.Xd = pt.lin.h0;
  if (!coupled_) return pt;
  pt.E = disturbance_state_columns(p_, base_.model_, aug_, State(x.head<ix::n>()));  // e_i(X) of the one definition (augmentation.hpp)
  pt.Xd += pt.E * x.tail(aug_.size());  // X_dot = h(X, u) + E(X) d
  return pt;
}

void AugmentedJourdainKalmanModel::discretize(const Point& pt, const Eigen::VectorXd& x, KalmanLinearization& out,
                                              bool gamma_matrix, Eigen::MatrixXd* Gamma) const {
  const int k = aug_.size(), n = ix::n + k;
  const auto d = x.tail(k);
  out.x_next.resize(n);
  if (!coupled_) {  // exact block decoupling (header): the base model's step, scalar steps for d
    detail::ExpDiscretization e;
    // With the Gamma matrix asked for (sigma points) the vector Gamma h is not formed: x_next is then
    // not the step (propagate_points forms it per point), and Phi, which it does not read, is NaN.
    detail::exp_discretize(pt.lin.A, detail::Mat14(base_.Q_), base_.dt(), gamma_matrix ? nullptr : &pt.lin.h0,
                           !gamma_matrix, e);
    out.x_next.head<ix::n>() = x.head<ix::n>() + e.Gamma_c;
    out.x_next.tail(k) = phi_.cwiseProduct(d);
    out.Phi = Eigen::MatrixXd::Zero(n, n);
    out.Phi.topLeftCorner(ix::n, ix::n) = e.Phi;
    out.Phi.bottomRightCorner(k, k) = phi_.asDiagonal();
    out.Qd = Eigen::MatrixXd::Zero(n, n);
    out.Qd.topLeftCorner(ix::n, ix::n) = e.Qd;
    out.Qd.bottomRightCorner(k, k) = qd_.asDiagonal();
    if (Gamma) {
      *Gamma = Eigen::MatrixXd::Zero(n, n);
      Gamma->topLeftCorner(ix::n, ix::n) = e.Gamma;
    }
    return;
  }
  // Dense path: A_a = [[A, E], [0, diag(lambda)]], a(x) = [h0 + E d; lambda d], exact ZOH of the
  // linearization (x + Gamma_a a, linear::zoh), Phi_a and Qd_a from linear::van_loan (its short
  // step and doubling ladder: accurate on the stiff unbalanced A_a, where the Pade exponential of
  // zoh is off by ~1e-9 in nominal units).
  Eigen::MatrixXd A_a = Eigen::MatrixXd::Zero(n, n);
  A_a.topLeftCorner(ix::n, ix::n) = pt.lin.A;
  A_a.topRightCorner(ix::n, k) = pt.E;
  A_a.bottomRightCorner(k, k) = lambda_.asDiagonal();
  Eigen::MatrixXd c(n, gamma_matrix ? n + 1 : 1);
  c.col(0) << pt.Xd, lambda_.cwiseProduct(d);
  if (gamma_matrix) c.rightCols(n).setIdentity();
  const linear::ZohResult z = linear::zoh(A_a, c, base_.dt());     // Gamma_a [a, (I)]
  linear::VanLoanResult vl = linear::van_loan(A_a, Q_a_, base_.dt());  // Phi_a (doubling ladder) and Qd_a
  out.x_next = x + z.Bd.col(0);
  out.Phi = std::move(vl.Phi);
  out.Qd = std::move(vl.W);
  if (Gamma) *Gamma = z.Bd.rightCols(n);
}

void AugmentedJourdainKalmanModel::add_output_disturbances(const Eigen::VectorXd& d, Eigen::VectorXd& y) const {
  // y + sum f_i d_i over the biases and scale factors, f_i of the one definition at the channel
  // values y (resistances act through X_dot, already in y; the X argument is unused here).
  const Eigen::VectorXd y_base = y;
  for (int i = 0; i < aug_.size(); ++i) {
    const Disturbance kind = aug_.states[static_cast<std::size_t>(i)].kind;
    if (!is_resistance(kind)) y += disturbance_output_column(p_, cfg_, set_, State::Zero(), kind, y_base) * d(i);
  }
}

void AugmentedJourdainKalmanModel::outputs_at(const Point& pt, const Eigen::VectorXd& x, Eigen::VectorXd& y,
                                              Eigen::MatrixXd* C, Eigen::MatrixXd* D) const {
  const int k = aug_.size();
  const State X = x.head<ix::n>();
  Linearization lin = pt.lin;
  lin.h0 = pt.Xd;  // g(X, h + E d): a resistance acts through X_dot
  const OutputLinearization o = outputs_from_linearization(p_, cfg_, set_, X, lin);
  y = o.y0;
  if (D != nullptr) *D = o.D;  // dg/du through X_dot (the disturbances do not change it)
  if (C != nullptr) {
    C->resize(set_.size(), ix::n + k);
    C->leftCols(ix::n) = o.C;
    for (int i = 0; i < k; ++i) {
      const Disturbance kind = aug_.states[static_cast<std::size_t>(i)].kind;
      C->col(ix::n + i) = disturbance_output_column(p_, cfg_, set_, X, kind, o.y0);  // F_i
      if (is_scale(kind)) C->row(disturbance_channel(set_, kind)).head(ix::n) *= 1.0 + x(ix::n + i);  // d(y_i (1 + s))/dX
    }
  }
  add_output_disturbances(x.tail(k), y);
}

void AugmentedJourdainKalmanModel::linearize(const Eigen::VectorXd& x, const Eigen::VectorXd& u,
                                             KalmanLinearization& out) const {
  const Point pt = evaluate(x, u);  // one Jacobian evaluation for f, Phi, Qd and C
  discretize(pt, x, out, false, nullptr);
  Eigen::VectorXd y;
  outputs_at(pt, x, y, &out.C, &out.D);
}

Eigen::VectorXd AugmentedJourdainKalmanModel::propagate(const Eigen::VectorXd& x, const Eigen::VectorXd& u) const {
  KalmanLinearization l;
  discretize(evaluate(x, u), x, l, false, nullptr);
  return l.x_next;
}

KalmanTransition AugmentedJourdainKalmanModel::transition(const Eigen::VectorXd& x, const Eigen::VectorXd& u) const {
  KalmanLinearization l;
  discretize(evaluate(x, u), x, l, false, nullptr);
  return {l.Phi, l.Qd};
}

Eigen::MatrixXd AugmentedJourdainKalmanModel::process_covariance(const Eigen::VectorXd& x,
                                                                 const Eigen::VectorXd& u) const {
  return transition(x, u).Qd;
}

Eigen::VectorXd AugmentedJourdainKalmanModel::measure(const Eigen::VectorXd& x, const Eigen::VectorXd& u) const {
  Eigen::VectorXd y;
  if (coupled_) {
    outputs_at(evaluate(x, u), x, y, nullptr, nullptr);  // E(X) needs the Jacobian at X
    return y;
  }
  y = base_.measure(x.head<ix::n>(), u);
  add_output_disturbances(x.tail(aug_.size()), y);
  return y;
}

KalmanOutput AugmentedJourdainKalmanModel::output(const Eigen::VectorXd& x, const Eigen::VectorXd& u) const {
  KalmanOutput o;
  outputs_at(evaluate(x, u), x, o.y0, &o.C, &o.D);
  return o;
}

void AugmentedJourdainKalmanModel::propagate_points(const Eigen::MatrixXd& X, const Eigen::VectorXd& x,
                                                    const Eigen::VectorXd& u_, Eigen::MatrixXd& Y,
                                                    Eigen::MatrixXd& Qd) const {
  const Input u = u_;
  const int k = aug_.size();
  const Point pt = evaluate(x, u);
  KalmanLinearization l;
  Eigen::MatrixXd Gamma;  // n x n of the mean (header)
  discretize(pt, x, l, true, &Gamma);
  Y.resize(X.rows(), X.cols());
  HWorkspace w;  // one workspace for every point: its stages kept across equal (psi, phi, delta) and speeds
  w.d.want_force_directions = false;  // h only: no G_F, no load-transfer chain (the Jacobian pass has its own)
  Eigen::VectorXd a(ix::n + k);
  for (Eigen::Index c = 0; c < X.cols(); ++c) {
    const Eigen::Index i = detail::sigma_column(c, X.rows(), X.cols());  // pairs sharing stages in a row (sigma_order.hpp)
    const State chi = X.col(i).head<ix::n>();
    const bool centre = (X.col(i) - x).isZero(0.0);  // the mean itself: h(x, u) is lin.h0
    a.head<ix::n>() = centre ? pt.lin.h0 : h(base_.model_, w, chi, u);
    a.head<ix::n>() += pt.E * X.col(i).tail(k);  // + E(x) d_chi
    a.tail(k) = lambda_.cwiseProduct(X.col(i).tail(k));
    Y.col(i) = X.col(i) + Gamma * a;
    if (!coupled_) Y.col(i).tail(k) = phi_.cwiseProduct(X.col(i).tail(k));  // exact scalar steps
  }
  Qd = l.Qd;
}

void AugmentedJourdainKalmanModel::measure_points(const Eigen::MatrixXd& X, const Eigen::VectorXd& u_,
                                                  Eigen::MatrixXd& Z) const {
  const Input u = u_;
  const int k = aug_.size();
  Z.resize(set_.size(), X.cols());
  Eigen::Matrix<double, ix::n, Eigen::Dynamic> E = Eigen::Matrix<double, ix::n, Eigen::Dynamic>::Zero(ix::n, k);
  if (coupled_) E = disturbance_state_columns(p_, base_.model_, aug_, State(X.col(0).head<ix::n>()));  // E of the centre point (header)
  HWorkspace w;  // one workspace for every point: its stages kept across equal (psi, phi, delta) and speeds
  w.d.want_force_directions = false;  // h only: no G_F, no load-transfer chain (the Jacobian pass has its own)
  for (Eigen::Index c = 0; c < X.cols(); ++c) {
    const Eigen::Index i = detail::sigma_column(c, X.rows(), X.cols());  // pairs sharing stages in a row (sigma_order.hpp)
    const State chi = X.col(i).head<ix::n>();
    State Xd = State::Zero();
    if (set_.needs_state_derivative(cfg_) || coupled_) Xd = h(base_.model_, w, chi, u) + E * X.col(i).tail(k);
    Eigen::VectorXd y = output_map<double>(p_, cfg_, set_, chi, Xd);  // = moto::measure with X_dot + E d
    add_output_disturbances(X.col(i).tail(k), y);
    Z.col(i) = y;
  }
}

void AugmentedJourdainKalmanModel::continuous(const Eigen::VectorXd& x, const Eigen::VectorXd& u,
                                              Eigen::MatrixXd& A_a, Eigen::MatrixXd& C_a) const {
  const int k = aug_.size(), n = ix::n + k;
  const Point pt = evaluate(x, u);
  A_a = Eigen::MatrixXd::Zero(n, n);
  A_a.topLeftCorner(ix::n, ix::n) = pt.lin.A;
  for (int i = 0; i < k; ++i)  // e_i even where the sampling needs none (E = 0 without a resistance)
    A_a.block(0, ix::n + i, ix::n, 1) = pt.E.col(i);
  A_a.bottomRightCorner(k, k) = lambda_.asDiagonal();
  Eigen::VectorXd y;
  outputs_at(pt, x, y, &C_a, nullptr);
}

Eigen::VectorXd augmented_prior_scale(const VehicleParams& p, const Augmentation& aug) {
  Eigen::VectorXd s(ix::n + aug.size());
  s.head<ix::n>() = nominal_state_scale(p);
  const bool given = aug.has_prior();  // the file's own prior_std (every state), else the kind's bound (header)
  for (int i = 0; i < aug.size(); ++i) {
    const DisturbanceSpec& d = aug.states[static_cast<std::size_t>(i)];
    s(ix::n + i) = given ? d.prior_std : nominal_scale(d.kind);
  }
  return s;
}

}  // namespace moto::obs
