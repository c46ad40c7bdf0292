// One observer over a danger run (danger_internal.hpp): the recorded samples with synthesized IMU
// noise fed one by one (the lockstep loop of moto/bridge/estimation_run.hpp), kept going when the
// filter fails at a tyre's saturation or after the fall (the estimate is then held).
#include <cmath>
#include <stdexcept>

#include <time.h>

#include "danger_internal.hpp"
#include "moto/estimator/observer/kalman_observer.hpp"

namespace moto::danger {

namespace {
/// CPU time of the calling thread [s] (the runs go on parallel threads).
double thread_cpu() {
  timespec c{};
  return clock_gettime(CLOCK_THREAD_CPUTIME_ID, &c) == 0 ? static_cast<double>(c.tv_sec) + 1e-9 * c.tv_nsec : 0.0;
}
}  // namespace

EstimatePass estimate_pass(const runs::RunRecord& rec, const std::vector<Eigen::VectorXd>& y_clean, obs::Observer& ob,
                           bridge::SensorNoise& noise, const State& X_hat_0) {
  const std::size_t n = rec.samples.size();
  if (y_clean.size() != n) throw std::invalid_argument("estimate_pass: measurements and samples differ in number");
  EstimatePass r;
  r.X_hat.resize(n);
  r.y.resize(n);
  const obs::NisHealth* health = obs::kalman_health(ob);  // Kalman observers only (nullptr otherwise)
  if (health) {
    r.nis.assign(n, 0.0);
    r.nis_window.assign(n, 0.0);
    r.nis_bound.assign(n, 0.0);
    r.unhealthy.assign(n, 0);
  }
  ob.reset(X_hat_0);
  State held = X_hat_0;
  const double cpu0 = thread_cpu();
  const double dt = n > 1 ? rec.samples[1].t - rec.samples[0].t : 0.0;  // [s] the sample grid
  for (std::size_t k = 0; k < n; ++k) {
    const runs::Sample& smp = rec.samples[k];
    r.y[k] = noise.apply(y_clean[k]);  // y_k read at t_k with u_k (sample.hpp); drawn even after a failure
    // The plant's fall end closes the record off the grid (a shorter last step, at the impact):
    // the discrete filters accept only their sample time, so that sample keeps the estimate held.
    const bool on_grid = k == 0 || std::abs(smp.t - rec.samples[k - 1].t - dt) <= 1e-6 * dt;
    if (r.t_failure < 0.0 && on_grid) {
      try {
        const State& X = ob.update(obs::SensorSample{smp.t, smp.u, r.y[k]});
        if (X.allFinite()) held = X;
        else r.t_failure = smp.t;
      } catch (const std::runtime_error& e) {  // a filter's factorization failed (ukf.cpp, ekf.cpp)
        r.t_failure = smp.t;
        r.failure = e.what();
      }
      if (r.t_failure >= 0.0 && r.failure.empty()) r.failure = "non-finite estimate";
      if (health && r.t_failure < 0.0) {
        r.nis[k] = health->nis();
        r.nis_window[k] = health->window_sum();
        r.nis_bound[k] = health->bound();
        r.unhealthy[k] = health->unhealthy() ? 1 : 0;
      }
    }
    r.X_hat[k] = held;
  }
  r.cpu_seconds = thread_cpu() - cpu0;
  return r;
}

}  // namespace moto::danger
