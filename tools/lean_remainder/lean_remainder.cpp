// moto_lean_remainder: exploratory measurement of what makes imu+aug's static lean, F_fy and F_ry
// errors on the straights after the standstill gyro calibration (docs/observer.md sec. 11.10). Not part
// of ctest (its refusals are: one line, exit 2).
//
//   predict  the linear prediction (obs::time_varying_window_error, tv_static_response.hpp): the
//            time-varying filter's error recursion on the design's own discrete pair (the suite's imu+aug
//            design at 50 / 80 / 100 km/h, data/weights/imu_aug.toml, the augmentation file, its P_0 with
//            the calibrated gyro states' sigma_0); the final-window mean (12..15 s) per bias of imu.toml
//            alone (a state's start minus its truth, or an output offset for a channel without a state:
//            w_y, f_z), the calibration's residual (b_hat - b, computed with the suite's seeds) and the
//            ride's own noise (SensorNoise on the suite's seed), per plant label (the seeds differ);
//   runs     the suite's imu+aug on straight_50/80/100kph of scenarios/paper, the Jourdain, matched and
//            realistic plants, per variant:
//            each bias of imu.toml zeroed in the RIDE's sensor file (the observer's design reads no
//            bias), all zeroed, the realistic plant's features switched off in a copy of its companion
//            file (tyre crown, rolling resistance, aerodynamic lift and centre of pressure), and the
//            straights run 30 s (the final window 27..30 s) for whether the remainder still decays;
//   sweep    the accel_bias_y process weight times a factor: the f_y bias step's remaining fraction in
//            the final window per schedule speed and the noise spread of the window means (sec. 11.10);
//   rule     the ship rule of sec. 11.10 (rule_mode below; written before its runs): AUG_FILE, the
//            candidate, against the shipped imu_aug.toml as it was then (accel_bias_y weight 1e-6);
//   expected rule E of sec. 11.11 (expected_mode below; the lead's, written before its runs): the
//            accel_bias_y weight F x 1e-6, F in 1e3..2e4, against F = 1 (shipped then), by expected error.
// AUG_FILE replaces data/augmentation/imu_aug.toml (predict, sweep, runs: a candidate).
//
// Usage (from anywhere): moto_lean_remainder OUT_DIR predict|sweep|runs|rule|expected [AUG_FILE] [JOBS]
#include <cmath>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <fstream>
#include <array>
#include <sstream>
#include <string>
#include <system_error>
#include <vector>

#include "../adaptation_tuning/bias_variants.hpp"
#include "../standstill_calibration/imu_aug_rows.hpp"
#include "bias_inputs.hpp"
#include "moto/bridge/sensor_noise.hpp"
#include "moto/bridge/standstill_calibration.hpp"
#include "moto/estimator/observer/augmentation.hpp"
#include "moto/estimator/observer/augmented_tv_observer.hpp"
#include "moto/estimator/observer/design.hpp"
#include "moto/estimator/observer/tv_static_response.hpp"
#include "moto/estimator/state.hpp"
#include "moto/estimator/units.hpp"
#include "moto/io/augmentation_loader.hpp"
#include "moto/io/input_error.hpp"
#include "moto/io/scenario_loader.hpp"
#include "moto/io/sensor_loader.hpp"
#include "moto/io/vehicle_loader.hpp"
#include "moto/io/weights_loader.hpp"
#include "moto/suite/paper_suite.hpp"

using namespace moto;
namespace fs = std::filesystem;

namespace {

const std::string kSource = MOTO_SOURCE_DIR;
const std::string kImu = kSource + "/data/sensors/imu.toml";
const std::vector<double> kSpeeds{50.0, 80.0, 100.0};  // [km/h] the suite's straights
using tools::kBiasNames;  // imu.toml's bias order

std::string read(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read " + path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}
void write(const fs::path& path, const std::string& text) {
  std::ofstream out(path);
  out << text;
  if (!out) throw std::runtime_error("cannot write " + path.string());
}
/// text with every line starting with `key =` (after indentation) replaced by `key = value`; count checked.
std::string replace_key(const std::string& text, const std::string& key, const std::string& value, int count) {
  std::istringstream in(text);
  std::ostringstream out;
  int n = 0;
  for (std::string line; std::getline(in, line);) {
    const std::size_t b = line.find_first_not_of(' ');
    if (b != std::string::npos && line.compare(b, key.size() + 2, key + " =") == 0) {
      line = key + " = " + value;
      ++n;
    }
    out << line << "\n";
  }
  if (n != count) throw std::runtime_error("replace_key " + key + ": " + std::to_string(n) + " lines, expected " + std::to_string(count));
  return out.str();
}

/// imu.toml with the six biases (imu.toml's order) replaced, written to dir/name.
std::string sensor_file(const fs::path& dir, const std::string& name, const std::vector<double>& bias) {
  std::istringstream in(read(kImu));
  std::ostringstream out;
  std::size_t next = 0;
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("bias = ", 0) == 0 && next < bias.size()) {
      std::ostringstream s;
      s.precision(17);
      s << "bias = " << bias[next++];
      line = s.str();
    }
    out << line << "\n";
  }
  if (next != 6) throw std::runtime_error("imu.toml: expected six 'bias = ' lines");
  const fs::path p = dir / name;
  write(p, out.str());
  return p.string();
}
std::vector<double> imu_biases() {
  const SensorSet set = io::load_sensor_set(kImu);
  std::vector<double> b;
  for (const char* n : kBiasNames)
    for (const ChannelSpec& c : set.channels)
      if (std::string(to_string(c.channel)) == n) b.push_back(c.bias);
  return b;
}

// ---------------------------------------------------------------------------------------------- predict

