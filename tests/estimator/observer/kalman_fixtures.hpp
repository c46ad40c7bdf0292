// Shared fixtures of the Kalman-filter tests (ekf_test.cpp, ukf_test.cpp): a deterministic normal
// generator, a reference linear Kalman filter, the linear-Gaussian test plant, the chi-square band
// of the NEES and the Jourdain consistency run.
#pragma once

#include <boost/test/unit_test.hpp>

#include <Eigen/Cholesky>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <memory>
#include <random>
#include <vector>

#include "moto/estimator/observer/ekf.hpp"
#include "moto/estimator/observer/kalman_observer.hpp"
#include "moto/estimator/observer/ukf.hpp"
#include "moto/estimator/observer/observability_report.hpp"
#include "moto/estimator/units.hpp"
#include "moto/io/sensor_loader.hpp"
#include "vehicles.hpp"

namespace moto::test {

/// Standard normal samples: std::mt19937_64 with Box-Muller, as bridge/core/src/sensor_noise.cpp
/// (std::normal_distribution is implementation-defined, so its numbers differ across standard libraries).
class Normal {
 public:
  explicit Normal(std::uint64_t seed) : rng_(seed) {}
  double operator()() {
    if (have_spare_) {
      have_spare_ = false;
      return spare_;
    }
    const double u1 = (static_cast<double>(rng_() >> 11) + 1.0) * (1.0 / 9007199254740992.0);  // (0, 1]
    const double u2 = static_cast<double>(rng_() >> 11) * (1.0 / 9007199254740992.0);
    const double r = std::sqrt(-2.0 * std::log(u1));
    constexpr double kTwoPi = 6.283185307179586476925286766559;
    spare_ = r * std::sin(kTwoPi * u2);
    have_spare_ = true;
    return r * std::cos(kTwoPi * u2);
  }
  /// A sample of N(0, F F^T) for a factor F (n x n).
  Eigen::VectorXd draw(const Eigen::MatrixXd& F) {
    Eigen::VectorXd xi(F.cols());
    for (Eigen::Index i = 0; i < xi.size(); ++i) xi(i) = (*this)();
    return F * xi;
  }

