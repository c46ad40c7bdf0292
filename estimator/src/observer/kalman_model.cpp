// Process and measurement models of the Kalman filters (kalman_model.hpp, docs/observer.md
// section "Kalman filters").
#include "moto/estimator/observer/kalman_model.hpp"

#include <Eigen/Cholesky>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "exp_discretize.hpp"
#include "sigma_order.hpp"
#include "moto/estimator/dynamics/algorithms.hpp"
#include "moto/estimator/dynamics/h_workspace.hpp"
#include "moto/estimator/dynamics/jacobian.hpp"
#include "moto/estimator/dynamics/output_jacobian.hpp"
#include "moto/estimator/linear/discretize.hpp"
#include "moto/estimator/output_map_loads.hpp"

namespace moto::obs {

namespace {
void check_dt(double dt, const char* who) {
  if (!(dt > 0.0) || !std::isfinite(dt)) throw std::invalid_argument(std::string(who) + ": dt must be finite and > 0");
}
void check_shape(const Eigen::MatrixXd& M, Eigen::Index r, Eigen::Index c, const char* name) {
  if (M.rows() != r || M.cols() != c)
    throw std::invalid_argument(std::string("LinearKalmanModel: ") + name + " is " + std::to_string(M.rows()) + " x " +
                                std::to_string(M.cols()) + ", expected " + std::to_string(r) + " x " + std::to_string(c));
}
}  // namespace

Eigen::MatrixXd sampled_measurement_covariance(const Eigen::MatrixXd& R, double dt) {
  check_dt(dt, "sampled_measurement_covariance");
  return R / dt;  // sigma^2 = R f_s: the sample of white noise of density R (docs/observer.md)
}

void KalmanModel::linearize(const Eigen::VectorXd& x, const Eigen::VectorXd& u, KalmanLinearization& out) const {
  out.x_next = propagate(x, u);
  KalmanTransition tr = transition(x, u);
  out.Phi = std::move(tr.Phi);
  out.Qd = std::move(tr.Qd);
  KalmanOutput o = output(x, u);
  out.C = std::move(o.C);
  out.D = std::move(o.D);
}

void KalmanModel::propagate_points(const Eigen::MatrixXd& X, const Eigen::VectorXd& x, const Eigen::VectorXd& u,
                                   Eigen::MatrixXd& Y, Eigen::MatrixXd& Qd) const {
  Y.resize(X.rows(), X.cols());
  for (Eigen::Index i = 0; i < X.cols(); ++i) Y.col(i) = propagate(X.col(i), u);
  Qd = process_covariance(x, u);
}

void KalmanModel::measure_points(const Eigen::MatrixXd& X, const Eigen::VectorXd& u, Eigen::MatrixXd& Z) const {
  Z.resize(outputs(), X.cols());
  for (Eigen::Index i = 0; i < X.cols(); ++i) Z.col(i) = measure(X.col(i), u);
}

// ---------------------------------------------------------------- LinearKalmanModel

LinearKalmanModel::LinearKalmanModel(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& C,
                                     const Eigen::MatrixXd& D, const Eigen::MatrixXd& Q, const Eigen::MatrixXd& R,
                                     double dt)
    : dt_(dt), C_(C), D_(D) {
  check_dt(dt, "LinearKalmanModel");
  const Eigen::Index n = A.rows(), p = B.cols(), m = C.rows();
  check_shape(A, n, n, "A");
  check_shape(B, n, p, "B");
  check_shape(C, m, n, "C");
  check_shape(D, m, p, "D");
  check_shape(Q, n, n, "Q");
  check_shape(R, m, m, "R");
  const linear::DiscreteModel dm = linear::discretize(A, B, Q, dt);  // exact ZOH + Van Loan
  Ad_ = dm.Ad;
  Bd_ = dm.Bd;
  Qd_ = dm.Qd;
  Rd_ = sampled_measurement_covariance(R, dt);
}

Eigen::VectorXd LinearKalmanModel::propagate(const Eigen::VectorXd& x, const Eigen::VectorXd& u) const {
  return Ad_ * x + Bd_ * u;
}
KalmanTransition LinearKalmanModel::transition(const Eigen::VectorXd&, const Eigen::VectorXd&) const {
  return {Ad_, Qd_};
}
Eigen::VectorXd LinearKalmanModel::measure(const Eigen::VectorXd& x, const Eigen::VectorXd& u) const {
  return C_ * x + D_ * u;
}
KalmanOutput LinearKalmanModel::output(const Eigen::VectorXd& x, const Eigen::VectorXd& u) const {
  return {measure(x, u), C_, D_};
}

// ---------------------------------------------------------------- Jourdain model

namespace detail {
Jacobians jacobians(const VehicleParams& p, const ModelConfig& cfg, bool state, const SensorSet* set,
                    const State& X, const Input& u) {
  Jacobians J;
  if (state) J.lin = linearize(p, cfg, X, u);                                // A, B: eq. (40c), exact AD
  if (set != nullptr) J.out = linearize_outputs(p, cfg, *set, X, u);  // C, D of g(X, h(X, u))
  return J;
}
}  // namespace detail

JourdainKalmanModel::JourdainKalmanModel(const VehicleParams& p, const ModelConfig& cfg, const SensorSet& set,
                                         const DesignWeights& weights, double dt)
    : p_(kalman_vehicle(p, weights)), cfg_(cfg), set_(set), dt_(dt > 0.0 ? dt : 1.0 / set.rate_hz), model_(p_, cfg) {
  validate(cfg);
  validate_sensor_set(set);
  check_dt(dt_, "JourdainKalmanModel");
  sigma_min_ = std::min({p.front_wheel.sigma_x, p.front_wheel.sigma_y, p.rear_wheel.sigma_x, p.rear_wheel.sigma_y});
  if (!(sigma_min_ > 0.0)) throw std::invalid_argument("JourdainKalmanModel: relaxation lengths must be > 0");
  Q_ = process_weights(weights);
  Rd_ = sampled_measurement_covariance(measurement_weights(weights, set), dt_);
}

int JourdainKalmanModel::substeps(const Eigen::VectorXd& x) const {
  const double lambda_fast = std::max(std::abs(x(ix::v_x)), cfg_.v_min) / sigma_min_;  // V / sigma [1/s], eq. (9)
  return std::max(1, static_cast<int>(std::ceil(dt_ * lambda_fast / kRk4HLambda - 1e-12)));
}

Eigen::VectorXd JourdainKalmanModel::flow(const Eigen::VectorXd& x, const Eigen::VectorXd& u_) const {
  const Input u = u_;
  const int n = substeps(x);
  const double hs = dt_ / n;
  State X = x;
  Data<double> d;  // workspace of the Model/Data core, reused by the 4 n evaluations below
  d.want_force_directions = false;  // h only: no G_F, no load-transfer chain (the Jacobian pass has its own)
  for (int i = 0; i < n; ++i) {  // classical RK4, u held
    const State k1 = h<double>(model_, d, X, u);
    const State k2 = h<double>(model_, d, State(X + 0.5 * hs * k1), u);
    const State k3 = h<double>(model_, d, State(X + 0.5 * hs * k2), u);
    const State k4 = h<double>(model_, d, State(X + hs * k3), u);
    X += hs / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
  }
  return X;
}

void JourdainKalmanModel::jacobian_pass(const State& x, const Input& u, Linearization& lin,
                                        OutputLinearization* out) const {
  // ~30 kB of fixed-size workspace, one per thread (thread-safe, and not constructed per call: that
  // was ~7k instructions of the ~390k of an EKF step, callgrind); compute_jacobians overwrites it.
  thread_local JacobianData jd;
  compute_jacobians(model_, jd, x, u, lin);                                // A, B, h0: eq. (40c), exact AD
  if (out != nullptr) *out = outputs_from_linearization(p_, cfg_, set_, x, lin);  // y0, C, D of g(X, h(X, u))
}

namespace {
/// Phi (when want_phi), Qd and Gamma c (or the matrix Gamma without c) of A (14 x 14 [1/s]) with Q
/// (n x n) over dt (exp_discretize.hpp).
detail::ExpDiscretization discretize_jacobian(const Eigen::Matrix<double, ix::n, ix::n>& A, const Eigen::MatrixXd& Q,
                                              double dt, const State* c, bool want_phi) {
  detail::ExpDiscretization e;
  detail::exp_discretize(A, detail::Mat14(Q), dt, c, want_phi, e);
  return e;
}
}  // namespace

Eigen::VectorXd JourdainKalmanModel::propagate(const Eigen::VectorXd& x, const Eigen::VectorXd& u) const {
  Linearization lin;
  jacobian_pass(x, u, lin, nullptr);
  const detail::ExpDiscretization e = discretize_jacobian(lin.A, Q_, dt_, &lin.h0, false);
  return x + e.Gamma_c;  // x + Gamma h(x, u): exact ZOH step of the linearization at x (header)
}

KalmanTransition JourdainKalmanModel::transition(const Eigen::VectorXd& x, const Eigen::VectorXd& u) const {
  Linearization lin;
  jacobian_pass(x, u, lin, nullptr);
  const detail::ExpDiscretization e = discretize_jacobian(lin.A, Q_, dt_, &lin.h0, true);
  return {e.Phi, e.Qd};
}

Eigen::MatrixXd JourdainKalmanModel::process_covariance(const Eigen::VectorXd& x, const Eigen::VectorXd& u) const {
  return transition(x, u).Qd;
}

void JourdainKalmanModel::linearize(const Eigen::VectorXd& x, const Eigen::VectorXd& u, KalmanLinearization& out) const {
  Linearization lin;
  linearize_at(State(x), Input(u), out, lin);
}

void JourdainKalmanModel::linearize_at(const State& x, const Input& u, KalmanLinearization& out, Linearization& lin) const {
  OutputLinearization o;
  jacobian_pass(x, u, lin, &o);
  const detail::ExpDiscretization e = discretize_jacobian(lin.A, Q_, dt_, &lin.h0, true);
  out.x_next = x + e.Gamma_c;
  out.Phi = e.Phi;
  out.Qd = e.Qd;
  out.C = o.C;
  out.D = o.D;
}

void JourdainKalmanModel::propagate_points(const Eigen::MatrixXd& X, const Eigen::VectorXd& x, const Eigen::VectorXd& u,
                                           Eigen::MatrixXd& Y, Eigen::MatrixXd& Qd) const {
  Y.resize(X.rows(), X.cols());
  propagate_points_at(X, x, Input(u), Y, Qd);
}

void JourdainKalmanModel::propagate_points_at(const Eigen::MatrixXd& X, const Eigen::VectorXd& x, const Input& u,
                                              Eigen::MatrixXd& Y, Eigen::MatrixXd& Qd) const {
  Linearization lin;
  const State x_X = x.head<ix::n>();
  jacobian_pass(x_X, u, lin, nullptr);
  const detail::ExpDiscretization e = discretize_jacobian(lin.A, Q_, dt_, nullptr, false);  // the UKF reads Gamma and Qd only
  HWorkspace w;  // one workspace for every point: its stages kept across equal (psi, phi, delta) and speeds
  w.d.want_force_directions = false;  // h only: no G_F, no load-transfer chain (the Jacobian pass has its own)
  for (Eigen::Index c = 0; c < X.cols(); ++c) {
    const Eigen::Index i = detail::sigma_column(c, X.rows(), X.cols());  // pairs sharing stages in a row (sigma_order.hpp)
    const State chi = X.col(i).head<ix::n>();
    const bool centre = (chi - x_X).isZero(0.0);  // the mean's states: h(x, u) is lin.h0
    Y.col(i).head<ix::n>() = chi + e.Gamma * (centre ? lin.h0 : h(model_, w, chi, u));  // chi + Gamma(x) h(chi, u) (header)
  }
  Qd = e.Qd;
}

/// g(X, h(X, u)) of the set on the held model with the workspace w: X 14 [state units], u 4 [N m].
Eigen::VectorXd JourdainKalmanModel::measure_on(HWorkspace& w, const State& X, const Input& u, State& Xd) const {
  Xd.setZero();
  if (set_.needs_state_derivative(cfg_)) Xd = h(model_, w, X, u);  // X_dot = h(X, u) on the held model
  return output_map<double>(p_, model_.loads, cfg_, set_, X, Xd);  // = moto::measure (sensors.hpp); model.loads = static_loads(p)
}

Eigen::VectorXd JourdainKalmanModel::measure(const Eigen::VectorXd& x, const Eigen::VectorXd& u) const {
  HWorkspace w;
  w.d.want_force_directions = false;  // h only: no G_F, no load-transfer chain (the Jacobian pass has its own)
  State Xd;
  return measure_on(w, State(x), Input(u), Xd);
}

void JourdainKalmanModel::measure_points(const Eigen::MatrixXd& X, const Eigen::VectorXd& u_, Eigen::MatrixXd& Z) const {
  const Input u = u_;
  Z.resize(set_.size(), X.cols());
  HWorkspace w;  // one workspace for every point: its stages kept across equal (psi, phi, delta) and speeds
  w.d.want_force_directions = false;  // h only: no G_F, no load-transfer chain (the Jacobian pass has its own)
  for (Eigen::Index c = 0; c < X.cols(); ++c) {
    const Eigen::Index i = detail::sigma_column(c, X.rows(), X.cols());  // pairs sharing stages in a row (sigma_order.hpp)
    State Xd;
    Z.col(i) = measure_on(w, State(X.col(i)), u, Xd);
  }
}

KalmanOutput JourdainKalmanModel::output(const Eigen::VectorXd& x, const Eigen::VectorXd& u) const {
  Linearization lin;
  OutputLinearization o;
  jacobian_pass(x, u, lin, &o);
  return {o.y0, o.C, o.D};
}

}  // namespace moto::obs

