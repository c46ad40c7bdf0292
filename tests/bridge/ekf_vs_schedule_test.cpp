// On the `matched` Simbody plant (no model mismatch with the `corrected` profile), at the design
// speeds of scenarios/paper (straight_50kph, straight_80kph, straight_100kph), the EKF of the suite
// (data/weights/kalman.toml, prior P0 = diag(N^2), settings.cpp) has static errors no worse than the
// scheduled Luenberger observer of the suite (IMU schedule over the suite's grid, default.toml),
// both fed the same IMU stream (one seeded realisation for both): the suite's (noise and bias),
// the biases alone, the noise alone (the first three cases below: the plain EKF, whose
// longitudinal channel is left out on streams with biases). Then the must itself: the EKF with the
// six IMU-bias states and the standstill gyro calibration of
// data/augmentation/kalman_imu_bias_calibrated.toml (the suite's ekf+aug) on every state, the
// longitudinal channel included, against the schedule (suite's stream, biases alone) and, like for
// like, against the steady augmented Luenberger schedule, as it starts (gyro biases at 0) and started
// at the same standstill means (docs/observer.md sec. 10.8); last the three-bias file without a
// calibration (data/augmentation/kalman_imu_bias.toml, ekf+aug before), as measured.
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
#include <functional>
#include <map>
#include <utility>
#include <memory>

#include "moto/bridge/estimation_run.hpp"
#include "moto/bridge/sensor_noise.hpp"
#include "moto/bridge/standstill_calibration.hpp"
#include "moto/estimator/observer/augmented_observer.hpp"
#include "moto/estimator/observer/kalman_augmented_model.hpp"
#include "moto/estimator/observer/kalman_observer.hpp"
#include "moto/estimator/observer/observability_report.hpp"
#include "moto/estimator/units.hpp"
#include "moto/io/augmentation_loader.hpp"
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

/// Observers of one scenario's vehicle (nominal parameters p), built fresh per run; `ride` the run's
/// sensor model (its stream's set, rate and noise seed), for a standstill calibration (sec. 11.9).
using Maker =
    std::function<std::unique_ptr<obs::Observer>(const VehicleParams& p, const State& X0, const bridge::RideSensors& ride)>;

const SensorSet& imu_set() {
  static const SensorSet s = io::load_sensor_set(test::source_path("data/sensors/imu.toml"));
  return s;
}
const obs::DesignWeights& default_weights() {
  static const obs::DesignWeights w = io::load_weights(test::source_path("data/weights/default.toml"));
  return w;
}
const obs::DesignWeights& kalman_weights() {
  static const obs::DesignWeights w = io::load_weights(test::source_path("data/weights/kalman.toml"));
  return w;
}
std::vector<double> suite_grid() {
  std::vector<double> grid;
  for (double v : suite::SuiteOptions{}.schedule_speeds_kph) grid.push_back(units::kph_to_mps(v));
  return grid;
}

