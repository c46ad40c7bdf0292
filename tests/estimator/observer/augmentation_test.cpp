// Tests of estimator/src/observer/augmentation.cpp, augmented_design.cpp, augmented_observer.cpp:
// the augmented pair's detectability per sensor set (docs/observer.md sec. 11), and bias and
// resistance steps estimated within bounds derived from the design's slowest pole.
#define BOOST_TEST_MODULE augmentation_test
#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

#include <Eigen/Eigenvalues>
#include <Eigen/LU>

#include "moto/estimator/dynamics/algorithms.hpp"
#include "moto/estimator/dynamics/model.hpp"
#include "moto/estimator/dynamics/model_data.hpp"
#include "moto/estimator/equilibrium.hpp"
#include "moto/estimator/units.hpp"
#include "moto/estimator/observer/augmented_observer.hpp"
#include "moto/estimator/observer/augmented_tv_observer.hpp"
#include "moto/estimator/observer/lateral_modes.hpp"
#include "moto/estimator/observer/resistance_prior.hpp"
#include "moto/io/augmentation_loader.hpp"
#include "moto/io/sensor_loader.hpp"
#include "moto/io/weights_loader.hpp"
#include "test_paths.hpp"
#include "vehicles.hpp"

using namespace moto;
using namespace moto::obs;

namespace {

SensorSet sensors(const std::string& name) {
  return io::load_sensor_set(test::source_path("data/sensors/" + name + ".toml"));
}

Augmentation make(std::initializer_list<Disturbance> kinds, double q = 10.0) {
  Augmentation a;
  a.name = "test";
  for (Disturbance k : kinds) a.states.push_back({k, 0.0, q});
  return a;
}

std::string report(const AugmentedObservability& o, const Augmentation& a) {
  std::string s = o.detectable ? "detectable" : "NOT detectable";
  for (int i : o.unobservable_disturbances) s += std::string(" ") + to_string(a.states[static_cast<std::size_t>(i)].kind);
  return s;
}

/// A constant truth z_true = [X - X*; d] at the input u seen through measurements y, for the
/// continuous augmented observer fed u. The observer's steady state is exact: with du = u - u*,
/// r_x = A_a z_true + B_a du (what the linear model leaves of the nonlinear truth's h = 0) and
/// r_y = dy - C_a z_true - D du,
///   0 = A_a z + B_a du + G (dy - C_a z - D du)  =>  e_ss = z - z_true = -(A_a - G C_a)^-1 (r_x + G r_y),
/// on the states but psi (decoupled: no gain, it integrates the psi_dot error). The transient
/// decays as the closed loop's modes: in scaled states S^-1, with F = A_a - G C_a = V Lambda V^-1,
///   |S^-1 (e(t) - e_ss)| <= cond(S^-1 V) exp(Re lambda_slowest t) |S^-1 (e(0) - e_ss)|.
struct StepCheck {
  Eigen::VectorXd e_ss;   ///< predicted steady-state error (n, 0 at psi)
  double transient = 0;   ///< bound on |S^-1 (e(T) - e_ss)| at T
  Eigen::VectorXd error;  ///< z(T) - z_true (n, 0 at psi)
  Eigen::VectorXd scale;  ///< S
};

/// Runs for T = ln(cond / fraction) / |Re lambda_slowest|: the time after which the transient bound
/// is `fraction` of the initial error.
StepCheck run_step(const AugmentedDesign& a, const Eigen::VectorXd& z_true, const Input& u, const Eigen::VectorXd& y,
                   double fraction) {
  const int n = a.states();
  std::vector<int> keep;
  for (int i = 0; i < n; ++i)
    if (i != ix::psi) keep.push_back(i);
  const int r = static_cast<int>(keep.size());
  Eigen::MatrixXd F(r, r);
  Eigen::VectorXd S(r), rhs(r);
  const Eigen::MatrixXd Fa = a.model.A - a.G * a.model.C;
  const Eigen::VectorXd dy = y - a.base.y_star;
  const Eigen::VectorXd du = u - a.base.u_star;
  const Eigen::VectorXd w = a.model.A * z_true + a.model.B * du + a.G * (dy - a.model.C * z_true - a.model.D * du);
  for (int i = 0; i < r; ++i) {
    S(i) = a.model.state_scale(keep[i]);
    rhs(i) = w(keep[i]);
    for (int j = 0; j < r; ++j) F(i, j) = Fa(keep[i], keep[j]);
  }
  const Eigen::VectorXd e_ss_r = -F.fullPivLu().solve(rhs);
  Eigen::EigenSolver<Eigen::MatrixXd> es(S.cwiseInverse().asDiagonal() * F * S.asDiagonal());
  const Eigen::MatrixXcd V = es.eigenvectors();
  const double cond = V.norm() * V.inverse().norm();  // Frobenius: >= the 2-norm condition
  double slow = -1e300;
  for (int i = 0; i < r; ++i) slow = std::max(slow, es.eigenvalues()(i).real());
  BOOST_REQUIRE_LT(slow, 0.0);
  const double T = std::log(cond / fraction) / -slow;
  // With u and y constant the continuous runtime's ZOH step is exact for any dt: samples at
  // t_k = k T / 200, k = 0..200 (held form: sample 0 starts the clock, 200 intervals reach T).
  AugmentedLinearObserver ob(a);
  ob.reset(a.base.X_star);
  for (int k = 0; k <= 200; ++k) ob.update({k * (T / 200), u, y});
  Eigen::VectorXd z(n);
  z << ob.estimate() - a.base.X_star, ob.disturbances();
  StepCheck c;
  c.e_ss = Eigen::VectorXd::Zero(n);
  c.error = Eigen::VectorXd::Zero(n);
  c.scale = a.model.state_scale;
  Eigen::VectorXd e0(r);
  for (int i = 0; i < r; ++i) {
    c.e_ss(keep[i]) = e_ss_r(i);
    c.error(keep[i]) = z(keep[i]) - z_true(keep[i]);
    e0(i) = (-z_true(keep[i]) - e_ss_r(i)) / S(i);  // the observer starts at X*, d = 0
  }
  c.transient = cond * std::exp(slow * T) * e0.norm();
  BOOST_TEST_MESSAGE("slowest pole " << slow << " 1/s, cond " << cond << ", |e0| " << e0.norm() << ", T " << T
                                     << " s: transient bound " << c.transient);
  return c;
}

void check_step(const StepCheck& c, const std::string& what) {
  // Each state's error minus the predicted steady state, in units of its scale, within the bound.
  for (Eigen::Index i = 0; i < c.error.size(); ++i)
    BOOST_CHECK_MESSAGE(std::abs(c.error(i) - c.e_ss(i)) / c.scale(i) <= c.transient + 1e-9,
                        what << ": state " << i << " error " << c.error(i) << " predicted " << c.e_ss(i));
}

}  // namespace

