// Tests of the sampled models of the Kalman filters (estimator/src/observer/kalman_model.cpp;
// docs/observer.md sec. 10.1): the noise mapping from the design weights to Qd and Rd, the
// substep rule, and the Jourdain model's f, g and Jacobians against the model functions.
#define BOOST_TEST_MODULE kalman_model_test
#include <boost/test/unit_test.hpp>

#include "check_close.hpp"
#include "kalman_fixtures.hpp"
#include "moto/estimator/linear/discretize.hpp"

using namespace moto;
using moto::test::Tol;

BOOST_AUTO_TEST_CASE(measurement_covariance_is_the_sampled_noise_density) {
  // Rd = diag(r_scale ND^2) / dt = diag((ND sqrt(f_s))^2): the variance of the sensor-noise model
  // (bridge/core/src/sensor_noise.cpp, sigma = ND sqrt(fs)). The two evaluation orders differ by
  // a few roundings (ND^2, 1 / f_s, the sqrt and its square): <= 4 eps = 8.9e-16 relative.
  const SensorSet& set = test::imu_set();
  const obs::JourdainKalmanModel m(test::gsxr1000(), ModelConfig{}, set, obs::DesignWeights{});
  BOOST_CHECK_EQUAL(m.dt(), 1.0 / set.rate_hz);
  for (int i = 0; i < set.size(); ++i) {
    const double sigma = set.channels[i].noise_density * std::sqrt(set.rate_hz);
    MOTO_CHECK_CLOSE(m.measurement_covariance()(i, i), sigma * sigma, Tol{1e-15, 0.0}, "Rd_ii");
  }
  BOOST_CHECK_EQUAL((m.measurement_covariance() - Eigen::MatrixXd(m.measurement_covariance().diagonal().asDiagonal())).norm(), 0.0);
  BOOST_CHECK_THROW(obs::sampled_measurement_covariance(Eigen::MatrixXd::Identity(2, 2), 0.0), std::invalid_argument);
}

BOOST_AUTO_TEST_CASE(process_covariance_is_the_van_loan_integral) {
  // Taylor series of the Van Loan integral: Qd = Q dt + (A Q + Q A^T) dt^2 / 2 + (A^2 Q + 2 A Q A^T
  // + Q A^T^2) dt^3 / 6 + O(dt^4). At dt = 1e-4 s with ||A||_2 ~ 5.4 1/s the fourth-order term is
  // ~8 (||A|| dt)^3 / 24 ~ 5e-11 of Q dt; the rounding of Qd is ~1e-14: limit 1e-9.
  const obs::LinearKalmanModel m0 = test::small_linear_model();
  Eigen::MatrixXd A(3, 3), B = Eigen::MatrixXd::Zero(3, 1), C = Eigen::MatrixXd::Identity(3, 3);
  A << -1.0, 2.0, 0.0, -2.0, -1.0, 1.0, 0.0, 0.0, -5.0;
  const Eigen::MatrixXd Q = Eigen::Vector3d(0.1, 0.2, 0.3).asDiagonal();
  const double dt = 1e-4;
  const obs::LinearKalmanModel m(A, B, C, Eigen::MatrixXd::Zero(3, 1), Q, Eigen::MatrixXd::Identity(3, 3), dt);
  const Eigen::MatrixXd At = A.transpose();
  const Eigen::MatrixXd series = Q * dt + (A * Q + Q * At) * dt * dt / 2.0 +
                                 (A * A * Q + 2.0 * A * Q * At + Q * At * At) * dt * dt * dt / 6.0;
  BOOST_CHECK_LE((m.Qd() - series).norm() / (Q * dt).norm(), 1e-9);
  BOOST_CHECK_GT((m.Qd() - Q * dt).norm() / (Q * dt).norm(), 1e-5);  // the second-order term is resolved
  BOOST_CHECK_EQUAL(m0.states(), 3);
}

BOOST_AUTO_TEST_CASE(jourdain_model_wraps_the_model_functions) {
  // g = moto::measure, C = linearize_outputs (the held Model has the constants the wrappers derive
  // per call: bitwise equal C, y0 to rounding); at equilibrium h(X*, u*) = 0 (residual ~1e-12 of
  // its scales), so f(X*) = X* up to dt |h| (psi integrates psi_dot* = 0).
  const obs::DesignWeights w = test::consistency_weights();
  const obs::JourdainKalmanModel m(test::gsxr1000(), ModelConfig{}, test::imu_set(), w);
  const Equilibrium eq = straight_running_equilibrium(test::gsxr1000(), ModelConfig{}, units::kph_to_mps(80.0));
  const obs::KalmanOutput out = m.output(eq.X, eq.u);
  const OutputLinearization ref = linearize_outputs(test::gsxr1000(), ModelConfig{}, test::imu_set(), eq.X, eq.u);
  BOOST_CHECK_EQUAL((out.C - ref.C).norm(), 0.0);
  BOOST_CHECK_LE((out.y0 - m.measure(eq.X, eq.u)).norm() / out.y0.norm(), 1e-14);
  const Eigen::VectorXd y_ref = measure(test::gsxr1000(), ModelConfig{}, test::imu_set(), eq.X, eq.u);
  BOOST_CHECK_LE((m.measure(eq.X, eq.u) - y_ref).norm() / y_ref.norm(), 1e-14);
  const State N = obs::nominal_state_scale(test::gsxr1000());
  for (const Eigen::VectorXd& f : {m.propagate(eq.X, eq.u), m.flow(eq.X, eq.u)}) {
    const State drift = (f - eq.X).cwiseQuotient(N);
    BOOST_TEST_MESSAGE("f(X*) - X* in nominal units: " << drift.cwiseAbs().maxCoeff());
    BOOST_CHECK_LE(drift.cwiseAbs().maxCoeff(), 1e-9);
  }
  BOOST_CHECK_EQUAL(m.substeps(eq.X), 9);  // ceil(0.005 * 22.22 / 0.025 / 0.5) = ceil(8.89)
}
