// What every draw of a campaign shares, built once and read-only afterwards (so draws can run on
// parallel threads): the campaign file, its nominal scenarios, the nominal sensor sets, the plants
// and the observer designs on the NOMINAL vehicle (docs/campaigns.md, "What a draw is"). The
// observers are the paper suite's: its settings table (bridge/suite/src/settings.hpp) names them,
// designs them and builds them, so a campaign can name every setting the suite knows.
#pragma once

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "moto/bridge/standstill_calibration.hpp"
#include "moto/estimator/danger/thresholds.hpp"
#include "moto/estimator/observer/observer.hpp"
#include "moto/io/campaign_loader.hpp"
#include "moto/rider/scenario.hpp"
#include "moto/runs/plant_kind.hpp"

namespace moto::suite {
struct VehicleDesigns;  // bridge/suite/src/settings.hpp
}

namespace moto::campaign {

struct Setup {
  io::Campaign campaign;
  std::vector<rider::Scenario> scenarios;  ///< nominal, in campaign order (duration override applied)
  std::vector<runs::PlantKind> plants;
  SensorSet paper_set, imu_set;            ///< nominal sets (the observers' and the draws' start)
  /// The suite's designs per vehicle file (suite::design_all), shared read-only by copies of the setup.
  std::shared_ptr<const std::map<std::string, suite::VehicleDesigns>> designs;
  /// The danger monitor's thresholds, loaded when a scenario has a [danger] table (docs/danger.md).
  std::optional<danger::DangerThresholds> danger_thresholds;
};

/// Loads the campaign file and everything it names, checks the setting names against the suite's
/// table, and designs the observers. Relative input paths are looked up from the campaign file's
/// directory upwards, then from the working directory upwards (moto::io::find_upwards). Throws
/// moto::InputError naming the campaign file and key (or the bad input file).
Setup make_setup(const std::string& campaign_file);

/// True when `setting` (a name of the suite's table) observes the IMU set with its noise and bias
/// synthesized; false for the noise-free paper-set settings.
bool uses_imu(const std::string& setting);

/// The observer of `setting` for scenario s with prior X0, built by the suite's table row
/// (nominal vehicle, the setting's gain or filter; docs/paper_suite.md); ride: the run's sensor model
/// (for an augmentation's standstill calibration, docs/observer.md sec. 11.9).
std::unique_ptr<obs::Observer> make_observer(const Setup& su, const rider::Scenario& s, const std::string& setting,
                                             const State& X0, const bridge::RideSensors& ride);

}  // namespace moto::campaign
