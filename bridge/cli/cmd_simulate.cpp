// `moto simulate --engine jourdain --vehicle FILE --speed-kph V --duration S [--steer-torque-step N_m]
//  [--rate-hz F] [--integrator rk45|rosenbrock] [--profile ...] [--contact ...] [--tyre-law ...] --out FILE.csv`: open-loop run of the Jourdain model from straight-running equilibrium.
// `moto simulate --scenario FILE --engine PLANT --out DIR [--sensors SET.toml [--noise] [--seed N]]`:
// a scenario on any plant; DIR/truth.csv (runs::write_truth_log, read by `moto estimate --truth`)
// and, with --sensors, the synthetic sensor log DIR/sensors.csv in exactly the `moto estimate`
// schema (bridge::write_sensor_log): the plant's measurements of the set at (X_k, u_k), with
// --noise corrupted by bridge::SensorNoise seeded as the paper suite seeds that run's IMU noise
// (bridge::run_noise_seed; --seed default: the suite's base seed), so the log is the stream
// `moto paper` feeds its IMU observers for the same scenario and plant.
#include <iomanip>
#include <iostream>
#include <memory>
#include <vector>

#include "commands.hpp"
#include "moto/bridge/sensor_log.hpp"
#include "moto/bridge/sensor_noise.hpp"
#include "moto/estimator/equilibrium.hpp"
#include "moto/estimator/simulate.hpp"
#include "moto/estimator/units.hpp"
#include "moto/io/atomic_file.hpp"
#include "moto/io/finite_output.hpp"
#include "moto/io/input_error.hpp"
#include "moto/io/input_file.hpp"
#include "moto/io/sensor_loader.hpp"
#include "moto/io/vehicle_loader.hpp"
#include "model_options.hpp"
#include "output.hpp"
#include "moto/rider/scenario.hpp"
#include "moto/runs/plant.hpp"
#include "moto/runs/truth_log.hpp"
#include <filesystem>

