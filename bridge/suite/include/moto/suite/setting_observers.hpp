// The observers of the suite's IMU settings for a caller outside the suite (`moto danger`): the
// same table (bridge/suite/src/settings.cpp) and the same designs as `moto paper` and
// `moto observers`, so one setting name means one observer everywhere, with one exception: make()
// has no ride's sensor model, so ekf+aug and ukf+aug here run the three-bias file without a standstill
// calibration (data/augmentation/kalman_imu_bias.toml), not the suite's default six biases with one
// (docs/observer.md sec. 10.8).
#pragma once

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "moto/estimator/observer/observer.hpp"
#include "moto/estimator/observer/weights.hpp"
#include "moto/estimator/sensors.hpp"
#include "moto/rider/scenario.hpp"
#include "moto/suite/paper_suite.hpp"

namespace moto::suite {

struct VehicleDesigns;

/// The table name of a setting ("imu", "ekf", "ukf", "fixed", "extended", ...); throws
/// std::invalid_argument naming the allowed names.
Setting parse_setting(const std::string& name);

/// Designs of `settings`, each one that needs only the IMU set and no augmentation (imu, ekf, ukf,
/// fixed, extended; else std::invalid_argument), once per vehicle file of `scenarios`: the IMU
/// gain schedule at `schedule_kph` [km/h] from the Luenberger weights `w`, the Jourdain Kalman
/// model and its P0 from the Kalman weights `kalman_w`, and (fixed, extended) the fixed IMU gain
/// at each scenario's design speed: design_all's designs. Constant after construction; make()
/// may be called from several threads.
class ImuSettingObservers {
 public:
  ImuSettingObservers(const std::vector<rider::Scenario>& scenarios, const SensorSet& imu_set,
                      const std::vector<double>& schedule_kph, const obs::DesignWeights& w,
                      const obs::DesignWeights& kalman_w, const std::vector<Setting>& settings);
  ~ImuSettingObservers();
  /// The observer of `s` for scenario `sc` (its vehicle file designed above) with prior X0 and its
  /// one-line description. Throws std::invalid_argument for a setting or a vehicle file not designed.
  std::unique_ptr<obs::Observer> make(Setting s, const rider::Scenario& sc, const State& X0,
                                      std::string& description) const;

 private:
  std::vector<Setting> settings_;
  std::map<std::string, std::shared_ptr<const VehicleDesigns>> designs_;  ///< key: vehicle file
};

}  // namespace moto::suite
