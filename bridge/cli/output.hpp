// Small output helpers shared by the commands: JSON of Eigen matrices, CSV headers with units; and
// (output_directory.hpp) the output directory that a refused or failed command does not leave behind.
#pragma once

#include <CLI/CLI.hpp>
#include <Eigen/Core>
#include <nlohmann/json.hpp>
#include <ostream>
#include <string>
#include <vector>

#include "output_directory.hpp"

namespace moto::suite {
struct SuiteOptions;
struct SuiteResult;
}  // namespace moto::suite

namespace moto::cli {

/// --json of every command (README, "The CLI"): `j` as the one JSON object on stdout.
void print_json(const nlohmann::ordered_json& j);

/// --json of `moto paper` and `moto observers`: scenarios, plants, settings, runs, wall time [s],
/// jobs, the paper claims' verdict counts over the runs and the report path (o.out_dir/report.md).
nlohmann::ordered_json suite_json(const std::string& command, const suite::SuiteOptions& o, const suite::SuiteResult& r);

/// Row-major nested array of a matrix.
nlohmann::json to_json(const Eigen::MatrixXd& M);

/// CSV header "name [unit],..." for parallel name/unit lists.
void write_csv_header(std::ostream& os, const std::vector<std::string>& names, const std::vector<std::string>& units);

/// CLI11 check refusing NaN and inf (CLI::Range lets NaN through: every comparison with it is false).
CLI::Validator finite_number();

}  // namespace moto::cli
