// Offline estimation from a recorded log (`moto estimate`): runs an observer designed by
// `moto design` over a sensor log (sensor_log.hpp) and writes the estimate series. The gains file
// may be any of the three formats `moto design` writes (load_gain_file): a plain gains JSON (form
// rule below), a gain schedule (`--schedule-out`: the linear ScheduledObserver, schedule.hpp,
// interpolated at the estimated v_x, continuous, RK4) or an augmented gains JSON (discrete
// AugmentedDiscreteObserver when every logged period equals the design's dt to 1e-9, or on that
// grid AugmentedTimeVaryingObserver when the file gives prior_std and carries Qd, Rd, docs/observer.md
// sec. 11.1, with its adaptive process noise if it carries one, sec. 11.2; else the continuous
// AugmentedLinearObserver). All run through the one interface Observer::update.
//
// Unmeasured inputs (sensor_log.hpp, SensorLog::input_measured false): the entry of u_k fed to the
// observer is the gain's equilibrium input u*_i (the schedule's u* interpolated at the latest speed
// estimate), so du_i = 0: the input's true deviation acts as an unknown disturbance
// (unmeasured_inputs.hpp quantifies what that costs).
//
// Form of the observer (choose_form):
//  - DISCRETE, current-estimate form (observer.hpp DiscreteObserver, docs/observer.md sec. 2
//    item 7), when the design has a discrete part whose sample period matches the log's median
//    period within kMaxRelativeJitter (1 %); it then steps with the design's dt (a discrete gain is
//    only valid at its own rate; the log's per-sample deviations, <= 1 %, are ignored);
//  - CONTINUOUS LinearObserver otherwise (eq. (50a) in deviations, exact ZOH over each logged
//    interval, whatever its length).
//
// Stepping convention: row k = (t_k, y_k, u_k) is one obs::SensorSample (sample.hpp: u_k held
// over [t_k, t_k+1), y_k read at t_k with u_k in force, both recorded at the same instant) and
// X_hat_k = observer.update(row k) (observer.hpp), after reset to the initial estimate:
//  - discrete (SampleUse::current): x_{0|0} is the initial estimate updated with y_0; k >= 1:
//        x_{k|k-1} = Ad x_{k-1|k-1} + Bd du_{k-1},  x_{k|k} = x_{k|k-1} + L (dy_k - C x_{k|k-1} - D du_k)
//    with the design's dt (a logged period may differ from it by the log's jitter);
//  - continuous (SampleUse::held): X_hat_0 = the initial estimate; k >= 1: eq. (50a)
//        x_hat' = (A - G C) x_hat + G dy_{k-1} + (B - G D) du_{k-1}   integrated exactly over [t_{k-1}, t_k]
//    with row k-1 held.
// So the estimate series has one row per log row, at the log's times.
//
// Initial estimate: the paper's (sec. 5, obs::paper_initial_estimate): no slip,
// v_x = V = theta_f_dot R_f = theta_r_dot R_r, every other state zero; V = the design speed unless
// EstimateOptions::initial_speed is set (required for a schedule, which has no single design speed).
//
// Gain-vehicle check (check_gain_vehicle): by the content hash "vehicle_hash" of the gains file
// (moto/io/vehicle_hash.hpp) when it has one: a different hash is refused, an equal hash with a
// different [vehicle] name is a warning; a file without the hash (older `moto design`) is checked
// by name (refused on a different name) with a warning that its content was not checked.
#pragma once

#include <string>
#include <vector>

#include <functional>
#include <memory>
#include <optional>

#include "moto/bridge/sensor_log.hpp"
#include "moto/bridge/standstill_record.hpp"
#include "moto/estimator/observer/augmentation.hpp"
#include "moto/estimator/observer/design.hpp"
#include "moto/estimator/observer/observer.hpp"
#include "moto/estimator/observer/schedule.hpp"
#include "moto/estimator/vehicle_params.hpp"

