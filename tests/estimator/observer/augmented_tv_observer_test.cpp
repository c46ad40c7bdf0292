// Tests of estimator/src/observer/augmented_tv_observer.cpp: the time-varying (Riccati-recursion)
// augmented observer of docs/observer.md sec. 11.1 on the imu+aug design (data/augmentation/imu_aug.toml,
// data/weights/imu_aug.toml): its gain is the steady DARE gain L at the DARE's P and converges to L from
// the file's prior; its covariance is the error covariance of the linear-Gaussian model it assumes
// (Monte Carlo); a constant bias is estimated within its own covariance bound, sooner than by L.
#define BOOST_TEST_MODULE augmented_tv_observer_test
#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <limits>
#include <random>
#include <tuple>
#include <utility>
#include <vector>

#include <Eigen/Eigenvalues>

#include "moto/estimator/observer/augmented_observer.hpp"
#include "moto/estimator/observer/augmented_tv_observer.hpp"
#include "moto/estimator/units.hpp"
#include "moto/io/augmentation_loader.hpp"
#include "moto/io/sensor_loader.hpp"
#include "moto/io/weights_loader.hpp"
#include "test_paths.hpp"
#include "vehicles.hpp"

using namespace moto;
using namespace moto::obs;

// Heap allocations of this program counted while g_count is set (glibc: malloc interposed over
// __libc_malloc, which also serves operator new and Eigen). Not under a sanitizer, which owns malloc.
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

/// The imu+aug design at `kph` (the suite's setting: imu set, imu_aug augmentation and weights), on
/// the fixed Qd (imu_aug.toml has no [adaptation]; cleared in case: the cases of sec. 11.1; sec. 11.2's
/// set their own).
AugmentedDesign imu_aug_design(double kph) {
  const VehicleParams& p = test::gsxr1000();
  const SensorSet set = io::load_sensor_set(test::source_path("data/sensors/imu.toml"));
  Augmentation a = io::load_augmentation(test::source_path("data/augmentation/imu_aug.toml"));
  a.adaptation = {};
  const DesignWeights w = io::load_weights(test::source_path("data/weights/imu_aug.toml"));
  return design_augmented(p, design_observer(p, ModelConfig{}, set, units::kph_to_mps(kph), w), a);
}

/// Relative Frobenius distance of the gain from L.
double gain_error(const AugmentedTimeVaryingObserver& o, const AugmentedDesign& d) {
  return (o.gain() - d.L).norm() / d.L.norm();
}

/// One sample of the straight-running stream with outputs y* + dy at sample k.
SensorSample sample(const AugmentedDesign& d, int k, const Eigen::VectorXd& dy) {
  return SensorSample{k * d.dt, d.base.u_star, d.base.y_star + dy};
}

/// Condition number of the innovation covariance S = C_a P C_a^T + Rd (m x m) at covariance P (n x n).
double innovation_cond(const AugmentedDesign& d, const Eigen::MatrixXd& P) {
  const Eigen::MatrixXd S = d.model.C * P * d.model.C.transpose() + d.Rd;
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(S);
  return es.eigenvalues().maxCoeff() / es.eigenvalues().minCoeff();
}

}  // namespace

// The defining identity: at P_0 = the DARE's steady a-priori P, P is a fixed point of the recursion
// and K_k = L at every sample. Tolerance: the DARE is solved to a relative residual rho (design's
// discrete_riccati_residual), and each step's products add a relative rounding of ~ r eps (r kept
// states, sums of r terms). Each step thus injects a relative dP of (rho + r eps); the closed loop
// contracts it only by |z|^2 per step, and the bias modes have |z| ~ 1 - 2.5e-8, so over k = 2000
// steps nothing decays and the injections add: |dP| / |P| <= k (rho + r eps). A relative dP moves
// K = P C^T S^-1 by at most cond(S) times as much (the S^-1 factor); so tol = k cond(S) (rho + r eps),
// cond(S) evaluated at the DARE's P. A wrong recursion or a gain other than L is O(1) off.
BOOST_AUTO_TEST_CASE(gain_is_the_dare_gain_at_the_dare_covariance) {
  const AugmentedDesign d = imu_aug_design(80.0);
  AugmentedTimeVaryingObserver o({d});
  o.set_prior(d.P);
  o.reset(d.base.X_star);
  const Eigen::VectorXd dy = Eigen::VectorXd::Zero(d.base.y_star.size());
  const int K = 2000, r = d.states() - static_cast<int>(d.observability.decoupled.size());
  const double eps = std::numeric_limits<double>::epsilon();
  const double tol = K * innovation_cond(d, d.P) * (d.discrete_riccati_residual + r * eps);
  BOOST_TEST_MESSAGE("tolerance " << tol << " (cond(S) " << innovation_cond(d, d.P) << ")");
  double worst = 0.0;
  for (int k = 0; k < K; ++k) {
    o.update(sample(d, k, dy));
    worst = std::max(worst, gain_error(o, d));
  }
  BOOST_TEST_MESSAGE("max |K_k - L| / |L| over 10 s from the DARE's P: " << worst << " (DARE residual "
                     << d.discrete_riccati_residual << ")");
  BOOST_TEST(worst <= tol);
}

// From the file's prior the gain converges to L. The recursion's error shrinks as the closed loop's
// transition squared, |z|^{2k}, on modes whose information accumulates; the bias modes of straight
// running are slow (slowest discrete pole ~ -4.9e-6 1/s at 80 km/h: docs/observer.md sec. 11), so
// over a run the gain's distance from L falls from O(1) but not to zero. Asserted: monotone
// decrease at the checkpoints up to 15 s (measured 0.996, 4.6e-3, 9.7e-4, 2.35e-4 at 0 / 1 / 5 / 15 s),
// not from there to 60 s: with the shipped accel_bias_y weight (5e-3 (m/s^2)^2/s, docs/observer.md
// sec. 11.11) the distance is flat by 15 s and measured 2.37e-4 at 60 s, 0.7 % above the 15 s value (with
// the weight before, 1e-6, it still fell), and that after 60 s the gain is nearer L than half the distance
// between L and the limit of the same recursion with Rd doubled (the nearest wrong fixed point of a
// plausible defect, a noise model off by a factor 2, measured after the same 60 s): a recursion that
// converges to anything but L's fixed point fails it.
BOOST_AUTO_TEST_CASE(gain_converges_to_the_dare_gain_from_the_prior) {
  const AugmentedDesign d = imu_aug_design(80.0);
  AugmentedTimeVaryingObserver o({d});
  o.reset(d.base.X_star);
  const Eigen::VectorXd dy = Eigen::VectorXd::Zero(d.base.y_star.size());
  std::vector<double> err;
  const int N = static_cast<int>(std::lround(60.0 / d.dt));
  for (int k = 0; k < N; ++k) {
    o.update(sample(d, k, dy));
    if (k == 0 || k == 200 || k == 1000 || k == 3000 || k == N - 1) {
      err.push_back(gain_error(o, d));
      BOOST_TEST_MESSAGE("|K_k - L| / |L| at t = " << k * d.dt << " s: " << err.back());
    }
  }
  for (std::size_t i = 1; i + 1 < err.size(); ++i) BOOST_TEST(err[i] < err[i - 1]);  // to 15 s (above)
  AugmentedDesign d2 = d;  // the same design with Rd doubled: its recursion's limit is not L
  d2.Rd *= 2.0;
  AugmentedTimeVaryingObserver o2({d2});
  o2.reset(d.base.X_star);
  for (int k = 0; k < N; ++k) o2.update(sample(d, k, dy));
  const double wrong = gain_error(o2, d);
  BOOST_TEST_MESSAGE("|K_k - L| / |L| after 60 s with Rd doubled: " << wrong);
  BOOST_TEST(err.back() < 0.5 * wrong);
}

namespace {

/// A square root S (S S^T = M) of a symmetric PSD M (n x n), negative rounding eigenvalues clipped.
Eigen::MatrixXd psd_sqrt(const Eigen::MatrixXd& M) {
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(0.5 * (M + M.transpose()));
  return es.eigenvectors() * es.eigenvalues().cwiseMax(0.0).cwiseSqrt().asDiagonal();
}

/// NEES of an error on the kept states kp (e_full n [state units], Pf n x n [state unit^2]), in
/// correlation form (P's scales span ~1e-8..1e4): es = e / sqrt(diag P), nees = es^T Rho^-1 es.
struct KeptNees {
  double nees;
  Eigen::VectorXd es;  ///< r normalised errors
  Eigen::MatrixXd P;   ///< r x r kept block of Pf
};
KeptNees kept_nees(const Eigen::VectorXd& e_full, const Eigen::MatrixXd& Pf, const std::vector<Eigen::Index>& kp) {
  const int r = static_cast<int>(kp.size());
  Eigen::VectorXd e(r);
  Eigen::MatrixXd P(r, r);
  for (int i = 0; i < r; ++i) {
    e(i) = e_full(kp[i]);
    for (int j = 0; j < r; ++j) P(i, j) = Pf(kp[i], kp[j]);
  }
  const Eigen::VectorXd s = P.diagonal().cwiseSqrt();
  const Eigen::MatrixXd Rho = s.cwiseInverse().asDiagonal() * P * s.cwiseInverse().asDiagonal();
  const Eigen::VectorXd es = e.cwiseQuotient(s);
  return {es.dot(Rho.ldlt().solve(es)), es, P};
}

/// Wilson-Hilferty quantile of chi-square with nu degrees of freedom at standard-normal quantile z.
double chi2_quantile(double nu, double z) {
  const double a = 2.0 / (9.0 * nu);
  return nu * std::pow(1.0 - a + z * std::sqrt(a), 3);
}

}  // namespace

