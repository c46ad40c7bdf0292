// Tests of bridge/core/src/standstill_calibration.cpp (docs/observer.md sec. 11.9): the standstill gyro
// calibration's mean and prior std against the closed form, its own seeded stream, the observer's
// start from it, and on a Jourdain-plant straight the lean error it removes: the yaw-gyro bias read as a
// turn (sec. 11.8, lean v b_z / g).
#define BOOST_TEST_MODULE standstill_calibration_test
#include <boost/test/unit_test.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>
#include <unistd.h>

#include "moto/bridge/sensor_noise.hpp"
#include "moto/bridge/standstill_calibration.hpp"
#include "moto/estimator/observer/augmented_tv_observer.hpp"
#include "moto/estimator/observer/design.hpp"
#include "moto/estimator/observer/kalman_augmented_model.hpp"
#include "moto/estimator/units.hpp"
#include "moto/io/augmentation_loader.hpp"
#include "moto/io/sensor_loader.hpp"
#include "moto/io/weights_loader.hpp"
#include "moto/suite/paper_suite.hpp"
#include "test_paths.hpp"
#include "vehicles.hpp"

using namespace moto;
namespace fs = std::filesystem;

namespace {
const std::string kCalibrated = "data/augmentation/imu_aug.toml";  // [calibration] standstill_s = 10 s
const SensorSet& imu_set() {
  static const SensorSet s = io::load_sensor_set(test::source_path("data/sensors/imu.toml"));
  return s;
}
const obs::Augmentation& calibrated() {
  static const obs::Augmentation a = io::load_augmentation(test::source_path(kCalibrated));
  return a;
}
/// The channel row of a gyro-bias kind in the imu set.
int channel(obs::Disturbance k) { return obs::disturbance_channel(imu_set(), k); }
}  // namespace

// b_hat = mean of n = T f_s samples b + sigma n_j, sigma = N sqrt(f_s): b_hat - b ~ N(0, N^2 / T). One draw
// is within 4 sigma (two-sided false failure 6.3e-5 per channel); over K = 400 seeds the mean error is
// within 4 sigma / sqrt(K) of 0 and the sample variance within 4 standard deviations of the chi-square
// ratio, 1 +- 4 sqrt(2 / (K - 1)) = 1 +- 0.283. The prior std is the header's sqrt(N^2 / T + q T / 3)
// (relative 1e-12: the same operations up to sigma^2 / n against N^2 / T).
BOOST_AUTO_TEST_CASE(mean_and_prior_std_match_the_closed_form) {
  const obs::Augmentation& a = calibrated();
  const double T = a.calibration.standstill_s, fs_hz = imu_set().rate_hz;  // [s], [Hz]
  BOOST_REQUIRE(T == 10.0);
  const bridge::StandstillCalibration c = bridge::standstill_calibration(a, imu_set(), {&imu_set(), fs_hz, 12345});
  BOOST_TEST(c.samples == 2000);
  BOOST_REQUIRE(c.states.size() == 2u);  // gyro_bias_x, gyro_bias_z of the file
  BOOST_TEST(std::string(obs::to_string(a.states[c.states[0]].kind)) == "gyro_bias_x");
  BOOST_TEST(std::string(obs::to_string(a.states[c.states[1]].kind)) == "gyro_bias_z");
  const int K = 400;
  for (std::size_t s = 0; s < c.states.size(); ++s) {
    const obs::DisturbanceSpec& spec = a.states[c.states[s]];
    const ChannelSpec& ch = imu_set().channels[channel(spec.kind)];
    const double N = ch.noise_density, sigma = N / std::sqrt(T);  // [(rad/s)/sqrt(Hz)], [rad/s]
    BOOST_TEST(std::abs(c.mean(s) - ch.bias) < 4.0 * sigma);
    const double expected = std::sqrt(N * N / T + spec.process_weight * T / 3.0);
    BOOST_TEST(std::abs(c.std(s) - expected) < 1e-12 * expected);
    double sum = 0.0, sq = 0.0;
    for (int k = 0; k < K; ++k) {
      const double e = bridge::standstill_calibration(a, imu_set(), {&imu_set(), fs_hz, 1000u + k}).mean(s) - ch.bias;
      sum += e, sq += e * e;
    }
    const double mean = sum / K, var = (sq - K * mean * mean) / (K - 1);
    BOOST_TEST_MESSAGE(obs::to_string(spec.kind) << ": mean error " << mean << " rad/s, std " << std::sqrt(var)
                                                 << " against N / sqrt(T) = " << sigma);
    BOOST_TEST(std::abs(mean) < 4.0 * sigma / std::sqrt(K));
    BOOST_TEST(std::abs(var / (sigma * sigma) - 1.0) < 4.0 * std::sqrt(2.0 / (K - 1)));
  }
}

