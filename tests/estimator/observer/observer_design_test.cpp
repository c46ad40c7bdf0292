// Tests of the observer design chain (estimator/src/observer/design.cpp, observability_report.cpp,
// weights.cpp; docs/observer.md sec. 3) at 80 km/h with the paper's and the IMU sensor sets: Hurwitz observer on the
// detectable part, psi undetectable with an exactly zero gain row, Riccati residuals, the weak
// forward-speed mode and its removal by wheel-speed sensors, the sampled (ZOH + DARE) design, and
// the refusals (unknown channel, negative noise density, speed out of range, singular R).
#define BOOST_TEST_MODULE observer_design_test
#include <boost/test/unit_test.hpp>

#include <Eigen/Eigenvalues>
#include <algorithm>

#include "check_close.hpp"
#include "moto/estimator/observer/design.hpp"
#include "moto/estimator/units.hpp"
#include "moto/io/sensor_loader.hpp"
#include "vehicles.hpp"

using namespace moto;
using moto::test::Tol;

namespace {
constexpr double kV80 = units::kph_to_mps(80.0);  // [m/s]

SensorSet paper_set() { return io::load_sensor_set(test::source_path("data/sensors/paper.toml")); }
SensorSet imu_set() { return io::load_sensor_set(test::source_path("data/sensors/imu.toml")); }

const obs::ObserverDesign& paper80() {
  static const obs::ObserverDesign d = obs::design_observer(test::gsxr1000(), ModelConfig{}, paper_set(), kV80);
  return d;
}
const obs::ObserverDesign& imu80() {
  static const obs::ObserverDesign d = obs::design_observer(test::gsxr1000(), ModelConfig{}, imu_set(), kV80);
  return d;
}

bool contains(const std::vector<int>& v, int i) { return std::find(v.begin(), v.end(), i) != v.end(); }

template <class F>
void check_throws_with(F&& f, const std::string& needle, const std::string& what) {
  bool thrown = false;
  try {
    f();
  } catch (const std::exception& e) {
    thrown = true;
    const std::string msg = e.what();
    BOOST_CHECK_MESSAGE(msg.find(needle) != std::string::npos, what + ": message '" + msg + "' lacks '" + needle + "'");
    BOOST_CHECK_MESSAGE(msg.find('\n') == std::string::npos, what + ": message is not one line");
  }
  BOOST_CHECK_MESSAGE(thrown, what + ": no exception");
}
}  // namespace

BOOST_AUTO_TEST_CASE(paper_sensors_observer_is_hurwitz_on_the_detectable_part) {
  const obs::ObserverDesign& d = paper80();
  BOOST_REQUIRE_EQUAL(d.observer_eigenvalues.size(), 13);  // 14 states minus psi
  for (Eigen::Index i = 0; i < d.observer_eigenvalues.size(); ++i)
    BOOST_CHECK_MESSAGE(d.observer_eigenvalues(i).real() < 0.0, "observer eigenvalue " << d.observer_eigenvalues(i));
  // Independent check of the reported eigenvalues: eig(A - G C) of the full 14-state observer is
  // the detectable part plus A(psi, psi) = 0 (block triangular). Its largest real part besides
  // the psi zero must equal slowest_pole(); tolerance: eigenvalue error ~ kappa eps ||A - G C||
  // ~ 1e3 * 1e-16 * 1e4, far below 1e-6 absolute on a value of order 0.6.
  const Eigen::VectorXcd ev = Eigen::EigenSolver<Eigen::MatrixXd>(d.A - d.G * d.C, false).eigenvalues();
  double slow = -1e300;
  int near_zero = 0;
  for (Eigen::Index i = 0; i < ev.size(); ++i) {
    if (std::abs(ev(i)) < 1e-9) ++near_zero;
    else slow = std::max(slow, ev(i).real());
  }
  BOOST_CHECK_EQUAL(near_zero, 1);  // the psi integrator, open loop
  MOTO_CHECK_CLOSE(slow, d.slowest_pole(), Tol{0.0, 1e-6}, "slowest pole from eig(A - G C)");
}

