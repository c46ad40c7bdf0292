// Kept-state blocks of the augmented design (docs/observer.md sec. 11, 11.1): the decoupled states
// (observability.decoupled, psi in `body`) are removed from the DARE and from the time-varying
// recursion; these helpers take the kept rows and columns out of n-state matrices and put r-state
// results back. Internal to moto_estimator (augmented_design.cpp, augmented_tv_observer.cpp).
#pragma once

#include <algorithm>
#include <vector>

#include <Eigen/Core>

namespace moto::obs::detail {

/// Indices 0..n-1 not in `removed`, ascending (r = n - removed entries).
inline std::vector<Eigen::Index> kept_indices(Eigen::Index n, const std::vector<int>& removed) {
  std::vector<Eigen::Index> kept;
  for (Eigen::Index i = 0; i < n; ++i)
    if (std::find(removed.begin(), removed.end(), static_cast<int>(i)) == removed.end()) kept.push_back(i);
  return kept;
}

/// M(kept, kept): r x r of an n x n M.
inline Eigen::MatrixXd kept_block(const Eigen::MatrixXd& M, const std::vector<Eigen::Index>& kept) {
  const Eigen::Index r = static_cast<Eigen::Index>(kept.size());
  Eigen::MatrixXd S(r, r);
  for (Eigen::Index i = 0; i < r; ++i)
    for (Eigen::Index j = 0; j < r; ++j) S(i, j) = M(kept[static_cast<std::size_t>(i)], kept[static_cast<std::size_t>(j)]);
  return S;
}

/// M(:, kept): rows x r of a rows x n M.
inline Eigen::MatrixXd kept_columns(const Eigen::MatrixXd& M, const std::vector<Eigen::Index>& kept) {
  Eigen::MatrixXd S(M.rows(), static_cast<Eigen::Index>(kept.size()));
  for (std::size_t j = 0; j < kept.size(); ++j) S.col(static_cast<Eigen::Index>(j)) = M.col(kept[j]);
  return S;
}

/// S (r x r on the kept states) expanded to n x n, zero rows and columns on the removed states.
inline Eigen::MatrixXd expand_kept(const Eigen::MatrixXd& S, const std::vector<Eigen::Index>& kept, Eigen::Index n) {
  Eigen::MatrixXd F = Eigen::MatrixXd::Zero(n, n);
  for (std::size_t i = 0; i < kept.size(); ++i)
    for (std::size_t j = 0; j < kept.size(); ++j) F(kept[i], kept[j]) = S(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j));
  return F;
}

}  // namespace moto::obs::detail
