#include "moto/estimator/units.hpp"
#include "moto/suite/paper_suite.hpp"

#include <algorithm>
#include <cmath>
#include <atomic>
#include <chrono>
#include <filesystem>
#include <map>
#include <memory>
#include <mutex>
#include <ostream>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "moto/bridge/estimation_run.hpp"
#include "moto/bridge/sensor_noise.hpp"
#include "moto/estimator/observer/design.hpp"
#include "moto/estimator/observer/augmentation_text.hpp"
#include "moto/estimator/observer/kalman_observer.hpp"
#include "moto/estimator/observer/observer.hpp"
#include "moto/estimator/observer/schedule.hpp"
#include "moto/estimator/observer/augmented_observer.hpp"
#include "moto/io/atomic_file.hpp"
#include "moto/io/augmentation_loader.hpp"
#include "moto/io/campaign_loader.hpp"  // io::content_hash
#include "moto/io/input_file.hpp"
#include "moto/io/input_error.hpp"
#include "moto/io/sensor_loader.hpp"
#include "moto/io/weights_loader.hpp"
#include "moto/io/path_resolve.hpp"
#include "moto/runs/plant.hpp"
#include "moto/runs/realistic_params_path.hpp"
#ifdef MOTO_HAVE_SIMBODY
#include "moto/runs/realistic_plant.hpp"  // realistic_params_for
#endif
#include "moto/runs/truth_log.hpp"
#include "normal_load_metrics.hpp"
#include "report_claims.hpp"
#include "run_outputs.hpp"
#include "settings.hpp"
#include "suite_internal.hpp"

namespace moto::suite {

namespace fs = std::filesystem;

namespace {

/// A relative path is looked up from the working directory, then each parent in turn
/// (moto::io::find_upwards), so the defaults work from anywhere inside the repository.
std::string find_input(const std::string& given, const char* what) {
  const io::PathLookup l = io::find_upwards_from_cwd(given);
  if (l.found) return *l.found;
  if (fs::path(given).is_absolute()) throw InputError(given, "", std::string(what) + " not found");
  throw InputError(given, "", std::string(what) + " not found in the working directory or any parent");
}

struct Job {
  std::size_t scenario = 0;
  runs::PlantKind plant = runs::PlantKind::jourdain;
};

struct Shared {
  const SuiteOptions* opt = nullptr;
  std::vector<rider::Scenario> scenarios;
  std::map<std::string, VehicleDesigns> designs;  ///< key: vehicle file
  SensorSet paper_set, imu_set, merged;
  obs::Augmentation paper_aug, imu_aug;
  std::vector<InputFile> inputs;  ///< SuiteResult::inputs
  /// per scenario (index as `scenarios`): scenario_inputs, hashed once right after loading;
  /// vehicle_realistic only when a realistic plant runs
  std::vector<std::vector<InputFile>> scenario_files;
  fs::path out;
  std::ostream* progress = nullptr;
  std::mutex progress_mutex;

