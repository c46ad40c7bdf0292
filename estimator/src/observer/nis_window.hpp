// The windowed normalised innovation squared's ring and bounds (docs/observer.md sec. 10.9 and
// sec. 11.2): E_k = sum of the last c = min(k + 1, N) values e_j against
// chi2_{1-alpha}(c m). One arithmetic for both of its users, the Kalman filters' health window
// (NisHealth, nis_health.cpp) and the time-varying augmented observer's noise adaptation
// (augmented_tv_observer.cpp). Each keeps its own decision on E_k, which differ on a NaN on
// purpose: the health flag is !(E_k <= bound), so a NaN e flags (nis_health.hpp); the adaptation's
// alarm is E_k > bound, so a NaN e does not alarm and leaves s_k to its fall (augmented_tv_observer.hpp).
// Internal to moto_estimator.
#pragma once

#include <algorithm>

#include <Eigen/Core>

#include "moto/estimator/observer/augmented_tv_observer.hpp"  // chi_square_upper, kNisFalseAlarmZ

namespace moto::obs::detail {

/// bound(c - 1) = chi2_{1-alpha}(c m) [-], c = 1..N (Wilson-Hilferty, alpha = kNisFalseAlarm);
/// N >= 1 window samples, m >= 1 outputs.
inline Eigen::VectorXd nis_bounds(int N, int m) {
  Eigen::VectorXd bound(N);
  for (int c = 1; c <= N; ++c) bound(c - 1) = chi_square_upper(static_cast<double>(c) * m, kNisFalseAlarmZ);
  return bound;
}

/// Puts e [-] into the ring buf (N = buf.size() >= 1 slots) at head, advances head (mod N) and the
/// count of values held (<= N); returns E = their sum [-]. The ring fills from slot 0, so the held
/// values are its first `count` slots until it is full.
inline double nis_ring_push(Eigen::VectorXd& buf, int& head, int& count, double e) {
  const int N = static_cast<int>(buf.size());
  buf(head) = e;
  head = (head + 1) % N;
  count = std::min(count + 1, N);
  return buf.head(count).sum();
}

}  // namespace moto::obs::detail