// Monte Carlo on the model the filter assumes: the design's own discrete pair at 80 km/h, z_{k+1} =
// Ad z_k + w_k, dy_k = C_a z_k + v_k, w ~ N(0, Qd), v ~ N(0, Rd), z_0 ~ N(0, P_0) (the prior about the
// estimate's start X*, d = 0), N = 200 runs of 5 s (1000 samples), seed fixed. If P_k is the error
// covariance, at each checked sample the sum over runs of e_i^2 / P_ii is chi-square with N degrees
// of freedom per state i, and of the NEES e^T P^-1 e chi-square with N r (kept states r). Bounds:
// two-sided, Bonferroni over the 4 checkpoints x (r + 1) statistics at a family-wise 1e-3, z = 4.4
// (Wilson-Hilferty: per-state ratio within [0.62, 1.50], NEES / (N r) within [0.90, 1.10]). A wrong gain (e.g. L instead of K_k)
// or a wrong covariance update breaks the NEES at the early checkpoints by far more.
BOOST_AUTO_TEST_CASE(monte_carlo_error_covariance_matches_p_k) {
  const AugmentedDesign d = imu_aug_design(80.0);
  const std::vector<Eigen::Index> kp = kept_states(d);
  const int n = d.states(), r = static_cast<int>(kp.size()), N = 200, K = 1000;
  const std::vector<int> checks{0, 10, 100, K - 1};
  const Eigen::MatrixXd P0 = time_varying_prior(d);
  const Eigen::MatrixXd SQ = psd_sqrt(d.Qd), SR = psd_sqrt(d.Rd), S0 = psd_sqrt(P0);  // n x n, m x m, n x n
  std::mt19937 rng(20261216);
  std::normal_distribution<double> g;
  auto gauss = [&](Eigen::Index k) { Eigen::VectorXd x(k); for (Eigen::Index i = 0; i < k; ++i) x(i) = g(rng); return x; };
  std::vector<Eigen::VectorXd> ratio(checks.size(), Eigen::VectorXd::Zero(r));  // sum e_i^2 / P_ii
  std::vector<double> nees(checks.size(), 0.0);
  std::vector<Eigen::MatrixXd> P_at(checks.size());
  for (int run = 0; run < N; ++run) {
    AugmentedTimeVaryingObserver o({d});
    o.reset(d.base.X_star);
    Eigen::VectorXd z = S0 * gauss(n);  // n: the truth's deviation
    std::size_t c = 0;
    for (int k = 0; k < K; ++k) {
      if (k > 0) z = (d.Ad * z + SQ * gauss(n)).eval();
      const Eigen::VectorXd dy = d.model.C * z + SR * gauss(d.Rd.rows());
      o.update(sample(d, k, dy));
      if (c < checks.size() && k == checks[c]) {
        Eigen::VectorXd e_full(n);
        e_full << o.estimate() - d.base.X_star, o.disturbances();
        e_full -= z;
        const KeptNees kn = kept_nees(e_full, o.full_covariance(), kp);
        nees[c] += kn.nees;
        ratio[c] += kn.es.cwiseAbs2();
        P_at[c] = kn.P;
        ++c;
      }
    }
  }
  const double z = 4.4, lo1 = chi2_quantile(N, -z) / N, hi1 = chi2_quantile(N, z) / N;
  const double lor = chi2_quantile(N * r, -z) / (N * r), hir = chi2_quantile(N * r, z) / (N * r);
  for (std::size_t c = 0; c < checks.size(); ++c) {
    const double nees_ratio = nees[c] / (N * r);
    BOOST_TEST_MESSAGE("sample " << checks[c] << ": NEES / (N r) " << nees_ratio << " (bounds " << lor << ".." << hir
                       << "), per-state ratios " << (ratio[c] / N).minCoeff() << ".." << (ratio[c] / N).maxCoeff());
    BOOST_TEST(nees_ratio > lor);
    BOOST_TEST(nees_ratio < hir);
    for (int i = 0; i < r; ++i) {
      BOOST_TEST(ratio[c](i) / N > lo1, "state " << kp[i] << " at sample " << checks[c]);
      BOOST_TEST(ratio[c](i) / N < hi1, "state " << kp[i] << " at sample " << checks[c]);
    }
  }
}

// A constant lateral accelerometer bias and yaw-gyro bias (with the other biases of data/sensors/imu.toml)
// on the Jourdain plant at straight running X* (50, 80 and 100 km/h): the measurements are exactly
// y* + b, noise free, so the linear error dynamics are exact. The filter's error is e_k = Phi_k e_0
// (Phi_k the product of its (I - K_j C_a) Ad) with e_0 = [0; -b] on the kept states, and its covariance
// is P_k = Phi_k P_0 Phi_k^T + (noise terms, PSD) >= Phi_k P_0 Phi_k^T; Cauchy-Schwarz gives, for each
// state i, e_k,i^2 <= (Phi_k P_0 Phi_k^T)_ii e_0^T P_0^-1 e_0 <= P_k,ii e_0^T P_0^-1 e_0: the bound the
// test asserts at every sample (relative margin 1e-9 for rounding). Against the steady gain (from the
// same start, same stream: deterministic): with the shipped accel_bias_y weight (5e-3 (m/s^2)^2/s,
// docs/observer.md sec. 11.11) the steady gain settles b_y within the run too, and after the suite's 15 s
// the time-varying gain's errors of b_y and the lean are above the steady runtime's, measured b_y 8.1e-4 /
// 1.20e-3 / 1.55e-3 against 6.7e-4 / 9.3e-4 / 1.14e-3 m/s^2 (1.21 / 1.28 / 1.35x), lean -0.1190 / -0.1992 /
// -0.2550 against -0.1179 / -0.1960 / -0.2491 deg at 50 / 80 / 100 km/h (with the weight before, 1e-6, the
// time-varying gain's were the smaller: it was sooner); asserted as measured, so that a change shows.
// b_wz is left at its bias by both (below).
BOOST_AUTO_TEST_CASE(lateral_biases_are_estimated_within_p_k_and_not_sooner_than_by_l) {
  const SensorSet set = io::load_sensor_set(test::source_path("data/sensors/imu.toml"));
  for (const double kph : {50.0, 80.0, 100.0}) {
    const AugmentedDesign d = imu_aug_design(kph);
    const Augmentation& a = d.augmentation;
    const std::vector<Eigen::Index> kp = kept_states(d);
    Eigen::VectorXd dy = Eigen::VectorXd::Zero(d.base.y_star.size()), e0 = Eigen::VectorXd::Zero(d.states());
    int i_by = -1, i_bz = -1;
    for (int i = 0; i < a.size(); ++i) {
      const Disturbance k = a.states[static_cast<std::size_t>(i)].kind;
      const int row = disturbance_channel(set, k);
      if (row < 0) continue;  // resistances
      dy(row) = set.channels[static_cast<std::size_t>(row)].bias;
      e0(ix::n + i) = -dy(row);  // the estimate starts at d = 0
      if (k == Disturbance::accel_bias_y) i_by = ix::n + i;
      if (k == Disturbance::gyro_bias_z) i_bz = ix::n + i;
    }
    BOOST_REQUIRE(i_by > 0);
    BOOST_REQUIRE(i_bz > 0);
    const Eigen::MatrixXd P0 = time_varying_prior(d);
    const double chi = e0.cwiseAbs2().cwiseQuotient(P0.diagonal()).sum();  // e_0^T P_0^-1 e_0 (P_0 diagonal)
    AugmentedTimeVaryingObserver tv({d});
    AugmentedDiscreteObserver ss(d);
    tv.reset(d.base.X_star);
    ss.reset(d.base.X_star);
    const int K = static_cast<int>(std::lround(15.0 / d.dt));
    double worst = 0.0;  // max_k,i e_k,i^2 / (P_k,ii chi)
    Eigen::VectorXd e_tv, e_ss;
    for (int k = 0; k < K; ++k) {
      const SensorSample s = sample(d, k, dy);
      tv.update(s);
      ss.update(s);
      // error = estimate - truth, truth = [0; b] = -e_0
      e_tv = (Eigen::VectorXd(d.states()) << tv.estimate() - d.base.X_star, tv.disturbances()).finished() + e0;
      e_ss = (Eigen::VectorXd(d.states()) << ss.estimate() - d.base.X_star, ss.disturbances()).finished() + e0;
      const Eigen::MatrixXd P = tv.full_covariance();
      for (const Eigen::Index i : kp) worst = std::max(worst, e_tv(i) * e_tv(i) / (P(i, i) * chi));
    }
    const Eigen::MatrixXd P = tv.full_covariance();
    BOOST_TEST_MESSAGE(kph << " km/h after 15 s: b_y error " << e_tv(i_by) << " (steady " << e_ss(i_by) << ", bias "
                       << -e0(i_by) << ", 1 sigma " << std::sqrt(P(i_by, i_by)) << ") m/s^2; b_wz error " << e_tv(i_bz)
                       << " (steady " << e_ss(i_bz) << ", bias " << -e0(i_bz) << ", 1 sigma " << std::sqrt(P(i_bz, i_bz))
                       << ") rad/s; lean error "
                       << e_tv(ix::phi) / units::kDeg << " (steady " << e_ss(ix::phi) / units::kDeg << ") deg; max e^2/(P chi) " << worst
                       << "; 1 sigma phi " << std::sqrt(P(ix::phi, ix::phi)) / units::kDeg << " deg, F_fy "
                       << std::sqrt(P(ix::F_fy, ix::F_fy)) << " N, F_ry " << std::sqrt(P(ix::F_ry, ix::F_ry)) << " N (steady DARE, a posteriori (I - L C_a) P: phi " << std::sqrt(((d.P - d.L * d.model.C * d.P))(ix::phi, ix::phi)) / units::kDeg
                       << " deg; a priori P: phi " << std::sqrt(d.P(ix::phi, ix::phi)) / units::kDeg
                       << " deg, b_y " << std::sqrt(d.P(i_by, i_by)) << " m/s^2)");
    BOOST_TEST(worst <= 1.0 + 1e-9);
    BOOST_TEST(std::abs(e_tv(i_by)) > std::abs(e_ss(i_by)));
    // The yaw-gyro bias is not resolved in 15 s by either gain under the design's process weights
    // (docs/observer.md sec. 11.1): its sigma stays at the prior's (measured 0.0099 of 0.01 rad/s),
    // so both errors stay at the bias; asserted as such, so that a change in either shows.
    BOOST_TEST(std::abs(e_tv(i_bz)) > 0.9 * std::abs(e0(i_bz)));
    BOOST_TEST(std::abs(e_ss(i_bz)) > 0.9 * std::abs(e0(i_bz)));
    BOOST_TEST(std::abs(e_tv(ix::phi)) > std::abs(e_ss(ix::phi)));
  }
}