using D = Disturbance;

bool detectable(const VehicleParams& p, const ObserverDesign& d, const Augmentation& a, std::vector<int>* unobs = nullptr) {
  const AugmentedObservability o = analyze_augmented(augment(p, d, a), d.R);
  BOOST_TEST_MESSAGE(d.sensors.name << ": " << report(o, a) << ", information " << o.disturbance_information.transpose());
  if (unobs) *unobs = o.unobservable_disturbances;
  // The disturbances named by an unobservable mode that is not stable: each one unobservable, and
  // any one makes the pair undetectable. (Not the converse: paper's random-walk resistance_total
  // leaves the pair undetectable with a share < 1 % of the mode on it, analyze_augmented's rule.)
  BOOST_TEST((o.undetectable_disturbances.empty() || !o.detectable));
  for (int i : o.undetectable_disturbances)
    BOOST_TEST((std::find(o.unobservable_disturbances.begin(), o.unobservable_disturbances.end(), i) !=
                o.unobservable_disturbances.end()));
  return o.detectable;
}

BOOST_AUTO_TEST_CASE(paper_sensors_cannot_see_the_resistance) {
  // Paper set [v_x_dot, v_y_dot, psi_dot, phi_dot]: neither speed nor wheel speeds are measured. A
  // resistance (a moment -d R on its wheel, docs/model.md sec. 8.6) retards the machine like drag, so a
  // constant d and a lower speed (D(v) less by d, the slips and F_kx following) are a family of
  // equilibria the measurements cannot tell apart: eigenvalue 0 unseen. So neither a per-axle nor a
  // total random-walk resistance is detectable; a Gauss-Markov one is (stable), and the biases with a
  // channel in the set are.
  const VehicleParams& p = test::gsxr1000();
  for (double kph : {50.0, 80.0, 100.0}) {
    const ObserverDesign d = design_observer(p, ModelConfig{}, sensors("paper"), units::kph_to_mps(kph));
    std::vector<int> unobs;
    BOOST_TEST(!detectable(p, d, make({D::resistance_front, D::resistance_rear}), &unobs));
    BOOST_TEST(unobs == (std::vector<int>{0, 1}));
    BOOST_TEST(!detectable(p, d, make({D::resistance_total})));
    Augmentation gm = make({D::resistance_total});
    gm.states[0].time_constant = 20.0;
    BOOST_TEST(detectable(p, d, gm));
    BOOST_TEST(detectable(p, d, make({D::gyro_bias_x, D::gyro_bias_z, D::accel_bias_x, D::accel_bias_y})));
    BOOST_CHECK_THROW(augment(p, d, make({D::wheel_scale_front})), std::invalid_argument);  // no channel
    BOOST_CHECK_THROW(augment(p, d, make({D::gyro_bias_y})), std::invalid_argument);
  }
}

BOOST_AUTO_TEST_CASE(imu_sensors_see_resistance_per_axle_and_the_lateral_biases) {
  // IMU + wheel speeds: the resistance per axle with the roll- and yaw-gyro and lateral
  // accelerometer biases is detectable at every speed of the schedule (the yaw-gyro bias through
  // the wheel speeds). A resistance is a moment on its wheel (docs/model.md sec. 8.6): it retards the
  // machine, which the wheel speeds see against the drag, so the longitudinal accelerometer bias is
  // detectable together with both resistances at every speed too (it was not at 30 and 50 km/h while a
  // resistance was a contact force cancelled by the slip force). A wheel-speed scale factor is
  // detectable with the biases, but not together with the resistances: a scale error mimics a slip,
  // and the slip forces it implies on both axles are balanced by the two resistances.
  const VehicleParams& p = test::gsxr1000();
  for (double kph : {30.0, 50.0, 80.0, 100.0, 130.0}) {
    BOOST_TEST_MESSAGE(kph << " km/h");
    const ObserverDesign d = design_observer(p, ModelConfig{}, sensors("imu"), units::kph_to_mps(kph));
    BOOST_TEST(detectable(p, d, make({D::resistance_front, D::resistance_rear, D::gyro_bias_x, D::gyro_bias_z, D::accel_bias_y})));
    BOOST_TEST(detectable(p, d, make({D::resistance_front, D::resistance_rear, D::accel_bias_x})));
    BOOST_TEST(detectable(p, d, make({D::gyro_bias_x, D::gyro_bias_y, D::gyro_bias_z, D::accel_bias_x, D::accel_bias_y,
                                      D::accel_bias_z, D::wheel_scale_front, D::wheel_scale_rear})));
    std::vector<int> unobs;
    BOOST_TEST(!detectable(p, d, make({D::resistance_front, D::resistance_rear, D::wheel_scale_front}), &unobs));
    BOOST_TEST(unobs == (std::vector<int>{0, 1, 2}));
    BOOST_TEST(!detectable(p, d, make({D::resistance_front, D::resistance_rear, D::wheel_scale_rear}), &unobs));
    BOOST_TEST(unobs == (std::vector<int>{0, 1, 2}));
  }
}

