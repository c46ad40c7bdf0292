// Monte-Carlo campaign files (campaigns/*.toml, format in docs/campaigns.md): which scenarios,
// plants and observer settings, how many draws from which master seed, and the uncertain
// parameters with their distributions. Validated like every other input: unknown keys refused,
// one-line moto::InputError naming the file and the dotted key.
//
// The parameter catalogue below is the one list of what a campaign can vary and which plants apply
// each parameter; a parameter asked of a plant that cannot apply it is refused (never ignored).
#pragma once

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

namespace moto::io {

enum class DistributionKind { uniform, normal, truncated_normal, lognormal };
const char* to_string(DistributionKind);

/// One distribution. uniform: [lo, hi); normal: mean a, standard deviation b; truncated_normal:
/// normal(a, b) restricted to [lo, hi]; lognormal: exp(N(a, b^2)), a and b of ln x.
struct Distribution {
  DistributionKind kind = DistributionKind::uniform;
  double a = 0.0, b = 0.0;
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
};

/// How a drawn value x acts on the nominal value p: factor p x, absolute x, offset p + x.
enum class ApplyMode { factor, absolute, offset };
const char* to_string(ApplyMode);

/// One entry of the parameter catalogue (docs/campaigns.md, "Parameters").
struct ParameterInfo {
  const char* name;    ///< key under [parameters]
  const char* unit;    ///< unit of an absolute or offset value ("-" for dimensionless)
  unsigned modes;      ///< allowed ApplyModes, bit 1 << mode
  unsigned plants;     ///< plants that apply it, bit 1 << index in kCampaignPlants (0: none yet)
  bool imu;            ///< acts on the IMU sensor set: needs a setting on the IMU set (checked by bridge/campaign)
  bool positive;       ///< an absolute value must be > 0 (a factor always must)
  const char* what;    ///< one line for help and docs
};
/// "jourdain", "matched", "realistic": the plant names of the bit masks above.
extern const std::vector<std::string> kCampaignPlants;
/// Every parameter a campaign may name, in the order they are drawn and applied.
const std::vector<ParameterInfo>& campaign_parameters();

struct UncertainParameter {
  std::size_t index = 0;  ///< into campaign_parameters()
  std::string name;
  ApplyMode mode = ApplyMode::factor;
  Distribution dist;
};

struct Campaign {
  std::string file;            ///< as given
  std::string hash;            ///< 16 hex digits, FNV-1a 64 of the file's bytes (merge refuses mixed campaigns)
  std::string name;            ///< [campaign] name
  std::vector<std::string> scenarios;  ///< paper-suite scenario names or scenario file paths (*.toml)
  std::string scenario_dir = "scenarios/paper";  ///< where scenario names are looked up
  std::vector<std::string> plants;     ///< names of kCampaignPlants
  /// Observer settings by name, as given (no duplicates); the names are the suite's settings table
  /// (bridge/suite, docs/paper_suite.md), checked when the campaign is set up (moto::campaign::make_setup).
  std::vector<std::string> settings;
  std::int64_t draws = 0;              ///< [-] >= 1
  std::uint64_t seed = 0;              ///< master seed
  double duration = 0.0;               ///< [s] run length override (0: the scenario's)
  std::string paper_sensors = "data/sensors/paper.toml";
  std::string imu_sensors = "data/sensors/imu.toml";
  std::string weights = "data/weights/default.toml";                     ///< Luenberger design weights
  std::string kalman_weights = "data/weights/kalman.toml";               ///< Q, R of the settings ekf, ukf
  std::string paper_augmentation = "data/augmentation/paper_aug.toml";   ///< setting paper+aug
  std::string imu_augmentation = "data/augmentation/imu_aug.toml";       ///< setting imu+aug
  std::string danger_thresholds = "data/danger/thresholds.toml";         ///< danger monitor (danger scenarios)
  std::vector<UncertainParameter> parameters;  ///< catalogue order
};

/// Load and validate a campaign file. Throws moto::InputError(file, key, message).
Campaign load_campaign(const std::string& path);
/// As load_campaign from text; source_name stands for the file in messages and the hash is of text.
Campaign load_campaign_from_string(const std::string& text, const std::string& source_name);

/// FNV-1a 64 of bytes as 16 lower-case hex digits.
std::string content_hash(const std::string& bytes);

}  // namespace moto::io
