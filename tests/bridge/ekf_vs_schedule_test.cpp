// On the `matched` Simbody plant (no model mismatch with the `corrected` profile), at the design
// speeds of scenarios/paper (straight_50kph, straight_80kph, straight_100kph), the EKF of the suite
// (data/weights/kalman.toml, prior P0 = diag(N^2), settings.cpp) has static errors no worse than the
// scheduled Luenberger observer of the suite (IMU schedule over the suite's grid, default.toml),
// both fed the same IMU stream (one seeded realisation for both): the suite's (noise and bias),
// the biases alone, the noise alone (the three cases below).
//
// Static error of state i: the mean of e_k = X_hat_k - X_k over the scenario's final window
// (bridge::run_estimation). "No worse", per state (psi left out: undetectable, open loop in both):
//   |s_EKF| <= |s_sched| + 3 sqrt(se_EKF^2 + se_sched^2),
// where se = std(e over the window) / sqrt(N_eff) is the standard error of that window mean, with
// N_eff = N (1 - rho) / (1 + rho) the effective sample count of an AR(1) sequence of lag-1
// autocorrelation rho (the filtered noise is strongly correlated from sample to sample). 3 se: a
// one-sided false alarm of 0.13 % per comparison, ~5 % over the 13 x 3 comparisons; taking the
// two errors as independent overstates se of their difference (the noise is shared), so the
// allowance is conservative. The noise floor is the only allowance: a gain or model difference that
// changes the bias response by more than the noise can resolve fails.
// The comparison norm of the whole state: ||W s|| (W = diag(1 / nominal scale), psi left out), with
// the same 3-sigma allowance propagated from the per-state se.
#define BOOST_TEST_MODULE ekf_vs_schedule_test
#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <cmath>
#include <memory>

#include "moto/bridge/estimation_run.hpp"
#include "moto/bridge/sensor_noise.hpp"
#include "moto/estimator/observer/kalman_observer.hpp"
#include "moto/estimator/observer/observability_report.hpp"
#include "moto/estimator/units.hpp"
#include "moto/io/sensor_loader.hpp"
#include "moto/io/weights_loader.hpp"
#include "moto/runs/plant.hpp"
#include "moto/suite/paper_suite.hpp"
#include "test_paths.hpp"

using namespace moto;

