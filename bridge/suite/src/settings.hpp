// The observer settings of the suite (internal to moto::suite): ONE table (settings.cpp) that says,
// per Setting, its name, its sensor set, whether its measurements carry noise and bias, and how its
// observer is built from the shared designs. Adding a setting: an enum value in paper_suite.hpp and
// one row of the table (and, if it needs new constant data, a member of VehicleDesigns).
#pragma once

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "moto/bridge/standstill_calibration.hpp"
#include "moto/estimator/observer/augmentation.hpp"
#include "moto/estimator/observer/kalman_augmented_model.hpp"
#include "moto/estimator/observer/kalman_model.hpp"
#include "moto/estimator/observer/observer.hpp"
#include "moto/estimator/observer/schedule.hpp"
#include "moto/suite/paper_suite.hpp"

namespace moto::suite {

/// Observer designs shared by all jobs of one vehicle file (constant after construction).
struct VehicleDesigns {
  std::map<long, obs::ObserverDesign> fixed_paper;  ///< paper sensors, paper profile; key: speed_key
  std::map<long, obs::ObserverDesign> fixed_imu;    ///< IMU sensors, corrected profile; key: speed_key
  obs::GainSchedule schedule_paper, schedule_imu;   ///< corrected profile
  std::shared_ptr<const obs::JourdainKalmanModel> kalman;  ///< IMU set, corrected profile, the Kalman weights' Q, R
  /// The Kalman models' vehicle, obs::kalman_vehicle(p, kalman_w): their tyres (crown radii), for the descriptions.
  VehicleParams kalman_vehicle;
  Eigen::MatrixXd P0;  ///< 14 x 14 prior covariance of the Kalman filters [state units^2]
  /// The model of the settings ekf, ukf: `kalman` itself, or with the Kalman weights' heave mode the
  /// 16-state obs::HeaveKalmanModel on it (docs/observer.md sec. 12.4), with its prior P0_filter
  /// (P0, then the heave's heave_prior_scale squared).
  std::shared_ptr<const obs::KalmanModel> kalman_filter;
  Eigen::MatrixXd P0_filter;
  /// Settings ekf+aug, ukf+aug: the Kalman model with the IMU-bias states of
  /// SuiteOptions::kalman_bias_augmentation and its (14 + k) x (14 + k) prior, diag(N^2, b_max^2)
  /// (augmented_prior_scale, docs/observer.md sec. 10.8), before a standstill calibration of the run.
  std::shared_ptr<const obs::AugmentedJourdainKalmanModel> kalman_aug;
  Eigen::MatrixXd P0_aug;
  std::string kalman_aug_file;  ///< its file as given (SuiteOptions::kalman_bias_augmentation), for the descriptions
  /// Settings paper+aug, imu+aug: discrete augmented designs at the sensor rate, one per schedule
  /// speed, corrected profile (docs/observer.md sec. 11).
  std::vector<obs::AugmentedDesign> aug_paper, aug_imu;
  /// Their model vehicles, obs::with_resistance_prior of the scenario's vehicle and the augmentation
  /// (the vehicle itself without a rolling-resistance prior, docs/observer.md sec. 11.7): the designs'
  /// and the normal-load estimates' (normal_load_metrics.hpp).
  VehicleParams aug_paper_vehicle, aug_imu_vehicle;
};

/// The bias augmentation of ekf+aug, ukf+aug for callers without a ride's sensor model (ImuSettingObservers,
/// the danger benchmark): the three biases without a standstill calibration (docs/observer.md sec. 10.8).
constexpr const char* kUncalibratedKalmanBiasFile = "data/augmentation/kalman_imu_bias.toml";

/// The states of ekf+aug, ukf+aug in words: obs::describe of the bias augmentation the Kalman
/// model loaded (VehicleDesigns::kalman_aug) on its sensor set, e.g. "the w_y, f_z biases and the
/// longitudinal specific-force offset, f_x bias plus g times a static pitch", followed by the
/// standstill calibration's words when the file has one (obs::AugmentationText::calibration).
std::string kalman_aug_states(const VehicleDesigns& d);

/// Design speed key: the speed in mm/s.
long speed_key(double V);

/// What a setting's observer is built from.
struct ObserverInputs {
  const VehicleDesigns& designs;
  const rider::Scenario& scenario;
  const State& X0;  ///< the prior (paper initial estimate)
  /// The ride's sensor model (its set, rate, noise seed), for an augmentation's standstill calibration
  /// (docs/observer.md sec. 11.9); null: a calibrated augmentation is refused.
  const bridge::RideSensors* ride = nullptr;
};

/// The input files of the suite a setting's observer is built from (bit flags of
/// SettingSpec::inputs; RunSummary::inputs, metrics.json "inputs"), named by their SuiteOptions
/// field (input_key).
enum InputFlag : unsigned {
  in_paper_sensors = 1u << 0,
  in_imu_sensors = 1u << 1,
  in_weights = 1u << 2,
  in_kalman_weights = 1u << 3,
  in_paper_augmentation = 1u << 4,
  in_imu_augmentation = 1u << 5,
  in_imu_aug_weights = 1u << 6,
  in_kalman_bias_augmentation = 1u << 7,  ///< SuiteOptions::kalman_bias_augmentation (no campaign key)
};
/// The key of one flag: "paper_sensors", ..., "imu_aug_weights", "kalman_bias_augmentation".
const char* input_key(InputFlag f);

struct SettingSpec {
  Setting id;
  const char* name;
  bool imu;  ///< IMU set with its noise and bias synthesized; else the paper set, noise-free
  /// The observer and its one-line description.
  std::unique_ptr<obs::Observer> (*make)(const ObserverInputs& in, std::string& description);
  unsigned inputs;  ///< InputFlag bits: the files the observer is built from
};

/// The table row of a setting.
const SettingSpec& setting_spec(Setting s);
/// The table row named `name` ("paper", ..., "ukf+aug"), or nullptr.
const SettingSpec* find_setting(const std::string& name);
/// Every setting's name, in table order (for "allowed: ..." lists).
std::vector<std::string> setting_names();

/// Designs every setting may need for the scenarios' vehicle files (schedules once per vehicle,
/// fixed gains once per design speed, from the Luenberger weights `w`), the Kalman model (from
/// `kalman_w`: the process and measurement noise of the filters, data/weights/kalman.toml by
/// default, docs/observer.md sec. 10.7) and the augmented schedules of the disturbance states
/// paper_aug (paper set, weights `w`) and, when imu+aug is in opt.settings, imu_aug (IMU set,
/// opt.imu_aug_weights; InputError if missing), and the Kalman model with the IMU-bias states
/// (opt.kalman_bias_augmentation, found upwards from the working directory, load_kalman_bias_augmentation);
/// progress through `say`.
void design_all(const std::vector<rider::Scenario>& scenarios, const SuiteOptions& opt, const SensorSet& paper_set,
                const SensorSet& imu_set, const obs::Augmentation& paper_aug, const obs::Augmentation& imu_aug,
                const obs::DesignWeights& w, const obs::DesignWeights& kalman_w,
                std::map<std::string, VehicleDesigns>& out,
                const std::function<void(const std::string&)>& say);

}  // namespace moto::suite
