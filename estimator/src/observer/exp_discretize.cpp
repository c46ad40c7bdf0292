// Fixed-size Phi, Gamma, Qd of one sample (exp_discretize.hpp; docs/observer.md sec. 10.6).
#include "exp_discretize.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace moto::obs::detail {

namespace {

/// C = A B (14 x 14, column-major) with one column of C held in registers over the inner sum: the
/// compiler vectorises the 14-row loop; ~25 % less CPU time than Eigen's lazyProduct at this size
/// (measured 0.38 vs 0.49 us with SSE2). On x86-64 with GCC a second clone for AVX2 (4 doubles
/// per register, selected at load time by the CPU) halves the instruction count; it has no FMA
/// (target "avx2" alone does not enable contraction), so every product and sum is the same
/// IEEE operation in the same order: both clones give bitwise the same C.
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && defined(__linux__)
__attribute__((target_clones("avx2", "default")))
#endif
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

constexpr int kMaxPsBlock = 6;  ///< s <= 6 for N <= 30 (s ~ sqrt(N))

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

/// Paterson-Stockmeyer block size s for a polynomial of degree N in a matrix X: s - 1 products for
/// X^2..X^s and floor(N / s) for Horner in X^s; the s of least total (Paterson and Stockmeyer 1973).
struct PsPlan {
  int s = 1, products = 0;
};
PsPlan plan_ps(int N) {
  PsPlan best{1, N};
  for (int s = 2; s <= std::min(N, kMaxPsBlock); ++s)
    if (s - 1 + N / s < best.products) best = {s, s - 1 + N / s};
  return best;
}

/// E = sum_{j<=N} X^j / (j+1)! by Paterson-Stockmeyer: E = P_Q + ... with P_q = sum_{r<s} c_{qs+r} X^r,
/// Horner in X^s from q = Q = floor(N / s) down (c_j = 1 / (j+1)!, terms past N left out).
Mat14 exp_series_E(const Mat14& X, int N) {
  const PsPlan ps = plan_ps(N);
  const int s = ps.s, Q = N / s;
  Mat14 pw[kMaxPsBlock + 1];  // X^0 .. X^s
  pw[0].setIdentity();
  pw[1] = X;
  for (int r = 2; r <= s; ++r) mul(X, pw[r - 1], pw[r]);
  double c[31];  // c_j = 1 / (j+1)!, j <= N <= 30
  c[0] = 1.0;
  for (int j = 1; j <= N; ++j) c[j] = c[j - 1] / (j + 1);
  const auto block = [&](int q) {  // P_q
    Mat14 P = Mat14::Zero();
    for (int r = 0; r < s && q * s + r <= N; ++r) P += c[q * s + r] * pw[r];
    return P;
  };
  Mat14 E = block(Q), T;
  for (int q = Q - 1; q >= 0; --q) {
    mul(E, pw[s], T);
    E = T + block(q);
  }
  return E;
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
    const int cost = plan_ps(p.N_E).products + p.N_W + 1 + per_doubling * k;
    if (best_cost < 0 || cost < best_cost) best = p, best_cost = cost;
  }
  return best;
}
}  // namespace

void exp_discretize(const Mat14& A, const Mat14& Q, double dt, const Vec14* c, bool want_phi, ExpDiscretization& out) {
  Mat14 B = A;
  const Vec14 d = balance(B);  // B = D^-1 A D
  const Vec14 dinv = d.cwiseInverse();
  const Mat14 Qb = dinv.asDiagonal() * (0.5 * (Q + Q.transpose())) * dinv.asDiagonal();  // D^-1 Q D^-T

  // Short step h = dt / 2^k; the W series is one in L, ||L||_1 <= 2 ||B||_1.
  const SeriesPlan plan = plan_series(norm1(B) * dt, c != nullptr ? 3 : 4);
  const double h = std::ldexp(dt, -plan.k);  // exact division by 2^k
  const Mat14 Bh = B * h;
  const Mat14 I = Mat14::Identity();

  // E = sum_{j<=N} (B h)^j / (j+1)!, Paterson-Stockmeyer (5 products instead of 10 at N = 10).
  const Mat14 E = exp_series_E(Bh, plan.N_E);
  Mat14 T, Phi;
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
    if (!want_phi && j + 1 == plan.k) break;  // Phi(dt) itself is not asked for (header)
    mul(Phi, Phi, T);
    Phi = T;
  }

  if (want_phi)
    out.Phi = d.asDiagonal() * Phi * dinv.asDiagonal();
  else
    out.Phi.setConstant(std::numeric_limits<double>::quiet_NaN());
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
