// The input-file options of the commands on the paper suite's machinery (moto paper, moto
// observers): one table of option, SuiteOptions field, what the file selects and how it is read, so
// that both commands name the files alike (as the campaign file's [inputs] keys, docs/campaigns.md)
// and refuse a missing or bad one alike, before anything runs or is written.
#pragma once

#include <CLI/CLI.hpp>
#include <vector>

#include "moto/suite/paper_suite.hpp"

namespace moto::cli {

/// The input files of suite::SuiteOptions, one per field of the same name.
enum class SuiteInput {
  paper_sensors,
  imu_sensors,
  weights,
  kalman_weights,
  paper_augmentation,
  imu_augmentation,
  imu_aug_weights,
  kalman_bias_augmentation
};

/// Adds the option of each of `inputs` to `cmd` (--sensors-paper, --sensors-imu, --weights,
/// --kalman-weights, --paper-augmentation, --imu-augmentation, --imu-aug-weights,
/// --kalman-bias-augmentation), writing its
/// field of `opt`, with a help text saying which settings the file selects and its default (the
/// field's initial value). `opt` must outlive the parse.
void add_suite_input_options(CLI::App& cmd, suite::SuiteOptions& opt, const std::vector<SuiteInput>& inputs);

/// Every file of `inputs` in `opt`, found as the suite finds it (a relative path from the working
/// directory, then each parent) and read by its loader; throws moto::InputError(option, "",
/// "<file>: <what is wrong>"), one line naming the option, the file and what is wrong (exit 2).
/// A path that is not UTF-8 is refused too (metrics.json records the path as given).
void check_suite_inputs(const suite::SuiteOptions& opt, const std::vector<SuiteInput>& inputs);

}  // namespace moto::cli
