// Fixed-size (14 x 14) exact discretisation of a linearisation x' = A x + c over one sample dt:
// the transition Phi = e^{A dt}, the input integral Gamma = int_0^dt e^{A s} ds (so that the exact
// ZOH step of the linearisation is x + Gamma h(x)) and the Van Loan integral of a process-noise
// intensity Q, Qd = int_0^dt e^{A s} Q e^{A^T s} ds, from one short-step series and one doubling
// ladder, with no heap allocation. Private to the Kalman filters (kalman_model.cpp);
// docs/observer.md sec. 10.6.
#pragma once

#include <Eigen/Core>

#include "moto/estimator/state.hpp"

namespace moto::obs::detail {

using Mat14 = Eigen::Matrix<double, ix::n, ix::n>;
using Vec14 = Eigen::Matrix<double, ix::n, 1>;

/// Phi, Gamma, Qd of one sample and the work done.
struct ExpDiscretization {
  Mat14 Phi;       ///< e^{A dt} [-] (NaN when not asked for: exp_discretize's want_phi)
  Mat14 Gamma;     ///< int_0^dt e^{A s} ds [s] (only when no vector c is given)
  Vec14 Gamma_c;   ///< Gamma c for the given vector c (zero without it)
  Mat14 Qd;        ///< int_0^dt e^{A s} Q e^{A^T s} ds [units of Q times s], symmetric
  int squarings = 0;  ///< doublings k, dt = 2^k h
  int terms = 0;      ///< series order N of W on the short step h
};

/// Relative truncation bounds of the short-step series (in the balanced 1-norm): the Taylor
/// remainder theta^{N+1} / (N+1)! e^theta, times 2^k for the doublings, is kept below them.
/// Phi and Gamma (the mean and the covariance transition): 1e-12, three orders below the 1e-9
/// identities the filters are tested to. Qd: 1e-8, six orders below the resolution of any
/// consistency statistic (the NEES fraction is known to ~2.6 %, kalman_consistency_cases.hpp) and
/// of the process-noise intensity itself (a design weight of one or two digits); it saves two
/// products of 35.
constexpr double kExpSeriesTolerance = 1e-12;
constexpr double kNoiseSeriesTolerance = 1e-8;

/// A: 14 x 14 [1/s] finite, Q: 14 x 14 symmetric [state unit^2 / s], dt > 0 [s]. Algorithm:
///  1. radix-2 diagonal balancing B = D^-1 A D (LAPACK dgebal's scaling loop; exact in floating
///     point), which cuts ||A dt||_1 from ~1.6e4 to ~7 on the Jourdain Jacobian at 80 km/h;
///  2. h = dt / 2^k with theta = ||B h||_1 <= 1, the orders N the smallest with the bound above
///     (theta for E, 2 theta for W: ||L||_1 <= 2 ||B||_1), k of least total cost;
///  3. on h, E = sum_{j<=N} (B h)^j / (j+1)! by Paterson-Stockmeyer (s - 1 + floor(N / s) products,
///     s ~ sqrt(N); Gamma_h = h E, Phi_h = I + B h E) and the Horner form of
///     W_h = sum_{j<=N} h^{j+1} / (j+1)! L^j(Qb), L(X) = B X + X B^T, Qb = D^-1 Q D^-1 (the Taylor
///     series of the Van Loan integrand; Van Loan 1978 thm. 1 gives the same integral);
///  4. k doublings: W(2t) = W(t) + Phi(t) W(t) Phi(t)^T, Gamma(2t) = Gamma(t) + Phi(t) Gamma(t)
///     (on the vector Gamma c when c is given: the EKF needs only Gamma h(x)), Phi(2t) = Phi(t)^2
///     (sums of PSD terms for W: no cancellation);
///  5. back-scaling Phi = D Phi_b D^-1, Gamma = D Gamma_b D^-1, Qd = D W_b D.
/// PS(N_E) + N_W + 1 + 3 k products of 14 x 14 matrices with c (4 k without): 30 at 80 km/h (k = 5,
/// N_E = 10 in 5 products). The products run in an AVX2 clone where the CPU has it (exp_discretize.cpp).
/// c: optional 14-vector (units of x per s), null for the Gamma matrix. want_phi false (the sigma-point
/// prediction and the mean's step read Gamma and Qd only): the last doubling's Phi(t)^2, needed for Phi
/// alone, is not formed (one product fewer) and out.Phi is NaN; Gamma, Gamma c and Qd are the same bits.
void exp_discretize(const Mat14& A, const Mat14& Q, double dt, const Vec14* c, bool want_phi, ExpDiscretization& out);

}  // namespace moto::obs::detail
