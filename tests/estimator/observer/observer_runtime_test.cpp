// Tests of the runtime observers (estimator/src/observer/observer.cpp, schedule.cpp; eq. (50a),
// docs/model.md sec. 12) at 80 km/h with the paper's sensors: the continuous linear observer and the discrete
// (ZOH + DARE) observer driven by the linear model, the extended observer on the nonlinear model
// from the paper's initial estimate, and the gain schedule.
//
// The decay checks use the spectral picture of the error e = x_hat - x: after the fast modes have
// died out, e(t) is dominated by the slowest observer mode, so ||e(t2)|| / ||e(t1)|| is
// exp(lambda_slow (t2 - t1)) (continuous) or |z_slow|^(k2 - k1) (discrete), up to the relative
// contamination by the next-slowest mode, exp(-(lambda_2 - lambda_slow) t1) with lambda_2 ~ -7.4
// 1/s: at t1 = 2 s that is ~1e-6. Errors are measured on the detectable states (psi excluded: it
// is propagated open loop) in nominal units (nominal_state_scale).
#define BOOST_TEST_MODULE observer_runtime_test
#include <boost/test/unit_test.hpp>

#include <cmath>
#include <tuple>

#include "check_close.hpp"
#include "moto/estimator/linear/discretize.hpp"
#include "moto/estimator/observer/kalman_observer.hpp"
#include "moto/estimator/observer/observability_report.hpp"
#include "moto/estimator/observer/observer.hpp"
#include "moto/estimator/units.hpp"
#include "moto/io/sensor_loader.hpp"
#include "vehicles.hpp"

using namespace moto;
using moto::test::Tol;

namespace {
constexpr double kV80 = units::kph_to_mps(80.0);  // [m/s]

SensorSet paper_set() { return io::load_sensor_set(test::source_path("data/sensors/paper.toml")); }

const obs::ObserverDesign& paper80() {
  static const obs::ObserverDesign d = obs::design_observer(test::gsxr1000(), ModelConfig{}, paper_set(), kV80);
  return d;
}

/// Error norm on the detectable states (psi excluded), in nominal units.
double err(const State& X_hat, const State& X_true) {
  const State N = obs::nominal_state_scale(test::gsxr1000());
  State e = (X_hat - X_true).cwiseQuotient(N);
  e(ix::psi) = 0.0;
  return e.norm();
}

/// A perturbation exciting every detectable state (nominal units times a few).
State perturbation() {
  State dx;
  dx << 0.0, 0.05, -0.02, 0.5, 0.1, -0.05, 0.08, 0.1, 2.0, -1.5, 50.0, -80.0, 60.0, -40.0;
  return dx;
}
/// The Kalman observers' fixture: the Jourdain Kalman model of the imu set at 80 km/h, its
/// equilibrium, the prior P0 = diag((0.1 N)^2) (N: the nominal state scale) and the paper's initial
/// estimate.
struct KalmanSetup {
  const VehicleParams& p = test::gsxr1000();
  const SensorSet imu = io::load_sensor_set(test::source_path("data/sensors/imu.toml"));
  const std::shared_ptr<const obs::JourdainKalmanModel> model =
      std::make_shared<const obs::JourdainKalmanModel>(p, ModelConfig{}, imu, obs::DesignWeights{});
  const Equilibrium eq = straight_running_equilibrium(p, ModelConfig{}, kV80);
  const Eigen::MatrixXd P0 = (0.1 * obs::nominal_state_scale(p)).cwiseAbs2().asDiagonal();
  const State X0 = obs::paper_initial_estimate(p, kV80);
};
}  // namespace

