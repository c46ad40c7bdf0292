// Tests of the quasi-static suspension pitch in the IMU measurement model
// (estimator/src/suspension_pitch.cpp, the pitched rear body of sensors.cpp; docs/observer.md
// sec. 12.2): the pitch and the IMU channels against values computed by hand at a braking state,
// theta_dot as the rate of theta along X_dot = h(X, u), the exact output Jacobians against central
// differences, and the configuration's refusals.
#define BOOST_TEST_MODULE suspension_pitch_test
#include <boost/test/unit_test.hpp>

#include <cmath>
#include <cstring>
#include <limits>
#include <string>

#include "check_close.hpp"
#include "moto/estimator/dynamics/algorithms.hpp"
#include "moto/estimator/dynamics/model.hpp"
#include "moto/estimator/dynamics/model_data.hpp"
#include "moto/estimator/equilibrium.hpp"
#include "moto/estimator/output_map_loads.hpp"
#include "moto/estimator/sensors.hpp"
#include "moto/estimator/suspension_pitch.hpp"
#include "moto/io/sensor_loader.hpp"
#include "random_states.hpp"
#include "vehicles.hpp"

using namespace moto;
using moto::test::Tol;

namespace {
constexpr double kEps = std::numeric_limits<double>::epsilon();
/// c_theta of data/danger/kalman.toml [rad/N] (identified on the realistic plant, docs/observer.md sec. 12.2).
constexpr double kCTheta = 8.5e-5;

SensorSet imu_set() { return io::load_sensor_set(test::source_path("data/sensors/imu.toml")); }

ModelConfig pitched(ModelConfig c = {}) {
  c.pitch_compliance = kCTheta;
  return c;
}
/// C, D of linearize_outputs at (X, u) against central differences of measure(): steps 1e-6 of each
/// variable's scale sc, bound 1e-6 of the row scale (sensors_test's argument); y0 against measure().
void check_output_jacobian(const VehicleParams& p, const ModelConfig& cfg, const SensorSet& set, const State& X,
                           const Input& u, const std::string& what) {
  Eigen::Matrix<double, 18, 1> sc;
  sc << 1, 1, 1, 30, 1, 1, 1, 1, 100, 100, 1000, 1000, 1000, 1000, 30, 300, 300, 300;
  const OutputLinearization O = linearize_outputs(p, cfg, set, X, u);
  MOTO_CHECK_CLOSE_MAT(O.y0, measure(p, cfg, set, X, u), (Tol{1e-12, 1e-12}), what + " value");
  Eigen::MatrixXd J(set.size(), 18);
  J << O.C, O.D;
  Eigen::Matrix<double, 18, 1> z;
  z << X, u;
  const auto y_at = [&](const Eigen::Matrix<double, 18, 1>& zz) {
    return measure(p, cfg, set, State(zz.head<14>()), Input(zz.tail<4>()));
  };
  for (int j = 0; j < 18; ++j) {
    const Eigen::Matrix<double, 18, 1> dz = Eigen::Matrix<double, 18, 1>::Unit(j) * (1e-6 * sc(j));
    const Eigen::VectorXd fd = (y_at(z + dz) - y_at(z - dz)) / (2 * dz(j));
    for (int r = 0; r < set.size(); ++r) {
      const double row = J.row(r).cwiseAbs().cwiseProduct(sc.transpose()).maxCoeff() + std::abs(O.y0(r));
      MOTO_CHECK_CLOSE(J(r, j) * sc(j), fd(r) * sc(j), Tol{0.0, 1e-6 * row},
                       what + " dy_" + to_string(set.channels[r].channel) + "/dz_" + std::to_string(j));
    }
  }
}
}  // namespace