BOOST_AUTO_TEST_CASE(data_files_are_detectable_and_designed) {
  const VehicleParams& p = test::gsxr1000();
  for (const char* set : {"paper", "imu"}) {
    const Augmentation a = io::load_augmentation(test::source_path(std::string("data/augmentation/") + set + "_aug.toml"));
    const AugmentedDesign d = design_augmented(p, design_observer(p, ModelConfig{}, sensors(set), units::kph_to_mps(80.0)), a);
    BOOST_TEST(d.observability.detectable);
    BOOST_TEST(d.riccati_residual <= 1e-9);           // the CARE's acceptance limit (design.hpp)
    BOOST_TEST(d.discrete_riccati_residual <= 1e-9);  // and the DARE's
    BOOST_TEST(d.slowest_pole() < 0.0);
    BOOST_TEST(std::abs(d.discrete_eigenvalues(0)) < 1.0);
    BOOST_TEST_MESSAGE(set << "+aug: " << d.states() << " states, slowest pole " << d.slowest_pole() << " 1/s");
    // Every state of the file detectable together at the suite's other schedule speeds too.
    for (double kph : {30.0, 40.0, 50.0, 60.0, 70.0, 90.0, 100.0, 110.0, 120.0, 130.0}) {
      const AugmentedDesign e = design_augmented(p, design_observer(p, ModelConfig{}, sensors(set), units::kph_to_mps(kph)), a);
      BOOST_TEST(e.observability.detectable);
      BOOST_TEST(e.slowest_pole() < 0.0);
      BOOST_TEST_MESSAGE("  " << kph << " km/h: slowest pole " << e.slowest_pole() << " 1/s");
    }
  }
}

BOOST_AUTO_TEST_CASE(gyro_and_accelerometer_bias_steps_are_estimated) {
  // The plant stays at straight running X* (80 km/h), so the measurements are exactly y* + b: the
  // linear observer's error dynamics are exact and the steady state is e_ss = 0 (r_x = r_y = 0).
  const VehicleParams& p = test::gsxr1000();
  const SensorSet set = sensors("imu");
  const Augmentation a = io::load_augmentation(test::source_path("data/augmentation/imu_aug.toml"));
  const AugmentedDesign d = design_augmented(p, design_observer(p, ModelConfig{}, set, units::kph_to_mps(80.0)), a);
  // The suite's biases (data/sensors/imu.toml) as the step, on all six channels at once.
  Eigen::VectorXd y = d.base.y_star, z_true = Eigen::VectorXd::Zero(d.states());
  for (int i = 0; i < a.size(); ++i) {
    const D k = a.states[static_cast<std::size_t>(i)].kind;
    if (k == D::resistance_front || k == D::resistance_rear) continue;
    const int row = static_cast<int>(k) - static_cast<int>(D::gyro_bias_x) < 3
                        ? 3 + static_cast<int>(k) - static_cast<int>(D::gyro_bias_x)   // w_x, w_y, w_z
                        : static_cast<int>(k) - static_cast<int>(D::accel_bias_x);     // f_x, f_y, f_z
    const double b = set.channels[static_cast<std::size_t>(row)].bias;
    y(row) += b;
    z_true(ix::n + i) = b;
  }
  // Run until the bound is 1 % of the initial error; then every state and bias is within it.
  const StepCheck c = run_step(d, z_true, d.base.u_star, y, 0.01);
  BOOST_TEST(c.e_ss.cwiseAbs().maxCoeff() <= 1e-9);  // exact linear case
  check_step(c, "bias step");
  for (int i = 0; i < a.size(); ++i)
    if (z_true(ix::n + i) != 0.0) BOOST_TEST(std::abs(c.error(ix::n + i)) <= 0.01 * 100 * std::abs(z_true(ix::n + i)));
}

BOOST_AUTO_TEST_CASE(resistance_step_from_rolling_resistance_is_estimated) {
  // The plant: the Jourdain model with rolling resistance on (f_r = 0.015, tests/support/vehicles.hpp)
  // at its own straight-running equilibrium (its drive torque, fed to the observer), measured
  // exactly; the observer is designed without it and must find d_f = f_r F_fz, d_r = f_r F_rz and
  // the slip forces F_fx = -d_f, F_rx = drag + d_f (docs/model.md sec. 8.6). The truth is exactly
  // representable (a resistance is the moment -d R_k on the wheel, the rolling resistance's
  // -f_r F_z R_k at tanh = 1), so only the model's curvature between X* and the truth remains: e_ss of
  // run_step, computed from the residuals, not fitted.
  const VehicleParams& p0 = test::gsxr1000();
  const VehicleParams& p1 = test::gsxr1000_rolling();
  const SensorSet set = sensors("imu");
  const Augmentation a = io::load_augmentation(test::source_path("data/augmentation/imu_aug.toml"));
  const AugmentedDesign d = design_augmented(p0, design_observer(p0, ModelConfig{}, set, units::kph_to_mps(80.0)), a);
  const Equilibrium eq1 = straight_running_equilibrium(p1, ModelConfig{}, units::kph_to_mps(80.0));
  const Eigen::VectorXd y = measure(p1, ModelConfig{}, set, eq1.X, eq1.u);
  const StaticLoads loads = static_loads(p1);
  Eigen::VectorXd z_true = Eigen::VectorXd::Zero(d.states());
  z_true.head<ix::n>() = eq1.X - d.base.X_star;
  z_true(ix::n + 0) = 0.015 * loads.F_fz;  // imu_aug.toml: resistance_front, resistance_rear first
  z_true(ix::n + 1) = 0.015 * loads.F_rz;
  const StepCheck c = run_step(d, z_true, eq1.u, y, 0.01);
  check_step(c, "resistance step");
  // The curvature term is small against the 22 N step: the paper's 5 N would not even be needed.
  BOOST_TEST_MESSAGE("predicted steady errors: F_fx " << c.e_ss(ix::F_fx) << " N, F_rx " << c.e_ss(ix::F_rx)
                     << " N, d_f " << c.e_ss(ix::n) << " N, d_r " << c.e_ss(ix::n + 1) << " N; reached "
                     << c.error(ix::F_fx) << ", " << c.error(ix::F_rx) << ", " << c.error(ix::n) << ", " << c.error(ix::n + 1));
  // "Estimated": e_ss is the linearization's error over the step, second order in it. The forces it
  // moves (f_r F_z ~ 22 N per tyre) against the tyres' force scale (their loads F_z, below the peak
  // mu F_z) give a relative error of the order step / F_z, so |e_ss| <= (step / F_z) step = 0.34 N
  // (measured 6e-3 N); the reached error adds check_step's transient S_i (0.45 N on d, scale 100 N).
  const double step = std::max(z_true(ix::n), z_true(ix::n + 1));                 // [N] 22.41
  const double curvature = step / std::min(loads.F_fz, loads.F_rz) * step;        // [N]
  for (const int i : {ix::F_fx, ix::n, ix::n + 1}) {
    BOOST_CHECK_MESSAGE(std::abs(c.e_ss(i)) <= curvature, "state " << i << " e_ss " << c.e_ss(i));
    BOOST_CHECK_MESSAGE(std::abs(c.error(i)) <= curvature + c.transient * c.scale(i), "state " << i << " error " << c.error(i));
  }
}

