// `moto observability --vehicle FILE --speed-kph V --sensors FILE [--weights FILE] [--horizon S] [--json]
//  [--profile ...] [--contact ...] [--tyre-law ...]`:
// observability report of the linearized model at straight running (docs/observer.md sec. 4): PBH per eigenvalue,
// unobservable / weakly observable modes and states, decoupled states, scaled Gramian and its
// condition number, detectability, and the reference slowest observer pole (identity process
// weights) with the sensor set and with wheel-speed sensors added.
#include <cmath>
#include <complex>
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>

#include "commands.hpp"
#include "moto/estimator/observer/design.hpp"
#include "moto/estimator/units.hpp"
#include "moto/io/gain_io.hpp"
#include "moto/io/sensor_loader.hpp"
#include "moto/io/vehicle_loader.hpp"
#include "moto/io/weights_loader.hpp"
#include "model_options.hpp"
#include "output.hpp"

namespace moto::cli {

namespace {
struct ObservabilityArgs {
  std::string vehicle, sensors, weights;
  double speed_kph = 0.0;
  double horizon = 5.0;
  bool json = false;
  ModelConfig model;  // --profile, --contact, --tyre-law (model_options.hpp)
};

std::string complex_text(std::complex<double> z) {
  std::ostringstream os;
  os << std::setprecision(5) << z.real();
  if (z.imag() != 0.0) os << (z.imag() > 0 ? " + " : " - ") << std::abs(z.imag()) << "i";
  return os.str();
}

void run_observability(const ObservabilityArgs& a) {
  const VehicleParams p = io::load_vehicle(a.vehicle);
  const SensorSet set = io::load_sensor_set(a.sensors);
  const obs::DesignWeights w = a.weights.empty() ? obs::DesignWeights{} : io::load_weights(a.weights);
  const double V = units::kph_to_mps(a.speed_kph);
  obs::check_design_speed(V);
  const ModelConfig& cfg = a.model;
  obs::DesignOptions opt;
  opt.rate_hz = 0.0;
  opt.observability.horizon = a.horizon;
  // The design runs the whole chain: equilibrium, A, C, R, the report, and the gain (whose
  // slowest pole is the practical measure of weak observability, docs/observer.md sec. 4).
  const obs::ObserverDesign d = obs::design_observer(p, cfg, set, V, w, opt);
  const obs::ObservabilityReport& r = d.observability;
  const double ref = obs::reference_slowest_pole(p, cfg, set, V);
  const SensorSet wheels = obs::with_wheel_speeds(set);
  const bool has_wheels = wheels.size() == set.size();
  const double ref_wheels = has_wheels ? ref : obs::reference_slowest_pole(p, cfg, wheels, V);

  if (a.json) {
    nlohmann::json j = nlohmann::json::parse(io::observability_json(r));
    j["vehicle"] = p.name;
    j["model"] = model_summary(cfg);
    j["speed"] = V;
    j["speed_kph"] = a.speed_kph;
    j["sensor_set"] = set.name;
    j["weights"] = w.name;
    j["slowest_observer_pole"] = d.slowest_pole();
    j["reference_slowest_pole"] = ref;
    j["reference_slowest_pole_with_wheel_speeds"] = ref_wheels;
    j["wheel_speed_set"] = wheels.name;
    std::cout << j.dump(2) << "\n";
    return;
  }
  std::cout << "observability of " << p.name << " at " << a.speed_kph << " km/h, sensor set '" << set.name << "' ("
            << to_string(cfg.formulation) << " formulation, " << model_summary(cfg) << ")\n";
  std::cout << "states scaled by nominal magnitudes, outputs by sqrt(R_ii); PBH threshold " << r.pbh_threshold
            << ", weak if information rate < " << r.weak_information_rate << " 1/s\n";
  std::cout << std::left << std::setw(24) << "  eigenvalue [1/s]" << std::setw(12) << "PBH sigma" << std::setw(12)
            << "(reduced)" << std::setw(13) << "info [1/s]" << std::setw(14) << "verdict" << "dominant states\n";
  for (const obs::ModeInfo& m : r.modes) {
    const std::string verdict = !m.observable ? (m.decoupled ? "UNOBS/decpl" : "UNOBSERVABLE") : m.weak ? "weak" : "observable";
    std::ostringstream sr, ir;
    sr << std::setprecision(3);
    ir << std::setprecision(4);
    if (std::isfinite(m.pbh_sigma_reduced)) sr << m.pbh_sigma_reduced; else sr << "-";
    if (std::isfinite(m.information_rate)) ir << m.information_rate; else ir << "-";
    std::cout << "  " << std::setw(22) << complex_text(m.eigenvalue) << std::setw(12) << std::setprecision(3)
              << m.pbh_sigma << std::setw(12) << sr.str() << std::setw(13) << ir.str() << std::setw(14) << verdict
              << obs::state_list(m.dominant_states) << "\n";
  }
  std::cout << std::right;
  std::cout << "unobservable states              " << obs::state_list(r.unobservable_states) << "\n";
  std::cout << "decoupled (open loop, no gain)   " << obs::state_list(r.decoupled_states) << "\n";
  std::cout << "weakly observable states         " << obs::state_list(r.weak_states) << "\n";
  std::cout << "detectable                       " << (r.detectable ? "yes" : "no") << "; without the decoupled states: "
            << (r.detectable_reduced ? "yes" : "no") << "\n";
  std::cout << "scaled Gramian over " << r.horizon << " s (decoupled states removed): lambda_min "
            << std::setprecision(4) << r.gramian_lambda_min << ", lambda_max " << r.gramian_lambda_max
            << ", condition " << r.gramian_condition << ", weakest direction " << obs::state_list(r.gramian_weakest_states)
            << "\n";
  std::cout << "slowest observer pole            " << d.slowest_pole() << " 1/s (weights '" << w.name << "')\n";
  std::cout << "reference slowest pole (Q = I, R = diag(nd^2)): " << ref << " 1/s with '" << set.name << "'";
  if (has_wheels)
    std::cout << " (the set has wheel-speed sensors)\n";
  else
    std::cout << ", " << ref_wheels << " 1/s with '" << wheels.name << "'\n";
}
}  // namespace

void register_observability(CLI::App& app) {
  auto args = std::make_shared<ObservabilityArgs>();
  CLI::App* cmd = app.add_subcommand("observability", "Observability report of the linearized model at a speed (docs/observer.md sec. 4)");
  cmd->add_option("--vehicle", args->vehicle, "Vehicle file (TOML)")->required();
  cmd->add_option("--speed-kph", args->speed_kph, "Forward speed [km/h], 10..250")->required();
  cmd->add_option("--sensors", args->sensors, "Sensor-set file (TOML), e.g. data/sensors/paper.toml")->required();
  cmd->add_option("--weights", args->weights, "Weights file (TOML); default: Q = I, R = diag(noise_density^2)");
  cmd->add_option("--horizon", args->horizon, "Gramian horizon [s]");
  add_model_options(*cmd, args->model);
  cmd->add_flag("--json", args->json, "Machine-readable output");
  cmd->callback([args] { run_observability(*args); });
}

}  // namespace moto::cli
