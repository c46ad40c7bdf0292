// `moto observability --vehicle FILE --speed-kph V --sensors FILE [--weights FILE] [--horizon S] [--json]
//  [--profile ...] [--contact ...] [--tyre-law ...] [--augmentation FILE]`:
// observability report of the linearized model at straight running (docs/observer.md sec. 4): PBH per eigenvalue,
// unobservable / weakly observable modes and states, decoupled states, scaled Gramian and its
// condition number, detectability, and the reference slowest observer pole (identity process
// weights) with the sensor set and with wheel-speed sensors added. With --augmentation, the report of
// the augmented pair follows (docs/observer.md sec. 11, "Observability of the augmented pair"): per
// disturbance state observable / detectable (obs::analyze_augmented), the pair's detectability and its
// scaled Gramian's figures; the base report is then of the design the augmented one is built on (the
// augmentation's rolling-resistance prior on the model vehicle when it acts, sec. 11.7).
#include <algorithm>
#include <cmath>
#include <complex>
#include <iomanip>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>

#include "commands.hpp"
#include "moto/estimator/observer/augmentation.hpp"
#include "moto/estimator/observer/design.hpp"
#include "moto/estimator/observer/resistance_prior.hpp"
#include "moto/estimator/units.hpp"
#include "moto/io/augmentation_loader.hpp"
#include "moto/io/augmented_gain_io.hpp"
#include "moto/io/gain_io.hpp"
#include "moto/io/sensor_loader.hpp"
#include "moto/io/vehicle_loader.hpp"
#include "moto/io/weights_loader.hpp"
#include "model_options.hpp"
#include "output.hpp"