struct Design {
  obs::AugmentedDesign d;
  std::vector<Eigen::Index> keep;
};
/// The suite's imu+aug design (gsxr1000.toml, imu.toml, data/weights/imu_aug.toml) at speed v [m/s] with
/// augmentation a.
Design design_with(const obs::Augmentation& a, double v) {
  const VehicleParams p = io::load_vehicle(kSource + "/data/vehicles/gsxr1000.toml");
  const SensorSet set = io::load_sensor_set(kImu);
  const obs::DesignWeights w = io::load_weights(kSource + "/data/weights/imu_aug.toml");
  Design r{obs::design_augmented(p, obs::design_observer(p, ModelConfig{}, set, v, w), a), {}};
  r.keep = obs::kept_states(r.d);
  return r;
}
Design design_at(double kph, const std::string& aug_file) {
  return design_with(io::load_augmentation(aug_file), units::kph_to_mps(kph));
}

/// n samples of the noise of SensorNoise(set, 200 Hz, seed) (the bias removed).
std::vector<Eigen::VectorXd> ride_noise(const SensorSet& set, std::uint64_t seed, int n) {
  bridge::SensorNoise noise(set, 200.0, seed, true);
  std::vector<Eigen::VectorXd> v;
  for (int k = 0; k < n; ++k) v.push_back(noise.apply(Eigen::VectorXd::Zero(set.size())) - noise.bias());
  return v;
}

using tools::aug_index;

void print_row(const char* what, const Eigen::VectorXd& e, int by) {
  std::printf("  %-34s phi %+8.4f deg  F_fy %+7.3f N  F_ry %+7.3f N  b_y err %+9.5f m/s^2\n", what,
              e(ix::phi) / units::kDeg, e(ix::F_fy), e(ix::F_ry), by >= 0 ? e(by) : 0.0);
}

/// P_0 of the suite's imu+aug with the standstill calibration applied (bridge::apply_standstill_calibration:
/// the calibrated gyro states' variance sigma_0^2, no covariance to the others) for the ride seed; resid:
/// n, b_hat - b on the calibrated states (bias: imu.toml's order), calibrated: n flags.
Eigen::MatrixXd calibrated_prior(const obs::AugmentedDesign& d, const obs::Augmentation& a, const SensorSet& set,
                                 std::uint64_t seed, const std::vector<double>& bias, Eigen::VectorXd& resid,
                                 std::vector<bool>& calibrated) {
  const int n = d.states();
  resid = Eigen::VectorXd::Zero(n);
  calibrated.assign(static_cast<std::size_t>(n), false);
  if (!a.calibration.on()) return obs::time_varying_prior(d);
  const bridge::RideSensors ride{&set, 200.0, seed};
  const bridge::StandstillCalibration c = bridge::standstill_calibration(a, set, ride);
  std::vector<int> states;
  for (std::size_t j = 0; j < c.states.size(); ++j) {
    const int s = ix::n + c.states[j];
    states.push_back(s);
    calibrated[static_cast<std::size_t>(s)] = true;
    const obs::Disturbance k = a.states[static_cast<std::size_t>(c.states[j])].kind;
    const std::string ch = k == obs::Disturbance::gyro_bias_x ? "w_x" : k == obs::Disturbance::gyro_bias_y ? "w_y" : "w_z";
    for (int i = 0; i < 6; ++i)
      if (ch == kBiasNames[i]) resid(s) = c.mean(static_cast<Eigen::Index>(j)) - bias[static_cast<std::size_t>(i)];
  }
  return obs::time_varying_prior_with(d, states, c.std);
}

int predict_mode(const std::string& aug_file) {
  const obs::Augmentation a = io::load_augmentation(aug_file);
  const std::vector<double> bias = imu_biases();
  const SensorSet set = io::load_sensor_set(kImu);
  constexpr double kDuration = 15.0, kWindow = 3.0;  // [s] scenarios/paper's straights
  for (double kph : kSpeeds) {
    const Design D = design_at(kph, aug_file);
    const obs::AugmentedDesign& d = D.d;
    const int n = d.states(), m = static_cast<int>(d.model.C.rows());
    const int N = static_cast<int>(std::lround(kDuration / d.dt)) + 1;
    const int by = aug_index(d, obs::Disturbance::accel_bias_y);
    std::printf("\n%g km/h (%d samples, window %.0f s)\n", kph, N, kWindow);
    for (const std::string plant : {"jourdain", "matched", "realistic"}) {
      const std::string scenario = "straight_" + std::to_string(static_cast<int>(kph)) + "kph";
      const std::uint64_t seed = bridge::run_noise_seed(scenario, plant, bridge::kSuiteNoiseSeed);
      Eigen::VectorXd resid;                // b_hat - b on the calibrated states
      std::vector<bool> calibrated_state;  // per augmented state
      const Eigen::MatrixXd P0 = calibrated_prior(d, a, set, seed, bias, resid, calibrated_state);
      std::printf(" %s (seed %llu)\n", plant.c_str(), static_cast<unsigned long long>(seed));
      const obs::TimeVaryingGains g = obs::time_varying_gains(D.d, P0, N);
      Eigen::VectorXd total = Eigen::VectorXd::Zero(n);
      for (int i = 0; i < 6; ++i) {
        const std::string ch = kBiasNames[i];
        const double b = bias[static_cast<std::size_t>(i)];
        Eigen::VectorXd e0 = Eigen::VectorXd::Zero(n), o = Eigen::VectorXd::Zero(m);
        const bool calibrated = tools::add_bias_input(d, ch, b, calibrated_state, e0, o);  // resid below
        const Eigen::VectorXd e = obs::time_varying_window_error(D.d, g, e0, o, {}, kWindow);
        total += e;
        print_row((ch + " bias " + std::to_string(b) + (calibrated ? " (calibrated)" : "")).c_str(), e, by);
      }
      const Eigen::VectorXd ec = obs::time_varying_window_error(D.d, g, resid, Eigen::VectorXd::Zero(m), {}, kWindow);
      print_row("calibration residual", ec, by);
      std::printf("    residual [rad/s]:");
      for (int i = ix::n; i < n; ++i)
        if (resid(i) != 0.0) std::printf(" %s %+.3e", to_string(a.states[static_cast<std::size_t>(i - ix::n)].kind), resid(i));
      std::printf("\n");
      // The ride's noise: the suite's SensorNoise on this seed, the bias removed.
      const Eigen::VectorXd en = obs::time_varying_window_error(D.d, g, Eigen::VectorXd::Zero(n), Eigen::VectorXd::Zero(m), ride_noise(set, seed, N), kWindow);
      print_row("ride noise", en, by);
      total += ec + en;
      print_row("sum (linear: biases + residual + noise)", total, by);
    }
  }
  return 0;
}


