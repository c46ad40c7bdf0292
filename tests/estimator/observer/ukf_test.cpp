// Tests of the square-root unscented Kalman filter (estimator/src/observer/ukf.cpp;
// docs/observer.md "Kalman filters"): it is the discrete Kalman filter on linear models (and then
// converges to the DARE solution), its covariance stays symmetric positive definite over a long
// noisy run on the Jourdain model, and it is consistent (NEES) on the Jourdain plant.
#define BOOST_TEST_MODULE ukf_test
#include <boost/test/unit_test.hpp>

#include <cstring>
#include <limits>

#include "kalman_braking_case.hpp"
#include "kalman_consistency_cases.hpp"
#include "kalman_linear_cases.hpp"

using namespace moto;
using Ukf = obs::UnscentedKalmanFilter;

BOOST_AUTO_TEST_CASE(ukf_is_the_kalman_filter_on_a_small_linear_model) {
  test::check_linear_case<Ukf>(test::small_linear_model(), 600, true, 11);
}

BOOST_AUTO_TEST_CASE(ukf_is_the_kalman_filter_on_the_jourdain_linearization) {
  // 14 states with psi (its variance grows without bound: no DARE), 2 s; then without psi, 10 s,
  // against the DARE.
  test::check_linear_case<Ukf>(test::jourdain_linear_model(false), 400, false, 12);
  test::check_linear_case<Ukf>(test::jourdain_linear_model(true), 2000, true, 13);
}

BOOST_AUTO_TEST_CASE(ukf_covariance_spd_over_a_long_noisy_run) { test::check_long_run<Ukf>(21); }

BOOST_AUTO_TEST_CASE(ukf_consistent_in_straight_running) { test::check_straight_running<Ukf>(31); }

BOOST_AUTO_TEST_CASE(square_root_helpers_match_dense_factorizations) {
  // lower_factor(M) L L^T = M M^T; cholesky_rank1 update and downdate equal the Cholesky factor of
  // the modified matrix (unique for a positive diagonal). Rounding: ~n eps cond, 1e-12 relative.
  test::Normal rng(41);
  Eigen::MatrixXd M(5, 9);
  for (Eigen::Index i = 0; i < M.size(); ++i) M.data()[i] = rng();
  const Eigen::MatrixXd L = obs::detail::lower_factor(M);
  BOOST_CHECK_LE((L * L.transpose() - M * M.transpose()).norm() / (M * M.transpose()).norm(), 1e-12);
  BOOST_CHECK(L.isLowerTriangular());
  BOOST_CHECK_GE(L.diagonal().minCoeff(), 0.0);
  Eigen::VectorXd v(5);
  for (Eigen::Index i = 0; i < 5; ++i) v(i) = 0.3 * rng();
  Eigen::MatrixXd Lu = L;
  BOOST_REQUIRE(obs::detail::cholesky_rank1(Lu, v, 1.0));
  const Eigen::MatrixXd P = L * L.transpose();
  BOOST_CHECK_LE((Lu - test::chol(P + v * v.transpose())).norm() / L.norm(), 1e-12);
  BOOST_REQUIRE(obs::detail::cholesky_rank1(Lu, v, -1.0));
  BOOST_CHECK_LE((Lu - L).norm() / L.norm(), 1e-12);
  // A downdate by a vector outside the ellipsoid (v^T P^-1 v > 1) must fail.
  Eigen::MatrixXd Lf = L;
  BOOST_CHECK(!obs::detail::cholesky_rank1(Lf, 2.0 * L.col(0), -1.0));
}

BOOST_AUTO_TEST_CASE(ukf_default_scaling) {
  // alpha = 1, kappa = 0: lambda = 0, gamma = sqrt(n).
  const auto m = std::make_shared<const obs::LinearKalmanModel>(test::small_linear_model());
  const Ukf f(m, Eigen::VectorXd::Zero(3), Eigen::MatrixXd::Identity(3, 3));
  BOOST_CHECK_EQUAL(f.gamma(), std::sqrt(3.0));
  // Refusals: an indefinite prior, and kappa = -n (n + lambda = 0: no sigma-point spread).
  BOOST_CHECK_THROW(Ukf(m, Eigen::VectorXd::Zero(3), -Eigen::MatrixXd::Identity(3, 3)), std::runtime_error);
  BOOST_CHECK_THROW(Ukf(m, Eigen::VectorXd::Zero(3), Eigen::MatrixXd::Identity(3, 3), obs::UkfOptions{1.0, 2.0, -3.0}),
                    std::invalid_argument);
}