// The rolling-resistance prior of paper_aug.toml (docs/observer.md sec. 11.7) is carried as the model's
// added rolling resistance f_r0 (obs::with_resistance_prior), which must be the resistance_total state held
// at its mean d0 = f_r0 (F_fz + F_rz), and must retard. At the equilibrium (X*, u*) of the model with the
// prior at 50 / 80 / 100 km/h (paper sensors, corrected profile, as the suite designs paper+aug):
// - h_prior(X*, u*) = h_0(X*, u*) + e d0, e the resistance_total column of the model without it
//   (disturbance_state_column): the moments -f_r0 F_kz R_k tanh(Omega_k R_k / v_s) are -w_k d0 R_k,
//   tanh = 1 - 2 exp(-2 Omega R / v_s) = 1 to double precision at these rim speeds (> 13 m/s, v_s =
//   0.1 m/s). Bound 1e-9 of |e d0| (rounding of two evaluation paths; h_prior itself is the
//   equilibrium's residual, below that);
// - the drive torque holding the speed grows by R_r d0 = R_r f_r0 m g (eq. (10): F_fz + F_rz = m g), the
//   sign a prior applied the wrong way round would flip. Bound 1e-9 relative (the equilibrium solve).
BOOST_AUTO_TEST_CASE(resistance_prior_is_the_total_resistance_at_its_mean) {
  const VehicleParams& p0 = test::gsxr1000();
  const Augmentation a = io::load_augmentation(test::source_path("data/augmentation/paper_aug.toml"));
  BOOST_REQUIRE(a.resistance_prior.on() && a.states.front().kind == Disturbance::resistance_total);
  BOOST_REQUIRE(p0.front_wheel.rolling_resistance == 0.0 && p0.rear_wheel.rolling_resistance == 0.0);
  const VehicleParams p = with_resistance_prior(p0, a);
  const StaticLoads sl = static_loads(p0);
  const double d0 = a.resistance_prior.rolling_resistance * (sl.F_fz + sl.F_rz);  // [N] 44.6
  const Model m0(p0, ModelConfig{}), mp(p, ModelConfig{});
  for (const double kph : {50.0, 80.0, 100.0}) {
    const double V = units::kph_to_mps(kph);
    const Equilibrium e0 = straight_running_equilibrium(p0, ModelConfig{}, V), ep = straight_running_equilibrium(p, ModelConfig{}, V);
    Data<double> dp, d0d;
    const State hp = h(mp, dp, ep.X, ep.u);
    const State h0 = h(m0, d0d, ep.X, ep.u);
    const State ed = disturbance_state_column(p0, ModelConfig{}, Disturbance::resistance_total, ep.X) * d0;
    const double gap = (hp - h0 - ed).cwiseAbs().maxCoeff(), size = ed.cwiseAbs().maxCoeff();
    const double dtau = ep.u(iu::tau_D) - e0.u(iu::tau_D), want = p0.rear_wheel.radius * d0;  // [N m]
    BOOST_TEST_MESSAGE(kph << " km/h: |h_prior - h_0 - e d0| " << gap << " of |e d0| " << size << "; drive torque +" << dtau
                           << " N m (R_r d0 " << want << ")");
    BOOST_TEST(size > 1.0);  // the column acts (rad/s^2 on the wheel speeds)
    BOOST_TEST(gap < 1e-9 * size);
    BOOST_TEST(std::abs(dtau - want) < 1e-9 * want);
  }
}

