// Recorded sensor logs for offline estimation (`moto estimate`): the schema of
// read_log_csv (log_csv.hpp) specialised to an observer's sensor set. Columns (README, "Offline
// estimation"):
//   time [s]                                   first column
//   <to_string(channel)> [<unit_of(channel)>]  one per channel of the set, e.g. `f_x [m/s^2]`
//   tau [N m], tau_D [N m], tau_Bf [N m], tau_Br [N m]   the inputs (kInputNames)
// Any column order on reading; extra columns are ignored. Row k holds the measurement y_k taken at
// t_k and the input u_k applied (held) from t_k to t_k+1. A column may carry any unit of its
// quantity that io::log_unit_factor knows (deg/s for rad/s, g for m/s^2, ...): converted on read.
//
// Unmeasured inputs (SensorLogOptions::unmeasured): one explicit rule, absence is never silent:
//  - an input column missing from the header is refused unless the input is declared unmeasured;
//  - a declared input is not read even when its column is present (input_column_ignored says so);
//  - the entries of a declared input in SensorLog::u are 0 here; the estimator replaces them by the
//    gain's equilibrium input u* (offline_estimate.hpp), i.e. the input is treated as a disturbance.
//
// Resampling (SensorLogOptions::resample_hz = R > 0), for logs whose periods jitter by more than
// io::kMaxRelativeJitter: the uniform grid t_j = t_0 + j / R (j = 0 .. floor((t_end - t_0) R)),
// measurements interpolated linearly between the two logged samples around t_j (exactly y_k when
// t_j = t_k), inputs by zero-order hold (u_k for t_k <= t_j < t_k+1, the hold the log's rows mean).
// Refused when a logged period exceeds kMaxResampleGap times the median period (two or more
// samples lost in a row: interpolation would invent the dynamics of the gap). No anti-alias
// filter: resampling below the log's rate aliases noise above R / 2.
#pragma once

#include <array>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "moto/bridge/sensor_noise.hpp"
#include "moto/io/log_csv.hpp"
#include "moto/runs/run_record.hpp"
#include "moto/estimator/sensors.hpp"
#include "moto/estimator/state.hpp"

namespace moto::bridge {

struct SensorLog {
  std::vector<double> t;             ///< [s] sample times, strictly increasing
  std::vector<Eigen::VectorXd> y;    ///< m entries each, channel order and units of the set (unit_of)
  std::vector<Input> u;              ///< [N m] input applied from t_k to t_k+1 (held)
  double dt = 0.0;                   ///< [s] median sample period (jitter <= kMaxRelativeJitter)
  std::array<bool, iu::n> input_measured{{true, true, true, true}};  ///< false: declared unmeasured (u entry 0)
  std::array<bool, iu::n> input_column_ignored{};  ///< declared unmeasured although the log has the column
  std::vector<std::string> conversions;  ///< "f_x [g] -> [m/s^2]" for every column read in another unit
  // The file as read, before resampling:
  std::size_t raw_samples = 0;
  double raw_dt = 0.0;                  ///< [s] median logged period
  double raw_max_relative_jitter = 0.0; ///< max |period - median| / median [-]
  double resample_hz = 0.0;             ///< [Hz] R of the grid; 0: not resampled
};

/// Largest logged period accepted by the resampler, in median periods (header).
constexpr double kMaxResampleGap = 3.0;

struct SensorLogOptions {
  std::array<bool, iu::n> unmeasured{};  ///< per input (kInputNames order): declared unmeasured
  double resample_hz = 0.0;              ///< [Hz] > 0: resample onto that grid (header); 0: the log must be uniform
  /// The way out named when a time is off the uniform grid (the file's own: a standstill record is not resampled).
  std::string uniform_hint = "resample the log to a uniform rate (moto estimate --resample-hz R)";
};

/// The indices (kInputNames order) of a comma-separated list such as "tau,tau_D" as flags; throws
/// moto::InputError(option, "", ...) naming the unknown name and the allowed ones.
std::array<bool, iu::n> parse_input_list(const std::string& option, const std::string& list);

/// The columns after `time [s]`, in file order: the set's channels, then the 4 inputs [N m].
/// This is also the `required` list handed to read_log_csv.
std::vector<io::ColumnSpec> sensor_log_columns(const SensorSet& set);

/// Writes a log in the schema above, atomically (moto/io/atomic_file.hpp), every number with 17
/// significant digits so that read_sensor_log reproduces it bit for bit. t [s], y (set.size()
/// entries each, channel units), u [N m] must have one entry per sample; throws
/// std::invalid_argument on a size mismatch, std::runtime_error naming the file on I/O failure.
void write_sensor_log(const std::string& path, const SensorSet& set, const std::vector<double>& t,
                      const std::vector<Eigen::VectorXd>& y, const std::vector<Input>& u);

/// The sensor log of a plant run (`moto simulate --sensors`): rows t_k, y_k = the run's clean
/// measurements (RunRecord::sensors, read at (X_k, u_k) as sample.hpp states) through `noise`
/// (applied in sample order, as bridge::run_estimation does), u_k the run's inputs. Throws
/// std::invalid_argument when the run has no measurements of noise's set size.
SensorLog sensor_log_of_run(const runs::RunRecord& run, SensorNoise& noise);

/// Reads and validates a log for `set` (every refusal of read_log_csv: missing column, unknown or
/// foreign unit, NaN/inf, non-monotonic or duplicate time, jitter beyond kMaxRelativeJitter unless
/// resampling, ...; a missing input column not declared unmeasured; a gap beyond kMaxResampleGap
/// when resampling), throwing moto::InputError("file: column: message"). Nothing is returned
/// unless the whole file is valid.
SensorLog read_sensor_log(const std::string& path, const SensorSet& set, const SensorLogOptions& opt = {});

/// The resampling of the header onto rate_hz [Hz] (> 0); `path` names the log in the refusal.
SensorLog resample_sensor_log(const SensorLog& raw, double rate_hz, const std::string& path);

}  // namespace moto::bridge