// Deterministic, and its own stream: the same ride seed gives the same calibration bit for bit, another
// seed another, and the stream's seed is not the ride's (standstill_seed).
BOOST_AUTO_TEST_CASE(calibration_is_deterministic_on_its_own_stream) {
  const bridge::RideSensors r{&imu_set(), imu_set().rate_hz, 777};
  const bridge::StandstillCalibration a = bridge::standstill_calibration(calibrated(), imu_set(), r);
  const bridge::StandstillCalibration b = bridge::standstill_calibration(calibrated(), imu_set(), r);
  BOOST_TEST((a.mean.array() == b.mean.array()).all());
  const bridge::StandstillCalibration o = bridge::standstill_calibration(calibrated(), imu_set(), {&imu_set(), imu_set().rate_hz, 778});
  BOOST_TEST((a.mean.array() != o.mean.array()).all());
  BOOST_TEST(bridge::standstill_seed(777) != 777u);
  obs::Augmentation off = calibrated();
  off.calibration.standstill_s = 0.0;
  BOOST_CHECK_THROW(bridge::standstill_calibration(off, imu_set(), r), std::invalid_argument);
}

// The samples are the world, the prior is the filter's: with a true set whose gyro noise densities are
// 10x the design's (a campaign's gyro_noise draw), the prior std is the design's sqrt(N_d^2 / T + q T / 3)
// (relative 1e-12, as above) and not the true set's (white term 100x: sqrt(4e-7 + 3.3e-8) = 6.6e-4 against
// 1.93e-4 rad/s, required > 1.5x apart so the check can tell them). The mean's spread follows the true
// set: over K = 400 seeds its variance is within the chi-square bound of N_true^2 / T (1 +- 0.283 as
// above), far from the design's 1/100 of it.
BOOST_AUTO_TEST_CASE(prior_std_is_the_design_sets_the_samples_the_rides) {
  const obs::Augmentation& a = calibrated();
  const double T = a.calibration.standstill_s, fs_hz = imu_set().rate_hz;  // [s], [Hz]
  SensorSet truth = imu_set();
  for (ChannelSpec& ch : truth.channels) ch.noise_density *= 10.0;
  const bridge::StandstillCalibration c = bridge::standstill_calibration(a, imu_set(), {&truth, fs_hz, 4242});
  const int K = 400;
  for (std::size_t s = 0; s < c.states.size(); ++s) {
    const obs::DisturbanceSpec& spec = a.states[c.states[s]];
    const ChannelSpec& ch = imu_set().channels[channel(spec.kind)];
    const double N = ch.noise_density, Nt = truth.channels[channel(spec.kind)].noise_density;
    const double design = std::sqrt(N * N / T + spec.process_weight * T / 3.0);
    const double wrong = std::sqrt(Nt * Nt / T + spec.process_weight * T / 3.0);
    BOOST_REQUIRE(wrong > 1.5 * design);
    BOOST_TEST(std::abs(c.std(s) - design) < 1e-12 * design);
    double sum = 0.0, sq = 0.0;
    for (int k = 0; k < K; ++k) {
      const double e = bridge::standstill_calibration(a, imu_set(), {&truth, fs_hz, 3000u + k}).mean(s) - ch.bias;
      sum += e, sq += e * e;
    }
    const double mean = sum / K, var = (sq - K * mean * mean) / (K - 1), sigma_t = Nt / std::sqrt(T);
    BOOST_TEST(std::abs(var / (sigma_t * sigma_t) - 1.0) < 4.0 * std::sqrt(2.0 / (K - 1)));
  }
}

