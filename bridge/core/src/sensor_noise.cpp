#include "moto/bridge/sensor_noise.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace moto::bridge {

SensorNoise::SensorNoise(const SensorSet& set, double fs, std::uint64_t seed, bool enabled)
    : enabled_(enabled), sigma_(set.size()), bias_(set.size()), rng_(seed) {
  if (!(fs > 0.0) || !std::isfinite(fs))
    throw std::invalid_argument("SensorNoise: sample rate must be positive and finite, got " + std::to_string(fs));
  for (int i = 0; i < set.size(); ++i) {
    sigma_(i) = set.channels[i].noise_density * std::sqrt(fs);  // sampled white noise, see header
    bias_(i) = set.channels[i].bias;
  }
}

double SensorNoise::standard_normal() {
  if (have_spare_) {
    have_spare_ = false;
    return spare_;
  }
  // u1 in (0, 1]: 53 random bits, never 0 (log(0) would be -inf).
  const double u1 = (static_cast<double>(rng_() >> 11) + 1.0) * (1.0 / 9007199254740992.0);
  const double u2 = static_cast<double>(rng_() >> 11) * (1.0 / 9007199254740992.0);
  const double r = std::sqrt(-2.0 * std::log(u1));
  constexpr double kTwoPi = 6.283185307179586476925286766559;
  spare_ = r * std::sin(kTwoPi * u2);
  have_spare_ = true;
  return r * std::cos(kTwoPi * u2);
}

Eigen::VectorXd SensorNoise::apply(const Eigen::Ref<const Eigen::VectorXd>& y_clean) {
  if (y_clean.size() != sigma_.size())
    throw std::invalid_argument("SensorNoise::apply: measurement has " + std::to_string(y_clean.size()) +
                                " entries, the sensor set " + std::to_string(sigma_.size()));
  if (!enabled_) return y_clean;
  Eigen::VectorXd y = y_clean + bias_;
  for (Eigen::Index i = 0; i < y.size(); ++i) y(i) += sigma_(i) * standard_normal();
  return y;
}

std::uint64_t seed_from_label(const std::string& label, std::uint64_t base_seed) {
  std::uint64_t h = 1469598103934665603ULL ^ base_seed;
  for (const unsigned char c : label) {
    h ^= c;
    h *= 1099511628211ULL;
  }
  return h;
}

std::uint64_t run_noise_seed(const std::string& scenario, const std::string& plant, std::uint64_t base_seed) {
  return seed_from_label(scenario + "/" + plant + "/imu", base_seed);
}

}  // namespace moto::bridge