/// The suite's scheduled Luenberger observer `imu` (continuous, default.toml, the suite's grid).
std::unique_ptr<obs::Observer> make_schedule(const VehicleParams& p, const State&, const bridge::RideSensors&) {
  obs::DesignOptions dopt;
  dopt.rate_hz = 0.0;  // the suite's continuous Luenberger observers
  return std::make_unique<obs::ScheduledObserver>(
      p, ModelConfig{}, obs::design_schedule(p, ModelConfig{}, imu_set(), suite_grid(), default_weights(), dopt));
}
/// The steady augmented schedule of imu_aug.toml on default.toml, discrete at the sensor rate (the
/// suite's imu+aug runs its own weights and the time-varying gain, docs/observer.md sec. 11.1); its
/// gyro-bias states start at 0 (the file's standstill calibration not applied).
std::unique_ptr<obs::AugmentedScheduledObserver> imu_aug_schedule(const VehicleParams& p) {
  const obs::Augmentation aug = io::load_augmentation(test::source_path("data/augmentation/imu_aug.toml"));
  std::vector<obs::AugmentedDesign> ds;
  for (double V : suite_grid())
    ds.push_back(obs::design_augmented(p, obs::design_observer(p, ModelConfig{}, imu_set(), V, default_weights()), aug));
  return std::make_unique<obs::AugmentedScheduledObserver>(ds);
}
std::unique_ptr<obs::Observer> make_imu_aug(const VehicleParams& p, const State&, const bridge::RideSensors&) {
  return imu_aug_schedule(p);
}
/// The same started at the file's standstill calibration (sec. 11.9): its gyro-bias states (w_x, w_z) at
/// the standstill means of the ride's sensor model, the means a steady gain takes (it has no prior to
/// set: `moto estimate --standstill` on a steady gains file does the same).
std::unique_ptr<obs::Observer> make_imu_aug_calibrated(const VehicleParams& p, const State&, const bridge::RideSensors& ride) {
  std::unique_ptr<obs::AugmentedScheduledObserver> o = imu_aug_schedule(p);
  const bridge::StandstillCalibration c = bridge::standstill_calibration(o->augmentation(), imu_set(), ride);
  const Eigen::VectorXd d0 = bridge::calibrated_disturbances(c, o->augmentation().size());
  o->set_disturbances(d0);
  BOOST_REQUIRE(o->disturbances() == d0);  // the start this reference is about
  return o;
}
/// The suite's `ekf` (kalman.toml, P0 = diag(N^2)).
std::unique_ptr<obs::Observer> make_ekf(const VehicleParams& p, const State& X0, const bridge::RideSensors&) {
  const auto model = std::make_shared<const obs::JourdainKalmanModel>(p, ModelConfig{}, imu_set(), kalman_weights());
  const Eigen::MatrixXd P0 = obs::nominal_state_scale(p).cwiseAbs2().asDiagonal();  // the suite's prior
  return std::make_unique<obs::EkfObserver>(obs::ExtendedKalmanFilter(model, X0, P0));
}
/// The suite's `ekf+aug` on the bias augmentation `file`: the same plus its IMU biases, prior
/// diag(N^2, b^2), and with the file's standstill calibration its gyro-bias states at the means of the
/// ride's standstill samples with the calibration's prior std from the filters' set (the suite's prior,
/// bridge::kalman_augmented_prior).
Maker make_ekf_aug(const char* file) {
  return [file](const VehicleParams& p, const State& X0, const bridge::RideSensors& ride) -> std::unique_ptr<obs::Observer> {
    const obs::Augmentation aug = io::load_augmentation(test::source_path(file));
    const auto model = std::make_shared<const obs::AugmentedJourdainKalmanModel>(p, ModelConfig{}, imu_set(), kalman_weights(), aug);
    const Eigen::MatrixXd P0 = obs::augmented_prior_scale(p, aug).cwiseAbs2().asDiagonal();
    const bridge::KalmanPrior prior = bridge::kalman_augmented_prior(aug, imu_set(), X0, P0, &ride);
    return std::make_unique<obs::EkfObserver>(obs::ExtendedKalmanFilter(model, prior.x0, prior.P0));
  };
}
/// The suite's default: six biases with the standstill calibration (docs/observer.md sec. 10.8).
const char* const kCalibratedFile = "data/augmentation/kalman_imu_bias_calibrated.toml";
const char* const kBiasFile = "data/augmentation/kalman_imu_bias.toml";  // three biases, no calibration

/// The plant run of a design-speed scenario on `matched` (deterministic: computed once per test program).
const runs::RunRecord& matched_run(const rider::Scenario& s) {
  static std::map<std::string, runs::RunRecord> cache;
  auto it = cache.find(s.name);
  if (it == cache.end()) {
    runs::RunOptions ro;
    ro.sensors = &imu_set();
    it = cache.emplace(s.name, runs::run_plant(runs::PlantKind::matched, s, ro)).first;
  }
  return it->second;
}

