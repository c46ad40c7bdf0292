// Tests of the Kalman filters with augmentation states (kalman_augmented_model.cpp, ekf.cpp, ukf.cpp,
// kalman_observer.cpp; docs/observer.md sec. 10.8): the augmented Jourdain model linearizes to the
// augmented pair of the Luenberger design (one definition of each disturbance), both filters on the
// augmented linear-Gaussian model are the augmented discrete Kalman filter at its DARE steady
// state, an injected constant IMU bias is estimated within 3 sigma, the covariance stays SPD over a
// long noisy run and the filters are consistent (NEES) on the augmented Jourdain plant.
#define BOOST_TEST_MODULE kalman_augmented_test
#include <boost/test/unit_test.hpp>

#include "kalman_fixtures.hpp"

#include <Eigen/Eigenvalues>

#include "moto/estimator/linear/dare.hpp"
#include "moto/estimator/linear/discretize.hpp"
#include "moto/estimator/linear/observability.hpp"
#include "moto/estimator/observer/augmentation.hpp"
#include "moto/estimator/observer/kalman_augmented_model.hpp"
#include "moto/estimator/observer/observability_report.hpp"
#include "moto/io/augmentation_loader.hpp"
#include "moto/io/weights_loader.hpp"

using namespace moto;
using Ekf = obs::ExtendedKalmanFilter;
using Ukf = obs::UnscentedKalmanFilter;

namespace {

const obs::Augmentation& bias_aug() {  // the filters' IMU-bias augmentation (3 random walks)
  static const obs::Augmentation a = io::load_augmentation(test::source_path("data/augmentation/kalman_imu_bias.toml"));
  return a;
}
/// The opt-in six-bias file with the standstill calibration (docs/observer.md sec. 10.8): its noise model
/// and prior here; the calibration is the run's (standstill_calibration_test, ekf_vs_schedule_test).
const obs::Augmentation& calibrated_aug() {
  static const obs::Augmentation a =
      io::load_augmentation(test::source_path("data/augmentation/kalman_imu_bias_calibrated.toml"));
  return a;
}
const obs::Augmentation& imu_aug() {  // the Luenberger one, with the resistances (dense path)
  static const obs::Augmentation a = io::load_augmentation(test::source_path("data/augmentation/imu_aug.toml"));
  return a;
}
const obs::DesignWeights& kalman_weights() {
  static const obs::DesignWeights w = io::load_weights(test::source_path("data/weights/kalman.toml"));
  return w;
}
std::shared_ptr<const obs::AugmentedJourdainKalmanModel> model(const obs::Augmentation& a,
                                                               const obs::DesignWeights& w) {
  return std::make_shared<const obs::AugmentedJourdainKalmanModel>(test::gsxr1000(), ModelConfig{}, test::imu_set(), w, a);
}
Eigen::VectorXd with_zero_disturbances(const State& X, int k) {
  Eigen::VectorXd x = Eigen::VectorXd::Zero(ix::n + k);
  x.head<ix::n>() = X;
  return x;
}
double rel(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) { return (a - b).norm() / b.norm(); }

}  // namespace

