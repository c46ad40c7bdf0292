// docs/observer.md sec. 11.10: the linear static response of the time-varying augmented filter.
#include "moto/estimator/observer/tv_static_response.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "moto/estimator/observer/augmented_tv_observer.hpp"

namespace moto::obs {

TimeVaryingGains time_varying_gains(const AugmentedDesign& d, const Eigen::MatrixXd& P0, int samples) {
  const int n = d.states(), m = static_cast<int>(d.model.C.rows());
  if (P0.rows() != n || P0.cols() != n) throw std::invalid_argument("time_varying_gains: P0 must be n x n");
  if (samples < 1) throw std::invalid_argument("time_varying_gains: samples must be >= 1");
  TimeVaryingGains g;
  g.keep = kept_states(d);
  const int r = static_cast<int>(g.keep.size());
  g.A.resize(r, r);
  g.C.resize(m, r);
  for (int i = 0; i < r; ++i) {
    for (int j = 0; j < r; ++j) g.A(i, j) = d.Ad(g.keep[i], g.keep[j]);
    g.C.col(i) = d.model.C.col(g.keep[i]);
  }
  // K_k from the runtime's own recursion (one implementation, docs/observer.md sec. 11.1): the observer on
  // d alone (no schedule to interpolate) with s_k = 1 (no [adaptation]: the covariance recursion then does
  // not depend on the data), from P0, fed the operating point's samples.
  AugmentedDesign fixed = d;
  fixed.augmentation.adaptation = NoiseAdaptation{};
  AugmentedTimeVaryingObserver ob({fixed});
  ob.set_prior(P0);
  SensorSample s;
  s.u = d.base.u_star;
  s.y = d.base.y_star;
  Eigen::MatrixXd K(r, m);  // r x m: kept rows of the observer's K_k
  for (int k = 0; k < samples; ++k) {  // sample 0: the prior (K_0)
    s.t = k * d.dt;
    ob.update(s);
    for (int i = 0; i < r; ++i) K.row(i) = ob.gain().row(g.keep[static_cast<std::size_t>(i)]);
    g.K.push_back(K);
  }
  return g;
}

Eigen::VectorXd time_varying_window_error(const AugmentedDesign& d, const TimeVaryingGains& g, const Eigen::VectorXd& e_prior,
                                          const Eigen::VectorXd& o, const std::vector<Eigen::VectorXd>& noise, double window) {
  const int n = d.states(), m = static_cast<int>(g.C.rows()), r = static_cast<int>(g.keep.size());
  const int N = static_cast<int>(g.K.size());
  if (e_prior.size() != n || o.size() != m || (!noise.empty() && static_cast<int>(noise.size()) != N))
    throw std::invalid_argument("time_varying_window_error: e_prior n, o m entries, noise empty or one per sample");
  Eigen::VectorXd e(r);  // r [state units]
  for (int i = 0; i < r; ++i) e(i) = e_prior(g.keep[i]);
  Eigen::VectorXd sum = Eigen::VectorXd::Zero(r);
  int count = 0;
  const double t_end = (N - 1) * d.dt, t_win = t_end - window;
  for (int k = 0; k < N; ++k) {
    if (k > 0) e = g.A * e;
    Eigen::VectorXd y = o;  // m: the innovation's input, o + v_k
    if (!noise.empty()) {
      if (noise[static_cast<std::size_t>(k)].size() != m) throw std::invalid_argument("time_varying_window_error: noise sample size");
      y += noise[static_cast<std::size_t>(k)];
    }
    e += g.K[static_cast<std::size_t>(k)] * (y - g.C * e);
    if (k * d.dt >= t_win - 1e-12 * std::max(1.0, std::abs(t_win))) {  // as bridge::error_metrics
      sum += e;
      ++count;
    }
  }
  Eigen::VectorXd out = Eigen::VectorXd::Zero(n);
  for (int i = 0; i < r; ++i) out(g.keep[i]) = sum(i) / count;
  return out;
}

}  // namespace moto::obs