/// The accel_bias_y process weight f x 1e-6 (m/s^2)^2/s (sec. 11.10's sweep, whose factor 1 was the shipped
/// weight then; since sec. 11.11 shipped 5e-3 the factor stays on 1e-6, so the sweep reproduces): per
/// schedule speed the f_y bias step's
/// remaining fraction (final-window mean of the b_y error over its initial error), the lean per unit bias
/// and, at 50 / 80 / 100 km/h, the spread of the final-window means over kSeeds noise draws of imu.toml's
/// noise (seeds seed_from_label("sweep/<i>", 1), none of the suite's).
int sweep_mode(const std::string& aug_file) {
  constexpr int kSeeds = 100;
  constexpr double kWindow = 3.0, kRequired = 0.049787;  // [s]; e^-3 (header)
  const SensorSet set = io::load_sensor_set(kImu);
  const std::vector<double> bias = imu_biases();
  std::printf("| q_by factor | km/h | b_y left [-] | lean per b_y [deg/(m/s^2)] | F_ry per b_y [N/(m/s^2)] | noise std phi [deg] | F_fy [N] | F_ry [N] |\n"
              "|---|---|---|---|---|---|---|---|\n");
  for (double f : {1.0, 10.0, 100.0, 1e3, 2e3, 5e3, 1e4, 2e4, 5e4, 1e5}) {
    obs::Augmentation a = io::load_augmentation(aug_file);
    for (obs::DisturbanceSpec& st : a.states)
      if (st.kind == obs::Disturbance::accel_bias_y) st.process_weight = f * 1e-6;
    bool all = true;
    for (double kph : {30.0, 50.0, 80.0, 100.0, 130.0}) {
      const Design D = design_with(a, units::kph_to_mps(kph));
      const int n = D.d.states(), m = set.size(), N = 3001;
      Eigen::VectorXd resid;
      std::vector<bool> cal;
      const Eigen::MatrixXd P0 = calibrated_prior(D.d, a, set, 1, bias, resid, cal);  // the std only: no seed dependence
      const obs::TimeVaryingGains g = obs::time_varying_gains(D.d, P0, N);
      const int by = aug_index(D.d, obs::Disturbance::accel_bias_y);
      Eigen::VectorXd e0 = Eigen::VectorXd::Zero(n);
      e0(by) = -1.0;  // truth 1 m/s^2, start 0
      const Eigen::VectorXd e = obs::time_varying_window_error(D.d, g, e0, Eigen::VectorXd::Zero(m), {}, kWindow);
      const double left = e(by) / e0(by);
      all = all && std::abs(left) <= kRequired;
      std::printf("| %g | %g | %+.4f | %+.4f | %+.3f |", f, kph, left, e(ix::phi) / units::kDeg, e(ix::F_ry));
      if (kph == 50.0 || kph == 80.0 || kph == 100.0) {
        Eigen::Vector3d s1 = Eigen::Vector3d::Zero(), s2 = Eigen::Vector3d::Zero();
        for (int i = 0; i < kSeeds; ++i) {
          const Eigen::VectorXd en = obs::time_varying_window_error(D.d, g, Eigen::VectorXd::Zero(n), Eigen::VectorXd::Zero(m),
                                             ride_noise(set, bridge::seed_from_label("sweep/" + std::to_string(i), 1), N), kWindow);
          const Eigen::Vector3d x(en(ix::phi) / units::kDeg, en(ix::F_fy), en(ix::F_ry));
          s1 += x;
          s2 += x.cwiseProduct(x);
        }
        const Eigen::Vector3d sd = ((s2 - s1.cwiseProduct(s1) / kSeeds) / (kSeeds - 1)).cwiseSqrt();
        std::printf(" %.4f | %.3f | %.3f |\n", sd(0), sd(1), sd(2));
      } else {
        std::printf(" - | - | - |\n");
      }
      std::fflush(stdout);
    }
    std::printf("| %g | all | %s | | | | | |\n", f, all ? "meets e^-3 at every speed" : "misses e^-3 at some speed");
  }
  return 0;
}

// ------------------------------------------------------------------------------------------------- runs

struct Row {
  std::string plant, scenario;
  double phi = 0, F_fy = 0, F_ry = 0, b_y = 0;  ///< static errors [deg], [N], [N]; b_y_hat [m/s^2]
};

