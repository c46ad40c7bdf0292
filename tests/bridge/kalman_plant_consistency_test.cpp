// Consistency of the EKF and the UKF on the jourdain plant with process noise (docs/observer.md
// sec. 10.7): the plant's straight runs and lane change of scenarios/paper, driven by their rider,
// with seeded process noise at the filters' own intensity Q (JourdainProcessNoise) and the IMU
// measured with white noise at the filters' R (biases off: the filters do not model them), through
// the suite's run loop (bridge::run_estimation). The NEES of x_{k|k} must lie inside the two-sided
// 95 % chi-square band (14 dof) on >= 90 % of the samples of each run.
//
// Why 90 %: for a consistent filter the expected fraction is 95 %; the NEES samples are
// correlated over the slowest filter time constant (~0.15 s, 30 samples), so a 10 s run (2000
// samples) holds ~70 independent ones and the standard deviation of the fraction is
// sqrt(0.05 0.95 / 70) = 2.6 %: 90 % is ~2 standard deviations below the expectation.
#define BOOST_TEST_MODULE kalman_plant_consistency_test
#include <boost/test/unit_test.hpp>

#include <Eigen/Cholesky>

#include <memory>
#include <random>

#include "moto/bridge/estimation_run.hpp"
#include "moto/bridge/sensor_noise.hpp"
#include "moto/estimator/observer/kalman_observer.hpp"
#include "moto/estimator/observer/observability_report.hpp"
#include "moto/io/sensor_loader.hpp"
#include "moto/runs/jourdain_plant.hpp"
#include "test_paths.hpp"

using namespace moto;

namespace {

/// The IMU set with its biases removed (noise densities kept).
const SensorSet& imu_unbiased() {
  static const SensorSet set = [] {
    SensorSet s = io::load_sensor_set(test::source_path("data/sensors/imu.toml"));
    for (ChannelSpec& c : s.channels) c.bias = 0.0;
    return s;
  }();
  return set;
}

/// Process intensity of the run: q_i = (0.1 N_i)^2 per second, N the nominal state scale
/// (observability_report.hpp): a random walk of a tenth of a typical excursion per sqrt(s).
obs::DesignWeights consistency_weights(const VehicleParams& p) {
  obs::DesignWeights w;
  w.name = "consistency";
  w.q = (0.1 * obs::nominal_state_scale(p)).cwiseAbs2();
  return w;
}

/// A draw of N(0, P) (P PD), Box-Muller on mt19937_64 (reproducible with every standard library).
State draw(const Eigen::MatrixXd& P, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  State xi;
  for (int i = 0; i < ix::n; ++i) {
    const double u1 = (static_cast<double>(rng() >> 11) + 1.0) / 9007199254740992.0;
    const double u2 = static_cast<double>(rng() >> 11) / 9007199254740992.0;
    xi(i) = std::sqrt(-2.0 * std::log(u1)) * std::cos(6.283185307179586 * u2);
  }
  return Eigen::MatrixXd(P.llt().matrixL()) * xi;
}

/// Fraction of the run's NEES inside the 95 % band.
double inside_fraction(const std::vector<double>& nees) {
  const obs::ChiSquareBand band = obs::chi_square_band_95(ix::n);
  long inside = 0;
  for (double v : nees) inside += (v >= band.lo && v <= band.hi) ? 1 : 0;
  return static_cast<double>(inside) / static_cast<double>(nees.size());
}

/// The scenario (duration > 0 overrides the file's) on the noisy jourdain plant, then both filters.
void check_scenario(const char* name, double duration, std::uint64_t seed) {
  rider::Scenario s = rider::load_scenario(test::source_path(std::string("scenarios/paper/") + name + ".toml"));
  if (duration > 0.0) s.duration = duration;
  const obs::DesignWeights w = consistency_weights(s.vehicle);
  runs::JourdainProcessNoise pn;
  pn.q = w.q;
  pn.seed = seed;
  runs::RunOptions o;
  o.sensors = &imu_unbiased();
  const runs::RunRecord rec = runs::JourdainPlant(ModelConfig{}, pn).run(s, o);
  BOOST_REQUIRE_MESSAGE(rec.status.status == SimStatus::completed, name << ": " << rec.status.message);
  const auto model = std::make_shared<const obs::JourdainKalmanModel>(s.vehicle, ModelConfig{}, imu_unbiased(), w);
  const Eigen::MatrixXd P0 = w.q.asDiagonal();  // (0.1 N)^2: the prior of the consistency runs
  const State X0 = rec.samples.front().X() + draw(P0, seed + 1);  // X_hat_0 ~ N(X_0, P0)
  const State scales = nominal_scales(s.vehicle, s.speed);
  obs::EkfObserver ekf(obs::ExtendedKalmanFilter(model, X0, P0));
  obs::UkfObserver ukf(obs::UnscentedKalmanFilter(model, X0, P0));
  for (obs::Observer* ob : {static_cast<obs::Observer*>(&ekf), static_cast<obs::Observer*>(&ukf)}) {
    bridge::SensorNoise noise(imu_unbiased(), s.sample_rate, seed + 2, /*enabled=*/true);  // sigma = ND sqrt(f_s)
    const bridge::EstimationResult e =
        bridge::run_estimation(rec, runs::measurements(rec), *ob, noise, X0, s.estimation.final_window, scales);
    BOOST_REQUIRE_EQUAL(e.nees.size(), rec.samples.size());
    double mean = 0.0, max_phi = 0.0;
    for (double v : e.nees) mean += v / static_cast<double>(e.nees.size());
    for (const auto& smp : rec.samples) max_phi = std::max(max_phi, std::abs(smp.Z(ix::phi)));
    const double f = inside_fraction(e.nees);
    const char* who = ob == &ekf ? "EKF" : "UKF";
    BOOST_TEST_MESSAGE(name << " " << who << ": NEES mean " << mean << " (dof 14), inside 95 % band " << f
                            << ", max |phi| " << max_phi << " rad, " << 1e6 * e.cpu_per_update << " us per update");
    BOOST_CHECK_MESSAGE(f >= 0.90, name << " " << who << ": NEES inside the band on " << f << " of the samples");
  }
}

}  // namespace

BOOST_AUTO_TEST_CASE(straight_runs_with_process_noise) {
  for (const char* name : {"straight_50kph", "straight_80kph", "straight_100kph"}) check_scenario(name, 10.0, 41);
}

BOOST_AUTO_TEST_CASE(lane_change_with_process_noise) { check_scenario("overtaking_100kph", 0.0, 43); }
