// Tests of moto::linear::solve_care / solve_care_control / solve_lyapunov.
//
// Tolerance policy (no tuned numbers). For a computed P^ with true residual Res(P^), first-order
// perturbation theory of the CARE gives  ||P^ - P||_F <= ||Res(P^)||_F / sep(Ac),
// sep(Ac) = sigma_min(I (x) Ac + Ac (x) I), Ac = A - G C the closed loop (the Frechet derivative of
// the Riccati operator at P is D -> Ac D + D Ac^T). The true residual is bounded by the residual
// computed in floating point plus its evaluation error, gamma_k ||terms|| with gamma_k ~ k eps for
// products of length k (Higham, "Accuracy and Stability of Numerical Algorithms", 2nd ed., 3.5).
// Closed-form reference values carry a few rounding errors of their own (a handful of flops):
// we allow 8 eps relative for them.
#define BOOST_TEST_MODULE care_test
#include <boost/test/unit_test.hpp>

#include "check_close.hpp"
#include "riccati_fixtures.hpp"
#include "moto/estimator/linear/care.hpp"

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
using moto::test::Tol;
using moto::test::lyap_sep;
namespace lin = moto::linear;

namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();

/// Sum of the Frobenius norms of the residual terms (the denominator of the relative residual).
double care_terms(const MatrixXd& A, const MatrixXd& C, const MatrixXd& Q, const MatrixXd& R,
                  const MatrixXd& P) {
  const MatrixXd PSP = P * C.transpose() * R.inverse() * C * P;
  return (A * P).norm() + (P * A.transpose()).norm() + PSP.norm() + Q.norm();
}

/// Forward error bound ||P^ - P||_F for a computed solution, from its measured relative residual:
/// ||Res_true|| <= rel_res * terms + (evaluation error, <= 4 n eps * terms per product chain).
double care_forward_bound(const MatrixXd& A, const MatrixXd& C, const MatrixXd& Q,
                          const MatrixXd& R, const lin::RiccatiResult& r) {
  const double n = double(A.rows());
  const double terms = care_terms(A, C, Q, R, r.P);
  const double res_true = r.residual * terms + 4.0 * n * kEps * terms;
  return res_true / lyap_sep(A - r.G * C);
}

/// Independent Kalman-form residual matrix (plain inverse of R: test-side evaluation).
MatrixXd care_res(const MatrixXd& A, const MatrixXd& C, const MatrixXd& Q, const MatrixXd& R,
                  const MatrixXd& P) {
  return A * P + P * A.transpose() - P * C.transpose() * R.inverse() * C * P + Q;
}

/// solve_care with the signature check_refused_undetectable expects.
const auto solve = [](const MatrixXd& A, const MatrixXd& C, const MatrixXd& Q, const MatrixXd& R,
                      const lin::RiccatiOptions& o) { return lin::solve_care(A, C, Q, R, o); };

