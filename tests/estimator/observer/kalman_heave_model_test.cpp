// Tests of the Kalman filters' suspension heave mode (estimator/src/observer/kalman_heave_model.cpp,
// sensors.cpp's imu_heave_directions; docs/observer.md sec. 12.4): the mode's sampled response
// against its closed-form step response, its term in the IMU's specific force against values by
// hand, the EKF's Jacobians (Phi, C) against central differences with the error shrinking with the
// step, the 14 states' rows as the base model's bit for bit, and the filters running on it.
#define BOOST_TEST_MODULE kalman_heave_model_test
#include <boost/test/unit_test.hpp>

#include <cmath>
#include <limits>
#include <string>

#include "check_close.hpp"
#include "kalman_fixtures.hpp"
#include "moto/estimator/dynamics/model.hpp"
#include "moto/estimator/observer/kalman_heave_model.hpp"
#include "moto/io/weights_loader.hpp"
#include "random_states.hpp"

using namespace moto;
using moto::test::Tol;

// Heap allocations of this program counted while g_count is set (glibc: malloc interposed over
// __libc_malloc, which also serves operator new and Eigen; as augmented_tv_observer_test). Not under
// a sanitizer, which owns malloc.
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__) || !defined(__GLIBC__)
#define MOTO_NO_MALLOC_COUNT
#endif
#if defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(memory_sanitizer) || __has_feature(thread_sanitizer)
#define MOTO_NO_MALLOC_COUNT
#endif
#endif
#ifndef MOTO_NO_MALLOC_COUNT
static long g_mallocs = 0;
static bool g_count = false;
extern "C" void* __libc_malloc(std::size_t n);
extern "C" void* malloc(std::size_t n) {
  if (g_count) ++g_mallocs;
  return __libc_malloc(n);
}
#endif

namespace {
constexpr double kEps = std::numeric_limits<double>::epsilon();

/// The danger filters' weights (data/danger/kalman.toml: load transfer, the quasi-static pitch, the
/// crowns) with the heave mode derived from the realistic plant's suspension data in
/// docs/observer.md sec. 12.4 (omega 12.48 rad/s, zeta 0.494, s_0 = g / omega^2 = 63.0 mm).
obs::DesignWeights heave_weights() {
  obs::DesignWeights w = io::load_weights(test::source_path("data/danger/kalman.toml"));
  w.heave.on = true;
  w.heave.omega = 12.48;
  w.heave.zeta = 0.494;
  w.heave.s_0 = 0.0630;
  w.heave.q_s = 1.25e-5;
  w.heave.q_s_dot = 1.47e-3;
  return w;
}
ModelConfig danger_config(const obs::DesignWeights& w) {
  ModelConfig c;
  c.load_transfer = w.load_transfer;
  c.pitch_compliance = w.pitch_compliance;
  return c;
}
const VehicleParams& vehicle() { return test::gsxr1000(); }
}  // namespace

