// Tests of the extended Kalman filter (estimator/src/observer/ekf.cpp, kalman_model.cpp;
// docs/observer.md "Kalman filters"): it is the discrete Kalman filter on linear models (and then
// converges to the DARE solution), its covariance stays symmetric positive definite over a long
// noisy run on the Jourdain model, and it is consistent (NEES) on the Jourdain plant.
#define BOOST_TEST_MODULE ekf_test
#include <boost/test/unit_test.hpp>

#include "kalman_braking_case.hpp"
#include "kalman_consistency_cases.hpp"
#include "kalman_linear_cases.hpp"

#include <complex>

using namespace moto;
using Ekf = obs::ExtendedKalmanFilter;

BOOST_AUTO_TEST_CASE(ekf_is_the_kalman_filter_on_a_small_linear_model) {
  test::check_linear_case<Ekf>(test::small_linear_model(), 600, true, 11);
}

BOOST_AUTO_TEST_CASE(ekf_is_the_kalman_filter_on_the_jourdain_linearization) {
  // 14 states with psi (its variance grows without bound: no DARE), 2 s; then without psi, 10 s,
  // against the DARE.
  test::check_linear_case<Ekf>(test::jourdain_linear_model(false), 400, false, 12);
  test::check_linear_case<Ekf>(test::jourdain_linear_model(true), 2000, true, 13);
}

BOOST_AUTO_TEST_CASE(ekf_copied_or_moved_before_its_first_step_is_the_same_filter) {
  // The runtimes move a freshly built filter into its observer (kalman_observer.cpp); a copy or a
  // move must carry every member defined (the sanitizer build checks the factors' status words)
  // and give the very same estimates: same operations on the same numbers, so bit-identical.
  const auto model = std::make_shared<const obs::LinearKalmanModel>(test::small_linear_model());
  const Eigen::VectorXd x0 = Eigen::VectorXd::Zero(3);
  const Eigen::MatrixXd P0 = Eigen::MatrixXd::Identity(3, 3);
  Ekf original(model, x0, P0);
  Ekf copied(original);
  Ekf moved(std::move(copied));
  Ekf fresh(model, x0, P0);
  for (int k = 0; k < 20; ++k) {
    const Eigen::VectorXd u = Eigen::VectorXd::Constant(1, std::sin(0.7 * k));
    const Eigen::VectorXd y = Eigen::Vector2d(std::cos(0.3 * k), 0.5 * std::sin(0.2 * k));
    moved.step(u, y);
    fresh.step(u, y);
  }
  BOOST_CHECK(moved.estimate() == fresh.estimate());
  BOOST_CHECK(moved.covariance() == fresh.covariance());
}

BOOST_AUTO_TEST_CASE(ekf_covariance_spd_over_a_long_noisy_run) { test::check_long_run<Ekf>(21); }

BOOST_AUTO_TEST_CASE(ekf_consistent_in_straight_running) { test::check_straight_running<Ekf>(31); }

BOOST_AUTO_TEST_CASE(rk4_substeps_resolve_the_fastest_eigenvalue) {
  // The substep rule h = dt / ceil(dt (V / sigma_min) / 0.5) (kalman_model.hpp) must keep every
  // decaying mode of A = dh/dX decaying under RK4: |R(h lambda)| < 1 with R(z) = 1 + z + z^2/2 +
  // z^3/6 + z^4/24, for each eigenvalue with Re lambda < 0 (V / sigma_x is an upper bound of
  // rho(A) here; this test fails if the rule stops covering the spectrum).
  const obs::JourdainKalmanModel m(test::gsxr1000(), ModelConfig{}, test::imu_set(), test::consistency_weights());
  for (const double kph : {50.0, 80.0, 100.0, 250.0}) {
    const Equilibrium eq = straight_running_equilibrium(test::gsxr1000(), ModelConfig{}, units::kph_to_mps(kph));
    const Eigen::MatrixXd A = linearize(test::gsxr1000(), ModelConfig{}, eq.X, eq.u).A;
    const Eigen::VectorXcd lambda = Eigen::EigenSolver<Eigen::MatrixXd>(A, false).eigenvalues();
    const double hs = m.dt() / m.substeps(eq.X);
    double worst = 0.0;
    for (const std::complex<double>& l : lambda) {
      if (l.real() >= 0.0) continue;
      const std::complex<double> z = hs * l;
      worst = std::max(worst, std::abs(1.0 + z + z * z / 2.0 + z * z * z / 6.0 + z * z * z * z / 24.0));
    }
    BOOST_TEST_MESSAGE(kph << " km/h: " << m.substeps(eq.X) << " substeps, h rho(A) = " << hs * lambda.cwiseAbs().maxCoeff()
                           << ", h V / sigma_x = " << hs * eq.speed / test::gsxr1000().rear_wheel.sigma_x
                           << ", max |R(h lambda)| over decaying modes " << worst);
    BOOST_CHECK_LT(worst, 1.0);
  }
}

BOOST_AUTO_TEST_CASE(ekf_refuses_bad_sizes_and_an_indefinite_prior) {
  const auto m = std::make_shared<const obs::LinearKalmanModel>(test::small_linear_model());
  const Eigen::MatrixXd I = Eigen::MatrixXd::Identity(3, 3);
  BOOST_CHECK_THROW(Ekf(m, Eigen::VectorXd::Zero(2), I), std::invalid_argument);
  BOOST_CHECK_THROW(Ekf(m, Eigen::VectorXd::Zero(3), -I), std::runtime_error);
  Ekf f(m, Eigen::VectorXd::Zero(3), I);
  BOOST_CHECK_THROW(f.step(Eigen::VectorXd::Zero(1), Eigen::VectorXd::Zero(3)), std::invalid_argument);
  try {
    Ekf(m, Eigen::VectorXd::Zero(3), -I);
  } catch (const std::runtime_error& e) {
    BOOST_CHECK(std::string(e.what()).find("initial covariance") != std::string::npos);
  }
}

BOOST_AUTO_TEST_CASE(ekf_keeps_the_lean_under_a_hard_brake_step_with_load_transfer) {
  test::check_braking_lean<Ekf>(41);
}

BOOST_AUTO_TEST_CASE(ekf_keeps_the_lean_under_a_09g_stop_with_suspension_pitch) {
  test::check_pitch_stop_lean<Ekf>(43);
}