 private:
  std::mt19937_64 rng_;
  bool have_spare_ = false;
  double spare_ = 0.0;
};

/// Lower Cholesky factor of a PD matrix.
inline Eigen::MatrixXd chol(const Eigen::MatrixXd& M) { return Eigen::MatrixXd(M.llt().matrixL()); }

/// The textbook discrete Kalman filter (covariance form, P = (I - K C) P^-), written out
/// independently of the filters under test; timing as ekf.hpp.
struct ReferenceKf {
  const obs::LinearKalmanModel& m;
  Eigen::MatrixXd C, D;
  Eigen::VectorXd x, u_prev;
  Eigen::MatrixXd P, P_prior, K;
  bool started = false;
  void step(const Eigen::VectorXd& u, const Eigen::VectorXd& y) {
    if (started) {
      x = m.propagate(x, u_prev);
      P_prior = m.Ad() * P * m.Ad().transpose() + m.Qd();
    } else {
      P_prior = P;
    }
    const Eigen::MatrixXd S = C * P_prior * C.transpose() + m.measurement_covariance();
    K = P_prior * C.transpose() * S.inverse();
    x = x + K * (y - C * x - D * u);
    P = (Eigen::MatrixXd::Identity(x.size(), x.size()) - K * C) * P_prior;
    u_prev = u;
    started = true;
  }
};

/// A small stable linear-Gaussian plant: 3 states (a damped oscillator -1 +- 2i 1/s driven by a
/// first-order lag -5 1/s), 1 input, 2 outputs with feed-through D != 0, sampled at 20 Hz.
inline obs::LinearKalmanModel small_linear_model() {
  Eigen::MatrixXd A(3, 3), B(3, 1), C(2, 3), D(2, 1);
  A << -1.0, 2.0, 0.0, -2.0, -1.0, 1.0, 0.0, 0.0, -5.0;
  B << 0.0, 0.0, 1.0;
  C << 1.0, 0.0, 0.0, 0.0, 1.0, 0.5;
  D << 0.0, 0.5;
  const Eigen::Vector3d q(0.1, 0.2, 0.3);
  const Eigen::Vector2d r(0.01, 0.02);
  return obs::LinearKalmanModel(A, B, C, D, q.asDiagonal(), r.asDiagonal(), 0.05);
}

/// Largest differences between a filter and ReferenceKf, both run on the same noisy samples of the
/// linear plant m (u_k = sin(0.7 k)), from x0 = 0 with P0.
struct LinearComparison {
  double x_rel = 0.0;  ///< max_k ||x_filter - x_ref|| / max(||x_ref||, 1e-300)
  double P_rel = 0.0;  ///< max_k ||P_filter - P_ref||_F / ||P_ref||_F (a posteriori)
  Eigen::MatrixXd P_prior, K;  ///< the filter's last P_{k|k-1} and K_k
};
template <class Filter>
LinearComparison compare_with_reference(const obs::LinearKalmanModel& m, const Eigen::MatrixXd& P0, int steps,
                                        std::uint64_t seed) {
  const auto model = std::make_shared<const obs::LinearKalmanModel>(m);
  const Eigen::Index n = m.states(), p = m.inputs();
  const obs::KalmanOutput out = m.output(Eigen::VectorXd::Zero(n), Eigen::VectorXd::Zero(p));
  Filter f(model, Eigen::VectorXd::Zero(n), P0);
  ReferenceKf ref{m, out.C, out.D, Eigen::VectorXd::Zero(n), Eigen::VectorXd(), P0, P0, Eigen::MatrixXd()};
  Normal rng(seed);
  Eigen::VectorXd x = rng.draw(chol(P0));
  const Eigen::MatrixXd sqrt_Qd = chol(m.Qd()), sqrt_Rd = chol(m.measurement_covariance());
  LinearComparison c;
  for (int k = 0; k < steps; ++k) {
    const Eigen::VectorXd u = Eigen::VectorXd::Constant(p, std::sin(0.7 * k));
    const Eigen::VectorXd y = m.measure(x, u) + rng.draw(sqrt_Rd);
    f.step(u, y);
    ref.step(u, y);
    c.x_rel = std::max(c.x_rel, (f.estimate() - ref.x).norm() / std::max(ref.x.norm(), 1e-300));
    c.P_rel = std::max(c.P_rel, (f.covariance() - ref.P).norm() / ref.P.norm());
    x = m.propagate(x, u) + rng.draw(sqrt_Qd);
  }
  c.P_prior = f.prior_covariance();
  c.K = f.gain();
  return c;
}

/// Two-sided 95 % band of the NEES: the library's (kalman_observer.hpp, Wilson-Hilferty;
/// k = 14: [5.609, 26.12] against the exact [5.629, 26.119]).
using obs::ChiSquareBand;
using obs::chi_square_band_95;

/// The IMU set (data/sensors/imu.toml) of the benchmarks and the consistency runs.
inline const SensorSet& imu_set() {
  static const SensorSet s = io::load_sensor_set(source_path("data/sensors/imu.toml"));
  return s;
}

/// Process intensity of the consistency runs: q_i = (0.1 N_i)^2 per second, N the nominal state
/// scale (observability_report.hpp): a random walk of a tenth of a typical excursion per sqrt(s),
/// small enough to keep the plant near straight running for 10 s, large enough to excite every state.
inline obs::DesignWeights consistency_weights() {
  obs::DesignWeights w;
  w.name = "consistency";
  const State N = obs::nominal_state_scale(gsxr1000());
  w.q = (0.1 * N).cwiseAbs2();
  return w;
}

/// Result of a consistency run.
struct ConsistencyResult {
  int samples = 0;
  int inside = 0;           ///< NEES inside the 95 % band
  double mean_nees = 0.0;
  double max_abs_phi = 0.0;  ///< [rad] of the plant
  double fraction() const { return static_cast<double>(inside) / samples; }
};

/// Steer torque [N m] of the manoeuvre: a doublet +2 N m on [1, 1.5) s, -2 N m on [1.5, 2) s.
inline double steer_doublet(double t) { return (t >= 1.0 && t < 1.5) ? 2.0 : (t >= 1.5 && t < 2.0) ? -2.0 : 0.0; }

/// The Jourdain model as plant at straight running (speed [m/s]), seeded: X_0 = X* + N(0, P0),
/// X_{k+1} = f(X_k, u_k) + w_k, w_k ~ N(0, Qd(X_k, u_k)) (the filter's own discrete model at the
/// true state), y_k = g(X_k, u_k) + v_k, v_k ~ N(0, Rd) (sigma = ND sqrt(f_s) with r_scale 1).
/// The filter starts at X* with P0. NEES of x_{k|k} on all 14 states at every sample.
/// on_sample(filter, X_true) is called after each update.
template <class Filter>
ConsistencyResult run_consistency(double speed, bool manoeuvre, double seconds, std::uint64_t seed,
                                  const std::function<void(const Filter&, const Eigen::VectorXd&)>& on_sample = {}) {
  const auto model = std::make_shared<const obs::JourdainKalmanModel>(gsxr1000(), ModelConfig{}, imu_set(),
                                                                      consistency_weights());
  const Equilibrium eq = straight_running_equilibrium(gsxr1000(), ModelConfig{}, speed);
  const State N = obs::nominal_state_scale(gsxr1000());
  const Eigen::MatrixXd P0 = (0.1 * N).cwiseAbs2().asDiagonal();  // a tenth of a nominal excursion
  Normal rng(seed);
  Eigen::VectorXd X = eq.X + rng.draw(chol(P0));
  const Eigen::MatrixXd sqrt_Rd = chol(model->measurement_covariance());
  Filter f(model, eq.X, P0);
  const ChiSquareBand band = chi_square_band_95(ix::n);
  ConsistencyResult r;
  const int steps = static_cast<int>(std::lround(seconds / model->dt()));
  for (int k = 0; k < steps; ++k) {
    Eigen::VectorXd u = eq.u;
    if (manoeuvre) u(iu::tau) = steer_doublet(k * model->dt());
    const Eigen::VectorXd y = model->measure(X, u) + rng.draw(sqrt_Rd);
    f.step(u, y);
    if (on_sample) on_sample(f, X);
    const double e = obs::nees(f.estimate(), X, f.covariance());
    r.inside += (e >= band.lo && e <= band.hi) ? 1 : 0;
    r.mean_nees += e;
    ++r.samples;
    r.max_abs_phi = std::max(r.max_abs_phi, std::abs(X(ix::phi)));
    X = model->flow(X, u) + rng.draw(obs::detail::psd_factor(model->process_covariance(X, u)));
  }
  r.mean_nees /= r.samples;
  return r;
}

}  // namespace moto::test
