// `moto design --vehicle FILE --speed-kph V --sensors FILE [--weights FILE] [--rate-hz F]
//  --out gain.json [--header gain.h] [--schedule-kph V1,V2,... [--schedule-out s.json]
//  [--schedule-header s.h]] [--json] [--augmentation FILE]
//  [--profile ...] [--contact ...] [--tyre-law ...]`: the observer design chain at one
// speed (docs/observer.md sec. 2): equilibrium, exact A, B, C, D, observability report, CARE gain
// on the detectable part, ZOH + DARE gain at the sample rate; writes the gains JSON (and C
// headers, docs/observer.md sec. 7) atomically. With --augmentation: the augmented design on top
// (docs/observer.md sec. 11), --out is then the augmented gains JSON
// (moto/io/augmented_gain_io.hpp), read by `moto estimate` as well, --header and
// --schedule-header the augmented observer's C headers. Every gains file written carries the vehicle's
// content hash (moto/io/vehicle_hash.hpp, key "vehicle_hash"), which `moto estimate` checks
// against its --vehicle.
#include <iomanip>
#include <iostream>
#include <memory>
#include <utility>
#include <vector>

#include "commands.hpp"
#include "moto/estimator/observer/design.hpp"
#include "moto/estimator/units.hpp"
#include "moto/estimator/observer/augmentation.hpp"
#include "moto/estimator/observer/resistance_prior.hpp"
#include "moto/io/atomic_file.hpp"
#include "moto/io/augmentation_loader.hpp"
#include "moto/io/augmented_gain_io.hpp"
#include "moto/io/gain_header.hpp"
#include "moto/io/finite_output.hpp"
#include "moto/io/gain_io.hpp"
#include "moto/io/input_file.hpp"
#include "moto/io/sensor_loader.hpp"
#include "moto/io/vehicle_hash.hpp"
#include "moto/io/vehicle_loader.hpp"
#include "moto/io/weights_loader.hpp"
#include "model_options.hpp"
#include "output.hpp"

