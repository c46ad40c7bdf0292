// `moto danger [--out DIR]`: the danger benchmark (docs/danger.md): scenarios/danger on the
// realistic plant with the IMU set and the observers of --observers (default: the scheduled observer
// imu, the EKF and the UKF), the danger monitor on each observer's estimates and on the truth,
// DIR/report.md with detections, lead times and false alarms. Progress on stderr.
#include <iostream>
#include <memory>

#include "commands.hpp"
#include "output.hpp"
#include "moto/danger/danger_bench.hpp"

namespace moto::cli {

namespace {
struct DangerArgs {
  danger::DangerOptions opt;
  bool no_figures = false;
  bool quiet = false;
  bool json = false;
};
}  // namespace

void register_danger(CLI::App& app) {
  auto a = std::make_shared<DangerArgs>();
  CLI::App* cmd = app.add_subcommand("danger", "Run the danger benchmark (lowside, highside, fall warnings) and write DIR/report.md");
  cmd->add_option("--out", a->opt.out_dir, "Output directory (created)")->capture_default_str();
  cmd->add_option("--scenarios", a->opt.scenario_dir, "Directory of danger scenario files (*.toml with [danger])")
      ->capture_default_str();
  cmd->add_option("--only", a->opt.only, "Run only these scenarios (names)")->delimiter(',');
  cmd->add_option("--observers", a->opt.observers,
                  "Observer settings of the estimate columns (suite names: imu = linear scheduled observer, ekf, ukf = "
                  "Kalman filters on the Jourdain model with the MF-MC tyre law, ekf+aug, ukf+aug = the same with IMU-bias "
                  "states, fixed, extended)")
      ->delimiter(',')
      ->capture_default_str();
  cmd->add_option("--kalman-weights", a->opt.kalman_weights, "Q, R of the Kalman filters")->capture_default_str();
  cmd->add_option("--thresholds", a->opt.thresholds, "Monitor thresholds file")->capture_default_str();
  cmd->add_option("--jobs", a->opt.jobs, "Parallel runs (0: one per hardware thread)")->check(CLI::Range(0, 256));
  cmd->add_option("--seed", a->opt.seed, "Base seed of the synthesized IMU noise")->capture_default_str();
  cmd->add_flag("--no-figures", a->no_figures, "Do not draw the figures (PNG and SVG; no gnuplot needed)");
  cmd->add_flag("--quiet", a->quiet, "No progress on stderr");
  cmd->add_flag("--json", a->json, "Machine-readable summary on stdout (one JSON object)");
  cmd->callback([a] {
    danger::DangerOptions o = a->opt;
    o.figures = !a->no_figures;
    OutputDirectory out("moto danger", "--out", o.out_dir, std::cerr);
    o.commit_out_dir = [&out] { out.create(), out.started(); };  // after the benchmark's validation
    const danger::DangerResult r = danger::run_danger(o, a->quiet ? nullptr : &std::cerr);
    out.keep();  // the work succeeded: a failure from here (printing) is not a failed run
    if (a->json) {
      nlohmann::ordered_json j;
      j["command"] = "danger";
      j["runs"] = r.runs.size();
      j["observers"] = r.observer_names;
      j["wall_seconds"] = r.wall_seconds;
      j["jobs"] = r.jobs;
      j["report"] = o.out_dir + "/report.md";
      j["summary"] = o.out_dir + "/summary.json";
      return print_json(j);
    }
    std::cout << "moto danger: " << r.runs.size() << " runs in " << r.wall_seconds << " s; report: " << o.out_dir
              << "/report.md\n";
  });
}

}  // namespace moto::cli
