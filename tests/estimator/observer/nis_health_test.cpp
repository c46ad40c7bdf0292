// Tests of the filter-health flag (estimator/src/observer/nis_health.cpp, ekf.cpp, ukf.cpp;
// docs/danger.md "Filter health record"): the filters' e_k is the
// innovation's quadratic form, a consistent filter is flagged at the design rate and its window sum
// is chi-square distributed (median and 90 % quantile), a mis-modelled one
// nearly always, one outlier does not flag, and the flag is deterministic.
#define BOOST_TEST_MODULE nis_health_test
#include <boost/test/unit_test.hpp>

#include "kalman_fixtures.hpp"

#include <cmath>
#include <limits>
#include <vector>

#include "moto/estimator/observer/augmented_tv_observer.hpp"
#include "moto/estimator/observer/nis_health.hpp"

using namespace moto;

namespace {

/// Per-step statistics of a filter on the small linear plant (kalman_fixtures.hpp) whose measurement
/// noise is r_scale times the standard deviation the filter assumes: mean e_k, the fraction of
/// flagged samples, the number of flagged runs (maximal runs of consecutive flagged samples) and
/// the window sums E_k of disjoint full windows (k + 1 a multiple of N: E_k covers samples k - N + 1
/// .. k, no sample in two of them), over `steps` samples after a 100-sample start (P converges
/// within ~20 samples: the closed-loop spectral radius is ~0.8 at 20 Hz).
struct HealthStats {
  double mean_e = 0.0, flagged = 0.0;
  int runs = 0;
  std::vector<char> flags;
  std::vector<double> disjoint_sums;
};

/// P(X > x) for X chi-square with 2 j degrees of freedom (even), exact: exp(-x/2) sum_{i<j} (x/2)^i / i!.
double chi_square_tail_even(int j, double x) {
  double term = std::exp(-0.5 * x), sum = 0.0;
  for (int i = 0; i < j; ++i) {
    sum += term;
    term *= 0.5 * x / (i + 1);
  }
  return sum;
}
template <class Filter>
HealthStats run_health(double r_scale, int steps, double window, std::uint64_t seed) {
  const obs::LinearKalmanModel m = test::small_linear_model();
  const auto model = std::make_shared<const obs::LinearKalmanModel>(m);
  const Eigen::Index n = m.states(), p = m.inputs();
  Filter f(model, Eigen::VectorXd::Zero(n), Eigen::MatrixXd::Identity(n, n));
  obs::NisHealth h(m.outputs(), m.dt(), window);
  test::Normal rng(seed);
  Eigen::VectorXd x = rng.draw(Eigen::MatrixXd::Identity(n, n));
  const Eigen::MatrixXd sqrt_Qd = test::chol(m.Qd()), sqrt_Rd = r_scale * test::chol(m.measurement_covariance());
  HealthStats s;
  bool prev = false;
  const int start = 100;
  for (int k = 0; k < start + steps; ++k) {
    const Eigen::VectorXd u = Eigen::VectorXd::Constant(p, std::sin(0.7 * k));
    f.step(u, m.measure(x, u) + rng.draw(sqrt_Rd));
    const bool flag = h.push(f.nis());
    if (k >= start) {
      s.mean_e += f.nis();
      s.flagged += flag ? 1.0 : 0.0;
      if (flag && !prev) ++s.runs;
      s.flags.push_back(flag ? 1 : 0);
      if ((k + 1) % h.window() == 0) s.disjoint_sums.push_back(h.window_sum());
    }
    prev = flag;
    x = m.propagate(x, u) + rng.draw(sqrt_Qd);
  }
  s.mean_e /= steps;
  s.flagged /= steps;
  return s;
}

}  // namespace