namespace moto::cli {

namespace {
struct DesignArgs {
  std::string vehicle, sensors, weights, out, header, schedule_out, augmentation;
  std::string schedule_header;  ///< scheduled observer's C header (docs/observer.md sec. 7)
  std::vector<double> schedule_kph;
  double speed_kph = 0.0;
  double rate_hz = -1.0;
  bool json = false;
  ModelConfig model;  // --profile, --contact, --tyre-law (model_options.hpp); recorded in the gains JSON
};

/// --schedule-kph as speeds [m/s], each checked; empty without the option. A schedule needs a
/// file to go to: --schedule-out (14-state schedule JSON) or --schedule-header (C header).
std::vector<double> schedule_speeds(const DesignArgs& a) {
  if (a.schedule_kph.empty() && !(a.schedule_out.empty() && a.schedule_header.empty()))
    throw std::invalid_argument("--schedule-out and --schedule-header need --schedule-kph V1,V2,...");
  if (!a.schedule_kph.empty() && a.schedule_out.empty() && a.schedule_header.empty())
    throw std::invalid_argument("--schedule-kph needs --schedule-out FILE or --schedule-header FILE");
  std::vector<double> speeds;
  for (double kph : a.schedule_kph) {
    obs::check_design_speed(units::kph_to_mps(kph));
    speeds.push_back(units::kph_to_mps(kph));
  }
  return speeds;
}

/// --augmentation: the augmented design on the base design `d`, written to --out, with --header
/// its C header and with --schedule-kph the augmented designs at those speeds as a scheduled C
/// header (--schedule-header; there is no augmented schedule JSON, so --schedule-out is refused).
void run_augmented(const DesignArgs& a, const VehicleParams& p, const obs::ObserverDesign& d, const SensorSet& set,
                   const obs::DesignWeights& w, const obs::DesignOptions& opt) {
  if (!a.schedule_out.empty())
    throw std::invalid_argument(
        "--augmentation: --schedule-out is the 14-state schedule JSON; the augmented schedule is written as a C "
        "header (--schedule-header)");
  const std::vector<double> speeds = schedule_speeds(a);
  // The augmentation's resistance prior is the model's total rolling resistance, acting only when the
  // vehicle file gives none (docs/observer.md sec. 11.7; dropped otherwise, so the gains JSON and the
  // headers carry it only when it acted): then the base design is redone on that model vehicle (the
  // file's hash stays p's).
  const obs::Augmentation aug = obs::prior_as_applied(p, io::load_augmentation(a.augmentation));
  const VehicleParams pm = obs::with_resistance_prior(p, aug);
  const obs::AugmentedDesign ad =
      obs::design_augmented(pm, aug.resistance_prior.on() ? obs::design_observer(pm, a.model, set, d.speed, w, opt) : d, aug);
  if (ad.L.size() > 0) io::require_adaptation_window(aug, ad.dt, a.augmentation);  // the runtime needs window >= dt
  std::vector<obs::AugmentedDesign> schedule;
  for (double v : speeds)
    schedule.push_back(obs::design_augmented(pm, obs::design_observer(pm, a.model, set, v, w, opt), aug));
  // Every matrix a runtime reads is checked finite before anything is staged (as run_design's
  // require_finite_design): a NaN would otherwise be written as JSON null.
  io::require_finite_design(a.out + ": base", ad.base);
  for (const auto& [key, M] : {std::pair<const char*, const Eigen::MatrixXd*>{"A", &ad.model.A}, {"B", &ad.model.B},
                               {"C", &ad.model.C}, {"D", &ad.model.D}, {"G", &ad.G}, {"Ad", &ad.Ad}, {"Bd", &ad.Bd},
                               {"L", &ad.L}})
    io::require_finite_matrix(a.out, key, *M);
  const std::string text = io::augmented_gain_json(ad, io::vehicle_hash(p));
  io::StagedFiles files;  // all designed before anything is written (as run_design)
  files.stage(a.out, [&](std::ostream& os) { os << text; });
  if (!a.header.empty()) {
    const std::string h = io::augmented_gain_header(ad, "MOTO_OBS", a.header);
    files.stage(a.header, [&](std::ostream& os) { os << h; });
  }
  if (!schedule.empty()) {
    const std::string h = io::schedule_gain_header(schedule, "MOTO_SCHED", a.schedule_header);
    files.stage(a.schedule_header, [&](std::ostream& os) { os << h; });
  }
  files.commit();
  if (a.json) {
    std::cout << text;
    return;
  }
  std::cout << "augmented observer design '" << ad.augmentation.name << "' for " << p.name << " at " << a.speed_kph
            << " km/h, sensor set '" << d.sensors.name << "': " << ad.states() << " states, slowest pole "
            << std::setprecision(5) << ad.slowest_pole() << " 1/s";
  if (ad.dt > 0.0) std::cout << ", discrete at " << 1.0 / ad.dt << " Hz";
  std::cout << "\nwrote " << a.out << (a.header.empty() ? "" : ", " + a.header)
            << (a.schedule_header.empty() ? "" : ", " + a.schedule_header) << "\n";
  if (aug.calibration.on())  // docs/observer.md sec. 11.9: the gains file does not carry it (a log's record gives T)
    std::cout << "note: " << a.augmentation << ": [calibration] (the standstill gyro calibration) is not in the gains "
              << "file; moto estimate calibrates from a logged standstill record with --standstill FILE, without it it "
              << "starts the gyro biases at 0" << (aug.has_prior() ? " with their prior_std" : "") << "\n";
}

void run_design(const DesignArgs& a) {
  io::check_outputs_distinct({{"--out", a.out}, {"--header", a.header}, {"--schedule-out", a.schedule_out},
                              {"--schedule-header", a.schedule_header}},
                             {{"--vehicle", a.vehicle}, {"--sensors", a.sensors}, {"--weights", a.weights},
                              {"--augmentation", a.augmentation}});
  const VehicleParams p = io::load_vehicle(a.vehicle);
  const SensorSet set = io::load_sensor_set(a.sensors);
  const obs::DesignWeights w = a.weights.empty() ? obs::DesignWeights{} : io::load_weights(a.weights);
  const double V = units::kph_to_mps(a.speed_kph);
  obs::check_design_speed(V);
  if (a.rate_hz != -1.0 && !(a.rate_hz >= 0.0 && a.rate_hz <= 1e5))
    throw std::invalid_argument("--rate-hz " + std::to_string(a.rate_hz) + ": allowed 0 (continuous only) or (0, 1e5] Hz");
  obs::DesignOptions opt;
  opt.rate_hz = a.rate_hz;  // -1: the sensor set's rate_hz
  const obs::ObserverDesign d = obs::design_observer(p, a.model, set, V, w, opt);
  if (!a.augmentation.empty()) return run_augmented(a, p, d, set, w, opt);
  obs::GainSchedule schedule;
  if (const std::vector<double> speeds = schedule_speeds(a); !speeds.empty())
    schedule = obs::design_schedule(p, a.model, set, speeds, w, opt);
  // Everything is designed and checked finite before anything is written, and the files are
  // staged then renamed together (io::StagedFiles): a refusal or a failed write leaves none behind.
  io::require_finite_design(a.out, d);
  io::StagedFiles files;
  const std::string hash = io::vehicle_hash(p);  // provenance of every file below (vehicle_hash.hpp)
  const std::string gain_text = io::gain_json(d, hash);
  files.stage(a.out, [&](std::ostream& os) { os << gain_text; });
  if (!a.header.empty()) {
    const std::string header_text = io::gain_header(d);
    files.stage(a.header, [&](std::ostream& os) { os << header_text; });
  }
  if (!schedule.designs.empty()) {
    for (std::size_t i = 0; i < schedule.designs.size(); ++i)
      io::require_finite_design((a.schedule_out.empty() ? a.schedule_header : a.schedule_out) + ": designs[" +
                                    std::to_string(i) + "]",
                                schedule.designs[i]);
    if (!a.schedule_out.empty()) {
      const std::string schedule_text = io::schedule_json(schedule, hash);
      files.stage(a.schedule_out, [&](std::ostream& os) { os << schedule_text; });
    }
    if (!a.schedule_header.empty()) {
      const std::string h = io::schedule_gain_header(schedule, "MOTO_SCHED", a.schedule_header);
      files.stage(a.schedule_header, [&](std::ostream& os) { os << h; });
    }
  }
  files.commit();

  if (a.json) {
    std::cout << gain_text;
    return;
  }
  std::cout << "observer design for " << p.name << " at " << a.speed_kph << " km/h, sensor set '" << set.name
            << "', weights '" << w.name << "'\n";
  std::cout << "CARE residual " << std::setprecision(3) << d.riccati_residual << "; undetectable (no gain, open loop): "
            << obs::state_list(d.undetectable_states) << "\n";
  std::cout << "observer eigenvalues [1/s], slowest first:";
  for (Eigen::Index i = 0; i < d.observer_eigenvalues.size(); ++i) {
    const auto z = d.observer_eigenvalues(i);
    std::cout << (i % 5 == 0 ? "\n  " : "  ") << std::setprecision(5) << z.real();
    if (z.imag() != 0.0) std::cout << (z.imag() > 0 ? "+" : "-") << std::abs(z.imag()) << "i";
  }
  std::cout << "\nslowest observer pole " << d.slowest_pole() << " 1/s; weakly observable states: "
            << obs::state_list(d.observability.weak_states) << "\n";
  if (d.discrete)
    std::cout << "discrete at " << d.discrete->rate_hz << " Hz (current-estimate form): DARE residual "
              << std::setprecision(3) << d.discrete->riccati_residual << ", max |z| " << std::setprecision(6)
              << std::abs(d.discrete->eigenvalues(0)) << "; (Ad, C) detectable: " << (d.discrete->detectable ? "yes" : "no")
              << ", without the undetectable states: " << (d.discrete->detectable_reduced ? "yes" : "no") << "\n";
  if (!schedule.designs.empty()) {
    std::cout << "gain schedule at";
    for (const obs::ObserverDesign& sd : schedule.designs)
      std::cout << " " << std::setprecision(4) << units::mps_to_kph(sd.speed) << " km/h (slowest pole " << sd.slowest_pole() << ")";
    std::cout << "\n";
  }
  std::cout << "wrote " << a.out << (a.header.empty() ? "" : ", " + a.header)
            << (a.schedule_out.empty() ? "" : ", " + a.schedule_out)
            << (a.schedule_header.empty() ? "" : ", " + a.schedule_header) << "\n";
}
}  // namespace

void register_design(CLI::App& app) {
  auto args = std::make_shared<DesignArgs>();
  CLI::App* cmd = app.add_subcommand("design", "Observer gain at a speed: CARE + ZOH/DARE, gains JSON and C header (docs/observer.md sec. 2)");
  cmd->add_option("--vehicle", args->vehicle, "Vehicle file (TOML)")->required();
  cmd->add_option("--speed-kph", args->speed_kph, "Forward speed [km/h], 10..250")->required();
  cmd->add_option("--sensors", args->sensors, "Sensor-set file (TOML)")->required();
  cmd->add_option("--weights", args->weights, "Weights file (TOML), e.g. data/weights/default.toml; default: Q = I, R = diag(noise_density^2)");
  cmd->add_option("--rate-hz", args->rate_hz, "Sample rate of the discrete gain [Hz]; 0: continuous only")
      ->default_str("the sensor set's rate_hz");
  cmd->add_option("--out", args->out, "Gains JSON to write")->required();
  cmd->add_option("--header", args->header,
                  "C99 header to write: the arrays and, for a sampled design, MOTO_OBS_start/MOTO_OBS_step (docs/observer.md sec. 7); with --augmentation the augmented observer's");
  cmd->add_option("--schedule-kph", args->schedule_kph, "Also design a gain schedule at these speeds [km/h], e.g. 50,80,100")
      ->delimiter(',');
  cmd->add_option("--schedule-out", args->schedule_out, "Gain-schedule JSON to write (with --schedule-kph)");
  cmd->add_option("--schedule-header", args->schedule_header,
                  "C99 header of the scheduled discrete observer to write (with --schedule-kph): the gains at every grid speed, blended at the estimated v_x by MOTO_SCHED_step");
  cmd->add_option("--augmentation", args->augmentation,
                  "Augmentation file (TOML, e.g. data/augmentation/imu_aug.toml): --out is then the augmented gains JSON, --header and --schedule-header the augmented observer's");
  add_model_options(*cmd, args->model);
  cmd->add_flag("--json", args->json, "Print the gains JSON on stdout as well");
  cmd->callback([args] { run_design(*args); });
}

}  // namespace moto::cli
