// Recorded-log CSV input for offline estimation (`moto estimate`). Schema (README):
// a header row of `name [unit]` cells, first column `time [s]`, then one column per required
// signal (any order, extra columns ignored), one row per sample, uniformly sampled.
//
// Units: a column may be given in any unit of the same quantity that log_unit_factor knows
// (deg for rad, deg/s for rad/s, km/h for m/s, g for m/s^2, ...); the reader converts it to the
// requested unit with moto/estimator/units.hpp. An unknown unit, or a known unit of another
// quantity, is refused naming file, column and the units allowed for that column.
#pragma once

#include <string>
#include <vector>

namespace moto::io {

struct ColumnSpec {
  std::string name;  ///< e.g. "f_x"
  std::string unit;  ///< e.g. "m/s^2": the unit the values are returned in
  /// An optional column may be absent from the header: its entry of LogTable::columns is then
  /// empty and LogTable::present false (the caller decides what absence means).
  bool optional = false;
};

struct LogTable {
  std::vector<double> time;                 ///< [s], strictly increasing
  std::vector<std::vector<double>> columns; ///< one per requested ColumnSpec, in request order, in its unit
  std::vector<bool> present;                ///< per requested column: found in the header
  std::vector<std::string> file_units;      ///< per requested column: the unit of the file ("" if absent)
  double dt = 0.0;                          ///< [s] median sample period
  double max_relative_jitter = 0.0;         ///< max |period - dt| / dt over the log [-]
  double max_period = 0.0;                  ///< [s] longest sample period
};

struct LogReadOptions {
  /// true (default): a period off the median by more than kMaxRelativeJitter is refused. false:
  /// accepted (the caller resamples, and reads max_relative_jitter and max_period).
  bool require_uniform = true;
  /// The jitter refusal's way out (e.g. "resample the log to a uniform rate (--resample-hz R)"); empty:
  /// "resample the log to a uniform rate".
  std::string resample_hint;
};

/// Maximum allowed deviation of any sample period from the median period, relative: 1 %. A logger with timestamp quantization coarser
/// than that needs resampling before estimation.
constexpr double kMaxRelativeJitter = 0.01;

/// Reads and validates the log. Throws moto::InputError (file, column/row, what is allowed) for:
/// missing file, missing column, unit mismatch in the header, a non-numeric or NaN/inf cell, a row
/// with the wrong number of cells, non-monotonic or duplicate time, jitter beyond kMaxRelativeJitter,
/// fewer than 2 samples. Nothing is returned unless the whole file is valid.
/// Cells are decimal numbers only (no hex, inf or nan); a leading UTF-8 BOM is skipped; a directory
/// is refused as such (moto/io/input_file.hpp).
LogTable read_log_csv(const std::string& path, const std::vector<ColumnSpec>& required, const LogReadOptions& opt = {});
/// The same from the file's text; `source_name` stands for the file in messages (tests, fuzzing).
LogTable parse_log_csv(const std::string& text, const std::string& source_name, const std::vector<ColumnSpec>& required,
                       const LogReadOptions& opt = {});

/// Factor f with value_in_to = f * value_in_from, for the units a log may carry: s; rad, deg;
/// rad/s, deg/s; m/s, km/h; m/s^2, g (9.80665 m/s^2, units::kStandardGravity); N m; N; m; -.
/// 0 when `from` is not a unit of the quantity of `to` (or either is unknown).
double log_unit_factor(const std::string& from, const std::string& to);
/// The units a column of unit `to` may be given in, e.g. "[rad/s], [deg/s]" (for messages).
std::string allowed_log_units(const std::string& to);

}  // namespace moto::io