BOOST_AUTO_TEST_CASE(pitch_and_imu_against_hand_values_at_a_braking_state) {
  // Upright straight running at 25 m/s, heading 0, no rotation; front braking 2500 N, rear drive
  // 100 N, decelerating at 8 m/s^2 with the front force still growing (4000 N/s).
  const VehicleParams& p = test::gsxr1000_rolling();
  const StaticLoads s = static_loads(p);
  State X = State::Zero(), Xd = State::Zero();
  X(ix::v_x) = 25.0;
  X(ix::F_fx) = -2500.0;
  X(ix::F_rx) = 100.0;
  Xd(ix::v_x) = -8.0;
  Xd(ix::F_fx) = -4000.0;
  Xd(ix::F_rx) = 200.0;
  X(ix::thf_dot) = 25.0 / p.front_wheel.radius;  // rolling: Omega R = v
  X(ix::thr_dot) = 25.0 / p.rear_wheel.radius;
  // By hand, in the form of load_transfer.hpp: m a_x = F_fx + F_rx - D, D the drag (backwards
  // positive) at height h; the rolling-resistance moments about the axles at the eq. (10) loads
  // M_y = -sum f_r F_z^s R tanh(Omega R / v_s) (tanh(250) = 1 in double, and its slope 1 - tanh^2 = 0),
  // a couple: dF = -(D h + m a_x h_m - M_y) / w, theta = c dF; the rates likewise (Omega' = 0 here).
  const double w = p.l_f + p.l_r, c_d = 0.5 * p.rho_air * p.C_d * p.A_v, v = 25.0;
  const double D = c_d * v * v, D_dot = 2.0 * c_d * v * Xd(ix::v_x);
  const double M_y = -0.015 * (s.F_fz * p.front_wheel.radius + s.F_rz * p.rear_wheel.radius);
  const double max = X(ix::F_fx) + X(ix::F_rx) - D;
  const double max_dot = Xd(ix::F_fx) + Xd(ix::F_rx) - D_dot;
  const double dF = -(D * p.h + max * s.h_m - M_y) / w, dF_dot = -(D_dot * p.h + max_dot * s.h_m) / w;
  const SuspensionPitch<double> sp = suspension_pitch<double>(p, pitched(), X, Xd);
  // Round-off: ~10 operations on terms up to 3e3 N m, each within eps of it; over w ~ 1.4 m.
  MOTO_CHECK_CLOSE(sp.dF_z, dF, (Tol{0.0, 32 * kEps * 3e3}), "dF_z");
  MOTO_CHECK_CLOSE(sp.theta, kCTheta * dF, (Tol{0.0, 32 * kEps * 3e3 * kCTheta}), "theta");
  MOTO_CHECK_CLOSE(sp.theta_dot, kCTheta * dF_dot, (Tol{0.0, 32 * kEps * 5e3 * kCTheta}), "theta_dot");
  BOOST_TEST(sp.theta > 0.05);  // nose down by ~5.6 deg under ~0.9 g of braking force
  // The IMU (mount axes = rear-body axes, data/sensors/imu.toml): the rear body is at rest in
  // rotation, so a_S = (v_x_dot, 0, 0) and in the pitched axes Ry(theta)^T (a_S + g z):
  // f_x = cos(theta) a_x - sin(theta) g, f_z = sin(theta) a_x + cos(theta) g; w = (0, theta_dot, 0).
  const SensorSet set = imu_set();
  const Eigen::VectorXd y = output_map<double>(p, pitched(), set, X, Xd);
  const double th = sp.theta, a = Xd(ix::v_x), g = p.g;
  const double want[6] = {std::cos(th) * a - std::sin(th) * g, 0.0, std::sin(th) * a + std::cos(th) * g,
                          0.0, sp.theta_dot, 0.0};
  for (int i = 0; i < 6; ++i)  // channels f_x, f_y, f_z, w_x, w_y, w_z first in imu.toml
    MOTO_CHECK_CLOSE(y(i), want[i], (Tol{0.0, 8 * kEps * g}), std::string("channel ") + to_string(set.channels[i].channel));
  // Without the option the same state reads the unpitched a_x and g, and w_y = 0.
  const Eigen::VectorXd y0 = output_map<double>(p, ModelConfig{}, set, X, Xd);
  BOOST_CHECK_EQUAL(y0(0), a);
  BOOST_CHECK_EQUAL(y0(2), g);
  BOOST_CHECK_EQUAL(y0(4), 0.0);
}