namespace moto::cli {

namespace {
struct SimulateArgs {
  std::string engine = "jourdain";
  std::string vehicle;
  double speed_kph = 80.0;
  double duration = 2.0;
  double steer_torque_step = 0.0;
  double step_time = 0.5;
  double sample_rate_hz = 100.0;
  double tol = 1e-8;
  std::string integrator = "rk45";
  SimOptions budgets;  // max_evaluations_per_second, max_evaluations, max_wall_seconds (simulate.hpp defaults)
  std::string formulation = "body";
  ModelConfig model;  // --profile, --contact, --tyre-law (model_options.hpp)
  std::string out;
  std::string scenario;
  std::string sensors;  ///< --sensors: sensor-set file of the synthetic sensor log
  bool noise = false;   ///< --noise: noise and bias of the set (bridge::SensorNoise)
  std::uint64_t seed = bridge::kSuiteNoiseSeed;
  bool json = false;  ///< --json: the status line's figures as one JSON object on stdout
};

/// Scenario runs on a plant of the runs layer: truth log DIR/truth.csv plus its status sidecar.
/// --engine names a plant (runs::parse_plant_kind); "simbody" is the older name of `matched`.
void run_scenario(const SimulateArgs& a) {
  const rider::Scenario s = rider::load_scenario(a.scenario);
  const runs::PlantKind plant = a.engine == "simbody" ? runs::PlantKind::matched : runs::parse_plant_kind(a.engine);
  if (a.integrator != "rk45" && plant != runs::PlantKind::jourdain)  // RunOptions::integrator
    throw std::invalid_argument("--integrator " + a.integrator + ": scenario runs have an integrator choice on --engine "
                                "jourdain only (the Simbody plants integrate with Simbody's own method)");
  io::check_output_not_input({"--out", a.out}, {{"--scenario", a.scenario}, {"--sensors", a.sensors}});
  if (a.noise && a.sensors.empty()) throw std::invalid_argument("--noise: needs --sensors SET.toml (the set whose noise is added)");
  const SensorSet set = a.sensors.empty() ? SensorSet{} : io::load_sensor_set(a.sensors);  // refused before any output
  // Removed again if the plant refuses the scenario, so a refused command writes nothing (README,
  // "The CLI"); kept once the run has a record (a failed run's truth log ends with its status line).
  OutputDirectory out("moto simulate", "--out", a.out, std::cerr);
  out.create();
  const std::string log = (std::filesystem::path(a.out) / "truth.csv").string();
  runs::RunOptions ro;  // the budget options reach every plant (docs/reliability.md sec. 2)
  ro.budgets = {a.budgets.max_evaluations_per_second, a.budgets.max_evaluations, a.budgets.max_wall_seconds};
  if (!a.sensors.empty()) ro.sensors = &set;
  ro.integrator = parse_integrator(a.integrator);
  const runs::RunRecord r = runs::run_plant(plant, s, ro);
  runs::write_truth_log(log, r);
  out.keep();
  std::vector<std::string> files{log};
  // A failed run's truth log ends with its `# status:` line (refused by the log reader); its
  // sensor log would carry no such mark, so none is written.
  if (!a.sensors.empty() && r.status.status != SimStatus::integrator_failure) {
    const std::string plant_name = runs::to_string(plant);
    bridge::SensorNoise noise(set, s.sample_rate, bridge::run_noise_seed(s.name, plant_name, a.seed), a.noise);
    const bridge::SensorLog sl = bridge::sensor_log_of_run(r, noise);
    const std::string path = (std::filesystem::path(a.out) / "sensors.csv").string();
    bridge::write_sensor_log(path, set, sl.t, sl.y, sl.u);
    files.push_back(path);
    std::cerr << "moto simulate: sensor log of '" << set.name << "' (" << (a.noise ? "noise and bias, seed " + std::to_string(a.seed) : std::string("noise-free"))
              << ") -> " << path << "\n";
  }
  const runs::RunStatus& status = r.status;
  std::cerr << "moto simulate: " << s.name << " on " << a.engine << ": " << to_string(status.status)
            << (status.message.empty() ? "" : " (" + status.message + ")") << ", " << r.samples.size() << " samples -> " << log << "\n";
  if (status.status == SimStatus::integrator_failure) throw std::runtime_error("integrator failure: " + status.message);
  if (a.json)
    print_json({{"command", "simulate"}, {"scenario", s.name}, {"engine", a.engine}, {"status", to_string(status.status)},
                {"message", status.message}, {"samples", r.samples.size()}, {"files", files}});
}

void run_simulate(const SimulateArgs& a) {
  if (!a.scenario.empty()) return run_scenario(a);
  if (!a.sensors.empty() || a.noise)
    throw std::invalid_argument("--sensors/--noise: the synthetic sensor log is written for --scenario runs; allowed: --scenario FILE");
  if (a.engine != "jourdain")
    throw std::invalid_argument("--engine " + a.engine + ": open-loop runs from --speed-kph support the jourdain engine; "
                                "use --scenario for the other plants");
  if (a.out.empty()) throw std::invalid_argument("--out: an output CSV path is required");
  if (a.vehicle.empty()) throw std::invalid_argument("--vehicle: required for open-loop runs (or give --scenario)");
  io::check_output_not_input({"--out", a.out}, {{"--vehicle", a.vehicle}});
  const VehicleParams p = io::load_vehicle(a.vehicle);
  ModelConfig cfg = a.model;
  cfg.formulation = parse_formulation(a.formulation);
  const Equilibrium eq = straight_running_equilibrium(p, cfg, units::kph_to_mps(a.speed_kph));

  FullState Z0 = FullState::Zero();
  Z0.head<ix::n>() = eq.X;
  SimOptions opt;
  opt.duration = a.duration;
  opt.sample_dt = 1.0 / a.sample_rate_hz;
  opt.rel_tol = a.tol;
  opt.abs_tol = a.tol;
  opt.integrator = parse_integrator(a.integrator);
  opt.max_evaluations_per_second = a.budgets.max_evaluations_per_second;
  opt.max_evaluations = a.budgets.max_evaluations;
  opt.max_wall_seconds = a.budgets.max_wall_seconds;
  opt.progress = [&](double t, long evaluations, double wall) {  // runs longer than a few seconds
    std::cerr << "moto simulate: t = " << t << " of " << a.duration << " s, " << evaluations << " model evaluations, "
              << wall << " s\n";
  };
  const double t_step = a.step_time, tau = a.steer_torque_step, half = 0.5 * opt.sample_dt;
  const Trajectory tr = simulate(p, cfg, Z0, [&](double t, const FullState&) {
    Input u = eq.u;
    if (t >= t_step - half) u(iu::tau) = tau;
    return u;
  }, opt);

  std::vector<std::string> names{"time"}, units{"s"};
  for (int i = 0; i < ix::n; ++i) { names.push_back(kStateNames[i]); units.push_back(kStateUnits[i]); }
  names.insert(names.end(), {"x", "y"});
  units.insert(units.end(), {"m", "m"});
  for (int i = 0; i < iu::n; ++i) { names.push_back(kInputNames[i]); units.push_back("N m"); }
  // Every row is checked finite before it is written (the temporary is dropped otherwise); a run
  // that ended early says so in the file itself: a last line `# status: <status>: <message>`.
  io::write_file_atomic(a.out, [&](std::ostream& os) {
    write_csv_header(os, names, units);
    os << std::setprecision(12);
    Eigen::VectorXd row(1 + ifull::n + iu::n);
    for (size_t k = 0; k < tr.t.size(); ++k) {
      row << tr.t[k], tr.Z[k], tr.u[k];
      io::require_finite_row(a.out, k + 2, row, names);
      for (Eigen::Index i = 0; i < row.size(); ++i) os << (i ? "," : "") << row(i);
      os << "\n";
    }
    if (tr.status != SimStatus::completed) os << "# status: " << to_string(tr.status) << ": " << tr.message << "\n";
  });
  // A failed run is one error line (main: exit 2); the CSV it leaves ends with its status line.
  if (tr.status == SimStatus::integrator_failure)
    throw std::runtime_error(a.out + ": integrator failure: " + tr.message + " (" + std::to_string(tr.t.size()) +
                             " samples written, last line `# status: ...`)");
  std::cerr << "moto simulate: " << to_string(tr.status) << (tr.message.empty() ? "" : " (" + tr.message + ")") << ", "
            << tr.t.size() << " samples, " << tr.rhs_evaluations << " model evaluations -> " << a.out << "\n";
  if (a.json)
    print_json({{"command", "simulate"}, {"engine", a.engine}, {"status", to_string(tr.status)}, {"message", tr.message},
                {"samples", tr.t.size()}, {"model_evaluations", tr.rhs_evaluations}, {"files", std::vector<std::string>{a.out}}});
}
}  // namespace

void register_simulate(CLI::App& app) {
  auto a = std::make_shared<SimulateArgs>();
  CLI::App* cmd = app.add_subcommand("simulate", "Simulate from straight running; writes a CSV with a units header");
  std::vector<std::string> engines{"simbody"};  // the older name of `matched`
  for (runs::PlantKind k : runs::available_plant_kinds()) engines.push_back(runs::to_string(k));
  cmd->add_option("--engine", a->engine,
                  "Plant: " + runs::plant_names(runs::available_plant_kinds()) +
                      " (simbody: matched); plants other than jourdain need --scenario")
      ->check(CLI::IsMember(engines));
  cmd->add_option("--scenario", a->scenario, "Scenario file (closed-loop rider or replay); --out is then a directory")
      ->check(CLI::ExistingFile);
  cmd->add_option("--vehicle", a->vehicle, "Vehicle file (TOML), for open-loop runs")->check(CLI::ExistingFile);
  cmd->add_option("--speed-kph", a->speed_kph, "Initial straight-running speed [km/h]")->check(CLI::Range(10.0, 250.0));
  cmd->add_option("--duration", a->duration, "Duration [s]")->check(CLI::Range(1e-3, 3600.0));
  cmd->add_option("--steer-torque-step", a->steer_torque_step, "Steering torque step [N m] applied from --step-time")
      ->check(finite_number());
  cmd->add_option("--max-evals-per-second", a->budgets.max_evaluations_per_second,
                  "Stiffness guard: model evaluations allowed per simulated second (default 1e6)")
      ->check(CLI::Range(1e3, 1e12));
  cmd->add_option("--max-evals", a->budgets.max_evaluations, "Step budget: model evaluations of the run (default 1e8)")
      ->check(CLI::Range(1000L, 1000000000000L));
  cmd->add_option("--max-wall-seconds", a->budgets.max_wall_seconds, "Wall-clock budget of the run [s] (default 600)")
      ->check(CLI::Range(0.1, 1e6));
  cmd->add_option("--step-time", a->step_time, "Time of the steering torque step [s]")->check(CLI::Range(0.0, 3600.0));
  cmd->add_option("--rate-hz", a->sample_rate_hz, "Output and input-hold rate [Hz]")->check(CLI::Range(1.0, 1e5));
  // The older name, kept as a hidden alias (README, "The CLI"); not together with --rate-hz.
  cmd->add_option("--sample-rate-hz", a->sample_rate_hz, "Older name of --rate-hz")->check(CLI::Range(1.0, 1e5))->group("");
  cmd->add_option("--tol", a->tol, "Integrator relative and absolute tolerance")->check(CLI::Range(1e-14, 1e-2));
  cmd->add_option("--integrator", a->integrator,
                  "Jourdain integrator: rk45 (explicit Dormand-Prince 5(4), default) | rosenbrock (stiff: "
                  "L-stable Rosenbrock 4(3) with the exact Jacobian, e.g. for a very stiff steering damper)")
      ->check(CLI::IsMember({"rk45", "rosenbrock"}));
  cmd->add_option("--formulation", a->formulation, "body | inertial")->check(CLI::IsMember({"body", "inertial"}));
  add_model_options(*cmd, a->model);
  cmd->add_option("--sensors", a->sensors,
                  "With --scenario: sensor-set file (TOML); also writes DIR/sensors.csv, the `moto estimate` log schema");
  cmd->add_flag("--noise", a->noise, "With --sensors: add the set's noise and bias (as moto paper's IMU settings)");
  cmd->add_option("--seed", a->seed, "With --noise: base seed (default: moto paper's), per run as the suite seeds it")
      ->capture_default_str();
  cmd->add_option("--out", a->out, "Output CSV file (open loop) or directory (--scenario)")->required();
  cmd->add_flag("--json", a->json, "Status, samples and files written as one JSON object on stdout");
  cmd->callback([a, cmd] {
    if (cmd->count("--rate-hz") && cmd->count("--sample-rate-hz"))
      throw std::invalid_argument("--sample-rate-hz: the older name of --rate-hz; allowed: one of the two");
    // A scenario file sets its own vehicle, speed, duration, rate, tolerances and model (the
    // runs-layer plants): these open-loop options would be ignored there, so they are refused.
    if (!a->scenario.empty())
      for (const char* o : {"--vehicle", "--speed-kph", "--duration", "--steer-torque-step", "--step-time", "--rate-hz",
                            "--sample-rate-hz", "--tol", "--formulation", "--profile", "--contact", "--tyre-law"})
        if (cmd->count(o))
          throw std::invalid_argument(std::string(o) + ": an open-loop option; a --scenario run takes it from the scenario "
                                      "file (allowed with --scenario: --engine, --out, --sensors, --noise, --seed, "
                                      "--integrator and the budgets)");
    if (cmd->count("--seed") && !a->noise)
      throw std::invalid_argument("--seed: seeds the noise of --noise; allowed: with --noise");
    run_simulate(*a);
  });
}

}  // namespace moto::cli
