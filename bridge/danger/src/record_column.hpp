// The index of a named extra column of a run record (runs::RunRecord::extra_columns), shared by the
// danger benchmark's readers of the realistic truth log's columns (event truth, cause onset).
#pragma once

#include <stdexcept>
#include <string>

#include "moto/runs/run_record.hpp"

namespace moto::danger {

/// Index of rec's extra column `name`; throws std::invalid_argument naming `who` (the reader) when
/// the record has none (a realistic-plant record is needed).
inline int record_column(const runs::RunRecord& rec, const std::string& name, const std::string& who) {
  for (std::size_t i = 0; i < rec.extra_columns.size(); ++i)
    if (rec.extra_columns[i].name == name) return static_cast<int>(i);
  throw std::invalid_argument(who + ": the record has no column '" + name + "' (a realistic-plant record is needed)");
}

}  // namespace moto::danger
