// Tests of moto::linear::pbh_test / observability_gramian / find_decoupled_states /
// remove_decoupled_states / expand_rows.
//
// Tolerance policy (no tuned numbers):
//  * A computed simple eigenvalue is in error by <= kappa(lambda) * (backward error of the QR
//    algorithm, ~ n eps ||A||_2) with kappa = ||w|| ||v|| / |w^H v| (Wilkinson; Golub & Van Loan,
//    4th ed., 7.2.2). We allow 4 n eps ||A||_2 kappa.
//  * The null vector of [A - lambda^ I; C] is perturbed by <= ||E|| / gap (Wedin's sin-theta
//    theorem) with ||E|| the eigenvalue error plus the SVD backward error (~ n eps ||[A; C]||_2),
//    gap = the second smallest singular value.
//  * Gramian closed forms: see discretize_test (expm normwise 8 eps (1 + ||M||) e^||M||, Loewner
//    relative error kept through doubling).
#define BOOST_TEST_MODULE observability_test
#include <boost/test/unit_test.hpp>

#include "check_close.hpp"
#include "moto/estimator/linear/care.hpp"
#include "moto/estimator/linear/observability.hpp"

#include <Eigen/Dense>
#include <Eigen/Eigenvalues>

#include <cmath>
#include <complex>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>

using Eigen::MatrixXd;
using Eigen::VectorXd;
using moto::test::Tol;
namespace lin = moto::linear;
using cd = std::complex<double>;

namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();

double norm2(const MatrixXd& M) { return Eigen::JacobiSVD<MatrixXd>(M).singularValues()(0); }
double norm1(const MatrixXd& M) { return M.cwiseAbs().colwise().sum().maxCoeff(); }
double phi1(double x) { return x == 0.0 ? 1.0 : std::expm1(x) / x; }
double expm_tol(double m1) { return 8.0 * kEps * (1.0 + m1) * std::exp(m1); }

MatrixXd random_matrix(std::mt19937_64& g, Eigen::Index r, Eigen::Index c) {
  std::normal_distribution<double> nd(0.0, 1.0);
  MatrixXd M(r, c);
  for (Eigen::Index i = 0; i < r; ++i)
    for (Eigen::Index j = 0; j < c; ++j) M(i, j) = nd(g);
  return M;
}

/// System with spectrum `lambda` (real) and eigenvectors V (columns); C is random but with
/// C v_k = 0 for k = `hidden`, so that eigenvalue is exactly unobservable.
struct Constructed {
  MatrixXd A, C, V;
};
Constructed construct(const VectorXd& lambda, int hidden, std::mt19937_64& g) {
  const Eigen::Index n = lambda.size();
  Constructed s;
  s.V = MatrixXd::Identity(n, n) + 0.4 * random_matrix(g, n, n);
  s.A = s.V * lambda.asDiagonal() * s.V.inverse();
  MatrixXd C = random_matrix(g, 2, n);
  const VectorXd v = s.V.col(hidden);
  C -= (C * v) * v.transpose() / v.squaredNorm();  // project out v: C v = 0 (to rounding)
  s.C = C;
  return s;
}

