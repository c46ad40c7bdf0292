// Measurement corruption for synthesized sensor streams: y_k = y_clean_k + b + sigma n_k
// per channel, with the set's bias b and white noise of amplitude spectral density ND
// [unit/sqrt(Hz)] sampled at f_s: sigma = ND sqrt(f_s). That is the same sampling rule as the
// discrete observer design's Rd = R / dt with R = diag(ND^2) (observer/design.hpp), so a design
// from the set's own noise densities sees exactly the noise it was designed for.
//
// Determinism: n_k comes from std::mt19937_64 (its output sequence is fixed by the C++ standard)
// through a Box-Muller transform written here, because std::normal_distribution is not specified
// bit for bit and differs between standard libraries. Same seed, same set, same calls: same numbers.
#pragma once

#include <cstdint>
#include <random>
#include <string>

#include <Eigen/Core>

#include "moto/estimator/sensors.hpp"

namespace moto::bridge {

class SensorNoise {
 public:
  /// `enabled == false` returns the clean signal unchanged (the paper's noise-free runs).
  SensorNoise(const SensorSet& set, double sample_rate_hz, std::uint64_t seed, bool enabled = true);

  /// y_clean (set.size()) -> corrupted measurement; advances the generator by one sample.
  Eigen::VectorXd apply(const Eigen::Ref<const Eigen::VectorXd>& y_clean);

  const Eigen::VectorXd& sigma() const { return sigma_; }  ///< per-sample std. deviation [unit]
  const Eigen::VectorXd& bias() const { return bias_; }    ///< [unit]
  bool enabled() const { return enabled_; }

  /// A standard normal number from the generator (Box-Muller, both values used).
  double standard_normal();

 private:
  bool enabled_;
  Eigen::VectorXd sigma_, bias_;
  std::mt19937_64 rng_;
  bool have_spare_ = false;
  double spare_ = 0.0;
};

/// A stable 64-bit seed from a label (FNV-1a), so each (scenario, plant, setting) run gets its own
/// reproducible noise sequence independent of the order in which parallel jobs run.
std::uint64_t seed_from_label(const std::string& label, std::uint64_t base_seed);

/// The seed of the IMU noise of one (scenario, plant) run: seed_from_label("<scenario>/<plant>/imu",
/// base_seed), the label the paper suite gives every IMU setting of a run (moto paper, default
/// base seed kSuiteNoiseSeed), so `moto simulate --sensors --noise` with the same base seed
/// synthesizes the suite's noise realisation of that run sample for sample.
std::uint64_t run_noise_seed(const std::string& scenario, const std::string& plant, std::uint64_t base_seed);
/// The paper suite's default base seed (SuiteOptions::seed).
constexpr std::uint64_t kSuiteNoiseSeed = 20241010;

}  // namespace moto::bridge
