// Reads the danger monitor's thresholds (data/danger/thresholds.toml, docs/danger.md "Monitor").
#pragma once

#include <string>

#include "moto/estimator/danger/thresholds.hpp"

namespace moto::danger {

/// Every key required; angles in degrees in the file (keys *_deg, *_deg_s), radians once loaded.
/// Throws moto::InputError naming the file and key.
DangerThresholds load_thresholds(const std::string& path);

}  // namespace moto::danger