// The prior is the model's total f_r, used only for a vehicle file without one (docs/observer.md sec.
// 11.7): on the paper's data set (f_r = 0) it acts and sets both wheels to f_r0 (not f_r0 added to
// anything); on a file with its own f_r (0.015 on both wheels, or on one wheel only) it does not act,
// with_resistance_prior returns the file's values and prior_as_applied drops the prior, so nothing
// downstream carries it; an augmentation without a prior never acts.
BOOST_AUTO_TEST_CASE(resistance_prior_acts_only_on_a_vehicle_without_rolling_resistance) {
  const VehicleParams& p0 = test::gsxr1000();
  const Augmentation a = io::load_augmentation(test::source_path("data/augmentation/paper_aug.toml"));
  const double f_r0 = a.resistance_prior.rolling_resistance;  // [-] 0.015
  BOOST_REQUIRE(a.resistance_prior.on() && f_r0 > 0.0);
  BOOST_TEST(resistance_prior_acts(p0, a));
  const VehicleParams pm = with_resistance_prior(p0, a);
  BOOST_TEST(pm.front_wheel.rolling_resistance == f_r0);
  BOOST_TEST(pm.rear_wheel.rolling_resistance == f_r0);
  BOOST_TEST(prior_as_applied(p0, a).resistance_prior.on());
  VehicleParams both = p0, rear_only = p0;
  both.front_wheel.rolling_resistance = both.rear_wheel.rolling_resistance = 0.012;  // [-] the file's own, != f_r0
  rear_only.rear_wheel.rolling_resistance = 0.012;
  for (const VehicleParams* p : {&both, &rear_only}) {
    BOOST_TEST(!resistance_prior_acts(*p, a));
    const VehicleParams m = with_resistance_prior(*p, a);
    BOOST_TEST(m.front_wheel.rolling_resistance == p->front_wheel.rolling_resistance);
    BOOST_TEST(m.rear_wheel.rolling_resistance == p->rear_wheel.rolling_resistance);
    BOOST_TEST(!prior_as_applied(*p, a).resistance_prior.on());
    BOOST_TEST(prior_as_applied(*p, a).states.size() == a.states.size());  // only the prior is dropped
  }
  Augmentation none = a;
  none.resistance_prior = ResistancePrior{};
  BOOST_TEST(!resistance_prior_acts(p0, none));
  BOOST_TEST(with_resistance_prior(p0, none).front_wheel.rolling_resistance == 0.0);
}

namespace {
/// The augmented states but psi (decoupled: no gain, it integrates the psi_dot error), in order.
std::vector<int> states_but_psi(const AugmentedDesign& d) {
  std::vector<int> keep;
  for (int i = 0; i < d.states(); ++i)
    if (i != ix::psi) keep.push_back(i);
  return keep;
}

/// Slowest rate [1/s] over the modes of the discrete closed loop the suite runs (the filter form
/// z_k|k = (I - L C_a) A_d z_k-1|k-1 + ..., augmented_observer.cpp, at the sensor rate 1 / dt; psi
/// removed) in which one of `states` (augmented indices) takes part: its scaled eigenvector component
/// at least 10 % of the mode's largest scaled component (lateral_modes.hpp). A mode z of
/// (I - L C_a) A_d decays as |z|^(t / dt): rate ln|z| / dt.
double slowest_mode_of(const AugmentedDesign& d, const std::vector<int>& states) {
  const std::vector<Eigen::Index> keep = kept_states(d);
  const std::vector<int> but_psi = states_but_psi(d);
  BOOST_REQUIRE(std::equal(keep.begin(), keep.end(), but_psi.begin(), but_psi.end()));  // psi alone decoupled
  return slowest_rate(closed_loop_modes(d, d.L, keep), keep, states, 0.1);
}

/// The augmented index of the disturbance of `kind` in d (required present).
int disturbance_index(const AugmentedDesign& d, Disturbance kind) {
  for (int i = 0; i < d.augmentation.size(); ++i)
    if (d.augmentation.states[static_cast<std::size_t>(i)].kind == kind) return ix::n + i;
  BOOST_FAIL("disturbance missing");
  return -1;
}

/// Slowest rate [1/s] of the modes the longitudinal offset b_x (accel_bias_x) takes part in.
double slowest_offset_mode(const AugmentedDesign& d) {
  return slowest_mode_of(d, {disturbance_index(d, Disturbance::accel_bias_x)});
}
}  // namespace

// imu+aug's longitudinal offset b_x (f_x bias plus g times a static pitch) must settle before the
// suite's final window: data/weights/imu_aug.toml derives its v_x weight from tau <= 4.5 s
// (rate <= -3 / 13.5 s = -0.222 1/s: e^-3 of the paper initial estimate's force error left at the
// centre of the final window 12..15 s) for every mode b_x takes part in, at every schedule speed,
// in the discrete 200 Hz design the suite runs (measured -0.2255 1/s at 30 km/h, the slowest). With
// the reference weights (default.toml, v_x 1 (m/s)^2/s) the b_x-resistance mode is two orders slower
// (-0.0086 1/s at 80 km/h): the observer explains the f_x offset as process noise on v_x, and the
// suite's F_fx + F_rx carried m b_x (docs/observer.md sec. 11, "Longitudinal offset").
BOOST_AUTO_TEST_CASE(imu_aug_weights_settle_the_longitudinal_offset_within_the_run) {
  const VehicleParams& p = test::gsxr1000();
  const SensorSet set = sensors("imu");
  const Augmentation a = io::load_augmentation(test::source_path("data/augmentation/imu_aug.toml"));
  const DesignWeights w = io::load_weights(test::source_path("data/weights/imu_aug.toml"));
  for (double kph : {30.0, 50.0, 80.0, 100.0, 130.0}) {  // the suite's schedule speeds
    const AugmentedDesign d = design_augmented(p, design_observer(p, ModelConfig{}, set, units::kph_to_mps(kph), w), a);
    BOOST_REQUIRE_GT(d.dt, 0.0);  // discrete at the sensor rate, as the suite's (DesignOptions default)
    const double lam = slowest_offset_mode(d);
    BOOST_TEST_MESSAGE("  " << kph << " km/h: slowest b_x mode " << lam << " 1/s");
    BOOST_TEST(lam <= -3.0 / 13.5);
  }
  const double lam_ref =
      slowest_offset_mode(design_augmented(p, design_observer(p, ModelConfig{}, set, units::kph_to_mps(80.0)), a));
  BOOST_TEST_MESSAGE("  reference weights, 80 km/h: " << lam_ref << " 1/s");
  BOOST_TEST(lam_ref > -0.05);  // the cause: the reference v_x weight leaves the offset to a 100 s mode
  // The law behind the weight: the b_x mode's rate scales as 1 / sqrt(q_vx) (a 100x smaller weight,
  // a 10x faster mode; 1 / q_vx would give 100x). Bound [8, 12]: between the two laws by far, and
  // loose for the other modes' share in the mode (measured ratio 10.0 at 80 km/h).
  DesignWeights w_low;  // the reference weights but v_x 0.01 (m/s)^2/s
  w_low.q(ix::v_x) = 0.01;
  const double lam_low =
      slowest_offset_mode(design_augmented(p, design_observer(p, ModelConfig{}, set, units::kph_to_mps(80.0), w_low), a));
  BOOST_TEST_MESSAGE("  v_x weight 0.01, 80 km/h: " << lam_low << " 1/s, ratio " << lam_low / lam_ref);
  BOOST_TEST(lam_low / lam_ref >= 8.0);
  BOOST_TEST(lam_low / lam_ref <= 12.0);
  // The requirement bounds the weight: q_vx <= ~1.44e-3 at 30 km/h, the slowest speed; 1.5e-3 misses it.
  DesignWeights w_hi = w;
  w_hi.q(ix::v_x) = 1.5e-3;
  const double lam_hi =
      slowest_offset_mode(design_augmented(p, design_observer(p, ModelConfig{}, set, units::kph_to_mps(30.0), w_hi), a));
  BOOST_TEST_MESSAGE("  v_x weight 1.5e-3, 30 km/h: " << lam_hi << " 1/s");
  BOOST_TEST(lam_hi > -3.0 / 13.5);
}