// The scheduled form's bracket at the grid's ends: a schedule of copies of one design (relabelled
// speeds, ascending) whose speeds all lie above (below) the estimate clamps to the first (last)
// point with weight w = 0 (1) exactly, and v a + w b is then a exactly (1 a + 0 b, 0 a + 1 b in
// IEEE arithmetic), so the schedule steps bit for bit like the single design: estimate,
// disturbances, gain and covariance compared with ==, over a stream with a changing lateral
// specific force and yaw rate (the estimate's speed moves, the bracket rule runs every step).
BOOST_AUTO_TEST_CASE(schedule_of_copies_steps_bit_for_bit_like_the_single_design) {
  const AugmentedDesign d = imu_aug_design(80.0);
  for (const double shift : {+1.0, -1.0}) {  // copies above (clamp to the first), below (to the last)
    for (const int copies : {2, 3}) {
      std::vector<AugmentedDesign> ds(static_cast<std::size_t>(copies), d);
      for (int j = 0; j < copies; ++j) ds[static_cast<std::size_t>(j)].base.speed = d.base.speed + shift * (shift > 0 ? j + 1 : copies - j);
      AugmentedTimeVaryingObserver one({d}), sch(ds);
      one.reset(d.base.X_star);
      sch.reset(d.base.X_star);
      Eigen::VectorXd dy = Eigen::VectorXd::Zero(d.base.y_star.size());
      bool same = true;
      for (int k = 0; k < 400; ++k) {
        dy(1) = 1e-3 * std::sin(0.05 * k);  // lateral specific force [m/s^2]
        dy(5) = 1e-4 * std::cos(0.03 * k);  // a gyro channel [rad/s]
        const SensorSample s = sample(d, k, dy);
        one.update(s);
        sch.update(s);
        same = same && one.estimate() == sch.estimate() && one.disturbances() == sch.disturbances() &&
               one.gain() == sch.gain() && one.full_covariance() == sch.full_covariance();
      }
      BOOST_TEST(same, copies << " copies, shift " << shift);
    }
  }
}

// Between grid points: a schedule of the 50 and 100 km/h designs, run at 80 km/h, against one
// design whose matrices (Ad, Bd, C_a, D, Qd, Rd, X*, u*, y*) are interpolated by hand at w = 0.6.
// The stream is that design's own straight running (y*(80), u*(80), X_hat_0 = X*(80)), so the
// innovation is zero and the estimate's speed stays at 80 km/h to rounding: the two differ only by
// the rounding of w (a few eps) and of the products, which the recursion accumulates as in the
// first case: tol = k cond(S) (r + 2) eps relative (k = 400 steps, S at the prior, where it is
// largest; 2 eps for w and the blend). A wrong bracket or weight (e.g. w and 1 - w swapped, w = 0.4)
// moves the matrices by 20 % of the 50..100 km/h difference, far outside it.
BOOST_AUTO_TEST_CASE(schedule_between_grid_points_runs_the_interpolated_design) {
  const AugmentedDesign a = imu_aug_design(50.0), b = imu_aug_design(100.0);
  const double s = units::kph_to_mps(80.0), w = (s - a.base.speed) / (b.base.speed - a.base.speed), v = 1.0 - w;
  AugmentedDesign m = a;
  m.base.speed = s;
  m.base.X_star = v * a.base.X_star + w * b.base.X_star;
  m.base.u_star = v * a.base.u_star + w * b.base.u_star;
  m.base.y_star = v * a.base.y_star + w * b.base.y_star;
  m.Ad = v * a.Ad + w * b.Ad;
  m.Bd = v * a.Bd + w * b.Bd;
  m.model.C = v * a.model.C + w * b.model.C;
  m.model.D = v * a.model.D + w * b.model.D;
  m.Qd = v * a.Qd + w * b.Qd;
  m.Rd = v * a.Rd + w * b.Rd;
  AugmentedTimeVaryingObserver ref({m}), sch({a, b});
  ref.reset(m.base.X_star);
  sch.reset(m.base.X_star);
  const int K = 400, r = m.states() - static_cast<int>(m.observability.decoupled.size());
  const double tol = K * innovation_cond(m, time_varying_prior(m)) * (r + 2) * std::numeric_limits<double>::epsilon();
  const Eigen::VectorXd dy = Eigen::VectorXd::Zero(m.base.y_star.size());
  double worst_K = 0.0, worst_X = 0.0;
  for (int k = 0; k < K; ++k) {
    const SensorSample smp = sample(m, k, dy);
    ref.update(smp);
    sch.update(smp);
    worst_K = std::max(worst_K, (sch.gain() - ref.gain()).norm() / ref.gain().norm());
    worst_X = std::max(worst_X, ((sch.estimate() - ref.estimate()).cwiseQuotient(m.model.state_scale.head<ix::n>())).cwiseAbs().maxCoeff());
  }
  BOOST_TEST_MESSAGE("scheduled vs interpolated design at 80 km/h: max gain difference " << worst_K << ", estimate "
                     << worst_X << " of the state scales (tolerance " << tol << ", speed " << sch.gain_speed() << " m/s)");
  BOOST_TEST(std::abs(sch.gain_speed() - s) <= 1e-12 * s);
  BOOST_TEST(worst_K <= tol);
  BOOST_TEST(worst_X <= tol);
}

// set_disturbances takes exactly k entries (into the fixed storage) and refuses any other size.
BOOST_AUTO_TEST_CASE(set_disturbances_checks_the_size) {
  const AugmentedDesign d = imu_aug_design(80.0);
  AugmentedTimeVaryingObserver o({d});
  const Eigen::VectorXd good = Eigen::VectorXd::LinSpaced(d.augmentation.size(), 0.1, 0.5);
  o.set_disturbances(good);
  BOOST_TEST((o.disturbances().array() == good.array()).all());
  BOOST_CHECK_THROW(o.set_disturbances(Eigen::VectorXd::Zero(d.augmentation.size() + 1)), std::invalid_argument);
  BOOST_CHECK_THROW(o.set_disturbances(Eigen::VectorXd::Zero(0)), std::invalid_argument);
  BOOST_TEST((o.disturbances().array() == good.array()).all());  // a refused call leaves d as it was
}

// No allocation in update(): the fixed and the scheduled form (three points, so the interpolation
// runs), 200 steps after the first, with the samples built beforehand. Zero is exact.
BOOST_AUTO_TEST_CASE(update_does_not_allocate) {
#ifdef MOTO_NO_MALLOC_COUNT
  BOOST_TEST_MESSAGE("allocation count not available in this build (sanitizer or not glibc)");
#else
  const std::vector<AugmentedDesign> ds{imu_aug_design(50.0), imu_aug_design(80.0), imu_aug_design(100.0)};
  std::vector<AugmentedDesign> da = ds, dt = ds, dl = ds;  // with the adaptive process noise (window 0.5 s: 100 samples)
  for (AugmentedDesign& d : da) d.augmentation.adaptation = {0.01, 0.5, 0.2};
  for (AugmentedDesign& d : dt) d.augmentation.adaptation = {0.01, 0.5, 0.2, 0.3, 0.1};  // and the input trigger
  for (AugmentedDesign& d : dl) d.augmentation.adaptation = {0.01, 0.5, 0.2, 0.0, 0.0, 1.0};  // alarm_fall_time 1 s
  for (const int form : {0, 1, 2, 3, 4, 5, 6, 7}) {  // fixed, scheduled; the same adaptive; with the trigger; the slow fall
    const bool scheduled = form % 2 == 1;
    const std::vector<AugmentedDesign>& src = form < 2 ? ds : form < 4 ? da : form < 6 ? dt : dl;
    AugmentedTimeVaryingObserver o(scheduled ? src : std::vector<AugmentedDesign>{src[1]});
    o.reset(ds[1].base.X_star);
    std::vector<SensorSample> samples;
    Eigen::VectorXd dy = Eigen::VectorXd::Zero(ds[1].base.y_star.size());
    for (int k = 0; k < 201; ++k) {
      dy(1) = 1e-3 * k;  // a changing lateral specific force
      dy(5) = form >= 6 && k >= 50 && k < 60 ? 1.0 : 0.0;  // the slow-fall form: a yaw-rate offset [rad/s] that alarms
      samples.push_back(sample(ds[1], k, dy));
      samples.back().u(iu::tau) += k % 40 < 20 ? 0.0 : 1.0;  // a steering-torque square wave: the trigger fires
    }
    o.update(samples[0]);
    bool fired = false;  // the trigger fired in the counted steps (a plain bool: allocates nothing)
    g_mallocs = 0;
    g_count = true;
    for (int k = 1; k < 201; ++k) {
      o.update(samples[static_cast<std::size_t>(k)]);
      fired = fired || o.input_triggered();
    }
    g_count = false;
    BOOST_TEST((form < 4 || form > 5 || fired), "the triggered form's trigger fired");  // the square wave's 1 N m edges > 0.3 N m
    BOOST_TEST((form < 6 || o.alarmed()), "the slow-fall form's latch is set");  // the offset alarmed: the latched fall is stepped
    BOOST_TEST(g_mallocs == 0, (scheduled ? "scheduled" : "fixed")
                                   << (form < 2 ? "" : form < 4 ? " adaptive" : form < 6 ? " triggered" : " slow-fall")
                                   << " form allocated " << g_mallocs << " times");
  }
  // The counter sees Eigen's heap (so a zero above means something): one dynamic vector counts.
  g_mallocs = 0;
  g_count = true;
  {
    Eigen::VectorXd v = Eigen::VectorXd::Zero(64 + g_mallocs);
    BOOST_TEST(v.size() == 64);
  }
  g_count = false;
  BOOST_TEST(g_mallocs >= 1);
#endif
}

// ---------------------------------------------------------------------------------------------
// Adaptive process noise (augmented_tv_observer.hpp, docs/observer.md sec. 11.2).

