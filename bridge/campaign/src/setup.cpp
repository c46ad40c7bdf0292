// Campaign setup: moto/campaign/setup.hpp.
#include "moto/campaign/setup.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "moto/io/input_error.hpp"
#include "moto/io/path_resolve.hpp"
#include "moto/io/sensor_loader.hpp"
#include "moto/io/weights_loader.hpp"
#include "moto/io/augmentation_loader.hpp"
#include "moto/suite/paper_suite.hpp"
#include "settings.hpp"  // the suite's settings table (bridge/suite/src)
#ifdef MOTO_HAVE_SIMBODY
#include "moto/danger/thresholds_loader.hpp"
#endif

namespace moto::campaign {

namespace fs = std::filesystem;

namespace {

/// Input path of the campaign at `key`, looked up from the campaign file's directory upwards,
/// then from the working directory upwards.
std::string find_input(const io::Campaign& c, const std::string& given, const std::string& key) {
  io::PathLookup l = io::find_upwards(given, fs::absolute(c.file).parent_path().string());
  if (!l.found) l = io::find_upwards_from_cwd(given);
  if (!l.found) throw InputError(c.file, key, "'" + given + "' not found from the campaign file's or the working directory upwards");
  return *l.found;
}

/// A scenario file (*.toml) as given, or the scenario of that [scenario] name in c.scenario_dir.
rider::Scenario find_scenario(const io::Campaign& c, const std::string& entry) {
  if (fs::path(entry).extension() == ".toml") return rider::load_scenario(find_input(c, entry, "campaign.scenarios"));
  const std::string dir = find_input(c, c.scenario_dir, "campaign.scenario_dir");
  std::vector<std::string> files;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.is_regular_file() && e.path().extension() == ".toml") files.push_back(e.path().string());
  std::sort(files.begin(), files.end());
  std::string names;
  for (const auto& f : files) {
    rider::Scenario s = rider::load_scenario(f);
    if (s.name == entry) return s;
    names += (names.empty() ? "" : ", ") + s.name;
  }
  throw InputError(c.file, "campaign.scenarios", "no scenario '" + entry + "' in " + dir + "; allowed: " + names + " or a *.toml file");
}

/// The settings of the campaign against the suite's table, and the IMU parameters against them.
void check_settings(const io::Campaign& c) {
  std::string all, on_imu;  // the table's names, and those of its settings on the IMU set
  for (const std::string& n : suite::setting_names()) {
    all += (all.empty() ? "" : ", ") + n;
    if (suite::find_setting(n)->imu) on_imu += (on_imu.empty() ? "" : ", ") + n;
  }
  bool any_imu = false;
  for (const std::string& name : c.settings) {
    const suite::SettingSpec* spec = suite::find_setting(name);
    if (!spec) throw InputError(c.file, "campaign.settings", "'" + name + "' is not a setting of the suite; allowed: " + all);
    any_imu = any_imu || spec->imu;
  }
  for (const io::UncertainParameter& p : c.parameters)
    if (io::campaign_parameters()[p.index].imu && !any_imu)
      throw InputError(c.file, "parameters." + p.name + ".apply",
                       p.name + " acts on the IMU sensors only; allowed: with a setting on the IMU set (" + on_imu +
                           ") in campaign.settings");
}

/// The suite's designs (suite::design_all, on the suite's schedule speeds 30..130 km/h) for the
/// scenarios. Not the danger benchmark's 10..160 km/h grid: the augmented designs of imu+aug are
/// not detectable at 10 km/h (the resistance states), and one grid serves every setting.
void design_observers(Setup& su) {
  const io::Campaign& c = su.campaign;
  // The campaign's own settings (checked in check_settings), so that imu+aug's design weights are
  // read only when that setting runs, found like the campaign's other inputs.
  suite::SuiteOptions opt;
  opt.settings.clear();
  for (const std::string& name : c.settings) opt.settings.push_back(suite::find_setting(name)->id);
  if (std::find(opt.settings.begin(), opt.settings.end(), suite::Setting::imu_aug) != opt.settings.end())
    opt.imu_aug_weights = find_input(c, opt.imu_aug_weights, "campaign.settings");
  const obs::Augmentation paper_aug = io::load_augmentation(find_input(c, c.paper_augmentation, "inputs.paper_augmentation"));
  const obs::Augmentation imu_aug = io::load_augmentation(find_input(c, c.imu_augmentation, "inputs.imu_augmentation"));
  auto d = std::make_shared<std::map<std::string, suite::VehicleDesigns>>();
  suite::design_all(su.scenarios, opt, su.paper_set, su.imu_set, paper_aug, imu_aug,
                    io::load_weights(find_input(c, c.weights, "inputs.weights")),
                    io::load_weights(find_input(c, c.kalman_weights, "inputs.kalman_weights")), *d,
                    [](const std::string&) {});
  su.designs = d;
}

/// One scenario of the campaign, checked: observer benchmark ([estimation]) or danger ([danger])
/// scenarios, closed-loop; a danger scenario without [estimation] gets the loader's defaults
/// (fixed gains at the scenario speed) and, for its danger scoring, IMU settings only.
rider::Scenario campaign_scenario(const io::Campaign& c, const std::string& entry) {
  rider::Scenario s = find_scenario(c, entry);
  if (!s.estimation.present && !s.danger.present)
    throw InputError(c.file, "campaign.scenarios", s.file + " has neither [estimation] nor [danger]; allowed: observer-benchmark or danger scenarios");
  if (s.type == rider::ManoeuvreType::replay) throw InputError(c.file, "campaign.scenarios", s.file + " is a replay; allowed: closed-loop manoeuvres (the speed is drawn)");
  if (!s.estimation.present) s.estimation.design_speed = s.speed;  // the [estimation] default (docs/scenario_file.md)
  if (s.danger.present)
    for (const std::string& name : c.settings)
      if (!uses_imu(name))
        throw InputError(c.file, "campaign.settings", "'" + name + "' observes the paper set, but the danger monitor of " + s.name +
                                                          " reads the IMU; allowed: settings on the IMU set with danger scenarios");
  if (c.duration > 0.0) s.duration = c.duration;
  return s;
}

}  // namespace