std::vector<Row> run(const fs::path& out, const std::string& tag, const std::string& scenario_dir,
                     const std::vector<std::string>& plants, const std::string& aug, const std::string& sensors, int jobs) {
  suite::SuiteOptions o;
  o.scenario_dir = scenario_dir;
  o.only = {"straight_50kph", "straight_80kph", "straight_100kph"};
  o.plants = plants;
  o.settings = {suite::Setting::imu_aug};
  o.out_dir = (out / ("run_" + tag)).string();
  o.imu_augmentation = aug;
  o.imu_sensors = sensors;
  o.imu_aug_weights = kSource + "/data/weights/imu_aug.toml";
  o.seed = bridge::kSuiteNoiseSeed;
  o.figures = false;
  o.jobs = jobs;
  const suite::SuiteResult r = suite::run_paper_suite(o, nullptr);
  const obs::Augmentation a = io::load_augmentation(aug);
  int by = -1;
  for (int i = 0; i < a.size(); ++i)
    if (a.states[static_cast<std::size_t>(i)].kind == obs::Disturbance::accel_bias_y) by = i;
  std::vector<Row> rows;
  for (const suite::ScenarioOutcome& s : r.scenarios)
    for (const suite::RunSummary& u : s.runs) {
      const auto& m = u.metrics;
      rows.push_back(Row{u.plant, s.scenario.name, m[ix::phi].static_error / units::kDeg, m[ix::F_fy].static_error,
                         m[ix::F_ry].static_error, by >= 0 && u.static_disturbances.size() > by ? u.static_disturbances(by) : 0.0});
    }
  fs::remove_all(o.out_dir);
  return rows;
}

void print(const std::string& variant, const std::vector<Row>& rows) {
  for (const Row& r : rows)
    std::printf("| %s | %s | %s | %+.4f | %+.3f | %+.3f | %+.5f |\n", variant.c_str(), r.plant.c_str(), r.scenario.c_str(),
                r.phi, r.F_fy, r.F_ry, r.b_y);
  std::fflush(stdout);
}

/// scenarios/paper's three straights with the vehicle `vehicle` and duration `duration` [s], in dir.
std::string scenario_dir(const fs::path& dir, const std::string& vehicle, double duration) {
  fs::create_directories(dir);
  for (const char* s : {"straight_50kph", "straight_80kph", "straight_100kph"}) {
    std::string t = read(kSource + "/scenarios/paper/" + s + ".toml");
    t = replace_key(t, "vehicle", "\"" + vehicle + "\"", 1);
    std::ostringstream d;
    d << duration;
    t = replace_key(t, "duration", d.str(), 1);
    write(dir / (std::string(s) + ".toml"), t);
  }
  return dir.string();
}
/// A copy of gsxr1000.toml whose realistic companion is gsxr1000_realistic.toml with `edits` applied, in dir.
std::string vehicle_copy(const fs::path& dir, const std::vector<std::pair<std::string, std::string>>& edits,
                         const std::vector<int>& counts) {
  fs::create_directories(dir);
  fs::copy_file(kSource + "/data/vehicles/gsxr1000.toml", dir / "gsxr1000.toml", fs::copy_options::overwrite_existing);
  std::string t = read(kSource + "/data/vehicles/gsxr1000_realistic.toml");
  for (std::size_t i = 0; i < edits.size(); ++i) t = replace_key(t, edits[i].first, edits[i].second, counts[i]);
  write(dir / "gsxr1000_realistic.toml", t);
  return (dir / "gsxr1000.toml").string();
}

int runs_mode(const fs::path& out, const std::string& aug, int jobs) {
  const std::vector<double> bias = imu_biases();
  const std::string paper = kSource + "/scenarios/paper";
  std::printf("augmentation %s\n| variant | plant | scenario | phi [deg] | F_fy [N] | F_ry [N] | b_y_hat [m/s^2] |\n"
              "|---|---|---|---|---|---|---|\n", aug.c_str());
  print("suite", run(out, "suite", paper, {"jourdain", "matched", "realistic"}, aug, kImu, jobs));
  for (int i = 0; i < 6; ++i) {
    std::vector<double> b = bias;
    b[static_cast<std::size_t>(i)] = 0.0;
    const std::string f = sensor_file(out, std::string("imu_no_") + kBiasNames[i] + ".toml", b);
    print(std::string(kBiasNames[i]) + " bias 0", run(out, kBiasNames[i], paper, {"jourdain", "matched", "realistic"}, aug, f, jobs));
  }
  print("all biases 0", run(out, "nobias", paper, {"jourdain", "matched", "realistic"}, aug,
                            sensor_file(out, "imu_no_bias.toml", std::vector<double>(6, 0.0)), jobs));
  // The realistic plant's features the model lacks, one at a time (the suite's biases).
  struct Feature {
    std::string name;
    std::vector<std::pair<std::string, std::string>> edits;
    std::vector<int> counts;
  };
  const std::vector<Feature> features{
      {"crown 0", {{"crown_radius", "0.0"}}, {2}},
      {"rolling resistance 0", {{"rolling_resistance", "0.0"}}, {2}},
      {"lift 0, pressure at G_r", {{"C_L", "0.0"}, {"centre_of_pressure", "[0.0, 0.0, 0.5712]"}}, {1, 1}},
  };
  for (const Feature& f : features) {
    const fs::path dir = out / ("plant_" + std::to_string(&f - features.data()));
    const std::string v = vehicle_copy(dir, f.edits, f.counts);
    print(f.name, run(out, "feature", scenario_dir(dir / "scenarios", v, 15.0), {"realistic"}, aug, kImu, jobs));
  }
  // The final window: the same runs 30 s long (window 27..30 s; the first 15 s's noise is the same).
  print("30 s run", run(out, "long", scenario_dir(out / "long", kSource + "/data/vehicles/gsxr1000.toml", 30.0),
                        {"jourdain", "matched", "realistic"}, aug, kImu, jobs));
  return 0;
}


// ------------------------------------------------------------------------------------------------- rule

std::string candidate_file(const fs::path& dir, const std::string& base, double F);  // (expected, below)

