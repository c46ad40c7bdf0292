// `moto estimate --vehicle FILE --observer gain.json --log LOG.csv --out EST.csv [--initial-speed-kph V]`:
// offline estimation from a recorded log. The work is bridge::estimate_files
// (moto/bridge/offline_estimate.hpp, tested there); this file parses options and reports, and
// recognises an augmented gains JSON (format "moto.augmented_gain", `moto design --augmentation`,
// docs/observer.md sec. 11), which it runs here: the discrete AugmentedDiscreteObserver when every
// logged period equals the design's dt (relative 1e-9, the observer's own check), else the
// continuous AugmentedLinearObserver (exact ZOH per logged interval); same stepping convention,
// initial estimate and estimate CSV as bridge::estimate_log.
// Errors: one line `moto estimate: <file>: <column>: <message>` on stderr, exit code 2, and no
// output file (everything is checked before the estimate is written atomically).
#include <cmath>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <memory>
#include <stdexcept>
#include <string>

#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "moto/bridge/offline_estimate.hpp"
#include "moto/estimator/equilibrium.hpp"
#include "moto/estimator/observer/augmented_observer.hpp"
#include "moto/estimator/units.hpp"
#include "moto/io/augmented_gain_io.hpp"
#include "moto/io/input_error.hpp"
#include "moto/io/input_file.hpp"
#include "moto/io/vehicle_loader.hpp"

namespace moto::cli {

namespace {
struct EstimateArgs {
  std::string vehicle, observer, log, out;
  double initial_speed_kph = 0.0;
};

/// True if `path` is a JSON object with "format": "moto.augmented_gain" (anything else, also an
/// unreadable file, goes to bridge::estimate_files, which names the problem).
bool is_augmented_gain(const std::string& path) {
  std::ifstream in(path);
  if (!in) return false;
  const nlohmann::json j = nlohmann::json::parse(in, nullptr, /*allow_exceptions=*/false);
  return j.is_object() && j.contains("format") && j["format"].is_string() && j["format"] == "moto.augmented_gain";
}

/// The augmented observer of the file comment over the log; writes the estimate CSV last.
bridge::EstimateSeries estimate_augmented(const EstimateArgs& a, const bridge::EstimateOptions& opt,
                                          Eigen::VectorXd& d_final, obs::Augmentation& aug) {
  io::check_output_not_input({"--out", a.out}, {{"--vehicle", a.vehicle}, {"--observer", a.observer}, {"--log", a.log}});
  const VehicleParams p = io::load_vehicle(a.vehicle);
  const obs::AugmentedDesign d = io::load_augmented_gain_json(a.observer);
  bridge::check_gain_vehicle(a.observer, "base.vehicle", d.base.vehicle_name, a.vehicle, p);
  const bridge::SensorLog log = bridge::read_sensor_log(a.log, d.base.sensors);
  bool on_grid = d.dt > 0.0;
  for (std::size_t k = 1; k < log.t.size() && on_grid; ++k)
    on_grid = std::abs(log.t[k] - log.t[k - 1] - d.dt) <= 1e-9 * d.dt;  // the discrete runtime's own dt check
  bridge::EstimateSeries s;
  s.form = on_grid ? bridge::ObserverForm::discrete : bridge::ObserverForm::continuous;
  s.form_reason = on_grid ? "augmented '" + d.augmentation.name + "', every logged period is the design's dt; discrete"
                          : "augmented '" + d.augmentation.name + "', log not on the design's sample grid; continuous";
  s.step_dt = on_grid ? d.dt : 0.0;
  s.initial_speed = bridge::initial_speed(opt, d.base.speed);
  std::unique_ptr<obs::Observer> o;
  if (on_grid) o = std::make_unique<obs::AugmentedDiscreteObserver>(d);
  else o = std::make_unique<obs::AugmentedLinearObserver>(d);
  bridge::step_over_log(*o, p, log, s);
  d_final = on_grid ? static_cast<obs::AugmentedDiscreteObserver&>(*o).disturbances()
                    : static_cast<obs::AugmentedLinearObserver&>(*o).disturbances();
  aug = d.augmentation;
  bridge::write_estimate_csv(a.out, s.t, s.X_hat);  // last: every refusal above leaves nothing behind
  return s;
}

void run_estimate(const EstimateArgs& a) {
  bridge::EstimateOptions opt;
  if (a.initial_speed_kph != 0.0) {
    if (!(a.initial_speed_kph > 0.0 && a.initial_speed_kph <= units::mps_to_kph(kMaxEquilibriumSpeed)))
      throw std::invalid_argument("--initial-speed-kph " + std::to_string(a.initial_speed_kph) + ": allowed (0, " +
                                  std::to_string(units::mps_to_kph(kMaxEquilibriumSpeed)) + "] km/h");
    opt.initial_speed = units::kph_to_mps(a.initial_speed_kph);
  }
  Eigen::VectorXd d;
  obs::Augmentation aug;
  const bool augmented = is_augmented_gain(a.observer);
  const bridge::EstimateSeries s = augmented ? estimate_augmented(a, opt, d, aug)
                                             : bridge::estimate_files({a.vehicle, a.observer, a.log, a.out}, opt);
  const State& X = s.X_hat.back();
  std::cout << "moto estimate: " << s.t.size() << " samples, " << s.t.front() << " to " << s.t.back() << " s; "
            << s.form_reason << "; initial estimate at " << units::mps_to_kph(s.initial_speed) << " km/h\n";
  std::cout << std::setprecision(6) << "final estimate: v_x " << X(ix::v_x) << " m/s, F_fx " << X(ix::F_fx) << " N, F_rx "
            << X(ix::F_rx) << " N, phi " << X(ix::phi) << " rad\n";
  if (augmented) {
    std::cout << "final disturbance estimates:";
    for (int i = 0; i < aug.size(); ++i)
      std::cout << " " << obs::to_string(aug.states[i].kind) << " " << d(i) << " " << obs::unit_of(aug.states[i].kind);
    std::cout << "\n";
  }
  std::cout << "wrote " << a.out << "\n";
}
}  // namespace

void register_estimate(CLI::App& app) {
  auto args = std::make_shared<EstimateArgs>();
  CLI::App* cmd = app.add_subcommand(
      "estimate", "Run an observer (moto design gains JSON) over a recorded sensor log and write the estimate");
  cmd->add_option("--vehicle", args->vehicle, "Vehicle file (TOML); must be the vehicle the gain was designed for")->required();
  cmd->add_option("--observer", args->observer, "Gains JSON written by `moto design` (also with --augmentation: the augmented gains JSON)")->required();
  cmd->add_option("--log", args->log,
                  "Sensor log CSV: `time [s]`, one `channel [unit]` column per channel of the gain's sensor set, "
                  "`tau [N m]`, `tau_D [N m]`, `tau_Bf [N m]`, `tau_Br [N m]` (README, Offline estimation)")
      ->required();
  cmd->add_option("--out", args->out, "Estimate CSV to write: `time [s]` and the 14 states `name [unit]`")->required();
  cmd->add_option("--initial-speed-kph", args->initial_speed_kph,
                  "Speed V [km/h] of the paper's initial estimate (no slip, v_x = V, all else 0); default: the design speed");
  cmd->callback([args] {
    try {
      run_estimate(*args);
    } catch (const std::exception& e) {
      // The command's own one-line format; CLI::RuntimeError carries the exit code silently.
      std::cerr << "moto estimate: " << e.what() << "\n";
      throw CLI::RuntimeError(2);
    }
  });
}

}  // namespace moto::cli