BOOST_AUTO_TEST_CASE(heave_step_is_the_modes_closed_form_step_response) {
  // Held load factor n = sec(30 deg) from rest: s(t) = s_ss (1 - e^{-zeta omega t} (cos(w_d t) +
  // zeta omega / w_d sin(w_d t))), s'(t) = s_ss omega^2 / w_d e^{-zeta omega t} sin(w_d t), s_ss =
  // s_0 (n - 1) = 9.75 mm, w_d = omega sqrt(1 - zeta^2) (a linear second-order system under a step:
  // the held step is exact for a held forcing). By hand at the first peak t_p = pi / w_d = 0.2896 s:
  // s = s_ss (1 + e^{-zeta pi / sqrt(1 - zeta^2)}) = s_ss x 1.1678 = 11.38 mm. 200 steps (1 s).
  // Bound: Phi_z and gamma from linear::zoh (Pade 13, ~1e-15 relative); a contracting recursion adds
  // at most that per step, 200 x 1e-15 x |s_ss| x (omega^2 / w_d = 14.4 for the rate): 1e-11 s_ss.
  const obs::DesignWeights w = heave_weights();
  const obs::HeaveKalmanModel m(vehicle(), danger_config(w), test::imu_set(), w);
  const double om = w.heave.omega, ze = w.heave.zeta, wd = om * std::sqrt(1.0 - ze * ze);
  const double n = 1.0 / std::cos(30.0 * M_PI / 180.0), s_ss = w.heave.s_0 * (n - 1.0);
  Eigen::Vector2d z = Eigen::Vector2d::Zero();
  double s_peak = 0.0;
  for (int k = 1; k <= 200; ++k) {
    z = m.heave_step(z, n);
    const double t = k * m.dt(), e = std::exp(-ze * om * t);
    const double s = s_ss * (1.0 - e * (std::cos(wd * t) + ze * om / wd * std::sin(wd * t)));
    const double s_dot = s_ss * om * om / wd * e * std::sin(wd * t);
    MOTO_CHECK_CLOSE(z(0), s, (Tol{0.0, 1e-11 * s_ss}), "s at step " + std::to_string(k));
    MOTO_CHECK_CLOSE(z(1), s_dot, (Tol{0.0, 1e-11 * s_ss * om * om / wd}), "s' at step " + std::to_string(k));
    s_peak = std::max(s_peak, z(0));
  }
  // The sampled peak lies within a sample of t_p: within s_ss omega^2 (dt / 2)^2 / 2 of the hand value.
  const double hand_peak = s_ss * (1.0 + std::exp(-ze * M_PI / std::sqrt(1.0 - ze * ze)));
  BOOST_TEST_MESSAGE("peak travel " << s_peak << " m, by hand " << hand_peak << " m");
  MOTO_CHECK_CLOSE(s_peak, hand_peak, (Tol{0.0, s_ss * om * om * 0.0025 * 0.0025 / 2.0}), "first peak");
  BOOST_TEST(s_peak > 0.011);  // compression (s > 0) under a load factor above 1
}

BOOST_AUTO_TEST_CASE(heave_reads_minus_its_acceleration_in_f_z_upright) {
  // Straight running at 80 km/h (the equilibrium: no rotation, F_y = 0, so n = 1 and z_Gr = z_O,
  // z_Gr' = 0, z_Gr'' = 0 to the equilibrium's residual): the heave adds -s'' along the sensor's z
  // and nothing along x, y. By hand at s = 10 mm, s' = 0.05 m/s: s'' = -2 zeta omega s' - omega^2 s
  // = -0.6165 - 1.5575 = -2.1740 m/s^2, so f_z reads 2.1740 m/s^2 more (a body below its rest
  // travel pushed up by its springs). Bound: the residual |h(X*)| ~ 1e-12 of its scales times s,
  // and the rounding of g + 2.17 (8 eps x 12 m/s^2).
  const obs::DesignWeights w = heave_weights();
  const ModelConfig cfg = danger_config(w);
  const obs::HeaveKalmanModel m(vehicle(), cfg, test::imu_set(), w);
  const Equilibrium eq = straight_running_equilibrium(vehicle(), cfg, units::kph_to_mps(80.0));
  Eigen::VectorXd x(obs::HeaveKalmanModel::kStates);
  x << eq.X, 0.010, 0.05;
  const Eigen::VectorXd dy = m.measure(x, eq.u) - m.base().measure(eq.X, eq.u);
  const double om = w.heave.omega, ze = w.heave.zeta;
  const double hand = 2.0 * ze * om * 0.05 + om * om * 0.010;
  BOOST_TEST_MESSAGE("f_z heave term " << dy(2) << " m/s^2, by hand " << hand);
  MOTO_CHECK_CLOSE(hand, 2.1740, (Tol{0.0, 5e-5}), "the hand value");
  const SensorSet& set = test::imu_set();  // f_x, f_y, f_z, w_x, w_y, w_z, wheel speeds (data/sensors/imu.toml)
  BOOST_TEST_REQUIRE((set.channels[2].channel == Channel::f_z));
  MOTO_CHECK_CLOSE(dy(2), hand, (Tol{0.0, 8 * kEps * 12.0 + 1e-9}), "f_z");
  for (int i : {0, 1, 3, 4, 5, 6, 7}) MOTO_CHECK_CLOSE(dy(i), 0.0, (Tol{0.0, 1e-9}), "channel " + std::to_string(i));
}

