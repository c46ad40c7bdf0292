#include "moto/bridge/estimation_run.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include <time.h>

#include "moto/estimator/observer/ekf.hpp"

namespace moto::bridge {

namespace {
/// CPU time of the calling thread [s] (the suite runs its jobs on parallel threads).
double thread_cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}
}  // namespace

EstimationResult run_estimation(const runs::RunRecord& rec, const std::vector<Eigen::VectorXd>& y_clean,
                                obs::Observer& obs, SensorNoise& noise, const State& X_hat_0,
                                double final_window, const State& scales) {
  const std::size_t n = rec.samples.size();
  if (n < 2) throw std::invalid_argument("run_estimation: the run record has fewer than 2 samples");
  if (y_clean.size() != n)
    throw std::invalid_argument("run_estimation: " + std::to_string(y_clean.size()) + " measurements for " +
                                std::to_string(n) + " samples");
  EstimationResult r;
  r.final_window = final_window;
  r.t.resize(n);
  r.X_hat.resize(n);
  std::vector<obs::SensorSample> stream(n);  // built first: the timed loop below holds only the observer
  for (std::size_t k = 0; k < n; ++k) {
    const runs::Sample& smp = rec.samples[k];
    stream[k] = {smp.t, smp.u, noise.apply(y_clean[k])};  // y_k read at t_k with u_k (sample.hpp)
    r.t[k] = smp.t;
  }
  obs.reset(X_hat_0);
  const bool has_P = obs.covariance() != nullptr;
  std::vector<Eigen::MatrixXd> P(has_P ? n : 0);  // P_{k|k}, for the NEES after the timed loop
  const double cpu0 = thread_cpu_seconds();
  for (std::size_t k = 0; k < n; ++k) {
    r.X_hat[k] = obs.update(stream[k]);
    if (has_P) P[k] = *obs.covariance();
  }
  r.cpu_per_update = (thread_cpu_seconds() - cpu0) / static_cast<double>(n);
  r.y.resize(n);
  for (std::size_t k = 0; k < n; ++k) r.y[k] = std::move(stream[k].y);
  for (std::size_t k = 0; k < P.size(); ++k) r.nees.push_back(obs::nees(r.X_hat[k], rec.samples[k].X(), P[k]));
  std::vector<double> truth(n), est(n);
  for (int i = 0; i < ix::n; ++i) {
    for (std::size_t k = 0; k < n; ++k) {
      truth[k] = rec.samples[k].Z(i);
      est[k] = r.X_hat[k](i);
    }
    r.metrics[i] = error_metrics(r.t, truth, est, final_window, scales(i));
  }
  // Window means of estimate and truth (their difference is metrics[i].static_error).
  const double t_win = r.t.back() - final_window;
  long m = 0;
  for (std::size_t k = 0; k < n; ++k)
    if (r.t[k] >= t_win - 1e-12 * std::max(1.0, std::abs(t_win))) {
      r.static_estimate += r.X_hat[k];
      r.static_truth += rec.samples[k].X();
      ++m;
    }
  r.static_estimate /= static_cast<double>(m);
  r.static_truth /= static_cast<double>(m);
  return r;
}

}  // namespace moto::bridge
