// Exact ZOH and Van Loan discretization. References next to the code; overview and accuracy in
// docs/linear_algebra.md ("Discretization").
#include "moto/estimator/linear/discretize.hpp"

#include <unsupported/Eigen/MatrixFunctions>

#include <cmath>
#include <stdexcept>
#include <string>

namespace moto::linear {
namespace {

void require(bool ok, const std::string& msg) {
  if (!ok) throw std::invalid_argument(msg);
}

void require_finite(const Eigen::MatrixXd& M, const char* who, const char* name) {
  require(M.allFinite(), std::string(who) + ": " + name + " has non-finite entries");
}

}  // namespace

ZohResult zoh(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, double dt) {
  const Eigen::Index n = A.rows(), m = B.cols();
  require(A.cols() == n && B.rows() == n, "zoh: A must be n x n and B n x m");
  require(std::isfinite(dt) && dt > 0.0, "zoh: dt must be finite and > 0");
  require_finite(A, "zoh", "A");
  require_finite(B, "zoh", "B");
  // Van Loan (1978) sec. 2: exp([A B; 0 0] dt) = [e^{A dt}, int_0^dt e^{A s} ds B; 0, I].
  // Eigen's MatrixExponential: scaling and squaring with Pade [13/13] (Higham, SIAM J. Matrix
  // Anal. Appl. 26(4), 2005), backward error <= unit roundoff.
  Eigen::MatrixXd M = Eigen::MatrixXd::Zero(n + m, n + m);
  M.topLeftCorner(n, n) = A * dt;
  M.topRightCorner(n, m) = B * dt;
  const Eigen::MatrixXd E = M.exp();
  return ZohResult{E.topLeftCorner(n, n), E.topRightCorner(n, m)};
}

VanLoanResult van_loan(const Eigen::MatrixXd& A, const Eigen::MatrixXd& Qc, double T) {
  const Eigen::Index n = A.rows();
  require(A.cols() == n && Qc.rows() == n && Qc.cols() == n, "van_loan: A and Qc must be n x n");
  require(std::isfinite(T) && T >= 0.0, "van_loan: T must be finite and >= 0");
  require_finite(A, "van_loan", "A");
  require_finite(Qc, "van_loan", "Qc");
  const Eigen::MatrixXd Qs = 0.5 * (Qc + Qc.transpose());

  VanLoanResult out;
  if (T == 0.0 || n == 0) {
    out.Phi = Eigen::MatrixXd::Identity(n, n);
    out.W = Eigen::MatrixXd::Zero(n, n);
    return out;
  }
  // Short step h = T / 2^k with ||A||_1 h <= 1, so ||e^{-A h}|| <= e: the block exponential then
  // involves no large intermediate quantities even for stiff A (||A|| ~ 1e3 1/s, docs/observer.md sec. 4).
  const double a1 = A.cwiseAbs().colwise().sum().maxCoeff();
  int k = 0;
  if (a1 * T > 1.0) k = static_cast<int>(std::ceil(std::log2(a1 * T)));
  const double h = std::ldexp(T, -k);  // exact division by 2^k

  // Van Loan (1978) thm. 1: exp([-A Qc; 0 A^T] h) = [F11 F12; 0 F22], F22 = e^{A^T h},
  // F22^T F12 = int_0^h e^{A s} Qc e^{A^T s} ds.
  Eigen::MatrixXd M = Eigen::MatrixXd::Zero(2 * n, 2 * n);
  M.topLeftCorner(n, n) = -A * h;
  M.topRightCorner(n, n) = Qs * h;
  M.bottomRightCorner(n, n) = A.transpose() * h;
  const Eigen::MatrixXd E = M.exp();
  Eigen::MatrixXd Phi = E.bottomRightCorner(n, n).transpose();  // e^{A h}
  Eigen::MatrixXd W = Phi * E.topRightCorner(n, n);
  W = 0.5 * (W + W.transpose()).eval();

  // Doubling: W(2t) = W(t) + int_t^{2t} = W(t) + e^{A t} W(t) e^{A^T t}; Phi(2t) = Phi(t)^2.
  for (int i = 0; i < k; ++i) {
    Eigen::MatrixXd Wn = W + Phi * W * Phi.transpose();
    W = 0.5 * (Wn + Wn.transpose());
    Phi = (Phi * Phi).eval();
  }
  out.Phi = std::move(Phi);
  out.W = std::move(W);
  out.doublings = k;
  return out;
}

Eigen::MatrixXd discrete_noise_covariance(const Eigen::MatrixXd& A, const Eigen::MatrixXd& Qc,
                                          double dt) {
  require(std::isfinite(dt) && dt > 0.0, "discrete_noise_covariance: dt must be finite and > 0");
  return van_loan(A, Qc, dt).W;
}

DiscreteModel discretize(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                         const Eigen::MatrixXd& Qc, double dt) {
  ZohResult z = zoh(A, B, dt);
  return DiscreteModel{std::move(z.Ad), std::move(z.Bd), discrete_noise_covariance(A, Qc, dt)};
}

}  // namespace moto::linear
