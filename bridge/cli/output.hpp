// Small output helpers shared by the commands: JSON of Eigen matrices, CSV headers with units.
#pragma once

#include <CLI/CLI.hpp>
#include <Eigen/Core>
#include <nlohmann/json.hpp>
#include <ostream>
#include <string>
#include <vector>

namespace moto::cli {

/// Row-major nested array of a matrix.
nlohmann::json to_json(const Eigen::MatrixXd& M);

/// CSV header "name [unit],..." for parallel name/unit lists.
void write_csv_header(std::ostream& os, const std::vector<std::string>& names, const std::vector<std::string>& units);

/// CLI11 check refusing NaN and inf (CLI::Range lets NaN through: every comparison with it is false).
CLI::Validator finite_number();

}  // namespace moto::cli
