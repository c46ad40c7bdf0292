// Campaign files: moto/io/campaign_loader.hpp, format in docs/campaigns.md.
#include "moto/io/campaign_loader.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "moto/io/toml_reader.hpp"

namespace moto::io {

namespace {
constexpr unsigned kFactor = 1u << static_cast<int>(ApplyMode::factor);
constexpr unsigned kAbsolute = 1u << static_cast<int>(ApplyMode::absolute);
constexpr unsigned kOffset = 1u << static_cast<int>(ApplyMode::offset);
constexpr unsigned kAllPlants = 7u;   // jourdain, matched, realistic: the vehicle data every plant reads
constexpr unsigned kRealistic = 4u;   // realistic-plant data (docs/realistic_plant.md, docs/danger.md)
}  // namespace

const std::vector<std::string> kCampaignPlants{"jourdain", "matched", "realistic"};

const std::vector<ParameterInfo>& campaign_parameters() {
  // name, unit, modes, plants, imu, positive, what (docs/campaigns.md, "Parameters")
  static const std::vector<ParameterInfo> k{
      {"total_mass", "kg", kFactor | kAbsolute, kAllPlants, false, true, "all four bodies' masses and inertias scaled together"},
      {"rider_mass", "kg", kFactor | kAbsolute | kOffset, kAllPlants, false, true, "rider point mass at [estimation] rider_height above G_r"},
      {"gr_height", "m", kFactor | kAbsolute | kOffset, kAllPlants, false, true, "h, height of G_r above V"},
      {"gr_x", "m", kOffset, kAllPlants, false, false, "G_r moved forward, wheels and steering axis fixed"},
      {"rear_inertia", "-", kFactor, kAllPlants, false, true, "rear-body central inertia tensor"},
      {"cornering_stiffness", "-", kFactor, kAllPlants, false, true, "pky1, C_beta of both tyres"},
      {"camber_stiffness", "-", kFactor, kAllPlants, false, true, "pky6, pky7, C_gamma of both tyres"},
      {"longitudinal_stiffness", "-", kFactor, kAllPlants, false, true, "pkx1, pkx2, C_kappa of both tyres"},
      {"relaxation_lateral", "m", kFactor | kAbsolute, kAllPlants, false, true, "sigma_y of both tyres"},
      {"relaxation_longitudinal", "m", kFactor | kAbsolute, kAllPlants, false, true, "sigma_x of both tyres"},
      {"rolling_resistance", "-", kFactor | kAbsolute, kRealistic, false, true, "f_r of both tyres"},
      {"fork_stiffness", "N/m", kFactor | kAbsolute, kRealistic, false, true, "fork spring rate"},
      {"shock_stiffness", "N/m", kFactor | kAbsolute, kRealistic, false, true, "rear spring rate at the wheel"},
      {"road_friction", "-", kFactor | kAbsolute, kRealistic, false, true, "road friction factor lambda_mu of the scenario's [road]"},
      {"imu_x", "m", kOffset, kAllPlants, true, false, "IMU mount point, rear-body x"},
      {"imu_y", "m", kOffset, kAllPlants, true, false, "IMU mount point, rear-body y"},
      {"imu_z", "m", kOffset, kAllPlants, true, false, "IMU mount point, rear-body z"},
      {"imu_roll", "deg", kOffset, kAllPlants, true, false, "IMU misalignment about sensor x"},
      {"imu_pitch", "deg", kOffset, kAllPlants, true, false, "IMU misalignment about sensor y"},
      {"imu_yaw", "deg", kOffset, kAllPlants, true, false, "IMU misalignment about sensor z"},
      {"accel_noise", "-", kFactor, kAllPlants, true, true, "noise density of f_x, f_y, f_z"},
      {"gyro_noise", "-", kFactor, kAllPlants, true, true, "noise density of w_x, w_y, w_z"},
      {"accel_bias_x", "m/s^2", kAbsolute | kOffset, kAllPlants, true, false, "bias of f_x"},
      {"accel_bias_y", "m/s^2", kAbsolute | kOffset, kAllPlants, true, false, "bias of f_y"},
      {"accel_bias_z", "m/s^2", kAbsolute | kOffset, kAllPlants, true, false, "bias of f_z"},
      {"gyro_bias_x", "rad/s", kAbsolute | kOffset, kAllPlants, true, false, "bias of w_x"},
      {"gyro_bias_y", "rad/s", kAbsolute | kOffset, kAllPlants, true, false, "bias of w_y"},
      {"gyro_bias_z", "rad/s", kAbsolute | kOffset, kAllPlants, true, false, "bias of w_z"},
      {"speed", "km/h", kFactor | kAbsolute | kOffset, kAllPlants, false, true, "initial and target speed"},
  };
  return k;
}

const char* to_string(DistributionKind k) {
  switch (k) {
    case DistributionKind::uniform: return "uniform";
    case DistributionKind::normal: return "normal";
    case DistributionKind::truncated_normal: return "truncated_normal";
    default: return "lognormal";
  }
}

const char* to_string(ApplyMode m) {
  switch (m) {
    case ApplyMode::factor: return "factor";
    case ApplyMode::absolute: return "absolute";
    default: return "offset";
  }
}

std::string content_hash(const std::string& bytes) {
  std::uint64_t h = 14695981039346656037ull;  // FNV-1a 64 offset basis
  for (unsigned char c : bytes) {
    h ^= c;
    h *= 1099511628211ull;  // FNV-1a 64 prime
  }
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

namespace {

std::string names_of(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : ", ") + x;
  return s;
}

std::vector<std::string> modes_of(const ParameterInfo& p) {
  std::vector<std::string> m;
  for (ApplyMode a : {ApplyMode::factor, ApplyMode::absolute, ApplyMode::offset})
    if (p.modes & (1u << static_cast<int>(a))) m.push_back(to_string(a));
  return m;
}

/// Standard normal CDF.
double Phi(double x) { return 0.5 * std::erfc(-x / std::sqrt(2.0)); }

/// The distribution keys of one parameter table; values must suit the mode (a factor, or an
/// absolute value of a positive quantity, must be drawn > 0 with certainty).
Distribution read_distribution(const TomlReader& t, bool positive) {
  const std::string kind = t.choice("distribution", {"uniform", "normal", "truncated_normal", "lognormal"});
  Distribution d;
  const Range lo_range = positive ? Range::positive() : Range::any();
  if (kind == "uniform") {
    d.kind = DistributionKind::uniform;
    d.lo = t.number("min", lo_range);
    d.hi = t.number("max", Range::any());
    if (!(d.hi > d.lo)) t.fail("max", "must be greater than min");
  } else if (kind == "normal") {
    d.kind = DistributionKind::normal;
    if (positive) t.fail("distribution", "'normal' can draw values <= 0 here; allowed: truncated_normal with min > 0, uniform, lognormal");
    d.a = t.number("mean", Range::any());
    d.b = t.number("sd", Range::positive());
  } else if (kind == "truncated_normal") {
    d.kind = DistributionKind::truncated_normal;
    d.a = t.number("mean", Range::any());
    d.b = t.number("sd", Range::positive());
    d.lo = t.number("min", lo_range);
    d.hi = t.number("max", Range::any());
    if (!(d.hi > d.lo)) t.fail("max", "must be greater than min");
    // Rejection sampling (bridge/campaign sampling): keep its expected tries per draw below 100.
    const double kept = Phi((d.hi - d.a) / d.b) - Phi((d.lo - d.a) / d.b);
    if (!(kept >= 0.01))
      t.fail("min", "the interval [min, max] keeps " + std::to_string(100.0 * kept) +
                        " % of the normal; allowed: at least 1 %");
  } else {
    d.kind = DistributionKind::lognormal;
    d.a = t.number("mu", Range::any());
    d.b = t.number("sigma", Range::positive());
  }
  return d;
}

UncertainParameter read_parameter(const TomlReader& t, std::size_t index, const Campaign& c) {
  const ParameterInfo& info = campaign_parameters()[index];
  UncertainParameter p;
  p.index = index;
  p.name = info.name;
  const std::vector<std::string> modes = modes_of(info);
  const std::string mode = t.choice("apply", modes);
  p.mode = mode == "factor" ? ApplyMode::factor : mode == "absolute" ? ApplyMode::absolute : ApplyMode::offset;
  for (const std::string& plant : c.plants) {
    std::size_t k = 0;
    while (kCampaignPlants[k] != plant) ++k;
    if (!(info.plants & (1u << k)))
      t.fail("apply", std::string("plant '") + plant + "' does not apply " + info.name + " (" + info.what +
                          "); allowed: drop the parameter or the plant (docs/campaigns.md, Parameters)");
  }
  p.dist = read_distribution(t, p.mode == ApplyMode::factor || (p.mode == ApplyMode::absolute && info.positive));
  return p;
}

std::vector<std::string> string_list(const TomlReader& t, const std::string& key,
                                     const std::vector<std::string>* allowed) {
  // TomlReader has no string-array getter: an array of strings is read as one comma-free string each.
  const std::string joined = t.string(key);
  std::vector<std::string> out;
  std::stringstream ss(joined);
  std::string item;
  while (std::getline(ss, item, ',')) {
    const auto b = item.find_first_not_of(' '), e = item.find_last_not_of(' ');
    if (b == std::string::npos) t.fail(key, "empty entry in '" + joined + "'");
    item = item.substr(b, e - b + 1);
    if (allowed && std::find(allowed->begin(), allowed->end(), item) == allowed->end())
      t.fail(key, "'" + item + "' is not known; allowed: " + names_of(*allowed));
    if (std::find(out.begin(), out.end(), item) != out.end()) t.fail(key, "'" + item + "' is listed twice");
    out.push_back(item);
  }
  return out;
}

}  // namespace

Campaign load_campaign_from_string(const std::string& text, const std::string& source_name) {
  TomlReader root = TomlReader::from_string(text, source_name);
  Campaign c;
  c.file = source_name;
  c.hash = content_hash(text);
  const TomlReader t = root.table("campaign");
  c.name = t.string("name");
  c.scenarios = string_list(t, "scenarios", nullptr);
  c.scenario_dir = t.string_or("scenario_dir", c.scenario_dir);
  c.plants = string_list(t, "plants", &kCampaignPlants);
  c.settings = string_list(t, "settings", nullptr);  // names checked against the suite's table (bridge/campaign)
  c.draws = t.integer("draws", 1, 100000000);
  c.seed = static_cast<std::uint64_t>(t.integer("seed", 0, std::numeric_limits<std::int64_t>::max()));
  c.duration = t.number_or("duration", 0.0, Range::positive(), "s");
  if (const auto in = root.optional_table("inputs")) {
    c.paper_sensors = in->string_or("paper_sensors", c.paper_sensors);
    c.imu_sensors = in->string_or("imu_sensors", c.imu_sensors);
    c.weights = in->string_or("weights", c.weights);
    c.kalman_weights = in->string_or("kalman_weights", c.kalman_weights);
    c.paper_augmentation = in->string_or("paper_augmentation", c.paper_augmentation);
    c.imu_augmentation = in->string_or("imu_augmentation", c.imu_augmentation);
    c.danger_thresholds = in->string_or("danger_thresholds", c.danger_thresholds);
  }
  if (const auto ps = root.optional_table("parameters")) {
    const auto& cat = campaign_parameters();
    for (std::size_t i = 0; i < cat.size(); ++i)
      if (const auto pt = ps->optional_table(cat[i].name)) c.parameters.push_back(read_parameter(*pt, i, c));
  }
  root.reject_unknown_keys();  // an unknown parameter name is refused here, listing the catalogue
  return c;
}

Campaign load_campaign(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "", "cannot read the file");
  std::ostringstream ss;
  ss << in.rdbuf();
  return load_campaign_from_string(ss.str(), path);
}

}  // namespace moto::io
