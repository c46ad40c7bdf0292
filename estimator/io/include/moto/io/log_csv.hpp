// Recorded-log CSV input for offline estimation (`moto estimate`). Schema (README):
// a header row of `name [unit]` cells, first column `time [s]`, then one column per required
// signal (any order, extra columns ignored), one row per sample, uniformly sampled.
#pragma once

#include <string>
#include <vector>

namespace moto::io {

struct ColumnSpec {
  std::string name;  ///< e.g. "f_x"
  std::string unit;  ///< e.g. "m/s^2"
};

struct LogTable {
  std::vector<double> time;                 ///< [s], strictly increasing
  std::vector<std::vector<double>> columns; ///< one per requested ColumnSpec, in request order
  double dt = 0.0;                          ///< [s] median sample period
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
LogTable read_log_csv(const std::string& path, const std::vector<ColumnSpec>& required);
/// The same from the file's text; `source_name` stands for the file in messages (tests, fuzzing).
LogTable parse_log_csv(const std::string& text, const std::string& source_name, const std::vector<ColumnSpec>& required);

}  // namespace moto::io