BOOST_AUTO_TEST_CASE(nis_is_the_innovation_quadratic_form) {
  // e_k = nu^T (C P_{k|k-1} C^T + Rd)^-1 nu with nu = y - C x_{k|k-1} - D u, written out from the
  // textbook filter (ReferenceKf) on the same samples: the EKF and the UKF are that filter on a
  // linear model (kalman_linear_cases.hpp, to 1e-9), so their e_k agree to ~1e-9 relative.
  const obs::LinearKalmanModel m = test::small_linear_model();
  const auto model = std::make_shared<const obs::LinearKalmanModel>(m);
  const obs::KalmanOutput out = m.output(Eigen::VectorXd::Zero(3), Eigen::VectorXd::Zero(1));
  const Eigen::MatrixXd P0 = Eigen::MatrixXd::Identity(3, 3);
  obs::ExtendedKalmanFilter ekf(model, Eigen::VectorXd::Zero(3), P0);
  obs::UnscentedKalmanFilter ukf(model, Eigen::VectorXd::Zero(3), P0);
  test::ReferenceKf ref{m, out.C, out.D, Eigen::VectorXd::Zero(3), Eigen::VectorXd(), P0, P0, Eigen::MatrixXd()};
  test::Normal rng(5);
  Eigen::VectorXd x = rng.draw(P0);
  double worst = 0.0;
  for (int k = 0; k < 300; ++k) {
    const Eigen::VectorXd u = Eigen::VectorXd::Constant(1, std::sin(0.7 * k));
    const Eigen::VectorXd y = m.measure(x, u) + rng.draw(test::chol(m.measurement_covariance()));
    const Eigen::VectorXd x_prior = ref.started ? m.propagate(ref.x, ref.u_prev) : ref.x;
    ekf.step(u, y);
    ukf.step(u, y);
    ref.step(u, y);
    const Eigen::MatrixXd S = out.C * ref.P_prior * out.C.transpose() + m.measurement_covariance();
    const Eigen::VectorXd nu = y - out.C * x_prior - out.D * u;
    const double e = nu.dot(S.ldlt().solve(nu));
    worst = std::max({worst, std::abs(ekf.nis() - e) / e, std::abs(ukf.nis() - e) / e});
    x = m.propagate(x, u) + rng.draw(test::chol(m.Qd()));
  }
  BOOST_TEST_MESSAGE("max relative difference of e_k: " << worst);
  BOOST_CHECK_LE(worst, 1e-9);
  // A reset returns to "before the first update": e_k is 0 again (it was the last update's, > 0).
  BOOST_CHECK_GT(ekf.nis(), 0.0);
  BOOST_CHECK_GT(ukf.nis(), 0.0);
  ekf.reset(Eigen::VectorXd::Zero(3), P0);
  ukf.reset(Eigen::VectorXd::Zero(3), P0);
  BOOST_CHECK_EQUAL(ekf.nis(), 0.0);
  BOOST_CHECK_EQUAL(ukf.nis(), 0.0);
}

BOOST_AUTO_TEST_CASE(a_consistent_filter_is_flagged_at_the_design_rate) {
  // 200000 samples (10000 s at 20 Hz), window 1 s: N = 20, c m = 40 degrees of freedom, per-step
  // level alpha = 0.978e-3 (the Wilson-Hilferty bound 73.49 against the exact chi-square tail;
  // nis_health.hpp). Mean e_k: chi-square with m = 2 dof, sd of the mean sqrt(2 m / K) = 4.5e-3 (the
  // e_k are independent for the optimal filter): |mean - 2| < 5 sd = 0.022. Flagged samples come in
  // runs (overlapping windows); the runs are rare events, about Poisson: with the measured mean run
  // length L there are about alpha K / L independent runs, and the flagged fraction is checked
  // within alpha (1 +- 5 / sqrt(alpha K / L)).
  // The window sum's distribution, apart from the tail the flag reads: the K / N = 10000 sums of
  // disjoint full windows are independent chi-square(c m = 40) variables, so the fraction above
  // the Wilson-Hilferty quantile q_p = chi_square_upper(40, z_p) (the bound's own formula) is its
  // exact tail P(chi2(40) > q_p) (closed form for even dof, chi_square_tail_even), within 5
  // binomial sd sqrt(P (1 - P) / 10000) (0.025 at P = 0.5, 0.015 at P = 0.1): at z = 0 (the
  // median) and z = 1.2816 (the 90 % quantile). A window sum of the wrong length, scale or
  // correlation moves the fraction: a 10 % scale error shifts it by ~0.2 at the median.
  const int K = 200000;
  const double alpha = 0.978e-3;
  for (int filter = 0; filter < 2; ++filter) {
    const HealthStats s = filter == 0 ? run_health<obs::ExtendedKalmanFilter>(1.0, K, 1.0, 21)
                                      : run_health<obs::UnscentedKalmanFilter>(1.0, K, 1.0, 21);
    const double L = s.runs > 0 ? s.flagged * K / s.runs : 1.0;
    const double runs_expected = alpha * K / L;  // the independent flagged runs behind the fraction's sd
    BOOST_TEST_MESSAGE((filter == 0 ? "EKF" : "UKF") << ": mean e " << s.mean_e << ", flagged fraction " << s.flagged
                                                      << " (alpha " << alpha << "), " << s.runs << " runs of mean length " << L);
    BOOST_CHECK_LE(std::abs(s.mean_e - 2.0), 5.0 * std::sqrt(2.0 * 2.0 / K));
    BOOST_CHECK_LE(std::abs(s.flagged - alpha), 5.0 * alpha / std::sqrt(runs_expected));
    BOOST_REQUIRE_EQUAL(s.disjoint_sums.size(), static_cast<std::size_t>(K / 20));
    const double n_sums = static_cast<double>(s.disjoint_sums.size());
    for (double z : {0.0, 1.2816}) {
      const double q = obs::chi_square_upper(40.0, z), P = chi_square_tail_even(20, q);
      double above = 0.0;
      for (double E : s.disjoint_sums) above += E > q ? 1.0 : 0.0;
      above /= n_sums;
      BOOST_TEST_MESSAGE("  window sums above q(z = " << z << ") = " << q << ": " << above << " (exact tail " << P << ")");
      BOOST_CHECK_LE(std::abs(above - P), 5.0 * std::sqrt(P * (1.0 - P) / n_sums));
    }
  }
}

