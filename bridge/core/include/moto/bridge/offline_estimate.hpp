// Offline estimation from a recorded log (`moto estimate`): runs an observer designed by
// `moto design` (gains JSON) over a sensor log (sensor_log.hpp) and writes the estimate series.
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
// EstimateOptions::initial_speed is set.
#pragma once

#include <string>
#include <vector>

#include "moto/bridge/sensor_log.hpp"
#include "moto/estimator/observer/design.hpp"
#include "moto/estimator/observer/observer.hpp"
#include "moto/estimator/vehicle_params.hpp"

namespace moto::bridge {

enum class ObserverForm { discrete, continuous };
const char* to_string(ObserverForm);

struct EstimateOptions {
  /// [m/s] speed V of the paper's initial estimate; <= 0 (default): the design speed.
  double initial_speed = 0.0;
};

struct EstimateSeries {
  ObserverForm form = ObserverForm::continuous;
  std::string form_reason;        ///< one line: why this form was chosen (rates compared)
  double initial_speed = 0.0;     ///< [m/s] V of the initial estimate used
  double step_dt = 0.0;           ///< [s] dt given to the discrete observer; 0 for the continuous one
  std::vector<double> t;          ///< [s] the log's sample times
  std::vector<State> X_hat;       ///< estimate at t_k, kStateNames order, kStateUnits (angles rad)
};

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

/// Resets `observer` to the paper's initial estimate at s.initial_speed [m/s] and steps it over
/// every sample of the log (sample.hpp); overwrites s.t and s.X_hat (one estimate per sample).
void step_over_log(obs::Observer& observer, const VehicleParams& p, const SensorLog& log, EstimateSeries& s);

/// Refuses a gain designed for another machine: moto::InputError "gain_file: key: ..." when
/// designed_for (the [vehicle] name the gain records) differs from p.name (of vehicle_file).
void check_gain_vehicle(const std::string& gain_file, const std::string& key, const std::string& designed_for,
                        const std::string& vehicle_file, const VehicleParams& p);

/// Estimate CSV: `time [s]` then the 14 states `name [unit]` (kStateNames, kStateUnits), one row
/// per sample, 17 significant digits, written atomically. Throws std::invalid_argument when t and
/// X_hat differ in length.
void write_estimate_csv(const std::string& path, const std::vector<double>& t, const std::vector<State>& X_hat);

/// The files of one `moto estimate` run.
struct EstimateFiles {
  std::string vehicle;   ///< vehicle TOML (io::load_vehicle)
  std::string gain;      ///< gains JSON (io::load_gain_json)
  std::string log;       ///< sensor log CSV (read_sensor_log, for the gain's sensor set)
  std::string out;       ///< estimate CSV to write
};

/// The whole command: loads and checks everything, estimates, and only then writes `out`
/// (atomically), so any refusal leaves no output and no temporary file. Refusals are
/// moto::InputError "file: key/column: message": every log refusal of read_sensor_log, and a gain
/// whose `vehicle` (ObserverDesign::vehicle_name) differs from the vehicle file's [vehicle] name.
EstimateSeries estimate_files(const EstimateFiles& f, const EstimateOptions& opt = {});

}  // namespace moto::bridge