// At X*, u*, d = 0 the augmented model's continuous linearization is augment()'s pair, for the
// decoupled (biases) and the dense (resistances, imu_aug.toml) paths: the same Jacobian evaluations
// (exact AD of h and of the output map) and the same effect functions, so only rounding differs
// (the held model against a fresh one: ~1e-16 relative; 1e-12 leaves four orders). Its sampled
// Phi, Qd equal e^{A_a dt} and the Van Loan integral of (A_a, Q_a) (linear::van_loan),
// compared in nominal units (augmented_prior_scale) with the limits of kalman_model_test for the
// same 14 x 14 kernel (series bounds 1e-12 and 1e-8 plus the doubling ladders' rounding: 1e-11 and
// 1e-8); the dense path (resistances) takes both from linear::van_loan itself.
BOOST_AUTO_TEST_CASE(augmented_model_linearizes_to_the_augmented_pair) {
  const VehicleParams& p = test::gsxr1000();
  for (const obs::Augmentation* a : {&bias_aug(), &imu_aug()}) {
    const obs::ObserverDesign d =
        obs::design_observer(p, ModelConfig{}, test::imu_set(), units::kph_to_mps(80.0), kalman_weights());
    const obs::AugmentedModel am = obs::augment(p, d, *a);
    const auto m = model(*a, kalman_weights());
    const Eigen::VectorXd x = with_zero_disturbances(d.X_star, a->size());
    Eigen::MatrixXd A_a, C_a;
    m->continuous(x, d.u_star, A_a, C_a);
    BOOST_TEST_MESSAGE(a->name << ": A_a " << rel(A_a, am.A) << ", C_a " << rel(C_a, am.C));
    BOOST_CHECK_LE(rel(A_a, am.A), 1e-12);
    BOOST_CHECK_LE(rel(C_a, am.C), 1e-12);
    BOOST_CHECK_EQUAL(m->coupled(), a == &imu_aug());
    const obs::KalmanOutput o = m->output(x, d.u_star);  // C and the input Jacobian D of the same pair
    BOOST_CHECK_LE(rel(o.C, am.C), 1e-12);
    BOOST_CHECK_LE(rel(o.D, am.D), 1e-12);
    Eigen::MatrixXd Q_a = Eigen::MatrixXd::Zero(m->states(), m->states());
    Q_a.topLeftCorner(ix::n, ix::n) = obs::process_weights(kalman_weights());
    for (int i = 0; i < a->size(); ++i) Q_a(ix::n + i, ix::n + i) = a->states[static_cast<std::size_t>(i)].process_weight;
    const linear::VanLoanResult ref = linear::van_loan(A_a, Q_a, m->dt());  // the reference of kalman_model_test
    const obs::KalmanTransition tr = m->transition(x, d.u_star);
    const Eigen::VectorXd N = obs::augmented_prior_scale(p, *a);
    const Eigen::MatrixXd Ni = N.cwiseInverse().asDiagonal(), Nd = N.asDiagonal();
    const double e_phi = rel(Ni * tr.Phi * Nd, Ni * ref.Phi * Nd), e_qd = rel(Ni * tr.Qd * Ni, Ni * ref.W * Ni);
    BOOST_TEST_MESSAGE(a->name << ": Phi " << e_phi << ", Qd " << e_qd);
    BOOST_CHECK_LE(e_phi, 1e-11);
    BOOST_CHECK_LE(e_qd, 1e-8);
  }
}

// The filters' prior std per disturbance (augmented_prior_scale): a file's prior_std when every state has
// one (imu_aug.toml: 30 N, 0.01 rad/s, 0.1 and 0.11 m/s^2, where the kinds' bounds are 100 N, 0.01 rad/s
// and 0.1 m/s^2), else the kind's nominal scale (kalman_imu_bias.toml); the 14 states' part the same.
BOOST_AUTO_TEST_CASE(augmented_prior_takes_the_files_prior_std) {
  const VehicleParams& p = test::gsxr1000();
  for (const obs::Augmentation* a : {&bias_aug(), &imu_aug()}) {
    const Eigen::VectorXd s = obs::augmented_prior_scale(p, *a);
    BOOST_REQUIRE_EQUAL(s.size(), ix::n + a->size());
    BOOST_TEST((s.head<ix::n>() - obs::nominal_state_scale(p)).cwiseAbs().maxCoeff() == 0.0);
    for (int i = 0; i < a->size(); ++i) {
      const obs::DisturbanceSpec& d = a->states[static_cast<std::size_t>(i)];
      BOOST_TEST(s(ix::n + i) == (a->has_prior() ? d.prior_std : obs::nominal_scale(d.kind)), a->name << " " << i);
    }
  }
  BOOST_REQUIRE(imu_aug().has_prior() && !bias_aug().has_prior());
  BOOST_TEST(imu_aug().states.front().prior_std != obs::nominal_scale(imu_aug().states.front().kind));  // the case tells them apart
}

