// `moto paper [--out DIR] [--quiet] [--imu-augmentation FILE] ...`: the paper's experiment suite
// (sec. 5), the project's main job: scenarios/paper/*.toml on each plant in the observer settings,
// with truth, estimates, metrics.json, gnuplot figures and DIR/report.md. Progress on stderr. The
// input files (sensor sets, weights, augmentations: suite_options.hpp) are checked before anything
// runs; each run's metrics.json names those its observer was built from. A failed run leaves no
// --out directory of its own; a failed run keeps what it wrote, without report.md (OutputDirectory).
#include <iostream>
#include <memory>

#include "commands.hpp"
#include "output.hpp"
#include "suite_options.hpp"
#include "moto/runs/plant_kind.hpp"
#include "moto/suite/paper_suite.hpp"

namespace moto::cli {

namespace {
// Every input file of the suite (moto paper runs every setting, imu+aug included).
const std::vector<SuiteInput> kPaperInputs{SuiteInput::paper_sensors,      SuiteInput::imu_sensors,
                                           SuiteInput::weights,            SuiteInput::kalman_weights,
                                           SuiteInput::paper_augmentation, SuiteInput::imu_augmentation,
                                           SuiteInput::imu_aug_weights,    SuiteInput::kalman_bias_augmentation};

struct PaperArgs {
  suite::SuiteOptions opt;
  bool quiet = false;
  bool no_figures = false;
  bool json = false;
};
}  // namespace

void register_paper(CLI::App& app) {
  auto a = std::make_shared<PaperArgs>();
  CLI::App* cmd = app.add_subcommand("paper", "Run the paper's scenario suite (sec. 5) and write DIR/report.md");
  cmd->add_option("--out", a->opt.out_dir, "Output directory (created)")->capture_default_str();
  cmd->add_option("--scenarios", a->opt.scenario_dir, "Directory of scenario files (*.toml with [estimation])")
      ->capture_default_str();
  cmd->add_option("--only", a->opt.only, "Run only these scenarios (names), e.g. straight_100kph,overtaking_100kph")
      ->delimiter(',');
  const std::string plants_help = "Plants to run, comma separated; available: " +
                                  runs::plant_names(runs::available_plant_kinds()) +
                                  "; default: " + runs::plant_names(runs::default_plant_kinds());
  cmd->add_option("--plant", a->opt.plants, plants_help)->delimiter(',');
  cmd->add_option("--jobs", a->opt.jobs, "Parallel jobs (0: one per hardware thread)")->check(CLI::Range(0, 256));
  cmd->add_option("--seed", a->opt.seed, "Base seed of the synthesized IMU noise")->capture_default_str();
  add_suite_input_options(*cmd, a->opt, kPaperInputs);
  cmd->add_flag("--no-figures", a->no_figures, "Do not draw the figures (PNG and SVG; no gnuplot needed)");
  cmd->add_flag("--quiet", a->quiet, "No progress on stderr");
  cmd->add_flag("--json", a->json, "Machine-readable summary on stdout (one JSON object)");
  cmd->callback([a] {
    suite::SuiteOptions o = a->opt;
    o.figures = !a->no_figures;
    check_suite_inputs(o, kPaperInputs);
    OutputDirectory out("moto paper", "--out", o.out_dir, std::cerr);
    o.commit_out_dir = [&out] { out.create(), out.started(); };  // after the suite's validation
    const suite::SuiteResult r = suite::run_paper_suite(o, a->quiet ? nullptr : &std::cerr);
    out.keep();  // the work succeeded: a failure from here (printing) is not a failed run
    if (a->json) return print_json(suite_json("paper", o, r));
    std::cout << "moto paper: " << r.scenarios.size() << " scenarios on " << r.plants.size() << " plants in "
              << r.wall_seconds << " s; report: " << o.out_dir << "/report.md\n";
  });
}

}  // namespace moto::cli