/// The ship rule of docs/observer.md sec. 11.10 (written and committed before its runs): the candidate
/// AUG_FILE against the shipped imu_aug.toml as it was then (its accel_bias_y weight 1e-6, written into
/// OUT_DIR; sec. 11.11 has since shipped 5e-3), imu+aug only, both plants:
///   (a) no straight of scenarios/paper (speed, rider-mass, off-design) has its static |lean|, |F_fy| or
///       |F_ry| error grow by more than the tie margins 0.01 deg / 0.25 N (sec. 11.9's);
///   (b) the overtaking's lean, F_fy and F_ry RMSE within 1.2x the shipped file's;
///   (c) no imu+aug claim verdict goes from met to not met;
///   (d) on the new bias draws I, J, K (seeds 20261223..20261225, bias_variants.hpp's generator, never run
///       before) on scenarios/tuning's three straights: no |lean| grows by more than 0.01 deg and the mean
///       |lean| over the 18 runs falls.
using RuleRow = tools::ImuAugRow;
std::vector<RuleRow> rule_run(const fs::path& out, const std::string& tag, const std::string& scenarios,
                              const std::vector<std::string>& only, const std::string& aug, const std::string& sensors,
                              std::uint64_t seed, int jobs) {
  suite::SuiteOptions o;
  o.scenario_dir = kSource + "/" + scenarios;
  o.only = only;
  o.out_dir = (out / ("rule_" + tag)).string();
  o.imu_augmentation = aug;
  o.imu_sensors = sensors;
  o.imu_aug_weights = kSource + "/data/weights/imu_aug.toml";
  o.seed = seed;
  o.jobs = jobs;
  return tools::imu_aug_rows(o);
}
void rule_print(const std::vector<RuleRow>& b, const std::vector<RuleRow>& c) {
  if (b.size() != c.size()) throw std::runtime_error("the two runs have different run lists");
  std::printf("| plant | scenario | phi [deg] shipped / candidate | F_fy [N] | F_ry [N] | RMSE phi [deg] | RMSE F_fy [N] | "
              "RMSE F_ry [N] | claim figure (met) |\n|---|---|---|---|---|---|---|---|---|\n");
  for (std::size_t i = 0; i < b.size(); ++i) {
    if (b[i].plant != c[i].plant || b[i].scenario != c[i].scenario) throw std::runtime_error("run order differs");
    std::printf("| %s | %s | %+.4f / %+.4f | %+.3f / %+.3f | %+.3f / %+.3f | %.3f / %.3f | %.2f / %.2f | %.2f / %.2f |",
                b[i].plant.c_str(), b[i].scenario.c_str(), b[i].phi, c[i].phi, b[i].F_fy, c[i].F_fy, b[i].F_ry, c[i].F_ry,
                b[i].phi_rms, c[i].phi_rms, b[i].F_fy_rms, c[i].F_fy_rms, b[i].F_ry_rms, c[i].F_ry_rms);
    if (b[i].claim) std::printf(" %.4g (%s) / %.4g (%s) |\n", b[i].figure, b[i].met ? "met" : "not met", c[i].figure,
                                c[i].met ? "met" : "not met");
    else std::printf(" - |\n");
  }
  std::fflush(stdout);
}
int rule_mode(const fs::path& out, const std::string& candidate, int jobs) {
  constexpr double kTiePhi = 0.01, kTieForce = 0.25, kRmseRatio = 1.2;  // (a), (d) [deg], [N]; (b) [-]
  const std::string shipped = candidate_file(out, kSource + "/data/augmentation/imu_aug.toml", 1.0);  // 1e-6 (above)
  std::printf("candidate %s against %s\n\n", candidate.c_str(), shipped.c_str());
  const std::vector<RuleRow> b = rule_run(out, "shipped", "scenarios/paper", {}, shipped, kImu, bridge::kSuiteNoiseSeed, jobs);
  const std::vector<RuleRow> c = rule_run(out, "candidate", "scenarios/paper", {}, candidate, kImu, bridge::kSuiteNoiseSeed, jobs);
  rule_print(b, c);
  bool a_ok = true, b_ok = true, c_ok = true, d_ok = true;
  for (std::size_t i = 0; i < b.size(); ++i) {
    if (b[i].scenario.rfind("overtaking", 0) == 0) {
      const bool ok = c[i].phi_rms <= kRmseRatio * b[i].phi_rms && c[i].F_fy_rms <= kRmseRatio * b[i].F_fy_rms &&
                      c[i].F_ry_rms <= kRmseRatio * b[i].F_ry_rms;
      std::printf("(b) %s %s: RMSE ratios phi %.3f, F_fy %.3f, F_ry %.3f: %s\n", b[i].plant.c_str(), b[i].scenario.c_str(),
                  c[i].phi_rms / b[i].phi_rms, c[i].F_fy_rms / b[i].F_fy_rms, c[i].F_ry_rms / b[i].F_ry_rms, ok ? "pass" : "FAIL");
      b_ok = b_ok && ok;
    } else {
      const bool ok = std::abs(c[i].phi) <= std::abs(b[i].phi) + kTiePhi && std::abs(c[i].F_fy) <= std::abs(b[i].F_fy) + kTieForce &&
                      std::abs(c[i].F_ry) <= std::abs(b[i].F_ry) + kTieForce;
      if (!ok) std::printf("(a) FAIL %s %s\n", b[i].plant.c_str(), b[i].scenario.c_str());
      a_ok = a_ok && ok;
    }
    if (b[i].claim && b[i].met && !(c[i].claim && c[i].met)) {
      std::printf("(c) FAIL %s %s: met -> not met\n", b[i].plant.c_str(), b[i].scenario.c_str());
      c_ok = false;
    }
  }
  double sum_b = 0, sum_c = 0;
  int count = 0;
  const std::vector<std::string> straights{"straight_60kph", "straight_90kph", "straight_100kph_tuning"};
  for (const tools::Variant& v : {tools::Variant{"I", 20261223, true}, tools::Variant{"J", 20261224, true},
                                  tools::Variant{"K", 20261225, true}}) {
    std::vector<double> bias;
    const std::string sensors = tools::sensor_file(kImu, out, v, bias);
    std::printf("\nvariant %s: seed %llu, biases f_x f_y f_z [m/s^2] w_x w_y w_z [rad/s] =", v.name.c_str(),
                static_cast<unsigned long long>(v.seed));
    for (double x : bias) std::printf(" %+.6f", x);
    std::printf("\n\n");
    const std::vector<RuleRow> vb = rule_run(out, v.name + "_shipped", "scenarios/tuning", straights, shipped, sensors, v.seed, jobs);
    const std::vector<RuleRow> vc = rule_run(out, v.name + "_candidate", "scenarios/tuning", straights, candidate, sensors, v.seed, jobs);
    rule_print(vb, vc);
    for (std::size_t i = 0; i < vb.size(); ++i) {
      sum_b += std::abs(vb[i].phi);
      sum_c += std::abs(vc[i].phi);
      ++count;
      if (std::abs(vc[i].phi) > std::abs(vb[i].phi) + kTiePhi) {
        std::printf("(d) FAIL %s %s %s\n", v.name.c_str(), vb[i].plant.c_str(), vb[i].scenario.c_str());
        d_ok = false;
      }
    }
  }
  std::printf("(d) mean |lean| over %d straights: shipped %.4f, candidate %.4f deg\n", count, sum_b / count, sum_c / count);
  d_ok = d_ok && sum_c < sum_b;
  std::printf("\nship rule (a) %s, (b) %s, (c) %s, (d) %s\n", a_ok ? "pass" : "FAIL", b_ok ? "pass" : "FAIL", c_ok ? "pass" : "FAIL",
              d_ok ? "pass" : "FAIL");
  return 0;
}

