// Tests of bridge/core/src/sensor_noise.cpp: determinism, the sampling rule sigma = ND sqrt(f_s),
// bias, statistics of the generated noise, and the noise-free pass-through.
#define BOOST_TEST_MODULE sensor_noise_test
#include <boost/test/unit_test.hpp>

#include <cmath>

#include "check_close.hpp"
#include "moto/bridge/sensor_noise.hpp"

using namespace moto;
using namespace moto::bridge;
using moto::test::Tol;

namespace {
SensorSet two_channels() {
  SensorSet s;
  s.name = "t";
  s.channels = {ChannelSpec{Channel::f_x, 0.002, 0.02}, ChannelSpec{Channel::w_z, 0.0002, -0.001}};
  return s;
}
}  // namespace

BOOST_AUTO_TEST_CASE(same_seed_same_numbers_and_labels_separate_streams) {
  SensorNoise a(two_channels(), 200.0, 42), b(two_channels(), 200.0, 42), c(two_channels(), 200.0, 43);
  const Eigen::Vector2d y(1.0, 2.0);
  bool differs = false;
  for (int k = 0; k < 100; ++k) {
    const Eigen::VectorXd ya = a.apply(y), yb = b.apply(y), yc = c.apply(y);
    BOOST_CHECK(ya == yb);  // bit-identical
    differs = differs || ya != yc;
  }
  BOOST_CHECK(differs);
  BOOST_CHECK_EQUAL(seed_from_label("straight/matched/imu", 1), seed_from_label("straight/matched/imu", 1));
  BOOST_CHECK_NE(seed_from_label("straight/matched/imu", 1), seed_from_label("straight/realistic/imu", 1));
  BOOST_CHECK_NE(seed_from_label("straight/matched/imu", 1), seed_from_label("straight/matched/imu", 2));
}

BOOST_AUTO_TEST_CASE(sigma_follows_the_sampling_rule) {
  const SensorNoise n(two_channels(), 200.0, 1);
  MOTO_CHECK_CLOSE(n.sigma()(0), 0.002 * std::sqrt(200.0), (Tol{1e-15, 0.0}), "accelerometer sigma [m/s^2]");
  MOTO_CHECK_CLOSE(n.sigma()(1), 0.0002 * std::sqrt(200.0), (Tol{1e-15, 0.0}), "gyro sigma [rad/s]");
  MOTO_CHECK_CLOSE(n.bias()(0), 0.02, (Tol{0.0, 0.0}), "bias");
}

BOOST_AUTO_TEST_CASE(sample_mean_is_the_bias_and_sample_std_is_sigma) {
  // N samples: the mean's standard error is sigma / sqrt(N); the sample standard deviation's
  // relative standard error is 1 / sqrt(2 N). 5 standard errors: a false failure has probability
  // < 1e-6 per check, and the fixed seed makes the outcome reproducible anyway.
  const int N = 200000;
  SensorNoise n(two_channels(), 200.0, 7);
  const Eigen::Vector2d y(3.0, -1.0);
  Eigen::Vector2d sum = Eigen::Vector2d::Zero(), sq = Eigen::Vector2d::Zero();
  for (int k = 0; k < N; ++k) {
    const Eigen::Vector2d e = n.apply(y) - y;
    sum += e;
    sq += e.cwiseProduct(e);
  }
  const Eigen::Vector2d mean = sum / N;
  for (int i = 0; i < 2; ++i) {
    const double var = sq(i) / N - mean(i) * mean(i);
    MOTO_CHECK_CLOSE(mean(i), n.bias()(i), (Tol{0.0, 5.0 * n.sigma()(i) / std::sqrt(double(N))}), "mean = bias, channel " + std::to_string(i));
    MOTO_CHECK_CLOSE(std::sqrt(var), n.sigma()(i), (Tol{5.0 / std::sqrt(2.0 * N), 0.0}), "std = sigma, channel " + std::to_string(i));
  }
  // Gaussian, not just the right variance: the share beyond 2 sigma is 4.55 % (binomial standard
  // error sqrt(p (1 - p) / N) = 4.7e-4; 5 of them).
  SensorNoise m(two_channels(), 200.0, 8);
  int beyond = 0;
  for (int k = 0; k < N; ++k) beyond += std::abs(m.standard_normal()) > 2.0;
  MOTO_CHECK_CLOSE(double(beyond) / N, 0.0455, (Tol{0.0, 5.0 * 4.7e-4}), "share beyond 2 sigma");
}

BOOST_AUTO_TEST_CASE(disabled_noise_passes_the_signal_through) {
  SensorNoise n(two_channels(), 200.0, 1, /*enabled=*/false);
  const Eigen::Vector2d y(1.5, -0.25);
  BOOST_CHECK(n.apply(y) == Eigen::VectorXd(y));
}

BOOST_AUTO_TEST_CASE(refuses_bad_sizes_and_rates) {
  SensorNoise n(two_channels(), 200.0, 1);
  BOOST_CHECK_THROW(n.apply(Eigen::VectorXd::Zero(3)), std::invalid_argument);
  BOOST_CHECK_THROW(SensorNoise(two_channels(), 0.0, 1), std::invalid_argument);
  BOOST_CHECK_THROW(SensorNoise(two_channels(), std::nan(""), 1), std::invalid_argument);
}