  void say(const std::string& line) {
    if (!progress) return;
    std::lock_guard<std::mutex> lock(progress_mutex);
    *progress << line << std::endl;
  }
};

/// The record of one input file: `key`, the path `recorded` and the hash of the bytes at `found` (InputFile).
InputFile input_file(const std::string& key, const std::string& recorded, const std::string& found) {
  return {key, recorded, io::content_hash(io::read_input_file(found))};
}

/// find_input of the input file `key` (its SuiteOptions field), recorded in sh.inputs: the path as
/// given and the hash of its bytes (InputFile).
std::string read_input(Shared& sh, const char* key, const std::string& given, const char* what) {
  const std::string found = find_input(given, what);
  sh.inputs.push_back(input_file(key, given, found));
  return found;
}

/// NEES statistics of a run with a covariance: fraction inside the two-sided 95 % chi-square band
/// of 14 degrees of freedom (obs::chi_square_band_95) and the mean.
void summarize_nees(const bridge::EstimationResult& e, RunSummary& r) {
  r.has_nees = !e.nees.empty();
  if (!r.has_nees) return;
  const obs::ChiSquareBand band = obs::chi_square_band_95(ix::n);
  long inside = 0;
  double sum = 0.0;
  for (double v : e.nees) {
    inside += (v >= band.lo && v <= band.hi) ? 1 : 0;
    sum += v;
  }
  r.nees_inside = static_cast<double>(inside) / static_cast<double>(e.nees.size());
  r.nees_mean = sum / static_cast<double>(e.nees.size());
}

/// The states of a run's figure: all 14 for the paper report; v_x, phi, F_fy, F_ry for the
/// observer benchmark.
std::vector<int> figure_states(Report report) {
  if (report == Report::observers) return {ix::v_x, ix::phi, ix::F_fy, ix::F_ry};
  std::vector<int> all;
  for (int i = 0; i < ix::n; ++i) all.push_back(i);
  return all;
}

/// The scenario's recorded files (Shared::scenario_files) of a run: all of them on a realistic
/// plant, else without vehicle_realistic.
std::vector<InputFile> plant_inputs(const std::vector<InputFile>& files, bool realistic_plant) {
  std::vector<InputFile> v;
  for (const InputFile& f : files)
    if (realistic_plant || f.key != "vehicle_realistic") v.push_back(f);
  return v;
}

/// One observer setting over the job's record: observer, noise, estimation, files.
RunSummary run_setting(const Shared& sh, const rider::Scenario& s, const runs::RunRecord& rec, const Job& job,
                       Setting setting, const std::vector<Eigen::VectorXd>& y_clean, std::vector<State>& X_hat) {
  const std::string plant = runs::to_string(job.plant);
  RunSummary r;
  r.scenario = s.name;
  r.plant = plant;
  r.setting = setting;
  r.plant_status = rec.status;
  r.final_window = std::min(s.estimation.final_window, rec.samples.back().t - rec.samples.front().t);
  r.scales = nominal_scales(s.nominal_vehicle, s.speed);
  r.dir = (fs::path(s.name) / plant / to_string(setting)).string();
  const State X0 = obs::paper_initial_estimate(s.nominal_vehicle, s.speed);  // sec. 5
  const SettingSpec& spec = setting_spec(setting);
  for (const InputFile& f : sh.inputs)  // the files of the setting's inputs column (settings.cpp)
    for (unsigned bit = 1; bit <= in_kalman_bias_augmentation; bit <<= 1)
      if ((spec.inputs & bit) && f.key == input_key(static_cast<InputFlag>(bit))) r.inputs.push_back(f);
  for (const InputFile& f : plant_inputs(sh.scenario_files.at(job.scenario), job.plant == runs::PlantKind::realistic))
    r.inputs.push_back(f);
  // Sensors are sampled on the scenario's sample grid; the paper-set settings are noise-free, as in
  // the paper. Every IMU setting of the run gets the same noise realisation (label ".../imu").
  const std::uint64_t seed =
      bridge::seed_from_label(s.name + "/" + plant + "/" + (spec.imu ? "imu" : to_string(setting)), sh.opt->seed);
  const bridge::RideSensors ride{&sh.imu_set, s.sample_rate, seed};  // a standstill calibration's sensor model
  std::unique_ptr<obs::Observer> ob = spec.make({sh.designs.at(s.vehicle_file), s, X0, &ride}, r.observer);
  bridge::SensorNoise noise(spec.imu ? sh.imu_set : sh.paper_set, s.sample_rate, seed, /*enabled=*/spec.imu);
  // The observer's model vehicle (with an augmentation's resistance prior, docs/observer.md sec. 11.7):
  // the tap records the resistance estimates on it, and the normal loads are estimated on it.
  const VehicleDesigns& vd = sh.designs.at(s.vehicle_file);
  DisturbanceTap tap(*ob, setting == Setting::paper_aug ? vd.aug_paper_vehicle
                          : setting == Setting::imu_aug ? vd.aug_imu_vehicle
                                                        : s.nominal_vehicle);
  const std::vector<obs::AugmentedDesign>* aug = setting == Setting::paper_aug ? &vd.aug_paper
                                                 : setting == Setting::imu_aug ? &vd.aug_imu
                                                                               : nullptr;
  if (aug && !aug->empty() && aug->front().augmentation.resistance_prior.on()) {
    // The prior acted (settings.cpp design_all, obs::prior_as_applied); the plant's own f_r per wheel [-]:
    // the realistic plant's tyre carcasses (the default RealisticSettings, as plant_inputs), else the
    // scenario's vehicle, which the matched plant runs.
    const obs::ResistancePrior& p = aug->front().augmentation.resistance_prior;
    double f_f = s.nominal_vehicle.front_wheel.rolling_resistance, f_r = s.nominal_vehicle.rear_wheel.rolling_resistance;
    if (job.plant == runs::PlantKind::realistic) {
      const sim::RealisticParams rp = runs::realistic_params_for(s);
      f_f = rp.front_tyre.rolling_resistance;
      f_r = rp.rear_tyre.rolling_resistance;
    }
    r.resistance_prior = {true, p.rolling_resistance, p.low, p.high, f_f, f_r};
  }
  const bridge::EstimationResult e = bridge::run_estimation(rec, y_clean, tap, noise, X0, r.final_window, r.scales);
  normal_load_metrics(s, rec, e, tap, r);
  if (const obs::DisturbanceStates* t = ob->disturbance_states(); t && r.adaptation.alarms >= 0) {
    // The resets by cause, from the observer (RunSummary::Adaptation); the record's count of all
    // resets, read from the scales the run used, must be their sum.
    r.adaptation.input_resets = t->input_resets();
    if (t->nis_resets() + t->input_resets() != r.adaptation.resets)
      throw std::logic_error("adaptation record: " + std::to_string(r.adaptation.resets) + " resets of s, the observer counted " +
                             std::to_string(t->nis_resets()) + " NIS + " + std::to_string(t->input_resets()) + " input");
  }
  summarize_nees(e, r);
  r.cpu_per_update = e.cpu_per_update;
  r.metrics = e.metrics;
  r.static_estimate = e.static_estimate;
  r.static_truth = e.static_truth;
  const fs::path rdir = sh.out / r.dir;
  fs::create_directories(rdir);
  write_estimate_csv((rdir / "estimate.csv").string(), rec, e);  // metrics.json: in collect (with the claim)
  X_hat = e.X_hat;
  return r;
}

std::vector<RunSummary> run_job(Shared& sh, const Job& job, std::string& figure) {
  const rider::Scenario& s = sh.scenarios[job.scenario];
  const std::string plant = runs::to_string(job.plant);
  const auto t0 = std::chrono::steady_clock::now();
  runs::RunOptions ro;
  ro.sensors = &sh.merged;
  const runs::RunRecord rec = runs::run_plant(job.plant, s, ro);
  const double t_plant = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (rec.samples.size() < 2)
    throw std::runtime_error("the plant run has fewer than 2 samples (" + rec.status.message + ")");

  const fs::path dir_rel = fs::path(s.name) / plant;
  const fs::path dir = sh.out / dir_rel;
  fs::create_directories(dir);
  runs::write_truth_log((dir / "truth.csv").string(), rec);

  const std::vector<Eigen::VectorXd> y = runs::measurements(rec);
  const int m_paper = sh.paper_set.size();
  const auto y_paper = bridge::channel_slice(y, 0, m_paper);
  const auto y_imu = bridge::channel_slice(y, m_paper, sh.imu_set.size());
  const std::vector<Setting>& settings = sh.opt->settings;
  std::vector<RunSummary> out;
  std::vector<std::vector<State>> estimates(settings.size());  // X_hat per setting, for the figure
  for (std::size_t k = 0; k < settings.size(); ++k)
    out.push_back(run_setting(sh, s, rec, job, settings[k], setting_spec(settings[k]).imu ? y_imu : y_paper,
                              estimates[k]));
  if (sh.opt->figures && sh.opt->report == Report::paper) {  // observers: one figure per scenario, after all runs
    std::vector<Curve> curves;
    for (std::size_t k = 0; k < settings.size(); ++k) curves.push_back({to_string(settings[k]), &estimates[k]});
    plot_states((dir / "states.png").string(), s.name + " - " + plant + " plant", runs::sample_times(rec),
                runs::states(rec), curves, figure_states(sh.opt->report));
    figure = (dir_rel / "states.png").string();
  }
  const double t_all = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::ostringstream os;
  os.precision(3);
  os << "moto paper: " << s.name << " on " << plant << ": " << to_string(rec.status.status) << ", "
     << rec.samples.size() << " samples, plant " << t_plant << " s, total " << t_all << " s";
  sh.say(os.str());
  return out;
}

std::string noise_summary(const SensorSet& set, double fs) {
  std::ostringstream os;
  os.precision(3);
  os << "IMU set `" << set.name << "` sampled at the scenario rate; per channel sigma = ND sqrt(f_s) and bias: ";
  for (int i = 0; i < set.size(); ++i) {
    const auto& c = set.channels[i];
    os << (i ? ", " : "") << to_string(c.channel) << " " << c.noise_density * std::sqrt(fs) << " / " << c.bias << " "
       << unit_of(c.channel);
  }
  return os.str();
}

/// The plants of the run: opt.plants (names, runs::parse_plant_kind) or the build's defaults.
std::vector<runs::PlantKind> suite_plants(const SuiteOptions& opt) {
  if (opt.plants.empty()) return runs::default_plant_kinds();
  std::vector<runs::PlantKind> k;
  for (const std::string& p : opt.plants) {
    try {
      k.push_back(runs::parse_plant_kind(p));
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument("--plant " + p + ": " + e.what());
    }
  }
  return k;
}

/// Every *.toml of the scenario directory (sorted by file name), filtered by opt.only.
void load_scenarios(Shared& sh, const std::string& dir) {
  const SuiteOptions& opt = *sh.opt;
  if (!fs::is_directory(dir)) throw InputError(dir, "", "not a directory; allowed: a directory of scenario files");
  std::vector<std::string> files;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.is_regular_file() && e.path().extension() == ".toml") files.push_back(e.path().string());
  std::sort(files.begin(), files.end());
  for (const auto& f : files) {
    rider::Scenario s = rider::load_scenario(f);
    if (!s.estimation.present)
      throw InputError(f, "estimation", "missing; allowed: every scenario of the paper suite has an [estimation] table");
    if (!opt.only.empty() && std::find(opt.only.begin(), opt.only.end(), s.name) == opt.only.end()) continue;
    for (const auto& o : sh.scenarios)
      if (o.name == s.name) throw InputError(f, "scenario.name", "'" + s.name + "' is used by " + o.file + " too");
    sh.scenarios.push_back(std::move(s));
  }
  for (const auto& name : opt.only)
    if (std::none_of(sh.scenarios.begin(), sh.scenarios.end(), [&](const auto& s) { return s.name == name; }))
      throw std::invalid_argument("--only " + name + ": no scenario of that name in " + dir);
  if (sh.scenarios.empty()) throw InputError(dir, "", "no scenario file (*.toml) in the directory");
}

/// The two sensor sets and their merge; their rates must be every scenario's sample grid.
void load_sensors(Shared& sh) {
  sh.paper_set = io::load_sensor_set(read_input(sh, input_key(in_paper_sensors), sh.opt->paper_sensors, "paper sensor set"));
  sh.imu_set = io::load_sensor_set(read_input(sh, input_key(in_imu_sensors), sh.opt->imu_sensors, "IMU sensor set"));
  sh.merged = bridge::merged_sensor_set(sh.paper_set, sh.imu_set);
  for (const auto& s : sh.scenarios)
    for (const SensorSet* set : {&sh.paper_set, &sh.imu_set})
      if (std::abs(set->rate_hz - s.sample_rate) > 1e-9 * s.sample_rate)
        throw InputError(s.file, "scenario.sample_rate",
                         std::to_string(s.sample_rate) + " Hz differs from the rate_hz " + std::to_string(set->rate_hz) +
                             " Hz of sensor set '" + set->name + "'; allowed: the sensor rate (sensors are sampled on the scenario's grid)");
}

/// Runs the jobs on a small pool of threads; results and figures per job. Throws
/// std::runtime_error naming every failed job.
void run_jobs(Shared& sh, const std::vector<Job>& jobs, int n_threads, std::vector<std::vector<RunSummary>>& results,
              std::vector<std::string>& figures) {
  results.assign(jobs.size(), {});
  figures.assign(jobs.size(), {});
  std::vector<std::string> errors(jobs.size());
  std::atomic<std::size_t> next{0};
  auto worker = [&]() {
    for (std::size_t j = next++; j < jobs.size(); j = next++) {
      try {
        results[j] = run_job(sh, jobs[j], figures[j]);
      } catch (const std::exception& e) {
        errors[j] = sh.scenarios[jobs[j].scenario].name + " on " + runs::to_string(jobs[j].plant) + ": " + e.what();
      }
    }
  };
  std::vector<std::thread> pool;
  for (int i = 0; i < n_threads; ++i) pool.emplace_back(worker);
  for (auto& t : pool) t.join();
  std::string failed;
  for (const auto& e : errors)
    if (!e.empty()) failed += (failed.empty() ? "" : "; ") + e;
  if (!failed.empty()) throw std::runtime_error(failed);  // the command's name: the caller's (the CLI prefixes it)
}

/// Per scenario: its runs in job order and its figures; then the claims (report_claims.cpp) and
/// the metrics.json of every run and scenario.
void collect(const Shared& sh, const std::vector<Job>& jobs, std::vector<std::vector<RunSummary>>& results,
             const std::vector<std::string>& figures, SuiteResult& r) {
  for (std::size_t i = 0; i < sh.scenarios.size(); ++i) {
    ScenarioOutcome so;
    so.scenario = sh.scenarios[i];
    bool realistic = false;
    for (const Job& job : jobs) realistic = realistic || (job.scenario == i && job.plant == runs::PlantKind::realistic);
    so.inputs = plant_inputs(sh.scenario_files[i], realistic);
    for (std::size_t j = 0; j < jobs.size(); ++j)
      if (jobs[j].scenario == i) {
        for (auto& x : results[j]) so.runs.push_back(std::move(x));
        if (!figures[j].empty()) so.figures.push_back(figures[j]);
      }
    r.scenarios.push_back(std::move(so));
  }
  evaluate_claims(r);
  for (const ScenarioOutcome& so : r.scenarios) {
    nlohmann::json arr = nlohmann::json::array();
    for (const auto& x : so.runs) {
      arr.push_back(metrics_json(x));
      write_json((sh.out / x.dir / "metrics.json").string(), arr.back());
    }
    write_json((sh.out / so.scenario.name / "metrics.json").string(), arr);
  }
}

}  // namespace