BOOST_AUTO_TEST_CASE(transfer_is_the_models_own_load_with_rolling_resistance) {
  // dF_z against the Jourdain model's front load with ModelConfig::load_transfer (compute_tyre_forces:
  // eq. (10) plus its transfer, with f_r = 0.015 and the rolling-resistance couple at Omega = thf_dot,
  // thr_dot) at random states, both formulations, and at slow rolling (Omega R = 0.5 v_s: tanh = 0.46,
  // so the couple's Omega dependence counts). Same operations on the same inputs; bound: round-off of
  // ~10 operations on terms up to 3e3 N, 64 eps x 3e3 N. A diverging copy (the old force law
  // -f_r F_z^s tanh(v / v_s) inside a_x, no couple) differs by up to f_r m g (h_m + R) / w, 6..27 N here.
  const VehicleParams& p = test::gsxr1000_rolling();
  BOOST_TEST_REQUIRE(p.front_wheel.rolling_resistance > 0.0);
  const StaticLoads s = static_loads(p);
  test::StateSampler smp(73);
  for (const Formulation f : {Formulation::body, Formulation::inertial}) {
    ModelConfig cfg = pitched();
    cfg.formulation = f;
    cfg.load_transfer = true;
    const Model m(p, cfg);
    for (int i = 0; i < 21; ++i) {
      State X = smp.state();
      if (i == 20) {  // slow rolling
        X(ix::thf_dot) = 0.5 * p.front_wheel.rolling_sign_speed / p.front_wheel.radius;
        X(ix::thr_dot) = 0.5 * p.rear_wheel.rolling_sign_speed / p.rear_wheel.radius;
      }
      Data<double> d;
      const State Xd = h<double>(m, d, X, smp.input());
      const SuspensionPitch<double> sp = suspension_pitch<double>(p, cfg, X, Xd);
      MOTO_CHECK_CLOSE(sp.dF_z, d.tyre[kFront].Fz - s.F_fz, (Tol{0.0, 64 * kEps * 3e3}),
                       std::string(to_string(f)) + " sample " + std::to_string(i));
    }
  }
}

BOOST_AUTO_TEST_CASE(theta_dot_is_the_rate_of_theta_along_the_state_derivative) {
  // theta_dot = grad theta . X_dot, so along the line X + t X_dot (X_dot = h(X, u), which has
  // psi' = psi_dot and phi' = phi_dot) the central difference of theta with step e = 1e-5 s must
  // give it: truncation e^2/6 |theta'''| with theta''' ~ |theta| (|X_dot| / |X|)^3 <= 1e-3 (V/sigma ~ 1e2
  // 1/s on the forces), round-off eps |theta| / e ~ 2e-12 rad/s: bound 1e-6 of |theta_dot| + 1e-9 rad/s.
  const VehicleParams& p = test::gsxr1000_rolling();
  test::StateSampler smp(71);
  for (const Formulation f : {Formulation::body, Formulation::inertial}) {
    ModelConfig cfg = pitched();
    cfg.formulation = f;
    for (int i = 0; i < 21; ++i) {
      State X = smp.state();
      if (i == 20) {  // slow rolling, Omega R = 0.5 v_s: the couple's rate (tanh' = 0.79) counts
        X(ix::thf_dot) = 0.5 * p.front_wheel.rolling_sign_speed / p.front_wheel.radius;
        X(ix::thr_dot) = 0.5 * p.rear_wheel.rolling_sign_speed / p.rear_wheel.radius;
      }
      const State Xd = h<double>(p, cfg, X, smp.input());
      const double e = 1e-5;
      const auto theta_at = [&](double t) { return suspension_pitch<double>(p, cfg, State(X + t * Xd), Xd).theta; };
      const double fd = (theta_at(e) - theta_at(-e)) / (2 * e);
      const double got = suspension_pitch<double>(p, cfg, X, Xd).theta_dot;
      MOTO_CHECK_CLOSE(got, fd, (Tol{1e-6, 1e-9}), std::string(to_string(f)) + " sample " + std::to_string(i));
    }
  }
}

BOOST_AUTO_TEST_CASE(imu_jacobian_with_pitch_matches_central_differences) {
  // C, D of y = g(X, h(X, u)) with the pitched IMU (exact forward AD through suspension_pitch and
  // through X_dot = h) against central differences of measure(): steps 1e-6 of each variable's
  // scale, bound 1e-6 of the row scale (sensors_test's argument; theta is smooth in every variable
  // away from the transfer's clamps, which these samples do not reach: |dF_z| <= 1.2 kN < 1.46 kN).
  const VehicleParams& p = test::gsxr1000_rolling();
  const SensorSet set = imu_set();
  test::StateSampler smp(72);
  for (const bool transfer : {false, true})
    for (const Formulation f : {Formulation::body, Formulation::inertial}) {
      ModelConfig cfg = pitched();
      cfg.load_transfer = transfer;
      cfg.formulation = f;
      for (int i = 0; i < 4; ++i) {
        const State X = smp.state();
        const Input u = smp.input();
        check_output_jacobian(p, cfg, set, X, u, std::string(to_string(f)) + (transfer ? " transfer" : ""));
      }
    }
}