BOOST_AUTO_TEST_CASE(a_filter_that_underrates_its_measurement_noise_is_flagged) {
  // The plant's measurement noise twice the filter's standard deviation (4 times Rd): the innovation
  // covariance is C P C^T + 4 Rd against the filter's C P C^T + Rd, so e_k has a mean between 2
  // and 8 (7.6 measured: Rd dominates S) and E over 20 samples a mean of about 150 against the
  // bound 73.49: flagged at nearly every sample (> 95 %; 99.6 % measured), against 1e-3 when consistent.
  const HealthStats s = run_health<obs::ExtendedKalmanFilter>(2.0, 20000, 1.0, 22);
  BOOST_TEST_MESSAGE("mis-modelled: mean e " << s.mean_e << ", flagged fraction " << s.flagged);
  BOOST_CHECK_GT(s.mean_e, 4.0);
  BOOST_CHECK_GT(s.flagged, 0.95);
}

BOOST_AUTO_TEST_CASE(the_flag_is_deterministic) {
  const HealthStats a = run_health<obs::UnscentedKalmanFilter>(1.5, 5000, 1.0, 23);
  const HealthStats b = run_health<obs::UnscentedKalmanFilter>(1.5, 5000, 1.0, 23);
  BOOST_CHECK(a.flags == b.flags);
  BOOST_CHECK_EQUAL(a.mean_e, b.mean_e);  // bitwise: same seed, same arithmetic
}

BOOST_AUTO_TEST_CASE(window_bounds_outlier_nan_and_reset) {
  // The IMU set at 200 Hz with the default window: N = 20, the bound of c samples is
  // chi2_{1-alpha}(8 c); at c = 20: 221.06 (nis_health.hpp).
  obs::NisHealth h(8, 0.005);
  BOOST_CHECK_EQUAL(h.window(), 20);
  for (int c = 1; c <= 25; ++c) {
    h.push(8.0);
    const int cc = std::min(c, 20);
    BOOST_CHECK_CLOSE(h.bound(), obs::chi_square_upper(8.0 * cc, obs::kNisFalseAlarmZ), 1e-12);
    BOOST_CHECK_CLOSE(h.window_sum(), 8.0 * cc, 1e-12);  // the ring holds the last 20 values only
  }
  BOOST_CHECK_CLOSE(h.bound(), 221.06, 0.01);
  BOOST_CHECK(!h.push(40.0));  // one 40 among 19 x 8: E = 192 < 221.06 (header: an outlier alone does not flag)
  BOOST_CHECK(h.push(40.0));   // a second one: E = 224 > 221.06
  BOOST_CHECK(h.unhealthy());
  h.reset();
  BOOST_CHECK(!h.unhealthy());
  BOOST_CHECK_EQUAL(h.window_sum(), 0.0);
  BOOST_CHECK(!h.push(8.0));
  BOOST_CHECK(h.push(std::numeric_limits<double>::quiet_NaN()));  // a NaN innovation flags
  BOOST_CHECK_THROW(obs::NisHealth(0, 0.005), std::invalid_argument);
  BOOST_CHECK_THROW(obs::NisHealth(8, 0.0), std::invalid_argument);
  BOOST_CHECK_THROW(obs::NisHealth(8, 0.005, -1.0), std::invalid_argument);
  BOOST_CHECK_THROW(obs::NisHealth().push(1.0), std::logic_error);
}