namespace {
/// Slowest open-loop pole [1/s] (max real part of the base 14-state A at X*, psi removed) in which the
/// lean takes part with a scaled share >= 10 %: the model's own slow lean mode (capsize above ~40 km/h).
double slowest_open_loop_lean_pole(const AugmentedDesign& d) {
  std::vector<Eigen::Index> keep;
  for (int i = 0; i < ix::n; ++i)
    if (i != ix::psi) keep.push_back(i);
  const int jp = position_in(keep, ix::phi);
  double slowest = -1e300;
  for (const ScaledEigen& e : scaled_eigen(d, d.model.A, keep))  // S^-1 A S [1/s] on the base states
    if (e.share(jp) >= 0.1) slowest = std::max(slowest, e.value.real());
  return slowest;
}
}  // namespace

// imu+aug's lateral offset modes (docs/observer.md sec. 11.8): the longitudinal requirement applied to
// the lean and the lateral biases (every mode one of them takes part in with a share >= 10 % decays at
// <= -3 / 13.5 s = -0.222 1/s at every schedule speed, discrete 200 Hz design) cannot be met by any
// process weights at 50..130 km/h. Asserted:
// - today's weights miss it by four to five orders: the slowest is a yaw-gyro-bias mode (b_z with the
//   lean and the lateral forces of the steady turn it mimics), -4.9e-6 1/s at 80 km/h, bounded here
//   by -1e-3 (two orders below the old b_x mode's -0.0086, every speed, measured -6e-6..-3e-5);
// - the law: its rate scales as sqrt(q_b / q_lat) (q_lat the eight lateral base weights, q_b the three
//   lateral bias weights): 100x smaller lateral weights or 100x larger bias weights make it 10x faster
//   (bound [8, 12] as the b_x law's; 1 / q would give 100x);
// - the ceiling: as q_lat / q_b falls the mode's rate tends to the model's own slowest lean pole, the
//   capsize mode (-0.061 / -0.024 / -0.045 / -0.083 1/s at 50 / 80 / 100 / 130 km/h), which a filter
//   that trusts the model cannot beat: at q_lat x 1e-8, q_b x 100 (past the knee: a further 1e4 moves
//   it < 1 %) the slowest lateral mode is that pole within 1 % (measured 0.05..0.46 %, the residual of
//   the limit; 1 % identifies the pole, the next lateral mode being 17 to 100 times faster) and slower than
//   -0.222 1/s at 50..130 km/h; at 30 km/h, where the slowest lean pole is the weave's -0.32 1/s, it
//   is met at both points (-1.16 and -0.32 1/s). The b_x requirement is untouched by the lateral weights (longitudinal and lateral decouple
//   on the straight).
BOOST_AUTO_TEST_CASE(imu_aug_lateral_offset_modes_are_bounded_by_the_capsize_mode) {
  const VehicleParams& p = test::gsxr1000();
  const SensorSet set = sensors("imu");
  const Augmentation a = io::load_augmentation(test::source_path("data/augmentation/imu_aug.toml"));
  const DesignWeights w = io::load_weights(test::source_path("data/weights/imu_aug.toml"));
  const auto design = [&](double kph, const DesignWeights& wq, const Augmentation& aq) {
    return design_augmented(p, design_observer(p, ModelConfig{}, set, units::kph_to_mps(kph), wq), aq);
  };
  constexpr double kRequired = -3.0 / 13.5;  // [1/s]
  for (double kph : {30.0, 50.0, 80.0, 100.0, 130.0}) {
    const AugmentedDesign d = design(kph, w, a);
    BOOST_REQUIRE_EQUAL(lateral_offset_states(d).size(), 4u);  // phi, gyro_bias_x, gyro_bias_z, accel_bias_y
    const double lam = slowest_mode_of(d, lateral_offset_states(d));
    const double lam_bz = slowest_mode_of(d, {disturbance_index(d, Disturbance::gyro_bias_z)});
    const AugmentedDesign dc = design(kph, lateral_weights_scaled(w, 1e-8), lateral_bias_weights_scaled(a, 100.0));
    const double ceiling = slowest_mode_of(dc, lateral_offset_states(dc)), pole = slowest_open_loop_lean_pole(dc);
    const AugmentedDesign dd = design(kph, lateral_weights_scaled(w, 1e-10), lateral_bias_weights_scaled(a, 1e4));
    const double further = slowest_mode_of(dd, lateral_offset_states(dd)), lam_bx = slowest_offset_mode(dc);
    BOOST_TEST_MESSAGE("  " << kph << " km/h: slowest lateral mode " << lam << " 1/s (b_z " << lam_bz << "); at q_lat x 1e-8, q_b x 100 "
                       << ceiling << " (x 1e-10, x 1e4: " << further << "), open-loop lean pole " << pole << "; b_x " << lam_bx);
    BOOST_TEST(lam > kRequired);
    BOOST_TEST(lam == lam_bz);  // the yaw-gyro-bias mode is the slowest
    BOOST_TEST(lam > -1e-3);
    BOOST_TEST(lam_bx <= kRequired);  // the longitudinal requirement still holds
    if (kph == 30.0) {  // the slowest lean pole is the weave's, -0.32 1/s: met
      BOOST_TEST(ceiling <= kRequired);
      BOOST_TEST(further <= kRequired);
    } else {
      BOOST_TEST(std::abs(further - ceiling) <= 0.01 * std::abs(ceiling));  // past the knee
      BOOST_TEST(std::abs(ceiling - pole) <= 0.01 * std::abs(pole));
      BOOST_TEST(ceiling > kRequired);
    }
  }
  // The law at 80 km/h: 100x smaller lateral weights, or 100x larger lateral bias weights, give a 10x faster mode.
  const AugmentedDesign d0 = design(80.0, w, a);
  const double lam0 = slowest_mode_of(d0, lateral_offset_states(d0));
  const AugmentedDesign dl = design(80.0, lateral_weights_scaled(w, 1e-2), a), db = design(80.0, w, lateral_bias_weights_scaled(a, 100.0));
  const double ratio_lat = slowest_mode_of(dl, lateral_offset_states(dl)) / lam0;
  const double ratio_b = slowest_mode_of(db, lateral_offset_states(db)) / lam0;
  BOOST_TEST_MESSAGE("  80 km/h: ratio " << ratio_lat << " (q_lat / 100), " << ratio_b << " (q_b x 100)");
  for (double ratio : {ratio_lat, ratio_b}) {
    BOOST_TEST(ratio >= 8.0);
    BOOST_TEST(ratio <= 12.0);
  }
}

