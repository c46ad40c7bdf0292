// Small dynamic-size products of the Kalman filters (small_product.hpp).
#include "small_product.hpp"

#include <cstring>
#include <stdexcept>

namespace moto::obs::detail {

namespace {
#if defined(__GNUC__)
/// Four doubles as one value (GCC vector extension): one AVX register in the AVX2 clone, two SSE2
/// registers otherwise. Explicit, because the auto-vectoriser otherwise vectorises over l (with
/// shuffles) instead of over the rows.
typedef double V4 __attribute__((vector_size(32)));
inline V4 load4(const double* p) {
  V4 v;
  std::memcpy(&v, p, sizeof v);  // unaligned load
  return v;
}
inline void store4(double* p, V4 v) { std::memcpy(p, &v, sizeof v); }
#endif

/// Rows i..i+3 of column j of C: acc = C(i.., j) (accumulate) or 0, then acc += A(i.., l) B(l, j)
/// for l = 0..k-1 in order, in registers (a: A's storage, r its rows; bj: column j of B).
inline void rows4(const double* a, const double* bj, double* cj, Eigen::Index r, Eigen::Index k, Eigen::Index i,
                  bool accumulate) {
#if defined(__GNUC__)
  V4 acc = accumulate ? load4(cj + i) : V4{0.0, 0.0, 0.0, 0.0};
  for (Eigen::Index l = 0; l < k; ++l) acc += load4(a + l * r + i) * bj[l];
  store4(cj + i, acc);
#else
  for (int q = 0; q < 4; ++q) {
    double acc = accumulate ? cj[i + q] : 0.0;
    for (Eigen::Index l = 0; l < k; ++l) acc += a[l * r + i + q] * bj[l];
    cj[i + q] = acc;
  }
#endif
}
/// C (+)= A B for A with a compile-time row count R (the 14 states, or 8 / 4 outputs): a column of
/// C held in R registers over the inner sum, as exp_discretize.cpp's mul; same sums in the same
/// order as the generic path.
template <int R>
void fixed_rows(const double* a, const double* b, double* c, Eigen::Index k, Eigen::Index cols, bool accumulate) {
  for (Eigen::Index j = 0; j < cols; ++j) {
    double acc[R];
    for (int i = 0; i < R; ++i) acc[i] = accumulate ? c[j * R + i] : 0.0;
    for (Eigen::Index l = 0; l < k; ++l) {
      const double bl = b[j * k + l];
      for (int i = 0; i < R; ++i) acc[i] += a[l * R + i] * bl;
    }
    for (int i = 0; i < R; ++i) c[j * R + i] = acc[i];
  }
}
/// Row i of column j of C, as rows4.
inline void row1(const double* a, const double* bj, double* cj, Eigen::Index r, Eigen::Index k, Eigen::Index i,
                 bool accumulate) {
  double acc = accumulate ? cj[i] : 0.0;
  for (Eigen::Index l = 0; l < k; ++l) acc += a[l * r + i] * bj[l];
  cj[i] = acc;
}
}  // namespace

// The AVX2 clone (GCC on x86-64 Linux, chosen at load time by the CPU) runs 4 doubles per
// instruction; "avx2" alone does not enable FMA, so both clones give bitwise the same C
// (exp_discretize.cpp, mul).
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && defined(__linux__)
__attribute__((target_clones("avx2", "default")))
#endif
void multiply(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, Eigen::MatrixXd& C, bool accumulate) {
  const Eigen::Index r = A.rows(), k = A.cols(), c = B.cols();
  if (B.rows() != k || (accumulate && (C.rows() != r || C.cols() != c)))
    throw std::invalid_argument("detail::multiply: inner or result sizes do not match");
  if (!accumulate) C.resize(r, c);
  switch (r) {  // the filters' sizes: n = 14, m = 8 (IMU set) or 4 (paper set)
    case 14: return fixed_rows<14>(A.data(), B.data(), C.data(), k, c, accumulate);
    case 8: return fixed_rows<8>(A.data(), B.data(), C.data(), k, c, accumulate);
    case 4: return fixed_rows<4>(A.data(), B.data(), C.data(), k, c, accumulate);
    default: break;
  }
  for (Eigen::Index j = 0; j < c; ++j) {  // C(:, j) (+)= sum_l A(:, l) B(l, j), column-major throughout
    const double* bj = B.data() + j * k;
    double* cj = C.data() + j * r;
    Eigen::Index i = 0;
    for (; i + 4 <= r; i += 4) rows4(A.data(), bj, cj, r, k, i, accumulate);
    for (; i < r; ++i) row1(A.data(), bj, cj, r, k, i, accumulate);
  }
}

}  // namespace moto::obs::detail
