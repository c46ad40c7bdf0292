// Filter health by the windowed normalised innovation squared (nis_health.hpp).
#include "moto/estimator/observer/nis_health.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "moto/estimator/observer/augmented_tv_observer.hpp"  // kMaxNisWindow
#include "nis_window.hpp"

namespace moto::obs {

NisHealth::NisHealth(int m, double dt, double window) : m_(m) {
  if (m < 1) throw std::invalid_argument("NisHealth: the filter must have at least one output");
  if (!(dt > 0.0) || !std::isfinite(dt)) throw std::invalid_argument("NisHealth: dt must be finite and > 0");
  if (!(window > 0.0) || !(window <= kMaxNisWindow))
    throw std::invalid_argument("NisHealth: the window must be > 0 and at most kMaxNisWindow s");
  const int N = std::max(1, static_cast<int>(std::lround(window / dt)));  // N = round(T_w / dt) (header)
  buf_ = Eigen::VectorXd::Zero(N);
  bound_ = detail::nis_bounds(N, m);
}

bool NisHealth::push(double e) {
  const int N = window();
  if (N == 0) throw std::logic_error("NisHealth::push on an empty health window");
  nis_ = e;
  sum_ = detail::nis_ring_push(buf_, head_, count_, e);
  unhealthy_ = !(sum_ <= bound_(count_ - 1));  // a NaN sum flags (header; the adaptation's alarm does not, nis_window.hpp)
  return unhealthy_;
}

void NisHealth::reset() {
  buf_.setZero();
  head_ = count_ = 0;
  nis_ = sum_ = 0.0;
  unhealthy_ = false;
}

}  // namespace moto::obs