// --------------------------------------------------------------------------------------------- expected

/// Rule E of docs/observer.md sec. 11.11 (the lead's, written before its runs): the accel_bias_y process
/// weight F x 1e-6 (m/s^2)^2/s, F in kFactors (1: the shipped weight when the rule ran, the reference;
/// every F, 1 too, is written from AUG_FILE, so the runs reproduce with 5e-3 shipped since), judged by
///   straights  the RMS over M = 200 paired draws (seeds 20261300..20261499) of the linear prediction's
///              final-window static lean, F_fy, F_ry at scenarios/paper's and scenarios/tuning's three
///              straights; each draw's biases from bias_variants.hpp's generator (tools::bias_draw, the
///              one of sec. 11.5's draws: each bias uniform in +-1.5x imu.toml's largest of its kind), its
///              ride noise and calibration residual from the seed the suite gives that straight on the
///              realistic plant (bridge::run_noise_seed(straight, "realistic", draw seed));
///   overtaking scenarios/paper's overtaking_100kph through the suite on the matched and realistic plants,
///              N = 10 draws (seeds 20261500..20261509; sensors and suite seed as sec. 11.10's rule (d)):
///              the means over the draws of |static lean|, |static F_ry| and the RMSE of lean, F_fy, F_ry.
/// (1)..(3) are applied here; (4), the claim verdicts of `moto paper`, is a separate run.
const std::vector<double> kFactors{1.0, 1e3, 2e3, 5e3, 1e4, 2e4};  // [-] F; 1 the reference (1e-6)
constexpr std::uint64_t kStraightSeed0 = 20261300, kOvertakingSeed0 = 20261500;
constexpr int kStraightDraws = 200, kOvertakingDraws = 10;
constexpr double kOvertakingRatio = 1.2;  // (3): sec. 11.10's rule (b) factor
constexpr double kChoiceTie = 0.001;      // [deg] the choice's tie (smaller F)

/// base (an augmentation file) with accel_bias_y's process_weight F x 1e-6 (m/s^2)^2/s, in dir; its path.
std::string candidate_file(const fs::path& dir, const std::string& base, double F) {
  std::istringstream in(read(base));
  std::ostringstream out;
  bool in_by = false;
  int replaced = 0;
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("kind = ", 0) == 0) in_by = line.find("\"accel_bias_y\"") != std::string::npos;
    if (in_by && line.rfind("process_weight = ", 0) == 0) {
      char v[128];
      std::snprintf(v, sizeof v, "process_weight = %.6g  # (m/s^2)^2/s: rule E candidate F = %g", F * 1e-6, F);
      line = v;
      ++replaced;
      in_by = false;
    }
    out << line << "\n";
  }
  if (replaced != 1) throw std::runtime_error(base + ": expected one accel_bias_y process_weight line");
  char name[64];
  std::snprintf(name, sizeof name, "imu_aug_F%g.toml", F);
  const fs::path p = dir / name;
  write(p, out.str());
  return p.string();
}

/// imu.toml's set with the six biases (imu.toml's order) replaced.
SensorSet with_biases(const std::vector<double>& bias) {
  SensorSet set = io::load_sensor_set(kImu);
  for (int i = 0; i < 6; ++i)
    for (ChannelSpec& c : set.channels)
      if (std::string(to_string(c.channel)) == kBiasNames[i]) c.bias = bias[static_cast<std::size_t>(i)];
  return set;
}

/// One draw's inputs to the prediction at one straight: e0 (n), o (m), the noise (samples x m) and P_0.
struct DrawInput {
  Eigen::VectorXd e0, o;
  std::vector<Eigen::VectorXd> noise;
  Eigen::MatrixXd P0;
};