namespace {

/// The augmented linear-Gaussian case: the augmented model's linearization at 80 km/h (bias
/// augmentation, Kalman weights) with psi removed (decoupled, never observable), in nominal units
/// (augmented_prior_scale: every state weighs alike in the relative norms), as an LTI model; its
/// DARE (P, G) and the augmented Luenberger design's discrete gain L on the same noise model.
struct AugmentedLinearCase {
  std::shared_ptr<const obs::LinearKalmanModel> m;
  linear::DareResult dare;
  Eigen::MatrixXd L_design;  ///< design_augmented's L, kept rows, nominal units
  Eigen::MatrixXd Ad_design, Qd_design;  ///< design_augmented's Ad (kept block) and Van Loan Qd, nominal units
};
AugmentedLinearCase augmented_linear_case() {
  const VehicleParams& p = test::gsxr1000();
  obs::DesignOptions dopt;
  dopt.rate_hz = test::imu_set().rate_hz;  // discrete at the filters' rate
  const obs::ObserverDesign base =
      obs::design_observer(p, ModelConfig{}, test::imu_set(), units::kph_to_mps(80.0), kalman_weights(), dopt);
  const obs::AugmentedDesign ad = obs::design_augmented(p, base, bias_aug(), dopt);
  const auto am = model(bias_aug(), kalman_weights());
  Eigen::MatrixXd A, C;
  am->continuous(with_zero_disturbances(base.X_star, bias_aug().size()), base.u_star, A, C);
  const Eigen::VectorXd N = obs::augmented_prior_scale(p, bias_aug());
  const Eigen::MatrixXd Ninv = N.cwiseInverse().asDiagonal();
  Eigen::MatrixXd B = Eigen::MatrixXd::Zero(A.rows(), iu::n);
  B.topRows(ix::n) = base.B;
  const linear::ReducedSystem r =
      linear::remove_decoupled_states(Ninv * A * N.asDiagonal(), Ninv * B, C * N.asDiagonal(), base.D);
  BOOST_REQUIRE_EQUAL(r.removed.size(), 1u);  // psi only
  Eigen::MatrixXd Q = Eigen::MatrixXd::Zero(A.rows(), A.rows());
  Q.topLeftCorner(ix::n, ix::n) = obs::process_weights(kalman_weights());
  for (int i = 0; i < bias_aug().size(); ++i) Q(ix::n + i, ix::n + i) = bias_aug().states[static_cast<std::size_t>(i)].process_weight;
  const Eigen::MatrixXd Q_phys = Q;
  Q = (Ninv * Q * Ninv).bottomRightCorner(A.rows() - 1, A.rows() - 1).eval();  // psi is state 0
  AugmentedLinearCase c;
  c.m = std::make_shared<const obs::LinearKalmanModel>(r.A, r.B, r.C, r.D, Q,
                                                        obs::measurement_weights(kalman_weights(), test::imu_set()),
                                                        1.0 / test::imu_set().rate_hz);
  const obs::KalmanOutput out = c.m->output(Eigen::VectorXd::Zero(r.A.rows()), Eigen::VectorXd::Zero(iu::n));
  c.dare = linear::solve_dare(c.m->Ad(), out.C, c.m->Qd(), c.m->measurement_covariance());
  c.L_design = (Ninv * ad.L).bottomRows(A.rows() - 1);
  const Eigen::Index nr = A.rows() - 1;
  c.Ad_design = (Ninv * ad.Ad * N.asDiagonal()).bottomRightCorner(nr, nr);
  const Eigen::MatrixXd Nr_inv = Ninv.bottomRightCorner(nr, nr);  // psi is state 0
  c.Qd_design = Nr_inv * linear::discrete_noise_covariance(A.bottomRightCorner(nr, nr), Q_phys.bottomRightCorner(nr, nr),
                                                           c.m->dt()) * Nr_inv;  // as design_augmented, physical units
  return c;
}

/// Filter started at the DARE's a-priori P (the fixed point of the Riccati recursion): K_k = G and
/// P_{k|k-1} = P at every sample of a 2 s noisy run. Tolerance 1e-9 as kalman_linear_cases.hpp: the
/// same recursion in another algebraic form, rounding ~cond(S) eps per step contracted by the
/// stable error dynamics. Starting at the fixed point makes the identity independent of the
/// convergence rate (the lateral biases converge at ~5e-6 1/s, sec. 11: no run converges to 1e-9).
template <class Filter>
void check_dare_fixed_point(const AugmentedLinearCase& c) {
  const Eigen::Index n = c.m->states();
  Filter f(c.m, Eigen::VectorXd::Zero(n), c.dare.P);
  test::Normal rng(7);
  Eigen::VectorXd x = rng.draw(test::chol(c.dare.P));
  const Eigen::MatrixXd sqrt_Qd = test::chol(c.m->Qd()), sqrt_Rd = test::chol(c.m->measurement_covariance());
  double dK = 0.0, dP = 0.0;
  for (int k = 0; k < 400; ++k) {
    const Eigen::VectorXd u = Eigen::VectorXd::Constant(iu::n, std::sin(0.7 * k));
    f.step(u, c.m->measure(x, u) + rng.draw(sqrt_Rd));
    dK = std::max(dK, rel(f.gain(), c.dare.G));
    dP = std::max(dP, rel(f.prior_covariance(), c.dare.P));
    x = c.m->propagate(x, u) + rng.draw(sqrt_Qd);
  }
  BOOST_TEST_MESSAGE("vs DARE over 400 samples: K " << dK << ", P_prior " << dP);
  BOOST_CHECK_LE(dK, 1e-9);
  BOOST_CHECK_LE(dP, 1e-9);
}

}  // namespace

