// Tests of moto::linear::solve_dare / solve_dare_control / solve_stein.
//
// Tolerance policy (no tuned numbers): first-order perturbation of the DARE gives
// ||P^ - P||_F <= ||Res(P^)||_F / sep_d(Ac), sep_d(Ac) = sigma_min(Ac (x) Ac - I), Ac = A - A L C
// (the Frechet derivative of the Riccati map at P is D -> Ac D Ac^T - D). The true residual is the
// computed one plus its evaluation error, <= 4 n eps times the sum of the term norms (Higham,
// "Accuracy and Stability of Numerical Algorithms", 2nd ed., 3.5). Closed-form references carry a
// few roundings of their own: 8 eps relative.
#define BOOST_TEST_MODULE dare_test
#include <boost/test/unit_test.hpp>

#include "check_close.hpp"
#include "riccati_fixtures.hpp"
#include "moto/estimator/linear/dare.hpp"
#include "moto/estimator/linear/discretize.hpp"

#include <Eigen/Dense>
#include <Eigen/Eigenvalues>

#include <cmath>
#include <limits>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>

using Eigen::MatrixXd;
using Eigen::VectorXd;
using moto::test::check_refused_undetectable;
using moto::test::MessageHas;
using moto::test::random_matrix;
using moto::test::stein_sep;
using moto::test::Tol;
namespace lin = moto::linear;

namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();

/// Test-side Riccati map and its terms (plain inverse).
MatrixXd riccati_map(const MatrixXd& A, const MatrixXd& C, const MatrixXd& Q, const MatrixXd& R,
                     const MatrixXd& P, double* terms = nullptr) {
  const MatrixXd K = A * P * C.transpose();
  const MatrixXd mid = K * (C * P * C.transpose() + R).inverse() * K.transpose();
  const MatrixXd APA = A * P * A.transpose();
  if (terms) *terms = APA.norm() + mid.norm() + Q.norm() + P.norm();
  return APA - mid + Q;
}

/// Forward error bound from the measured relative residual `rel` of P (see the file comment).
double dare_forward_bound(const MatrixXd& A, const MatrixXd& C, const MatrixXd& Q,
                          const MatrixXd& R, const MatrixXd& P, double rel, const MatrixXd& Ac) {
  double terms = 0.0;
  riccati_map(A, C, Q, R, P, &terms);
  const double n = double(A.rows());
  return (rel * terms + 4.0 * n * kEps * terms) / stein_sep(Ac);
}

/// solve_dare with the signature check_refused_undetectable expects.
const auto solve = [](const MatrixXd& A, const MatrixXd& C, const MatrixXd& Q, const MatrixXd& R,
                      const lin::RiccatiOptions& o) { return lin::solve_dare(A, C, Q, R, o); };