BOOST_AUTO_TEST_CASE(linear_observer_converges_at_the_slowest_pole_rate) {
  const obs::ObserverDesign& d = paper80();
  obs::LinearObserver o(d);
  // Truth: the linear model at the equilibrium (x = 0, du = 0, dy = 0); the observer starts
  // perturbed. With y and u held, each update is the exact flow of (50a) over the interval, so the
  // error is e^{(A - G C) t} e0 to rounding.
  o.reset(d.X_star + perturbation());
  const double dt = 0.005, t1 = 2.0, t2 = 8.0;
  double e1 = 0.0;
  const int n1 = static_cast<int>(std::lround(t1 / dt)), n2 = static_cast<int>(std::lround(t2 / dt));
  const double e0 = err(o.estimate(), d.X_star);
  for (int k = 0; k <= n2; ++k) {  // X_hat_k = the estimate at t_k = k dt (sample k - 1 held before)
    o.update({k * dt, d.u_star, d.y_star});
    if (k == n1) e1 = err(o.estimate(), d.X_star);
  }
  const double e2 = err(o.estimate(), d.X_star);
  BOOST_TEST_MESSAGE("linear observer error " << e0 << " -> " << e1 << " (2 s) -> " << e2 << " (8 s)");
  BOOST_CHECK_LT(e1, e0);
  // Predicted factor exp(-0.597 * 6) = 0.028; contamination ~1e-6 (header), exact flow map (the
  // ZOH matrix exponential is accurate to ~1e-13): allow 1e-4 relative.
  MOTO_CHECK_CLOSE(e2 / e1, std::exp(d.slowest_pole() * (t2 - t1)), Tol{1e-4, 0.0}, "error decay factor");
  BOOST_CHECK_EQUAL(o.gain_speed(), d.speed);
}

BOOST_AUTO_TEST_CASE(linear_observer_tracks_a_driven_linear_model) {
  // The truth moves (held steer and drive torque steps, linear model by exact ZOH) and the
  // observer starts at X*. The observer sees y_k (the truth at t_k with u_k) held over
  // [t_k, t_k+1), so it lags by a sampling error O(dt ||y_dot||); at dt = 1 ms the error must still fall by
  // the slowest-pole factor over the run, with the lag floor far below the initial error.
  const obs::ObserverDesign& d = paper80();
  obs::LinearObserver o(d);
  const double dt = 0.001;
  const linear::ZohResult z = linear::zoh(d.A, d.B, dt);
  State x = perturbation();  // truth, deviation coordinates
  const double e0 = err(o.estimate(), d.X_star + x);
  for (int k = 0; k <= 8000; ++k) {  // after sample 8000 estimate and truth are both at t = 8 s
    Input du = Input::Zero();
    du(iu::tau) = (k / 500) % 2 ? 2.0 : -2.0;   // +-2 N m steer torque, 1 Hz square wave
    du(iu::tau_D) = (k / 1000) % 2 ? 5.0 : 0.0;  // drive torque steps
    const Eigen::VectorXd dy = d.C * x + d.D * du;  // y_k with u_k (sample.hpp)
    o.update({k * dt, d.u_star + du, d.y_star + dy});
    if (k < 8000) x = z.Ad * x + z.Bd * du;
  }
  const double e8 = err(o.estimate(), d.X_star + x);
  BOOST_TEST_MESSAGE("driven: error " << e0 << " -> " << e8);
  // exp(-0.597 * 8) = 8.4e-3; the sampling lag adds a floor. Require a factor 50 (2e-2).
  BOOST_CHECK_LT(e8, 2e-2 * e0);
}