// With round tyres in the filters' weights (the danger filters' [model] crown radii), the augmented
// model's output map must use the same round-tyre vehicle as its base model: with zero disturbances
// the two evaluate one function of one vehicle by two paths (the output map of the held linearization
// against the base's direct one), so they agree to rounding, ~1e-15 of the channels' size; 1e-12
// leaves three orders. A leaning, turning state is taken, where the thin-disc output map (the IMU
// rolling about the ground line instead of the crown line, ~r_c,r sin(phi) = 0.045 m away, and the
// thin disc's slips) differs by 1.54 in the largest channel (measured with the defect planted), for
// the decoupled (biases) and the dense (resistances) paths alike.
BOOST_AUTO_TEST_CASE(augmented_output_uses_the_filters_round_tyre_vehicle) {
  obs::DesignWeights w = kalman_weights();
  w.crown_radius_front = 0.06;  // m, the realistic machine's (data/danger/kalman.toml)
  w.crown_radius_rear = 0.09;
  State X = State::Zero();
  X(ix::v_x) = units::kph_to_mps(60.0);
  X(ix::phi) = 30.0 * units::kDeg;
  X(ix::delta) = 0.02;
  X(ix::psi_dot) = 0.3;
  X(ix::phi_dot) = 0.4;
  X(ix::thf_dot) = X(ix::v_x) / test::gsxr1000().front_wheel.radius;
  X(ix::thr_dot) = X(ix::v_x) / test::gsxr1000().rear_wheel.radius;
  const Eigen::VectorXd u = Eigen::VectorXd::Zero(iu::n);
  for (const obs::Augmentation* a : {&bias_aug(), &imu_aug()}) {  // decoupled and dense paths
    const auto m = model(*a, w);
    const Eigen::VectorXd x = with_zero_disturbances(X, a->size());
    const Eigen::VectorXd y_base = m->base().output(X, u).y0;
    for (const Eigen::VectorXd& y : {Eigen::VectorXd(m->output(x, u).y0), m->measure(x, u)}) {
      BOOST_TEST_MESSAGE(a->name << ": max |y_aug - y_base| = " << (y - y_base).cwiseAbs().maxCoeff());
      BOOST_CHECK_LE((y - y_base).cwiseAbs().maxCoeff(), 1e-12 * y_base.cwiseAbs().maxCoeff());
    }
  }
}