/// |cos| of the angle between a complex unit vector and a real vector.
double alignment(const Eigen::VectorXcd& u, const VectorXd& v) {
  return std::abs(u.dot(v.cast<cd>())) / (u.norm() * v.norm());
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// PBH on constructed systems.
// ---------------------------------------------------------------------------------------------
BOOST_AUTO_TEST_CASE(pbh_finds_unstable_unobservable_mode) {
  std::mt19937_64 gen(11);
  const VectorXd lambda = (VectorXd(4) << -1.0, -2.0, 3.0, -0.5).finished();
  const Constructed s = construct(lambda, 2, gen);
  const lin::PbhReport rep = lin::pbh_test(s.A, s.C);
  BOOST_CHECK(!rep.observable);
  BOOST_CHECK(!rep.detectable);
  BOOST_REQUIRE_EQUAL(rep.unobservable.size(), 1u);
  BOOST_REQUIRE_EQUAL(rep.modes.size(), 4u);
  const lin::PbhMode& m = rep.unobservable[0];
  // Eigenvalue accuracy (file comment), kappa from the exact eigenvector matrix.
  const MatrixXd W = s.V.inverse();  // rows: left eigenvectors
  const double kappa = W.row(2).norm() * s.V.col(2).norm() / std::abs(W.row(2).dot(s.V.col(2)));
  const double a2 = norm2(s.A);
  const double dl = 4.0 * 4 * kEps * a2 * kappa;
  MOTO_CHECK_CLOSE(m.eigenvalue.real(), 3.0, (Tol{0.0, dl}), "unobservable eigenvalue");
  MOTO_CHECK_CLOSE(m.eigenvalue.imag(), 0.0, (Tol{0.0, dl}), "unobservable eigenvalue imag");
  BOOST_REQUIRE_EQUAL(m.null_vectors.cols(), 1);
  // Null vector vs the exact eigenvector v_3: sin(theta) <= (dl + 4 n eps ||[A;C]||) / gap.
  MatrixXd AC(6, 4);
  AC << s.A - 3.0 * MatrixXd::Identity(4, 4), s.C;
  const VectorXd sv = Eigen::JacobiSVD<MatrixXd>(AC).singularValues();
  const double sin_bound = (dl + 4.0 * 4 * kEps * rep.norm) / sv(2);
  const double cosang = alignment(m.null_vectors.col(0), s.V.col(2));
  // 1 - cos(theta) <= sin^2(theta); evaluating cos (a dot product and two norms of length n = 4)
  // adds <= 4 n eps.
  MOTO_CHECK_CLOSE(cosang, 1.0, (Tol{0.0, sin_bound * sin_bound + 16 * kEps}), "null vector alignment");
  // The normalised sigma of the hidden mode is at rounding level, the others well above tau.
  BOOST_CHECK_LE(m.sigma_min, rep.threshold);
  for (const lin::PbhMode& mode : rep.modes)
    if (std::abs(mode.eigenvalue - cd(3.0, 0.0)) > dl) {
      BOOST_CHECK(mode.observable);
      BOOST_CHECK_GT(mode.sigma_min, rep.threshold);
    }
  BOOST_TEST_MESSAGE("hidden mode sigma " << m.sigma_min << ", threshold " << rep.threshold);
}

BOOST_AUTO_TEST_CASE(pbh_stable_unobservable_is_detectable) {
  std::mt19937_64 gen(12);
  const VectorXd lambda = (VectorXd(4) << -1.0, -2.0, 3.0, -0.5).finished();
  const Constructed s = construct(lambda, 1, gen);  // hide -2
  const lin::PbhReport rep = lin::pbh_test(s.A, s.C);
  BOOST_CHECK(!rep.observable);
  BOOST_CHECK(rep.detectable);
  BOOST_REQUIRE_EQUAL(rep.unobservable.size(), 1u);
  const double a2 = norm2(s.A);
  const MatrixXd W = s.V.inverse();
  const double kappa = W.row(1).norm() * s.V.col(1).norm() / std::abs(W.row(1).dot(s.V.col(1)));
  MOTO_CHECK_CLOSE(rep.unobservable[0].eigenvalue.real(), -2.0, (Tol{0.0, 16 * kEps * a2 * kappa}),
                   "hidden -2");
  // And the CARE accepts it (detectable), with a Hurwitz closed loop that keeps -2.
  const lin::RiccatiResult r =
      lin::solve_care(s.A, s.C, MatrixXd::Identity(4, 4), MatrixXd::Identity(2, 2));
  BOOST_CHECK_LT(r.closed_loop_eigenvalues.real().maxCoeff(), 0.0);
}

BOOST_AUTO_TEST_CASE(pbh_observable_and_discrete) {
  // Observable companion-like pair.
  MatrixXd A(3, 3), C(1, 3);
  A << 0, 1, 0, 0, 0, 1, -6, -11, -6;
  C << 1, 0, 0;
  const lin::PbhReport rep = lin::pbh_test(A, C);
  BOOST_CHECK(rep.observable);
  BOOST_CHECK(rep.detectable);
  BOOST_CHECK(rep.unobservable.empty());
  for (const lin::PbhMode& m : rep.modes) BOOST_CHECK_EQUAL(m.null_vectors.cols(), 0);

  // Discrete detectability (A as transition matrix): hidden 1.2 -> not, hidden 0.5 -> yes.
  MatrixXd Ad(2, 2), Cd(1, 2);
  Ad << 0.5, 0, 0, 1.2;
  Cd << 1, 0;
  lin::PbhReport d1 = lin::pbh_test(Ad, Cd);
  BOOST_CHECK(!d1.detectable_discrete);
  BOOST_CHECK(!d1.detectable);  // also not continuous-detectable (Re 1.2 > 0)
  Cd << 0, 1;
  lin::PbhReport d2 = lin::pbh_test(Ad, Cd);
  BOOST_CHECK(d2.detectable_discrete);
  BOOST_CHECK(!d2.detectable);  // 0.5 as a continuous eigenvalue is unstable
}

BOOST_AUTO_TEST_CASE(pbh_heading_and_repeated) {
  // Heading: psi' = r, r' = -2 r + v, v' = -v; only r and v measured. psi (eigenvalue 0) hidden.
  MatrixXd A(3, 3), C(2, 3);
  A << 0, 1, 0,  //
      0, -2, 1,  //
      0, 0, -1;
  C << 0, 1, 0, 0, 0, 1;
  const lin::PbhReport rep = lin::pbh_test(A, C);
  BOOST_CHECK(!rep.detectable);
  BOOST_REQUIRE_EQUAL(rep.unobservable.size(), 1u);
  // Eigenvalue 0 of an upper-triangular A is computed exactly (no rotations needed).
  BOOST_CHECK_EQUAL(rep.unobservable[0].eigenvalue, cd(0.0, 0.0));
  BOOST_REQUIRE_EQUAL(rep.unobservable[0].null_vectors.cols(), 1);
  // The direction is e_psi exactly: [A; C] e_1 = 0 in floating point.
  MOTO_CHECK_CLOSE(std::abs(rep.unobservable[0].null_vectors(0, 0)), 1.0, (Tol{4 * kEps, 0.0}), "e_psi");

  // A = 0, C = 0 (2 x 2): one eigenvalue 0 of multiplicity 2, two unobservable directions, merged.
  const lin::PbhReport z = lin::pbh_test(MatrixXd::Zero(2, 2), MatrixXd::Zero(1, 2));
  BOOST_CHECK_EQUAL(z.modes.size(), 2u);
  BOOST_REQUIRE_EQUAL(z.unobservable.size(), 1u);
  BOOST_CHECK_EQUAL(z.unobservable[0].null_vectors.cols(), 2);
}

BOOST_AUTO_TEST_CASE(pbh_state_scaling) {
  // A badly scaled but observable pair: a weakly coupled slow state measured through a fast one.
  // Unscaled, the normalised sigma of the slow mode is tiny; with nominal magnitudes it is O(1).
  MatrixXd A(2, 2), C(1, 2);
  A << -1e3, 1e6,  // x1 [1e-3 units] driven by x2 [1 unit]
      0.0, -1e-2;
  C << 1.0, 0.0;
  lin::PbhOptions o;
  o.state_scale = (VectorXd(2) << 1e3, 1.0).finished();  // nominal |x1| = 1e3, |x2| = 1
  const lin::PbhReport scaled = lin::pbh_test(A, C, o);
  BOOST_CHECK(scaled.observable);
  // Scaled: A~ = [-1e3, 1e3; 0, -1e-2], C~ = [1e3, 0]: the slow mode lambda = -1e-2 has
  // [A~ - lambda I; C~] with sigma_min/||.|| of order 1/2 (close form not needed: just O(1)).
  for (const lin::PbhMode& m : scaled.modes) BOOST_CHECK_GT(m.sigma_min, 1e-3);
  // Unscaled: ||[A; C]||_2 ~ 1e6 while sigma_min for the slow mode is ~1 (v ~ [1, 1e-3]):
  // normalised ~1e-6, still observable but three orders closer to the threshold.
  const lin::PbhReport raw = lin::pbh_test(A, C);
  BOOST_CHECK(raw.observable);
  for (std::size_t i = 0; i < raw.modes.size(); ++i)
    if (std::abs(raw.modes[i].eigenvalue.real() + 1e-2) < 1e-6) BOOST_CHECK_LT(raw.modes[i].sigma_min, 1e-5);
  BOOST_CHECK_THROW(lin::pbh_test(A, C, [] {
                      lin::PbhOptions b;
                      b.state_scale = VectorXd::Constant(2, -1.0);
                      return b;
                    }()),
                    std::invalid_argument);
}

// ---------------------------------------------------------------------------------------------
// Gramian.
// ---------------------------------------------------------------------------------------------
BOOST_AUTO_TEST_CASE(gramian_scalar_closed_form) {
  // W = c^2 int_0^T e^{2 a t} dt = c^2 T phi(2 a T); with state scale s and output scale y:
  // W~ = (c s / y)^2 T phi(2 a T).
  const double cases[][5] = {{-3.0, 2.0, 2.0, 1.0, 1.0}, {0.0, 1.0, 5.0, 1.0, 1.0},
                             {0.4, 0.5, 3.0, 10.0, 0.1}, {-1e3, 1.0, 10.0, 1.0, 1.0}};
  for (const auto& k : cases) {
    const double a = k[0], c = k[1], T = k[2], s = k[3], y = k[4];
    const lin::GramianReport g =
        lin::observability_gramian(MatrixXd::Constant(1, 1, a), MatrixXd::Constant(1, 1, c), T,
                                   VectorXd::Constant(1, s), VectorXd::Constant(1, y));
    const double cs = c * s / y;
    const double W = cs * cs * T * phi1(2.0 * a * T);
    // Scalar: the first Van Loan block (||a h|| <= 1, ||M_h|| <= 1 + cs^2 h) is accurate to
    // expm_tol(m) e^m relative to its exponential, i.e. relative to W(h) ~ cs^2 h by the factor
    // e^m (1 + m) / (cs^2 h phi) ; doubling keeps the relative error and adds 3 eps per step.
    int k2 = 0;
    if (std::abs(a) * T > 1.0) k2 = int(std::ceil(std::log2(std::abs(a) * T)));
    const double h = std::ldexp(T, -k2);
    const double m = h * (std::abs(a) + cs * cs);
    const double Wh = cs * cs * h * phi1(2.0 * a * h);
    const double rho = expm_tol(m) * std::exp(m) / Wh + 3.0 * kEps * k2;
    const std::string what = "gramian a=" + std::to_string(a);
    MOTO_CHECK_CLOSE(g.W(0, 0), W, (Tol{rho, 0.0}), what);
    MOTO_CHECK_CLOSE(g.lambda_min, W, (Tol{rho, 0.0}), what + " lambda_min");
    BOOST_CHECK_EQUAL(g.condition, 1.0);
    MOTO_CHECK_CLOSE(g.weakest_direction(0), 1.0, (Tol{0.0, 0.0}), what + " direction");
  }
}

BOOST_AUTO_TEST_CASE(gramian_weak_direction) {
  // A = diag(-1, -2), C = [1, e]: W = [1/2 (1 - e^-2T), e (1 - e^-3T)/3; ., e^2 (1 - e^-4T)/4].
  // For small e the second state is weakly observable: lambda_min ~ e^2 (...), direction ~ e_2.
  const double e = 1e-3, T = 4.0;
  MatrixXd A(2, 2), C(1, 2), Wref(2, 2);
  A << -1, 0, 0, -2;
  C << 1, e;
  const double w11 = T * phi1(-2 * T), w12 = e * T * phi1(-3 * T), w22 = e * e * T * phi1(-4 * T);
  Wref << w11, w12, w12, w22;
  const lin::GramianReport g = lin::observability_gramian(A, C, T);
  // Doubling path (||A||_1 T = 8): Loewner-relative error rho (see discretize_test).
  const int k2 = int(std::ceil(std::log2(norm1(A) * T)));
  const double h = std::ldexp(T, -k2);
  const double m = h * (norm1(A) + norm1(C.transpose() * C));
  MatrixXd Wh(2, 2);
  Wh << h * phi1(-2 * h), e * h * phi1(-3 * h), e * h * phi1(-3 * h), e * e * h * phi1(-4 * h);
  const double lmin_h = Eigen::SelfAdjointEigenSolver<MatrixXd>(Wh).eigenvalues()(0);
  const double rho = expm_tol(m) * std::exp(m) / lmin_h + 3.0 * kEps * k2;
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2; ++j)
      MOTO_CHECK_CLOSE(g.W(i, j), Wref(i, j), (Tol{0.0, rho * std::sqrt(Wref(i, i) * Wref(j, j))}),
                       "W(" + std::to_string(i) + "," + std::to_string(j) + ")");
  // lambda_min of the closed form (stable quadratic formula), relative error <= rho (Loewner).
  const double tr = w11 + w22, det = w11 * w22 - w12 * w12;
  const double lmax = 0.5 * (tr + std::sqrt(tr * tr - 4 * det)), lmin = det / lmax;
  MOTO_CHECK_CLOSE(g.lambda_min, lmin, (Tol{rho + 8 * kEps, 0.0}), "lambda_min");
  MOTO_CHECK_CLOSE(g.condition, lmax / lmin, (Tol{2 * rho + 16 * kEps, 0.0}), "condition");
  // Weakest direction ~ e_2 (it is the eigenvector of lambda_min; its e_1 component is
  // -w12 / (w11 - lmin) ~ -2e/3).
  BOOST_CHECK_GT(std::abs(g.weakest_direction(1)), 0.99);
  const double comp1 = -w12 / (w11 - lmin);
  MOTO_CHECK_CLOSE(g.weakest_direction(0) / g.weakest_direction(1), comp1,
                   (Tol{0.0, 4 * rho * std::abs(w11) / (w11 - lmin) + 8 * kEps}),
                   "direction component");
  // Scaling state 2 by its nominal magnitude 1/e makes the pair well conditioned:
  // W~ = N W N -> entries O(1).
  const lin::GramianReport gs =
      lin::observability_gramian(A, C, T, (VectorXd(2) << 1.0, 1.0 / e).finished());
  MOTO_CHECK_CLOSE(gs.W(1, 1), w22 / (e * e), (Tol{rho, 0.0}), "scaled W22");
  BOOST_CHECK_LT(gs.condition, g.condition);
  BOOST_CHECK_THROW(lin::observability_gramian(A, C, 0.0), std::invalid_argument);
}

