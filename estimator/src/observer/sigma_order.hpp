// The order in which the Jourdain models' sigma-point passes (kalman_model.cpp,
// kalman_augmented_model.cpp) evaluate the columns of X: each column's image depends on that column
// alone, so the order changes no result; it decides what h on one HWorkspace can keep
// (dynamics/h_workspace.hpp). For the square-root UKF's points (ukf.hpp: column 0 the mean x,
// columns 1 + j and 1 + n + j the pair x +- gamma S_j, S lower triangular) the pair of column j
// differs from x only in the states j..n-1, so going from the last column of S to the first, the
// centre and the pairs j >= 3 share x's coordinates (psi, phi, delta) and the centre and the pairs
// j >= 10 also x's speeds: run consecutively, their configuration and speeds stages are computed
// once (docs/model.md sec. 15.5). Private to the Kalman models.
#pragma once

#include <Eigen/Core>

namespace moto::obs::detail {

/// The column evaluated at position i (0 <= i < N) of a pass over N columns of n-state sigma points:
/// for N = 2 n + 1, 0 first, then 1 + j and 1 + n + j for j = n - 1 down to 0; any other N in order.
inline Eigen::Index sigma_column(Eigen::Index i, Eigen::Index n, Eigen::Index N) {
  if (N != 2 * n + 1 || i == 0) return i;
  const Eigen::Index j = n - 1 - (i - 1) / 2;  // S's column of the pair at position i
  return (i - 1) % 2 == 0 ? 1 + j : 1 + n + j;
}

}  // namespace moto::obs::detail