namespace {

struct WindowMean {
  double mean = 0.0;  ///< static error [state unit]
  double se = 0.0;    ///< standard error of the mean [state unit]
};

/// Mean and standard error of e = X_hat(i) - X(i) over the samples with t >= t_end - window.
WindowMean window_mean(const bridge::EstimationResult& e, const std::vector<State>& X, int i) {
  std::vector<double> d;
  for (std::size_t k = 0; k < e.t.size(); ++k)
    if (e.t[k] >= e.t.back() - e.final_window - 1e-12) d.push_back(e.X_hat[k](i) - X[k](i));
  const double n = static_cast<double>(d.size());
  double m = 0.0;
  for (double v : d) m += v / n;
  double var = 0.0, cov = 0.0;
  for (std::size_t k = 0; k < d.size(); ++k) {
    var += (d[k] - m) * (d[k] - m) / n;
    if (k > 0) cov += (d[k] - m) * (d[k - 1] - m) / n;
  }
  const double rho = var > 0.0 ? std::clamp(cov / var, 0.0, 1.0 - 1.0 / n) : 0.0;
  const double n_eff = std::max(1.0, n * (1.0 - rho) / (1.0 + rho));
  return {m, std::sqrt(var / n_eff)};
}

/// Runs the schedule and the EKF of the suite on `matched` at the three design speeds, both designed
/// for the IMU set of data/sensors/imu.toml, fed the measurements synthesised with `stream` (that set
/// with some noise densities or biases changed; one seeded realisation for both), and checks the
/// per-state criterion of the file's head on every state but psi and `skip`, and the scaled norm
/// over all states but psi.
void compare_at_design_speeds(const SensorSet& stream, const std::vector<int>& skip) {
  const SensorSet imu = io::load_sensor_set(test::source_path("data/sensors/imu.toml"));
  const obs::DesignWeights w = io::load_weights(test::source_path("data/weights/default.toml"));
  const obs::DesignWeights wk = io::load_weights(test::source_path("data/weights/kalman.toml"));
  obs::DesignOptions dopt;
  dopt.rate_hz = 0.0;  // the suite's continuous Luenberger observers
  std::vector<double> grid;
  for (double v : suite::SuiteOptions{}.schedule_speeds_kph) grid.push_back(units::kph_to_mps(v));
  std::uint64_t seed = 20241010;
  for (const char* name : {"straight_50kph", "straight_80kph", "straight_100kph"}) {
    const rider::Scenario s =
        rider::load_scenario(test::source_path(std::string("scenarios/paper/") + name + ".toml"));
    runs::RunOptions ro;
    ro.sensors = &imu;
    const runs::RunRecord rec = runs::run_plant(runs::PlantKind::matched, s, ro);
    BOOST_REQUIRE(rec.status.status == SimStatus::completed);
    const std::vector<State> X = runs::states(rec);
    const VehicleParams& p = s.nominal_vehicle;
    obs::ScheduledObserver sched(p, ModelConfig{}, obs::design_schedule(p, ModelConfig{}, imu, grid, w, dopt));
    const auto model = std::make_shared<const obs::JourdainKalmanModel>(p, ModelConfig{}, imu, wk);
    const State X0 = obs::paper_initial_estimate(p, s.speed);
    const Eigen::MatrixXd P0 = obs::nominal_state_scale(p).cwiseAbs2().asDiagonal();  // the suite's prior
    obs::EkfObserver ekf(obs::ExtendedKalmanFilter(model, X0, P0));
    const State scale = nominal_scales(p, s.speed);
    const double window = std::min(s.estimation.final_window, rec.samples.back().t - rec.samples.front().t);
    ++seed;
    bridge::SensorNoise noise_s(stream, s.sample_rate, seed), noise_e(stream, s.sample_rate, seed);  // one realisation
    const auto y = runs::measurements(rec);
    const bridge::EstimationResult es = bridge::run_estimation(rec, y, sched, noise_s, X0, window, scale);
    const bridge::EstimationResult ee = bridge::run_estimation(rec, y, ekf, noise_e, X0, window, scale);
    double norm_s = 0.0, norm_e = 0.0, var_norm = 0.0;  // ||W s||^2 of each, variance of their difference
    for (int i = 0; i < ix::n; ++i) {
      if (i == ix::psi) continue;
      const WindowMean a = window_mean(es, X, i), b = window_mean(ee, X, i);
      const double allowance = 3.0 * std::hypot(a.se, b.se);
      BOOST_TEST_MESSAGE(name << " " << kStateNames[i] << " [" << kStateUnits[i] << "]: schedule " << a.mean
                              << " (se " << a.se << "), EKF " << b.mean << " (se " << b.se << ")");
      if (std::find(skip.begin(), skip.end(), i) == skip.end())
        BOOST_CHECK_MESSAGE(std::abs(b.mean) <= std::abs(a.mean) + allowance,
                            name << " " << kStateNames[i] << ": EKF static error " << b.mean << " vs schedule "
                                 << a.mean << " + " << allowance);
      norm_s += std::pow(a.mean / scale(i), 2);
      norm_e += std::pow(b.mean / scale(i), 2);
      var_norm += std::pow(a.se / scale(i), 2) + std::pow(b.se / scale(i), 2);
    }
    BOOST_TEST_MESSAGE(name << ": ||W s|| schedule " << std::sqrt(norm_s) << ", EKF " << std::sqrt(norm_e));
    BOOST_CHECK_LE(std::sqrt(norm_e), std::sqrt(norm_s) + 3.0 * std::sqrt(var_norm));
  }
}

}  // namespace

// The suite's IMU stream (noise and bias). The longitudinal channel (v_x and the wheel spin rates,
// tied by v_x ~ theta_dot R) is left out of the per-state check: its static error is the response to
// the IMU biases that neither observer models, and it passes through each observer's own
// longitudinal gain (the last case shows the difference vanishes without biases); it stays in the
// norm.
BOOST_AUTO_TEST_CASE(ekf_static_errors_no_worse_than_the_schedule_on_matched) {
  compare_at_design_speeds(io::load_sensor_set(test::source_path("data/sensors/imu.toml")),
                           {ix::v_x, ix::thf_dot, ix::thr_dot});
}

// The biases alone (white noise off): the static error is then the deterministic bias response and
// the allowance only the window's residual ripple, so an EKF whose noisy estimate hides a larger
// systematic error behind a large se on the suite's stream fails here.
BOOST_AUTO_TEST_CASE(bias_response_no_worse_than_the_schedule) {
  SensorSet imu = io::load_sensor_set(test::source_path("data/sensors/imu.toml"));
  for (ChannelSpec& c : imu.channels) c.noise_density = 0.0;
  compare_at_design_speeds(imu, {ix::v_x, ix::thf_dot, ix::thr_dot});
}

// The same IMU without its biases (noise only): every state, the longitudinal channel included.
BOOST_AUTO_TEST_CASE(without_biases_every_state_is_no_worse) {
  SensorSet imu = io::load_sensor_set(test::source_path("data/sensors/imu.toml"));
  for (ChannelSpec& c : imu.channels) c.bias = 0.0;
  compare_at_design_speeds(imu, {});
}