BOOST_AUTO_TEST_CASE(augmented_filters_are_the_augmented_discrete_kalman_filter) {
  const AugmentedLinearCase c = augmented_linear_case();
  // The DARE gain is the augmented Luenberger design's discrete gain on the same noise model
  // (design_augmented: exact ZOH, Van Loan on the reduced pair, Rd = R / dt, the same DARE). The
  // two discretise in different units (physical there, nominal here): Pade's e^{A dt} (linear::zoh)
  // on the stiff unbalanced A differs between the scalings by delta (measured below), and the DARE
  // amplifies a perturbation of Ad or Qd by ~1 / (1 - rho^2), rho the slowest closed-loop |z|:
  // limit (delta_Ad + delta_Qd + 100 eps) / (1 - rho^2).
  const obs::KalmanOutput out = c.m->output(Eigen::VectorXd::Zero(c.m->states()), Eigen::VectorXd::Zero(iu::n));
  const Eigen::MatrixXd I = Eigen::MatrixXd::Identity(c.m->states(), c.m->states());
  const double rho =
      Eigen::EigenSolver<Eigen::MatrixXd>((I - c.dare.G * out.C) * c.m->Ad(), false).eigenvalues().cwiseAbs().maxCoeff();
  const double delta = rel(c.Ad_design, c.m->Ad()) + rel(c.Qd_design, c.m->Qd());
  const double tol = (delta + 100.0 * 2.220446049250313e-16) / (1.0 - rho * rho);
  BOOST_TEST_MESSAGE("DARE G vs design_augmented L: " << rel(c.dare.G, c.L_design) << " (delta " << delta
                                                      << ", 1 - rho " << 1.0 - rho << ", limit " << tol << ")");
  BOOST_REQUIRE_LT(rho, 1.0);
  BOOST_CHECK_LE(rel(c.dare.G, c.L_design), tol);
  check_dare_fixed_point<Ekf>(c);
  check_dare_fixed_point<Ukf>(c);
  // And from an identity prior both equal the textbook filter at every sample (kalman_fixtures.hpp).
  const test::LinearComparison e = test::compare_with_reference<Ekf>(*c.m, Eigen::MatrixXd::Identity(c.m->states(), c.m->states()), 400, 8);
  const test::LinearComparison u = test::compare_with_reference<Ukf>(*c.m, Eigen::MatrixXd::Identity(c.m->states(), c.m->states()), 400, 8);
  BOOST_TEST_MESSAGE("vs reference KF: EKF x " << e.x_rel << " P " << e.P_rel << "; UKF x " << u.x_rel << " P " << u.P_rel);
  BOOST_CHECK_LE(std::max({e.x_rel, e.P_rel, u.x_rel, u.P_rel}), 1e-9);
}