namespace {

/// The 80 km/h imu+aug design with the adaptation {floor, window [s], fall_time [s]}.
AugmentedDesign adaptive_design(double floor, double window, double fall_time) {
  AugmentedDesign d = imu_aug_design(80.0);
  d.augmentation.adaptation = {floor, window, fall_time};
  return d;
}

/// z of the observer's estimate: [X_hat - X*; d_hat] (n).
Eigen::VectorXd deviation(const AugmentedTimeVaryingObserver& o, const AugmentedDesign& d) {
  Eigen::VectorXd z(d.states());
  z << o.estimate() - d.base.X_star, o.disturbances();
  return z;
}

/// e = nu^T S^-1 nu with S = C_a Pp C_a^T + Rd (full n x n Pp, zero on the decoupled states, whose
/// C_a columns are zero), by an LDLT independent of the runtime's Cholesky.
double hand_nis(const AugmentedDesign& d, const Eigen::MatrixXd& Pp, const Eigen::VectorXd& nu) {
  const Eigen::MatrixXd S = d.model.C * Pp * d.model.C.transpose() + d.Rd;
  return nu.dot(S.ldlt().solve(nu));
}

/// The moving stream of the bit-for-bit tests at sample k: dy's lateral specific force (0.05 m/s^2
/// amplitude), yaw rate (2e-3 rad/s) and longitudinal specific force (0.02 m/s^2: moves v_x, so a
/// schedule's bracket moves).
void moving_stream(Eigen::VectorXd& dy, int k) {
  dy(1) = 0.05 * std::sin(0.05 * k);  // lateral specific force [m/s^2]
  dy(5) = 2e-3 * std::cos(0.03 * k);  // yaw rate [rad/s]
  dy(0) = 0.02 * std::sin(0.07 * k);  // longitudinal specific force [m/s^2]
}

/// a and b bit for bit: estimate, disturbances, gain, full covariance and the noise scale s.
bool same_filter(const AugmentedTimeVaryingObserver& a, const AugmentedTimeVaryingObserver& b) {
  return (a.estimate().array() == b.estimate().array()).all() && (a.disturbances().array() == b.disturbances().array()).all() &&
         (a.gain().array() == b.gain().array()).all() && (a.full_covariance().array() == b.full_covariance().array()).all() &&
         a.noise_scale() == b.noise_scale();
}

constexpr double kZ = kNisFalseAlarmZ;  // the runtime's z (header), checked below against alpha and the tables

}  // namespace

// The chi-square bound: Wilson-Hilferty against tabulated 99.9 % quantiles (8, 24, 100 degrees of
// freedom: 26.124, 51.179, 149.449). Its error is O(1/dof); the bound asserted, 1 %, is what the
// test needs (a 1 % shift of the threshold moves the false-alarm rate by less than a factor 1.3 at
// dof 8 and far less at the windows' dof >= 800); measured 0.74 / 0.22 / 0.04 %.
BOOST_AUTO_TEST_CASE(chi_square_bound_matches_the_tables) {
  for (const auto& [dof, q] : std::vector<std::pair<double, double>>{{8, 26.124}, {24, 51.179}, {100, 149.449}}) {
    const double w = chi_square_upper(dof, kZ);
    BOOST_TEST_MESSAGE("chi2_0.999(" << dof << "): Wilson-Hilferty " << w << ", table " << q);
    BOOST_TEST(std::abs(w / q - 1.0) < 0.01);
  }
  BOOST_CHECK_THROW(chi_square_upper(0.0, kZ), std::invalid_argument);
  // z is the standard-normal quantile of 1 - alpha: Q(z) = erfc(z / sqrt 2) / 2 = alpha (to 1e-9
  // relative: z is given to 16 digits, dQ/dz / Q = z + 1/z ~ 3.4, so 1e-15 in z is ~3e-15 in Q).
  BOOST_TEST(std::abs(0.5 * std::erfc(kNisFalseAlarmZ / std::sqrt(2.0)) / kNisFalseAlarm - 1.0) < 1e-9);
}

// The adaptation's allowed values at construction (header): 0 < floor <= 1, dt <= window <=
// kMaxNisWindow, fall_time > 0; anything else std::invalid_argument (the files refuse with the key,
// augmentation_io_test). window < dt would give N = 0 samples; window = 1e300 overflowed N = window / dt.
BOOST_AUTO_TEST_CASE(adaptation_values_are_checked_at_construction) {
  const AugmentedDesign d = imu_aug_design(80.0);
  const auto build = [&d](double floor, double window, double fall_time) {
    AugmentedDesign a = d;
    a.augmentation.adaptation = {floor, window, fall_time};
    return AugmentedTimeVaryingObserver({a});
  };
  BOOST_TEST(build(1.0, d.dt, 0.25).nis_window() == 1);                         // the smallest window: one sample
  BOOST_TEST(build(1e-6, kMaxNisWindow, 0.25).nis_window() == std::lround(kMaxNisWindow / d.dt));  // the cap
  for (const auto& [floor, window, fall] : std::vector<std::tuple<double, double, double>>{
           {1.1, 0.5, 0.25}, {1e-6, 0.5 * d.dt, 0.25}, {1e-6, kMaxNisWindow * 1.001, 0.25}, {1e-6, 1e300, 0.25},
           {1e-6, std::numeric_limits<double>::quiet_NaN(), 0.25}, {1e-6, 0.5, 0.0}})
    BOOST_CHECK_THROW(build(floor, window, fall), std::invalid_argument);
}

// The NIS, its window sum and the rule for s against a hand computation on the first steps (window
// 3 samples, floor 0.01, fall time 0.1 s). k = 0: Pp = P_0 (the prior), nu = dy_0 (the estimate
// starts at X*, d = 0, u = u*); the sum is e_0 < chi2(m) (a small dy), so s_1 = exp(-dt / T_f). k = 1:
// Pp = Ad P_{0|0} Ad^T + s_1 Qd, nu = dy_1 - C_a Ad z_{0|0}; sum e_0 + e_1. k = 2: a step on
// the yaw rate w_z sized from the hand S_2 (Pp = Ad P_{1|1} Ad^T + s_2 Qd, s_2 = s_1^2): delta^2
// (S_2^-1)_zz = 4 B, B = chi2(3 m), so e_2 >= (2 sqrt(B) - |rest of nu|_S)^2 > B (the rest: the
// small dy of k = 0, 1, e ~ 1e-3), the sum exceeds the bound and s_3 = 1.
// Tolerance of the NIS: both solves are backward stable, relative error <= c m cond(S) eps; c m = 8 m;
// at k = 2, where P_{1|1} carries two Joseph forms' rounding on cond(S) ~ 1e6, 1e-9.
BOOST_AUTO_TEST_CASE(nis_and_scale_rule_against_a_hand_computation) {
  const AugmentedDesign d = adaptive_design(0.01, 0.015, 0.1);
  const int m = static_cast<int>(d.Rd.rows());
  AugmentedTimeVaryingObserver o({d});
  BOOST_REQUIRE_EQUAL(o.nis_window(), 3);
  o.reset(d.base.X_star);
  Eigen::VectorXd dy0 = Eigen::VectorXd::Zero(m), dy1 = Eigen::VectorXd::Zero(m), dy2 = Eigen::VectorXd::Zero(m);
  dy0(0) = 0.01, dy0(1) = -0.02, dy1(0) = 0.015, dy1(5) = 1e-3;  // f_x, f_y [m/s^2]; a gyro [rad/s]
  const int wz = 5;  // the yaw-rate channel
  const Eigen::MatrixXd P0 = time_varying_prior(d);
  const double tol0 = 8.0 * m * std::numeric_limits<double>::epsilon() * innovation_cond(d, P0);
  o.update(sample(d, 0, dy0));
  const double e0 = hand_nis(d, P0, dy0);
  BOOST_TEST_MESSAGE("e_0 " << o.nis() << " (hand " << e0 << ", bound chi2(m) " << chi_square_upper(m, kZ) << ")");
  BOOST_TEST(std::abs(o.nis() - e0) <= tol0 * e0);
  BOOST_TEST(o.nis_window_sum() == o.nis());
  BOOST_TEST(o.nis_window_bound() == chi_square_upper(m, kZ));
  BOOST_REQUIRE(e0 < chi_square_upper(m, kZ));
  BOOST_TEST(o.noise_scale() == 1.0);  // s_0
  const Eigen::MatrixXd P00 = o.full_covariance();
  const Eigen::VectorXd z00 = deviation(o, d);
  o.update(sample(d, 1, dy1));
  const double s1 = std::exp(-d.dt / 0.1);
  BOOST_TEST(o.noise_scale() == s1);
  const Eigen::MatrixXd Pp1 = d.Ad * P00 * d.Ad.transpose() + s1 * d.Qd;
  const double e1 = hand_nis(d, Pp1, dy1 - d.model.C * (d.Ad * z00));
  const double tol1 = 8.0 * m * std::numeric_limits<double>::epsilon() * innovation_cond(d, Pp1);
  BOOST_TEST_MESSAGE("e_1 " << o.nis() << " (hand " << e1 << "), s_1 " << o.noise_scale());
  BOOST_TEST(std::abs(o.nis() - e1) <= (tol1 + 1e-12) * e1);  // 1e-12: P_{0|0} carries the Joseph form's rounding
  BOOST_TEST(std::abs(o.nis_window_sum() - (e0 + e1)) <= 1e-12 * (e0 + e1) + std::abs(o.nis() - e1));
  BOOST_TEST(o.nis_window_bound() == chi_square_upper(2 * m, kZ));
  const Eigen::MatrixXd P11 = o.full_covariance();
  const Eigen::VectorXd z11 = deviation(o, d);
  const Eigen::MatrixXd Pp2 = d.Ad * P11 * d.Ad.transpose() + s1 * s1 * d.Qd;
  const double B = chi_square_upper(3 * m, kZ);
  dy2(wz) = 2.0 * std::sqrt(B / (d.model.C * Pp2 * d.model.C.transpose() + d.Rd).inverse()(wz, wz));
  o.update(sample(d, 2, dy2));
  const double e2 = hand_nis(d, Pp2, dy2 - d.model.C * (d.Ad * z11));
  BOOST_TEST_MESSAGE("e_2 " << o.nis() << " (hand " << e2 << ", w_z step " << dy2(wz) << " rad/s), sum "
                     << o.nis_window_sum() << ", bound " << o.nis_window_bound());
  BOOST_TEST(std::abs(o.nis() - e2) <= 1e-9 * e2);
  BOOST_TEST(o.nis_window_sum() > o.nis_window_bound());
  BOOST_TEST(o.noise_scale() == s1 * s1);  // s_2: the sum at k = 1 was below its bound
  o.update(sample(d, 3, dy2));
  BOOST_TEST(o.noise_scale() == 1.0);  // s_3: back to 1 after the alarm at k = 2
  BOOST_TEST(o.nis_window_bound() == chi_square_upper(3 * m, kZ));  // the window is full
}

