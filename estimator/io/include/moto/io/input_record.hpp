// A recorded input series u(t_k) and its CSV reader (the replay file of a scenario,
// docs/scenario_file.md; moto/rider/replay.hpp replays it).
#pragma once

#include "moto/estimator/state.hpp"

#include <string>
#include <vector>

namespace moto::io {

struct InputRecord {
  std::string source;     ///< file it was read from (or a description)
  std::vector<double> t;  ///< [s] strictly increasing sample times
  std::vector<Input> u;   ///< [N m] input applied from t[k] until t[k+1]
};

/// Read the columns "time [s]", "tau [N m]", "tau_D [N m]", "tau_Bf [N m]", "tau_Br [N m]" of a CSV
/// file with a header row, e.g. a truth log (moto/runs/truth_log.hpp); other columns are ignored, the unit in
/// brackets may be omitted but if present must be the one above. Throws moto::InputError (file,
/// "column" or "line N", message) on a missing column, a malformed or non-finite number, a row of the
/// wrong length, no data rows, or times not strictly increasing.
InputRecord read_input_record(const std::string& csv_path);

}  // namespace moto::io
