// Fixed-size Phi, Gamma, Qd of one sample (exp_discretize.hpp; docs/observer.md sec. 10.6).
#include "exp_discretize.hpp"

#include <cmath>

namespace moto::obs::detail {

namespace {

/// C = A B (14 x 14, column-major) with one column of C held in registers over the inner sum: the
/// compiler vectorises the 14-row loop; ~25 % less CPU time than Eigen's lazyProduct at this size
/// (measured 0.38 vs 0.49 us with SSE2).
void mul(const Mat14& A, const Mat14& B, Mat14& C) {
  for (int j = 0; j < ix::n; ++j) {
    double acc[ix::n] = {};
    for (int k = 0; k < ix::n; ++k) {
      const double b = B(k, j);
      for (int i = 0; i < ix::n; ++i) acc[i] += A(i, k) * b;
    }
    for (int i = 0; i < ix::n; ++i) C(i, j) = acc[i];
  }
}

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

/// Smallest order N with theta^{N+1} / (N+1)! e^theta 2^k <= tol (N <= 30).
int series_order(double theta, int k, double tol) {
  double term = theta;
  const double bound = std::exp(theta) * std::ldexp(1.0, k);
  int N = 0;
  while (N < 30 && term * bound > tol) {
    ++N;
    term *= theta / (N + 1);  // theta^{N+1} / (N+1)!
  }
  return N;
}

/// The doublings k and orders (N_E for theta, N_W for 2 theta) of least cost N_E + N_W + 1 + c k
/// products for theta_dt = ||B dt||_1, c = 3 (+1 with the Gamma matrix): the cost is flat near its
/// minimum (32 products for theta_dt = 7.4, the Jourdain Jacobian at 80 km/h, at k = 5).
struct SeriesPlan {
  int k = 0, N_E = 0, N_W = 0;
};
SeriesPlan plan_series(double theta_dt, int per_doubling) {
  SeriesPlan best;
  int best_cost = -1;
  const int k0 = theta_dt > 1.0 ? static_cast<int>(std::ceil(std::log2(theta_dt))) : 0;  // theta <= 1
  for (int k = k0; k <= k0 + 4; ++k) {
    const double theta = std::ldexp(theta_dt, -k);
    const SeriesPlan p{k, series_order(theta, k, kExpSeriesTolerance), series_order(2.0 * theta, k, kNoiseSeriesTolerance)};
    const int cost = p.N_E + p.N_W + 1 + per_doubling * k;
    if (best_cost < 0 || cost < best_cost) best = p, best_cost = cost;
  }
  return best;
}
}  // namespace

void exp_discretize(const Mat14& A, const Mat14& Q, double dt, const Vec14* c, ExpDiscretization& out) {
  Mat14 B = A;
  const Vec14 d = balance(B);  // B = D^-1 A D
  const Vec14 dinv = d.cwiseInverse();
  const Mat14 Qb = dinv.asDiagonal() * (0.5 * (Q + Q.transpose())) * dinv.asDiagonal();  // D^-1 Q D^-T

  // Short step h = dt / 2^k; the W series is one in L, ||L||_1 <= 2 ||B||_1.
  const SeriesPlan plan = plan_series(norm1(B) * dt, c != nullptr ? 3 : 4);
  const double h = std::ldexp(dt, -plan.k);  // exact division by 2^k
  const Mat14 Bh = B * h;
  const Mat14 I = Mat14::Identity();

  // E = sum_{j<=N} (B h)^j / (j+1)! = I + Bh/2 (I + Bh/3 (... (I + Bh/(N+1)))): Horner.
  Mat14 E = I, T;
  for (int i = plan.N_E + 1; i >= 2; --i) {
    mul(Bh, E, T);
    E = I + T / i;
  }
  Mat14 Phi;
  mul(Bh, E, Phi);
  Phi += I;  // e^{B h} = I + B h E
  Mat14 Gamma = h * E;                 // int_0^h e^{B s} ds
  Vec14 g = Vec14::Zero();
  if (c != nullptr) g.noalias() = Gamma * dinv.cwiseProduct(*c);  // Gamma_b D^-1 c
  // W_h = h (Qb + h/2 L(Qb + h/3 L(... (Qb + h/(N+1) L(Qb))))), L(X) = B X + X B^T, X symmetric.
  Mat14 W = Qb;
  for (int i = plan.N_W + 1; i >= 2; --i) {
    mul(B, W, T);
    W = Qb + (h / i) * (T + T.transpose());
  }
  W *= h;

  // Doubling to dt (step 4 of the header); Gamma as a matrix only without c.
  Mat14 PW, PhiT;
  for (int j = 0; j < plan.k; ++j) {
    mul(Phi, W, PW);
    PhiT = Phi.transpose();
    mul(PW, PhiT, T);
    W += 0.5 * (T + T.transpose());
    if (c != nullptr) {
      g += Phi * g;  // matrix-vector: Eigen evaluates the product into a temporary first
    } else {
      mul(Phi, Gamma, T);
      Gamma += T;
    }
    mul(Phi, Phi, T);
    Phi = T;
  }

  out.Phi = d.asDiagonal() * Phi * dinv.asDiagonal();
  if (c != nullptr) {
    out.Gamma_c = d.cwiseProduct(g);
  } else {
    out.Gamma = d.asDiagonal() * Gamma * dinv.asDiagonal();
    out.Gamma_c.setZero();
  }
  out.Qd = d.asDiagonal() * W * d.asDiagonal();
  out.squarings = plan.k;
  out.terms = plan.N_W;
}

}  // namespace moto::obs::detail