namespace {

/// Truth of the design's own pair with process noise `q_scale` Qd: z_{k+1} = Ad z_k + w_k,
/// w ~ N(0, q_scale Qd), dy_k = C_a z_k + v_k, v ~ N(0, Rd), z_0 ~ N(0, P_0); one sample per call.
struct PairTruth {
  const AugmentedDesign& d;
  Eigen::MatrixXd SQ, SR;  ///< n x n, m x m square roots of q_scale Qd, Rd
  std::mt19937& rng;
  std::normal_distribution<double> g;
  Eigen::VectorXd z;  ///< n truth deviation
  int k = 0;
  PairTruth(const AugmentedDesign& design, double q_scale, std::mt19937& r)
      : d(design), SQ(psd_sqrt(q_scale * design.Qd)), SR(psd_sqrt(design.Rd)), rng(r) {
    z = psd_sqrt(time_varying_prior(d)) * gauss(d.states());
  }
  Eigen::VectorXd gauss(Eigen::Index n) {
    Eigen::VectorXd x(n);
    for (Eigen::Index i = 0; i < n; ++i) x(i) = g(rng);
    return x;
  }
  /// dy_k, then advances the truth to k + 1.
  Eigen::VectorXd next() {
    const Eigen::VectorXd dy = d.model.C * z + SR * gauss(d.Rd.rows());
    z = (d.Ad * z + SQ * gauss(d.states())).eval();
    ++k;
    return dy;
  }
};

}  // namespace

// On the design's own pair whose process noise is the floor's, floor Qd (the model explains the data
// and the truth is steadier than Qd says: straight running), N = 100 runs of 5 s, fixed seed; floor
// 0.01, window 0.1 s (N_w = 20), fall time 0.2 s (not the opt-in file's values: those are the next
// case). From s_0 = 1 the filter over-estimates Q, its NIS is below chi2(m) on average and s falls to
// the floor in M = ceil(T_f ln(1/floor) / dt) = 185 steps. The bound on the runs at the floor is a
// HEURISTIC, not a derivation: if the window sum were dominated by chi2(N_w m) each window test would
// alarm with probability <= alpha = 1e-3, and s_K > floor needs an alarm in the last M steps, so
// <= M alpha = 0.185 per run (union bound) and, at 4.4 binomial sigma (sqrt(0.185 0.815 / 100) =
// 0.039), >= 64 of 100 runs at the floor at the end. The premise does not follow: s and so P depend
// on the data, and for a filter conservative in P the innovations are correlated over the window, so
// the block-diagonal sum is not dominated by chi2(N_w m). Asserted as a regression check of that size.
// Consistency: the error is not larger than P_k says: NEES / (N r) at the last sample below the
// Wilson-Hilferty chi2(N r) quantile at z = 4.4 (the lower bound is not asserted: a filter
// conservative by construction may sit below it). Caveat (docs/observer.md sec. 11.2): the truth's
// process noise here is floor Qd, so this consistency holds by construction; it says nothing about P
// at the floor on the plants. And what the adaptation is for, in a check that can fail: the lean's
// a-posteriori sigma at the end is below half the fixed Qd's (an s that stays near 1 gives a ratio
// near 1; s <= 1 alone only gives <= 1, which the Riccati map's monotonicity makes true for any s).
BOOST_AUTO_TEST_CASE(adaptation_falls_to_the_floor_on_the_designs_own_pair_and_stays_consistent) {
  const AugmentedDesign d = adaptive_design(0.01, 0.1, 0.2);
  AugmentedDesign fixed = d;
  fixed.augmentation.adaptation = {};
  const std::vector<Eigen::Index> kp = kept_states(d);
  const int r = static_cast<int>(kp.size()), N = 100, K = 1000;
  std::mt19937 rng(20261217);
  int at_floor = 0;
  double nees = 0.0, var_phi = 0.0, var_phi_fixed = 0.0;
  for (int run = 0; run < N; ++run) {
    PairTruth truth(d, d.augmentation.adaptation.floor, rng);
    AugmentedTimeVaryingObserver o({d}), f({fixed});
    o.reset(d.base.X_star);
    f.reset(d.base.X_star);
    Eigen::VectorXd z_k;
    for (int k = 0; k < K; ++k) {
      z_k = truth.z;
      const SensorSample smp = sample(d, k, truth.next());
      o.update(smp);
      f.update(smp);
    }
    at_floor += o.noise_scale() == d.augmentation.adaptation.floor ? 1 : 0;
    const Eigen::MatrixXd Pf = o.full_covariance();
    nees += kept_nees(deviation(o, d) - z_k, Pf, kp).nees;
    var_phi += Pf(ix::phi, ix::phi) / N;
    var_phi_fixed += f.full_covariance()(ix::phi, ix::phi) / N;
  }
  const double hi = chi2_quantile(N * r, 4.4) / (N * r);
  BOOST_TEST_MESSAGE("runs at the floor after 5 s: " << at_floor << " of " << N << "; NEES / (N r) " << nees / (N * r)
                     << " (upper bound " << hi << "); sigma phi " << std::sqrt(var_phi) / units::kDeg << " deg (fixed Qd "
                     << std::sqrt(var_phi_fixed) / units::kDeg << " deg)");
  BOOST_TEST(at_floor >= 64);
  BOOST_TEST(nees / (N * r) < hi);
  BOOST_TEST(std::sqrt(var_phi) < 0.5 * std::sqrt(var_phi_fixed));
}

// The false resets at the opt-in file's values (data/augmentation/imu_aug_adaptive.toml: floor 1e-6,
// window 0.5 s, fall time 0.25 s) on the design's own pair with truth noise floor Qd (the model right,
// so every reset of s to 1 is a false one): one run of 10 minutes (120 000 samples), fixed seed; the
// episodes counted are the steps where s goes back to 1 from below (an alarm that starts a reset).
// Bound: each episode starts with an alarm, and under the heuristic of the case above each test
// alarms with probability <= alpha, so the expected number of episodes is <= alpha K = 120 (12 per
// minute); asserted below 120 + 4.4 sqrt(120) = 168 (Poisson, 4.4 sigma). A broken rule (alarming on
// a consistent filter, e.g. a bound too low by a factor 2) resets at nearly every step and fails. The
// measured rate is the figure docs/observer.md sec. 11.2 gives.
BOOST_AUTO_TEST_CASE(false_resets_at_the_opt_in_files_values) {
  const Augmentation file = io::load_augmentation(test::source_path("data/augmentation/imu_aug_adaptive.toml"));
  BOOST_REQUIRE(file.adaptation.on());
  const NoiseAdaptation& a = file.adaptation;
  const AugmentedDesign d = adaptive_design(a.floor, a.window, a.fall_time);
  const int K = static_cast<int>(std::lround(600.0 / d.dt));
  std::mt19937 rng(20261219);
  PairTruth truth(d, a.floor, rng);
  AugmentedTimeVaryingObserver o({d});
  o.reset(d.base.X_star);
  int episodes = 0, above_floor = 0;
  double s_prev = 1.0;
  for (int k = 0; k < K; ++k) {
    o.update(sample(d, k, truth.next()));
    const double s = o.noise_scale();
    if (s == 1.0 && s_prev < 1.0) ++episodes;
    if (k * d.dt > 10.0) above_floor += s > a.floor ? 1 : 0;  // after the first fall (4 s)
    s_prev = s;
  }
  const double minutes = K * d.dt / 60.0, bound = kNisFalseAlarm * K + 4.4 * std::sqrt(kNisFalseAlarm * K);
  BOOST_TEST_MESSAGE("false resets of s to 1: " << episodes << " in " << minutes << " min (" << episodes / minutes
                     << " per minute; bound " << bound << "); s above the floor " << 100.0 * above_floor / (K - 10.0 / d.dt)
                     << " % of the time after 10 s");
  BOOST_TEST(episodes < bound);
}

// An injected model mismatch: the same pair and adaptation, one run (fixed seed) for 3 s, then from
// sample k_i = 600 a constant offset delta on the yaw-rate channel w_z that the model does not have.
// delta is sized from the runtime's own S at k_i (S = C_a (Ad P_{k|k} Ad^T + s Qd) C_a^T + Rd): with
// delta^2 (S^-1)_zz = 4 B, B = chi2_{1-alpha}(N_w m) the full window's bound, the sample's NIS is
// >= (2 sqrt(B) - |v|_S)^2 > B whenever |v|_S^2 < B (the noise's NIS, chi2(m) = 8 dof, below
// B = 215 with probability 1 - 1e-30 or so), so the window alarms at k_i and s_{k_i + 1} = 1.
// The reference run (same stream, no offset) stays at the floor; a second adaptive observer on the
// offset stream steps bit for bit as the first (no state shared between objects; this is not a
// check across runs or builds, which the suite's byte-identical outputs cover).
BOOST_AUTO_TEST_CASE(adaptation_returns_to_one_on_an_injected_mismatch) {
  const AugmentedDesign d = adaptive_design(0.01, 0.1, 0.2);
  const int m = static_cast<int>(d.Rd.rows()), ki = 600, wz = 5;
  std::mt19937 rng(20261218);
  PairTruth truth(d, d.augmentation.adaptation.floor, rng);
  AugmentedTimeVaryingObserver o({d}), twin({d}), ref({d});
  for (AugmentedTimeVaryingObserver* x : {&o, &twin, &ref}) x->reset(d.base.X_star);
  double delta = 0.0;
  bool same = true;
  int resets_before = -1;  // o.nis_resets() before k_i
  for (int k = 0; k < ki + 50; ++k) {
    if (k == ki) {  // size delta from the runtime's S at k_i (header: decoupled columns of C_a are 0)
      BOOST_REQUIRE(o.noise_scale() == d.augmentation.adaptation.floor);
      resets_before = o.nis_resets();
      const Eigen::MatrixXd Pp = d.Ad * o.full_covariance() * d.Ad.transpose() + o.noise_scale() * d.Qd;
      const Eigen::MatrixXd S = d.model.C * Pp * d.model.C.transpose() + d.Rd;
      const double B = chi_square_upper(static_cast<double>(o.nis_window() * m), kZ);
      delta = 2.0 * std::sqrt(B / S.inverse()(wz, wz));
      BOOST_TEST_MESSAGE("w_z offset " << delta << " rad/s (sigma of w_z's innovation " << std::sqrt(S(wz, wz))
                         << " rad/s), window bound " << B);
    }
    const Eigen::VectorXd dy = truth.next();
    Eigen::VectorXd dy_off = dy;
    if (k >= ki) dy_off(wz) += delta;
    o.update(sample(d, k, dy_off));
    twin.update(sample(d, k, dy_off));
    ref.update(sample(d, k, dy));
    same = same && o.estimate() == twin.estimate() && o.disturbances() == twin.disturbances() &&
           o.noise_scale() == twin.noise_scale() && o.nis() == twin.nis();
    if (k == ki + 1) {
      BOOST_TEST(o.noise_scale() == 1.0);
      BOOST_TEST(ref.noise_scale() == d.augmentation.adaptation.floor);
      // The reset is counted as the NIS alarm's (no input trigger here), at the update that used s = 1.
      BOOST_TEST(o.nis_resets() == resets_before + 1);
      BOOST_TEST(o.input_resets() == 0);
    }
  }
  BOOST_TEST(same);
}