BOOST_AUTO_TEST_CASE(psi_is_undetectable_and_gets_no_gain) {
  const obs::ObserverDesign& d = paper80();
  BOOST_REQUIRE_EQUAL(d.undetectable_states.size(), 1u);
  BOOST_CHECK_EQUAL(d.undetectable_states[0], ix::psi);
  BOOST_CHECK_EQUAL(d.undetectable_eigenvalues(0), 0.0);  // A(psi, psi) = 0 exactly (AD)
  // The rows are exactly zero, not small: the state was left out of the design.
  for (int j = 0; j < d.outputs(); ++j) BOOST_CHECK_EQUAL(d.G(ix::psi, j), 0.0);
  BOOST_REQUIRE(d.discrete);
  for (int j = 0; j < d.outputs(); ++j) {
    BOOST_CHECK_EQUAL(d.discrete->L(ix::psi, j), 0.0);
    BOOST_CHECK_EQUAL(d.discrete->L_predictor(ix::psi, j), 0.0);
  }
  const obs::ObservabilityReport& r = d.observability;
  BOOST_CHECK(!r.detectable);          // psi: eigenvalue 0, PBH-unobservable
  BOOST_CHECK(r.detectable_reduced);   // everything else is
  BOOST_CHECK(r.unobservable_states == std::vector<int>{ix::psi});
  BOOST_CHECK(r.decoupled_states == std::vector<int>{ix::psi});
  // The IMU set (body formulation) cannot see heading either.
  BOOST_CHECK(imu80().undetectable_states == std::vector<int>{ix::psi});
  for (int j = 0; j < imu80().outputs(); ++j) BOOST_CHECK_EQUAL(imu80().G(ix::psi, j), 0.0);
}

BOOST_AUTO_TEST_CASE(heading_is_decoupled_at_every_speed_of_the_range) {
  // Regression: at 125 and 130 km/h the AD psi column of A held rounding residues (<= 7e-13) and,
  // with exact-zero decoupling only, the design refused heading as coupled but undetectable.
  // Every 5 km/h from 10 to 250 km/h, both sensor sets: psi is the one undetectable state.
  for (double kph = 10.0; kph <= 250.0 + 1e-9; kph += 5.0)
    for (const SensorSet& set : {paper_set(), imu_set()}) {
      obs::DesignOptions opt;
      opt.rate_hz = 0.0;
      const obs::ObserverDesign d = obs::design_observer(test::gsxr1000(), ModelConfig{}, set, units::kph_to_mps(kph), {}, opt);
      BOOST_CHECK_MESSAGE(d.undetectable_states == std::vector<int>{ix::psi}, set.name << " at " << kph << " km/h");
    }
}