namespace moto::bridge {

enum class ObserverForm { discrete, continuous };
const char* to_string(ObserverForm);

struct EstimateOptions {
  /// [m/s] speed V of the paper's initial estimate; <= 0 (default): the design speed.
  double initial_speed = 0.0;
  /// A standstill calibration of the augmented gains' gyro biases (standstill_record.hpp, docs/observer.md
  /// sec. 11.9): the time-varying gain starts at it (apply_standstill_calibration), the steady discrete gain
  /// at its means; null: the file's prior (d = 0). Refused for the continuous form and other gains.
  const StandstillCalibration* calibration = nullptr;
};

/// A gains file of any format `moto design` writes.
struct GainFile {
  enum class Kind { plain, schedule, augmented };
  Kind kind = Kind::plain;
  std::string path;
  std::string vehicle_hash;       ///< "vehicle_hash" of the file; "" for older files
  obs::ObserverDesign design;     ///< plain: the design; schedule: the design nearest the initial speed; augmented: the base
  obs::GainSchedule schedule;     ///< Kind::schedule
  obs::AugmentedDesign augmented; ///< Kind::augmented
  /// The [vehicle] name the gain was designed for, and the key it is under in the file.
  const std::string& vehicle_name() const { return design.vehicle_name; }
  const char* vehicle_key() const { return kind == Kind::plain ? "vehicle" : kind == Kind::schedule ? "designs[0].vehicle" : "base.vehicle"; }
};
/// Reads a gains file by its "format" (moto.observer_gain, moto.gain_schedule,
/// moto.augmented_gain); throws moto::InputError(path, "format", ...) listing the allowed formats.
GainFile load_gain_file(const std::string& path);

struct EstimateSeries {
  ObserverForm form = ObserverForm::continuous;
  std::string form_reason;        ///< one line: why this form was chosen (rates compared)
  double initial_speed = 0.0;     ///< [m/s] V of the initial estimate used
  double step_dt = 0.0;           ///< [s] dt given to the discrete observer; 0 for the continuous one
  std::vector<double> t;          ///< [s] the log's sample times
  std::vector<State> X_hat;       ///< estimate at t_k, kStateNames order, kStateUnits (angles rad)
  Eigen::VectorXd disturbances;   ///< augmented gains: final disturbance estimates (Augmentation order)
  obs::Augmentation augmentation; ///< augmented gains: the disturbance states
};

/// Runs any gains file over the log (the forms of the header); the design's sensor set must be the
/// log's. Throws std::invalid_argument for a schedule without opt.initial_speed.
EstimateSeries estimate_gain(const VehicleParams& p, const GainFile& g, const SensorLog& log, const EstimateOptions& opt = {});

/// The form rule above for a log with median sample period log_dt [s]; `reason` (if not null)
/// receives the one-line explanation.
ObserverForm choose_form(const obs::ObserverDesign& d, double log_dt, std::string* reason = nullptr);

/// Runs the observer over the log (convention above). The log must be for d.sensors (channel order
/// of read_sensor_log). Throws std::invalid_argument for a log of the wrong width, fewer than 2
/// samples, or an initial speed that is not finite or above kMaxEquilibriumSpeed.
EstimateSeries estimate_log(const VehicleParams& p, const obs::ObserverDesign& d, const SensorLog& log,
                            const EstimateOptions& opt = {});

/// V of the initial estimate [m/s]: opt.initial_speed if > 0, else design_speed [m/s]. Throws
/// std::invalid_argument when it is not finite or above kMaxEquilibriumSpeed.
double initial_speed(const EstimateOptions& opt, double design_speed);

/// u* [N m] of the gain at forward speed v_x [m/s] (constant for a fixed design).
using HeldInput = std::function<Input(double v_x)>;

/// Resets `observer` to the paper's initial estimate at s.initial_speed [m/s] and steps it over
/// every sample of the log (sample.hpp); overwrites s.t and s.X_hat (one estimate per sample).
/// An input the log does not measure is fed as u_star(v_x of the latest estimate) (header).
void step_over_log(obs::Observer& observer, const VehicleParams& p, const SensorLog& log, EstimateSeries& s,
                   const HeldInput& u_star = {});

/// The check of the header. Returns the warning ("" when none); throws moto::InputError
/// "gain_file: vehicle_hash: ..." on a content mismatch and "gain_file: <key>: ..." on a name
/// mismatch of a file without hash.
std::string check_gain_vehicle(const GainFile& g, const std::string& vehicle_file, const VehicleParams& p);

/// Estimate CSV: `time [s]` then the 14 states `name [unit]` (kStateNames, kStateUnits), one row
/// per sample, 17 significant digits, written atomically. Throws std::invalid_argument when t and
/// X_hat differ in length.
void write_estimate_csv(const std::string& path, const std::vector<double>& t, const std::vector<State>& X_hat);
/// The same text onto `os` (for io::StagedFiles); `path` names the file in the refusal of a
/// non-finite row (moto::InputError "path: row k, column c").
void write_estimate_rows(std::ostream& os, const std::string& path, const std::vector<double>& t,
                         const std::vector<State>& X_hat);

/// The files of one `moto estimate` run.
struct EstimateFiles {
  std::string vehicle;   ///< vehicle TOML (io::load_vehicle)
  std::string gain;      ///< gains file (load_gain_file)
  std::string log;       ///< sensor log CSV (read_sensor_log, for the gain's sensor set)
  std::string out;       ///< estimate CSV to write
  SensorLogOptions log_options = {};  ///< unmeasured inputs, resampling
  std::string standstill;  ///< standstill record CSV (read_standstill_record); "" for none
};

/// The loaded inputs of one run, estimated (estimate_files keeps them for the report).
struct EstimateRun {
  VehicleParams p;
  GainFile gain;
  SensorLog log;
  EstimateSeries series;
  std::string vehicle_warning;  ///< check_gain_vehicle's warning, "" when none
  std::optional<StandstillRecord> standstill;  ///< EstimateFiles::standstill read, checked and calibrated
};

/// Loads and checks everything and estimates, writing nothing. With f.standstill the record calibrates
/// the run (opt.calibration is replaced); refused ("--standstill: observer: ...") unless the gains file
/// is augmented with a gyro-bias state.
EstimateRun run_estimate_files(const EstimateFiles& f, const EstimateOptions& opt = {});

/// The whole command without report: run_estimate_files, then `out` (atomically), so any refusal
/// leaves no output and no temporary file. Refusals are moto::InputError "file: key/column:
/// message": every log refusal of read_sensor_log and the gain-vehicle check of the header.
EstimateSeries estimate_files(const EstimateFiles& f, const EstimateOptions& opt = {});

}  // namespace moto::bridge
