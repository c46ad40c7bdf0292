// Fixed-size Phi, Gamma, Qd of one sample (exp_discretize.hpp; docs/observer.md sec. 10.6).
#include "exp_discretize.hpp"

#include <cmath>

namespace moto::obs::detail {

namespace {
using Vec14 = Eigen::Matrix<double, ix::n, 1>;

/// 1-norm (largest absolute column sum) of a 14 x 14 matrix.
double norm1(const Mat14& M) { return M.cwiseAbs().colwise().sum().maxCoeff(); }

/// Radix-2 balancing in place: M <- D^-1 M D, returns d = diag(D) (powers of two, so exact).
/// LAPACK dgebal's scaling loop (Parlett and Reinsch 1969), 1-norms without the diagonal.
Vec14 balance(Mat14& M) {
  Vec14 d = Vec14::Ones();
  for (int sweep = 0; sweep < 32; ++sweep) {  // converges in a handful of sweeps; 32 bounds it
    bool converged = true;
    for (int i = 0; i < ix::n; ++i) {
      double c = M.col(i).cwiseAbs().sum() - std::abs(M(i, i));
      double r = M.row(i).cwiseAbs().sum() - std::abs(M(i, i));
      if (c == 0.0 || r == 0.0) continue;
      const double s = c + r;
      double f = 1.0;
      while (c < 0.5 * r) c *= 2.0, r *= 0.5, f *= 2.0;
      while (c >= 2.0 * r) c *= 0.5, r *= 2.0, f *= 0.5;
      if (c + r >= 0.95 * s) continue;  // not worth a change (dgebal's factor 0.95)
      converged = false;
      d(i) *= f;
      M.col(i) *= f;
      M.row(i) /= f;
    }
    if (converged) break;
  }
  return d;
}

/// Largest ||B h||_1 on the short step: 0.25 balances the doublings (4 products each) against the
/// series orders (measured: 43 products at 80 km/h against 45 at 0.5 and 0.125).
constexpr double kThetaMax = 0.25;

/// Smallest order N with theta^{N+1} / (N+1)! e^theta 2^k <= kExpSeriesTolerance (N <= 30).
int series_order(double theta, int k) {
  double term = theta, bound = std::exp(theta) * std::ldexp(1.0, k);
  int N = 0;
  while (N < 30 && term * bound > kExpSeriesTolerance) {
    ++N;
    term *= theta / (N + 1);  // theta^{N+1} / (N+1)!
  }
  return N;
}
}  // namespace

void exp_discretize(const Mat14& A, const Mat14& Q, double dt, ExpDiscretization& out) {
  Mat14 B = A;
  const Vec14 d = balance(B);  // B = D^-1 A D
  const Vec14 dinv = d.cwiseInverse();
  const Mat14 Qb = dinv.asDiagonal() * (0.5 * (Q + Q.transpose())) * dinv.asDiagonal();  // D^-1 Q D^-T

  // Short step: theta = ||B h||_1 <= kThetaMax; the W series is one in L, ||L||_1 <= 2 ||B||_1.
  const double theta_dt = norm1(B) * dt;
  const int k = theta_dt > kThetaMax ? static_cast<int>(std::ceil(std::log2(theta_dt / kThetaMax))) : 0;
  const double h = std::ldexp(dt, -k);  // exact division by 2^k
  const double theta = std::ldexp(theta_dt, -k);
  const int N_E = series_order(theta, k), N_W = series_order(2.0 * theta, k);
  const Mat14 Bh = B * h;
  const Mat14 I = Mat14::Identity();

  // E = sum_{j<=N} (B h)^j / (j+1)! = I + Bh/2 (I + Bh/3 (... (I + Bh/(N+1)))): Horner.
  Mat14 E = I, T;
  for (int i = N_E + 1; i >= 2; --i) {
    T.noalias() = Bh.lazyProduct(E);
    E = I + T / i;
  }
  Mat14 Gamma = h * E;  // int_0^h e^{B s} ds
  Mat14 Phi = I;
  Phi.noalias() += Bh.lazyProduct(E);  // e^{B h} = I + B h E
  // W_h = h (Qb + h/2 L(Qb + h/3 L(... (Qb + h/(N+1) L(Qb))))), L(X) = B X + X B^T, X symmetric.
  Mat14 W = Qb;
  for (int i = N_W + 1; i >= 2; --i) {
    T.noalias() = B.lazyProduct(W);
    W = Qb + (h / i) * (T + T.transpose());
  }
  W *= h;

  // Doubling to dt (step 4 of the header).
  Mat14 PW;
  for (int j = 0; j < k; ++j) {
    PW.noalias() = Phi.lazyProduct(W);
    T.noalias() = PW.lazyProduct(Phi.transpose());
    W += 0.5 * (T + T.transpose());
    T.noalias() = Phi.lazyProduct(Gamma);
    Gamma += T;
    T.noalias() = Phi.lazyProduct(Phi);
    Phi = T;
  }

  out.Phi = d.asDiagonal() * Phi * dinv.asDiagonal();
  out.Gamma = d.asDiagonal() * Gamma * dinv.asDiagonal();
  out.Qd = d.asDiagonal() * W * d.asDiagonal();
  out.squarings = k;
  out.terms = N_W;
}

}  // namespace moto::obs::detail