BOOST_AUTO_TEST_CASE(discrete_observer_on_the_sampled_model_converges) {
  const obs::ObserverDesign& d = paper80();
  BOOST_REQUIRE(d.discrete);
  const obs::DiscreteDesign& dd = *d.discrete;
  auto o = obs::make_discrete_observer(d);
  BOOST_REQUIRE(dynamic_cast<obs::DiscreteObserver<4>*>(o.get()) != nullptr);  // fixed-size path
  // Truth: the ZOH-sampled model x_{k+1} = Ad x_k + Bd du_k (du_k held over [t_k, t_k+1)),
  // dy_k = C x_k + D du_k (y_k read at t_k with u_k: sample.hpp), driven by a nonzero input that
  // changes at every sample. The current-estimate error then obeys e_{k|k} = (I - L C) Ad e_{k-1|k-1}
  // exactly, whatever du (the D du_k term of the update cancels the one of y_k).
  State x = perturbation();
  o->reset(d.X_star);
  const int k1 = 400, k2 = 1600;  // 2 s and 8 s at 200 Hz
  double e1 = 0.0;
  const double e0 = err(o->estimate(), d.X_star + x);
  Input du_prev = Input::Zero();
  for (int k = 0; k <= k2; ++k) {
    if (k > 0) x = dd.Ad * x + dd.Bd * du_prev;
    Input du = Input::Zero();
    du(iu::tau) = 2.0 * std::sin(0.05 * k);
    du(iu::tau_D) = 3.0 * std::cos(0.02 * k);
    const Eigen::VectorXd dy = d.C * x + d.D * du;
    o->update({k * dd.dt, d.u_star + du, d.y_star + dy});
    if (k == k1) e1 = err(o->estimate(), d.X_star + x);
    du_prev = du;
  }
  const double e2 = err(o->estimate(), d.X_star + x);
  BOOST_TEST_MESSAGE("discrete observer error " << e0 << " -> " << e1 << " -> " << e2);
  BOOST_CHECK_LT(e1, e0);
  // |z_slow|^(k2 - k1) = 0.99708^1200 = 0.030; contamination by the next mode |z_2| = 0.965:
  // (0.965 / 0.997)^400 ~ 2e-6. Allow 1e-4 relative.
  const double predicted = std::pow(std::abs(dd.eigenvalues(0)), k2 - k1);
  MOTO_CHECK_CLOSE(e2 / e1, predicted, Tol{1e-4, 0.0}, "discrete error decay factor");
  // The update refuses a sample time other than the design's, a time that does not advance, and
  // a wrong measurement size.
  BOOST_CHECK_THROW(o->update({(k2 + 2) * dd.dt, d.u_star, d.y_star}), std::invalid_argument);
  BOOST_CHECK_THROW(o->update({k2 * dd.dt, d.u_star, d.y_star}), std::invalid_argument);
  BOOST_CHECK_THROW(o->update({(k2 + 1) * dd.dt, d.u_star, Eigen::VectorXd::Zero(3)}), std::invalid_argument);
  BOOST_CHECK_EQUAL(o->samples(), k2 + 1);  // refused samples are not consumed
}

BOOST_AUTO_TEST_CASE(discrete_fixed_and_dynamic_paths_agree) {
  const obs::ObserverDesign& d = paper80();
  obs::DiscreteObserver<4> f(d);
  obs::DiscreteObserver<Eigen::Dynamic> g(d);
  f.reset(d.X_star + perturbation());
  g.reset(d.X_star + perturbation());
  Eigen::Vector4d y = d.y_star;
  y(2) += 0.01;
  Input u = d.u_star;
  u(iu::tau) += 0.5;
  g.update({0.0, u, y});
  f.update({0.0, u, y});  // sample 0 through the interface, the rest through step_fixed
  for (int k = 1; k < 50; ++k) {
    f.step_fixed(u, u, y);
    g.update({k * d.discrete->dt, u, y});
  }
  // Same arithmetic up to summation order of the products (fixed-size vs dynamic kernels):
  // ~ 50 steps x 14 terms x eps relative to the largest state (F ~ 100 N).
  MOTO_CHECK_CLOSE_MAT(f.estimate(), g.estimate(), (Tol{1e-12, 1e-10}), "fixed vs dynamic");
}