// The calibration's noise is not the ride's first T s of noise: its mean equals, bit for bit, the mean of
// n samples of SensorNoise(set, f_s, standstill_seed(ride seed)) on a still reading, and differs from the
// mean of the first n samples of SensorNoise(set, f_s, ride seed), the stream the ride itself draws
// (equal only if the calibration reused the ride's seed; two independent means tie with probability 0).
BOOST_AUTO_TEST_CASE(calibration_noise_is_not_the_rides_first_samples) {
  const double fs_hz = imu_set().rate_hz;  // [Hz]
  const std::uint64_t ride_seed = 20241010;
  const bridge::StandstillCalibration c = bridge::standstill_calibration(calibrated(), imu_set(), {&imu_set(), fs_hz, ride_seed});
  const auto stream_mean = [&](std::uint64_t seed) {
    bridge::SensorNoise noise(imu_set(), fs_hz, seed);
    const Eigen::VectorXd still = Eigen::VectorXd::Zero(imu_set().size());  // m [output units]
    Eigen::VectorXd sum = Eigen::VectorXd::Zero(imu_set().size());         // m [output units]
    for (int j = 0; j < c.samples; ++j) sum += noise.apply(still);
    return Eigen::VectorXd(sum / static_cast<double>(c.samples));
  };
  const Eigen::VectorXd own = stream_mean(bridge::standstill_seed(ride_seed)), ride = stream_mean(ride_seed);
  for (std::size_t s = 0; s < c.states.size(); ++s) {
    const int ch = channel(calibrated().states[c.states[s]].kind);
    BOOST_TEST(c.mean(s) == own(ch));
    BOOST_TEST(c.mean(s) != ride(ch));
  }
}

// The observer starts at the calibration: d = b_hat on the gyro biases and 0 elsewhere; P_0 the file's
// prior (time_varying_prior) but for the calibrated states, sigma_0^2 on their diagonal and 0 off it.
BOOST_AUTO_TEST_CASE(the_observer_starts_at_the_calibration) {
  const VehicleParams& p = test::gsxr1000();
  const obs::DesignWeights w = io::load_weights(test::source_path("data/weights/imu_aug.toml"));
  const obs::AugmentedDesign d =
      obs::design_augmented(p, obs::design_observer(p, ModelConfig{}, imu_set(), units::kph_to_mps(80.0), w), calibrated());
  obs::AugmentedTimeVaryingObserver ob({d});
  const Eigen::MatrixXd before = ob.full_covariance();
  const bridge::StandstillCalibration c = bridge::standstill_calibration(calibrated(), imu_set(), {&imu_set(), imu_set().rate_hz, 5});
  bridge::apply_standstill_calibration(d, c, ob);
  const Eigen::MatrixXd after = ob.full_covariance();  // P_{k|k} = P_0 before any update
  const Eigen::VectorXd dist = ob.disturbances();
  Eigen::MatrixXd expected = before;
  for (std::size_t s = 0; s < c.states.size(); ++s) {
    const Eigen::Index z = ix::n + c.states[s];
    expected.row(z).setZero();
    expected.col(z).setZero();
    expected(z, z) = c.std(s) * c.std(s);
    BOOST_TEST(dist(c.states[s]) == c.mean(s));
  }
  BOOST_TEST((after - expected).cwiseAbs().maxCoeff() == 0.0);
  for (int i = 0; i < calibrated().size(); ++i)
    if (!obs::is_gyro_bias(calibrated().states[i].kind)) BOOST_TEST(dist(i) == 0.0);
}