namespace {
/// Cramer-Rao standard deviations of the final state of a run (lean and lateral forces).
struct CramerRao {
  double phi = 0;   ///< [rad]
  double F_fy = 0;  ///< [N]
  double F_ry = 0;  ///< [N]
};

/// The Cramer-Rao bound of the final state after `T` [s] of samples of the imu set on the linear
/// augmented pair of `d` (its A_d, C_a; psi removed: decoupled) with a perfect model, no process
/// noise, no prior, and white measurement noise of the set's density at the sensor rate (variance
/// ND^2 / dt per sample, as the suite synthesizes it): the information of the initial state
/// W = sum_k (C Phi_k)^T R^-1 C Phi_k, P_T = Phi_N W^-1 Phi_N^T. Solved in scaled states x = S x_s
/// (W's condition ~1e9: relative error ~1e-7). With `prior` (n x n, diagonal, the augmented states'
/// prior covariance in state units^2) its information P_0^-1 is added to W: the Bayesian bound, the
/// posterior covariance of the linear-Gaussian model, P_T = Phi_N (W + P_0^-1)^-1 Phi_N^T.
CramerRao cramer_rao(const AugmentedDesign& d, const SensorSet& set, double T, const Eigen::MatrixXd* prior = nullptr) {
  const std::vector<int> keep = states_but_psi(d);
  const int r = static_cast<int>(keep.size()), m = static_cast<int>(d.model.C.rows());
  Eigen::MatrixXd Ad(r, r);  // r x r [-]: S^-1 A_d S, scaled transition over one sample
  Eigen::MatrixXd C(m, r);   // m x r [channel unit per scaled unit]: C_a S
  Eigen::VectorXd S(r);      // r [state unit]: the states' nominal scales
  Eigen::VectorXd r_inv(m);  // m [1 / channel unit^2]: R^-1 per sample, dt / ND^2 (ND [unit s^0.5])
  for (int j = 0; j < r; ++j) {
    S(j) = d.model.state_scale(keep[j]);
    for (int i = 0; i < r; ++i) Ad(i, j) = d.Ad(keep[i], keep[j]) * S(j);
    C.col(j) = d.model.C.col(keep[j]) * S(j);
  }
  for (int i = 0; i < r; ++i) Ad.row(i) /= S(i);
  for (int i = 0; i < m; ++i) r_inv(i) = d.dt / std::pow(set.channels[static_cast<std::size_t>(i)].noise_density, 2);
  const int N = static_cast<int>(std::lround(T / d.dt));
  Eigen::MatrixXd W = Eigen::MatrixXd::Zero(r, r);      // r x r [-]: information of the scaled initial state
  Eigen::MatrixXd Phi = Eigen::MatrixXd::Identity(r, r);  // r x r [-]: scaled transition to sample k
  for (int k = 0; k < N; ++k, Phi = Ad * Phi) W += (C * Phi).transpose() * r_inv.asDiagonal() * (C * Phi);
  if (prior)  // the prior's information on the scaled initial state: S_j^2 / P_0,jj (P_0 diagonal)
    for (int j = 0; j < r; ++j) W(j, j) += S(j) * S(j) / (*prior)(keep[j], keep[j]);
  // r x r [-]: covariance of the scaled final state (times S_i S_j in state units)
  const Eigen::MatrixXd P = Phi * W.ldlt().solve(Eigen::MatrixXd::Identity(r, r)) * Phi.transpose();
  const auto sigma = [&](int state) {  // [state unit]
    const int j = static_cast<int>(std::find(keep.begin(), keep.end(), state) - keep.begin());
    return std::sqrt(P(j, j)) * S(j);
  };
  return {sigma(ix::phi), sigma(ix::F_fy), sigma(ix::F_ry)};
}
}  // namespace