BOOST_AUTO_TEST_CASE(heave_directions_in_a_roll_by_hand) {
  // imu_heave_directions (sensors.hpp) upright, rolling at p = 1 rad/s and accelerating the roll at
  // 3 rad/s^2, no yaw, sensor axes the rear body's (data/sensors/imu.toml): z_Gr = Rx(phi) e_z =
  // (0, -sin phi, cos phi), so at phi = 0 z' = (0, -p, 0) and z'' = (0, -phi'', -p^2). By hand
  // M = [z'', 2 z', z] = [(0, -3, -1), (0, -2, 0), (0, 0, 1)]: the roll's Coriolis term 2 s' z'
  // reads in f_y, its centripetal s z'' in f_y and f_z. Bound: the jet's rounding, 8 eps x 3.
  const obs::DesignWeights w = heave_weights();
  State X = State::Zero(), Xd = State::Zero();
  X(ix::v_x) = 20.0;
  X(ix::phi_dot) = 1.0;
  Xd(ix::phi_dot) = 3.0;
  const Mat3<double> M = imu_heave_directions<double>(vehicle(), danger_config(w), test::imu_set(), X, Xd);
  Mat3<double> hand;
  hand << 0.0, 0.0, 0.0, -3.0, -2.0, 0.0, -1.0, 0.0, 1.0;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c)
      MOTO_CHECK_CLOSE(M(r, c), hand(r, c), (Tol{0.0, 8 * kEps * 3.0}), "M(" + std::to_string(r) + ", " + std::to_string(c) + ")");
}

BOOST_AUTO_TEST_CASE(the_states_rows_are_the_base_models_bit_for_bit) {
  // The heave does not act on the 14-state dynamics (kalman_heave_model.hpp): f, Phi and Qd of X are
  // the base model's, bit for bit, at random states; the travel does not enter them (Phi's upper
  // right block is zero).
  const obs::DesignWeights w = heave_weights();
  const ModelConfig cfg = danger_config(w);
  const obs::HeaveKalmanModel m(vehicle(), cfg, test::imu_set(), w);
  test::StateSampler smp(11);
  for (int i = 0; i < 5; ++i) {
    const State X = smp.state();
    const Input u = smp.input();
    Eigen::VectorXd x(obs::HeaveKalmanModel::kStates);
    x << X, smp.uniform(-0.03, 0.03), smp.uniform(-0.3, 0.3);
    obs::KalmanLinearization L, B;
    m.linearize(x, u, L);
    m.base().linearize(X, u, B);
    BOOST_CHECK_EQUAL((L.x_next.head<ix::n>() - B.x_next).cwiseAbs().maxCoeff(), 0.0);
    BOOST_CHECK_EQUAL((L.Phi.topLeftCorner<ix::n, ix::n>() - B.Phi).cwiseAbs().maxCoeff(), 0.0);
    BOOST_CHECK_EQUAL((L.Qd.topLeftCorner<ix::n, ix::n>() - B.Qd).cwiseAbs().maxCoeff(), 0.0);
    BOOST_CHECK_EQUAL((L.Phi.topRightCorner<ix::n, 2>().cwiseAbs().maxCoeff()), 0.0);
    BOOST_CHECK_EQUAL((m.propagate(x, u) - L.x_next).cwiseAbs().maxCoeff(), 0.0);
    // The prediction's C is the C of output() at the same point (one definition).
    BOOST_CHECK_EQUAL((m.output(x, u).C - L.C).cwiseAbs().maxCoeff(), 0.0);
  }
}