/// Static errors of the reference and the candidate observer at the three design speeds on `matched`
/// (the suite's observers for the IMU set of data/sensors/imu.toml), fed the measurements
/// synthesised with `stream` (that set with some noise densities or biases changed; one seeded
/// realisation for both). Checks the per-state criterion of the file's head on every state but psi
/// and `skip`, and the scaled norm over all states but psi, unless `norm` is false; on the (scenario,
/// state) pairs of `worse` it checks the measured opposite instead: the candidate beyond the allowance.
void compare_at_design_speeds(const SensorSet& stream, const Maker& reference, const Maker& candidate,
                              const char* labels, const std::vector<int>& skip, bool norm = true,
                              const std::vector<std::pair<std::string, int>>& worse = {}) {
  std::uint64_t seed = 20241010;
  for (const char* name : {"straight_50kph", "straight_80kph", "straight_100kph"}) {
    const rider::Scenario s =
        rider::load_scenario(test::source_path(std::string("scenarios/paper/") + name + ".toml"));
    const runs::RunRecord& rec = matched_run(s);
    BOOST_REQUIRE(rec.status.status == SimStatus::completed);
    const std::vector<State> X = runs::states(rec);
    const VehicleParams& p = s.nominal_vehicle;
    const State X0 = obs::paper_initial_estimate(p, s.speed);
    ++seed;
    const bridge::RideSensors ride{&stream, s.sample_rate, seed};  // the stream's own sensor model and seed
    const std::unique_ptr<obs::Observer> ref = reference(p, X0, ride), cand = candidate(p, X0, ride);
    const State scale = nominal_scales(p, s.speed);
    const double window = std::min(s.estimation.final_window, rec.samples.back().t - rec.samples.front().t);
    bridge::SensorNoise noise_s(stream, s.sample_rate, seed), noise_e(stream, s.sample_rate, seed);  // one realisation
    const auto y = runs::measurements(rec);
    const bridge::EstimationResult es = bridge::run_estimation(rec, y, *ref, noise_s, X0, window, scale);
    const bridge::EstimationResult ee = bridge::run_estimation(rec, y, *cand, noise_e, X0, window, scale);
    double norm_s = 0.0, norm_e = 0.0, var_norm = 0.0;  // ||W s||^2 of each, variance of their difference
    for (int i = 0; i < ix::n; ++i) {
      if (i == ix::psi) continue;
      const WindowMean a = window_mean(es, X, i), b = window_mean(ee, X, i);
      const double allowance = 3.0 * std::hypot(a.se, b.se);
      BOOST_TEST_MESSAGE(labels << " " << name << " " << kStateNames[i] << " [" << kStateUnits[i] << "]: " << a.mean
                                << " (se " << a.se << ") / " << b.mean << " (se " << b.se << ")");
      if (std::find(worse.begin(), worse.end(), std::pair<std::string, int>{name, i}) != worse.end())
        BOOST_CHECK_MESSAGE(std::abs(b.mean) > std::abs(a.mean) + allowance,
                            labels << " " << name << " " << kStateNames[i] << ": static error " << b.mean << " not beyond "
                                   << a.mean << " + " << allowance << " (measured beyond it)");
      else if (std::find(skip.begin(), skip.end(), i) == skip.end())
        BOOST_CHECK_MESSAGE(std::abs(b.mean) <= std::abs(a.mean) + allowance,
                            labels << " " << name << " " << kStateNames[i] << ": static error " << b.mean << " vs "
                                   << a.mean << " + " << allowance);
      norm_s += std::pow(a.mean / scale(i), 2);
      norm_e += std::pow(b.mean / scale(i), 2);
      var_norm += std::pow(a.se / scale(i), 2) + std::pow(b.se / scale(i), 2);
    }
    BOOST_TEST_MESSAGE(labels << " " << name << ": ||W s|| " << std::sqrt(norm_s) << " / " << std::sqrt(norm_e));
    if (norm) BOOST_CHECK_LE(std::sqrt(norm_e), std::sqrt(norm_s) + 3.0 * std::sqrt(var_norm));
  }
}
void compare_at_design_speeds(const SensorSet& stream, const std::vector<int>& skip) {
  compare_at_design_speeds(stream, make_schedule, make_ekf, "schedule / EKF", skip);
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

// The must itself: the EKF with the IMU-bias states (the suite's ekf+aug: six biases, the standstill
// gyro calibration) against the scheduled observer on the suite's stream (noise and bias): every state
// but psi, the longitudinal channel included, and the norm.
BOOST_AUTO_TEST_CASE(ekf_with_bias_states_no_worse_than_the_schedule_on_matched) {
  compare_at_design_speeds(imu_set(), make_schedule, make_ekf_aug(kCalibratedFile), "schedule / EKF+aug", {});
}

// The same with the biases alone (white noise off): the deterministic bias response, allowance
// only the window's ripple (the calibration's means are then the gyro biases themselves).
BOOST_AUTO_TEST_CASE(ekf_with_bias_states_bias_response_no_worse_than_the_schedule) {
  SensorSet imu = imu_set();
  for (ChannelSpec& c : imu.channels) c.noise_density = 0.0;
  compare_at_design_speeds(imu, make_schedule, make_ekf_aug(kCalibratedFile), "schedule / EKF+aug (bias only)", {});
}

// Like for like (docs/observer.md sec. 10.8, its criterion (a), committed before its runs): the EKF with
// bias states against the augmented scheduled Luenberger observer (the steady one of imu_aug.toml on
// default.toml, whose accel_bias_y weight 5e-3 (m/s^2)^2/s settles the lateral accelerometer bias, sec.
// 11.11) on the suite's stream, every state and the norm: (a1) against the schedule as it starts, its gyro
// biases at 0, where the calibrated EKF knows the yaw-gyro bias the schedule cannot learn (lean phi 0.0005 /
// +0.77 / +0.29 mrad against -1.98 / -2.64 / -4.33 mrad at 50 / 80 / 100 km/h); (a2) against the schedule
// started at the same standstill means, like with like in information (phi -0.02 / +0.64 / +0.21 mrad;
// F_ry -0.02 / -1.15 / -0.51 N against -0.00 / -0.94 / -0.34 N, within the allowance 2.1 / 0.83 / 1.1 N).
BOOST_AUTO_TEST_CASE(ekf_with_bias_states_against_the_augmented_schedule) {
  compare_at_design_speeds(imu_set(), make_imu_aug, make_ekf_aug(kCalibratedFile), "steady aug schedule / EKF+aug", {});
}
BOOST_AUTO_TEST_CASE(ekf_with_bias_states_against_the_calibrated_augmented_schedule) {
  compare_at_design_speeds(imu_set(), make_imu_aug_calibrated, make_ekf_aug(kCalibratedFile),
                           "calibrated steady aug schedule / EKF+aug", {});
}

// The three-bias file without a calibration (data/augmentation/kalman_imu_bias.toml: f_x, f_z, w_y; the
// suite's ekf+aug until 2026-12-18, the danger benchmark's still): the musts against the plain schedule
// pass (suite's stream, biases alone), and like for like against the steady augmented schedule it is
// not no worse since imu_aug.toml's accel_bias_y weight 5e-3 (with the 1e-6 before it the EKF was no
// worse on every state): measured beyond the allowance on phi (-2.84 / -3.34 / -5.02 against -1.98 /
// -2.64 / -4.33 mrad at 50 / 80 / 100 km/h), v_y (all three), delta_dot at 50 km/h, delta at 80 and 100
// km/h and F_ry at 80 and 100 km/h (5.70 / 8.19 against 4.10 / 6.70 N); asserted as measured on this one
// stream (those pairs beyond, every other state within; the norm within: 4.74e-3 / 5.56e-3 / 8.33e-3
// against 4.68e-3 / 4.93e-3 / 7.84e-3): why the lateral biases and the calibration are in the default.
BOOST_AUTO_TEST_CASE(three_bias_ekf_no_worse_than_the_schedule_on_matched) {
  compare_at_design_speeds(imu_set(), make_schedule, make_ekf_aug(kBiasFile), "schedule / EKF+aug3", {});
}
BOOST_AUTO_TEST_CASE(three_bias_ekf_bias_response_no_worse_than_the_schedule) {
  SensorSet imu = imu_set();
  for (ChannelSpec& c : imu.channels) c.noise_density = 0.0;
  compare_at_design_speeds(imu, make_schedule, make_ekf_aug(kBiasFile), "schedule / EKF+aug3 (bias only)", {});
}
BOOST_AUTO_TEST_CASE(three_bias_ekf_against_the_augmented_schedule) {
  const std::vector<std::pair<std::string, int>> worse{
      {"straight_50kph", ix::phi},   {"straight_80kph", ix::phi},   {"straight_100kph", ix::phi},
      {"straight_50kph", ix::v_y},   {"straight_80kph", ix::v_y},   {"straight_100kph", ix::v_y},
      {"straight_50kph", ix::delta_dot}, {"straight_80kph", ix::delta}, {"straight_100kph", ix::delta},
      {"straight_80kph", ix::F_ry},  {"straight_100kph", ix::F_ry}};
  compare_at_design_speeds(imu_set(), make_imu_aug, make_ekf_aug(kBiasFile), "steady aug schedule / EKF+aug3", {}, true, worse);
}