void check_structure(const lin::DareResult& r, Eigen::Index n, Eigen::Index p,
                     const std::string& what) {
  moto::test::check_riccati_structure(r, n, p, true, what);
  BOOST_REQUIRE_EQUAL(r.G_predictor.rows(), n);
  BOOST_REQUIRE_EQUAL(r.G_predictor.cols(), p);
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// Scalar: p = a^2 p r / (c^2 p + r) + q  <=>  c^2 p^2 - b p - q r = 0, b = q c^2 + r (a^2 - 1);
// the product of the roots is -q r / c^2 < 0, so for q > 0 exactly one root is positive:
// p = (b + sqrt(b^2 + 4 c^2 q r)) / (2 c^2) = 2 q r / (sqrt(b^2 + 4 c^2 q r) - b) (used for b < 0).
// L = p c / (c^2 p + r), predictor a L, closed loop a - a L c = a r / (c^2 p + r).
// ---------------------------------------------------------------------------------------------
BOOST_AUTO_TEST_CASE(scalar_closed_form) {
  struct Case { double a, c, q, r; };
  const Case cases[] = {{0.9, 1.0, 0.5, 2.0}, {1.8, 0.5, 0.01, 1.0}, {1.0, 1.0, 1.0, 1.0},
                        {-0.3, 2.0, 3.0, 1e-4}, {0.99999, 1.0, 1e-8, 1e-2}, {3.0, 1.0, 0.0, 1.0}};
  for (const Case& k : cases) {
    const double b = k.q * k.c * k.c + k.r * (k.a * k.a - 1.0);
    const double disc = std::sqrt(b * b + 4.0 * k.c * k.c * k.q * k.r);
    // q = 0 with |a| > 1: p = r (a^2 - 1) / c^2 = b / c^2 (the b >= 0 branch).
    const double p = b >= 0.0 ? (b + disc) / (2.0 * k.c * k.c) : 2.0 * k.q * k.r / (disc - b);
    const double L = p * k.c / (k.c * k.c * p + k.r);
    const double acl = k.a * k.r / (k.c * k.c * p + k.r);
    const MatrixXd A = MatrixXd::Constant(1, 1, k.a), C = MatrixXd::Constant(1, 1, k.c);
    const MatrixXd Q = MatrixXd::Constant(1, 1, k.q), R = MatrixXd::Constant(1, 1, k.r);
    const lin::DareResult res = lin::solve_dare(A, C, Q, R);
    std::ostringstream wos;
    wos << "scalar a=" << k.a << " c=" << k.c << " q=" << k.q << " r=" << k.r;
    const std::string what = wos.str();
    check_structure(res, 1, 1, what);
    const double dp = dare_forward_bound(A, C, Q, R, res.P, res.residual,
                                         MatrixXd::Constant(1, 1, acl));
    MOTO_CHECK_CLOSE(res.P(0, 0), p, (Tol{8 * kEps, dp}), what + " P");
    // dL/dp = c r / (c^2 p + r)^2.
    const double dLdp = k.c * k.r / std::pow(k.c * k.c * p + k.r, 2);
    MOTO_CHECK_CLOSE(res.G(0, 0), L, (Tol{8 * kEps, dLdp * dp}), what + " L (filter gain)");
    MOTO_CHECK_CLOSE(res.G_predictor(0, 0), k.a * L, (Tol{8 * kEps, std::abs(k.a) * dLdp * dp}),
                     what + " a L (predictor gain)");
    // The pole is computed as a - (a L) c: |d lambda| = |a c| dL plus the rounding of that
    // subtraction, 4 eps max(|a|, |a L c|) (it cancels when the pole is small).
    MOTO_CHECK_CLOSE(res.closed_loop_eigenvalues(0).real(), acl,
                     (Tol{8 * kEps, std::abs(k.a * k.c) * dLdp * dp +
                                        4 * kEps * std::max(std::abs(k.a), std::abs(k.a * L * k.c))}),
                     what + " pole");
    // SDA needs (A, Q^1/2) detectable: with q = 0 and |a| > 1 the Cayley/sign fallback must run.
    BOOST_CHECK_EQUAL(res.algorithm, (k.q == 0.0 && std::abs(k.a) > 1.0) ? "cayley-sign" : "sda");
    BOOST_CHECK_LE(res.residual, 1e-12);
    BOOST_TEST_MESSAGE(what << ": residual " << res.residual << ", " << res.algorithm << " "
                            << res.iterations << " iterations, refinements " << res.refinement_steps);
  }
}

// ---------------------------------------------------------------------------------------------
// Random 10-state system (fixed seed), several modes outside the unit circle.
// ---------------------------------------------------------------------------------------------
BOOST_AUTO_TEST_CASE(random_10_state) {
  std::mt19937_64 gen(4242);
  const Eigen::Index n = 10, p = 3;
  const MatrixXd A = random_matrix(gen, n, n) / std::sqrt(double(n)) * 1.1;  // spectral radius ~1.1
  const MatrixXd C = random_matrix(gen, p, n);
  const MatrixXd Gq = random_matrix(gen, n, 4);
  const MatrixXd Q = Gq * Gq.transpose();
  const MatrixXd Lr = random_matrix(gen, p, p);
  const MatrixXd R = Lr * Lr.transpose() + 0.5 * MatrixXd::Identity(p, p);
  BOOST_REQUIRE_GT(A.eigenvalues().cwiseAbs().maxCoeff(), 1.0);  // the test needs unstable modes

  const lin::DareResult res = lin::solve_dare(A, C, Q, R);
  check_structure(res, n, p, "random 10");
  BOOST_CHECK_LE(res.residual, 1e-12);
  BOOST_TEST_MESSAGE("random 10: residual " << res.residual << ", SDA iterations "
                                            << res.iterations << ", refinements "
                                            << res.refinement_steps);
  // Gains as documented: L = P C^T (C P C^T + R)^-1, predictor A L; eig((I - L C) A) equal to
  // eig(A - A L C) (similar matrices? no: (I - L C) A and A (I - L C) share eigenvalues).
  const MatrixXd Y = C * res.P * C.transpose() + R;
  const MatrixXd L_ref = res.P * C.transpose() * Y.inverse();
  const double condY = Y.norm() * Y.inverse().norm();
  MOTO_CHECK_CLOSE_MAT(res.G, L_ref, (Tol{0.0, 8.0 * n * kEps * condY * L_ref.norm()}), "L def");
  MOTO_CHECK_CLOSE_MAT(res.G_predictor, (A * res.G).eval(),
                       (Tol{0.0, 4.0 * n * kEps * A.norm() * res.G.norm()}), "A L def");

  // Independent check: the Kalman covariance recursion P <- f(P) from P0 = Q converges to the
  // stabilizing solution (Anderson & Moore, "Optimal Filtering", 4.4) for this
  // stabilizable/detectable problem. Iterate until the update is below eps ||P||; then compare
  // within the two forward error bounds (each from its own measured residual).
  MatrixXd Pk = Q;
  for (int it = 0; it < 100000; ++it) {
    const MatrixXd Pn = riccati_map(A, C, Q, R, Pk);
    const double step = (Pn - Pk).norm();
    Pk = 0.5 * (Pn + Pn.transpose());
    if (step <= kEps * Pk.norm()) break;
  }
  double terms = 0.0;
  const MatrixXd fk = riccati_map(A, C, Q, R, Pk, &terms);
  const double rel_k = (fk - Pk).norm() / terms;
  const MatrixXd Ac = A - res.G_predictor * C;
  const double bound = dare_forward_bound(A, C, Q, R, res.P, res.residual, Ac) +
                       dare_forward_bound(A, C, Q, R, Pk, rel_k, Ac);
  BOOST_CHECK_LE((res.P - Pk).norm(), bound);

  // Balancing off: same solution within both bounds.
  lin::RiccatiOptions o;
  o.balance = false;
  const lin::DareResult plain = lin::solve_dare(A, C, Q, R, o);
  BOOST_CHECK_LE((res.P - plain.P).norm(),
                 dare_forward_bound(A, C, Q, R, res.P, res.residual, Ac) +
                     dare_forward_bound(A, C, Q, R, plain.P, plain.residual, Ac));

  // Control form on the same data (B = C^T): X = A^T X A - A^T X B (R + B^T X B)^-1 B^T X A + Q,
  // K = (R + B^T X B)^-1 B^T X A, A - B K Schur stable.
  const MatrixXd B = C.transpose();
  const lin::DareResult lqr = lin::solve_dare_control(A, B, Q, R);
  BOOST_REQUIRE_EQUAL(lqr.G.rows(), p);
  BOOST_REQUIRE_EQUAL(lqr.G.cols(), n);
  const MatrixXd& X = lqr.P;
  const MatrixXd Yc = R + B.transpose() * X * B;
  const MatrixXd mid = A.transpose() * X * B * Yc.inverse() * B.transpose() * X * A;
  const MatrixXd cres = A.transpose() * X * A - mid + Q - X;
  const double cterms = (A.transpose() * X * A).norm() + mid.norm() + Q.norm() + X.norm();
  BOOST_CHECK_LE(cres.norm() / cterms, 1e-12);
  const MatrixXd K_ref = Yc.inverse() * B.transpose() * X * A;
  MOTO_CHECK_CLOSE_MAT(lqr.G, K_ref,
                       (Tol{0.0, 8.0 * n * kEps * (Yc.norm() * Yc.inverse().norm()) * K_ref.norm()}),
                       "K def");
  BOOST_CHECK_LT((A - B * lqr.G).eigenvalues().cwiseAbs().maxCoeff(), 1.0);
}

// A slowly converging case: closed loop near the unit circle (a continuous pole of -1e-2 1/s
// sampled at 1 ms gives 0.99999), together with a fast mode (-1e3 1/s -> e^-1 = 0.37).
BOOST_AUTO_TEST_CASE(near_unit_circle) {
  MatrixXd A(2, 2), C(1, 2), Q = MatrixXd::Zero(2, 2), R(1, 1);
  A << std::exp(-1e-5), 0.0, 0.0, std::exp(-1.0);
  C << 1.0, 1.0;
  Q(1, 1) = 1.0;  // slow mode not excited: it stays near the unit circle in closed loop
  R(0, 0) = 1.0;
  const lin::DareResult res = lin::solve_dare(A, C, Q, R);
  check_structure(res, 2, 1, "near unit circle");
  BOOST_CHECK_LE(res.residual, 1e-12);
  // The unexcited slow mode keeps P(0, :) = 0 and its pole: P = [0 0; 0 p22] with p22 the scalar
  // DARE of (e^-1, 1, 1, 1); closed-loop poles {e^-1e-5, e^-1 r / (p22 + r)}.
  const double a = std::exp(-1.0);
  const double b = 1.0 + (a * a - 1.0);
  const double p22 = (b + std::sqrt(b * b + 4.0)) / 2.0;
  MatrixXd Pref = MatrixXd::Zero(2, 2);
  Pref(1, 1) = p22;
  const MatrixXd Ac = A - res.G_predictor * C;
  const double dP = dare_forward_bound(A, C, Q, R, res.P, res.residual, Ac);
  MOTO_CHECK_CLOSE_MAT(res.P, Pref, (Tol{8 * kEps, dP}), "near unit circle P");
  BOOST_TEST_MESSAGE("near unit circle: residual " << res.residual << ", SDA iterations "
                                                   << res.iterations << ", bound " << dP);
}

// ---------------------------------------------------------------------------------------------
// Sampled stiff system (the observer's use case, docs/observer.md sec. 4): continuous eigenvalues from -1e-2 to
// -1e3 1/s plus unstable ones, ZOH at 1 kHz and 100 Hz, Qd by Van Loan, R per sample.
// ---------------------------------------------------------------------------------------------
BOOST_AUTO_TEST_CASE(sampled_stiff_system) {
  std::mt19937_64 gen(8);
  const Eigen::Index n = 10, p = 3;
  MatrixXd L = MatrixXd::Zero(n, n);
  const double reals[] = {-1e-2, -0.1, -0.6, -3.0, -20.0, -150.0, -1e3, 2.0};
  for (int i = 0; i < 8; ++i) L(i, i) = reals[i];
  L.block(8, 8, 2, 2) << -0.2, 8.0, -8.0, -0.2;
  const MatrixXd V = MatrixXd::Identity(n, n) + 0.3 * random_matrix(gen, n, n);
  const MatrixXd A = V * L * V.inverse();
  const MatrixXd C = random_matrix(gen, p, n);
  const MatrixXd Qc = MatrixXd::Identity(n, n);
  for (double dt : {1e-3, 1e-2}) {
    const lin::DiscreteModel dm = lin::discretize(A, MatrixXd::Zero(n, 1), Qc, dt);
    const MatrixXd R = 1e-4 / dt * MatrixXd::Identity(p, p);  // white-noise density 1e-4, sampled
    const lin::DareResult res = lin::solve_dare(dm.Ad, C, dm.Qd, R);
    const std::string what = "sampled stiff dt=" + std::to_string(dt);
    check_structure(res, n, p, what);
    BOOST_CHECK_LE(res.residual, 1e-9);  // required (docs/linear_algebra.md)
    BOOST_TEST_MESSAGE(what << ": residual " << res.residual << ", " << res.algorithm << " "
                            << res.iterations << " iterations, refinements " << res.refinement_steps
                            << ", rho " << res.closed_loop_eigenvalues.cwiseAbs().maxCoeff());
  }
}

// ---------------------------------------------------------------------------------------------
// Refusals.
// ---------------------------------------------------------------------------------------------
BOOST_AUTO_TEST_CASE(undetectable_refused) {
  MatrixXd A(2, 2), C(1, 2);
  A << 1.5, 0, 0, 0.5;  // unobservable mode 1.5 outside the unit circle
  C << 0, 1;
  const MatrixXd Q = MatrixXd::Identity(2, 2), R = MatrixXd::Identity(1, 1);
  BOOST_CHECK_EXCEPTION(lin::solve_dare(A, C, Q, R), std::runtime_error,
                        MessageHas{"not detectable"});
  // Heading-like: unobservable eigenvalue exactly on the unit circle. With the PBH diagnosis
  // "not detectable"; without it the doubling iteration (no convergence) or the closed-loop check
  // must refuse.
  A << 1.0, 0.01, 0, 0.5;
  check_refused_undetectable(solve, A, C, Q, R);
  // An unobservable mode inside the unit circle is fine (detectable).
  A << 0.2, 0, 0, 1.5;
  C << 0, 1;
  BOOST_CHECK_NO_THROW(lin::solve_dare(A, C, Q, R));
}

BOOST_AUTO_TEST_CASE(hidden_unit_mode_under_similarity_refused) {
  // Sampled heading (eigenvalue e^0 = 1) hidden by a random change of basis: never exactly 1 in
  // floating point; the margin tau ||Acl||_F and the solvers' convergence tests must refuse it.
  std::mt19937_64 gen(3);
  const Eigen::Index n = 6;
  const VectorXd lam = (VectorXd(n) << 1.0, 0.99, 0.9, 0.5, 0.2, 0.01).finished();
  const auto [A, C] = moto::test::hidden_mode_system(gen, lam, 2);
  const MatrixXd Q = MatrixXd::Identity(n, n), R = MatrixXd::Identity(2, 2);
  check_refused_undetectable(solve, A, C, Q, R);
}

BOOST_AUTO_TEST_CASE(bad_weights_refused) {
  MatrixXd A(2, 2);
  A << 0.5, 1, 0, 1.2;
  const MatrixXd C = MatrixXd::Identity(2, 2), Q = MatrixXd::Identity(2, 2);
  const MessageHas r_bad{"R is singular or not positive definite"};
  MatrixXd R(2, 2);
  R << 2, 2, 2, 2;
  BOOST_CHECK_EXCEPTION(lin::solve_dare(A, C, Q, R), std::runtime_error, r_bad);
  R << -1, 0, 0, 1;
  BOOST_CHECK_EXCEPTION(lin::solve_dare(A, C, Q, R), std::runtime_error, r_bad);
  BOOST_CHECK_EXCEPTION(lin::solve_dare(A, C, Q, MatrixXd::Zero(2, 2)), std::runtime_error, r_bad);
}

// ---------------------------------------------------------------------------------------------
// Stein solver against the Kronecker solution: (A (x) A - I) vec X = -vec Q.
// ---------------------------------------------------------------------------------------------
BOOST_AUTO_TEST_CASE(stein_vs_kronecker) {
  std::mt19937_64 gen(5);
  const Eigen::Index n = 6;
  const MatrixXd A = random_matrix(gen, n, n) / (2.0 * std::sqrt(double(n)));
  BOOST_REQUIRE_LT(A.eigenvalues().cwiseAbs().maxCoeff(), 1.0);
  const MatrixXd M = random_matrix(gen, n, n);
  const MatrixXd Q = M * M.transpose();
  const MatrixXd X = lin::solve_stein(A, Q);
  const MatrixXd Xk = moto::test::kronecker_solve(moto::test::stein_operator(A), Q);
  // Both backward stable to O(n^2 eps)(||A||^2 ||X|| + ||X|| + ||Q||); we allow 4 n^2 eps each.
  const double bnd = 4.0 * n * n * kEps * (A.squaredNorm() * Xk.norm() + Xk.norm() + Q.norm()) /
                     stein_sep(A);
  MOTO_CHECK_CLOSE_MAT(X, Xk, (Tol{0.0, 2 * bnd}), "Stein X");
  // lambda_i conj(lambda_j) = 1 (eigenvalues 1 and 1): no unique solution, refused.
  MatrixXd As(2, 2);
  As << 1, 0, 0, 0.5;
  BOOST_CHECK_THROW(lin::solve_stein(As, MatrixXd::Identity(2, 2)), std::runtime_error);
}
