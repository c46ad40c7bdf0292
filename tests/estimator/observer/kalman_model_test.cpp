// Tests of the sampled models of the Kalman filters (estimator/src/observer/kalman_model.cpp;
// docs/observer.md sec. 10.1): the noise mapping from the design weights to Qd and Rd, the
// substep rule, the Jourdain model's f, g and Jacobians against the model functions, and the
// fixed-size discretisation against van_loan / zoh and the reference flow, and exp_discretize itself
// without Phi against with it (docs/observer.md sec. 10.6).
#define BOOST_TEST_MODULE kalman_model_test
#include <boost/test/unit_test.hpp>

#include <cmath>
#include <limits>

#include "check_close.hpp"
#include "exp_discretize.hpp"  // estimator/src/observer: private to the filters (tests/estimator/CMakeLists.txt)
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

BOOST_AUTO_TEST_CASE(exponential_discretization_matches_van_loan_and_zoh) {
  // Phi, Qd of transition() against linear::van_loan (the 28 x 28 block exponential of Van Loan
  // 1978, Pade 13), and the step f(x) - x = Gamma h(x) against linear::zoh of [A h(x)] (Gamma h =
  // the ZOH input column), on the Jacobian at 50..250 km/h and at a state off the equilibrium.
  // Compared in nominal units (N^-1 M N, N^-1 Qd N^-1) so every state weighs alike. Limits: the
  // series bounds (1e-12 for Phi and Gamma, 1e-8 for Qd, exp_discretize.hpp) plus the rounding
  // of the two doubling ladders (<= 14 squarings, each ~1e-16 relative times the ~10 growth of
  // ||Phi|| in these units): 1e-11 and 1e-8.
  const obs::DesignWeights w = test::consistency_weights();
  const obs::JourdainKalmanModel m(test::gsxr1000(), ModelConfig{}, test::imu_set(), w);
  const State N = obs::nominal_state_scale(test::gsxr1000());
  const Eigen::MatrixXd Ni = N.cwiseInverse().asDiagonal();
  const auto rel = [&](const Eigen::MatrixXd& a, const Eigen::MatrixXd& b, const Eigen::MatrixXd& L,
                       const Eigen::MatrixXd& R) { return (L * (a - b) * R).norm() / (L * b * R).norm(); };
  for (const double kph : {50.0, 80.0, 100.0, 250.0}) {
    const Equilibrium eq = straight_running_equilibrium(test::gsxr1000(), ModelConfig{}, units::kph_to_mps(kph));
    for (const bool off : {false, true}) {
      State X = eq.X;
      if (off) X += 0.1 * N.cwiseProduct(State::LinSpaced(-1.0, 1.0));  // a tenth of a nominal excursion
      const Linearization lin = linearize(test::gsxr1000(), ModelConfig{}, X, eq.u);
      const linear::VanLoanResult vl = linear::van_loan(lin.A, obs::process_weights(w), m.dt());
      const obs::KalmanTransition tr = m.transition(X, eq.u);
      const Eigen::MatrixXd Nd = N.asDiagonal();
      const double e_phi = rel(tr.Phi, vl.Phi, Ni, Nd), e_qd = rel(tr.Qd, vl.W, Ni, Ni);
      const Eigen::VectorXd step = m.propagate(X, eq.u) - X;
      const Eigen::VectorXd ref = linear::zoh(lin.A, lin.h0, m.dt()).Bd;
      const double e_step = (Ni * (step - ref)).norm() / std::max((Ni * ref).norm(), 1e-300);
      BOOST_TEST_MESSAGE(kph << " km/h" << (off ? " off" : "") << ": Phi " << e_phi << ", Qd " << e_qd
                             << ", Gamma h " << e_step << " (|Gamma h| " << (Ni * ref).norm() << ")");
      BOOST_CHECK_LE(e_phi, 1e-11);
      BOOST_CHECK_LE(e_qd, 1e-8);
      // linear::zoh is Eigen's Pade exponential on the unbalanced [A h] dt (1-norm ~1.6e4): its forward
      // error in nominal units is ~eps ||A dt||_1 cond ~ 1e-9 (observed <= 2.4e-9): limit 1e-8. The
      // identity A Gamma h = (Phi - I) h ties Gamma h to the Phi checked above at 1e-11.
      if (!off) continue;  // at the equilibrium h ~ 1e-12: a relative error means nothing
      BOOST_CHECK_LE(e_step, 1e-8);
      const Eigen::VectorXd lhs = lin.A * step, rhs = (tr.Phi - Eigen::MatrixXd::Identity(ix::n, ix::n)) * lin.h0;
      const double e_id = (Ni * (lhs - rhs)).norm() / (Ni * rhs).norm();
      BOOST_TEST_MESSAGE("  A Gamma h = (Phi - I) h: " << e_id);
      BOOST_CHECK_LE(e_id, 1e-11);
    }
  }
}