namespace {

/// The augmented Jourdain plant at straight running (speed [m/s]), seeded: x = [X; b] with the
/// model's own noise, x_0 = [X*; 0] + N(0, P0), X_{k+1} = flow(X_k, u*) (RK4, kalman_model.hpp),
/// b_{k+1} = b_k, both plus w_k ~ N(0, Qd(x_k, u*)), y_k = g(X_k) + b_k + v_k, v_k ~ N(0, Rd).
/// With `bias` the plant's b is that constant vector instead (no process noise at all: the
/// deterministic Jourdain plant with an injected bias). The filter starts at [X*; 0] with P0.
/// NEES of the 14 states (their block of P, as the run loop's) at every sample; on_sample(filter,
/// x_true) after each update.
template <class Filter>
test::ConsistencyResult run_augmented(const obs::Augmentation& a, const obs::DesignWeights& w, const Eigen::MatrixXd& P0,
                                      double speed, double seconds, std::uint64_t seed, const Eigen::VectorXd* bias,
                                      const std::function<void(const Filter&, const Eigen::VectorXd&)>& on_sample = {}) {
  const auto m = model(a, w);
  const int k = a.size();
  const Equilibrium eq = straight_running_equilibrium(test::gsxr1000(), ModelConfig{}, speed);
  test::Normal rng(seed);
  const Eigen::VectorXd x_star = with_zero_disturbances(eq.X, k);
  Eigen::VectorXd x = bias ? Eigen::VectorXd(x_star) : Eigen::VectorXd(x_star + rng.draw(test::chol(P0)));
  if (bias) x.tail(k) = *bias;
  const Eigen::MatrixXd sqrt_Rd = test::chol(m->measurement_covariance());
  Filter f(m, x_star, P0);
  const test::ChiSquareBand band = test::chi_square_band_95(ix::n);
  test::ConsistencyResult r;
  const int steps = static_cast<int>(std::lround(seconds / m->dt()));
  for (int i = 0; i < steps; ++i) {
    f.step(eq.u, m->measure(x, eq.u) + rng.draw(sqrt_Rd));
    if (on_sample) on_sample(f, x);
    const Eigen::MatrixXd P = f.covariance();
    const double e = obs::nees(f.estimate().head(ix::n), x.head(ix::n), P.topLeftCorner(ix::n, ix::n));
    r.inside += (e >= band.lo && e <= band.hi) ? 1 : 0;
    r.mean_nees += e / steps;
    ++r.samples;
    r.max_abs_phi = std::max(r.max_abs_phi, std::abs(x(ix::phi)));
    x.head<ix::n>() = m->base().flow(x.head<ix::n>(), eq.u);
    if (!bias) x += rng.draw(obs::detail::psd_factor(m->process_covariance(x, eq.u)));
  }
  return r;
}

/// The consistency runs' prior: a tenth of a nominal excursion per state (kalman_fixtures.hpp),
/// the biases' included (0.01 m/s^2, 1e-3 rad/s).
Eigen::MatrixXd consistency_prior(const obs::Augmentation& a) {
  return (0.1 * obs::augmented_prior_scale(test::gsxr1000(), a)).cwiseAbs2().asDiagonal();
}

/// The plants' IMU biases (data/sensors/imu.toml) in the augmentation's order.
Eigen::VectorXd imu_biases(const obs::Augmentation& a) {
  Eigen::VectorXd b(a.size());
  for (int i = 0; i < b.size(); ++i) {
    const int row = obs::disturbance_channel(test::imu_set(), a.states[static_cast<std::size_t>(i)].kind);
    b(i) = test::imu_set().channels[static_cast<std::size_t>(row)].bias;
  }
  return b;
}

}  // namespace

// The deterministic Jourdain plant at 80 km/h with the imu.toml biases injected and the IMU noise,
// the suite's noise model (kalman.toml, the bias file's q) and prior (P0 = diag(N^2), bias sigma
// 0.1 m/s^2 / 0.01 rad/s): after 20 s every bias estimate is within 3 sigma of the injected value,
// and the longitudinal, vertical and pitch biases, which nothing else in the model can explain at
// straight running, are resolved: sigma below a third of the bias itself. The opt-in six-bias file
// (its prior, no calibration: the lateral biases from the ride alone) the same, with the same seed.
template <class Filter>
void check_injected_bias(const obs::Augmentation& a) {
  const Eigen::VectorXd b = imu_biases(a);
  const Eigen::MatrixXd P0 = obs::augmented_prior_scale(test::gsxr1000(), a).cwiseAbs2().asDiagonal();
  Eigen::VectorXd d_hat, sigma;
  run_augmented<Filter>(a, kalman_weights(), P0, units::kph_to_mps(80.0), 20.0, 41, &b,
                        [&](const Filter& f, const Eigen::VectorXd&) {
                          d_hat = f.estimate().tail(b.size());
                          sigma = f.covariance().diagonal().tail(b.size()).cwiseSqrt();
                        });
  for (int i = 0; i < b.size(); ++i) {
    const obs::Disturbance kind = a.states[static_cast<std::size_t>(i)].kind;
    BOOST_TEST_MESSAGE(a.name << " " << obs::to_string(kind) << ": injected " << b(i) << ", estimate " << d_hat(i) << " +- " << sigma(i));
    BOOST_CHECK_LE(std::abs(d_hat(i) - b(i)), 3.0 * sigma(i));
    if (kind == obs::Disturbance::accel_bias_x || kind == obs::Disturbance::accel_bias_z ||
        kind == obs::Disturbance::gyro_bias_y)
      BOOST_CHECK_LE(sigma(i), std::abs(b(i)) / 3.0);
  }
}
BOOST_AUTO_TEST_CASE(ekf_estimates_an_injected_constant_bias) { check_injected_bias<Ekf>(bias_aug()); }
BOOST_AUTO_TEST_CASE(ukf_estimates_an_injected_constant_bias) { check_injected_bias<Ukf>(bias_aug()); }
BOOST_AUTO_TEST_CASE(ekf_estimates_injected_biases_of_the_six_bias_file) { check_injected_bias<Ekf>(calibrated_aug()); }
BOOST_AUTO_TEST_CASE(ukf_estimates_injected_biases_of_the_six_bias_file) { check_injected_bias<Ukf>(calibrated_aug()); }

