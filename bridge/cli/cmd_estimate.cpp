// `moto estimate --vehicle FILE --observer GAIN --log LOG.csv --out EST.csv [--initial-speed-kph V]
//  [--unmeasured-inputs tau,tau_D,...] [--resample-hz R] [--truth TRUTH.csv [--final-window-s W]
//  [--no-figure]] [--standstill STILL.csv]`: offline estimation from a recorded log (README, "Offline estimation"). The work
// is in bridge/core (offline_estimate.hpp: gains of every format through Observer::update, the
// gain-vehicle hash check, unmeasured inputs held at u*; sensor_log.hpp: units, unmeasured input
// columns, resampling; unmeasured_inputs.hpp: what they cost; truth_compare.hpp: metrics and the
// error figure; standstill_record.hpp: the standstill gyro calibration); this file parses options, writes the files and prints the summary.
// Outputs, beside --out (EST = --out without its .csv): EST.csv, EST.report.md (always), and
// with --truth EST.metrics.json and EST.errors.png.
// Errors: one line `moto estimate: <file or option>: <column or key>: <message>` on stderr, exit
// code 2, and no output file: everything is computed first, the figure is drawn before anything
// else is written (a gnuplot failure leaves nothing), the text files are staged and renamed together.
#include <iomanip>
#include <iostream>
#include <memory>
#include <stdexcept>
#include <sstream>
#include <string>

#include "commands.hpp"
#include "output.hpp"
#include "moto/bridge/estimate_report.hpp"
#include "moto/bridge/offline_estimate.hpp"
#include "moto/bridge/standstill_record.hpp"
#include "moto/bridge/truth_compare.hpp"
#include "moto/bridge/unmeasured_inputs.hpp"
#include "moto/estimator/equilibrium.hpp"
#include "moto/estimator/state_scales.hpp"
#include "moto/estimator/units.hpp"
#include "moto/io/atomic_file.hpp"
#include "moto/io/input_error.hpp"
#include "moto/io/input_file.hpp"