// The adaptation with floor = 1 (s stays exactly 1: max(1, s e^(-dt/T_f)) = 1, and an alarm sets 1)
// runs the adaptive branch, Q_k = s_k Qd with s_k = 1.0, the window and its bound, and must step bit
// for bit as the option absent (Pp += Qd): 1.0 x q is q exactly in IEEE arithmetic, and a fused
// multiply-add of 1.0 x q + p rounds once, as p + q. Compared over 400 steps of a moving stream
// (specific forces, yaw rate) on the 80 km/h design and the 50/80/100 km/h schedule: X_hat, d, the
// gain and the covariance. What this proves: the option changes the filter only through s (the NIS
// it adds is computed in both forms from the same Cholesky factor and feeds nothing else); that the
// option absent is the filter before the option was added is not re-proved here (the time-varying
// figures of sec. 11.1 were reproduced to the digit by the suite after the change). A floor of 0.5
// on the same stream must differ (the comparison can fail).
BOOST_AUTO_TEST_CASE(floor_one_is_the_option_absent_bit_for_bit) {
  const std::vector<AugmentedDesign> ds{imu_aug_design(50.0), imu_aug_design(80.0), imu_aug_design(100.0)};
  for (const bool scheduled : {false, true}) {
    std::vector<AugmentedDesign> off = scheduled ? ds : std::vector<AugmentedDesign>{ds[1]};
    std::vector<AugmentedDesign> one = off, half = off;
    for (AugmentedDesign& d : one) d.augmentation.adaptation = {1.0, 0.5, 0.25};
    for (AugmentedDesign& d : half) d.augmentation.adaptation = {0.5, 0.5, 0.25};
    AugmentedTimeVaryingObserver o(off), u(one), h(half);
    BOOST_REQUIRE(o.nis_window() == 0 && u.nis_window() == 100);  // u runs the adaptive branch
    for (AugmentedTimeVaryingObserver* x : {&o, &u, &h}) x->reset(ds[1].base.X_star);
    Eigen::VectorXd dy = Eigen::VectorXd::Zero(ds[1].base.y_star.size());
    bool same = true, half_differs = false;
    for (int k = 0; k < 400; ++k) {
      moving_stream(dy, k);
      const SensorSample smp = sample(ds[1], k, dy);
      o.update(smp);
      u.update(smp);
      h.update(smp);
      same = same && same_filter(o, u) && u.noise_scale() == 1.0;  // o's s is 1 (no adaptation)
      half_differs = half_differs || (o.full_covariance().array() != h.full_covariance().array()).any();
    }
    BOOST_TEST(same, (scheduled ? "scheduled" : "fixed"));
    BOOST_TEST(half_differs, (scheduled ? "scheduled" : "fixed"));
  }
}

// restart (reset) restarts the adaptation too (header): s back to 1 and the window emptied. An
// observer that ran 400 steps of a stream (s off 1, the window full), then reset, steps bit for bit
// as a fresh one on the same stream (given the same disturbance estimate, which reset keeps).
BOOST_AUTO_TEST_CASE(reset_restarts_the_adaptation) {
  const AugmentedDesign d = adaptive_design(0.01, 0.1, 0.2);
  AugmentedTimeVaryingObserver used({d}), fresh({d});
  used.reset(d.base.X_star);
  Eigen::VectorXd dy = Eigen::VectorXd::Zero(d.base.y_star.size());
  const auto stream = [&dy, &d](int k) {
    dy(0) = 0.02 * std::sin(0.07 * k);  // longitudinal specific force [m/s^2]
    return sample(d, k, dy);
  };
  for (int k = 0; k < 400; ++k) used.update(stream(k));
  BOOST_REQUIRE(used.noise_scale() < 1.0);
  BOOST_REQUIRE(used.nis_window_sum() > 0.0);
  used.reset(d.base.X_star);
  BOOST_TEST(used.noise_scale() == 1.0);
  BOOST_TEST(used.nis_window_sum() == 0.0);
  fresh.set_disturbances(used.disturbances());
  fresh.reset(d.base.X_star);
  bool same = true;
  for (int k = 0; k < 100; ++k) {
    const SensorSample smp = stream(k);
    used.update(smp);
    fresh.update(smp);
    same = same && (used.estimate().array() == fresh.estimate().array()).all() && used.noise_scale() == fresh.noise_scale() &&
           used.nis_window_sum() == fresh.nis_window_sum();
  }
  BOOST_TEST(same);
}

// ---------------------------------------------------------------------------------------------
// Fall after an alarm (augmented_tv_observer.hpp, "Fall after an alarm"; docs/observer.md sec. 11.6).

namespace {
/// s_k (noise_scale() after update k), alarm_k (the window sum above its bound after update k), the
/// latch alarmed() and the hold left h (input_hold_left()) after update k of an observer over K samples
/// (k = 0..K-1) of a stream at y*, u* (nu = 0 before the offset) with, at sample ka, a one-sample
/// yaw-rate offset sized from the runtime's own S as in adaptation_returns_to_one_on_an_injected_mismatch
/// (delta^2 (S^-1)_zz = 4 B, B the full window's bound: that sample's NIS alone exceeds B), and, at
/// sample kp, a one-sample steering-torque pulse of tau_p [N m] on tau* (kp < 0: none).
struct FallRun {
  std::vector<double> s;
  std::vector<bool> alarm, alarmed;
  std::vector<int> hold;
};
FallRun fall_run(AugmentedTimeVaryingObserver& o, const AugmentedDesign& d, int ka, int K, int kp = -1, double tau_p = 0.0) {
  const int m = static_cast<int>(d.Rd.rows()), wz = 5;
  FallRun r;
  for (int k = 0; k < K; ++k) {
    Eigen::VectorXd dy = Eigen::VectorXd::Zero(m);
    if (k == ka) {
      const Eigen::MatrixXd Pp = d.Ad * o.full_covariance() * d.Ad.transpose() + o.noise_scale() * d.Qd;
      const Eigen::MatrixXd S = d.model.C * Pp * d.model.C.transpose() + d.Rd;
      dy(wz) = 2.0 * std::sqrt(chi_square_upper(static_cast<double>(o.nis_window() * m), kZ) / S.inverse()(wz, wz));
    }
    SensorSample smp = sample(d, k, dy);
    if (k == kp) smp.u(iu::tau) += tau_p;
    o.update(smp);
    r.s.push_back(o.noise_scale());
    r.alarm.push_back(o.nis_window_sum() > o.nis_window_bound());
    r.alarmed.push_back(o.alarmed());
    r.hold.push_back(o.input_hold_left());
  }
  return r;
}
}  // namespace

// The rule by hand (floor 1e-6, window 0.1 s = 20 samples, T_f 0.1 s, T_a = alarm_fall_time 1 s;
// f = exp(-dt / T_f) = 0.951, g = exp(-dt / T_a) = 0.995 at dt = 5 ms), on 400 samples at y*, u* with a
// one-sample yaw-rate offset at k_a = 20:
//  - before it (k <= 20) nu = 0, no alarm, s_k = f^k: the fast fall, alarmed() false;
//  - at k_a the sample's NIS alone exceeds the window bound: alarm, s_21 = 1, alarmed() from k_a on;
//  - after it the rule s_{k+1} = 1 on an alarm at k, else max(s_min, s_k g) (an alarm has fired), checked at
//    every k against the alarms read from the window sum and its bound (the rule's only input); the run
//    must end with at least 100 samples without an alarm, over which s_k = g^j exactly (j samples after
//    the last alarm's s = 1), where the same observer without the key falls as max(s_min, f^j) after its
//    own last alarm (so the test fails if the key does nothing);
//  - alarm_fall_time = fall_time steps bit for bit as the key absent (the key acts only through the
//    fall factor, the same double);
//  - reset() clears the latch: s_k = f^k again, alarmed() false.
// s is compared exactly: the runtime forms the products in the same order as the test.
BOOST_AUTO_TEST_CASE(alarm_fall_against_a_hand_computation) {
  AugmentedDesign d = imu_aug_design(80.0), d0 = d, deq = d;
  d.augmentation.adaptation = {1e-6, 0.1, 0.1, 0.0, 0.0, 1.0};
  d0.augmentation.adaptation = {1e-6, 0.1, 0.1};
  deq.augmentation.adaptation = {1e-6, 0.1, 0.1, 0.0, 0.0, 0.1};
  const double f = std::exp(-d.dt / 0.1), g = std::exp(-d.dt / 1.0), floor = 1e-6;
  const int ka = 20, K = 400;
  AugmentedTimeVaryingObserver o({d}), o0({d0}), oeq({deq});
  for (AugmentedTimeVaryingObserver* x : {&o, &o0, &oeq}) x->reset(d.base.X_star);
  BOOST_REQUIRE_EQUAL(o.nis_window(), 20);
  const FallRun r = fall_run(o, d, ka, K);
  double hand = 1.0;
  for (int k = 0; k <= ka; ++k) {
    BOOST_TEST(r.s[k] == hand, "k = " << k);  // s_k = f^k
    BOOST_TEST(r.alarmed[k] == (k == ka), "k = " << k);
    BOOST_TEST(r.alarm[k] == (k == ka), "k = " << k);
    hand *= f;
  }
  bool rule = true, alarmed_after = true;
  int last = ka;
  for (int k = ka; k + 1 < K; ++k) {
    if (r.alarm[k]) last = k;
    rule = rule && r.s[k + 1] == (r.alarm[k] ? 1.0 : std::max(floor, r.s[k] * g));
    alarmed_after = alarmed_after && r.alarmed[k];
  }
  BOOST_TEST(rule);
  BOOST_TEST(alarmed_after);
  BOOST_TEST_MESSAGE("alarms after the offset end at k = " << last);
  BOOST_REQUIRE(K - last >= 100);
  hand = 1.0;
  for (int k = last + 1; k < K; ++k, hand *= g) BOOST_TEST(r.s[k] == hand, "k = " << k);  // g^j
  const FallRun r0 = fall_run(o0, d0, ka, K);
  int last0 = ka;
  for (int k = ka; k < K; ++k)
    if (r0.alarm[k]) last0 = k;
  BOOST_REQUIRE(K - last0 >= 100);
  BOOST_TEST(r0.alarmed.back());  // the latch is set without the key too; it is not used (fall factor f)
  hand = 1.0;
  for (int k = last0 + 1; k < K; ++k, hand = std::max(floor, hand * f))  // max(s_min, f^j): the floor after 276 samples
    BOOST_TEST(r0.s[k] == hand, "without the key, k = " << k);
  BOOST_TEST(r.s[last + 100] > 50.0 * r0.s[last0 + 100]);  // g^99 = 0.61 against f^99 = 7.1e-3
  // alarm_fall_time = fall_time: bit for bit the key absent (a second key-absent observer on the same stream).
  AugmentedTimeVaryingObserver o0b({d0});
  o0b.reset(d.base.X_star);
  const FallRun req = fall_run(oeq, deq, ka, K), r0b = fall_run(o0b, d0, ka, K);
  BOOST_TEST((req.s == r0b.s && req.alarm == r0b.alarm));
  BOOST_TEST(same_filter(oeq, o0b));
  // reset() clears the latch: the fast fall again.
  o.reset(d.base.X_star);
  BOOST_TEST(!o.alarmed());
  const FallRun rr = fall_run(o, d, K, 20);  // no offset within the 20 samples
  hand = 1.0;
  for (int k = 0; k < 20; ++k, hand *= f) {
    BOOST_TEST(rr.s[k] == hand, "after reset, k = " << k);
    BOOST_TEST(!rr.alarmed[k], "after reset, k = " << k);
  }
}