// What the imu set allows for the lean and lateral-force musts of imu+aug (|phi| < 0.05 deg,
// |F_fy|, |F_ry| < 2 N, static, on the straights) within the suite's 15 s run. A yaw-gyro bias reads
// as a steady turn and the lateral accelerometer bias as a lean, separable only through the wheels'
// gyroscopic share of the lean (docs/observer.md sec. 12, item 6). Two bounds of the final state from
// the run's samples (cramer_rao), both of the linear model with a perfect model and no process noise:
// - the Cramer-Rao bound: the smallest error variance of any unbiased estimator (it says nothing
//   about a biased one: a constant estimator has no spread);
// - the Bayesian bound, with the suite's time-varying filter's prior added as information
//   (time_varying_prior: the 14 states at their nominal magnitudes, the disturbances at imu_aug.toml's
//   physical prior_std, 0.01 rad/s on the gyro biases, 0.1 m/s^2 on f_y): the smallest mean-square
//   error, averaged over truths drawn from that prior, of any estimator that knows that prior and the
//   run's samples. At one fixed truth (the suite's biases are fixed values of data/sensors/imu.toml,
//   not draws from the prior) an estimator that happens to shrink toward it can do better.
// One confidence level for every check: 95 %, two-sided, |e| <= 1.96 sigma for a normal error. A must
// is reachable with 95 % confidence in principle iff 1.96 sigma <= must; otherwise an efficient
// unbiased estimator, or any estimator averaged over the prior's truths (the Gaussian posterior mean
// maximises P(|e| < c) for every c), misses it in more than 5 % of the runs. Measured Cramer-Rao
// sigma (phi [deg], F_fy, F_ry [N]): 50 km/h 0.010, 0.255, 0.257; 80 km/h 0.0557, 1.38, 1.44;
// 100 km/h 0.030, 0.745, 0.80. So at 80 km/h none of the three musts is reachable with 95 %
// confidence (lean met in 63 % of runs, forces in 85 / 83 %), at 50 km/h all are, and at 100 km/h the
// forces are but the lean is not (0.05 deg = 1.64 sigma: 90 %). The suite's imu+aug errors (the
// time-varying gain: lean 0.20..0.33 deg, F_fy 4.3..7.4 N, F_ry 5.1..8.7 N) are 3.8..20 times these
// sigma: the design's bias handling, not the sensors. The tightest margin of a verdict below is 19 % (100 km/h lean, 1.96 sigma against
// 0.05 deg), far above W's ~1e-7 relative error. The prior (5.7 deg on the lean, 10 mrad/s on b_z
// against the data's 0.2..0.5 mrad/s) moves the verdicts of neither bound, but it must lower every
// sigma: by about (sigma_data / sigma_prior)^2 on b_z, 4e-4..2.5e-3 relative (measured 2.6e-4 and up).
// Asserted: bayes < unbiased x (1 - 1e-5), 100 times W's relative error and 26 times below the
// smallest measured reduction, so a prior that went missing (the two equal) fails.
BOOST_AUTO_TEST_CASE(imu_set_lean_and_lateral_force_bounds_at_50_80_100kph) {
  const VehicleParams& p = test::gsxr1000();
  const SensorSet set = sensors("imu");
  const Augmentation a = io::load_augmentation(test::source_path("data/augmentation/imu_aug.toml"));
  const DesignWeights w = io::load_weights(test::source_path("data/weights/imu_aug.toml"));
  BOOST_REQUIRE(a.has_prior());
  constexpr double z95 = 1.96;  // two-sided 95 % quantile of the standard normal
  struct Expect {
    double kph;
    bool lean, forces;  // reachable with 95 % confidence
  };
  for (const Expect e : {Expect{50.0, true, true}, Expect{80.0, false, false}, Expect{100.0, false, true}}) {
    const AugmentedDesign d = design_augmented(p, design_observer(p, ModelConfig{}, set, units::kph_to_mps(e.kph), w), a);
    const Eigen::MatrixXd P0 = time_varying_prior(d);
    // the suite's run, 15 s at the sensor rate: the unbiased bound and the Bayesian one
    const CramerRao unbiased = cramer_rao(d, set, 15.0), bayes = cramer_rao(d, set, 15.0, &P0);
    BOOST_TEST_MESSAGE("after 15 s at " << e.kph << " km/h: phi " << unbiased.phi / units::kDeg << " deg (Bayesian "
                       << bayes.phi / units::kDeg << "), F_fy " << unbiased.F_fy << " N (" << bayes.F_fy << "), F_ry "
                       << unbiased.F_ry << " N (" << bayes.F_ry << "); reductions " << 1.0 - bayes.phi / unbiased.phi << ", "
                       << 1.0 - bayes.F_fy / unbiased.F_fy << ", " << 1.0 - bayes.F_ry / unbiased.F_ry);
    BOOST_TEST(bayes.phi < unbiased.phi * (1.0 - 1e-5));
    BOOST_TEST(bayes.F_fy < unbiased.F_fy * (1.0 - 1e-5));
    BOOST_TEST(bayes.F_ry < unbiased.F_ry * (1.0 - 1e-5));
    for (const CramerRao& cr : {unbiased, bayes}) {
      BOOST_TEST((z95 * cr.phi <= 0.05 * units::kDeg) == e.lean);
      BOOST_TEST((z95 * cr.F_fy <= 2.0) == e.forces);
      BOOST_TEST((z95 * cr.F_ry <= 2.0) == e.forces);
    }
  }
}
