// The paper's experiment suite (sec. 5): every scenario of a directory (scenarios/paper)
// on each plant variant, in the observer settings of SuiteOptions, with truth, estimates, metrics, figures and
// a report; or (Report::observers) the observer benchmark on the same machinery. Constant inputs (scenarios, sensor sets, designs) are built once and shared read-only
// by parallel jobs (one job per scenario and plant); each job owns its plant, observers and files.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include "moto/bridge/metrics.hpp"
#include "moto/estimator/observer/augmentation.hpp"
#include "moto/rider/scenario.hpp"
#include "moto/runs/run_record.hpp"

namespace moto::suite {

/// Observer settings (the table of bridge/suite/src/settings.cpp; adding one: an enum value and a row).
///  - paper: paper sensor set, `paper` force profile (ModelConfig::paper()), the scenario's fixed
///    gain (designed at [estimation] design_speed_kph), continuous LinearObserver; noise-free.
///  - corrected: paper sensor set, `corrected` profile, gain schedule (ScheduledObserver, linear);
///    noise-free.
///  - imu: the IMU sensor set (data/sensors/imu.toml) with its noise and bias synthesized,
///    `corrected` profile, gain schedule.
///  - ekf, ukf: the extended / square-root unscented Kalman filter on the Jourdain model
///    (`corrected` profile), IMU set with noise and bias, Q and R from the weights file
///    (docs/observer.md sec. 10.1), prior P0 = diag(N^2).
///  - fixed: IMU set with noise and bias, `corrected` profile, the scenario's fixed gain, LinearObserver.
///  - extended: the same fixed gain in the ExtendedObserver (nonlinear model and output map).
///  - paper_aug (`paper+aug`), imu_aug (`imu+aug`): the paper or imu sensors with the disturbance
///    states of data/augmentation/{paper,imu}_aug.toml (docs/observer.md sec. 11), `corrected`
///    profile, scheduled discrete augmented observer at the sensor rate; imu+aug with noise and bias.
/// Every IMU setting of a run sees the same noise realisation (seeded by scenario, plant and "imu").
enum class Setting { paper, corrected, imu, ekf, ukf, fixed_imu, extended_imu, paper_aug, imu_aug, ekf_aug, ukf_aug };
const char* to_string(Setting);
/// `moto paper`: paper, corrected, imu, ekf, ukf, paper+aug, imu+aug, ekf+aug, ukf+aug.
const std::vector<Setting>& paper_settings();
/// `moto observers`: fixed, imu (scheduled), extended, ekf, ukf, ekf+aug, ukf+aug: the observers side by side on the IMU set.
const std::vector<Setting>& observer_settings();

/// Which report the suite writes: the paper's (claims, per-state tables, all states) or the
/// observer benchmark's (summary table, NEES, CPU time, figures of v_x, phi, F_fy, F_ry).
enum class Report { paper, observers };

struct SuiteOptions {
  std::string scenario_dir = "scenarios/paper";  ///< every *.toml in it, sorted by file name
  std::vector<std::string> only;                 ///< scenario names to run (empty: all)
  std::vector<std::string> plants;               ///< plant names (runs::parse_plant_kind; empty: runs::default_plant_kinds())
  std::string out_dir = "paper_out";
  /// Called once everything is loaded and validated, just before out_dir is first written (the
  /// CLI's OutputDirectory: makes the directory and marks the runs started). Empty: the suite
  /// makes out_dir itself (std::filesystem::create_directories).
  std::function<void()> commit_out_dir;
  std::string paper_sensors = "data/sensors/paper.toml";
  std::string imu_sensors = "data/sensors/imu.toml";
  std::string weights = "data/weights/default.toml";         ///< Luenberger design weights (gains)
  std::string kalman_weights = "data/weights/kalman.toml";  ///< Q, R of the settings ekf, ukf (docs/observer.md sec. 10.7)
  std::string paper_augmentation = "data/augmentation/paper_aug.toml";  ///< setting paper+aug
  std::string imu_augmentation = "data/augmentation/imu_aug.toml";      ///< setting imu+aug
  /// Design weights of setting imu+aug (its v_x weight, docs/observer.md sec. 11); read only when
  /// imu+aug is in `settings`, a relative path found upwards from the working directory.
  std::string imu_aug_weights = "data/weights/imu_aug.toml";
  /// The IMU-bias states of settings ekf+aug, ukf+aug (the filters' physical bias model, docs/observer.md
  /// sec. 10.8): the six biases with the standstill gyro calibration (sec. 11.9; the default since it met
  /// sec. 10.8's like-for-like criterion), or e.g. the three-bias kalman_imu_bias.toml without one. A
  /// relative path is found upwards from the working directory.
  std::string kalman_bias_augmentation = "data/augmentation/kalman_imu_bias_calibrated.toml";
  std::vector<double> schedule_speeds_kph{30, 40, 50, 60, 70, 80, 90, 100, 110, 120, 130};
  std::uint64_t seed = 20241010;  ///< base seed of the IMU noise (per run: seed_from_label)
  bool figures = true;            ///< gnuplot PNGs (gnuplot must be installed)
  int jobs = 0;                   ///< parallel jobs (0: hardware threads)
  std::vector<Setting> settings = paper_settings();  ///< observer settings of every run, in this order
  /// A model mismatch of the plant only (docs/paper_suite.md, "Reading B of the matched-plant must"):
  /// when set, the jourdain and matched plants run the scenario's vehicle with this rolling-resistance
  /// coefficient f_r [-] on both wheels (docs/model.md sec. 8.6) while every observer stays designed on
  /// the vehicle file; metrics.json records it (`plant_rolling_resistance`). Allowed: 0..0.2 (the vehicle
  /// file's range) and no realistic plant in `plants` (its tyres carry their own f_r); otherwise
  /// std::invalid_argument naming the option.
  std::optional<double> plant_rolling_resistance;
  Report report = Report::paper;
};

/// The bias augmentation of settings ekf+aug, ukf+aug from `path` (SuiteOptions::kalman_bias_augmentation):
/// io::load_augmentation, refusing what the Kalman filters do not run (docs/observer.md sec. 10.8): an
/// [adaptation] table and a rolling-resistance prior (InputError naming the file and the key). A
/// [calibration] is run (sec. 11.9): the filters' gyro-bias states start at the standstill means.
obs::Augmentation load_kalman_bias_augmentation(const std::string& path);

/// The scenario's paper claim evaluated on one run (bridge/suite/src/report_claims.cpp): the
/// verdict, the measured figure in the unit a reader compares with the claim, and the report's
/// sentence. evaluated == false: the scenario has no claim, or its reference run is missing.
struct ClaimResult {
  bool evaluated = false;
  bool met = false;
  double figure = 0.0;   ///< in `unit`: N (design_speed), % (off_design, rider_mass)
  std::string unit;      ///< "N" or "%"
  std::string detail;    ///< the report's per-scenario sentence
  std::vector<int> states;  ///< the states the figure is about (eq. (3e) indices, ascending): the report's per-scenario table
  /// Why a figure within the bound is not counted as met, and what else the verdict rests on (empty:
  /// nothing), one reason per entry: with a rolling-resistance prior the longitudinal figures are the
  /// prior's (docs/observer.md sec. 11.7), "met only at the prior's value"; a prior outside the plant's
  /// f_r is a model mismatch. The per-scenario cell writes them joined by "; ", the summary table as
  /// numbered notes (docs/paper_suite.md, "Claims summary").
  std::vector<std::string> reasons;
};

/// An input file the suite read (SuiteResult::inputs, RunSummary::inputs; metrics.json "inputs",
/// report.md): `key` the SuiteOptions field that selects it (the campaign's inputs key; campaigns
/// have none for "kalman_bias_augmentation", the bias model of ekf+aug, ukf+aug); `file` the path as
/// given; `fnv1a64` the FNV-1a 64 hash of its bytes (io::content_hash, 16 hex digits), so that a
/// reader can tell which content a figure came from.
struct InputFile {
  std::string key, file, fnv1a64;
};

/// The run's own files as InputFile, after its observer's (RunSummary::inputs; `moto danger`'s
/// summary.json): "scenario" (Scenario::file), "vehicle" (Scenario::vehicle_file) and, when
/// `realistic_plant`, "vehicle_realistic" (the vehicle's [realistic] companion the realistic plant
/// reads, runs::realistic_params_for). `file` is reported_path of the resolved path. Throws
/// moto::InputError when a file cannot be read.
std::vector<InputFile> scenario_inputs(const rider::Scenario& s, bool realistic_plant);

/// A resolved path relative to the working directory when it lies below it, else as is (so that
/// metrics.json and report.md read the same on every checkout).
std::string reported_path(const std::string& resolved);

struct RunSummary {
  std::string scenario, plant;
  Setting setting = Setting::paper;
  std::string observer;     ///< one-line description of the observer and its gain
  runs::RunStatus plant_status;
  std::array<bridge::ErrorMetrics, ix::n> metrics{};
  State static_estimate = State::Zero(), static_truth = State::Zero(), scales = State::Ones();
  double final_window = 0.0;  ///< [s]
  /// Normal loads (docs/observer.md sec. 12) against the plant's [F_fz, F_rz] [N]: static error
  /// (final window mean of estimate - truth), truth's static value, RMSE over the run.
  Eigen::Vector2d load_static_error = Eigen::Vector2d::Zero(), load_static_truth = Eigen::Vector2d::Zero(),
                  load_rmse = Eigen::Vector2d::Zero();
  Eigen::VectorXd static_disturbances;  ///< final-window mean of the disturbance estimates (aug settings)
  /// The opt-in adaptive process noise (docs/observer.md sec. 11.2; imu+aug with [adaptation] only):
  /// samples whose NIS window sum exceeded its bound (alarms; -1: no adaptation), resets of s to 1
  /// from below (all of them; input_resets of them set by the steering-torque trigger of sec. 11.3,
  /// the others by an NIS alarm), the time of the last alarm [s] (-1: none), the fraction of the final
  /// window with s at the floor [-].
  struct Adaptation { int alarms = -1, resets = 0; double last_alarm = -1.0, final_window_at_floor = 0.0; int input_resets = 0; } adaptation;
  std::string dir;            ///< output directory of the run, relative to out_dir
  bool has_nees = false;      ///< the observer carries a covariance (Kalman filters)
  double nees_inside = 0.0;   ///< fraction of samples with NEES inside the two-sided 95 % band (14 dof)
  double nees_mean = 0.0;     ///< mean NEES over the run
  double cpu_per_update = 0.0;  ///< [s] thread CPU time per observer update
  ClaimResult claim;          ///< filled after every run finished (it may compare with another scenario)
  /// The observer's rolling-resistance prior where it acted (paper+aug, imu+aug with one, on a vehicle
  /// file without f_r, docs/observer.md sec. 11.7): f_r0 [-], the range [low, high] [-] it stands for and
  /// the plant's own f_r [-] per wheel (plant_front, plant_rear); given == false when no prior acted.
  struct ResistancePrior {
    bool given = false;
    double value = 0.0, low = 0.0, high = 0.0, plant_front = 0.0, plant_rear = 0.0;
    bool plant_outside() const { return plant_front < low || plant_front > high || plant_rear < low || plant_rear > high; }
  } resistance_prior;
  /// The plant's rolling resistance f_r [-] on both wheels when SuiteOptions::plant_rolling_resistance
  /// overrode the vehicle file's (the observers' model keeps the file's); empty otherwise.
  std::optional<double> plant_rolling_resistance;
  /// the files this run's observer was built from (SettingSpec::inputs), then the run's scenario
  /// and vehicle file(s) (scenario_inputs)
  std::vector<InputFile> inputs;
};

struct ScenarioOutcome {
  rider::Scenario scenario;
  std::vector<RunSummary> runs;      ///< plants x settings, plant-major in options order
  std::vector<std::string> figures;  ///< PNG paths relative to out_dir, one per plant
  std::vector<InputFile> inputs;     ///< scenario_inputs of its runs (vehicle_realistic when a realistic plant ran)
};

struct SuiteResult {
  std::vector<ScenarioOutcome> scenarios;
  std::vector<std::string> plants;   ///< names of the plants run, in options order
  double wall_seconds = 0.0;
  int jobs = 0;
  std::string imu_noise_summary;  ///< for the report
  /// The loaded paper+aug and imu+aug augmentations' states and runtime (obs::describe), for the report.
  std::string paper_aug_states, imu_aug_states, imu_aug_runtime;
  /// The bias states of ekf+aug, ukf+aug (obs::describe of the augmentation their model loaded).
  std::string kalman_aug_states;
  std::vector<InputFile> inputs;  ///< every input file of SuiteOptions the suite read, in reading order
};

/// Runs the suite and writes out_dir/report.md last (atomically; a stale report is removed first,
/// so a failed run never leaves a complete-looking report). Progress lines go to `progress` when
/// non-null. Throws moto::InputError for bad scenario/sensor/weights files and for a vehicle the
/// realistic plant refuses (before any run or directory) and std::runtime_error if a job fails
/// (the message names the scenario and plant; what the other jobs wrote stays, report.md absent).
SuiteResult run_paper_suite(const SuiteOptions& opt, std::ostream* progress);

}  // namespace moto::suite