// The Kalman filters' prior (ekf+aug, ukf+aug with the opt-in six-bias file, docs/observer.md sec. 10.8):
// x0 = [X0; d0] with d0 the calibration's means on the three gyro biases (bit for bit those of
// standstill_calibration on the same ride) and 0 on the accelerometer biases; P0 the given prior but for
// the calibrated states, sigma_0^2 = N^2 / T + q T / 3 with the filters' q = 2.35e-11 (rad/s)^2/s (6.39e-5
// rad/s; relative 1e-12) on their diagonal and 0 off it. The default file (no [calibration]) keeps [X0; 0]
// and P0 exactly, and needs no ride; a calibrated file without one is refused.
BOOST_AUTO_TEST_CASE(the_kalman_prior_starts_at_the_calibration) {
  const VehicleParams& p = test::gsxr1000();
  const obs::Augmentation six = io::load_augmentation(test::source_path("data/augmentation/kalman_imu_bias_calibrated.toml"));
  const obs::Augmentation three = io::load_augmentation(test::source_path("data/augmentation/kalman_imu_bias.toml"));
  const State X0 = obs::paper_initial_estimate(p, units::kph_to_mps(80.0));
  const bridge::RideSensors ride{&imu_set(), imu_set().rate_hz, 77};
  const Eigen::MatrixXd P0 = obs::augmented_prior_scale(p, six).cwiseAbs2().asDiagonal();
  const bridge::KalmanPrior k = bridge::kalman_augmented_prior(six, imu_set(), X0, P0, &ride);
  const bridge::StandstillCalibration c = bridge::standstill_calibration(six, imu_set(), ride);
  BOOST_REQUIRE(c.states.size() == 3u);  // gyro_bias_x, _y, _z
  BOOST_TEST((k.x0.head<ix::n>() - X0).cwiseAbs().maxCoeff() == 0.0);
  Eigen::MatrixXd expected = P0;
  for (std::size_t s = 0; s < c.states.size(); ++s) {
    const Eigen::Index z = ix::n + c.states[s];
    BOOST_TEST(k.x0(z) == c.mean(s));
    BOOST_TEST(k.x0(z) != 0.0);
    const double sigma0 = std::sqrt(2e-4 * 2e-4 / 10.0 + 2.35e-11 * 10.0 / 3.0);  // [rad/s] header of the file
    BOOST_TEST(c.std(s) == sigma0, boost::test_tools::tolerance(1e-12));
    expected.row(z).setZero();
    expected.col(z).setZero();
    expected(z, z) = c.std(s) * c.std(s);
  }
  for (int i = 0; i < six.size(); ++i)
    if (!obs::is_gyro_bias(six.states[i].kind)) BOOST_TEST(k.x0(ix::n + i) == 0.0);
  BOOST_TEST((k.P0 - expected).cwiseAbs().maxCoeff() == 0.0);
  // The file's prior_std is the Kalman prior of its states (augmented_prior_scale): the zero-offset bounds.
  for (int i = 0; i < six.size(); ++i)
    BOOST_TEST(std::sqrt(P0(ix::n + i, ix::n + i)) == six.states[i].prior_std);
  const Eigen::MatrixXd P3 = obs::augmented_prior_scale(p, three).cwiseAbs2().asDiagonal();
  const bridge::KalmanPrior d = bridge::kalman_augmented_prior(three, imu_set(), X0, P3, nullptr);
  BOOST_TEST(d.x0.tail(three.size()).cwiseAbs().maxCoeff() == 0.0);
  BOOST_TEST((d.P0 - P3).cwiseAbs().maxCoeff() == 0.0);
  BOOST_CHECK_THROW(bridge::kalman_augmented_prior(six, imu_set(), X0, P0, nullptr), std::invalid_argument);
  BOOST_CHECK_THROW(bridge::kalman_augmented_prior(six, imu_set(), X0, P3, &ride), std::invalid_argument);
}

namespace {
/// data/sensors/imu.toml with the roll gyro's bias 0 (the yaw gyro's alone: its share isolated), in dir.
std::string imu_without_roll_bias(const std::string& dir) {
  std::ifstream in(test::source_path("data/sensors/imu.toml"));
  fs::create_directories(dir);
  const std::string path = (fs::path(dir) / "imu_wz_bias_only.toml").string();
  std::ofstream out(path);
  bool wx = false;
  for (std::string line; std::getline(in, line);) {
    if (line.find("name = \"w_x\"") != std::string::npos) wx = true;
    if (wx && line.rfind("bias", 0) == 0) {
      out << "bias = 0.0\n";
      wx = false;
      continue;
    }
    out << line << "\n";
  }
  return path;
}
/// imu_aug.toml without its [calibration] table (the file as before sec. 11.9), in dir.
std::string uncalibrated(const std::string& dir) {
  fs::create_directories(dir);
  return io::write_augmentation_without(test::source_path(kCalibrated), {"calibration"},
                                        (fs::path(dir) / "imu_aug_uncalibrated.toml").string());
}
suite::SuiteOptions jourdain_options(const std::string& augmentation, const std::string& tag, const std::string& imu) {
  suite::SuiteOptions o;
  o.scenario_dir = test::source_path("scenarios/paper");
  o.only = {"straight_80kph"};
  o.plants = {"jourdain"};
  o.out_dir = (fs::temp_directory_path() / ("moto_standstill_" + tag + std::to_string(::getpid()))).string();
  o.paper_sensors = test::source_path("data/sensors/paper.toml");
  o.imu_sensors = imu;
  o.weights = test::source_path("data/weights/default.toml");
  o.paper_augmentation = test::source_path("data/augmentation/paper_aug.toml");
  o.imu_augmentation = augmentation;
  o.settings = {suite::Setting::imu_aug};
  o.figures = false;
  o.jobs = 1;
  return o;
}
}  // namespace

