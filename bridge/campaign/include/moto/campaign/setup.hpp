// What every draw of a campaign shares, built once and read-only afterwards (so draws can run on
// parallel threads): the campaign file, its nominal scenarios, the nominal sensor sets, the plants
// and the observer designs on the NOMINAL vehicle (docs/campaigns.md, "What a draw is").
#pragma once

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "moto/estimator/observer/design.hpp"
#include "moto/estimator/observer/observer.hpp"
#include "moto/estimator/observer/schedule.hpp"
#include "moto/io/campaign_loader.hpp"
#include "moto/rider/scenario.hpp"
#include "moto/runs/plant_kind.hpp"

namespace moto::campaign {

/// The paper suite's observer designs for one vehicle file (bridge/suite: fixed `paper` gain per
/// design speed, gain schedules on the paper and IMU sets; continuous observers).
struct Designs {
  std::map<long, obs::ObserverDesign> fixed_paper;  ///< key: design speed [mm/s]
  obs::GainSchedule schedule_paper, schedule_imu;
};

struct Setup {
  io::Campaign campaign;
  std::vector<rider::Scenario> scenarios;  ///< nominal, in campaign order (duration override applied)
  std::vector<runs::PlantKind> plants;
  SensorSet paper_set, imu_set;            ///< nominal sets (the observers' and the draws' start)
  std::map<std::string, Designs> designs;  ///< key: vehicle file
};

/// Loads the campaign file and everything it names, and designs the observers. Relative input
/// paths are looked up from the working directory upwards (moto::io::find_upwards). Throws
/// moto::InputError naming the campaign file and key (or the bad input file).
Setup make_setup(const std::string& campaign_file);

/// The observer of `setting` ("paper", "corrected", "imu") for scenario s, as the paper suite
/// builds it (docs/paper_suite.md): nominal vehicle, the setting's gain.
std::unique_ptr<obs::Observer> make_observer(const Setup& su, const rider::Scenario& s, const std::string& setting);

}  // namespace moto::campaign