// ---------------------------------------------------------------------------------------------
// Decoupled states.
// ---------------------------------------------------------------------------------------------
BOOST_AUTO_TEST_CASE(decoupled_state_removal) {
  // States [v, r, psi, w, z]: psi' = r (heading, unmeasured, feeds nothing);
  // w' = -w, feeds only psi' (so it becomes decoupled once psi is out); z' = 0.3 z + v with a
  // nonzero diagonal but feeding nothing and unmeasured: decoupled too (A(j,j) is allowed).
  MatrixXd A(5, 5), B(5, 1), C(2, 5), D(2, 1);
  A << -1.0, 0.5, 0.0, 0.0, 0.0,  //
      0.2, -3.0, 0.0, 0.0, 0.0,   //
      0.0, 1.0, 0.0, 0.7, 0.0,    //
      0.0, 0.0, 0.0, -1.0, 0.0,   //
      1.0, 0.0, 0.0, 0.0, 0.3;
  B << 1, 2, 3, 4, 5;
  C << 1, 0, 0, 0, 0,  //
      0, 1, 0, 0, 0;
  D << 0.1, 0.2;
  const std::vector<Eigen::Index> dec = lin::find_decoupled_states(A, C);
  BOOST_CHECK((dec == std::vector<Eigen::Index>{2, 3, 4}));
  const lin::ReducedSystem r = lin::remove_decoupled_states(A, B, C, D);
  BOOST_CHECK((r.kept == std::vector<Eigen::Index>{0, 1}));
  BOOST_CHECK((r.removed == std::vector<Eigen::Index>{2, 3, 4}));
  BOOST_CHECK_EQUAL(r.full_size, 5);
  MOTO_CHECK_CLOSE_MAT(r.A, A.topLeftCorner(2, 2).eval(), (Tol{0.0, 0.0}), "Ar");
  MOTO_CHECK_CLOSE_MAT(r.B, B.topRows(2).eval(), (Tol{0.0, 0.0}), "Br");
  MOTO_CHECK_CLOSE_MAT(r.C, C.leftCols(2).eval(), (Tol{0.0, 0.0}), "Cr");
  MOTO_CHECK_CLOSE_MAT(r.D, D, (Tol{0.0, 0.0}), "Dr");

  // Full system: undetectable (psi at 0, z at +0.3) -> CARE refuses; reduced: designed, and the
  // gain expanded with zero rows (open-loop propagation of the removed states).
  const MatrixXd Q = MatrixXd::Identity(5, 5), R = MatrixXd::Identity(2, 2);
  BOOST_CHECK_THROW(lin::solve_care(A, C, Q, R), std::runtime_error);
  const lin::RiccatiResult care = lin::solve_care(r.A, r.C, MatrixXd::Identity(2, 2), R);
  const MatrixXd G = lin::expand_rows(r, care.G);
  BOOST_REQUIRE_EQUAL(G.rows(), 5);
  BOOST_REQUIRE_EQUAL(G.cols(), 2);
  MOTO_CHECK_CLOSE_MAT(G.topRows(2).eval(), care.G, (Tol{0.0, 0.0}), "expanded G kept rows");
  MOTO_CHECK_CLOSE_MAT(G.bottomRows(3).eval(), MatrixXd::Zero(3, 2), (Tol{0.0, 0.0}), "open loop rows");
  BOOST_CHECK_THROW(lin::expand_rows(r, MatrixXd::Zero(3, 2)), std::invalid_argument);

  // Tolerance: a 1e-14 coupling from psi into v' keeps psi unless tol >= 1e-14.
  MatrixXd A2 = A;
  A2(0, 2) = 1e-14;
  BOOST_CHECK((lin::find_decoupled_states(A2, C) == std::vector<Eigen::Index>{4}));
  BOOST_CHECK((lin::find_decoupled_states(A2, C, 1e-12) == std::vector<Eigen::Index>{2, 3, 4}));
  // Relative part: 1e-14 is below 1e-12 of row 0's largest entry only if that entry exceeds 0.01.
  const double row0 = A2.row(0).cwiseAbs().maxCoeff();
  BOOST_REQUIRE_GT(row0, 0.01);
  BOOST_CHECK((lin::find_decoupled_states(A2, C, 0.0, 1e-12) == std::vector<Eigen::Index>{2, 3, 4}));
  BOOST_CHECK((lin::find_decoupled_states(A2, C, 0.0, 1e-14 / row0 / 2.0) == std::vector<Eigen::Index>{4}));
  // A measured state is never decoupled.
  MatrixXd C2 = C;
  C2(1, 2) = 1.0;
  BOOST_CHECK((lin::find_decoupled_states(A, C2) == std::vector<Eigen::Index>{4}));
}