BOOST_AUTO_TEST_CASE(exp_discretize_without_phi_gives_the_same_bits_and_a_nan_phi) {
  // want_phi false (the UKF's sigma-point prediction and the mean's step; exp_discretize.hpp) leaves out
  // the last doubling's Phi(t)^2, which only Phi reads; every other output is the same operations in the
  // same order, so Gamma (or Gamma c), Qd, the doublings and the series order are bit-for-bit those of
  // want_phi true, and Phi is NaN in every entry (out.Phi is filled with zeros before, so a Phi left
  // untouched fails). Stiff: the Jourdain Jacobian at 80 km/h off the equilibrium (||A dt||_1 ~ 1.6e4
  // unbalanced, doublings k >= 1, the skipped squaring reached). Non-stiff: a dense 14 x 14 A of entries
  // of at most 0.5 1/s at dt 0.005 s (||A dt||_1 <= 14 0.5 0.005 = 0.035: one short step, k = 0, the
  // ladder not entered) and at dt 0.5 s (||A dt||_1 <= 3.5: k >= 1). Each with the vector c and with the
  // Gamma matrix (c null).
  const obs::DesignWeights w = test::consistency_weights();
  const obs::JourdainKalmanModel m(test::gsxr1000(), ModelConfig{}, test::imu_set(), w);
  const Equilibrium eq = straight_running_equilibrium(test::gsxr1000(), ModelConfig{}, units::kph_to_mps(80.0));
  const State N = obs::nominal_state_scale(test::gsxr1000());
  const State X = eq.X + 0.1 * N.cwiseProduct(State::LinSpaced(-1.0, 1.0));  // as the van Loan test's "off"
  const Linearization lin = linearize(test::gsxr1000(), ModelConfig{}, X, eq.u);
  const obs::detail::Mat14 Q = obs::process_weights(w);  // 14 x 14 [state unit^2 / s]
  obs::detail::Mat14 A_mild;  // 14 x 14 [1/s], |A_ij| <= 0.5, not symmetric, no structure
  for (int i = 0; i < ix::n; ++i)
    for (int j = 0; j < ix::n; ++j) A_mild(i, j) = 0.5 * std::sin(1.0 + i + 2.0 * j);
  const obs::detail::Vec14 c_mild = obs::detail::Vec14::LinSpaced(-1.0, 1.0);  // [state unit / s]
  struct Example {
    const char* name;
    const obs::detail::Mat14& A;
    double dt;  // [s]
    const obs::detail::Vec14& c;
    bool doubled;  // k >= 1 (else k = 0)
  };
  const Example examples[] = {{"stiff, Jacobian at 80 km/h", lin.A, m.dt(), lin.h0, true},
                              {"non-stiff, dt 0.005 s", A_mild, 0.005, c_mild, false},
                              {"non-stiff, dt 0.5 s", A_mild, 0.5, c_mild, true}};
  const auto same = [](const auto& a, const auto& b) { return (a.array() == b.array()).all(); };
  for (const Example& ex : examples) {
    for (const bool with_c : {true, false}) {
      const obs::detail::Vec14* c = with_c ? &ex.c : nullptr;
      obs::detail::ExpDiscretization full, lean;
      obs::detail::exp_discretize(ex.A, Q, ex.dt, c, true, full);
      lean.Phi.setZero();
      obs::detail::exp_discretize(ex.A, Q, ex.dt, c, false, lean);
      BOOST_TEST_CONTEXT(ex.name << (with_c ? ", Gamma c" : ", Gamma matrix") << ": k " << full.squarings
                                 << ", N_W " << full.terms) {
        BOOST_TEST(full.squarings == lean.squarings);
        BOOST_TEST(full.terms == lean.terms);
        BOOST_TEST((full.squarings >= 1) == ex.doubled);
        BOOST_TEST(same(full.Qd, lean.Qd));
        if (with_c)
          BOOST_TEST(same(full.Gamma_c, lean.Gamma_c));
        else
          BOOST_TEST(same(full.Gamma, lean.Gamma));
        BOOST_TEST(full.Phi.allFinite());
        BOOST_TEST(lean.Phi.array().isNaN().all());
        // the outputs compared are not trivially equal: Qd is Q dt to first order, Gamma c nonzero
        BOOST_TEST(full.Qd.norm() > 0.0);
        if (with_c) BOOST_TEST(full.Gamma_c.norm() > 0.0);
      }
    }
  }
}