// 30 s of the noisy augmented plant at 80 km/h (6000 samples): P symmetric and, in nominal units,
// positive definite (smallest eigenvalue > 0) at every sample, for both filters.
template <class Filter>
void check_spd_long_run() {
  const Eigen::VectorXd N = obs::augmented_prior_scale(test::gsxr1000(), bias_aug());
  const Eigen::MatrixXd Ninv = N.cwiseInverse().asDiagonal();
  double asym = 0.0, min_eig = 1e300;
  const test::ConsistencyResult r = run_augmented<Filter>(
      bias_aug(), test::consistency_weights(), consistency_prior(bias_aug()), units::kph_to_mps(80.0), 30.0, 51, nullptr,
      [&](const Filter& f, const Eigen::VectorXd&) {
        const Eigen::MatrixXd P = f.covariance();
        asym = std::max(asym, (P - P.transpose()).cwiseAbs().maxCoeff() / P.cwiseAbs().maxCoeff());
        min_eig = std::min(min_eig, Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(Ninv * P * Ninv, Eigen::EigenvaluesOnly)
                                        .eigenvalues()(0));
      });
  BOOST_TEST_MESSAGE("long run: asymmetry " << asym << ", min eig (nominal units) " << min_eig << ", NEES mean "
                                            << r.mean_nees << ", inside " << r.fraction());
  BOOST_CHECK_EQUAL(r.samples, 6000);
  BOOST_CHECK_EQUAL(asym, 0.0);
  BOOST_CHECK_GT(min_eig, 0.0);
}
BOOST_AUTO_TEST_CASE(ekf_covariance_spd_over_a_long_noisy_run) { check_spd_long_run<Ekf>(); }
BOOST_AUTO_TEST_CASE(ukf_covariance_spd_over_a_long_noisy_run) { check_spd_long_run<Ukf>(); }