BOOST_AUTO_TEST_CASE(gyro_only_set_with_pitch_reads_the_state_derivative) {
  // A set of gyros alone (no accelerometer) reads theta_dot, hence X_dot = h(X, u), when the pitch is
  // on: measure() must equal output_map at X_dot = h (not at X_dot = 0), and the exact Jacobian C, D
  // must carry the X_dot chain: against central differences of measure() (steps and bound of
  // imu_jacobian_with_pitch_matches_central_differences). Off, the set needs no X_dot.
  const VehicleParams& p = test::gsxr1000_rolling();
  SensorSet set = imu_set();
  set.channels.erase(set.channels.begin(), set.channels.begin() + 3);  // imu.toml: f_x, f_y, f_z first
  set.channels.resize(3);                                                // w_x, w_y, w_z
  BOOST_TEST_REQUIRE((set.channels[1].channel == Channel::w_y));
  BOOST_TEST(!set.needs_state_derivative(ModelConfig{}));
  BOOST_TEST(set.needs_state_derivative(pitched()));
  test::StateSampler smp(74);
  for (const Formulation f : {Formulation::body, Formulation::inertial}) {
    ModelConfig cfg = pitched();
    cfg.formulation = f;
    for (int i = 0; i < 4; ++i) {
      const State X = smp.state();
      const Input u = smp.input();
      const Eigen::VectorXd y = measure(p, cfg, set, X, u);
      const Eigen::VectorXd want = output_map<double>(p, cfg, set, X, h<double>(p, cfg, X, u));
      BOOST_CHECK_EQUAL_COLLECTIONS(y.data(), y.data() + y.size(), want.data(), want.data() + want.size());
      // The pitch rate is not zero at these states (the difference the X_dot chain makes).
      BOOST_TEST(std::abs(suspension_pitch<double>(p, cfg, X, h<double>(p, cfg, X, u)).theta_dot) > 0.0);
      check_output_jacobian(p, cfg, set, X, u, std::string(to_string(f)) + " gyro-only");
    }
  }
}

BOOST_AUTO_TEST_CASE(output_map_with_given_static_loads_is_output_map_bitwise) {
  // output_map with p's eq. (10) loads given (output_map_loads.hpp, the Kalman models' sigma-point
  // passes: a Model's `loads`) against output_map deriving them (static_loads(p) per call): bitwise
  // equal, pitch on and off, both formulations, both vehicles, double and the LinScalar pass of the
  // output Jacobian (values and all 18 derivative directions). And the loads given are the ones
  // read: a front static load 1 N off moves the pitched outputs (an overload that ignored them
  // and derived its own would pass the first check only).
  const SensorSet set = imu_set();
  test::StateSampler smp(75);
  for (const VehicleParams* p : {&test::gsxr1000(), &test::gsxr1000_rolling()}) {
    const Model model(*p, ModelConfig{});
    for (const Formulation f : {Formulation::body, Formulation::inertial}) {
      for (const bool pitch : {false, true}) {
        ModelConfig cfg = pitch ? pitched() : ModelConfig{};
        cfg.formulation = f;
        for (int i = 0; i < 4; ++i) {
          const State X = smp.state();
          const Input u = smp.input();
          const State Xd = h<double>(*p, cfg, X, u);
          const Eigen::VectorXd want = output_map<double>(*p, cfg, set, X, Xd);
          const Eigen::VectorXd got = output_map<double>(*p, model.loads, cfg, set, X, Xd);
          BOOST_REQUIRE_EQUAL(got.size(), want.size());
          BOOST_CHECK(std::memcmp(got.data(), want.data(), sizeof(double) * want.size()) == 0);
          StateT<LinScalar> Xl, Xdl;
          for (int k = 0; k < ix::n; ++k) {
            Xl(k) = LinScalar::variable(X(k), k);
            Xdl(k) = LinScalar(Xd(k));
            Xdl(k).d[k] = 0.5;  // a tangent on X_dot too, so the pitch rate's chain is carried
          }
          const VecX<LinScalar> wl = output_map<LinScalar>(*p, cfg, set, Xl, Xdl);
          const VecX<LinScalar> gl = output_map<LinScalar>(*p, model.loads, cfg, set, Xl, Xdl);
          for (int r = 0; r < wl.size(); ++r) {
            BOOST_CHECK(std::memcmp(&gl(r).v, &wl(r).v, sizeof(double)) == 0);
            BOOST_CHECK(std::memcmp(gl(r).d.data(), wl(r).d.data(), sizeof(double) * gl(r).d.size()) == 0);
          }
          StaticLoads off = model.loads;
          off.F_fz += 1.0;
          const Eigen::VectorXd moved = output_map<double>(*p, off, cfg, set, X, Xd);
          if (pitch) BOOST_CHECK(std::memcmp(moved.data(), want.data(), sizeof(double) * want.size()) != 0);
          else BOOST_CHECK(std::memcmp(moved.data(), want.data(), sizeof(double) * want.size()) == 0);  // not read
        }
      }
    }
  }
}