BOOST_AUTO_TEST_CASE(ekf_jacobians_are_exact_against_central_differences) {
  // C = dg/dx (16 columns) and the heave rows of Phi = df/dx against central differences of
  // measure() and propagate() at random states, steps h = 1e-3 and 1e-4 of each variable's scale.
  // C, Phi exact: the difference's error is its truncation, O(h^2) (down 100 fold per decade of h)
  // until the rounding floor eps |y| / h ~ 2e-16 x 12 / 1e-4 ~ 3e-11 of the row scale. Checked: at
  // the smaller step every entry within 1e-6 of its row's scale (the suspension-pitch test's bound),
  // and the largest error over the states shrinks at least 10 fold from h to h / 10 (a Jacobian
  // off by a term would leave an error that does not shrink).
  const obs::DesignWeights w = heave_weights();
  const ModelConfig cfg = danger_config(w);
  const obs::HeaveKalmanModel m(vehicle(), cfg, test::imu_set(), w);
  Eigen::Matrix<double, 16, 1> sc;  // variable scales: angles 1, v_x 30, rates 1..100, forces 1000, s 0.01, s' 0.1
  sc << 1, 1, 1, 30, 1, 1, 1, 1, 100, 100, 1000, 1000, 1000, 1000, 0.01, 0.1;
  test::StateSampler smp(29);
  for (int trial = 0; trial < 4; ++trial) {
    Eigen::VectorXd x(16);
    x << smp.state(), smp.uniform(-0.03, 0.03), smp.uniform(-0.3, 0.3);
    const Input u = smp.input();
    obs::KalmanLinearization L;
    m.linearize(x, u, L);
    const Eigen::VectorXd y0 = m.measure(x, u);
    double worst[2] = {0.0, 0.0};
    for (int k = 0; k < 2; ++k) {
      const double step = k == 0 ? 1e-3 : 1e-4;
      for (int j = 0; j < 16; ++j) {
        Eigen::VectorXd dx = Eigen::VectorXd::Zero(16);
        dx(j) = step * sc(j);
        const Eigen::VectorXd fdC = (m.measure(x + dx, u) - m.measure(x - dx, u)) / (2 * dx(j));
        const Eigen::VectorXd fdP = (m.propagate(x + dx, u) - m.propagate(x - dx, u)) / (2 * dx(j));
        for (int r = 0; r < L.C.rows(); ++r) {
          const double row = L.C.row(r).cwiseAbs().cwiseProduct(sc.transpose()).maxCoeff() + std::abs(y0(r));
          const double err = std::abs(L.C(r, j) - fdC(r)) * sc(j) / row;
          worst[k] = std::max(worst[k], err);
          if (k == 1)
            MOTO_CHECK_CLOSE(L.C(r, j) * sc(j), fdC(r) * sc(j), (Tol{0.0, 1e-6 * row}),
                             "trial " + std::to_string(trial) + " dy_" + std::to_string(r) + "/dx_" + std::to_string(j));
        }
        for (int r = ix::n; r < 16; ++r) {  // the heave rows: exact for the held step (header)
          const double row = sc(r);
          const double err = std::abs(L.Phi(r, j) - fdP(r)) * sc(j) / row;
          worst[k] = std::max(worst[k], err);
          if (k == 1)
            MOTO_CHECK_CLOSE(L.Phi(r, j) * sc(j), fdP(r) * sc(j), (Tol{0.0, 1e-6 * row}),
                             "trial " + std::to_string(trial) + " dz_" + std::to_string(r) + "/dx_" + std::to_string(j));
        }
      }
    }
    BOOST_TEST_MESSAGE("trial " << trial << ": largest relative error " << worst[0] << " at h = 1e-3, " << worst[1]
                                << " at 1e-4");
    BOOST_TEST(worst[1] <= 0.1 * worst[0]);
  }
  // The heave's own columns at upright straight running: df_z/ds = omega^2, df_z/ds' = 2 zeta omega
  // (the previous case's hand values per unit), within the equilibrium's residual.
  const Equilibrium eq = straight_running_equilibrium(vehicle(), cfg, units::kph_to_mps(80.0));
  Eigen::VectorXd x(16);
  x << eq.X, 0.0, 0.0;
  const obs::KalmanOutput o = m.output(x, eq.u);
  MOTO_CHECK_CLOSE(o.C(2, 14), w.heave.omega * w.heave.omega, (Tol{1e-12, 1e-9}), "df_z/ds");
  MOTO_CHECK_CLOSE(o.C(2, 15), 2.0 * w.heave.zeta * w.heave.omega, (Tol{1e-12, 1e-9}), "df_z/ds'");
}