BOOST_AUTO_TEST_CASE(riccati_residuals_and_gain_formula) {
  for (const obs::ObserverDesign* d : {&paper80(), &imu80()}) {
    BOOST_TEST_CONTEXT("sensor set " << d->sensors.name) {
      BOOST_CHECK_LE(d->riccati_residual, 1e-9);  // docs/observer.md sec. 2 requirement
      BOOST_REQUIRE(d->discrete);
      BOOST_CHECK_LE(d->discrete->riccati_residual, 1e-9);
      // Recompute the relative CARE residual on the detectable part independently of the solver:
      // Res = A P + P A^T - P C^T R^-1 C P + Q over the sum of the terms' norms.
      std::vector<int> k;
      for (int i = 0; i < ix::n; ++i)
        if (!contains(d->undetectable_states, i)) k.push_back(i);
      const int nr = static_cast<int>(k.size());
      Eigen::MatrixXd A(nr, nr), P(nr, nr), Q(nr, nr), C(d->outputs(), nr);
      for (int i = 0; i < nr; ++i) {
        for (int j = 0; j < nr; ++j) {
          A(i, j) = d->A(k[i], k[j]);
          P(i, j) = d->P(k[i], k[j]);
          Q(i, j) = d->Q(k[i], k[j]);
        }
        C.col(i) = d->C.col(k[i]);
      }
      const Eigen::MatrixXd S = C.transpose() * d->R.inverse() * C;
      const Eigen::MatrixXd res = A * P + P * A.transpose() - P * S * P + Q;
      const double den = (A * P).norm() + (P * A.transpose()).norm() + (P * S * P).norm() + Q.norm();
      BOOST_CHECK_LE(res.norm() / den, 1e-9);
      // G = P C^T R^-1 (docs/observer.md sec. 2), entry by entry; both sides carry rounding of a product of
      // three matrices, ~ 10 eps relative to the largest entry.
      const Eigen::MatrixXd G = d->P * d->C.transpose() * d->R.inverse();
      const double scale = G.cwiseAbs().maxCoeff();
      MOTO_CHECK_CLOSE((G - d->G).cwiseAbs().maxCoeff(), 0.0, Tol{0.0, 1e-12 * scale}, "G - P C^T R^-1");
    }
  }
}

BOOST_AUTO_TEST_CASE(slowest_pole_near_minus_0_6_with_paper_sensors_and_weak_speed) {
  const VehicleParams& p = test::gsxr1000();
  const obs::ObserverDesign& d = paper80();
  // docs/observer.md sec. 3: "with identity process weights the slowest observer pole stays near -0.6 1/s at
  // 80 km/h". Measured -0.5968; "near" taken as +-0.05 1/s (8 %).
  MOTO_CHECK_CLOSE(d.slowest_pole(), -0.6, Tol{0.0, 0.05}, "slowest observer pole, paper sensors, 80 km/h");
  // "... however small R is made": R / 1e4 speeds the fast poles up ~100x (sqrt(1e4)) but moves the
  // slowest one by less than 0.05 1/s (it is fixed by a transmission zero, not by R).
  obs::DesignWeights w;
  w.r_scale = 1e-4;
  obs::DesignOptions o;
  o.rate_hz = 0.0;
  const obs::ObserverDesign d4 = obs::design_observer(p, ModelConfig{}, paper_set(), kV80, w, o);
  MOTO_CHECK_CLOSE(d4.slowest_pole(), d.slowest_pole(), Tol{0.0, 0.05}, "slowest pole with R / 1e4");
  const double fastest = d.observer_eigenvalues.real().minCoeff(), fastest4 = d4.observer_eigenvalues.real().minCoeff();
  BOOST_CHECK_GT(fastest4 / fastest, 30.0);  // expected ~100, well above 30
  // The report names the weak mode: forward speed and the wheel spins that follow it.
  const obs::ObservabilityReport& r = d.observability;
  BOOST_CHECK(contains(r.weak_states, ix::v_x));
  BOOST_CHECK(contains(r.weak_states, ix::thf_dot));
  BOOST_CHECK(contains(r.weak_states, ix::thr_dot));
  BOOST_CHECK(r.gramian_condition > 1.0 && std::isfinite(r.gramian_condition));
}

BOOST_AUTO_TEST_CASE(wheel_speed_sensors_remove_the_weakness) {
  const VehicleParams& p = test::gsxr1000();
  // Paper set plus wheel speeds: the slowest pole moves from ~-0.6 to ~-7.4 1/s (measured);
  // require at least a factor 5 (below -3 1/s).
  const double with_wheels = obs::reference_slowest_pole(p, ModelConfig{}, obs::with_wheel_speeds(paper_set()), kV80);
  BOOST_CHECK_LT(with_wheels, -3.0);
  BOOST_CHECK_LT(with_wheels, 5.0 * paper80().slowest_pole());
  // The IMU set already has them: no weakly observable state, slowest pole ~-7.1 1/s.
  BOOST_CHECK(imu80().observability.weak_states.empty());
  BOOST_CHECK_LT(imu80().slowest_pole(), -3.0);
  // with_wheel_speeds leaves a set that has them unchanged.
  BOOST_CHECK_EQUAL(obs::with_wheel_speeds(imu_set()).size(), imu_set().size());
}