namespace moto::cli {

namespace {
struct ObservabilityArgs {
  std::string vehicle, sensors, weights, augmentation;
  double speed_kph = 0.0;
  double horizon = 5.0;
  bool json = false;
  ModelConfig model;  // --profile, --contact, --tyre-law (model_options.hpp)
};

/// "resistance_front, resistance_rear" for indices into aug.states ("none" for an empty list).
std::string kinds_list(const obs::Augmentation& aug, const std::vector<int>& indices) {
  std::vector<int> states;
  for (int i : indices) states.push_back(ix::n + i);
  return obs::augmented_state_list(aug, states);
}

std::string complex_text(std::complex<double> z) {
  std::ostringstream os;
  os << std::setprecision(5) << z.real();
  if (z.imag() != 0.0) os << (z.imag() > 0 ? " + " : " - ") << std::abs(z.imag()) << "i";
  return os.str();
}

/// The Gramian's figures, one line (the base and the augmented report alike, docs/observer.md sec. 4).
void print_gramian(double horizon, double lambda_min, double lambda_max, double condition, const std::string& weakest) {
  std::cout << "scaled Gramian over " << horizon << " s (decoupled states removed): lambda_min " << std::setprecision(4)
            << lambda_min << ", lambda_max " << lambda_max << ", condition " << condition << ", weakest direction "
            << weakest << "\n";
}

/// The augmented pair's report (docs/observer.md sec. 11): one row per disturbance state, then the
/// pair's detectability and Gramian. Definitions: obs::AugmentedObservability.
void print_augmented(const obs::AugmentedObservability& o, const obs::Augmentation& aug, int states) {
  std::cout << "\naugmented pair '" << aug.name << "': " << states << " states (14 + " << aug.size()
            << " disturbances), disturbances scaled by their nominal magnitudes\n";
  std::cout << std::left << std::setw(22) << "  disturbance" << std::setw(10) << "unit" << std::setw(22) << "process"
            << std::setw(16) << "own mode [1/s]" << std::setw(14) << "info [s]" << "verdict\n";
  const auto in = [](const std::vector<int>& v, int i) { return std::find(v.begin(), v.end(), i) != v.end(); };
  for (int i = 0; i < aug.size(); ++i) {
    const obs::DisturbanceSpec& s = aug.states[static_cast<std::size_t>(i)];
    std::ostringstream process, mode, info;
    if (s.time_constant == 0.0) {
      process << "random walk";
      mode << 0;
    } else {
      process << "Gauss-Markov " << s.time_constant << " s";
      mode << std::setprecision(4) << -1.0 / s.time_constant;
    }
    info << std::setprecision(4) << o.disturbance_information(i);
    // Named (share >= 1 %) by an unobservable mode, stable or not (obs::AugmentedObservability). A pair
    // that is not detectable while naming no disturbance (its unstable unobservable directions carry
    // < 1 % on each, e.g. the paper set's random-walk resistance_total) is not said to observe any.
    const bool attributed = o.detectable || !o.undetectable_disturbances.empty();
    const std::string verdict = in(o.undetectable_disturbances, i)   ? "NOT DETECTABLE"
                                : in(o.unobservable_disturbances, i) ? "unobservable, detectable (stable mode)"
                                : attributed                         ? "observable"
                                                                     : "not named (share < 1 %)";
    std::cout << "  " << std::setw(20) << obs::to_string(s.kind) << std::setw(10) << obs::unit_of(s.kind)
              << std::setw(22) << process.str() << std::setw(16) << mode.str() << std::setw(14) << info.str() << verdict
              << "\n";
  }
  std::cout << std::right;
  std::cout << "unobservable states              " << obs::augmented_state_list(aug, o.unobservable_states) << "\n";
  std::cout << "undetectable disturbances        " << kinds_list(aug, o.undetectable_disturbances) << "\n";
  std::cout << "decoupled (open loop, no gain)   " << obs::augmented_state_list(aug, o.decoupled) << "\n";
  std::cout << "detectable (augmented pair)      " << (o.detectable ? "yes" : "no") << "\n";
  print_gramian(o.horizon, o.gramian_lambda_min, o.gramian_lambda_max, o.gramian_condition,
                obs::augmented_state_list(aug, o.gramian_weakest_states));
}

void run_observability(const ObservabilityArgs& a) {
  const VehicleParams p = io::load_vehicle(a.vehicle);
  const SensorSet set = io::load_sensor_set(a.sensors);
  const obs::DesignWeights w = a.weights.empty() ? obs::DesignWeights{} : io::load_weights(a.weights);
  const double V = units::kph_to_mps(a.speed_kph);
  obs::check_design_speed(V);
  // --augmentation: refused (file, key, what is allowed) before any design. Its rolling-resistance
  // prior is the model's when it acts (docs/observer.md sec. 11.7, as `moto design --augmentation`):
  // the base design, and so the base report, are then of that model vehicle.
  std::optional<obs::Augmentation> aug;
  if (!a.augmentation.empty()) {
    aug = obs::prior_as_applied(p, io::load_augmentation(a.augmentation));
    io::require_channels(*aug, set, a.augmentation);
  }
  const VehicleParams pm = aug ? obs::with_resistance_prior(p, *aug) : p;
  const ModelConfig& cfg = a.model;
  obs::DesignOptions opt;
  opt.rate_hz = 0.0;
  opt.observability.horizon = a.horizon;
  // The design runs the whole chain: equilibrium, A, C, R, the report, and the gain (whose
  // slowest pole is the practical measure of weak observability, docs/observer.md sec. 4).
  const obs::ObserverDesign d = obs::design_observer(pm, cfg, set, V, w, opt);
  const obs::ObservabilityReport& r = d.observability;
  const double ref = obs::reference_slowest_pole(pm, cfg, set, V);
  const SensorSet wheels = obs::with_wheel_speeds(set);
  const bool has_wheels = wheels.size() == set.size();
  const double ref_wheels = has_wheels ? ref : obs::reference_slowest_pole(pm, cfg, wheels, V);
  // The augmented pair on that design (obs::augment, analyze_augmented; not design_augmented, which
  // refuses an undetectable pair: the report is wanted most then).
  std::optional<obs::AugmentedModel> am;
  std::optional<obs::AugmentedObservability> ao;
  if (aug) {
    am = obs::augment(pm, d, *aug);
    ao = obs::analyze_augmented(*am, d.R, ix::n, opt.observability);
  }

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
    if (aug) {
      nlohmann::json ja = nlohmann::json::parse(io::augmented_observability_json(*ao, *aug));
      ja["name"] = aug->name;
      ja["file"] = a.augmentation;
      ja["states"] = am->A.rows();
      ja["resistance_prior_acts"] = aug->resistance_prior.on();
      j["augmentation"] = ja;
    }
    std::cout << j.dump(2) << "\n";
    return;
  }
  std::cout << "observability of " << p.name << " at " << a.speed_kph << " km/h, sensor set '" << set.name << "' ("
            << to_string(cfg.formulation) << " formulation, " << model_summary(cfg) << ")\n";
  if (aug && aug->resistance_prior.on())
    std::cout << "model vehicle with the augmentation's rolling-resistance prior f_r0 = "
              << aug->resistance_prior.rolling_resistance << " on both wheels (docs/observer.md sec. 11.7)\n";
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
  print_gramian(r.horizon, r.gramian_lambda_min, r.gramian_lambda_max, r.gramian_condition,
                obs::state_list(r.gramian_weakest_states));
  std::cout << "slowest observer pole            " << d.slowest_pole() << " 1/s (weights '" << w.name << "')\n";
  std::cout << "reference slowest pole (Q = I, R = diag(nd^2)): " << ref << " 1/s with '" << set.name << "'";
  if (has_wheels)
    std::cout << " (the set has wheel-speed sensors)\n";
  else
    std::cout << ", " << ref_wheels << " 1/s with '" << wheels.name << "'\n";
  if (aug) print_augmented(*ao, *aug, static_cast<int>(am->A.rows()));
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
  cmd->add_option("--augmentation", args->augmentation,
                  "Augmentation file (TOML, e.g. data/augmentation/imu_aug.toml): the report of the augmented pair "
                  "follows, each disturbance state observable / detectable, its Gramian (docs/observer.md sec. 11)");
  add_model_options(*cmd, args->model);
  cmd->add_flag("--json", args->json, "Machine-readable output");
  cmd->callback([args] { run_observability(*args); });
}

}  // namespace moto::cli