BOOST_AUTO_TEST_CASE(ukf_keeps_the_lean_under_a_hard_brake_step_with_load_transfer) {
  test::check_braking_lean<Ukf>(42);
}

BOOST_AUTO_TEST_CASE(ukf_keeps_the_lean_under_a_09g_stop_with_suspension_pitch) {
  test::check_pitch_stop_lean<Ukf>(44);
}

BOOST_AUTO_TEST_CASE(workspace_helpers_equal_fresh_ones_bitwise_across_sizes) {
  // The filter's scratch (ukf.hpp UkfWork) is reused across steps; its factorizations run on one
  // QR / LDLT workspace whatever the size. Here one qr, one PsdFactorWork and one vector serve
  // sizes 14, 17, 3 and 14 again (the 14-state filter, its 17-state augmentation, a small model),
  // each size twice in a row with new matrices, and the outputs L and F are filled with NaN before
  // every in-place call, so an entry left from the previous call of the same size (not written)
  // shows: every result equals the allocating helper's on fresh objects bit for bit, and a copied
  // filter (workspace included) steps exactly as its original.
  std::mt19937_64 rng(20261217);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  Eigen::HouseholderQR<Eigen::MatrixXd> qr;
  obs::detail::PsdFactorWork pw;
  Eigen::MatrixXd L, F;
  Eigen::VectorXd v;
  const auto bits = [](const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
    return a.rows() == b.rows() && a.cols() == b.cols() &&
           std::memcmp(a.data(), b.data(), sizeof(double) * a.size()) == 0;
  };
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (int n : {14, 14, 17, 17, 3, 3, 14, 14}) {
    Eigen::MatrixXd M(n, 3 * n), G(n, n);
    for (Eigen::Index i = 0; i < M.size(); ++i) M.data()[i] = U(rng);
    for (Eigen::Index i = 0; i < G.size(); ++i) G.data()[i] = U(rng);
    const Eigen::MatrixXd P = G * G.transpose();
    L.setConstant(nan);  // the previous size's (or same size's) result, all NaN
    obs::detail::lower_factor(M, qr, L);
    BOOST_CHECK(bits(L, obs::detail::lower_factor(M)));
    F.setConstant(nan);
    obs::detail::psd_factor(P, pw, F);
    BOOST_CHECK(bits(F, obs::detail::psd_factor(P)));
    Eigen::MatrixXd L1 = L, L2 = L;
    v = 0.3 * L.col(0);
    const Eigen::VectorXd v0 = v;
    BOOST_REQUIRE(obs::detail::cholesky_rank1_in_place(L1, v, -1.0));
    BOOST_REQUIRE(obs::detail::cholesky_rank1(L2, v0, -1.0));
    BOOST_CHECK(bits(L1, L2));
  }
  const auto model = std::make_shared<const obs::JourdainKalmanModel>(test::gsxr1000(), ModelConfig{}, test::imu_set(),
                                                                      test::consistency_weights());
  const Equilibrium eq = straight_running_equilibrium(test::gsxr1000(), ModelConfig{}, units::kph_to_mps(80.0));
  const Eigen::MatrixXd P0 = (0.1 * obs::nominal_state_scale(test::gsxr1000())).cwiseAbs2().asDiagonal();
  Ukf a(model, eq.X, P0);
  Eigen::VectorXd y = model->measure(eq.X, eq.u);
  for (int k = 0; k < 5; ++k) a.step(eq.u, y);
  Ukf b = a;  // a copy mid-run: its workspace is sized, its estimate forked
  for (int k = 0; k < 5; ++k) {
    y(0) += 1e-3;
    a.step(eq.u, y);
    b.step(eq.u, y);
    BOOST_CHECK(bits(a.estimate(), b.estimate()));
    BOOST_CHECK(bits(a.sqrt_covariance(), b.sqrt_covariance()));
    BOOST_CHECK_EQUAL(a.nis(), b.nis());
  }
}