BOOST_AUTO_TEST_CASE(discrete_design_is_stable_and_consistent_with_zoh) {
  const obs::ObserverDesign& d = paper80();
  BOOST_REQUIRE(d.discrete);
  const obs::DiscreteDesign& dd = *d.discrete;
  MOTO_CHECK_CLOSE(dd.dt, 1.0 / 200.0, Tol{1e-15, 0.0}, "dt = 1 / rate_hz of the paper set");
  BOOST_REQUIRE_EQUAL(dd.eigenvalues.size(), 13);
  for (Eigen::Index i = 0; i < dd.eigenvalues.size(); ++i)
    BOOST_CHECK_MESSAGE(std::abs(dd.eigenvalues(i)) < 1.0, "discrete eigenvalue " << dd.eigenvalues(i));
  // Independent check: eig((I - L C) Ad) = reported set plus psi's 1 (open loop).
  const Eigen::MatrixXd M = (Eigen::MatrixXd::Identity(14, 14) - dd.L * d.C) * dd.Ad;
  const Eigen::VectorXcd ev = Eigen::EigenSolver<Eigen::MatrixXd>(M, false).eigenvalues();
  int unit = 0;
  double zmax = 0.0;
  for (Eigen::Index i = 0; i < ev.size(); ++i) {
    if (std::abs(ev(i) - 1.0) < 1e-9) ++unit;
    else zmax = std::max(zmax, std::abs(ev(i)));
  }
  BOOST_CHECK_EQUAL(unit, 1);
  BOOST_CHECK(!dd.detectable);         // psi: z = 1, unobservable
  BOOST_CHECK(dd.detectable_reduced);
  MOTO_CHECK_CLOSE(zmax, std::abs(dd.eigenvalues(0)), Tol{0.0, 1e-9}, "max |z|");
  // Ad = e^{A dt}: the psi column of A is zero, so Ad(psi, psi) = 1 in exact arithmetic. The
  // scaling-and-squaring exponential of A dt (||A dt||_1 ~ 1e4) carries ~2^s eps ||A dt|| of
  // rounding into it (measured 4.5e-13); allow 1e-11.
  MOTO_CHECK_CLOSE(dd.Ad(ix::psi, ix::psi), 1.0, Tol{0.0, 1e-11}, "Ad(psi, psi)");
  // The sampled slowest pole ln|z| / dt is close to the continuous one: the drag/speed mode is
  // 0.6 1/s, slow against 1/dt = 200 1/s; the Kalman gains differ by O(dt) effects of the fast
  // (~1e3 1/s) modes in Qd and Rd, measured 2 %; allow 10 %.
  MOTO_CHECK_CLOSE(std::log(std::abs(dd.eigenvalues(0))) / dd.dt, d.slowest_pole(), Tol{0.1, 0.0},
                   "sampled vs continuous slowest pole");
  // Predictor gain = Ad L on the detectable part.
  const Eigen::MatrixXd AL = dd.Ad * dd.L;
  for (int i = 1; i < ix::n; ++i)
    for (int j = 0; j < d.outputs(); ++j)
      MOTO_CHECK_CLOSE(dd.L_predictor(i, j), AL(i, j), Tol{1e-9, 1e-12 * AL.cwiseAbs().maxCoeff()}, "A L");
}