BOOST_AUTO_TEST_CASE(extended_observer_converges_from_the_paper_initial_estimate) {
  const VehicleParams& p = test::gsxr1000();
  const obs::ObserverDesign& d = paper80();
  obs::ExtendedObserver o(p, ModelConfig{}, d);
  // Truth: the nonlinear model at its equilibrium (h(X*, u*) = 0 to 5e-13, so it stays there),
  // measured by the nonlinear output map. Observer: the paper's start (no slip, forces zero).
  const Eigen::VectorXd y = measure(p, ModelConfig{}, d.sensors, d.X_star, d.u_star);
  o.reset(obs::paper_initial_estimate(p, d.speed));
  const double dt = 0.005;
  const double e0 = err(o.estimate(), d.X_star);
  double e1 = 0.0;
  for (int k = 0; k <= 2000; ++k) {
    o.update({k * dt, d.u_star, y});
    if (k == 400) e1 = err(o.estimate(), d.X_star);
  }
  const double e2 = err(o.estimate(), d.X_star);
  BOOST_TEST_MESSAGE("extended observer error " << e0 << " -> " << e1 << " (2 s) -> " << e2 << " (10 s)");
  // Converges near the equilibrium: within 1e-3 nominal units after 10 s (measured 1.3e-4).
  BOOST_CHECK_LT(e2, 1e-3);
  BOOST_CHECK_LT(e2, 1e-3 * e0);
  // In the linear regime (errors of 1e-2 nominal units) the decay follows the slowest pole:
  // exp(-0.597 * 8) = 8.4e-3. Nonlinear terms are second order in the error (~1e-2 relative)
  // and RK4 errors are (h |lambda|)^4-small on the slow mode: allow 2 %.
  MOTO_CHECK_CLOSE(e2 / e1, std::exp(d.slowest_pole() * 8.0), Tol{0.02, 0.0}, "extended decay factor");
  // psi gets no correction: with symmetric straight running its estimate stays at psi* = 0.
  MOTO_CHECK_CLOSE(o.estimate()(ix::psi), 0.0, Tol{0.0, 1e-12}, "psi");
  BOOST_CHECK_GT(o.max_substep(), 0.0);
  BOOST_CHECK_LT(o.max_substep(), dt);  // the tyre modes (~1e3 1/s) force substeps
}

BOOST_AUTO_TEST_CASE(schedule_reproduces_the_grid_gains_at_grid_speeds) {
  const VehicleParams& p = test::gsxr1000();
  obs::DesignOptions o;
  o.rate_hz = 0.0;
  const std::vector<double> grid = {units::kph_to_mps(60.0), units::kph_to_mps(80.0), units::kph_to_mps(100.0)};
  const obs::GainSchedule s = obs::design_schedule(p, ModelConfig{}, paper_set(), {grid[2], grid[0], grid[1]}, {}, o);
  BOOST_REQUIRE_EQUAL(s.designs.size(), 3u);
  for (std::size_t k = 0; k < grid.size(); ++k) {
    const obs::ScheduledPoint pt = obs::interpolate(s, grid[k]);
    BOOST_CHECK_EQUAL(pt.weight, 0.0);
    BOOST_CHECK_EQUAL(pt.speed, grid[k]);
    // Exactly the grid design's data (weight 0: a copy, no arithmetic).
    BOOST_CHECK(pt.G == s.designs[k].G);
    BOOST_CHECK(pt.X_star == s.designs[k].X_star);
    BOOST_CHECK(pt.u_star == s.designs[k].u_star);
    BOOST_CHECK(pt.y_star == s.designs[k].y_star);
    BOOST_CHECK(pt.A == s.designs[k].A);
  }
  // Midway: the entry-wise average (one rounding per entry).
  const obs::ScheduledPoint mid = obs::interpolate(s, 0.5 * (grid[0] + grid[1]));
  MOTO_CHECK_CLOSE(mid.weight, 0.5, Tol{1e-14, 0.0}, "weight");
  const Eigen::MatrixXd Gm = 0.5 * (s.designs[0].G + s.designs[1].G);
  MOTO_CHECK_CLOSE((mid.G - Gm).cwiseAbs().maxCoeff(), 0.0, Tol{0.0, 1e-14 * Gm.cwiseAbs().maxCoeff()}, "G midway");
  MOTO_CHECK_CLOSE(mid.X_star(ix::v_x), mid.speed, Tol{1e-14, 0.0}, "v_x* interpolates to the speed");
  // Clamped outside the grid.
  BOOST_CHECK_EQUAL(obs::interpolate(s, 10.0).speed, grid[0]);
  BOOST_CHECK_EQUAL(obs::interpolate(s, 50.0).speed, grid[2]);
  // The interpolated midpoint observer is still stable (the grid is fine enough here).
  const Eigen::VectorXcd ev = Eigen::EigenSolver<Eigen::MatrixXd>(mid.A - mid.G * mid.C, false).eigenvalues();
  for (Eigen::Index i = 0; i < ev.size(); ++i) BOOST_CHECK_LE(ev(i).real(), 1e-9);  // psi: 0
}