/// Per candidate and straight (six scenario files, relative to the source tree) the RMS over the draws of
/// the predicted static lean [deg], F_fy [N], F_ry [N].
std::vector<std::array<Eigen::Vector3d, 6>> expected_straights(const std::vector<obs::Augmentation>& cand,
                                                               const std::vector<std::string>& straights) {
  if (straights.size() != 6) throw std::runtime_error("rule E has six straights");
  std::vector<std::array<Eigen::Vector3d, 6>> rms(cand.size());  // [candidate][straight]: lean deg, F_fy N, F_ry N
  for (std::size_t s = 0; s < straights.size(); ++s) {
    const io::ScenarioSpec spec = io::load_scenario_spec(kSource + "/" + straights[s]);
    if (spec.sample_rate != 200.0) throw std::runtime_error(straights[s] + ": the prediction's noise is 200 Hz");
    // The draws' inputs, the same for every candidate (their state layout is the shipped design's).
    const Design D0 = design_with(cand[0], spec.estimation.design_speed);
    const int n = D0.d.states(), m = static_cast<int>(D0.d.model.C.rows());
    const int N = static_cast<int>(std::lround(spec.duration / D0.d.dt)) + 1;
    std::vector<DrawInput> in;
    for (int k = 0; k < kStraightDraws; ++k) {
      const std::uint64_t draw = kStraightSeed0 + static_cast<std::uint64_t>(k);
      const std::vector<double> bias = tools::bias_draw(draw);
      const SensorSet set = with_biases(bias);
      const std::uint64_t seed = bridge::run_noise_seed(spec.name, "realistic", draw);
      DrawInput x;
      std::vector<bool> calibrated;
      x.P0 = calibrated_prior(D0.d, cand[0], set, seed, bias, x.e0, calibrated);  // x.e0: the residual
      x.o = Eigen::VectorXd::Zero(m);
      for (int i = 0; i < 6; ++i) tools::add_bias_input(D0.d, kBiasNames[i], bias[static_cast<std::size_t>(i)], calibrated, x.e0, x.o);
      x.noise = ride_noise(set, seed, N);
      in.push_back(std::move(x));
    }
    for (std::size_t c = 0; c < cand.size(); ++c) {
      const Design D = design_with(cand[c], spec.estimation.design_speed);
      if (D.d.states() != n) throw std::runtime_error("candidate state layout differs");
      const obs::TimeVaryingGains g = obs::time_varying_gains(D.d, in[0].P0, N);
      std::vector<Eigen::Vector3d> x;
      for (const DrawInput& d : in) {
        // P_0 is the calibration's sigma_0 (noise densities and duration), the same for every draw.
        if (d.P0 != in[0].P0) throw std::runtime_error("the calibrated P_0 differs between draws");
        const Eigen::VectorXd e = obs::time_varying_window_error(D.d, g, d.e0, d.o, d.noise, spec.estimation.final_window);
        x.emplace_back(e(ix::phi) / units::kDeg, e(ix::F_fy), e(ix::F_ry));
      }
      rms[c][s] = tools::rms_over_draws(x);
    }
    std::fprintf(stderr, "expected: %s done\n", spec.name.c_str());
  }
  return rms;
}

