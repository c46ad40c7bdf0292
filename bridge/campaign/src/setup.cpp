// Campaign setup: moto/campaign/setup.hpp.
#include "moto/campaign/setup.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "moto/estimator/units.hpp"
#include "moto/io/input_error.hpp"
#include "moto/io/path_resolve.hpp"
#include "moto/io/sensor_loader.hpp"
#include "moto/io/weights_loader.hpp"
#include "moto/suite/paper_suite.hpp"

namespace moto::campaign {

namespace fs = std::filesystem;

namespace {

long speed_key(double V) { return std::lround(V * 1000.0); }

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

void design_all(Setup& su, const obs::DesignWeights& w) {
  std::vector<double> grid;  // the paper suite's schedule speeds
  for (double v : suite::SuiteOptions{}.schedule_speeds_kph) grid.push_back(units::kph_to_mps(v));
  obs::DesignOptions dopt;
  dopt.rate_hz = 0.0;  // continuous observers, as in the suite
  const auto& st = su.campaign.settings;
  auto has = [&](const char* n) { return std::find(st.begin(), st.end(), n) != st.end(); };
  for (const auto& s : su.scenarios) {
    Designs& d = su.designs[s.vehicle_file];
    if (has("corrected") && d.schedule_paper.designs.empty())
      d.schedule_paper = obs::design_schedule(s.nominal_vehicle, ModelConfig{}, su.paper_set, grid, w, dopt);
    if (has("imu") && d.schedule_imu.designs.empty())
      d.schedule_imu = obs::design_schedule(s.nominal_vehicle, ModelConfig{}, su.imu_set, grid, w, dopt);
    const long key = speed_key(s.estimation.design_speed);
    if (has("paper") && !d.fixed_paper.count(key))
      d.fixed_paper.emplace(key, obs::design_observer(s.nominal_vehicle, ModelConfig::paper(), su.paper_set,
                                                      s.estimation.design_speed, w, dopt));
  }
}

}  // namespace

Setup make_setup(const std::string& campaign_file) {
  Setup su;
  su.campaign = io::load_campaign(campaign_file);
  const io::Campaign& c = su.campaign;
  for (const std::string& p : c.plants) {
    try {
      su.plants.push_back(runs::parse_plant_kind(p));
    } catch (const std::invalid_argument& e) {
      throw InputError(c.file, "campaign.plants", e.what());
    }
  }
  for (const std::string& e : c.scenarios) {
    rider::Scenario s = find_scenario(c, e);
    if (!s.estimation.present) throw InputError(c.file, "campaign.scenarios", s.file + " has no [estimation] table; allowed: observer-benchmark scenarios");
    if (s.type == rider::ManoeuvreType::replay) throw InputError(c.file, "campaign.scenarios", s.file + " is a replay; allowed: closed-loop manoeuvres (the speed is drawn)");
    if (c.duration > 0.0) s.duration = c.duration;
    for (const auto& o : su.scenarios)
      if (o.name == s.name) throw InputError(c.file, "campaign.scenarios", "'" + s.name + "' is listed twice");
    su.scenarios.push_back(std::move(s));
  }
  su.paper_set = io::load_sensor_set(find_input(c, c.paper_sensors, "inputs.paper_sensors"));
  su.imu_set = io::load_sensor_set(find_input(c, c.imu_sensors, "inputs.imu_sensors"));
  for (const auto& s : su.scenarios)
    for (const SensorSet* set : {&su.paper_set, &su.imu_set})
      if (std::abs(set->rate_hz - s.sample_rate) > 1e-9 * s.sample_rate)
        throw InputError(c.file, "campaign.scenarios", s.name + ": sample rate " + std::to_string(s.sample_rate) +
                                                           " Hz differs from sensor set '" + set->name + "'");
  design_all(su, io::load_weights(find_input(c, c.weights, "inputs.weights")));
  return su;
}

std::unique_ptr<obs::Observer> make_observer(const Setup& su, const rider::Scenario& s, const std::string& setting) {
  const Designs& d = su.designs.at(s.vehicle_file);
  if (setting == "paper") return std::make_unique<obs::LinearObserver>(d.fixed_paper.at(speed_key(s.estimation.design_speed)));
  const obs::GainSchedule& g = setting == "imu" ? d.schedule_imu : d.schedule_paper;
  return std::make_unique<obs::ScheduledObserver>(s.nominal_vehicle, ModelConfig{}, g);
}

}  // namespace moto::campaign