BOOST_AUTO_TEST_CASE(scheduled_observer_follows_the_estimated_speed) {
  const VehicleParams& p = test::gsxr1000();
  obs::DesignOptions o;
  o.rate_hz = 0.0;
  obs::GainSchedule s = obs::design_schedule(p, ModelConfig{}, paper_set(), {units::kph_to_mps(70.0), units::kph_to_mps(80.0), units::kph_to_mps(90.0)}, {}, o);
  for (const auto model : {obs::ScheduledObserver::Model::linear, obs::ScheduledObserver::Model::extended}) {
    obs::ScheduledObserver so(p, ModelConfig{}, s, model);
    BOOST_CHECK(obs::kalman_health(so) == nullptr);  // no innovation covariance: no health record
    const obs::ObserverDesign& d80 = s.designs[1];
    const Eigen::VectorXd y = measure(p, ModelConfig{}, d80.sensors, d80.X_star, d80.u_star);
    // Start from the paper's estimate at 75 km/h while the truth runs at 80 km/h.
    so.reset(obs::paper_initial_estimate(p, units::kph_to_mps(75.0)));
    so.update({0.0, d80.u_star, y});
    so.update({0.005, d80.u_star, y});
    // The first step's gain is picked at the estimated 75 km/h.
    MOTO_CHECK_CLOSE(so.gain_speed(), units::kph_to_mps(75.0), Tol{1e-12, 0.0}, "gain speed at the first step");
    for (int k = 2; k <= 4000; ++k) so.update({k * 0.005, d80.u_star, y});
    // After 20 s the speed error has decayed by ~exp(-0.6 * 20) ~ 6e-6 of 1.4 m/s (plus the
    // interpolation mismatch of u* between grid points for the linear model, which shifts its
    // fixed point by O(curvature of tau_D*(V))); require 1e-3 m/s.
    MOTO_CHECK_CLOSE(so.estimate()(ix::v_x), d80.speed, Tol{0.0, 1e-3}, "v_x estimate");
    MOTO_CHECK_CLOSE(so.gain_speed(), d80.speed, Tol{0.0, 1e-3}, "gain speed follows the estimate");
  }
}

