// The Kalman filters as runtime observers (kalman_observer.hpp; docs/observer.md sec. 5).
#include "moto/estimator/observer/kalman_observer.hpp"

#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

namespace moto::obs {

template <class Filter>
KalmanObserver<Filter>::KalmanObserver(Filter filter)
    : filter_(std::move(filter)), P0_(filter_.covariance()), dt_(filter_.model().dt()),
      outputs_(filter_.model().outputs()), health_(filter_.model().outputs(), filter_.model().dt()) {
  if (filter_.model().states() < ix::n || filter_.model().inputs() != iu::n)
    throw std::invalid_argument("Kalman observer: the model has " + std::to_string(filter_.model().states()) +
                                " states and " + std::to_string(filter_.model().inputs()) +
                                " inputs; a runtime observer needs 14 (plus augmentation states) and 4");
  d0_ = filter_.estimate().tail(filter_.model().states() - ix::n);
  X_hat_ = filter_.estimate().head(ix::n);
  P_ = P0_.topLeftCorner(ix::n, ix::n);
}

template <class Filter>
void KalmanObserver<Filter>::step(const SensorSample& s) {
  const Eigen::VectorXd u = s.u;
  const Eigen::VectorXd& x = filter_.step(u, s.y);  // prediction with the u_{k-1} the filter holds (k >= 1), update with y_k, u_k
  X_hat_ = x.head(ix::n);
  P_stale_ = true;  // formed from the filter when read (covariance())
  health_.push(filter_.nis());  // reads the innovation only (header)
}

template <class Filter>
const Eigen::MatrixXd* KalmanObserver<Filter>::covariance() const {
  if (P_stale_) {
    P_ = filter_.covariance().topLeftCorner(ix::n, ix::n);
    P_stale_ = false;
  }
  return &P_;
}

template <class Filter>
void KalmanObserver<Filter>::advance(const SensorSample&, const SensorSample& s, double dt) {
  if (!(std::abs(dt - dt_) <= kRelJitter * dt_))
    throw std::invalid_argument("Kalman observer update: t_k - t_{k-1} = " + std::to_string(dt) +
                                " s, the filter's sample time is " + std::to_string(dt_) + " s");
  step(s);
}

template <class Filter>
void KalmanObserver<Filter>::restart(const State& X_hat_0) {
  Eigen::VectorXd x0(P0_.rows());
  x0 << X_hat_0, d0_;
  filter_.reset(x0, P0_);  // no prediction before the next update
  health_.reset();
  X_hat_ = X_hat_0;
  P_ = P0_.topLeftCorner(ix::n, ix::n);
  P_stale_ = false;
}

template class KalmanObserver<ExtendedKalmanFilter>;
template class KalmanObserver<UnscentedKalmanFilter>;

const NisHealth* kalman_health(const Observer& ob) {
  if (const auto* e = dynamic_cast<const EkfObserver*>(&ob)) return &e->health();
  if (const auto* u = dynamic_cast<const UkfObserver*>(&ob)) return &u->health();
  return nullptr;
}

ChiSquareBand chi_square_band_95(int k) {
  if (k < 1) throw std::invalid_argument("chi_square_band_95: degrees of freedom must be >= 1");
  const double a = 2.0 / (9.0 * k), z = 1.959963984540054;  // Wilson-Hilferty (header)
  return {k * std::pow(1.0 - a - z * std::sqrt(a), 3), k * std::pow(1.0 - a + z * std::sqrt(a), 3)};
}

}  // namespace moto::obs
