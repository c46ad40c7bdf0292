// The pieces of an observability report's JSON (docs/observer.md sec. 4) shared by the base pair's
// (gain_io.cpp, observability_json) and the augmented pair's (augmented_gain_io.cpp,
// augmented_observability_json). Private to moto::estimator_io.
#pragma once

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace moto::io::detail {

/// The "gramian" object of a scaled observability Gramian of the reduced pair: horizon_s [s],
/// lambda_min, lambda_max [s] (states and outputs normalised), condition (null when not finite),
/// weakest_direction_scaled (one entry per state of the full pair, scaled coordinates, 0 on the
/// removed states) and weakest_states (the names of its dominant states).
nlohmann::json gramian_object(double horizon, double lambda_min, double lambda_max, double condition,
                              const Eigen::VectorXd& weakest_direction, const std::vector<std::string>& weakest_states);

}  // namespace moto::io::detail