// alarm_fall_time's allowed values at construction (header): 0 (off) or > 0 and finite.
BOOST_AUTO_TEST_CASE(alarm_fall_values_are_checked_at_construction) {
  AugmentedDesign d = imu_aug_design(80.0);
  for (const double t : {-1.0, std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()}) {
    d.augmentation.adaptation = {1e-6, 0.5, 0.25, 0.0, 0.0, t};
    BOOST_CHECK_THROW(AugmentedTimeVaryingObserver({d}), std::invalid_argument);
  }
  d.augmentation.adaptation = {1e-6, 0.5, 0.25, 0.0, 0.0, 0.0};
  BOOST_TEST(!AugmentedTimeVaryingObserver({d}).alarmed());
}

// ---------------------------------------------------------------------------------------------
// Input-activity trigger (augmented_tv_observer.hpp, docs/observer.md sec. 11.3).

namespace {

/// The 80 km/h imu+aug design with the adaptation {floor 0.01, window 0.5 s, fall time 0.1 s} and the
/// trigger {threshold [N m], hold [s]}.
AugmentedDesign trigger_design(double threshold, double hold) {
  AugmentedDesign d = imu_aug_design(80.0);
  d.augmentation.adaptation = {0.01, 0.5, 0.1, threshold, hold};
  return d;
}

/// Sample k at the outputs y* + dy with the steering torque tau* + dtau [N m].
SensorSample torque_sample(const AugmentedDesign& d, int k, const Eigen::VectorXd& dy, double dtau) {
  SensorSample s = sample(d, k, dy);
  s.u(iu::tau) += dtau;
  return s;
}

}  // namespace

// The rule by hand on a stream at y*, u* (so nu = 0 and the NIS sum is 0: no alarm), threshold 0.5 N m,
// hold 0.02 s (H = 4 samples), f = exp(-dt / T_f):
//  - a constant torque (k = 0..9): no trigger, s_k = f^k (above the floor: f^9 = 0.64);
//  - a one-sample pulse of 0.6 N m at k = 10: |tau_10 - l_9| = 0.6 > 0.5 fires, so s_11 = 1 (the prediction
//    carrying B_d du_10), h = 4; at k = 11 the torque is back, |tau_11 - l_10| = 0.6 (1 - exp(-dt / T_w)) =
//    0.006 < 0.5: no trigger; the hold keeps s_12..s_15 = 1 (h 4 -> 0 at k = 11..14); at k = 15 the NIS rule
//    again (its sum required below the bound), s_16 = f;
//  - a step of 0.6 N m held from k = 30: the pulse left l_29 = tau* + r, r = 0.6 g (1 - g)^19 = 4.93e-3 N m
//    (g = 1 - exp(-dt / T_w), -ln(1 - g) = dt / T_w = 0.01), and l approaches the step, so
//    |tau - l_{k-1}| = (0.6 - r) (1 - g)^(k - 30) > 0.5 while k - 30 < ln((0.6 - r) / 0.5) T_w / dt = 17.41:
//    it fires at k = 30..47 (18 samples; 17.41 is 0.4 from an integer, far from rounding) and not at 48;
//    s = 1 through s_52 (the hold), s_53 = f.
// s is compared exactly: the runtime forms f^k by the same repeated products as the test.
BOOST_AUTO_TEST_CASE(input_trigger_against_a_hand_computation) {
  const AugmentedDesign d = trigger_design(0.5, 0.02);
  AugmentedTimeVaryingObserver o({d});
  o.reset(d.base.X_star);
  const Eigen::VectorXd dy = Eigen::VectorXd::Zero(d.base.y_star.size());
  const double f = std::exp(-d.dt / 0.1);
  double s = 1.0;
  for (int k = 0; k < 10; ++k) {
    o.update(torque_sample(d, k, dy, 0.0));
    BOOST_TEST(o.noise_scale() == s, "k = " << k);
    BOOST_TEST(!o.input_triggered(), "k = " << k);
    BOOST_TEST(o.nis_window_sum() == 0.0);
    s *= f;
  }
  o.update(torque_sample(d, 10, dy, 0.6));
  BOOST_TEST(o.noise_scale() == s);  // s_10: the pulse's own prediction ran before it was seen
  BOOST_TEST(o.input_triggered());
  BOOST_TEST(o.input_hold_left() == 4);
  BOOST_TEST(o.input_resets() == 0);  // counted at the update whose prediction used s = 1 (k = 11)
  // No NIS alarm at any sample whose decision is s_11..s_16, so s = 1 there is the trigger's and the hold's.
  BOOST_REQUIRE(o.nis_window_sum() < o.nis_window_bound());
  for (int k = 11; k <= 15; ++k) {
    o.update(torque_sample(d, k, dy, 0.0));
    // one reset from below (s_10 = f^10 < 1 to s_11 = 1), the input trigger's; the hold adds none
    BOOST_TEST(o.input_resets() == 1, "k = " << k);
    BOOST_TEST(o.nis_resets() == 0, "k = " << k);
    BOOST_TEST(o.noise_scale() == 1.0, "k = " << k);
    BOOST_TEST(!o.input_triggered(), "k = " << k);
    BOOST_TEST(o.input_hold_left() == std::max(0, 14 - k), "k = " << k);
    BOOST_REQUIRE_MESSAGE(o.nis_window_sum() < o.nis_window_bound(), "k = " << k);  // k = 15: the NIS rule decides s_16
  }
  o.update(torque_sample(d, 16, dy, 0.0));
  BOOST_TEST(o.noise_scale() == f);
  // The step. Before it (k = 17..29) the torque is constant again: no trigger.
  for (int k = 17; k < 30; ++k) {
    o.update(torque_sample(d, k, dy, 0.0));
    BOOST_TEST(!o.input_triggered(), "k = " << k);
  }
  int fired = 0, last = -1;
  for (int k = 30; k < 60; ++k) {
    o.update(torque_sample(d, k, dy, 0.6));
    if (o.input_triggered()) ++fired, last = k;
    if (k >= 31 && k <= 52) BOOST_TEST(o.noise_scale() == 1.0, "k = " << k);
    // no NIS alarm while firing and holding (s_31..s_53 are decided at k = 30..52): s = 1 is the trigger's
    if (k <= 52) BOOST_REQUIRE_MESSAGE(o.nis_window_sum() < o.nis_window_bound(), "k = " << k);
    if (k == 53) BOOST_TEST(o.noise_scale() == f);
  }
  BOOST_TEST(fired == 18);
  BOOST_TEST(last == 47);
  // The step's 18 firings and the hold are one reset from below (s_30 = f^14 to s_31 = 1), the
  // trigger's; no NIS alarm ran (required above), so none is counted as the NIS's.
  BOOST_TEST(o.input_resets() == 2);
  BOOST_TEST(o.nis_resets() == 0);
  // reset restarts the trigger: no hold, the level taken afresh (a new constant torque does not fire).
  o.reset(d.base.X_star);
  BOOST_TEST(o.input_hold_left() == 0);
  BOOST_TEST(o.input_resets() == 0);  // and the counts
  BOOST_TEST(o.nis_resets() == 0);
  for (int k = 0; k < 5; ++k) {
    o.update(torque_sample(d, k, dy, 3.0));
    BOOST_TEST(!o.input_triggered(), "after reset, k = " << k);
  }
  BOOST_TEST(o.input_level() == d.base.u_star(iu::tau) + 3.0);
  // reset in the middle of a hold: a fresh observer fires on a pulse at k = 5 (h = 4), holds at k = 6, 7
  // (h = 3, 2), is reset with two hold samples left; after it s must fall at once, s_0 = 1, s_1 = f,
  // s_2 = f^2 (a hold kept over the reset would give s_1 = s_2 = 1). No alarm anywhere (required).
  AugmentedTimeVaryingObserver m({d});
  m.reset(d.base.X_star);
  for (int k = 0; k < 8; ++k) {
    m.update(torque_sample(d, k, dy, k == 5 ? 0.6 : 0.0));
    BOOST_REQUIRE_MESSAGE(m.nis_window_sum() < m.nis_window_bound(), "before the reset, k = " << k);
  }
  BOOST_REQUIRE(m.input_hold_left() == 2);
  BOOST_REQUIRE(m.noise_scale() == 1.0);
  m.reset(d.base.X_star);
  BOOST_TEST(m.input_hold_left() == 0);
  double sr = 1.0;
  for (int k = 0; k < 3; ++k) {
    m.update(torque_sample(d, k, dy, 0.0));
    BOOST_TEST(m.noise_scale() == sr, "after the reset in the hold, k = " << k);
    BOOST_TEST(!m.input_triggered(), "after the reset in the hold, k = " << k);
    BOOST_REQUIRE_MESSAGE(m.nis_window_sum() < m.nis_window_bound(), "after the reset in the hold, k = " << k);
    sr *= f;
  }
}