BOOST_AUTO_TEST_CASE(filters_run_on_the_heave_model_and_keep_its_states) {
  // The EKF and UKF on the 16-state model: 200 samples of straight running at 80 km/h with the
  // base model's own measurements at the equilibrium (no travel, innovations at the noise-free
  // level): the travel stays at rest (|s| below a tenth of its prior's 6.3 mm) and both filters'
  // 14 states stay at the equilibrium within 1e-3 of their nominal scales.
  const obs::DesignWeights w = heave_weights();
  const ModelConfig cfg = danger_config(w);
  auto hm = std::make_shared<const obs::HeaveKalmanModel>(vehicle(), cfg, test::imu_set(), w);
  const Equilibrium eq = straight_running_equilibrium(vehicle(), cfg, units::kph_to_mps(80.0));
  const State N = obs::nominal_state_scale(vehicle());
  Eigen::VectorXd sd(16);
  sd << N, obs::heave_prior_scale(w.heave);
  const Eigen::MatrixXd P0 = sd.cwiseAbs2().asDiagonal();
  Eigen::VectorXd x0 = Eigen::VectorXd::Zero(16);
  x0.head<ix::n>() = eq.X;
  obs::ExtendedKalmanFilter ekf(hm, x0, P0);
  obs::UnscentedKalmanFilter ukf(hm, x0, P0);
  const Eigen::VectorXd y = hm->base().measure(eq.X, eq.u);
  for (int k = 0; k < 200; ++k) {
    ekf.step(eq.u, y);
    ukf.step(eq.u, y);
  }
  for (const Eigen::VectorXd& e : {ekf.estimate(), ukf.estimate()}) {
    BOOST_TEST(std::abs(e(14)) < 0.1 * obs::heave_prior_scale(w.heave)(0));
    BOOST_TEST(((e.head<ix::n>() - eq.X).cwiseQuotient(N)).cwiseAbs().maxCoeff() < 1e-3);
  }
}

#ifndef MOTO_NO_MALLOC_COUNT
namespace {
/// Heap allocations of 50 steps of the filter F on model m after 5 warm-up steps (buffers sized),
/// straight running at 80 km/h with a changing f_x.
template <class F>
long allocations(std::shared_ptr<const obs::KalmanModel> m, const Eigen::MatrixXd& P0) {
  const Equilibrium eq = straight_running_equilibrium(vehicle(), ModelConfig{}, units::kph_to_mps(80.0));
  Eigen::VectorXd x0 = Eigen::VectorXd::Zero(m->states());
  x0.head<ix::n>() = eq.X;
  F f(m, x0, P0);
  Eigen::VectorXd y = m->measure(x0, eq.u);
  for (int k = 0; k < 5; ++k) f.step(eq.u, y);
  g_mallocs = 0;
  g_count = true;
  for (int k = 0; k < 50; ++k) {
    y(0) += 1e-3;
    f.step(eq.u, y);
  }
  g_count = false;
  return g_mallocs;
}
}  // namespace
#endif

BOOST_AUTO_TEST_CASE(the_heave_adds_no_allocation_per_step) {
  // The heave's own code allocates nothing per step (its 14-state buffers are thread-local, its
  // algebra fixed-size): the EKF's step allocates exactly as often as on the base model (the base
  // filter's own per-step vectors, e.g. measure()'s result), the UKF's once more per extra sigma point
  // (33 instead of 29: each point's output vector, as the base model's measure_points). Counts are exact.
#ifdef MOTO_NO_MALLOC_COUNT
  BOOST_TEST_MESSAGE("allocation count not available in this build (sanitizer or not glibc)");
#else
  const obs::DesignWeights w = heave_weights();
  const ModelConfig cfg = danger_config(w);
  auto hm = std::make_shared<const obs::HeaveKalmanModel>(vehicle(), cfg, test::imu_set(), w);
  auto bm = std::make_shared<const obs::JourdainKalmanModel>(vehicle(), cfg, test::imu_set(), w);
  const State N = obs::nominal_state_scale(vehicle());
  Eigen::VectorXd sd(16);
  sd << N, obs::heave_prior_scale(w.heave);
  const Eigen::MatrixXd P0h = sd.cwiseAbs2().asDiagonal(), P0b = N.cwiseAbs2().asDiagonal();
  const long eh = allocations<obs::ExtendedKalmanFilter>(hm, P0h), eb = allocations<obs::ExtendedKalmanFilter>(bm, P0b);
  const long uh = allocations<obs::UnscentedKalmanFilter>(hm, P0h), ub = allocations<obs::UnscentedKalmanFilter>(bm, P0b);
  BOOST_TEST_MESSAGE("allocations in 50 steps: EKF " << eh << " (base " << eb << "), UKF " << uh << " (base " << ub << ")");
  BOOST_TEST(eh == eb);
  BOOST_TEST(uh == ub + 50 * (33 - 29));
#endif
}