BOOST_AUTO_TEST_CASE(pitch_rows_of_the_jacobian_are_not_zero) {
  // The pitch couples the gyro w_y to the longitudinal forces: dw_y/dF_fx is c_theta h_m / w times
  // the force rates' dependence, and df_x/dF_fx gains -g c_theta h_m / w (the gravity of the pitch).
  // Without pitch, f_x depends on F_fx only through v_x_dot, and w_y not through the force at a
  // state without rotation; the difference is what the option adds (guards a dropped chain).
  const VehicleParams& p = test::gsxr1000();
  const SensorSet set = imu_set();
  const Equilibrium eq = straight_running_equilibrium(p, ModelConfig{}, 25.0);
  const OutputLinearization on = linearize_outputs(p, pitched(), set, eq.X, eq.u);
  const OutputLinearization off = linearize_outputs(p, ModelConfig{}, set, eq.X, eq.u);
  const StaticLoads s = static_loads(p);
  const double dth_dF = kCTheta * s.h_m / (p.l_f + p.l_r);  // [rad/N] -d theta / d F_fx, upright
  // f_x = cos(theta) a_x - sin(theta) g, d theta / dF_fx = -dth_dF: the on-off difference is
  // g cos(theta) dth_dF + (cos(theta) - 1) da_x/dF_fx (a_x = 0 here). At the drag's theta ~ -8e-3 rad
  // the second term and the cos are within 4e-4 of the first: bound 1e-3 of it.
  MOTO_CHECK_CLOSE(on.C(0, ix::F_fx) - off.C(0, ix::F_fx), p.g * dth_dF, (Tol{1e-3, 0.0}), "df_x/dF_fx extra");
  // w_y = theta_dot = -c_theta N' / w sees F_fx through the force's own rate F_fx' = r (F_fx^ss - F_fx),
  // r = V_ref / sigma_x (eq. (9) as corrected, V_ref = v upright without rotation), and through the
  // drag's rate: dw_y/dF_fx = dth_dF r + c_theta (h_m - h) 2 c_d v (dv'/dF_fx) / w, dv'/dF_fx ~ 1/m
  // (f_r = 0 on this vehicle: no couple). The drag part relative to the first is
  // |h_m - h| / h_m 2 c_d v / (m r), below `rel` (asserted); bound 3 rel (dv'/dF_fx within 3x of 1/m).
  const double r = eq.speed / p.front_wheel.sigma_x;  // [1/s]
  const double rel = std::abs(s.h_m - p.h) / s.h_m * 2.0 * 0.5 * p.rho_air * p.C_d * p.A_v * eq.speed / (s.m * r);
  BOOST_TEST_REQUIRE(rel < 1e-3);
  MOTO_CHECK_CLOSE(on.C(4, ix::F_fx), dth_dF * r, (Tol{3 * rel + 1e-12, 0.0}), "dw_y/dF_fx");  // + AD round-off
  BOOST_CHECK_EQUAL(off.C(4, ix::F_fx), 0.0);
}

BOOST_AUTO_TEST_CASE(config_refuses_a_negative_or_non_finite_compliance) {
  ModelConfig c;
  BOOST_CHECK_NO_THROW(validate(c));
  c.pitch_compliance = -1e-6;
  BOOST_CHECK_THROW(validate(c), std::invalid_argument);
  c.pitch_compliance = std::numeric_limits<double>::quiet_NaN();
  BOOST_CHECK_THROW(validate(c), std::invalid_argument);
  c.pitch_compliance = std::numeric_limits<double>::infinity();
  BOOST_CHECK_THROW(validate(c), std::invalid_argument);
}