int expected_mode(const fs::path& out, const std::string& base, int jobs) {
  const std::vector<std::string> straights{"scenarios/paper/straight_50kph.toml",  "scenarios/paper/straight_80kph.toml",
                                           "scenarios/paper/straight_100kph.toml", "scenarios/tuning/straight_60kph.toml",
                                           "scenarios/tuning/straight_90kph.toml", "scenarios/tuning/straight_100kph_tuning.toml"};
  std::vector<std::string> files;
  std::vector<obs::Augmentation> cand;
  for (double F : kFactors) {
    files.push_back(candidate_file(out, base, F));
    cand.push_back(io::load_augmentation(files.back()));
  }
  std::printf("rule E (docs/observer.md sec. 11.11), base %s\n\n", base.c_str());
  const auto rms = expected_straights(cand, straights);
  std::printf("straights: RMS over %d paired draws (seeds %llu..%llu) of the predicted static error\n\n"
              "| F | straight | RMS lean [deg] | RMS F_fy [N] | RMS F_ry [N] |\n|---|---|---|---|---|\n",
              kStraightDraws, static_cast<unsigned long long>(kStraightSeed0),
              static_cast<unsigned long long>(kStraightSeed0 + kStraightDraws - 1));
  std::vector<double> mean_lean(cand.size(), 0.0);
  for (std::size_t c = 0; c < cand.size(); ++c) {
    for (std::size_t s = 0; s < straights.size(); ++s) {
      std::printf("| %g | %s | %.4f | %.3f | %.3f |\n", kFactors[c], fs::path(straights[s]).stem().c_str(), rms[c][s](0),
                  rms[c][s](1), rms[c][s](2));
      mean_lean[c] += rms[c][s](0) / static_cast<double>(straights.size());
    }
  }
  std::printf("\n| F | mean RMS lean over the six straights [deg] |\n|---|---|\n");
  for (std::size_t c = 0; c < cand.size(); ++c) std::printf("| %g | %.4f |\n", kFactors[c], mean_lean[c]);
  std::fflush(stdout);

  // Overtaking: [candidate][plant matched, realistic] sums of |lean|, |F_ry|, RMSE lean, F_fy, F_ry.
  std::vector<std::array<std::array<double, 5>, 2>> ov(cand.size(), {{{0, 0, 0, 0, 0}, {0, 0, 0, 0, 0}}});
  const std::array<std::string, 2> plants{"matched", "realistic"};
  for (int k = 0; k < kOvertakingDraws; ++k) {
    const tools::Variant v{"O" + std::to_string(k), kOvertakingSeed0 + static_cast<std::uint64_t>(k), true};
    std::vector<double> bias;
    const std::string sensors = tools::sensor_file(kImu, out, v, bias);
    for (std::size_t c = 0; c < cand.size(); ++c) {
      char tag[64];
      std::snprintf(tag, sizeof tag, "%s_F%g", v.name.c_str(), kFactors[c]);
      const std::vector<RuleRow> r = rule_run(out, tag, "scenarios/paper", {"overtaking_100kph"}, files[c], sensors, v.seed, jobs);
      if (r.size() != 2) throw std::runtime_error("overtaking: expected two runs");
      for (const RuleRow& u : r) {
        const std::size_t p = u.plant == plants[0] ? 0 : 1;
        const double x[5] = {std::abs(u.phi), std::abs(u.F_ry), u.phi_rms, u.F_fy_rms, u.F_ry_rms};
        for (int q = 0; q < 5; ++q) ov[c][p][static_cast<std::size_t>(q)] += x[q] / kOvertakingDraws;
      }
    }
    std::fprintf(stderr, "expected: overtaking draw %d done\n", k);
  }
  std::printf("\novertaking_100kph: means over %d draws (seeds %llu..%llu) through the suite\n\n"
              "| F | plant | static lean [deg] | static F_ry [N] | RMSE lean [deg] | RMSE F_fy [N] | RMSE F_ry [N] |\n"
              "|---|---|---|---|---|---|---|\n",
              kOvertakingDraws, static_cast<unsigned long long>(kOvertakingSeed0),
              static_cast<unsigned long long>(kOvertakingSeed0 + kOvertakingDraws - 1));
  for (std::size_t c = 0; c < cand.size(); ++c)
    for (std::size_t p = 0; p < 2; ++p)
      std::printf("| %g | %s | %.4f | %.3f | %.4f | %.3f | %.3f |\n", kFactors[c], plants[p].c_str(), ov[c][p][0], ov[c][p][1],
                  ov[c][p][2], ov[c][p][3], ov[c][p][4]);

  // The rule, mechanically; candidate 0 is the reference (F = 1, the weight shipped when the rule ran).
  std::printf("\n| F | (1) | (2) | (3) | passes (1)-(3) |\n|---|---|---|---|---|\n");
  int chosen = -1;
  for (std::size_t c = 1; c < cand.size(); ++c) {
    bool r1 = mean_lean[c] < mean_lean[0], r2 = true, r3 = true;
    std::string why;
    for (std::size_t s = 0; s < straights.size(); ++s) {
      const std::string st = fs::path(straights[s]).stem().string();
      if (rms[c][s](0) > rms[0][s](0)) { r1 = false; why += " (1) " + st; }
      if (rms[c][s](1) > rms[0][s](1) || rms[c][s](2) > rms[0][s](2)) { r2 = false; why += " (2) " + st; }
    }
    if (!(mean_lean[c] < mean_lean[0])) why += " (1) mean";
    const char* q_names[5] = {"static lean", "static F_ry", "RMSE lean", "RMSE F_fy", "RMSE F_ry"};
    for (std::size_t p = 0; p < 2; ++p)
      for (std::size_t q = 0; q < 5; ++q)
        if (ov[c][p][q] > kOvertakingRatio * ov[0][p][q]) {
          r3 = false;
          char b[96];
          std::snprintf(b, sizeof b, " (3) %s %s %.2fx", plants[p].c_str(), q_names[q], ov[c][p][q] / ov[0][p][q]);
          why += b;
        }
    const bool pass = r1 && r2 && r3;
    std::printf("| %g | %s | %s | %s | %s%s |\n", kFactors[c], r1 ? "pass" : "FAIL", r2 ? "pass" : "FAIL", r3 ? "pass" : "FAIL",
                pass ? "yes" : "no:", why.c_str());
    // Smallest mean RMS lean; within kChoiceTie the smaller F (kFactors ascends, so the earlier one).
    if (pass && (chosen < 0 || mean_lean[c] < mean_lean[static_cast<std::size_t>(chosen)] - kChoiceTie)) chosen = static_cast<int>(c);
  }
  if (chosen < 0) std::printf("\nno candidate passes (1)-(3): imu_aug.toml stays as it is\n");
  else std::printf("\nchosen by (1)-(3): F = %g (mean RMS lean %.4f deg); (4), moto paper's imu+aug claim verdicts, to be checked\n",
                   kFactors[static_cast<std::size_t>(chosen)], mean_lean[static_cast<std::size_t>(chosen)]);
  return 0;
}

int parse_jobs(const std::string& text) {
  if (text.empty() || text.size() > 4 || text.find_first_not_of("0123456789") != std::string::npos) return 0;
  return std::stoi(text);
}

}  // namespace

int main(int argc, char** argv) {
  const std::string mode = argc > 2 ? argv[2] : "";
  if (argc < 3 || argc > 5 || (mode != "predict" && mode != "runs" && mode != "sweep" && mode != "rule" && mode != "expected")) {
    std::fprintf(stderr, "moto_lean_remainder: usage: moto_lean_remainder OUT_DIR predict|sweep|runs|rule|expected [AUG_FILE] [JOBS]\n");
    return 2;
  }
  const std::string aug = argc > 3 ? argv[3] : kSource + "/data/augmentation/imu_aug.toml";
  const int jobs = argc > 4 ? parse_jobs(argv[4]) : 2;
  if (jobs < 1) {
    std::fprintf(stderr, "moto_lean_remainder: JOBS '%s': allowed a whole number 1..9999\n", argv[4]);
    return 2;
  }
  const fs::path out = argv[1];
  std::error_code ec;
  fs::create_directories(out, ec);
  if (ec || !fs::is_directory(out)) {
    std::fprintf(stderr, "moto_lean_remainder: OUT_DIR '%s': cannot be created\n", argv[1]);
    return 2;
  }
  try {
    if (mode == "predict") return predict_mode(aug);
    if (mode == "sweep") return sweep_mode(aug);
    if (mode == "rule") return rule_mode(fs::absolute(out), aug, jobs);
    if (mode == "expected") return expected_mode(fs::absolute(out), aug, jobs);
    return runs_mode(fs::absolute(out), aug, jobs);
  } catch (const InputError& e) {
    std::fprintf(stderr, "moto_lean_remainder: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "moto_lean_remainder: %s\n", e.what());
    return 1;
  }
}