BOOST_AUTO_TEST_CASE(continuous_only_when_rate_is_zero) {
  obs::DesignOptions o;
  o.rate_hz = 0.0;
  const obs::ObserverDesign d = obs::design_observer(test::gsxr1000(), ModelConfig{}, paper_set(), kV80, {}, o);
  BOOST_CHECK(!d.discrete);
  o.rate_hz = 100.0;
  const obs::ObserverDesign d100 = obs::design_observer(test::gsxr1000(), ModelConfig{}, paper_set(), kV80, {}, o);
  BOOST_REQUIRE(d100.discrete);
  MOTO_CHECK_CLOSE(d100.discrete->dt, 0.01, Tol{1e-15, 0.0}, "dt at 100 Hz");
}

BOOST_AUTO_TEST_CASE(initial_estimate_of_the_paper) {
  const VehicleParams& p = test::gsxr1000();
  const State X = obs::paper_initial_estimate(p, kV80);
  MOTO_CHECK_CLOSE(X(ix::v_x), kV80, Tol{0.0, 0.0}, "v_x");
  MOTO_CHECK_CLOSE(X(ix::thf_dot) * p.front_wheel.radius, kV80, Tol{1e-15, 0.0}, "front rim speed");
  MOTO_CHECK_CLOSE(X(ix::thr_dot) * p.rear_wheel.radius, kV80, Tol{1e-15, 0.0}, "rear rim speed");
  for (int i : {0, 1, 2, 4, 5, 6, 7, 10, 11, 12, 13}) BOOST_CHECK_EQUAL(X(i), 0.0);
}

// ------------------------------------------------------------------ refusals (one each)

BOOST_AUTO_TEST_CASE(refuses_unknown_channel) {
  const std::string text = "[sensor_set]\nname = \"bad\"\n[[channel]]\nname = \"yaw_acceleration\"\nnoise_density = 0.1\n";
  check_throws_with([&] { io::load_sensor_set_from_string(text, "bad.toml"); }, "unknown sensor channel 'yaw_acceleration'",
                    "unknown channel in a sensor file");
}

BOOST_AUTO_TEST_CASE(refuses_negative_noise_density) {
  const std::string text = "[sensor_set]\nname = \"bad\"\n[[channel]]\nname = \"psi_dot\"\nnoise_density = -0.001\n";
  check_throws_with([&] { io::load_sensor_set_from_string(text, "bad.toml"); }, "noise_density",
                    "negative density in a sensor file");
  // A set built in code gets the same refusal from the design.
  SensorSet s = paper_set();
  s.channels[2].noise_density = -0.001;
  check_throws_with([&] { obs::design_observer(test::gsxr1000(), ModelConfig{}, s, kV80); },
                    "channel 'psi_dot' has noise density", "negative density in code");
}

BOOST_AUTO_TEST_CASE(refuses_speed_out_of_range) {
  check_throws_with([&] { obs::design_observer(test::gsxr1000(), ModelConfig{}, paper_set(), units::kph_to_mps(5.0)); },
                    "out of range", "5 km/h");
  check_throws_with([&] { obs::design_observer(test::gsxr1000(), ModelConfig{}, paper_set(), units::kph_to_mps(300.0)); },
                    "out of range", "300 km/h");
  // The ends of the range are accepted.
  BOOST_CHECK_NO_THROW(obs::check_design_speed(units::kph_to_mps(10.0)));
  BOOST_CHECK_NO_THROW(obs::check_design_speed(units::kph_to_mps(250.0)));
}

BOOST_AUTO_TEST_CASE(refuses_singular_R) {
  SensorSet s = paper_set();
  s.channels[3].noise_density = 0.0;  // phi_dot, a perfect gyro: R singular
  check_throws_with([&] { obs::design_observer(test::gsxr1000(), ModelConfig{}, s, kV80); },
                    "R would be singular", "zero noise density");
  // An explicit measurement weight for that channel makes R regular again.
  obs::DesignWeights w;
  w.r_override.emplace_back(Channel::phi_dot, 1e-6);
  obs::DesignOptions o;
  o.rate_hz = 0.0;
  BOOST_CHECK_NO_THROW(obs::design_observer(test::gsxr1000(), ModelConfig{}, s, kV80, w, o));
}
