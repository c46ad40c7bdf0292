// Exact discretization of continuous LTI models for the sampled observer (docs/model.md sec. 12):
// zero-order hold for (A, B) and Van Loan's block exponential for the noise covariance.
// Dense, dynamic-size Eigen; intended for systems up to ~20 states. Algorithms and accuracy:
// docs/linear_algebra.md, section "Discretization".
#pragma once

#include <Eigen/Dense>

namespace moto::linear {

/// Zero-order-hold discretization x_{k+1} = Ad x_k + Bd u_k.
struct ZohResult {
  Eigen::MatrixXd Ad;  ///< n x n, e^{A dt} (dimensionless)
  Eigen::MatrixXd Bd;  ///< n x m, int_0^dt e^{A s} ds B (units of B times seconds)
};

/// Exact ZOH: [Ad Bd; 0 I] = expm([A B; 0 0] dt) (Van Loan 1978, sec. 2; Franklin, Powell &
/// Workman, "Digital Control of Dynamic Systems", 3rd ed., sec. 4.3).
/// A: n x n [1/s], B: n x m [state unit / (input unit s)], dt > 0 [s].
/// Throws std::invalid_argument on shape mismatch, non-finite input or dt <= 0.
ZohResult zoh(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, double dt);

/// Van Loan integral W(T) = int_0^T e^{A s} Qc e^{A^T s} ds together with Phi = e^{A T}.
struct VanLoanResult {
  Eigen::MatrixXd Phi;  ///< n x n, e^{A T}
  Eigen::MatrixXd W;    ///< n x n, symmetric, the integral (units of Qc times seconds)
  int doublings = 0;    ///< number of doubling steps W(2h) = W(h) + Phi(h) W(h) Phi(h)^T used
};

/// Van Loan's block exponential (C. F. Van Loan, "Computing integrals involving the matrix
/// exponential", IEEE TAC 23(3), 1978, thm. 1): expm([-A Qc; 0 A^T] h) = [*, F12; 0, F22],
/// W(h) = F22^T F12. It is evaluated on a short step h = T / 2^k with ||A||_1 h <= 1 (so that the
/// e^{-A h} block cannot overflow or amplify rounding for stiff A), then doubled k times with
/// W(2h) = W(h) + Phi(h) W(h) Phi(h)^T, Phi(2h) = Phi(h)^2 (a sum of PSD terms: no cancellation).
/// A: n x n [1/s], Qc: n x n symmetric, T >= 0 [s]. Qc is symmetrized before use.
VanLoanResult van_loan(const Eigen::MatrixXd& A, const Eigen::MatrixXd& Qc, double T);

/// Discrete process-noise covariance of x_{k+1} = Ad x_k + w_k for continuous white noise of
/// spectral density Qc (state units^2 / s; Qc = G Qw G^T for noise input matrix G):
/// Qd = int_0^dt e^{A s} Qc e^{A^T s} ds (state units^2). Same algorithm as van_loan().
Eigen::MatrixXd discrete_noise_covariance(const Eigen::MatrixXd& A, const Eigen::MatrixXd& Qc,
                                          double dt);

/// ZOH model plus process noise, all at sample time dt.
struct DiscreteModel {
  Eigen::MatrixXd Ad;  ///< n x n
  Eigen::MatrixXd Bd;  ///< n x m
  Eigen::MatrixXd Qd;  ///< n x n, symmetric PSD
};

/// zoh(A, B, dt) and discrete_noise_covariance(A, Qc, dt) in one call.
DiscreteModel discretize(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                         const Eigen::MatrixXd& Qc, double dt);

}  // namespace moto::linear