BOOST_AUTO_TEST_CASE(exponential_euler_error_is_small_against_the_process_noise) {
  // The filters' f (exact ZOH of the linearization: one h) against the reference flow (RK4 with
  // substeps, flow()), per state in units of the process-noise standard deviation of one sample,
  // sqrt(Qd_ii): eps = max |f_i - flow_i| / sqrt(Qd_ii), along the consistency run with the steer
  // doublet (80 km/h, 4 s, the filters' own noise), at the true state and at the UKF's 29 sigma
  // points (f with the mean's Gamma). Bound: an error of eps sigma per sample, coherent over the
  // filter's memory of M ~ 30 samples (the slowest filter time constant, 0.15 s), adds at most
  // M eps sigma against the noise's sqrt(M) sigma; sqrt(30) eps <= 0.1 (a 1 % change of the
  // variance the filter assumes) gives eps <= 0.018. The first 10 samples (50 ms) are the prior's
  // transient (X_0 - X* ~ 0.1 N: tyre forces 10 % of the static load off their steady state, and
  // sigma points 3.74 prior deviations out): there the error is only reported, against the filter's
  // own deviation sqrt(P_ii) (measured 0.16 at the true state, 2.7 at the sigma points, both at
  // the first sample: docs/observer.md sec. 10.6).
  const auto m = std::make_shared<const obs::JourdainKalmanModel>(test::gsxr1000(), ModelConfig{}, test::imu_set(),
                                                                  test::consistency_weights());
  const Equilibrium eq = straight_running_equilibrium(test::gsxr1000(), ModelConfig{}, units::kph_to_mps(80.0));
  double eps_mean = 0.0, eps_sigma = 0.0, eps_P_mean = 0.0, eps_P_sigma = 0.0;
  const auto worst = [](const Eigen::VectorXd& f, const Eigen::VectorXd& ref, const Eigen::VectorXd& sd, double& eps) {
    eps = std::max(eps, (f - ref).cwiseAbs().cwiseQuotient(sd).maxCoeff());
  };
  const auto on_sample = [&](const obs::UnscentedKalmanFilter& f, const Eigen::VectorXd& X) {
    Eigen::VectorXd u = eq.u;
    u(iu::tau) = test::steer_doublet((f.samples() - 1) * m->dt());
    const bool transient = f.samples() <= 10;
    const Eigen::MatrixXd& S = f.sqrt_covariance();
    Eigen::MatrixXd chi(ix::n, 2 * ix::n + 1), Y, Qd;
    chi.col(0) = f.estimate();
    chi.middleCols(1, ix::n) = (f.gamma() * S).colwise() + f.estimate();
    chi.middleCols(1 + ix::n, ix::n) = (-f.gamma() * S).colwise() + f.estimate();
    m->propagate_points(chi, f.estimate(), u, Y, Qd);
    const Eigen::VectorXd sd_P = f.covariance().diagonal().cwiseSqrt();
    const Eigen::VectorXd sd_w = m->process_covariance(X, u).diagonal().cwiseSqrt();
    worst(m->propagate(X, u), m->flow(X, u), transient ? sd_P : sd_w, transient ? eps_P_mean : eps_mean);
    for (Eigen::Index i = 0; i < chi.cols(); ++i)
      worst(Y.col(i), m->flow(chi.col(i), u), transient ? sd_P : Eigen::VectorXd(Qd.diagonal().cwiseSqrt()),
            transient ? eps_P_sigma : eps_sigma);
  };
  const test::ConsistencyResult r =
      test::run_consistency<obs::UnscentedKalmanFilter>(units::kph_to_mps(80.0), true, 4.0, 41, on_sample);
  BOOST_TEST_MESSAGE("max |f - flow| / sqrt(Qd_ii) after 50 ms: true state " << eps_mean << ", sigma points "
                     << eps_sigma << "; first 50 ms / sqrt(P_ii): true state " << eps_P_mean << ", sigma points "
                     << eps_P_sigma << " (max |phi| " << r.max_abs_phi << " rad)");
  BOOST_CHECK_LE(eps_mean, 0.018);
  BOOST_CHECK_LE(eps_sigma, 0.018);
}