// The same-step priority (header, nis_resets()): a torque pulse that fires the trigger and a yaw-rate
// offset that alarms the NIS window at the same update k = 10 (the offset sized from the runtime's S as
// in adaptation_returns_to_one_on_an_injected_mismatch, so that sample's NIS alone exceeds the bound):
// s_11 = 1 is counted once, as the input trigger's (input_resets 1, nis_resets 0).
BOOST_AUTO_TEST_CASE(trigger_and_alarm_at_one_update_count_as_the_input) {
  const AugmentedDesign d = trigger_design(0.5, 0.02);
  const int m = static_cast<int>(d.Rd.rows()), wz = 5;
  AugmentedTimeVaryingObserver o({d});
  o.reset(d.base.X_star);
  Eigen::VectorXd dy = Eigen::VectorXd::Zero(m);
  for (int k = 0; k < 10; ++k) o.update(torque_sample(d, k, dy, 0.0));
  BOOST_REQUIRE(o.noise_scale() < 1.0);
  const Eigen::MatrixXd Pp = d.Ad * o.full_covariance() * d.Ad.transpose() + o.noise_scale() * d.Qd;
  const Eigen::MatrixXd S = d.model.C * Pp * d.model.C.transpose() + d.Rd;
  dy(wz) = 2.0 * std::sqrt(chi_square_upper(static_cast<double>(o.nis_window() * m), kZ) / S.inverse()(wz, wz));
  o.update(torque_sample(d, 10, dy, 0.6));
  BOOST_REQUIRE(o.input_triggered());
  BOOST_REQUIRE(o.nis_window_sum() > o.nis_window_bound());  // both causes at k = 10
  o.update(torque_sample(d, 11, Eigen::VectorXd::Zero(m), 0.0));
  BOOST_TEST(o.noise_scale() == 1.0);
  BOOST_TEST(o.input_resets() == 1);
  BOOST_TEST(o.nis_resets() == 0);
}

// The latch and the trigger (header, "Fall after an alarm": the trigger does not set a_k; an NIS alarm inside
// a trigger's hold does), on trigger_design(0.5 N m, hold 1 s: H = 200 samples) with alarm_fall_time 1 s
// (floor 0.01, window 0.5 s = 100 samples, f = exp(-dt / 0.1) = 0.951, g = exp(-dt / 1) = 0.995), a
// one-sample torque pulse of 0.6 N m at k_p = 10 (it fires: |0.6| > 0.5; h_10 = H, so s_11..s_{kh} = 1 with
// kh = k_p + H + 1 = 211, the last value the hold sets, and the NIS rule decides s from s_{kh+1} on):
//  (a) the pulse alone (nu = 0: no alarm anywhere): alarmed() false throughout, and after the hold the fast
//      fall, s_{kh+j} = max(s_min, f^j) (the floor after 92 samples); a latch set by the trigger or its hold
//      would fall as g^j (s_{kh+1} = g against f);
//  (b) with fall_run's yaw-rate offset at k_a = 12, inside the hold (h_12 = H - 2): an alarm at k_a,
//      alarmed() false before k_a and true from k_a on, every alarm within the hold (required; the offset's
//      sample stays in the 100-sample window through k = 111, measured last alarm k = 112, the hold's last
//      update k = 210), and after the hold the
//      slow fall s_{kh+j} = g^j exactly (the floor only after ln(100) / 0.005 = 921 samples); an alarm
//      inside the hold left unlatched would fall as f^j.
// The stream runs 150 samples past kh. s is compared exactly: the runtime forms the same products.
BOOST_AUTO_TEST_CASE(alarm_inside_a_trigger_hold_sets_the_latch_and_the_trigger_does_not) {
  AugmentedDesign d = trigger_design(0.5, 1.0);
  d.augmentation.adaptation.alarm_fall_time = 1.0;
  const double f = std::exp(-d.dt / 0.1), g = std::exp(-d.dt / 1.0), floor = d.augmentation.adaptation.floor;
  const int kp = 10, ka = kp + 2, H = static_cast<int>(std::lround(1.0 / d.dt)), kh = kp + H + 1, K = kh + 150;
  BOOST_REQUIRE_EQUAL(H, 200);
  for (const bool with_alarm : {false, true}) {
    const char* which = with_alarm ? "(b) alarm inside the hold" : "(a) pulse alone";
    AugmentedTimeVaryingObserver o({d});
    o.reset(d.base.X_star);
    const FallRun r = fall_run(o, d, with_alarm ? ka : K, K, kp, 0.6);
    BOOST_REQUIRE_MESSAGE(r.hold[kp] == H, which);  // the pulse fired
    BOOST_REQUIRE_MESSAGE(r.hold[ka] == H - 2, which);
    int last = -1;
    for (int k = 0; k < K; ++k)
      if (r.alarm[k]) last = k;
    BOOST_TEST_MESSAGE(which << ": last alarm at k = " << last);
    if (with_alarm) {
      BOOST_REQUIRE(r.alarm[ka]);
      BOOST_REQUIRE(last < kh);  // every alarm inside the hold: s from kh + 1 on is the fall's
    } else {
      BOOST_REQUIRE(last == -1);
    }
    bool latch = true, held = true;
    for (int k = 0; k < K; ++k) latch = latch && r.alarmed[k] == (with_alarm && k >= ka);
    for (int k = kp + 1; k <= kh; ++k) held = held && r.s[k] == 1.0;
    BOOST_TEST(latch, which);
    BOOST_TEST(held, which);
    double hand = 1.0;
    for (int k = kh; k < K; ++k) {
      BOOST_TEST(r.s[k] == hand, which << ", k = " << k);
      hand = with_alarm ? hand * g : std::max(floor, hand * f);
    }
    BOOST_TEST(o.input_resets() == 1, which);
    BOOST_TEST(o.nis_resets() == 0, which);
  }
}

// A trigger that never fires leaves the filter bit for bit as the same adaptation without it: a constant
// steering torque 5 N m off u* (the level is tau_0 exactly, so |tau - l| = 0) on a stream that moves s
// (NIS alarms and falls), fixed and scheduled: estimate, d, K, P and s equal over 400 steps. So the trigger
// changes the filter only by firing. On the same stream with a torque ramp, the trigger must fire and the
// filter with it must differ from the same adaptation without the trigger on that ramp (the comparison
// can fail, and it isolates the trigger: both see the same torque).
BOOST_AUTO_TEST_CASE(input_trigger_that_never_fires_is_the_trigger_absent_bit_for_bit) {
  const std::vector<AugmentedDesign> ds{imu_aug_design(50.0), imu_aug_design(80.0), imu_aug_design(100.0)};
  for (const bool scheduled : {false, true}) {
    std::vector<AugmentedDesign> plain = scheduled ? ds : std::vector<AugmentedDesign>{ds[1]};
    std::vector<AugmentedDesign> trig = plain;
    for (AugmentedDesign& d : plain) d.augmentation.adaptation = {1e-3, 0.1, 0.1};
    for (AugmentedDesign& d : trig) d.augmentation.adaptation = {1e-3, 0.1, 0.1, 0.3, 1.0};
    AugmentedTimeVaryingObserver a(plain), b(trig), c(trig), p(plain);  // c, p: the ramp with and without
    for (AugmentedTimeVaryingObserver* x : {&a, &b, &c, &p}) x->reset(ds[1].base.X_star);
    Eigen::VectorXd dy = Eigen::VectorXd::Zero(ds[1].base.y_star.size());
    bool same = true, fired = false, ramp_fired = false, ramp_differs = false;
    double s_min = 1.0, s_max_late = 0.0;
    for (int k = 0; k < 400; ++k) {
      moving_stream(dy, k);
      a.update(torque_sample(ds[1], k, dy, 5.0));
      b.update(torque_sample(ds[1], k, dy, 5.0));
      c.update(torque_sample(ds[1], k, dy, 5.0 + 0.05 * k));  // 10 N m/s: 0.05 N m a sample
      p.update(torque_sample(ds[1], k, dy, 5.0 + 0.05 * k));
      same = same && same_filter(a, b);
      fired = fired || b.input_triggered();
      ramp_fired = ramp_fired || c.input_triggered();
      ramp_differs = ramp_differs || (p.full_covariance().array() != c.full_covariance().array()).any();
      s_min = std::min(s_min, a.noise_scale());
      if (k > 200) s_max_late = std::max(s_max_late, a.noise_scale());
    }
    BOOST_TEST(same, (scheduled ? "scheduled" : "fixed"));
    BOOST_TEST(!fired);
    BOOST_TEST(s_min < 1.0);  // the adaptation ran (s fell)
    BOOST_TEST(ramp_fired);   // a ramp's departure from its level reaches 0.05 T_w / dt = 1 N m > 0.3
    BOOST_TEST(ramp_differs, (scheduled ? "scheduled" : "fixed"));
    BOOST_TEST_MESSAGE((scheduled ? "scheduled" : "fixed") << ": s min " << s_min << ", max after k = 200 " << s_max_late);
  }
}

// The trigger's allowed values at construction (header): threshold 0 (off, with hold 0) or > 0 and finite,
// hold in [0, kMaxNisWindow]; anything else std::invalid_argument (the files name the key,
// augmentation_io_test).
BOOST_AUTO_TEST_CASE(input_trigger_values_are_checked_at_construction) {
  const auto build = [](double threshold, double hold) { return AugmentedTimeVaryingObserver({trigger_design(threshold, hold)}); };
  BOOST_CHECK_NO_THROW(build(0.3, 0.0));
  BOOST_CHECK_NO_THROW(build(0.3, kMaxNisWindow));
  BOOST_CHECK_NO_THROW(build(0.0, 0.0));  // off
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  for (const auto& [th, hold] : std::vector<std::pair<double, double>>{
           {-0.3, 1.0}, {nan, 1.0}, {inf, 1.0}, {0.3, -1.0}, {0.3, kMaxNisWindow * 1.001}, {0.3, nan}, {0.0, 1.0}, {-0.3, 0.0}})
    BOOST_CHECK_THROW(build(th, hold), std::invalid_argument);
}