// On the Jourdain plant (the model itself) at 80 km/h with the yaw gyro's bias alone (0.0015 rad/s; the
// roll gyro's set to 0), the uncalibrated filter reads b_z as a steady turn of lean k v b_z / g
// (docs/observer.md sec. 11.8: k = 1.017..1.021, the wheels' gyroscopic share), a mode of -2.4e-7 1/s
// with the time-varying gain at 13.5 s that resolves none of it within the run. Calibrated, what is left
// of b_z is b_hat_z - b_z (N / sqrt(T) = 6.3e-5 rad/s: 0.0083 deg of lean at 80 km/h). So the static
// lean error falls by k v b_hat_z / g: asserted within k in [1.0, 1.03] times, +- 4 sigma of the
// calibration (0.033 deg) and a further 0.01 deg (the tie margin) for what the two filters' different
// priors do to the rest of the estimate.
BOOST_AUTO_TEST_CASE(jourdain_straight_lean_error_falls_by_the_yaw_gyro_bias_share) {
  const std::string tmp = (fs::temp_directory_path() / ("moto_standstill_in_" + std::to_string(::getpid()))).string();
  const std::string imu = imu_without_roll_bias(tmp);
  const SensorSet set = io::load_sensor_set(imu);
  BOOST_REQUIRE(set.channels[channel(obs::Disturbance::gyro_bias_x)].bias == 0.0);
  const double b_z = set.channels[channel(obs::Disturbance::gyro_bias_z)].bias;  // [rad/s]
  const std::string off = uncalibrated(tmp);
  BOOST_REQUIRE(!io::load_augmentation(off).calibration.on());
  const suite::SuiteOptions uo = jourdain_options(off, "off_", imu);
  const suite::SuiteOptions co = jourdain_options(test::source_path(kCalibrated), "on_", imu);
  const suite::SuiteResult u = suite::run_paper_suite(uo, nullptr), c = suite::run_paper_suite(co, nullptr);
  BOOST_REQUIRE(u.scenarios.size() == 1u && c.scenarios.size() == 1u);
  const suite::RunSummary& ru = u.scenarios.front().runs.front();
  const suite::RunSummary& rc = c.scenarios.front().runs.front();
  const double v = ru.static_truth[ix::v_x], g = 9.81;                           // [m/s], [m/s^2]
  const double e_u = ru.metrics[ix::phi].static_error, e_c = rc.metrics[ix::phi].static_error;  // [rad]
  const double fall = std::abs(e_u) - std::abs(e_c);                                            // [rad]
  const double sigma = set.channels[channel(obs::Disturbance::gyro_bias_z)].noise_density / std::sqrt(10.0);  // [rad/s]
  BOOST_TEST_MESSAGE("static lean error: uncalibrated " << e_u / units::kDeg << " deg, calibrated " << e_c / units::kDeg
                                                        << " deg; v b_z / g = " << v * b_z / g / units::kDeg << " deg");
  const double lo = 1.0 * v * b_z / g - v * 4.0 * sigma / g - 0.01 * units::kDeg;
  const double hi = 1.03 * v * b_z / g + v * 4.0 * sigma / g + 0.01 * units::kDeg;
  BOOST_TEST(fall > lo);
  BOOST_TEST(fall < hi);
  for (const std::string& d : {uo.out_dir, co.out_dir, tmp}) fs::remove_all(d);
}
