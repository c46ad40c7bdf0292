// The states a mode or a Gramian direction is "made of" (docs/observer.md sec. 4): those whose share
// |v_i|^2 / |v|^2 of a (scaled) vector exceeds ObservabilityOptions::dominant_share. One rule for
// the base report (observability_report.cpp) and the augmented pair's (augmented_design.cpp).
// Internal to moto_estimator.
#pragma once

#include <algorithm>
#include <complex>
#include <utility>
#include <vector>

#include <Eigen/Core>

namespace moto::obs::detail {

/// Indices (entry i of v mapped to map[i]) whose share |v_i|^2 / |v|^2 exceeds `share`, descending
/// share. v: real or complex vector of the reduced pair's states (scaled); map: their full indices.
template <class V>
std::vector<int> dominant(const V& v, const std::vector<Eigen::Index>& map, double share) {
  const double total = v.squaredNorm();
  std::vector<std::pair<double, int>> s;
  for (Eigen::Index i = 0; i < v.size(); ++i) {
    const double sh = total > 0.0 ? std::norm(v(i)) / total : 0.0;
    if (sh > share) s.emplace_back(sh, static_cast<int>(map[static_cast<std::size_t>(i)]));
  }
  std::sort(s.begin(), s.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
  std::vector<int> out;
  for (const auto& e : s) out.push_back(e.second);
  return out;
}

}  // namespace moto::obs::detail