/// Common structural checks: exact symmetry, PSD, Hurwitz closed loop, shapes.
void check_structure(const lin::RiccatiResult& r, Eigen::Index n, Eigen::Index p,
                     const std::string& what) {
  moto::test::check_riccati_structure(r, n, p, false, what);
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// Scalar: 2 a p - p^2 c^2 / r + q = 0  =>  p = (a r + r sqrt(a^2 + c^2 q / r)) / c^2 (the root
// with a - g c = -sqrt(a^2 + c^2 q / r) < 0); g = p c / r. For a < 0 the equivalent
// p = q / (s - a), s = sqrt(a^2 + c^2 q / r), avoids cancellation.
// ---------------------------------------------------------------------------------------------
BOOST_AUTO_TEST_CASE(scalar_closed_form) {
  struct Case { double a, c, q, r; };
  const Case cases[] = {{-2.0, 1.0, 3.0, 0.5}, {1.5, 2.0, 0.1, 4.0}, {0.0, 1.0, 1.0, 1.0},
                        {-1e3, 0.3, 1e-2, 1e-6}, {1e-2, 1e-3, 1.0, 1e-8}, {5.0, 1.0, 0.0, 1.0}};
  for (const Case& k : cases) {
    const double s = std::sqrt(k.a * k.a + k.c * k.c * k.q / k.r);
    const double p = k.a >= 0.0 ? (k.a * k.r + k.r * s) / (k.c * k.c) : k.q / (s - k.a);
    const double g = p * k.c / k.r;
    const MatrixXd A = MatrixXd::Constant(1, 1, k.a), C = MatrixXd::Constant(1, 1, k.c);
    const MatrixXd Q = MatrixXd::Constant(1, 1, k.q), R = MatrixXd::Constant(1, 1, k.r);
    const lin::RiccatiResult res = lin::solve_care(A, C, Q, R);
    std::ostringstream wos;
    wos << "scalar a=" << k.a << " c=" << k.c << " q=" << k.q << " r=" << k.r;
    const std::string what = wos.str();
    check_structure(res, 1, 1, what);
    // Scalar sep = |2 (a - g c)| = 2 s.
    const double dp = care_forward_bound(A, C, Q, R, res);
    MOTO_CHECK_CLOSE(res.P(0, 0), p, (Tol{8 * kEps, dp}), what + " P");
    // g = p c / r: |dg| = |c / r| dp (+ 8 eps relative for the two roundings).
    MOTO_CHECK_CLOSE(res.G(0, 0), g, (Tol{8 * kEps, std::abs(k.c / k.r) * dp}), what + " G");
    // Closed-loop pole a - g c = -s: |d lambda| = |c| |dg| (+ rounding of a - g c, relative to
    // max(|a|, |g c|)).
    MOTO_CHECK_CLOSE(res.closed_loop_eigenvalues(0).real(), -s,
                     (Tol{0.0, k.c * k.c / k.r * dp + 4 * kEps * std::max(std::abs(k.a), g * k.c)}),
                     what + " pole");
    BOOST_CHECK_LE(res.residual, 1e-12);  // target on well-scaled problems (docs/linear_algebra.md)
    BOOST_TEST_MESSAGE(what << ": residual " << res.residual << ", sign iterations "
                            << res.iterations << ", refinements " << res.refinement_steps);
  }
}

// ---------------------------------------------------------------------------------------------
// Double integrator, position measured, acceleration noise: A = [0 1; 0 0], C = [1 0],
// Q = diag(0, q), R = r. Writing out the three equations: (2,2) q - p2^2/r = 0 -> p2 = sqrt(q r);
// (1,1) 2 p2 - p1^2 / r = 0 -> p1 = sqrt(2) r^(3/4) q^(1/4); (1,2) p3 = p1 p2 / r
// = sqrt(2) q^(3/4) r^(1/4). G = [sqrt(2) w; w^2], w = (q/r)^(1/4): Butterworth poles
// s^2 + sqrt(2) w s + w^2.
// ---------------------------------------------------------------------------------------------
BOOST_AUTO_TEST_CASE(double_integrator_closed_form) {
  const double pairs[][2] = {{1.0, 1.0}, {4.0, 0.01}, {1e2, 1e-4}, {1e-3, 10.0}};
  for (const auto& qr : pairs) {
    const double q = qr[0], r = qr[1];
    MatrixXd A(2, 2), C(1, 2), Q = MatrixXd::Zero(2, 2), R(1, 1);
    A << 0, 1, 0, 0;
    C << 1, 0;
    Q(1, 1) = q;
    R(0, 0) = r;
    MatrixXd P(2, 2);
    const double p1 = std::sqrt(2.0) * std::pow(r, 0.75) * std::pow(q, 0.25);
    const double p2 = std::sqrt(q * r);
    const double p3 = std::sqrt(2.0) * std::pow(q, 0.75) * std::pow(r, 0.25);
    P << p1, p2, p2, p3;
    const double w = std::pow(q / r, 0.25);
    MatrixXd G(2, 1);
    G << std::sqrt(2.0) * w, w * w;

    const lin::RiccatiResult res = lin::solve_care(A, C, Q, R);
    const std::string what = "double integrator q=" + std::to_string(q) + " r=" + std::to_string(r);
    check_structure(res, 2, 1, what);
    const double dP = care_forward_bound(A, C, Q, R, res);
    MOTO_CHECK_CLOSE_MAT(res.P, P, (Tol{8 * kEps, dP}), what + " P");
    // G = P C^T / r: ||dG|| <= ||dP|| / r.
    MOTO_CHECK_CLOSE_MAT(res.G, G, (Tol{8 * kEps, dP / r}), what + " G");
    BOOST_CHECK_LE(res.residual, 1e-12);
    BOOST_TEST_MESSAGE(what << ": residual " << res.residual);
  }
}

// The same equations in control form: A^T X + X A - X B R^-1 B^T X + Q = 0 with B = [0; 1],
// Q = diag(q, 0) is the dual of the above with the state order reversed:
// X = [sqrt2 q^(3/4) r^(1/4), sqrt(q r); sqrt(q r), sqrt2 r^(3/4) q^(1/4)],
// K = [sqrt(q/r), sqrt(2) (q/r)^(1/4)] (the textbook LQR of the double integrator).
BOOST_AUTO_TEST_CASE(control_form_double_integrator) {
  const double q = 9.0, r = 0.25;
  MatrixXd A(2, 2), B(2, 1), Q = MatrixXd::Zero(2, 2), R(1, 1);
  A << 0, 1, 0, 0;
  B << 0, 1;
  Q(0, 0) = q;
  R(0, 0) = r;
  MatrixXd X(2, 2), K(1, 2);
  X << std::sqrt(2.0) * std::pow(q, 0.75) * std::pow(r, 0.25), std::sqrt(q * r), std::sqrt(q * r),
      std::sqrt(2.0) * std::pow(r, 0.75) * std::pow(q, 0.25);
  K << std::sqrt(q / r), std::sqrt(2.0) * std::pow(q / r, 0.25);
  const lin::RiccatiResult res = lin::solve_care_control(A, B, Q, R);
  BOOST_REQUIRE_EQUAL(res.G.rows(), 1);
  BOOST_REQUIRE_EQUAL(res.G.cols(), 2);
  // Same forward bound, applied to the dual (Kalman-form) data (A^T, B^T).
  lin::RiccatiResult dual = res;
  dual.G = res.G.transpose();
  const double dX = care_forward_bound(A.transpose(), B.transpose(), Q, R, dual);
  MOTO_CHECK_CLOSE_MAT(res.P, X, (Tol{8 * kEps, dX}), "LQR X");
  MOTO_CHECK_CLOSE_MAT(res.G, K, (Tol{8 * kEps, dX / r}), "LQR K");
  // Closed loop A - B K Hurwitz.
  const Eigen::VectorXcd ev = (A - B * res.G).eigenvalues();
  BOOST_CHECK_LT(ev.real().maxCoeff(), 0.0);
  BOOST_CHECK_LE(res.residual, 1e-12);
}

// ---------------------------------------------------------------------------------------------
// Random stabilizable/detectable 10-state system (fixed seed), with unstable open-loop modes.
// ---------------------------------------------------------------------------------------------
BOOST_AUTO_TEST_CASE(random_10_state) {
  std::mt19937_64 gen(20240611);
  const Eigen::Index n = 10, p = 3;
  const MatrixXd A = random_matrix(gen, n, n);  // eigenvalues ~ disc of radius sqrt(n): unstable ones
  const MatrixXd C = random_matrix(gen, p, n);
  const MatrixXd Gq = random_matrix(gen, n, 4);
  const MatrixXd Q = Gq * Gq.transpose();  // PSD, rank 4
  const MatrixXd Lr = random_matrix(gen, p, p);
  const MatrixXd R = Lr * Lr.transpose() + 0.5 * MatrixXd::Identity(p, p);
  BOOST_REQUIRE_GT(A.eigenvalues().real().maxCoeff(), 0.0);  // the test needs unstable modes

  const lin::RiccatiResult res = lin::solve_care(A, C, Q, R);
  check_structure(res, n, p, "random 10");
  BOOST_CHECK_LE(res.residual, 1e-12);
  // The library's residual agrees with an independent evaluation (test-side R^-1) to within the
  // evaluation error of either, 8 n eps relative to the term sum.
  const double terms = care_terms(A, C, Q, R, res.P);
  BOOST_CHECK_LE(care_res(A, C, Q, R, res.P).norm() / terms, res.residual + 8.0 * n * kEps);
  // G = P C^T R^-1 exactly as documented (test-side: ||dG|| <= cond(R) eps-level).
  const MatrixXd G_ref = res.P * C.transpose() * R.inverse();
  const double condR = R.norm() * R.inverse().norm();
  MOTO_CHECK_CLOSE_MAT(res.G, G_ref, (Tol{0.0, 8.0 * n * kEps * condR * G_ref.norm()}), "G def");

  // Balancing off must give the same solution within both forward error bounds.
  lin::RiccatiOptions o;
  o.balance = false;
  const lin::RiccatiResult plain = lin::solve_care(A, C, Q, R, o);
  const double bound = care_forward_bound(A, C, Q, R, res) + care_forward_bound(A, C, Q, R, plain);
  BOOST_CHECK_LE((res.P - plain.P).norm(), bound);
  BOOST_TEST_MESSAGE("random 10: residual " << res.residual << " (unbalanced " << plain.residual
                                            << "), sign iterations " << res.iterations
                                            << ", refinements " << res.refinement_steps);

  // Control form on the same data (B = C^T): the residual of A^T X + X A - X B R^-1 B^T X + Q.
  const MatrixXd B = C.transpose();
  const lin::RiccatiResult lqr = lin::solve_care_control(A, B, Q, R);
  const MatrixXd XBRB = lqr.P * B * R.inverse() * B.transpose() * lqr.P;
  const MatrixXd cres = A.transpose() * lqr.P + lqr.P * A - XBRB + Q;
  const double cterms = 2 * (A.transpose() * lqr.P).norm() + XBRB.norm() + Q.norm();
  BOOST_CHECK_LE(cres.norm() / cterms, 1e-12);
  BOOST_CHECK_LT((A - B * lqr.G).eigenvalues().real().maxCoeff(), 0.0);
}

// ---------------------------------------------------------------------------------------------
// Stiff spectrum as in the motorcycle model (docs/observer.md sec. 4): eigenvalues from -1e-2 to -1e3 1/s plus an
// unstable real mode and a lightly damped pair, states of very different magnitudes.
// ---------------------------------------------------------------------------------------------
BOOST_AUTO_TEST_CASE(stiff_spread_spectrum) {
  std::mt19937_64 gen(7);
  const Eigen::Index n = 12, p = 4;
  MatrixXd L = MatrixXd::Zero(n, n);  // real block-diagonal spectrum
  const double reals[] = {-1e-2, -0.1, -0.6, -3.0, -20.0, -150.0, -400.0, -1e3, 2.0, 0.05};
  for (int i = 0; i < 10; ++i) L(i, i) = reals[i];
  L.block(10, 10, 2, 2) << -0.2, 8.0, -8.0, -0.2;  // weave-like pair -0.2 +- 8i
  // Well-conditioned random basis, then a state scaling spanning 1e-3 .. 1e2.
  const MatrixXd V = MatrixXd::Identity(n, n) + 0.3 * random_matrix(gen, n, n);
  VectorXd scale(n);
  for (Eigen::Index i = 0; i < n; ++i) scale(i) = std::pow(10.0, -3.0 + 5.0 * double(i) / (n - 1));
  const MatrixXd T = scale.asDiagonal() * V;
  const MatrixXd A = T * L * T.inverse();
  const MatrixXd C = random_matrix(gen, p, n) * scale.cwiseInverse().asDiagonal();
  const MatrixXd Q = scale.array().square().matrix().asDiagonal();  // process noise ~ state size^2
  const MatrixXd R = 1e-2 * MatrixXd::Identity(p, p);

  const lin::RiccatiResult res = lin::solve_care(A, C, Q, R);
  check_structure(res, n, p, "stiff");
  BOOST_CHECK_LE(res.residual, 1e-9);  // required (docs/linear_algebra.md)
  lin::RiccatiOptions o;
  o.balance = false;
  o.residual_limit = 1.0;  // the comparison run only reports
  const lin::RiccatiResult plain = lin::solve_care(A, C, Q, R, o);
  BOOST_TEST_MESSAGE("stiff: residual balanced " << res.residual << ", unbalanced "
                                                 << plain.residual << ", sign iterations "
                                                 << res.iterations << ", refinements "
                                                 << res.refinement_steps);
  const double bound = care_forward_bound(A, C, Q, R, res) + care_forward_bound(A, C, Q, R, plain);
  BOOST_CHECK_LE((res.P - plain.P).norm(), bound);
}

// ---------------------------------------------------------------------------------------------
// Refusals.
// ---------------------------------------------------------------------------------------------
BOOST_AUTO_TEST_CASE(undetectable_pair_refused) {
  // Unstable mode x1' = x1 not seen by C = [0 1].
  MatrixXd A(2, 2), C(1, 2);
  A << 1, 0, 0, -1;
  C << 0, 1;
  const MatrixXd Q = MatrixXd::Identity(2, 2), R = MatrixXd::Identity(1, 1);
  // With and without the PBH diagnosis the solver must refuse (the stable invariant subspace
  // of the Hamiltonian is not a graph [I; P]).
  check_refused_undetectable(solve, A, C, Q, R);
}

BOOST_AUTO_TEST_CASE(heading_like_integrator_refused) {
  // psi' = r, r' = -r, only r measured: the unobservable eigenvalue 0 (heading) is not detectable.
  MatrixXd A(2, 2), C(1, 2);
  A << 0, 1, 0, -1;
  C << 0, 1;
  const MatrixXd Q = MatrixXd::Identity(2, 2), R = MatrixXd::Identity(1, 1);
  check_refused_undetectable(solve, A, C, Q, R);
}

BOOST_AUTO_TEST_CASE(hidden_integrator_under_similarity_refused) {
  // The heading integrator hidden by a random change of basis: the unobservable eigenvalue is no
  // longer exactly 0 in floating point (~1e-15), so neither an exact zero pivot nor an exact
  // rank deficiency can be relied upon; the closed-loop margin (tau ||Acl||_F, tau = sqrt(eps))
  // and the sign-function convergence test must refuse it, with and without the PBH diagnosis.
  std::mt19937_64 gen(3);
  const Eigen::Index n = 6;
  const VectorXd lam = (VectorXd(n) << 0.0, -1.0, -2.0, -5.0, -10.0, -100.0).finished();
  const auto [A, C] = moto::test::hidden_mode_system(gen, lam, 2);
  const MatrixXd Q = MatrixXd::Identity(n, n), R = MatrixXd::Identity(2, 2);
  check_refused_undetectable(solve, A, C, Q, R);
}

BOOST_AUTO_TEST_CASE(imaginary_axis_hamiltonian_refused) {
  // Detectable oscillator but Q = 0: the modes +-i are not excited, the Hamiltonian keeps them on
  // the imaginary axis and no stabilizing solution exists.
  MatrixXd A(2, 2), C(1, 2);
  A << 0, 1, -1, 0;
  C << 1, 0;
  const MatrixXd Q = MatrixXd::Zero(2, 2), R = MatrixXd::Identity(1, 1);
  BOOST_CHECK_EXCEPTION(lin::solve_care(A, C, Q, R), std::runtime_error,
                        MessageHas{"no stabilizing solution"});
}

BOOST_AUTO_TEST_CASE(bad_weights_refused) {
  MatrixXd A(2, 2), C(2, 2);
  A << 0, 1, -2, -3;
  C.setIdentity();
  const MatrixXd Q = MatrixXd::Identity(2, 2);
  const MessageHas r_bad{"R is singular or not positive definite"};
  MatrixXd R(2, 2);
  R << 1, 1, 1, 1;  // exactly singular
  BOOST_CHECK_EXCEPTION(lin::solve_care(A, C, Q, R), std::runtime_error, r_bad);
  BOOST_CHECK_EXCEPTION(lin::solve_care(A, C, Q, MatrixXd::Zero(2, 2)), std::runtime_error, r_bad);
  R << 1, 0, 0, -1;  // indefinite
  BOOST_CHECK_EXCEPTION(lin::solve_care(A, C, Q, R), std::runtime_error, r_bad);
  R << 1, 0, 0, 1e-18;  // singular to working precision: rcond 1e-18 < p eps
  BOOST_CHECK_EXCEPTION(lin::solve_care(A, C, Q, R), std::runtime_error, r_bad);
  // Q indefinite.
  MatrixXd Qbad(2, 2);
  Qbad << 1, 0, 0, -1;
  BOOST_CHECK_EXCEPTION(lin::solve_care(A, C, Qbad, MatrixXd::Identity(2, 2)), std::runtime_error,
                        MessageHas{"not positive semidefinite"});
  // Shapes.
  BOOST_CHECK_THROW(lin::solve_care(A, C, Q, MatrixXd::Identity(3, 3)), std::invalid_argument);
}

// ---------------------------------------------------------------------------------------------
// Lyapunov solver against the Kronecker solution, on a nonnormal stable 6 x 6 matrix.
// Error bound ||dX||_F <= (residual) / sep(A) with the residual evaluated at ~4 n eps ||A|| ||X||.
// ---------------------------------------------------------------------------------------------
BOOST_AUTO_TEST_CASE(lyapunov_vs_kronecker) {
  std::mt19937_64 gen(99);
  const Eigen::Index n = 6;
  MatrixXd A = random_matrix(gen, n, n);
  A.diagonal().array() -= 4.0;  // shift: Hurwitz (Gershgorin-free check below)
  BOOST_REQUIRE_LT(A.eigenvalues().real().maxCoeff(), 0.0);
  const MatrixXd M = random_matrix(gen, n, n);
  const MatrixXd Q = M * M.transpose();
  const MatrixXd X = lin::solve_lyapunov(A, Q);
  // Kronecker: (I (x) A + A (x) I) vec(X) = -vec(Q), dense LU.
  const MatrixXd Xk = moto::test::kronecker_solve(moto::test::lyapunov_operator(A), Q);
  const double sep = lyap_sep(A);
  // Both solutions are backward stable to O(n^2 eps) of ||A|| ||X|| + ||Q|| (Bartels-Stewart:
  // Higham 16.2; LU on the n^2 system: Higham 9.3 with growth O(1) for full pivoting); 4 n^2 eps.
  const double bnd = 4.0 * n * n * kEps * (2 * A.norm() * Xk.norm() + Q.norm()) / sep;
  MOTO_CHECK_CLOSE_MAT(X, Xk, (Tol{0.0, 2 * bnd}), "Lyapunov X");
  // An equation with lambda_i + conj(lambda_j) = 0 has no unique solution: refused.
  MatrixXd Asing(2, 2);
  Asing << 1, 0, 0, -1;
  BOOST_CHECK_THROW(lin::solve_lyapunov(Asing, MatrixXd::Identity(2, 2)), std::runtime_error);
}