Setup make_setup(const std::string& campaign_file) {
  Setup su;
  su.campaign = io::load_campaign(campaign_file);
  const io::Campaign& c = su.campaign;
  check_settings(c);
  for (const std::string& p : c.plants) {
    try {
      su.plants.push_back(runs::parse_plant_kind(p));
    } catch (const std::invalid_argument& e) {
      throw InputError(c.file, "campaign.plants", e.what());
    }
  }
  bool danger = false;
  for (const std::string& e : c.scenarios) {
    rider::Scenario s = campaign_scenario(c, e);
    for (const auto& o : su.scenarios)
      if (o.name == s.name) throw InputError(c.file, "campaign.scenarios", "'" + s.name + "' is listed twice");
    danger = danger || s.danger.present;
    su.scenarios.push_back(std::move(s));
  }
#ifdef MOTO_HAVE_SIMBODY
  if (danger) su.danger_thresholds = danger::load_thresholds(find_input(c, c.danger_thresholds, "inputs.danger_thresholds"));
#else
  if (danger) throw InputError(c.file, "campaign.scenarios", "danger scenarios need the realistic plant; this build has no Simbody");
#endif
  if (danger && (su.plants.size() != 1 || su.plants[0] != runs::PlantKind::realistic))
    throw InputError(c.file, "campaign.plants", "danger scenarios are judged on the realistic plant's truth only; allowed: \"realistic\"");
  su.paper_set = io::load_sensor_set(find_input(c, c.paper_sensors, "inputs.paper_sensors"));
  su.imu_set = io::load_sensor_set(find_input(c, c.imu_sensors, "inputs.imu_sensors"));
  for (const auto& s : su.scenarios)
    for (const SensorSet* set : {&su.paper_set, &su.imu_set})
      if (std::abs(set->rate_hz - s.sample_rate) > 1e-9 * s.sample_rate)
        throw InputError(c.file, "campaign.scenarios", s.name + ": sample rate " + std::to_string(s.sample_rate) +
                                                           " Hz differs from sensor set '" + set->name + "'");
  design_observers(su);
  return su;
}

bool uses_imu(const std::string& setting) {
  const suite::SettingSpec* spec = suite::find_setting(setting);
  if (!spec) throw std::invalid_argument("no setting '" + setting + "'");
  return spec->imu;
}

std::unique_ptr<obs::Observer> make_observer(const Setup& su, const rider::Scenario& s, const std::string& setting,
                                             const State& X0, const bridge::RideSensors& ride) {
  const suite::SettingSpec* spec = suite::find_setting(setting);
  if (!spec) throw std::invalid_argument("no setting '" + setting + "'");
  std::string description;  // the suite's one-line text; a campaign's results carry the setting name
  return spec->make({su.designs->at(s.vehicle_file), s, X0, &ride}, description);
}

}  // namespace moto::campaign