namespace moto::cli {

namespace {
struct EstimateArgs {
  std::string vehicle, observer, log, out, unmeasured, truth, standstill;
  double initial_speed_kph = 0.0;
  double resample_hz = 0.0;
  double final_window = 1.0;
  bool no_figure = false;
  bool json = false;
};

/// EST of the file comment: --out without a trailing ".csv".
std::string stem_of(const std::string& out) {
  const std::string ext = ".csv";
  return out.size() > ext.size() && out.compare(out.size() - ext.size(), ext.size(), ext) == 0
             ? out.substr(0, out.size() - ext.size())
             : out;
}

bridge::EstimateOptions estimate_options(const EstimateArgs& a) {
  bridge::EstimateOptions opt;
  if (a.initial_speed_kph != 0.0) {
    if (!(a.initial_speed_kph > 0.0 && a.initial_speed_kph <= units::mps_to_kph(kMaxEquilibriumSpeed)))
      throw std::invalid_argument("--initial-speed-kph " + std::to_string(a.initial_speed_kph) + ": allowed (0, " +
                                  std::to_string(units::mps_to_kph(kMaxEquilibriumSpeed)) + "] km/h");
    opt.initial_speed = units::kph_to_mps(a.initial_speed_kph);
  }
  return opt;
}

/// With a rolling-resistance prior that acted (the gains JSON's augmentation.resistance_prior,
/// docs/observer.md sec. 11.7) the resistance_total state is the resistance beyond the prior's d0 =
/// f_r0 (F_fz + F_rz): the words said after its name; empty for every other state.
std::string beyond_prior(const obs::Augmentation& aug, obs::Disturbance kind) {
  if (kind != obs::Disturbance::resistance_total || !aug.resistance_prior.on()) return "";
  std::ostringstream os;
  os << "beyond the prior's d0 = f_r0 (F_fz + F_rz), f_r0 = " << aug.resistance_prior.rolling_resistance;
  return os.str();
}

void print_summary(const EstimateArgs& a, const bridge::EstimateRun& r, const std::string& stem) {
  const bridge::EstimateSeries& s = r.series;
  const State& X = s.X_hat.back();
  std::cout << "moto estimate: " << s.t.size() << " samples, " << s.t.front() << " to " << s.t.back() << " s; "
            << s.form_reason << "; initial estimate at " << units::mps_to_kph(s.initial_speed) << " km/h\n";
  std::cout << std::setprecision(6) << "final estimate: v_x " << X(ix::v_x) << " m/s, F_fx " << X(ix::F_fx) << " N, F_rx "
            << X(ix::F_rx) << " N, phi " << X(ix::phi) << " rad\n";
  if (s.augmentation.size() > 0) {
    std::cout << "final disturbance estimates:";
    for (int i = 0; i < s.augmentation.size(); ++i) {
      const obs::Disturbance kind = s.augmentation.states[static_cast<std::size_t>(i)].kind;
      const std::string beyond = beyond_prior(s.augmentation, kind);
      std::cout << " " << obs::to_string(kind) << (beyond.empty() ? "" : " (" + beyond + ")") << " " << s.disturbances(i)
                << " " << obs::unit_of(kind);
    }
    std::cout << "\n";
  }
  if (r.standstill)
    std::cout << "standstill calibration: "
              << bridge::describe(*r.standstill, r.gain.augmented.augmentation, r.gain.augmented.augmentation.has_prior()) << "\n";
  std::cout << "wrote " << a.out << ", " << stem << ".report.md"
            << (a.truth.empty() ? "" : ", " + stem + ".metrics.json" + (a.no_figure ? "" : ", " + stem + ".errors.png")) << "\n";
}

/// --json of the summary: the same figures as print_summary, values with their units.
nlohmann::ordered_json summary_json(const EstimateArgs& a, const bridge::EstimateRun& r, const std::string& stem) {
  const bridge::EstimateSeries& s = r.series;
  const State& X = s.X_hat.back();
  nlohmann::ordered_json j;
  j["command"] = "estimate";
  j["samples"] = s.t.size();
  j["t_start"] = s.t.front();  // [s]
  j["t_end"] = s.t.back();     // [s]
  j["form"] = s.form_reason;
  j["initial_speed_kph"] = units::mps_to_kph(s.initial_speed);
  nlohmann::ordered_json fin;
  for (int i : {ix::v_x, ix::F_fx, ix::F_rx, ix::phi}) fin[kStateNames[i]] = {{"value", X(i)}, {"unit", kStateUnits[i]}};
  j["final_estimate"] = fin;
  nlohmann::ordered_json dist = nlohmann::ordered_json::array();
  for (int i = 0; i < s.augmentation.size(); ++i) {
    const auto kind = s.augmentation.states[static_cast<std::size_t>(i)].kind;
    dist.push_back({{"name", obs::to_string(kind)}, {"value", s.disturbances(i)}, {"unit", obs::unit_of(kind)}});
    if (const std::string beyond = beyond_prior(s.augmentation, kind); !beyond.empty()) dist.back()["meaning"] = beyond;
  }
  j["final_disturbances"] = dist;
  if (r.standstill) {  // docs/observer.md sec. 11.9
    const bridge::StandstillRecord& st = *r.standstill;
    const obs::Augmentation& aug = r.gain.augmented.augmentation;
    nlohmann::ordered_json states = nlohmann::ordered_json::array();
    for (std::size_t i = 0; i < st.calibration.states.size(); ++i) {
      const auto k = static_cast<Eigen::Index>(i);
      nlohmann::ordered_json e{{"name", obs::to_string(aug.states[static_cast<std::size_t>(st.calibration.states[i])].kind)},
                               {"mean", st.calibration.mean(k)}, {"unit", "rad/s"}};
      if (aug.has_prior()) e["prior_std"] = st.calibration.std(k);  // the steady gain has no prior
      states.push_back(e);
    }
    j["standstill_calibration"] = {{"file", st.path}, {"duration_s", st.duration}, {"samples", st.samples},
                                   {"rate_hz", st.rate_hz}, {"states", states}};
  }
  std::vector<std::string> files{a.out, stem + ".report.md"};
  if (!a.truth.empty()) files.push_back(stem + ".metrics.json");
  if (!a.truth.empty() && !a.no_figure) files.push_back(stem + ".errors.png");
  j["files"] = files;
  if (!r.vehicle_warning.empty()) j["warning"] = r.vehicle_warning;
  return j;
}

void run_estimate(const EstimateArgs& a) {
  const std::string stem = stem_of(a.out);
  const std::string report = stem + ".report.md", metrics = stem + ".metrics.json", png = stem + ".errors.png";
  std::vector<io::PathOption> outs{{"--out", a.out}, {"--out (report)", report}};
  if (!a.truth.empty()) {
    outs.push_back({"--out (metrics)", metrics});
    if (!a.no_figure) outs.push_back({"--out (figure)", png});
  }
  io::check_outputs_distinct(outs, {{"--vehicle", a.vehicle}, {"--observer", a.observer}, {"--log", a.log}, {"--truth", a.truth},
                                    {"--standstill", a.standstill}});
  if (!(a.resample_hz >= 0.0 && a.resample_hz <= 1e5))
    throw std::invalid_argument("--resample-hz " + std::to_string(a.resample_hz) + ": allowed (0, 1e5] Hz");
  if (!(a.final_window >= 0.0) || (a.final_window != 1.0 && a.truth.empty()))
    throw std::invalid_argument("--final-window-s: allowed a window >= 0 s, with --truth");
  bridge::EstimateFiles f{a.vehicle, a.observer, a.log, a.out};
  if (!a.unmeasured.empty()) f.log_options.unmeasured = bridge::parse_input_list("--unmeasured-inputs", a.unmeasured);
  f.log_options.resample_hz = a.resample_hz;
  f.standstill = a.standstill;
  const bridge::EstimateRun r = bridge::run_estimate_files(f, estimate_options(a));
  const auto unmeasured = bridge::analyze_unmeasured_inputs(r.p, r.gain.design, f.log_options.unmeasured);
  // The estimate rows are formatted (and refused if not finite) before the figure is drawn, so a
  // refusal leaves no file behind.
  std::ostringstream rows;
  bridge::write_estimate_rows(rows, a.out, r.series.t, r.series.X_hat);
  std::unique_ptr<bridge::TruthComparison> cmp;
  if (!a.truth.empty()) {
    const bridge::TruthSeries truth = bridge::read_truth_csv(a.truth);
    cmp = std::make_unique<bridge::TruthComparison>(bridge::compare_with_truth(
        a.truth, truth, r.series, a.final_window, nominal_scales(r.p, r.series.initial_speed)));
    if (!a.no_figure) bridge::draw_error_figure(png, *cmp, a.log);  // first: a failure leaves nothing else
  }
  io::StagedFiles files;
  files.stage(a.out, [&](std::ostream& os) { os << rows.str(); });
  const std::string md = bridge::estimate_report_markdown(f, r, unmeasured, cmp.get(), a.truth);
  files.stage(report, [&](std::ostream& os) { os << md; });
  if (cmp) {
    const std::string j = bridge::truth_metrics_json(*cmp, a.out, a.truth);
    files.stage(metrics, [&](std::ostream& os) { os << j; });
  }
  files.commit();
  if (!r.vehicle_warning.empty()) std::cerr << "moto estimate: warning: " << r.vehicle_warning << "\n";
  if (a.json) return print_json(summary_json(a, r, stem));
  print_summary(a, r, stem);
}
}  // namespace

void register_estimate(CLI::App& app) {
  auto args = std::make_shared<EstimateArgs>();
  CLI::App* cmd = app.add_subcommand(
      "estimate", "Run an observer (moto design gains, schedule or augmented JSON) over a recorded sensor log and write the estimate");
  cmd->add_option("--vehicle", args->vehicle, "Vehicle file (TOML); its parameters must hash as the gain's vehicle_hash")->required();
  cmd->add_option("--observer", args->observer,
                  "Gains JSON of `moto design`: --out (plain or --augmentation) or --schedule-out (gain schedule)")
      ->required();
  cmd->add_option("--log", args->log,
                  "Sensor log CSV: `time [s]`, one `channel [unit]` column per channel of the gain's sensor set, "
                  "`tau [N m]`, `tau_D [N m]`, `tau_Bf [N m]`, `tau_Br [N m]`; units deg, deg/s, km/h, g converted "
                  "(README, Offline estimation)")
      ->required();
  cmd->add_option("--out", args->out, "Estimate CSV to write: `time [s]` and the 14 states `name [unit]`; EST.report.md beside it")
      ->required();
  cmd->add_option("--initial-speed-kph", args->initial_speed_kph,
                  "Speed V [km/h] of the paper's initial estimate (no slip, v_x = V, all else 0); default: the design "
                  "speed; required with a gain schedule");
  cmd->add_option("--unmeasured-inputs", args->unmeasured,
                  "Inputs the log does not measure, comma separated (tau, tau_D, tau_Bf, tau_Br): held at the gain's u*; "
                  "a missing input column must be listed here");
  cmd->add_option("--resample-hz", args->resample_hz,
                  "Resample a jittered log onto R Hz (measurements linear, inputs zero-order hold; gaps over 3 periods refused)");
  cmd->add_option("--truth", args->truth,
                  "Truth CSV of a simulated run (`time [s]` and the 14 states): writes EST.metrics.json and EST.errors.png");
  cmd->add_option("--final-window-s", args->final_window, "With --truth: static-error window [s] at the end of the run (default 1)");
  cmd->add_flag("--no-figure", args->no_figure, "With --truth: no EST.errors.png (no gnuplot needed)");
  CLI::Option* standstill = cmd->add_option("--standstill", args->standstill,
                  "Standstill record CSV (ignition on, machine still, before the ride): `time [s]` and the log's channel "
                  "columns; starts an augmented gain's gyro-bias states at their means (docs/observer.md sec. 11.9)");
  cmd->add_flag("--json", args->json, "Machine-readable summary on stdout (one JSON object)");
  cmd->callback([args, standstill] {
    try {
      // An empty value (an unset shell variable) would run uncalibrated without a word.
      if (standstill->count() > 0 && args->standstill.empty())
        throw std::invalid_argument("--standstill: empty file name; allowed: a standstill record CSV");
      run_estimate(*args);
    } catch (const std::exception& e) {
      // The command's own one-line format; CLI::RuntimeError carries the exit code silently.
      std::cerr << "moto estimate: " << e.what() << "\n";
      throw CLI::RuntimeError(2);
    }
  });
}

}  // namespace moto::cli