std::string reported_path(const std::string& resolved) {
  // normalised first: "a/../../x" must not read as a path below the working directory
  const std::string rel = fs::path(resolved).lexically_normal().lexically_relative(fs::current_path()).string();
  const bool below = !rel.empty() && *fs::path(rel).begin() != "..";  // first component, not a "..x" name
  return below ? rel : resolved;
}

std::vector<InputFile> scenario_inputs(const rider::Scenario& s, bool realistic_plant) {
  std::vector<InputFile> v{input_file("scenario", reported_path(s.file), s.file),
                           input_file("vehicle", reported_path(s.vehicle_file), s.vehicle_file)};
  if (realistic_plant) {  // the file realistic_params_for reads with the default RealisticSettings
    const std::string companion = runs::realistic_params_path(s);
    v.push_back(input_file("vehicle_realistic", reported_path(companion), companion));
  }
  return v;
}

SuiteResult run_paper_suite(const SuiteOptions& opt, std::ostream* progress) {
  const auto t_start = std::chrono::steady_clock::now();
  Shared sh;
  sh.opt = &opt;
  sh.progress = progress;

  // --- everything is loaded and validated before anything runs or is written ---
  const std::vector<runs::PlantKind> plants = suite_plants(opt);
  load_scenarios(sh, find_input(opt.scenario_dir, "scenario directory"));
#ifdef MOTO_HAVE_SIMBODY
  // The realistic plant's companion data of every scenario's vehicle (its [realistic] file),
  // refused here rather than by a job after others have written their runs.
  if (std::find(plants.begin(), plants.end(), runs::PlantKind::realistic) != plants.end())
    for (const rider::Scenario& s : sh.scenarios) (void)runs::realistic_params_for(s);
#endif
  // The scenario and vehicle files of every run, hashed once here, right after loading (not again
  // per setting and for the report, which a file edited during the run could make disagree).
  const bool realistic = std::find(plants.begin(), plants.end(), runs::PlantKind::realistic) != plants.end();
  for (const rider::Scenario& s : sh.scenarios) sh.scenario_files.push_back(scenario_inputs(s, realistic));
  load_sensors(sh);
  const std::string paper_aug_file = read_input(sh, input_key(in_paper_augmentation), opt.paper_augmentation, "augmentation file");
  sh.paper_aug = io::load_augmentation(paper_aug_file);
  if (sh.paper_aug.calibration.on() &&  // make_paper_aug has no standstill start: refused, not dropped silently
      std::find(opt.settings.begin(), opt.settings.end(), Setting::paper_aug) != opt.settings.end())
    throw InputError(paper_aug_file, "calibration",
                     "paper+aug runs without a standstill calibration (docs/observer.md sec. 11.9 calibrates imu+aug); "
                     "allowed: a file without [calibration]");
  sh.imu_aug = io::load_augmentation(read_input(sh, input_key(in_imu_augmentation), opt.imu_augmentation, "augmentation file"));
  const obs::DesignWeights w = io::load_weights(read_input(sh, input_key(in_weights), opt.weights, "weights file"));
  const obs::DesignWeights kalman_w = io::load_weights(read_input(sh, input_key(in_kalman_weights), opt.kalman_weights, "Kalman weights file"));
  // Recorded only: design_all reads these two itself (imu+aug's weights only when that setting runs).
  if (std::find(opt.settings.begin(), opt.settings.end(), Setting::imu_aug) != opt.settings.end())
    read_input(sh, input_key(in_imu_aug_weights), opt.imu_aug_weights, "imu+aug design weights");
  read_input(sh, input_key(in_kalman_bias_augmentation), opt.kalman_bias_augmentation, "Kalman bias augmentation");
  design_all(sh.scenarios, opt, sh.paper_set, sh.imu_set, sh.paper_aug, sh.imu_aug, w, kalman_w, sh.designs,
             [&](const std::string& line) { sh.say(line); });

  sh.out = fs::path(opt.out_dir);
  if (opt.commit_out_dir) opt.commit_out_dir();
  else fs::create_directories(sh.out);
  fs::remove(sh.out / "report.md");  // a failed run must not leave an old, complete-looking report

  // --- jobs: one per scenario and plant, run by a small pool of threads ---
  std::vector<Job> jobs;
  for (std::size_t i = 0; i < sh.scenarios.size(); ++i)
    for (runs::PlantKind p : plants) jobs.push_back({i, p});
  const int n_threads = std::max(1, std::min<int>(opt.jobs > 0 ? opt.jobs : static_cast<int>(std::thread::hardware_concurrency()),
                                                  static_cast<int>(jobs.size())));
  sh.say("moto paper: " + std::to_string(jobs.size()) + " plant runs (" + std::to_string(sh.scenarios.size()) +
         " scenarios x " + std::to_string(plants.size()) + " plants) x " + std::to_string(opt.settings.size()) + " observer settings on " +
         std::to_string(n_threads) + " threads");
  std::vector<std::vector<RunSummary>> results;
  std::vector<std::string> figures;
  run_jobs(sh, jobs, n_threads, results, figures);

  SuiteResult r;
  for (runs::PlantKind p : plants) r.plants.push_back(runs::to_string(p));
  r.jobs = n_threads;
  r.imu_noise_summary = noise_summary(sh.imu_set, sh.scenarios.front().sample_rate);
  // The files loaded, not the defaults, on the sets they run on; paper+aug always runs the steady
  // gain (settings.cpp make_paper_aug), so a paper file's prior_std / [adaptation] is said unused.
  // The resistance prior is described where it acted (on a vehicle file without f_r, sec. 11.7), else
  // said unused: the designs carry it only then (design_all, obs::prior_as_applied).
  obs::Augmentation paper_aug = sh.paper_aug;
  paper_aug.resistance_prior = obs::ResistancePrior{};
  for (const auto& [file, d] : sh.designs)
    if (!d.aug_paper.empty() && d.aug_paper.front().augmentation.resistance_prior.on())
      paper_aug.resistance_prior = d.aug_paper.front().augmentation.resistance_prior;
  r.paper_aug_states = obs::describe(paper_aug, sh.paper_set).states + obs::unused_text(sh.paper_aug, "steady gain");
  if (sh.paper_aug.resistance_prior.on() && !paper_aug.resistance_prior.on())
    r.paper_aug_states += "; its rolling-resistance prior not used: the vehicle file gives f_r";
  const obs::AugmentationText imu_aug_text = obs::describe(sh.imu_aug, sh.imu_set);
  r.imu_aug_states = imu_aug_text.states;
  r.imu_aug_runtime = imu_aug_text.runtime;
  r.kalman_aug_states = kalman_aug_states(sh.designs.begin()->second);  // every vehicle's model loads the one file
  r.inputs = sh.inputs;
  collect(sh, jobs, results, figures, r);
  if (opt.figures && opt.report == Report::observers) draw_observer_figures(r, opt.out_dir);
  r.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();
  const std::string md = opt.report == Report::paper ? report_markdown(r, opt) : observers_report_markdown(r, opt);
  io::write_file_atomic((sh.out / "report.md").string(), [&](std::ostream& os) { os << md; });
  sh.say("moto paper: wrote " + (sh.out / "report.md").string());
  return r;
}

}  // namespace moto::suite
