// `moto observers [--out DIR]`: the observer benchmark. Fixed, scheduled and extended Luenberger
// observers, the EKF and the UKF side by side on every scenario of scenarios/paper and every plant
// (IMU sensors with noise and bias): static error, RMSE and peak per state, NEES of the Kalman
// filters, CPU time per update, figures of v_x, phi, F_fy, F_ry; DIR/report.md. The suite machinery
// of `moto paper` with the observer settings (moto/suite/paper_suite.hpp). Progress on stderr.
#include <array>
#include <iostream>
#include <memory>

#include "commands.hpp"
#include "output.hpp"
#include "suite_options.hpp"
#include "moto/runs/plant_kind.hpp"
#include "moto/suite/paper_suite.hpp"

namespace moto::cli {

namespace {
// The input files given on the command line (the others: the suite's defaults, checked by the suite).
const std::vector<SuiteInput> kInputs{SuiteInput::weights, SuiteInput::kalman_weights, SuiteInput::kalman_bias_augmentation};
}  // namespace

void register_observers(CLI::App& app) {
  // The suite's options with the observer benchmark's settings and report; flags: quiet, no figures, json.
  const auto opt = std::make_shared<suite::SuiteOptions>();
  const auto flags = std::make_shared<std::array<bool, 3>>(std::array<bool, 3>{false, false, false});
  opt->out_dir = "observers_out";
  opt->settings = suite::observer_settings();
  opt->report = suite::Report::observers;
  CLI::App* cmd = app.add_subcommand(
      "observers", "Benchmark the Luenberger observers, the EKF and the UKF side by side and write DIR/report.md");
  cmd->add_option("--out", opt->out_dir, "Output directory (created)")->capture_default_str();
  cmd->add_option("--scenarios", opt->scenario_dir, "Directory of scenario files (*.toml with [estimation])")
      ->capture_default_str();
  cmd->add_option("--only", opt->only, "Run only these scenarios (names)")->delimiter(',');
  cmd->add_option("--plant", opt->plants, "Plants to run, comma separated; available: " +
                                                runs::plant_names(runs::available_plant_kinds()))
      ->delimiter(',');
  cmd->add_option("--jobs", opt->jobs, "Parallel jobs (0: one per hardware thread)")->check(CLI::Range(0, 256));
  add_suite_input_options(*cmd, *opt, kInputs);
  cmd->add_flag("--no-figures", (*flags)[1], "Do not draw the figures (PNG and SVG; no gnuplot needed)");
  cmd->add_flag("--quiet", (*flags)[0], "No progress on stderr");
  cmd->add_flag("--json", (*flags)[2], "Machine-readable summary on stdout (one JSON object)");
  cmd->callback([opt, flags] {
    suite::SuiteOptions o = *opt;
    o.figures = !(*flags)[1];
    check_suite_inputs(o, kInputs);
    OutputDirectory out("moto observers", "--out", o.out_dir, std::cerr);
    o.commit_out_dir = [&out] { out.create(), out.started(); };  // after the suite's validation
    const suite::SuiteResult r = suite::run_paper_suite(o, (*flags)[0] ? nullptr : &std::cerr);
    out.keep();  // the work succeeded: a failure from here (printing) is not a failed run
    if ((*flags)[2]) return print_json(suite_json("observers", o, r));
    std::cout << "moto observers: " << r.scenarios.size() << " scenarios on " << r.plants.size() << " plants in "
              << r.wall_seconds << " s; report: " << o.out_dir << "/report.md\n";
  });
}

}  // namespace moto::cli
