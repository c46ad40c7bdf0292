// The suite's input-file options (suite_options.hpp).
#include "suite_options.hpp"

#include <filesystem>
#include <iterator>
#include <string>

#include "moto/io/augmentation_loader.hpp"
#include "moto/io/input_error.hpp"
#include "moto/io/path_resolve.hpp"
#include "moto/io/sensor_loader.hpp"
#include "moto/io/weights_loader.hpp"
#include "output_directory.hpp"

namespace moto::cli {

namespace {

struct InputOption {
  SuiteInput id;
  const char* option;
  std::string suite::SuiteOptions::*field;
  const char* selects;                 ///< help: what the file is and which settings read it
  void (*read)(const std::string& f);  ///< its loader (throws InputError naming the file)
};

void read_sensors(const std::string& f) { io::load_sensor_set(f); }
void read_weights(const std::string& f) { io::load_weights(f); }
void read_augmentation(const std::string& f) { io::load_augmentation(f); }
void read_kalman_augmentation(const std::string& f) { suite::load_kalman_bias_augmentation(f); }

/// THE table, in SuiteInput order (the settings each file serves: bridge/suite/src/settings.cpp).
constexpr InputOption kOptions[] = {
    {SuiteInput::paper_sensors, "--sensors-paper", &suite::SuiteOptions::paper_sensors,
     "Sensor-set file of the paper-set settings (paper, corrected, paper+aug)", read_sensors},
    {SuiteInput::imu_sensors, "--sensors-imu", &suite::SuiteOptions::imu_sensors,
     "Sensor-set file of the IMU settings (imu, ekf, ukf, fixed, extended and the +aug ones on the IMU)", read_sensors},
    {SuiteInput::weights, "--weights", &suite::SuiteOptions::weights,
     "Design weights file of the Luenberger gains (every Luenberger setting but imu+aug)", read_weights},
    {SuiteInput::kalman_weights, "--kalman-weights", &suite::SuiteOptions::kalman_weights,
     "Process and measurement noise (Q, R) of the EKF and UKF (ekf, ukf, ekf+aug, ukf+aug)", read_weights},
    {SuiteInput::paper_augmentation, "--paper-augmentation", &suite::SuiteOptions::paper_augmentation,
     "Augmentation file of setting paper+aug: its disturbance states (docs/observer.md sec. 11)", read_augmentation},
    {SuiteInput::imu_augmentation, "--imu-augmentation", &suite::SuiteOptions::imu_augmentation,
     "Augmentation file of setting imu+aug: its disturbance states, optional prior and adaptation (docs/observer.md sec. 11)",
     read_augmentation},
    {SuiteInput::imu_aug_weights, "--imu-aug-weights", &suite::SuiteOptions::imu_aug_weights,
     "Design weights file of setting imu+aug's base gains (docs/observer.md sec. 11)", read_weights},
    {SuiteInput::kalman_bias_augmentation, "--kalman-bias-augmentation", &suite::SuiteOptions::kalman_bias_augmentation,
     "Augmentation file of settings ekf+aug, ukf+aug: the filters' IMU-bias states, optional standstill calibration "
     "(docs/observer.md sec. 10.8)",
     read_kalman_augmentation},
};

// row() indexes kOptions by the enum's value: one row per SuiteInput, in its order.
constexpr bool rows_in_enum_order() {
  for (std::size_t i = 0; i < std::size(kOptions); ++i)
    if (static_cast<std::size_t>(kOptions[i].id) != i) return false;
  return true;
}
static_assert(std::size(kOptions) == static_cast<std::size_t>(SuiteInput::kalman_bias_augmentation) + 1 && rows_in_enum_order(),
              "kOptions: one row per SuiteInput, in the enum's order");

const InputOption& row(SuiteInput id) { return kOptions[static_cast<int>(id)]; }

}  // namespace

void add_suite_input_options(CLI::App& cmd, suite::SuiteOptions& opt, const std::vector<SuiteInput>& inputs) {
  for (SuiteInput id : inputs) {
    const InputOption& o = row(id);
    cmd.add_option(o.option, opt.*o.field,
                   std::string(o.selects) + "; a relative path is found from the working directory upwards; UTF-8 only")
        ->capture_default_str();
  }
}

void check_suite_inputs(const suite::SuiteOptions& opt, const std::vector<SuiteInput>& inputs) {
  for (SuiteInput id : inputs) {
    const InputOption& o = row(id);
    const std::string& given = opt.*o.field;
    require_utf8_path(o.option, given);  // output_directory.hpp
    const io::PathLookup l = io::find_upwards_from_cwd(given);
    if (!l.found)
      throw InputError(o.option, "", given + ": not found" +
                                         (std::filesystem::path(given).is_absolute() ? "" : " in the working directory or any parent"));
    try {
      o.read(*l.found);
    } catch (const InputError& e) {
      throw InputError(o.option, "", e.what());  // "<option>: <file>: <key>: <message>"
    }
  }
}

}  // namespace moto::cli