namespace moto::obs::detail {
namespace {
[[noreturn]] void throw_not_pd(const Eigen::MatrixXd& P, const char* filter, const char* step, const char* why) {
  throw std::runtime_error(std::string(filter) + ": " + step + ": covariance is not positive definite (" + why +
                           ", min diagonal " + std::to_string(P.diagonal().minCoeff()) + ")");
}
}  // namespace
Eigen::MatrixXd symmetric_pd(const Eigen::MatrixXd& P, const char* filter, const char* step) {
  Eigen::MatrixXd S = P;
  symmetrize_checked(S, filter, step);
  Eigen::LLT<Eigen::MatrixXd> llt(S.rows());
  factor_pd(S, llt, filter, step);
  return S;
}
void symmetrize_checked(Eigen::MatrixXd& P, const char* filter, const char* step) {
  const Eigen::Index r = P.rows();
  for (Eigen::Index j = 0; j < r; ++j)
    for (Eigen::Index i = j + 1; i < r; ++i) P(i, j) = P(j, i) = 0.5 * (P(i, j) + P(j, i));  // explicit symmetrisation
  if (!P.allFinite()) throw_not_pd(P, filter, step, "non-finite entry");
  if (r > 0 && !(P.diagonal().minCoeff() > 0.0)) throw_not_pd(P, filter, step, "non-positive diagonal");
}
void factor_pd(const Eigen::MatrixXd& P, Eigen::LLT<Eigen::MatrixXd>& llt, const char* filter, const char* step) {
  llt.compute(P);
  if (llt.info() != Eigen::Success) throw_not_pd(P, filter, step, "LLT failed");
}
void check_size(Eigen::Index got, Eigen::Index want, const char* filter, const char* what) {
  if (got != want)
    throw std::invalid_argument(std::string(filter) + ": " + what + " has " + std::to_string(got) +
                                " entries, the model " + std::to_string(want));
}
Eigen::MatrixXd checked_prior(const KalmanModel& m, const Eigen::VectorXd& x0, const Eigen::MatrixXd& P0,
                              const char* filter) {
  check_size(x0.size(), m.states(), filter, "x0");
  check_size(P0.rows(), m.states(), filter, "P0 (rows)");
  check_size(P0.cols(), m.states(), filter, "P0 (columns)");
  return symmetric_pd(P0, filter, "initial covariance");
}
bool SampleClock::begin(const KalmanModel& m, const Eigen::VectorXd& u, const Eigen::VectorXd& y,
                        const char* filter) const {
  check_size(u.size(), m.inputs(), filter, "u");
  check_size(y.size(), m.outputs(), filter, "y");
  return have_prev;
}
}  // namespace moto::obs::detail