// Consistency on the augmented plant with the filters' own noise (consistency weights for the 14
// states, the bias file's q), straight running, 10 s per speed (2000 samples), in two parts:
//  - the 14 states: their NEES (14 dof, the run loop's) inside the 95 % band on >= 90 % of the
//    samples, the criterion of kalman_consistency_cases.hpp (~70 independent samples per run);
//  - the biases: their errors barely change over a run (q is a drift of 5e-4 m/s^2 per 100 s), so
//    a run holds one draw of their NEES, not thousands: the end-of-run bias NEES e_b^T P_b^-1 e_b
//    summed over the runs (independent seeds) ~ chi2(3 runs), inside its two-sided 95 % band.
// A fraction test over the full 17-state NEES would count that one persistent draw 2000 times.
// The opt-in six-bias file the same (its q, prior and the same seeds; chi2(18) for its biases).
template <class Filter>
void check_augmented_consistency(const obs::Augmentation& a, std::uint64_t seed, const std::vector<double>& speeds_kph) {
  const int k = a.size();
  double bias_nees = 0.0;
  for (std::size_t i = 0; i < speeds_kph.size(); ++i) {
    double e_b = 0.0;
    const test::ConsistencyResult r = run_augmented<Filter>(
        a, test::consistency_weights(), consistency_prior(a), units::kph_to_mps(speeds_kph[i]), 10.0, seed + i, nullptr,
        [&](const Filter& f, const Eigen::VectorXd& x) {
          e_b = obs::nees(f.estimate().tail(k), x.tail(k), f.covariance().bottomRightCorner(k, k));
        });
    BOOST_TEST_MESSAGE(a.name << " " << speeds_kph[i] << " km/h: NEES mean " << r.mean_nees << " (14 states), inside 95 % band "
                                     << r.fraction() << "; end-of-run bias NEES " << e_b << " (dof " << k << ")");
    BOOST_CHECK_GE(r.fraction(), 0.90);
    bias_nees += e_b;
  }
  const int dof = k * static_cast<int>(speeds_kph.size());
  const test::ChiSquareBand band = test::chi_square_band_95(dof);
  BOOST_TEST_MESSAGE("bias NEES summed over the runs " << bias_nees << ", band [" << band.lo << ", " << band.hi
                                                       << "] (dof " << dof << ")");
  BOOST_CHECK(bias_nees >= band.lo && bias_nees <= band.hi);
}
BOOST_AUTO_TEST_CASE(ekf_consistent_with_augmentation) { check_augmented_consistency<Ekf>(bias_aug(), 61, {50.0, 80.0, 100.0}); }
BOOST_AUTO_TEST_CASE(ukf_consistent_with_augmentation) { check_augmented_consistency<Ukf>(bias_aug(), 62, {50.0, 80.0, 100.0}); }
BOOST_AUTO_TEST_CASE(ekf_consistent_with_the_six_bias_file) {
  check_augmented_consistency<Ekf>(calibrated_aug(), 61, {50.0, 80.0, 100.0});
}
BOOST_AUTO_TEST_CASE(ukf_consistent_with_the_six_bias_file) {
  check_augmented_consistency<Ukf>(calibrated_aug(), 62, {50.0, 80.0, 100.0});
}

// The runtime observer: 14-state estimate and covariance block, the disturbances apart, and
// reset() keeping the disturbance prior.
BOOST_AUTO_TEST_CASE(kalman_observer_exposes_the_14_states_and_the_disturbances) {
  const auto m = model(bias_aug(), kalman_weights());
  const Equilibrium eq = straight_running_equilibrium(test::gsxr1000(), ModelConfig{}, units::kph_to_mps(80.0));
  Eigen::VectorXd x0 = with_zero_disturbances(eq.X, bias_aug().size());
  x0(ix::n) = 0.01;
  const Eigen::MatrixXd P0 = obs::augmented_prior_scale(test::gsxr1000(), bias_aug()).cwiseAbs2().asDiagonal();
  obs::EkfObserver o(Ekf(m, x0, P0));
  BOOST_CHECK_EQUAL(o.estimate().size(), ix::n);
  BOOST_CHECK_EQUAL(o.covariance()->rows(), ix::n);
  BOOST_CHECK_EQUAL(o.disturbances().size(), bias_aug().size());
  BOOST_CHECK_EQUAL(o.disturbances()(0), 0.01);
  // (the last two members: no noise adaptation, no resistance prior, their defaults)
  const obs::Augmentation bad{"bad", {{obs::Disturbance::accel_bias_x, -1.0, 1.0}}, {}, {}};
  BOOST_CHECK_THROW(obs::AugmentedJourdainKalmanModel(test::gsxr1000(), ModelConfig{}, test::imu_set(), kalman_weights(), bad),
                    std::invalid_argument);  // negative time constant
  // A resistance state with load transfer: its load chain is not modelled, so refused; a bias is fine.
  ModelConfig transfer;
  transfer.load_transfer = true;
  const obs::Augmentation res{"res", {{obs::Disturbance::resistance_rear, 0.0, 10.0}}, {}, {}};
  BOOST_CHECK_THROW(obs::AugmentedJourdainKalmanModel(test::gsxr1000(), transfer, test::imu_set(), kalman_weights(), res),
                    std::invalid_argument);
  BOOST_CHECK_NO_THROW(obs::AugmentedJourdainKalmanModel(test::gsxr1000(), transfer, test::imu_set(), kalman_weights(),
                                                         bias_aug()));
}