BOOST_AUTO_TEST_CASE(kalman_observer_is_its_filter_on_the_sample_stream) {
  // EkfObserver / UkfObserver consume the sample record and must give exactly the filter's own
  // recursion (step(u_k, y_k), which holds u_{k-1} itself): bitwise equal estimates and
  // covariances; sample 0 is an update without prediction; the sample time is the model's.
  const KalmanSetup ks;
  const auto& [p, imu, model, eq, P0, X0] = std::tie(ks.p, ks.imu, ks.model, ks.eq, ks.P0, ks.X0);
  obs::ExtendedKalmanFilter raw(model, X0, P0);
  obs::EkfObserver ob(obs::ExtendedKalmanFilter(model, X0, P0));
  BOOST_CHECK(ob.sample_use() == obs::SampleUse::current);
  BOOST_REQUIRE(ob.covariance() != nullptr);
  const double dt = model->dt();
  for (int k = 0; k < 5; ++k) {
    Input u = eq.u;
    u(iu::tau) = 0.5 * k;  // an input that changes at every sample: u_{k-1} != u_k
    const Eigen::VectorXd y = model->measure(eq.X, u);
    const Eigen::VectorXd x_raw = raw.step(u, y);
    const State& x_ob = ob.update({k * dt, u, y});
    BOOST_CHECK(x_ob == State(x_raw));
    BOOST_CHECK(*ob.covariance() == raw.covariance());
    // The health window reads the filter's e_k (nis_health.hpp), the one of this update.
    BOOST_CHECK_EQUAL(ob.health().nis(), raw.nis());
    BOOST_CHECK_GT(raw.nis(), 0.0);
    BOOST_CHECK_EQUAL(ob.health().window(), 20);  // 0.1 s at the IMU set's 200 Hz
  }
  BOOST_CHECK(obs::kalman_health(ob) == &ob.health());
  BOOST_CHECK_THROW(ob.update({6.5 * dt, eq.u, model->measure(eq.X, eq.u)}), std::invalid_argument);  // dt off
  ob.reset(X0);  // back to the prior: no prediction before the next update
  raw.reset(X0, P0);
  const Eigen::VectorXd y = model->measure(eq.X, eq.u);
  BOOST_CHECK(ob.update({10.0, eq.u, y}) == State(raw.step(eq.u, y)));
  BOOST_CHECK_EQUAL(ob.health().window_sum(), raw.nis());  // reset emptied the window: one value held
  // The NEES band: the exact chi-square 2.5 % and 97.5 % quantiles for 14 dof are 5.6287 and
  // 26.1189; Wilson-Hilferty is within 0.4 % of both (kalman_observer.hpp).
  const obs::ChiSquareBand b = obs::chi_square_band_95(14);
  MOTO_CHECK_CLOSE(b.lo, 5.6287, Tol{4e-3, 0.0}, "chi2 lower quantile");
  MOTO_CHECK_CLOSE(b.hi, 26.1189, Tol{4e-3, 0.0}, "chi2 upper quantile");
}

BOOST_AUTO_TEST_CASE(kalman_observer_covariance_formed_on_read_is_the_filters_at_every_sample) {
  // covariance() forms the 14 x 14 block of P_{k|k} when read (kalman_observer.hpp): read after
  // some updates only (after 0, 1, 3 and 4, not after 2), it must be the filter's P_{k|k} of the
  // last update bit for bit, for the UKF (P = S S^T, formed) and the EKF (P held), and after a
  // reset the prior's block P0 (as before the first update). A covariance kept from an earlier
  // update, or never refreshed, fails at sample 3 (two updates since the last read).
  const KalmanSetup ks;
  const auto& [p, imu, model, eq, P0, X0] = std::tie(ks.p, ks.imu, ks.model, ks.eq, ks.P0, ks.X0);
  obs::UnscentedKalmanFilter raw_u(model, X0, P0);
  obs::UkfObserver ob_u(obs::UnscentedKalmanFilter(model, X0, P0));
  obs::ExtendedKalmanFilter raw_e(model, X0, P0);
  obs::EkfObserver ob_e(obs::ExtendedKalmanFilter(model, X0, P0));
  BOOST_CHECK(*ob_u.covariance() == P0);
  const double dt = model->dt();
  for (int k = 0; k < 5; ++k) {
    Input u = eq.u;
    u(iu::tau) = 0.5 * k;
    const Eigen::VectorXd y = model->measure(eq.X, u);
    raw_u.step(u, y);
    raw_e.step(u, y);
    ob_u.update({k * dt, u, y});
    ob_e.update({k * dt, u, y});
    if (k == 2) continue;  // not read: the next read must still give the newest
    const Eigen::MatrixXd want_u = raw_u.covariance(), want_e = raw_e.covariance();
    BOOST_REQUIRE(ob_u.covariance() != nullptr);
    BOOST_CHECK(*ob_u.covariance() == want_u);
    BOOST_CHECK(*ob_u.covariance() == want_u);  // a second read: the same
    BOOST_CHECK(*ob_e.covariance() == want_e);
  }
  ob_u.reset(X0);
  BOOST_CHECK(*ob_u.covariance() == P0);
}
