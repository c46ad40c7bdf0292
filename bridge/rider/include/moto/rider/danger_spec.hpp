// Danger-library settings of a scenario (table `[danger]`, docs/danger.md): the event the plant's
// truth is expected to show and the library split the scenario belongs to (thresholds are set on
// the tuning set only; the held-out set judges them).
#pragma once

#include <string>

#include "moto/io/toml_reader.hpp"

namespace moto::rider {

struct DangerSpec {
  bool present = false;       ///< the file has a [danger] table
  std::string expect;         ///< "lowside", "highside", "fall" or "safe"
  bool held_out = false;      ///< split = "held_out" (else "tuning")
  std::string description;    ///< one line for the report
};

/// Reads the optional `[danger]` table (keys expect, split, description).
DangerSpec read_danger(const io::TomlReader& root);

}  // namespace moto::rider
