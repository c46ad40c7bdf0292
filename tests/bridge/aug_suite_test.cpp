// The Musts of the augmented settings (docs/observer.md sec. 11, 12; docs/paper_suite.md, "Where each
// mismatch must stands") measured by `moto paper` (the full 15 s scenarios, final window 3 s): on the
// realistic plant the straights at 50 / 80 / 100 km/h, the off-design and rider-mass straights and the
// overtaking; on the matched plant straight_80kph with and without rolling resistance, and the three
// straights with rolling resistance in the plant only; on the realistic
// plant with its rolling resistance at the ends of paper+aug's prior range (docs/observer.md sec. 11.7);
// and, with no suite run, the paper sensors' spread over the undetectable resistance (the bound behind
// "out of reach").
#define BOOST_TEST_MODULE aug_suite_test
#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>
#include <unistd.h>

#include <Eigen/Dense>
#include <nlohmann/json.hpp>

#include "moto/bridge/channel_sets.hpp"
#include "moto/bridge/standstill_calibration.hpp"
#include "moto/estimator/dynamics/model.hpp"
#include "moto/estimator/observer/augmentation.hpp"
#include "moto/estimator/observer/augmented_tv_observer.hpp"
#include "moto/estimator/observer/design.hpp"
#include "moto/estimator/observer/normal_loads.hpp"
#include "moto/estimator/observer/tv_static_response.hpp"
#include "moto/estimator/units.hpp"
#include "moto/io/augmentation_loader.hpp"
#include "moto/io/vehicle_loader.hpp"
#include "moto/io/input_error.hpp"
#include "moto/io/weights_loader.hpp"
#include "moto/io/realistic_params_loader.hpp"
#include "moto/io/sensor_loader.hpp"
#include "moto/rider/scenario.hpp"
#include "moto/runs/plant.hpp"
#include "moto/runs/run_record.hpp"
#include "moto/suite/paper_suite.hpp"
#include "test_paths.hpp"
#include "text_edit.hpp"
#include "vehicles.hpp"

using namespace moto;
namespace fs = std::filesystem;

namespace {
/// A truth-log column of the realistic run of `scenario`: (t [s], value) per sample.
std::vector<std::pair<double, double>> truth_column(const std::string& out_dir, const std::string& scenario,
                                                    const std::string& column) {
  std::ifstream f(fs::path(out_dir) / scenario / "realistic" / "truth.csv");
  std::string line, cell;
  BOOST_REQUIRE(std::getline(f, line));
  int col = -1, i = 0;
  for (std::stringstream h(line); std::getline(h, cell, ','); ++i)
    if (cell == column) col = i;
  BOOST_REQUIRE(col >= 0);
  std::vector<std::pair<double, double>> rows;  // (t [s], value)
  while (std::getline(f, line)) {
    std::stringstream r(line);
    std::vector<double> v;
    while (std::getline(r, cell, ',')) v.push_back(std::stod(cell));
    rows.emplace_back(v.at(0), v.at(static_cast<std::size_t>(col)));
  }
  BOOST_REQUIRE(!rows.empty());
  return rows;
}

/// Mean of a truth-log column over the final `window` [s] of the realistic run of `scenario`.
double final_window_mean(const std::string& out_dir, const std::string& scenario, const std::string& column,
                         double window) {
  const std::vector<std::pair<double, double>> rows = truth_column(out_dir, scenario, column);
  double sum = 0.0;
  int n = 0;
  for (const auto& tv : rows)
    if (tv.first >= rows.back().first - window) sum += tv.second, ++n;
  return sum / n;
}

/// The entry of `plant` / `setting` in `<out_dir>/<scenario>/metrics.json` (docs/paper_suite.md,
/// "Outputs"): the figures a must is judged on, read as the suite wrote them.
nlohmann::json metrics_entry(const std::string& out_dir, const std::string& scenario, const std::string& plant,
                             suite::Setting setting) {
  std::ifstream f(fs::path(out_dir) / scenario / "metrics.json");
  BOOST_REQUIRE_MESSAGE(f, "no metrics.json for " << scenario);
  const nlohmann::json all = nlohmann::json::parse(f);
  for (const nlohmann::json& j : all)
    if (j.at("plant") == plant && j.at("setting") == suite::to_string(setting)) return j;
  BOOST_FAIL("metrics.json of " << scenario << " has no run " << plant << " / " << suite::to_string(setting));
  return {};
}

/// Standard deviation [m/s^2] of the final-window mean of imu+aug's offset estimate b_x from the
/// imu set's white noise, from the design's own error covariance: the discrete design the suite runs
/// at `kph` (a schedule speed, so the scheduled gain is that design's), filter form
/// e_k = F e_k-1 - L v_k, F = (I - L C_a) A_d (augmented_observer.cpp; psi removed: decoupled),
/// v_k white with the suite's per-sample variance R = ND^2 / dt. Stationary covariance
/// P = F P F^T + L R L^T (Smith doubling), lag covariance Cov(e_k+j, e_k) = F^j P, and the mean of
/// N samples: Var = (N P_bb + 2 sum_j=1..N-1 (N - j) (F^j P)_bb) / N^2. No process noise and no
/// model error: the spread of the estimate about its settled value (~7.8e-4 m/s^2).
double offset_window_sigma(double kph, double window) {
  const VehicleParams& p = test::gsxr1000();
  const SensorSet set = io::load_sensor_set(test::source_path("data/sensors/imu.toml"));
  const obs::Augmentation a = io::load_augmentation(test::source_path("data/augmentation/imu_aug.toml"));
  const obs::DesignWeights w = io::load_weights(test::source_path("data/weights/imu_aug.toml"));
  const obs::AugmentedDesign d =
      obs::design_augmented(p, obs::design_observer(p, ModelConfig{}, set, units::kph_to_mps(kph), w), a);
  BOOST_REQUIRE(a.states.back().kind == obs::Disturbance::accel_bias_x);  // imu_aug.toml: b_x last
  std::vector<int> keep;  // every augmented state but psi
  for (int i = 0; i < d.states(); ++i)
    if (i != ix::psi) keep.push_back(i);
  const int r = static_cast<int>(keep.size()), m = static_cast<int>(d.model.C.rows()), b = r - 1;
  const Eigen::MatrixXd Fn = (Eigen::MatrixXd::Identity(d.states(), d.states()) - d.L * d.model.C) * d.Ad;  // n x n [-]
  Eigen::MatrixXd F(r, r), L(r, m);  // r x r [-]; r x m [state unit / channel unit]
  for (int i = 0; i < r; ++i) {
    L.row(i) = d.L.row(keep[i]);
    for (int j = 0; j < r; ++j) F(i, j) = Fn(keep[i], keep[j]);
  }
  Eigen::VectorXd R(m);  // m [channel unit^2]: per-sample noise variance
  for (int i = 0; i < m; ++i) R(i) = std::pow(set.channels[static_cast<std::size_t>(i)].noise_density, 2) / d.dt;
  Eigen::MatrixXd P = L * R.asDiagonal() * L.transpose(), Ak = F;  // r x r [state units^2]; r x r [-]
  for (int k = 0; k < 40; ++k, Ak = Ak * Ak) P += Ak * P * Ak.transpose();  // sum over 2^40 samples
  const int N = static_cast<int>(std::lround(window / d.dt));
  double var = N * P(b, b);
  Eigen::RowVectorXd row = Eigen::RowVectorXd::Unit(r, b);  // e_b^T F^j
  for (int j = 1; j < N; ++j) {
    row = row * F;
    var += 2.0 * (N - j) * row.dot(P.col(b));
  }
  return std::sqrt(var) / N;
}

/// v_hat / v [-] of an observer with the paper sensors on the realistic plant (docs/observer.md sec. 12,
/// item 2): without speed or wheel speeds it closes its balance tau_D / R_r = D(v_hat) + d_hat, while
/// the plant's drive torque is R_r (D(v) + f_r (F_fz + F_rz)): sqrt(1 + (fr_Fz - d_hat) / D(v)), at the
/// truth speed `V` [m/s], the plant's resistance `fr_Fz` [N] and the estimated one `d_hat` [N].
double paper_sensor_speed_ratio(const VehicleParams& v, double V, double fr_Fz, double d_hat) {
  const double D = 0.5 * v.rho_air * v.C_d * v.A_v * V * V;  // [N] the model's drag at the truth speed
  return std::sqrt(1.0 + (fr_Fz - d_hat) / D);
}

/// Tolerance [-] on v_hat / v of paper_sensor_speed_ratio, derived per run: the balance neglects a
/// force E [N] (the estimate's own F_fx, `F_fx_hat` [N], and the difference of the model's and the
/// plant's drag at v_hat, measured 0.4 N at 80 km/h, 0.6 N taken for v_hat up to 115 km/h as it grows
/// with v_hat^2), and an error E in D(v_hat) moves v_hat / v by ratio E / (2 D(v_hat)), at the truth
/// speed `V` [m/s] and the formula's `ratio` [-]. Measured 0.018 / 0.0032 at 50 / 100 km/h (paper+aug).
double paper_sensor_speed_tolerance(const VehicleParams& v, double V, double ratio, double F_fx_hat) {
  const double V_hat = ratio * V, D_hat = 0.5 * v.rho_air * v.C_d * v.A_v * V_hat * V_hat;  // [m/s], [N]
  return ratio * (std::abs(F_fx_hat) + 0.6) / (2.0 * D_hat);
}

/// The shipped paper+aug augmentation (its rolling-resistance prior, docs/observer.md sec. 11.7).
const obs::Augmentation& suite_paper_augmentation() {
  static const obs::Augmentation a = io::load_augmentation(test::source_path("data/augmentation/paper_aug.toml"));
  return a;
}

/// The suite's options for `scenarios` on the realistic plant with the shipped inputs.
suite::SuiteOptions realistic_options(const std::vector<std::string>& scenarios, const char* tag) {
  suite::SuiteOptions o;
  o.scenario_dir = test::source_path("scenarios/paper");
  o.only = scenarios;
  o.plants = {"realistic"};
  o.out_dir = (fs::temp_directory_path() / ("moto_aug_suite_" + std::string(tag) + std::to_string(::getpid()))).string();
  o.paper_sensors = test::source_path("data/sensors/paper.toml");
  o.imu_sensors = test::source_path("data/sensors/imu.toml");
  o.weights = test::source_path("data/weights/default.toml");
  o.paper_augmentation = test::source_path("data/augmentation/paper_aug.toml");
  o.imu_augmentation = test::source_path("data/augmentation/imu_aug.toml");
  o.figures = false;
  o.jobs = 1;
  return o;
}
}  // namespace

namespace {
/// imu_aug.toml without its prior_std lines (the steady gain, as before the time-varying runtime) and,
/// unless `calibrated`, without its [calibration] (the steady gain before docs/observer.md sec. 11.12;
/// with it the gyro biases start at the standstill means, the steady gain having no prior), written to
/// `dir`; returns its path.
std::string steady_imu_augmentation(const std::string& dir, bool calibrated = false) {
  std::ifstream in(test::source_path("data/augmentation/imu_aug.toml"));
  fs::create_directories(dir);
  const std::string path = (fs::path(dir) / (calibrated ? "imu_aug_steady_calibrated.toml" : "imu_aug_steady.toml")).string();
  std::ofstream out(path);
  for (std::string line; std::getline(in, line);)
    if (line.rfind("prior_std", 0) != 0 &&
        (calibrated || (line.rfind("[calibration]", 0) != 0 && line.rfind("standstill_s", 0) != 0)))
      out << line << "\n";
  return path;
}
}  // namespace

namespace {
/// imu_aug.toml without its [calibration] table (the suite's imu+aug before docs/observer.md sec. 11.9),
/// written to `dir`; returns its path.
std::string uncalibrated_imu_augmentation(const std::string& dir) {
  fs::create_directories(dir);
  return io::write_augmentation_without(test::source_path("data/augmentation/imu_aug.toml"), {"calibration"},
                                        (fs::path(dir) / "imu_aug_uncalibrated.toml").string());
}
}  // namespace

// The figures and bounds of this case (and of the 50 / 100 km/h case below) are the steady gain's
// (AugmentedDiscreteObserver): the b_x bound is derived from the steady closed-loop mode and
// offset_window_sigma through L, so imu+aug is pinned to it (imu_aug.toml without prior_std); the
// time-varying gain the suite runs by default is compared with it in the last realistic case.
BOOST_AUTO_TEST_CASE(straight_80kph_on_the_realistic_plant) {
  suite::SuiteOptions o = realistic_options({"straight_80kph"}, "80_");
  o.imu_augmentation = steady_imu_augmentation(o.out_dir + "_in");
  // The settings this Must is about: the augmented ones and their non-augmented counterparts (the
  // Kalman filters of paper_settings() run from the shipped weights, which are not tuned for them
  // on this plant, docs/observer.md sec. 10.7; their figures are not the augmentation's).
  o.settings = {suite::Setting::paper, suite::Setting::corrected, suite::Setting::imu, suite::Setting::paper_aug,
                suite::Setting::imu_aug};
  const suite::SuiteResult r = suite::run_paper_suite(o, nullptr);
  BOOST_REQUIRE_EQUAL(r.scenarios.size(), 1u);
  const VehicleParams& v = test::gsxr1000();
  const sim::RealisticParams p = sim::load_realistic_params(test::source_path("data/vehicles/gsxr1000_realistic.toml"), v);
  const SensorSet imu = io::load_sensor_set(o.imu_sensors);
  BOOST_REQUIRE(imu.channels.at(0).channel == Channel::f_x);  // the f_x bias read below
  BOOST_TEST(v.front_wheel.rolling_resistance == 0.0);  // the paper's data set: the model has none
  for (const suite::RunSummary& s : r.scenarios.front().runs) {
    const auto& m = s.metrics;
    const double F_fz = s.load_static_truth(0), F_rz = s.load_static_truth(1);  // [N] the plant's loads
    BOOST_TEST_MESSAGE(suite::to_string(s.setting)
                       << ": F_fx " << m[ix::F_fx].static_error << " N, F_rx " << m[ix::F_rx].static_error
                       << " N, v_x " << 100 * m[ix::v_x].static_error_rel << " %, phi "
                       << m[ix::phi].static_error / units::kDeg << " deg, F_fy " << m[ix::F_fy].static_error
                       << " N, F_ry " << m[ix::F_ry].static_error << " N, F_fz " << 100 * s.load_static_error(0) / F_fz
                       << " %, F_rz " << 100 * s.load_static_error(1) / F_rz << " %");
    // The plant's rolling resistance is a wheel moment (docs/model.md sec. 8.6): its free front wheel
    // brakes with F_fx = -f_r F_fz (realistic_tyre_radius_test). Bound 1 % of f_r F_fz (~0.2 N): the
    // steady state of a speed-held run is exact far below that (measured within 3e-3 N).
    const double fr_Fzf = p.front_tyre.rolling_resistance * F_fz, fr_Fz = fr_Fzf + p.rear_tyre.rolling_resistance * F_rz;
    BOOST_TEST(std::abs(s.static_truth[ix::F_fx] + fr_Fzf) < 0.01 * fr_Fzf);
    if (s.setting == suite::Setting::paper) continue;  // the paper's profile: the counterpart of `corrected` only
    const bool aug = s.setting == suite::Setting::paper_aug || s.setting == suite::Setting::imu_aug;
    const double d_hat = aug ? s.static_disturbances.head(s.setting == suite::Setting::imu_aug ? 2 : 1).sum() : 0.0;
    if (s.setting == suite::Setting::corrected || s.setting == suite::Setting::paper_aug) {
      // Paper sensors (no speed, no wheel speeds; docs/observer.md sec. 12). The model closes its balance
      // tau_D / R_r = D(v_hat) + d0 + d_hat with the plant's tau_D = R_r (D(v) + f_r (F_fz + F_rz)), d0 =
      // f_r0 m g the resistance of paper+aug's prior (sec. 11.7, the model's rolling resistance at the
      // static loads; 0 for corrected): v_hat / v = sqrt(1 + (f_r (F_fz + F_rz) - d0 - d_hat) / D(v)), +21 %
      // at 80 km/h for corrected. Bound on v_hat / v: paper_sensor_speed_tolerance, the neglected
      // |F_fx_hat + f_r0 F_fz,static| + 0.6 N in D(v_hat) ~ 137 N (below 0.01). Measured within 0.002.
      const obs::ResistancePrior& prior = suite_paper_augmentation().resistance_prior;
      const double f_r0 = s.setting == suite::Setting::paper_aug ? prior.rolling_resistance : 0.0;  // [-]
      const StaticLoads sl = static_loads(v);
      const double d0 = f_r0 * (sl.F_fz + sl.F_rz), d0_f = f_r0 * sl.F_fz;  // [N]
      const double ratio = paper_sensor_speed_ratio(v, s.static_truth[ix::v_x], fr_Fz, d0 + d_hat);
      BOOST_TEST(std::abs(1.0 + m[ix::v_x].static_error_rel - ratio) <
                 paper_sensor_speed_tolerance(v, s.static_truth[ix::v_x], ratio, s.static_estimate[ix::F_fx] + d0_f));
      // The model's free front wheel carries its own rolling resistance: F_fx_hat ~ -f_r0 F_fz,static (0
      // without the prior).
      BOOST_TEST(std::abs(s.static_estimate[ix::F_fx] + d0_f) < 0.1 * fr_Fzf);
      if (s.setting == suite::Setting::corrected) {
        BOOST_TEST(m[ix::v_x].static_error_rel > 0.1);  // far outside 0.2 %: not met
        BOOST_TEST(m[ix::F_fx].static_error > 5.0);     // error +f_r F_fz: not met
        // The speed error's drag moves load to the rear in the estimate: the front load is not met either.
        BOOST_TEST(s.load_static_error(0) / F_fz < -0.01);
      }
      // paper+aug here sits at its prior, the plant's own f_r: its figures are no evidence either way
      // (its musts are judged at the ends of the prior's range, paper_aug_over_the_prior_range_on_the_realistic_plant).
      // So its design-speed claim, within the bound here (measured 1.03 N < 2 N), is counted not met
      // (report_claims.cpp, at_prior_only), and the plant's f_r (0.015) is inside the prior's range.
      if (s.setting == suite::Setting::paper_aug) {
        BOOST_TEST(s.resistance_prior.given);
        BOOST_TEST(s.resistance_prior.plant_front == p.front_tyre.rolling_resistance);
        BOOST_TEST(!s.resistance_prior.plant_outside());
        BOOST_TEST(s.claim.evaluated);
        BOOST_TEST(!s.claim.met);
        BOOST_TEST(s.claim.reasons == std::vector<std::string>{"met only at the prior's value"}, boost::test_tools::per_element());
        BOOST_TEST(s.claim.detail.find("within") != std::string::npos);  // it did land within the bound
      } else {
        BOOST_TEST(!s.resistance_prior.given);  // corrected has no augmentation
      }
    } else {
      // IMU sensors (imu, imu+aug): the wheel speeds pin the speed: v_x within 0.2 % (met), loads within 1 %.
      BOOST_TEST(std::abs(m[ix::v_x].static_error_rel) < 2e-3);
      BOOST_TEST(std::abs(s.load_static_error(0) / F_fz) < 0.01);
      BOOST_TEST(std::abs(s.load_static_error(1) / F_rz) < 0.01);
    }
    // imu+aug: the per-axle resistances are the same wheel moments as the plant's rolling resistance,
    // so they take its sign and size (measured 19.9 of 21.3 N front, 24.0 of 22.8 N rear; their split
    // follows the slips read at the model's static loads, below). Bounds 0.3..1.1 x truth, the test's
    // bounds before the offset state (which does not loosen them: measured 0.93 and 1.05 x truth).
    if (s.setting == suite::Setting::imu_aug) {
      BOOST_REQUIRE(s.observer.find("time-varying") == std::string::npos);  // pinned to the steady gain
      for (int k = 0; k < 2; ++k) {
        const double truth = (k == 0 ? p.front_tyre : p.rear_tyre).rolling_resistance * s.load_static_truth(k);
        BOOST_TEST(s.static_disturbances(k) > 0.3 * truth);
        BOOST_TEST(s.static_disturbances(k) < 1.1 * truth);
      }
      // The longitudinal specific-force offset (imu_aug.toml's last state) is the accelerometer's
      // f_x bias plus g sin(pitch) of the plant's rear body (nose up under the drag moment and lift,
      // 2.0 mrad here). Bound: 5 % of the offset (e^-3 of the b_x-resistance mode left at the centre
      // of the final window, data/weights/imu_aug.toml) plus 3 sigma of the final-window mean's
      // spread from the imu set's noise through the design (offset_window_sigma): 3 x 7.8e-4 m/s^2.
      // Measured 0.0392 at an offset of 0.0397 m/s^2.
      const double b_x = imu.channels[0].bias + v.g * std::sin(-final_window_mean(o.out_dir, "straight_80kph", "pitch [rad]", s.final_window));
      const double b_hat = s.static_disturbances(s.static_disturbances.size() - 1);
      const double sigma_b = offset_window_sigma(80.0, s.final_window);
      BOOST_TEST_MESSAGE("imu+aug: b_x " << b_hat << " m/s^2, f_x bias + g sin(pitch) " << b_x << ", window-mean sigma " << sigma_b);
      BOOST_TEST(std::abs(b_hat - b_x) < 0.05 * std::abs(b_x) + 3 * sigma_b);
      // Must: |static error| of F_fx and F_rx < 5 N (measured +1.46 / -1.39 N): with b_x estimated
      // the sum F_fx + F_rx is exact to the noise; what is left is the split, read from the slips at the
      // model's static loads while the plant's front carries 72 N less (docs/observer.md sec. 12).
      BOOST_TEST(std::abs(m[ix::F_fx].static_error) < 5.0);
      BOOST_TEST(std::abs(m[ix::F_rx].static_error) < 5.0);
    }
  }
  {  // paper+aug's cells show it not met with the rule's words (report_claims.cpp): the per-scenario table's
     // in full; the summary table's as note 1, written once under the table, and its mark in the cell
    const std::string md = test::read_text((fs::path(o.out_dir) / "report.md").string());
    BOOST_TEST(md.find("| **not met** (met only at the prior's value), ") != std::string::npos);
    BOOST_TEST(md.find("| **no**¹ ") != std::string::npos);
    BOOST_TEST(md.find("\n- ¹ met only at the prior's value\n") != std::string::npos);
    BOOST_TEST(md.find("\n- ²") == std::string::npos);  // no other reason
    BOOST_TEST(md.find("| met (met only at the prior's value)") == std::string::npos);
    BOOST_TEST(md.find("outside 0.01..0.02") == std::string::npos);  // the plant's 0.015 is inside the range
  }
  fs::remove_all(o.out_dir);
  fs::remove_all(o.out_dir + "_in");
}

// The imu+aug musts at the other straight speeds (realistic plant, final window 3 s): |F_fx|,
// |F_rx| < 5 N (measured +0.28 / -0.16 N at 50 km/h, +3.19 / -2.85 N at 100 km/h: the split read from
// the slips at the model's static loads grows with the aerodynamic load transfer, docs/observer.md
// sec. 12, item 5), v_x < 0.2 %, normal loads < 1 %, and the offset state at the f_x bias plus
// g sin(pitch) (0.0221 and 0.0558 m/s^2; bound as at 80 km/h: 5 % of it plus 3 sigma of the
// final-window mean's noise spread through the design at that speed, offset_window_sigma).
BOOST_AUTO_TEST_CASE(imu_aug_at_50_and_100kph_on_the_realistic_plant) {
  suite::SuiteOptions o = realistic_options({"straight_50kph", "straight_100kph"}, "50_100_");
  o.imu_augmentation = steady_imu_augmentation(o.out_dir + "_in");  // the steady gain (see above)
  o.settings = {suite::Setting::imu_aug};
  const suite::SuiteResult r = suite::run_paper_suite(o, nullptr);
  BOOST_REQUIRE_EQUAL(r.scenarios.size(), 2u);
  const SensorSet imu = io::load_sensor_set(o.imu_sensors);
  BOOST_REQUIRE(imu.channels.at(0).channel == Channel::f_x);
  for (const suite::ScenarioOutcome& so : r.scenarios) {
    BOOST_REQUIRE_EQUAL(so.runs.size(), 1u);
    const suite::RunSummary& s = so.runs.front();
    const auto& m = s.metrics;
    BOOST_REQUIRE(s.observer.find("time-varying") == std::string::npos);  // pinned to the steady gain
    const double b_x = imu.channels[0].bias +
                       test::gsxr1000().g * std::sin(-final_window_mean(o.out_dir, so.scenario.name, "pitch [rad]", s.final_window));
    const double b_hat = s.static_disturbances(s.static_disturbances.size() - 1);
    BOOST_TEST_MESSAGE(so.scenario.name << " imu+aug: F_fx " << m[ix::F_fx].static_error << " N, F_rx " << m[ix::F_rx].static_error
                       << " N, v_x " << 100 * m[ix::v_x].static_error_rel << " %, b_x " << b_hat << " (" << b_x << ") m/s^2");
    BOOST_TEST(std::abs(m[ix::F_fx].static_error) < 5.0);
    BOOST_TEST(std::abs(m[ix::F_rx].static_error) < 5.0);
    BOOST_TEST(std::abs(m[ix::v_x].static_error_rel) < 2e-3);
    BOOST_TEST(std::abs(s.load_static_error(0) / s.load_static_truth(0)) < 0.01);
    BOOST_TEST(std::abs(s.load_static_error(1) / s.load_static_truth(1)) < 0.01);
    const double sigma_b = offset_window_sigma(so.scenario.name == "straight_50kph" ? 50.0 : 100.0, s.final_window);
    BOOST_TEST_MESSAGE("  window-mean sigma of b_x " << sigma_b << " m/s^2");
    BOOST_TEST(std::abs(b_hat - b_x) < 0.05 * std::abs(b_x) + 3 * sigma_b);
  }
  fs::remove_all(o.out_dir);
  fs::remove_all(o.out_dir + "_in");
}

// docs/observer.md sec. 11.12 (its criterion committed before this run): the steady discrete gain schedule
// (imu_aug.toml without prior_std) started from the shipped 10 s standstill calibration (the gyro-bias means
// only: the steady gain has no prior) on the realistic straights at 50 / 80 / 100 km/h. Pass = every must
// at every speed; the bounds are the musts themselves (no tolerance of this test's own). Measured (one run,
// the suite's stream; it passes): lean -0.024 / -0.004 / -0.027 deg at 50 / 80 / 100 km/h (the smallest
// margin 0.023 deg at 100 km/h), F_fy 0.63 / 0.00 / 0.69 N, F_ry 0.60 / 0.09 / 0.74 N, F_fx +0.28 / +1.46 /
// +3.19 N, F_rx -0.16 / -1.39 / -2.85 N, v_x -0.012 / -0.011 / -0.015 %, normal loads +0.03 / +0.15 / +0.26 %
// front, -0.03 / -0.14 / -0.23 % rear. Then the same with one design at each straight's own speed (a
// one-point schedule, the gain the 200 ns budget's runtime steps; its criterion written before that run):
// passes, every figure within 0.01 of the schedule's to the digits above (lean -0.024 / -0.004 / -0.027
// deg, F_fx +0.28 / +1.46 / +3.19 N). Mutation-checked: the start skipped (the steady gain's uncalibrated
// -0.140 / -0.189 / -0.268 deg, F_fy 3.65 / 4.80 / 6.87 N) and the start given -b_hat (-0.26 / -0.37 /
// -0.51 deg) each fail the lean, F_fy and F_ry checks at every speed (9 failures on the schedule; 18 with
// the one-design runs, the start skipped).
namespace {
/// The musts of docs/observer.md sec. 11.12 on one run of the steady calibrated imu+aug (`what` names it).
void expect_steady_calibrated_musts(const suite::RunSummary& s, const std::string& what) {
  const auto& m = s.metrics;
  BOOST_REQUIRE(s.observer.find("time-varying") == std::string::npos);  // the steady gain
  BOOST_REQUIRE(s.observer.find("standstill calibration") != std::string::npos);
  BOOST_TEST_MESSAGE(what << " imu+aug steady calibrated: phi " << m[ix::phi].static_error / units::kDeg << " deg, F_fy "
                     << m[ix::F_fy].static_error << " N, F_ry " << m[ix::F_ry].static_error << " N, F_fx "
                     << m[ix::F_fx].static_error << " N, F_rx " << m[ix::F_rx].static_error << " N, v_x "
                     << 100 * m[ix::v_x].static_error_rel << " %, loads " << 100 * s.load_static_error(0) / s.load_static_truth(0)
                     << " / " << 100 * s.load_static_error(1) / s.load_static_truth(1) << " %");
  BOOST_TEST(std::abs(m[ix::phi].static_error) < 0.05 * units::kDeg, what);  // the lean must
  BOOST_TEST(std::abs(m[ix::F_fy].static_error) < 2.0, what);
  BOOST_TEST(std::abs(m[ix::F_ry].static_error) < 2.0, what);
  BOOST_TEST(std::abs(m[ix::F_fx].static_error) < 5.0, what);
  BOOST_TEST(std::abs(m[ix::F_rx].static_error) < 5.0, what);
  BOOST_TEST(std::abs(m[ix::v_x].static_error_rel) < 2e-3, what);
  BOOST_TEST(std::abs(s.load_static_error(0) / s.load_static_truth(0)) < 0.01, what);
  BOOST_TEST(std::abs(s.load_static_error(1) / s.load_static_truth(1)) < 0.01, what);
}
}  // namespace

BOOST_AUTO_TEST_CASE(imu_aug_steady_gain_with_the_standstill_calibration_on_the_realistic_straights) {
  suite::SuiteOptions o = realistic_options({"straight_50kph", "straight_80kph", "straight_100kph"}, "steady_cal_");
  o.imu_augmentation = steady_imu_augmentation(o.out_dir + "_in", true);
  o.settings = {suite::Setting::imu_aug};
  const obs::Augmentation a = io::load_augmentation(o.imu_augmentation);
  BOOST_REQUIRE(!a.has_prior());
  BOOST_REQUIRE(a.calibration.standstill_s == 10.0);
  const suite::SuiteResult r = suite::run_paper_suite(o, nullptr);
  BOOST_REQUIRE_EQUAL(r.scenarios.size(), 3u);
  for (const suite::ScenarioOutcome& so : r.scenarios) {
    BOOST_REQUIRE_EQUAL(so.runs.size(), 1u);
    expect_steady_calibrated_musts(so.runs.front(), so.scenario.name + " (schedule)");
  }
  fs::remove_all(o.out_dir);
  for (const double kph : {50.0, 80.0, 100.0}) {  // one design at the straight's own speed (sec. 11.12)
    suite::SuiteOptions o1 = o;
    o1.only = {"straight_" + std::to_string(static_cast<int>(kph)) + "kph"};
    o1.schedule_speeds_kph = {kph};
    const suite::SuiteResult r1 = suite::run_paper_suite(o1, nullptr);
    BOOST_REQUIRE_EQUAL(r1.scenarios.size(), 1u);
    const std::string v = std::to_string(static_cast<int>(kph));
    BOOST_REQUIRE(r1.scenarios.front().runs.front().observer.find("schedule " + v + ".." + v + " km/h") != std::string::npos);
    expect_steady_calibrated_musts(r1.scenarios.front().runs.front(), o1.only.front() + " (one design)");
    fs::remove_all(o1.out_dir);
  }
  fs::remove_all(o.out_dir + "_in");
}

// imu+aug as the suite runs it, the time-varying gain on the design's fixed Qd (imu_aug.toml's
// prior_std, docs/observer.md sec. 11.1), against the steady gain (the same file without prior_std),
// and the opt-in adaptive process noise (data/augmentation/imu_aug_adaptive.toml, sec. 11.2) against
// the fixed Qd, on the realistic straights and (fixed Qd and adaptive) the overtaking, same seed, so
// the same IMU stream: every comparison is between runs of one stream, exact, no noise spread.
// Both files carry the shipped accel_bias_y weight 5e-3 (m/s^2)^2/s (rule E, sec. 11.11); the figures
// before it (1e-6) are sec. 11.1's, 11.2's and 11.9's history.
// Fixed Qd against steady, measured: time-varying -0.143 / -0.189 / -0.275 deg, F_fy 3.70 / 4.72 /
// 6.95 N, F_ry 3.76 / 5.04 / 7.46 N at 50 / 80 / 100 km/h; steady -0.140 / -0.189 / -0.268 deg,
// 3.65 / 4.80 / 6.87 N, 3.68 / 5.06 / 7.29 N. The cause is the design's own process weights, not the
// plant: under Q (1 per base state but v_x, whose weight is 1e-3, data/weights/imu_aug.toml) the
// filter's own a-posteriori sigma of the lean after 15 s is 16..17 deg (augmented_tv_observer_test: on
// the model itself, noise free, the same biases leave -0.119 / -0.199 / -0.255 deg). Asserted: both
// gains miss the lateral musts (the smallest miss, 3.65 N against 2 N, is 1.8x the bound, 0.140 deg
// 2.8x: far outside any noise spread of the final-window mean, no tolerance question), and it keeps
// the longitudinal musts. The time-varying gain's lean and lateral-force errors are no longer below
// the steady gain's at every speed (they were with the weight before): above them at 50 and 100 km/h
// (by 2..3 %: lean 0.143 / 0.140, 0.275 / 0.268 deg), asserted so; at 80 km/h below by 0.2 / 1.6 / 0.4 %
// (lean, F_fy, F_ry), a comparison this one stream decides in its later digits: not pinned.
// The opt-in adaptation (its values fixed on scenarios/tuning, these are claim runs), measured: lean
// -0.000 / -0.095 / -0.261 deg, F_fy +0.03 / +2.35 / +6.42 N, F_ry +0.00 / +2.47 / +6.87 N. Asserted:
// the file's disturbances are imu_aug.toml's (only [adaptation] differs); its lean and lateral-force
// errors are below the fixed Qd's at every straight (a broken adaptation, s stuck at 1, gives the
// fixed Qd's figures and fails; this holds for data/sensors/imu.toml's w_y and f_z biases, which the
// augmentation does not estimate: with new bias draws the adaptation lost 8 of 12 tuning straights,
// docs/observer.md sec. 11.3); the lateral musts met at 50 km/h only (the smallest margin, F_fy
// 2.35 N against 2 N at 80 km/h, is a verdict of this one stream); the longitudinal musts kept. The
// overtaking loses: lean RMSE 0.672 against 0.446 deg, 1.51x (F_fy 15.2 against 9.4 N, F_ry 22.5
// against 18.3 N). The ratio was bracketed in (1.2, 1.5): above 1.2 is the statement that the tuning
// criterion (<= 1.2x, met on the tuning manoeuvres) is missed on this claim manoeuvre, so a fix
// fails the test on purpose and must update sec. 11.2; the upper bound catches a further loss: it was
// 1.5 (0.13 above the 1.37 measured with the accel_bias_y weight before 2026-12-18), and with the shipped
// weight the ratio is 1.508, so it is the same 0.13 above that: 1.64 (the run is deterministic, so a move
// of 0.13 is a change of the code, not noise; sec. 11.2 says the claim is not met). The adaptation's record
// (RunSummary::adaptation, metrics.json "adaptation"), measured: overtaking 691 alarms (2 resets), the
// last at 8.705 s, s at the floor 0 % of the final window; straight 100 km/h 4 alarms, the last at
// 10.635 s, floor 30 % of the final window; 50 and 80 km/h no alarm, floor 100 %. Asserted as measured
// (one stream).
//
// The time-varying gain, the steady gain and the adaptation are compared without the standstill
// calibration (imu_aug.toml without [calibration], the opt-in file has none either). The shipped default
// with it (docs/observer.md sec. 11.9) is run on the same scenarios and asserted as measured (one stream):
// the lean must met at 50 / 80 / 100 km/h (-0.026 / -0.008 / -0.032 deg, the smallest margin 0.018 deg at
// 100 km/h), F_fy < 2 N met at all three (0.66 / 0.04 / 0.72 N), F_ry < 2 N met at all three (0.66 / 0.18 /
// 0.85 N), each lateral static error below the uncalibrated one's, the longitudinal musts kept, the normal
// loads within 1 % (+0.03 / -0.03, +0.15 / -0.14, +0.27 / -0.24 % front / rear), and the
// overtaking's lean, F_fy, F_ry RMSE within the ship rule's 1.2x of the uncalibrated (measured 0.80 / 0.76 /
// 0.92x).
BOOST_AUTO_TEST_CASE(imu_aug_time_varying_gain_against_the_steady_gain_and_the_opt_in_adaptation) {
  const std::vector<std::string> sc{"straight_50kph", "straight_80kph", "straight_100kph", "overtaking_100kph"};
  suite::SuiteOptions o = realistic_options(sc, "tv_");
  o.settings = {suite::Setting::imu_aug};
  o.imu_augmentation = uncalibrated_imu_augmentation(o.out_dir + "_in");
  const suite::SuiteResult tv = suite::run_paper_suite(o, nullptr);
  suite::SuiteOptions oc = realistic_options(sc, "calibrated_");  // the shipped imu_aug.toml
  oc.settings = {suite::Setting::imu_aug};
  const suite::SuiteResult cal = suite::run_paper_suite(oc, nullptr);
  BOOST_REQUIRE(io::load_augmentation(oc.imu_augmentation).calibration.on());
  BOOST_REQUIRE(!io::load_augmentation(o.imu_augmentation).calibration.on());
  BOOST_REQUIRE_EQUAL(cal.scenarios.size(), 4u);
  for (std::size_t i = 0; i < 4; ++i) {
    const std::string& name = cal.scenarios[i].scenario.name;
    BOOST_REQUIRE(tv.scenarios[i].scenario.name == name);
    const auto& u = tv.scenarios[i].runs.front().metrics;
    const suite::RunSummary& c = cal.scenarios[i].runs.front();
    const auto& m = c.metrics;
    BOOST_REQUIRE(c.observer.find("standstill calibration") != std::string::npos);
    BOOST_TEST_MESSAGE(name << " imu+aug calibrated (uncalibrated): phi " << m[ix::phi].static_error / units::kDeg << " ("
                       << u[ix::phi].static_error / units::kDeg << ") deg, F_fy " << m[ix::F_fy].static_error << " ("
                       << u[ix::F_fy].static_error << ") N, F_ry " << m[ix::F_ry].static_error << " (" << u[ix::F_ry].static_error
                       << ") N; RMSE phi " << m[ix::phi].rmse / units::kDeg << " (" << u[ix::phi].rmse / units::kDeg << ") deg; loads "
                       << 100 * c.load_static_error(0) / c.load_static_truth(0) << " / "
                       << 100 * c.load_static_error(1) / c.load_static_truth(1) << " %");
    if (name == "overtaking_100kph") {
      for (const int st : {int(ix::phi), int(ix::F_fy), int(ix::F_ry)}) BOOST_TEST(m[st].rmse <= 1.2 * u[st].rmse, name << " state " << st);
      continue;
    }
    for (const int st : {int(ix::phi), int(ix::F_fy), int(ix::F_ry)})
      BOOST_TEST(std::abs(m[st].static_error) < std::abs(u[st].static_error), name << " state " << st);
    BOOST_TEST(std::abs(m[ix::phi].static_error) < 0.05 * units::kDeg, name);  // the lean must: met
    BOOST_TEST(std::abs(m[ix::F_fy].static_error) < 2.0, name);                // F_fy: met
    BOOST_TEST(std::abs(m[ix::F_ry].static_error) < 2.0, name);                // F_ry: met
    BOOST_TEST(std::abs(m[ix::F_fx].static_error) < 5.0);
    BOOST_TEST(std::abs(m[ix::F_rx].static_error) < 5.0);
    BOOST_TEST(std::abs(m[ix::v_x].static_error_rel) < 2e-3);
    BOOST_TEST(std::abs(c.load_static_error(0) / c.load_static_truth(0)) < 0.01, name);  // normal loads < 1 %
    BOOST_TEST(std::abs(c.load_static_error(1) / c.load_static_truth(1)) < 0.01, name);
  }
  fs::remove_all(oc.out_dir);
  suite::SuiteOptions oa = realistic_options(sc, "adaptive_");
  oa.settings = {suite::Setting::imu_aug};
  oa.imu_augmentation = test::source_path("data/augmentation/imu_aug_adaptive.toml");
  const suite::SuiteResult ad = suite::run_paper_suite(oa, nullptr);
  suite::SuiteOptions os = realistic_options({sc[0], sc[1], sc[2]}, "steady_");
  os.settings = {suite::Setting::imu_aug};
  os.imu_augmentation = steady_imu_augmentation(os.out_dir + "_in");
  const suite::SuiteResult ss = suite::run_paper_suite(os, nullptr);
  {  // the opt-in file is imu_aug.toml plus [adaptation] (without [calibration])
    const obs::Augmentation f = io::load_augmentation(o.imu_augmentation), g = io::load_augmentation(oa.imu_augmentation);
    BOOST_TEST(!f.adaptation.on());
    BOOST_TEST(g.adaptation.on());
    BOOST_REQUIRE_EQUAL(f.size(), g.size());
    for (int k = 0; k < f.size(); ++k) {
      const obs::DisturbanceSpec &x = f.states[static_cast<std::size_t>(k)], &y = g.states[static_cast<std::size_t>(k)];
      BOOST_TEST((x.kind == y.kind && x.time_constant == y.time_constant && x.process_weight == y.process_weight &&
                  x.prior_std == y.prior_std), "disturbance " << k);
    }
  }
  BOOST_REQUIRE_EQUAL(tv.scenarios.size(), 4u);
  BOOST_REQUIRE_EQUAL(ad.scenarios.size(), 4u);
  BOOST_REQUIRE_EQUAL(ss.scenarios.size(), 3u);
  // Scenario order is by file name: overtaking_100kph, straight_100kph, straight_50kph, straight_80kph.
  for (std::size_t i = 0; i < 4; ++i) {
    const std::string& name = tv.scenarios[i].scenario.name;
    BOOST_REQUIRE(ad.scenarios[i].scenario.name == name);
    const suite::RunSummary& f = tv.scenarios[i].runs.front();
    const suite::RunSummary& a = ad.scenarios[i].runs.front();
    BOOST_REQUIRE(f.observer.find("time-varying") != std::string::npos);
    BOOST_REQUIRE(f.observer.find("adaptive") == std::string::npos);  // the suite's default: the fixed Qd
    BOOST_REQUIRE(a.observer.find("adaptive process noise") != std::string::npos);
    const auto& m = f.metrics;
    const auto& am = a.metrics;
    // The adaptation's record (metrics.json "adaptation"): present for the opt-in run only.
    BOOST_TEST(f.adaptation.alarms == -1);
    BOOST_REQUIRE(a.adaptation.alarms >= 0);
    // The opt-in file has no input trigger: every reset of s is an NIS alarm's (the suite checks that
    // the observer's counts by cause sum to the record's resets, paper_suite.cpp).
    BOOST_TEST(a.adaptation.input_resets == 0);
    BOOST_TEST_MESSAGE(name << " adaptive: " << a.adaptation.alarms << " alarms, " << a.adaptation.resets << " resets, last alarm at "
                       << a.adaptation.last_alarm << " s, final window at the floor " << 100 * a.adaptation.final_window_at_floor << " %");
    if (name == "overtaking_100kph") {
      const double ratio = am[ix::phi].rmse / m[ix::phi].rmse;
      BOOST_TEST_MESSAGE(name << " imu+aug RMSE fixed Qd (adaptive): phi " << m[ix::phi].rmse / units::kDeg << " ("
                         << am[ix::phi].rmse / units::kDeg << ") deg, ratio " << ratio << ", F_fy " << m[ix::F_fy].rmse << " ("
                         << am[ix::F_fy].rmse << ") N, F_ry " << m[ix::F_ry].rmse << " (" << am[ix::F_ry].rmse << ") N");
      BOOST_TEST(ratio > 1.2);
      BOOST_TEST(ratio < 1.64);  // measured 1.508 (header: 0.13 above it)
      // s held at 1 by the lane change (5..8 s), the last alarm before the final window (10..12 s),
      // and s not yet at the floor in it (the fall takes T_w + T_f ln(1/s_min) = 4 s): measured.
      BOOST_TEST(a.adaptation.alarms > 0);
      BOOST_TEST(a.adaptation.last_alarm > 5.0);
      BOOST_TEST(a.adaptation.last_alarm < 12.0 - a.final_window);
      BOOST_TEST(a.adaptation.final_window_at_floor < 1.0);
      // Must (normal loads): the RMSE over the overtaking is reported, metrics.json
      // normal_loads.F_fz / F_rz .rmse of the suite's imu+aug (docs/observer.md sec. 12). Read from the
      // file and required below the RMSE of an estimate that does not follow the loads at all, the
      // model's static loads of eq. (10), against the same truth (truth.csv): the plant's loads leave
      // those by the drag's and lift's transfer at 100 km/h and the lane change's, which a working
      // estimate follows (an estimate stuck at the static loads scores exactly the comparator and fails).
      // Measured 11.6 / 10.6 N against 106 / 64 N.
      const nlohmann::json ml = metrics_entry(o.out_dir, name, "realistic", suite::Setting::imu_aug).at("normal_loads");
      const StaticLoads sl = static_loads(test::gsxr1000());
      for (const auto& [key, static_load] : {std::pair<std::string, double>{"F_fz", sl.F_fz}, {"F_rz", sl.F_rz}}) {
        double sum = 0.0;
        const auto col = truth_column(o.out_dir, name, key + " [N]");
        for (const auto& tv : col) sum += (tv.second - static_load) * (tv.second - static_load);
        const double rmse = ml.at(key).at("rmse").get<double>(), static_rmse = std::sqrt(sum / static_cast<double>(col.size()));
        BOOST_TEST_MESSAGE(name << " imu+aug " << key << " RMSE " << rmse << " N (static loads " << static_rmse << " N)");
        BOOST_TEST(rmse > 0.0);
        BOOST_TEST(rmse < static_rmse, key);
      }
      continue;
    }
    std::size_t j = 0;  // the steady run of the same scenario
    while (ss.scenarios[j].scenario.name != name) ++j;
    const suite::RunSummary& b = ss.scenarios[j].runs.front();
    const auto& n = b.metrics;
    BOOST_REQUIRE(b.observer.find("time-varying") == std::string::npos);
    BOOST_TEST_MESSAGE(name << " imu+aug time-varying (steady; adaptive): phi " << m[ix::phi].static_error / units::kDeg
                       << " (" << n[ix::phi].static_error / units::kDeg << "; " << am[ix::phi].static_error / units::kDeg
                       << ") deg, F_fy " << m[ix::F_fy].static_error << " (" << n[ix::F_fy].static_error << "; "
                       << am[ix::F_fy].static_error << ") N, F_ry " << m[ix::F_ry].static_error << " (" << n[ix::F_ry].static_error
                       << "; " << am[ix::F_ry].static_error << ") N, F_fx " << m[ix::F_fx].static_error << " ("
                       << n[ix::F_fx].static_error << "; " << am[ix::F_fx].static_error << ") N, F_rx " << m[ix::F_rx].static_error
                       << " (" << n[ix::F_rx].static_error << "; " << am[ix::F_rx].static_error << ") N");
    for (const int st : {int(ix::phi), int(ix::F_fy), int(ix::F_ry)}) {
      // time-varying above steady at 50 and 100 km/h, not pinned at 80 km/h (header)
      if (name != "straight_80kph")
        BOOST_TEST(std::abs(m[st].static_error) > std::abs(n[st].static_error), name << " state " << st);
      BOOST_TEST(std::abs(am[st].static_error) < std::abs(m[st].static_error), name << " state " << st << " (adaptive)");
    }
    BOOST_TEST(std::abs(m[ix::phi].static_error) > 0.05 * units::kDeg);  // lateral musts not met
    BOOST_TEST(std::abs(m[ix::F_fy].static_error) > 2.0);
    BOOST_TEST(std::abs(m[ix::F_ry].static_error) > 2.0);
    BOOST_TEST(std::abs(n[ix::phi].static_error) > 0.05 * units::kDeg);  // and not by the steady gain
    BOOST_TEST(std::abs(n[ix::F_fy].static_error) > 2.0);
    BOOST_TEST(std::abs(n[ix::F_ry].static_error) > 2.0);
    // The adaptation's alarms on the straights, as measured on this stream: none at 50 and 80 km/h
    // (s at the floor over the whole final window), an alarm at 100 km/h inside the last 4 s.
    const bool alarms = name == "straight_100kph";
    BOOST_TEST((a.adaptation.alarms > 0) == alarms, name);
    BOOST_TEST((a.adaptation.final_window_at_floor == 1.0) == !alarms, name);
    const bool met = name == "straight_50kph";  // the adaptive gain's lateral musts, as measured
    BOOST_TEST((std::abs(am[ix::phi].static_error) < 0.05 * units::kDeg) == met, name);
    BOOST_TEST((std::abs(am[ix::F_fy].static_error) < 2.0) == met, name);
    BOOST_TEST((std::abs(am[ix::F_ry].static_error) < 2.0) == met, name);
    for (const suite::RunSummary* x : {&f, &a}) {  // longitudinal musts kept by both
      BOOST_TEST(std::abs(x->metrics[ix::F_fx].static_error) < 5.0);
      BOOST_TEST(std::abs(x->metrics[ix::F_rx].static_error) < 5.0);
      BOOST_TEST(std::abs(x->metrics[ix::v_x].static_error_rel) < 2e-3);
      BOOST_TEST(std::abs(x->load_static_error(0) / x->load_static_truth(0)) < 0.01);
      BOOST_TEST(std::abs(x->load_static_error(1) / x->load_static_truth(1)) < 0.01);
    }
  }
  // metrics.json carries the record for the opt-in run only (run_outputs.cpp): the key and its alarm count.
  for (const suite::ScenarioOutcome& so : ad.scenarios) {
    const auto text = [&so](const suite::SuiteOptions& x) {
      return test::read_text((fs::path(x.out_dir) / so.scenario.name / "metrics.json").string());
    };
    const std::string adaptive = text(oa), fixed = text(o);
    BOOST_TEST(adaptive.find("\"adaptation\": {") != std::string::npos, so.scenario.name);
    BOOST_TEST(adaptive.find("\"alarms\": " + std::to_string(so.runs.front().adaptation.alarms)) != std::string::npos, so.scenario.name);
    BOOST_TEST(fixed.find("\"adaptation\"") == std::string::npos, so.scenario.name);
  }
  for (const suite::SuiteOptions* x : {&o, &oa, &os}) fs::remove_all(x->out_dir);
  fs::remove_all(os.out_dir + "_in");
  fs::remove_all(o.out_dir + "_in");
}

// The input trigger through the suite (docs/observer.md sec. 11.3; the adaptation record's resets by
// cause, metrics.json "adaptation"): imu_aug_adaptive.toml with input_threshold 0.3 N m and input_hold
// 0.5 s appended to its [adaptation] (its last table; a point of sec. 11.3's grid) on the realistic
// overtaking, whose lane change (5..8 s) moves the rider's steering torque off its level. Required: the
// observer text names the trigger; the record counts at least one reset of s as the trigger's
// (input_resets >= 1, the observer's count at the update that used s = 1; a trigger that never fired, or
// whose resets were counted as the NIS's, gives 0), at most all resets; metrics.json carries
// input_resets and nis_resets = resets - input_resets (the suite itself refuses a run whose observer
// counts do not sum to resets, paper_suite.cpp).
BOOST_AUTO_TEST_CASE(input_trigger_resets_reach_the_suite_record) {
  suite::SuiteOptions o = realistic_options({"overtaking_100kph"}, "trigger_");
  o.settings = {suite::Setting::imu_aug};
  fs::create_directories(o.out_dir + "_in");
  o.imu_augmentation = (fs::path(o.out_dir + "_in") / "imu_aug_trigger.toml").string();
  {
    std::ifstream in(test::source_path("data/augmentation/imu_aug_adaptive.toml"));
    std::ofstream out(o.imu_augmentation);
    out << in.rdbuf() << "input_threshold = 0.3\ninput_hold = 0.5\n";
  }
  BOOST_REQUIRE(io::load_augmentation(o.imu_augmentation).adaptation.input_trigger());
  const suite::SuiteResult r = suite::run_paper_suite(o, nullptr);
  BOOST_REQUIRE_EQUAL(r.scenarios.size(), 1u);
  const suite::RunSummary& a = r.scenarios.front().runs.front();
  BOOST_TEST(a.observer.find("steering-torque trigger") != std::string::npos, a.observer);
  BOOST_TEST_MESSAGE("overtaking with the trigger: " << a.adaptation.alarms << " alarms, " << a.adaptation.resets << " resets, "
                     << a.adaptation.input_resets << " of them the input trigger's");
  BOOST_TEST(a.adaptation.input_resets >= 1);
  BOOST_TEST(a.adaptation.input_resets <= a.adaptation.resets);
  const std::string text = test::read_text((fs::path(o.out_dir) / r.scenarios.front().scenario.name / "metrics.json").string());
  // The count followed by its JSON delimiter (',' or '}' after optional spaces), so that a recorded 12
  // cannot pass an expected 1.
  const auto has_count = [&text](const std::string& key, int n) {
    return std::regex_search(text, std::regex("\"" + key + "\": " + std::to_string(n) + "\\s*[,}]"));
  };
  BOOST_TEST(has_count("input_resets", a.adaptation.input_resets));
  BOOST_TEST(has_count("nis_resets", a.adaptation.resets - a.adaptation.input_resets));
  fs::remove_all(o.out_dir);
  fs::remove_all(o.out_dir + "_in");
}

namespace {
/// Max over the states but psi of |a - b| / scale [-], a and b static figures of two runs, the scale
/// the reference run's (the rider-mass claim's measure, docs/paper_suite.md "Claims summary").
double max_change_but_psi(const State& a, const State& b, const State& scale) {
  double worst = 0.0;
  for (int i = 0; i < ix::n; ++i)
    if (i != ix::psi) worst = std::max(worst, std::abs(a(i) - b(i)) / scale(i));
  return worst;
}
}  // namespace

// Must (model mismatch, matched plant): with rolling resistance on, the augmented settings stay as
// exact as the corrected setting. Read here as "f_r in plant and model": the matched plant is the
// observers' own model, so "on" is the vehicle file's f_r = 0.015 per tyre (the realistic plant's) in
// both (required: the "on" run's true F_fx is -f_r F_fz within 1 %, the free front wheel's rolling
// resistance, and the "off" run's is 0 within 1e-3 N, so a plant that ignored the file fails): the model's equilibrium then
// carries the resistance (docs/model.md sec. 8.6) and the resistance states, whose column is the same
// wheel moment (docs/observer.md sec. 11), have nothing left to take. straight_80kph with the shipped
// vehicle (f_r = 0) and with that copy, same run label, so the same IMU noise and biases: the one
// difference between the two runs of a setting is f_r. Required, per setting, for F_fx, F_rx, v_x and
// the resistance estimates: |figure(on) - figure(off)| <= 1 % of the resistance a model without f_r
// would miss, f_r F_fz = 21.4 N (the matched plant's truth is exact to ~1e-8 of the 1.5 kN force scale,
// 1.5e-5 N, so what the bound admits is the change of the linearization by f_r, O(f_r) of the
// transient's own ~1e-3 N in the noise-free settings, not a missed resistance); and corrected's and
// paper+aug's F_x errors within today's corrected figure plus that bound (the noise-free settings).
// imu+aug carries its sensors' noise and biases (F_x errors -1.22 / +0.89 N against corrected's 5e-5 N),
// so "as exact as corrected" is read for it as "f_r changes nothing" (the first check) and "as exact as
// the imu setting on the same IMU stream": |F_x error| <= imu's + the bound, f_r on. v_x's bound is a
// speed: 1 % of the v_x must, 0.01 x 2e-3 x v (4.4e-4 m/s). The
// other reading, an observer without f_r on a plant with it, is the realistic plant's straights above
// and augmentation_test/resistance_step_from_rolling_resistance_is_estimated (the Jourdain plant: d
// reaches f_r F_z), out of reach with the paper sensors (augmentation_test/paper_sensors_cannot_see_the_resistance).
// paper+aug runs the shipped paper_aug.toml: its rolling-resistance prior is the model's total f_r,
// used only for a vehicle file without one (sec. 11.7, obs::prior_as_applied). With f_r on, the file's
// 0.015 wins and no prior acts (metrics.json without resistance_prior), so paper+aug is read against
// corrected (f_r off, no prior): its F_x and v_x errors within corrected's plus the bounds above and
// its resistance beyond the model's f_r within the force bound of 0. With f_r off (the paper data) the
// prior acts on a plant without resistance, outside its range: that run is the mismatch the report names
// (metrics.json's plant_rolling_resistance [0, 0], the claim's detail and a Limitations bullet).
BOOST_AUTO_TEST_CASE(matched_plant_with_rolling_resistance_keeps_the_aug_settings_exact) {
  const fs::path dir = fs::temp_directory_path() / ("moto_aug_suite_rolling_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  const std::string shipped = test::source_path("data/vehicles/gsxr1000.toml");
  const fs::path rolling = dir / "gsxr1000_rolling.toml";
  fs::create_directories(dir);
  {
    std::ofstream(rolling) << test::replace_n(test::read_text(shipped), "rolling_resistance = 0.0 ", "rolling_resistance = 0.015 ", 2);
  }
  BOOST_REQUIRE(suite_paper_augmentation().resistance_prior.on());  // the shipped file gives a prior
  const std::string scenario = test::read_text(test::source_path("scenarios/paper/straight_80kph.toml"));
  std::vector<suite::SuiteResult> r;
  std::vector<std::string> out;
  for (const std::string tag : {"off", "on"}) {
    fs::create_directories(dir / tag);
    std::ofstream(dir / tag / "straight_80kph.toml")
        << test::replace_once(scenario, "\"data/vehicles/gsxr1000.toml\"", "\"" + (tag == "on" ? rolling.string() : shipped) + "\"");
    suite::SuiteOptions o = realistic_options({"straight_80kph"}, ("rolling_" + tag + "_").c_str());
    o.scenario_dir = (dir / tag).string();
    o.plants = {"matched"};
    o.settings = {suite::Setting::corrected, suite::Setting::imu, suite::Setting::paper_aug, suite::Setting::imu_aug};
    r.push_back(suite::run_paper_suite(o, nullptr));
    out.push_back(o.out_dir);
  }
  const VehicleParams p = io::load_vehicle(rolling.string());
  BOOST_REQUIRE(p.front_wheel.rolling_resistance == 0.015 && p.rear_wheel.rolling_resistance == 0.015);
  const double bound = 0.01 * p.front_wheel.rolling_resistance * static_loads(p).F_fz;  // [N]
  const nlohmann::json corrected_off = metrics_entry(out[0], "straight_80kph", "matched", suite::Setting::corrected);
  const nlohmann::json imu_on = metrics_entry(out[1], "straight_80kph", "matched", suite::Setting::imu);
  const auto error = [](const nlohmann::json& j, const char* key) { return j.at("states").at(key).at("static_error").get<double>(); };
  {  // the plant carried f_r when, and only when, the file said so
    const nlohmann::json on = imu_on, off = metrics_entry(out[0], "straight_80kph", "matched", suite::Setting::imu);
    const double F_fx_on = on.at("states").at("F_fx").at("static_truth").get<double>();
    const double fr_Fzf = p.front_wheel.rolling_resistance * on.at("normal_loads").at("F_fz").at("static_truth").get<double>();
    BOOST_TEST_MESSAGE("matched plant's F_fx: f_r on " << F_fx_on << " N (-f_r F_fz " << -fr_Fzf << " N), off "
                       << off.at("states").at("F_fx").at("static_truth").get<double>() << " N");
    BOOST_TEST(std::abs(F_fx_on + fr_Fzf) < 0.01 * fr_Fzf);
    BOOST_TEST(std::abs(off.at("states").at("F_fx").at("static_truth").get<double>()) < 1e-3);
  }
  {  // the prior acted only where the vehicle file had no f_r, and that run names the mismatch
    const nlohmann::json on = metrics_entry(out[1], "straight_80kph", "matched", suite::Setting::paper_aug);
    const nlohmann::json off = metrics_entry(out[0], "straight_80kph", "matched", suite::Setting::paper_aug);
    BOOST_TEST(!on.contains("resistance_prior"));
    BOOST_TEST(on.at("claim").at("detail").get<std::string>().find("prior") == std::string::npos);
    BOOST_REQUIRE(off.contains("resistance_prior"));
    BOOST_TEST(off.at("resistance_prior").at("plant_rolling_resistance") == nlohmann::json::array({0.0, 0.0}));
    const std::string detail = off.at("claim").at("detail").get<std::string>();
    BOOST_TEST_MESSAGE("paper+aug, matched plant with the paper data: " << detail);
    BOOST_TEST(!off.at("claim").at("met").get<bool>());  // -21.3 N at f_r0 = 0.015 against 0 (sec. 11.7)
    BOOST_TEST(detail.find("(prior f_r0 = 0.015 against the plant's f_r = 0, outside 0.01..0.02: a model mismatch") !=
               std::string::npos);
    const std::string md_off = test::read_text((fs::path(out[0]) / "report.md").string());
    const std::string md_on = test::read_text((fs::path(out[1]) / "report.md").string());
    const std::string bullet = "- On the `matched` plant, the `paper+aug` observer's rolling-resistance prior f_r0 = 0.015";
    BOOST_TEST(md_off.find(bullet) != std::string::npos);
    BOOST_TEST(md_on.find(bullet) == std::string::npos);
    BOOST_TEST(md_on.find("its rolling-resistance prior not used: the vehicle file gives f_r") != std::string::npos);
  }
  const double v_bound = 0.01 * 2e-3 * imu_on.at("states").at("v_x").at("static_truth").get<double>();  // [m/s]
  for (const suite::Setting s : {suite::Setting::corrected, suite::Setting::paper_aug, suite::Setting::imu_aug}) {
    // paper+aug's f_r-off run carries the prior's mismatch (above): read against corrected's instead
    const suite::Setting s_off = s == suite::Setting::paper_aug ? suite::Setting::corrected : s;
    const nlohmann::json off = metrics_entry(out[0], "straight_80kph", "matched", s_off);
    const nlohmann::json on = metrics_entry(out[1], "straight_80kph", "matched", s);
    for (const char* key : {"F_fx", "F_rx", "v_x"}) {
      const double a = error(on, key), b = error(off, key);
      const bool speed = key == std::string("v_x");
      BOOST_TEST_MESSAGE(suite::to_string(s) << " " << key << " static error: f_r on " << a << ", off " << b
                         << (s == suite::Setting::imu_aug ? ", imu on " + std::to_string(error(imu_on, key)) : std::string()));
      BOOST_TEST(std::abs(a - b) <= (speed ? v_bound : bound), suite::to_string(s) << " " << key);
      if (speed) continue;
      const double ref = s == suite::Setting::imu_aug ? error(imu_on, key) : error(corrected_off, key);
      BOOST_TEST(std::abs(a) <= std::abs(ref) + bound, suite::to_string(s) << " " << key);
    }
    if (s == suite::Setting::corrected) continue;
    const int n_res = s == suite::Setting::imu_aug ? 2 : 1;  // imu_aug.toml: front, rear first; paper_aug.toml: total
    for (int k = 0; k < n_res; ++k) {
      const double a = on.at("static_disturbances").at(k).get<double>();
      const double b = s == suite::Setting::paper_aug ? 0.0 : off.at("static_disturbances").at(k).get<double>();
      BOOST_TEST_MESSAGE(suite::to_string(s) << " resistance " << k << ": f_r on " << a << " N, off " << b << " N");
      BOOST_TEST(std::abs(a - b) <= bound, suite::to_string(s) << " resistance " << k);
    }
  }
  for (const std::string& d : out) fs::remove_all(d);
  fs::remove_all(dir);
}

namespace {
/// The linear prediction [state units, n + disturbances] of the difference of imu+aug's final-window
/// errors between a matched plant with rolling resistance `f_r` [-] on both wheels and one without, on
/// the scenario `file` at `kph` [km/h] (docs/paper_suite.md, "Reading B of the matched-plant must"):
/// obs::time_varying_window_error of the suite's design (imu_aug.toml, its weights, the imu set, the
/// standstill calibration's prior) from the difference of the two runs' prior errors, minus the
/// difference of the plants' starting equilibria on the base states and -f_r F_zk on the resistances.
Eigen::VectorXd reading_b_prediction(const std::string& file, double kph, double f_r, double window) {
  const SensorSet set = io::load_sensor_set(test::source_path("data/sensors/imu.toml"));
  const obs::Augmentation a = io::load_augmentation(test::source_path("data/augmentation/imu_aug.toml"));
  const obs::DesignWeights w = io::load_weights(test::source_path("data/weights/imu_aug.toml"));
  const rider::Scenario off = rider::load_scenario(file);
  rider::Scenario on = off;
  on.vehicle.front_wheel.rolling_resistance = on.vehicle.rear_wheel.rolling_resistance = f_r;
  const VehicleParams& p = off.nominal_vehicle;
  const obs::AugmentedDesign d =
      obs::design_augmented(p, obs::design_observer(p, ModelConfig{}, set, units::kph_to_mps(kph), w), a);
  BOOST_REQUIRE(a.states.at(0).kind == obs::Disturbance::resistance_front);  // imu_aug.toml: front, rear first
  BOOST_REQUIRE(a.states.at(1).kind == obs::Disturbance::resistance_rear);
  const bridge::RideSensors ride{&set, set.rate_hz, 1};  // the prior std only: any seed
  const bridge::StandstillCalibration c = bridge::standstill_calibration(a, set, ride);
  std::vector<int> states;
  for (int k : c.states) states.push_back(ix::n + k);
  const int N = static_cast<int>(std::lround(off.duration / d.dt)) + 1;
  const obs::TimeVaryingGains g = obs::time_varying_gains(d, obs::time_varying_prior_with(d, states, c.std), N);
  Eigen::VectorXd e0 = Eigen::VectorXd::Zero(d.states());
  e0.head<ix::n>() = -(rider::initial_state(on, ModelConfig{}) - rider::initial_state(off, ModelConfig{})).head<ix::n>();
  const StaticLoads L = static_loads(on.vehicle);
  e0(ix::n + 0) = -f_r * L.F_fz;
  e0(ix::n + 1) = -f_r * L.F_rz;
  return obs::time_varying_window_error(d, g, e0, Eigen::VectorXd::Zero(set.size()), {}, window);
}
}  // namespace

// Must (model mismatch, matched plant), reading B (criterion: docs/paper_suite.md, "Reading B of the
// matched-plant must", written before this run): the matched plant carries f_r = 0.015 on both wheels
// (SuiteOptions::plant_rolling_resistance) while imu+aug, as shipped, stays designed on the paper's data
// set (f_r = 0); its resistance states must take the plant's f_r F_z per axle. straight_50/80/100kph,
// each against the same plant without f_r (same run label: the same IMU noise, biases and calibration).
// Bounds per speed, all from the design: Delta_pred the linear prediction of the two runs' error
// difference (reading_b_prediction: the transient of a resistance the filter starts at 0); b = 1 % of
// f_r F_fz, reading A's bound (the linearization's change by f_r); v_x 1 % of its must; lean, F_fy,
// F_ry unchanged within Delta_pred + 0.1 |error(off)| + 1 % of the must (0.1: a margin of about three
// times the operating point's relative change f_r (F_fz + F_rz) / F_rz ~ 0.03, chosen in the criterion).
BOOST_AUTO_TEST_CASE(matched_plant_with_rolling_resistance_in_the_plant_only_is_taken_by_imu_aug) {
  constexpr double f_r = 0.015, window = 3.0;  // [-] the vehicle file's coefficient (docs/model.md 8.6); [s]
  const std::vector<std::string> sc{"straight_50kph", "straight_80kph", "straight_100kph"};
  std::vector<std::string> out;
  for (const bool b : {false, true}) {
    suite::SuiteOptions o = realistic_options(sc, b ? "reading_b_on_" : "reading_b_off_");
    o.plants = {"matched"};
    o.settings = {suite::Setting::imu_aug};
    o.imu_aug_weights = test::source_path("data/weights/imu_aug.toml");
    if (b) o.plant_rolling_resistance = f_r;
    suite::run_paper_suite(o, nullptr);
    out.push_back(o.out_dir);
  }
  const auto field = [](const nlohmann::json& j, const char* key, const char* what) {
    return j.at("states").at(key).at(what).get<double>();
  };
  const std::vector<std::pair<const char*, int>> longitudinal{{"F_fx", ix::F_fx}, {"F_rx", ix::F_rx}, {"v_x", ix::v_x}};
  const std::vector<std::tuple<const char*, int, double>> lateral{
      {"phi", ix::phi, 0.05 * units::kDeg}, {"F_fy", ix::F_fy, 2.0}, {"F_ry", ix::F_ry, 2.0}};  // the musts [rad], [N]
  for (const std::string& name : sc) {
    const nlohmann::json off = metrics_entry(out[0], name, "matched", suite::Setting::imu_aug);
    const nlohmann::json on = metrics_entry(out[1], name, "matched", suite::Setting::imu_aug);
    BOOST_TEST(!off.contains("plant_rolling_resistance"));
    BOOST_TEST(on.at("plant_rolling_resistance").get<double>() == f_r);
    const double kph = std::stod(name.substr(9, name.size() - 12));  // straight_<kph>kph
    const Eigen::VectorXd pred =
        reading_b_prediction(test::source_path("scenarios/paper/" + name + ".toml"), kph, f_r, window);
    const double F_fz = on.at("normal_loads").at("F_fz").at("static_truth").get<double>();
    const double F_rz = on.at("normal_loads").at("F_rz").at("static_truth").get<double>();
    const double b = 0.01 * f_r * F_fz;  // [N]
    // the plant carried f_r (its free front wheel: F_fx = -f_r F_fz), the one without it none
    BOOST_TEST(std::abs(field(on, "F_fx", "static_truth") + f_r * F_fz) < 0.01 * f_r * F_fz, name);
    BOOST_TEST(std::abs(field(off, "F_fx", "static_truth")) < 1e-3, name);
    for (int k = 0; k < 2; ++k) {  // 1. the resistances reach f_r F_z per axle
      const double truth = f_r * (k == 0 ? F_fz : F_rz);
      const double d_on = on.at("static_disturbances").at(k).get<double>(), d_off = off.at("static_disturbances").at(k).get<double>();
      const double diff = d_on - d_off - truth;
      BOOST_TEST_MESSAGE(name << " resistance " << (k == 0 ? "front" : "rear") << ": " << d_on << " N against f_r F_z " << truth
                              << " N (error " << d_on - truth << " N; f_r off " << d_off << " N); difference of errors " << diff
                              << " N, predicted " << pred(ix::n + k) << " N, bound " << std::abs(pred(ix::n + k)) + b << " N");
      BOOST_TEST(std::abs(diff) <= std::abs(pred(ix::n + k)) + b, name << " resistance " << k);
    }
    for (const auto& [key, i] : longitudinal) {  // 2. F_fx, F_rx, v_x as exact as without f_r
      const double e_on = field(on, key, "static_error"), e_off = field(off, key, "static_error");
      const double bk = i == ix::v_x ? 0.01 * 2e-3 * field(on, "v_x", "static_truth") : b;
      BOOST_TEST_MESSAGE(name << " " << key << " static error: f_r in the plant " << e_on << ", without " << e_off << ", predicted difference "
                              << pred(i) << ", bound " << std::abs(e_off) + std::abs(pred(i)) + bk);
      BOOST_TEST(std::abs(e_on) <= std::abs(e_off) + std::abs(pred(i)) + bk, name << " " << key);
    }
    for (const auto& [key, i, must] : lateral) {  // 3. lean and lateral forces unchanged
      const double e_on = field(on, key, "static_error"), e_off = field(off, key, "static_error");
      const double bound = std::abs(pred(i)) + 0.1 * std::abs(e_off) + 0.01 * must;
      BOOST_TEST_MESSAGE(name << " " << key << " static error: f_r in the plant " << e_on << ", without " << e_off << ", predicted difference "
                              << pred(i) << ", bound on the change " << bound);
      BOOST_TEST(std::abs(e_on - e_off) <= bound, name << " " << key);
    }
  }
  for (const std::string& d : out) fs::remove_all(d);
}

// SuiteOptions::plant_rolling_resistance is refused, before any run or directory, outside 0..0.2 and
// with the realistic plant (whose tyres carry their own f_r): std::invalid_argument naming the option.
BOOST_AUTO_TEST_CASE(plant_rolling_resistance_refuses_bad_values_and_the_realistic_plant) {
  const auto message = [](const suite::SuiteOptions& o) {
    try {
      suite::run_paper_suite(o, nullptr);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  suite::SuiteOptions o = realistic_options({"straight_80kph"}, "plant_fr_bad_");
  o.plant_rolling_resistance = 0.015;
  const std::string realistic = message(o);
  BOOST_TEST(realistic.find("plant_rolling_resistance with the realistic plant") == 0, realistic);
  o.plants = {"matched"};
  for (const double bad : {-0.01, 0.3, std::nan("")}) {
    o.plant_rolling_resistance = bad;
    const std::string m = message(o);
    BOOST_TEST(m.find("plant_rolling_resistance ") == 0, m);
    BOOST_TEST(m.find("allowed 0..0.2") != std::string::npos, m);
  }
  BOOST_TEST(!fs::exists(o.out_dir));
}

// Musts on the other straights of the suite (realistic plant, final window 3 s): v_x < 0.2 % with the
// schedule in the off-design scenarios gain80_at_50kph / gain80_at_100kph, the normal loads < 1 % on
// them and on the rider-mass straights, and the rider-mass claim (estimates change < 0.1 % against
// straight_50kph, max over the states but psi). Read from metrics.json. What is asserted, and why:
// - imu+aug v_x: met (the wheel speeds fix the speed; measured -0.000 / -0.016 %).
// - paper+aug v_x: the undetectable resistance beyond the prior's d0 = f_r0 m g read as drag
//   (augmentation_test/paper_sensors_cannot_see_the_resistance; docs/observer.md sec. 11.7):
//   v_hat / v = sqrt(1 + (f_r (F_fz + F_rz) - d0 - d_hat) / D(v)), bound paper_sensor_speed_tolerance of
//   each run, also on the rider-mass straights, where the plant's resistance moves with the load (the
//   aug settings carry no fixed gain, so gain80_at_* are the straights again for paper+aug and imu+aug's
//   on another noise draw). These nominal-plant runs sit at the prior (f_r = f_r0 = 0.015), so paper+aug's
//   F_fx, v_x and loads here are no evidence: its musts are judged at the ends of the prior's range
//   (paper_aug_over_the_prior_range_on_the_realistic_plant).
// - rider mass, the truth itself: the plant's rolling resistance is proportional to the load, so its
//   F_fx = -f_r F_fz moves by -f_r dF_fz (bound 2 % of f_r F_fz: the 1 % of the 80 km/h case, twice);
//   an exact estimator's estimates change as the truth does, and that change exceeds 0.1 % of the
//   scale at +-30 % (measured 0.1048 / 0.1048 %): the literal must is out of an exact estimator's reach.
//   Asserted: the truth's change > 0.1 %. The change an engineer would hold the observer to, the change
//   of the error, is printed and asserted as it stands (imu+aug 0.21 / 0.24 %: not met; no proof
//   that it is out of reach exists).
// - rider mass, the loads: the model's mass is fixed and f_z = g for any mass, so the load estimates
//   barely move (|dF_z_hat| < 10 % of the truth's ~100 N change, measured 0.7 N: the estimated forces
//   move by ~3 N, their transfer h_m dF / w ~ 1 N) and their error is the truth's change, ~7 % of the
//   load: not met (and out of any estimator's reach: rider_mass_straights_look_alike_to_the_sensors_at_steady_running).
BOOST_AUTO_TEST_CASE(off_design_and_rider_mass_straights_on_the_realistic_plant) {
  const std::vector<std::string> sc{"gain80_at_50kph", "gain80_at_100kph", "rider_mass_minus30_50kph", "rider_mass_plus30_50kph",
                                    "straight_100kph", "straight_50kph"};
  suite::SuiteOptions o = realistic_options(sc, "others_");
  o.settings = {suite::Setting::paper_aug, suite::Setting::imu_aug};
  const suite::SuiteResult r = suite::run_paper_suite(o, nullptr);
  BOOST_REQUIRE_EQUAL(r.scenarios.size(), sc.size());
  const VehicleParams& v = test::gsxr1000();
  const sim::RealisticParams rp = sim::load_realistic_params(test::source_path("data/vehicles/gsxr1000_realistic.toml"), v);
  const double f_r = rp.front_tyre.rolling_resistance;
  BOOST_REQUIRE(rp.rear_tyre.rolling_resistance == f_r);
  for (const suite::Setting setting : {suite::Setting::paper_aug, suite::Setting::imu_aug}) {
    const std::string name = suite::to_string(setting);
    const nlohmann::json ref = metrics_entry(o.out_dir, "straight_50kph", "realistic", setting);
    const auto static_state = [](const nlohmann::json& j, const char* what) {
      State x;
      for (int i = 0; i < ix::n; ++i) x(i) = j.at("states").at(std::string(kStateNames[static_cast<std::size_t>(i)])).at(what).get<double>();
      return x;
    };
    const auto scale = [](const nlohmann::json& j, int i) { return j.at("states").at(std::string(kStateNames[static_cast<std::size_t>(i)])).at("scale").get<double>(); };
    State scales;
    for (int i = 0; i < ix::n; ++i) scales(i) = scale(ref, i);
    for (const std::string& s : sc) {
      if (s == "straight_50kph" && setting == suite::Setting::imu_aug) continue;  // the reference; its musts: above
      const nlohmann::json m = metrics_entry(o.out_dir, s, "realistic", setting);
      const double vx = m.at("states").at("v_x").at("static_error_rel").get<double>();
      double load[2], dload_hat[2], dload_truth[2];
      for (int k = 0; k < 2; ++k) {
        const nlohmann::json& a = m.at("normal_loads").at(k == 0 ? "F_fz" : "F_rz");
        const nlohmann::json& b = ref.at("normal_loads").at(k == 0 ? "F_fz" : "F_rz");
        load[k] = a.at("static_error_rel").get<double>();
        dload_truth[k] = a.at("static_truth").get<double>() - b.at("static_truth").get<double>();
        dload_hat[k] = dload_truth[k] + a.at("static_error").get<double>() - b.at("static_error").get<double>();
      }
      BOOST_TEST_MESSAGE(s << " " << name << ": v_x " << 100 * vx << " %, F_fz " << 100 * load[0] << " %, F_rz " << 100 * load[1] << " %");
      if (setting == suite::Setting::paper_aug) {  // the speed-ratio formula, on every straight
        const double fr_Fz = f_r * (m.at("normal_loads").at("F_fz").at("static_truth").get<double>() +
                                    m.at("normal_loads").at("F_rz").at("static_truth").get<double>());
        const double V = m.at("states").at("v_x").at("static_truth").get<double>();
        const double F_fx_hat = m.at("states").at("F_fx").at("static_truth").get<double>() + m.at("states").at("F_fx").at("static_error").get<double>();
        const double f_r0 = suite_paper_augmentation().resistance_prior.rolling_resistance;  // [-] the prior (sec. 11.7)
        const StaticLoads sl = static_loads(v);
        const double ratio = paper_sensor_speed_ratio(v, V, fr_Fz, f_r0 * (sl.F_fz + sl.F_rz) + m.at("static_disturbances").at(0).get<double>());
        const double tol = paper_sensor_speed_tolerance(v, V, ratio, F_fx_hat + f_r0 * sl.F_fz);
        BOOST_TEST_MESSAGE("  speed ratio " << 1.0 + vx << ", formula " << ratio << " (tolerance " << tol << ")");
        BOOST_TEST(std::abs(1.0 + vx - ratio) < tol, s);
      }
      if (s.rfind("rider_mass", 0) != 0) {
        if (setting == suite::Setting::imu_aug) {
          BOOST_TEST(std::abs(vx) < 2e-3, s);
          for (int k = 0; k < 2; ++k) BOOST_TEST(std::abs(load[k]) < 0.01, s << " load " << k);
        }  // paper+aug on these nominal-plant straights sits at its prior: its musts are judged at the range's ends
        continue;
      }
      // rider mass
      const State truth = static_state(m, "static_truth"), truth_ref = static_state(ref, "static_truth");
      const double truth_change = max_change_but_psi(truth, truth_ref, scales);
      const double error_change = max_change_but_psi(static_state(m, "static_error"), static_state(ref, "static_error"), scales);
      const double estimate_change = m.at("claim").at("figure").get<double>() / 100.0;  // the claim's figure [%]
      BOOST_TEST_MESSAGE(s << " " << name << ": estimates change " << 100 * estimate_change << " % (claim), truth "
                         << 100 * truth_change << " %, errors " << 100 * error_change << " %; loads: estimate moves "
                         << dload_hat[0] << " / " << dload_hat[1] << " N, truth " << dload_truth[0] << " / " << dload_truth[1] << " N");
      const double fr_Fzf = f_r * ref.at("normal_loads").at("F_fz").at("static_truth").get<double>();
      BOOST_TEST(std::abs(truth(ix::F_fx) - truth_ref(ix::F_fx) + f_r * dload_truth[0]) < 0.02 * fr_Fzf, s);
      BOOST_TEST(truth_change > 1e-3, s);  // an exact estimator misses the literal must
      BOOST_TEST(!m.at("claim").at("met").get<bool>(), s);
      BOOST_TEST(estimate_change > 1e-3, s);
      if (setting == suite::Setting::imu_aug) BOOST_TEST(error_change > 1e-3, s);  // and the engineer's reading: not met
      for (int k = 0; k < 2; ++k) {
        BOOST_TEST(std::abs(dload_hat[k]) < 0.1 * std::abs(dload_truth[k]), s << " load " << k);
        BOOST_TEST(std::abs(load[k]) > 0.01, s << " load " << k);  // not met: the loads are the model's mass
      }
    }
  }
  fs::remove_all(o.out_dir);
}

// What the paper sensors' undetectable resistance (augmentation_test/paper_sensors_cannot_see_the_resistance)
// proves about the normal-load must (< 1 % of the static load), by the suite's own load formula
// (obs::estimate_normal_loads with the realistic plant's lift and centre of pressure, as the suite's
// metrics use it, docs/observer.md sec. 12). In steady straight running two states are indistinguishable
// with the paper set (every channel reads 0) under the same drive torque: (A) resistances d_f = f_r F_fz,
// d_r = f_r F_rz at speed V, F_fx = -d_f, F_rx = D(V) + d_f; (B) no resistance at the speed V_B with
// D(V_B) = D(V) + d_f + d_r, F_fx = 0, F_rx = D(V_B), as paper+aug reads the realistic plant. Any estimator
// returns one load for both. The formula is linear in d once D(V) = tau_D / R_r - d is substituted (drag
// and lift both scale with V^2), so the estimate of the state halfway between is off by half the
// spread |F_fz(A) - F_fz(B)| from either end. Asserted at 50 / 80 / 100 km/h: half the spread is below
// 1 % of F_fz (the must is within reach of an estimator that assumes half the realistic resistance,
// f_r = 0.0075, for every truth between none and f_r = 0.015: the undetectability does not put it out
// of reach), and the whole spread is above 1 % (the end paper+aug sits at, d_hat ~ 0, misses it: measured
// -1.16 / -1.11 / -1.03 %). The spread itself is asserted against its closed form, A - B =
// [(L(V_B) - L(V)) (l_r + x_cp) + (d_f + d_r) h_cp - (d_f R_f + d_r R_r)] / w (load_transfer.hpp; lift
// L, the resistances' couple last), to 1e-9 relative, so a formula that dropped the lift, the drag or
// the couple fails. The speed is the opposite case, a bound: any estimator returns one v_hat for A and
// B, so its worse relative error over the two is at least (V_B - V) / (V_B + V) (v_hat = 2 V V_B /
// (V + V_B) equalises them), measured 19.8 / 9.8 / 6.7 %, asserted > 0.2 %: no estimator meets v_x at
// both ends while f_r is unknown within 0..0.015 (the halfway state's 27 / 11 / 7.4 % is one estimator,
// an illustration). Likewise the truth's F_fx is -d_f or 0: the worst case of any estimator is at
// least d_f / 2 = 10.7 N, above the 5 N must (asserted). Both bounds are asserted also over the range
// 0.010..0.020 of paper+aug's prior (docs/observer.md sec. 11.7): speed 14.8 / 6.9 / 4.7 % at 50 / 80 / 100 km/h, F_fx 7.3 N.
BOOST_AUTO_TEST_CASE(paper_sensor_front_load_spread_over_the_undetectable_resistance) {
  const VehicleParams& v = test::gsxr1000();
  const sim::RealisticParams rp = sim::load_realistic_params(test::source_path("data/vehicles/gsxr1000_realistic.toml"), v);
  obs::AeroLoadParams aero;  // the suite's (normal_load_metrics.cpp): the realistic plant's lift and centre of pressure
  aero.lift_area = rp.C_L * rp.vehicle.A_v;
  aero.x_cp = rp.p_GroCp_Gr(0);
  aero.h_cp = rp.p_GroCp_Gr(2);
  const StaticLoads sl = static_loads(v);
  const double d_f = rp.front_tyre.rolling_resistance * sl.F_fz, d_r = rp.rear_tyre.rolling_resistance * sl.F_rz;  // [N]
  const auto drag = [&v](double V) { return 0.5 * v.rho_air * v.C_d * v.A_v * V * V; };  // [N]
  const auto steady = [&v](double V, double F_fx, double F_rx) {
    State X = State::Zero();
    X(ix::v_x) = V, X(ix::thf_dot) = V / v.front_wheel.radius, X(ix::thr_dot) = V / v.rear_wheel.radius;
    X(ix::F_fx) = F_fx, X(ix::F_rx) = F_rx;
    return X;
  };
  BOOST_TEST(0.5 * d_f > 5.0);  // F_fx: no estimator meets the 5 N must at both ends (10.7 N)
  for (const double kph : {50.0, 80.0, 100.0}) {
    const double V = units::kph_to_mps(kph), V_B = V * std::sqrt(1.0 + (d_f + d_r) / drag(V));
    const obs::NormalLoads A = obs::estimate_normal_loads(v, steady(V, -d_f, drag(V) + d_f), d_f * v.front_wheel.radius + d_r * v.rear_wheel.radius, aero);
    const obs::NormalLoads B = obs::estimate_normal_loads(v, steady(V_B, 0.0, drag(V_B)), 0.0, aero);
    BOOST_REQUIRE(std::abs(A.a_x) < 1e-9 && std::abs(B.a_x) < 1e-9);  // both steady
    const double spread = std::abs(A.F_fz - B.F_fz) / A.F_fz;  // [-]
    const double w = v.l_f + v.l_r, dL = 0.5 * v.rho_air * aero.lift_area * (V_B * V_B - V * V);  // [m], [N]
    const double closed = (dL * (v.l_r + aero.x_cp) + (d_f + d_r) * aero.h_cp -
                           (d_f * v.front_wheel.radius + d_r * v.rear_wheel.radius)) / w;  // [N] A - B
    const double halfway_speed = std::sqrt(1.0 + 0.5 * (d_f + d_r) / drag(V)) - 1.0;  // [-] the halfway state's v_x error
    const double minimax_speed = (V_B - V) / (V_B + V);  // [-] least worst-case v_x error of any estimator
    BOOST_TEST_MESSAGE(kph << " km/h: front load " << A.F_fz << " N with the resistance, " << B.F_fz << " N without: spread "
                       << 100 * spread << " % (" << A.F_fz - B.F_fz << " N, closed form " << closed << " N); least worst-case speed error "
                       << 100 * minimax_speed << " % (halfway state " << 100 * halfway_speed << " %)");
    BOOST_TEST(std::abs(A.F_fz - B.F_fz - closed) < 1e-9 * A.F_fz);
    BOOST_TEST(0.5 * spread < 0.01);
    BOOST_TEST(spread > 0.01);
    BOOST_TEST(minimax_speed > 2e-3);  // no estimator meets v_x at both ends
    BOOST_TEST(halfway_speed > 2e-3);
    // Over the range of paper+aug's prior (paper_aug.toml, 0.010..0.020, docs/observer.md sec. 11.7) the
    // same holds: the ends at V (f_r = high) and V_L (f_r = low, D(V_L) = D(V) + (high - low) m g) look
    // alike, so any estimator's worst-case v_x error over the range is at least (V_L - V) / (V_L + V).
    const obs::ResistancePrior& prior = suite_paper_augmentation().resistance_prior;
    const double V_L = V * std::sqrt(1.0 + (prior.high - prior.low) * (sl.F_fz + sl.F_rz) / drag(V));  // [m/s]
    BOOST_TEST_MESSAGE("  over the prior's range " << prior.low << ".." << prior.high << ": least worst-case speed error "
                       << 100 * (V_L - V) / (V_L + V) << " %");
    BOOST_TEST((V_L - V) / (V_L + V) > 2e-3);
  }
  // F_fx over the prior's range: the truth's -f_r F_fz spans (high - low) F_fz, so any estimator's worst
  // case there is at least half that, 7.3 N: out of reach with the prior too.
  const obs::ResistancePrior& prior = suite_paper_augmentation().resistance_prior;
  BOOST_TEST(0.5 * (prior.high - prior.low) * sl.F_fz > 5.0);
}

namespace {
/// The plant of one end of the prior's range, under `dir`: a copy of the realistic plant's data file
/// with rolling resistance `f_r` [-] on both tyres (the shipped file's 0.015 replaced, nothing else),
/// beside a copy of the paper's vehicle file (its [realistic] companion is named relative to it; the
/// observers' Table 1 data unchanged), and the straights at 50 / 80 / 100 km/h pointing at that copy.
/// Returns the scenario directory.
std::string realistic_plant_with_rolling_resistance(const fs::path& dir, double f_r) {
  fs::create_directories(dir / "scenarios");
  fs::copy_file(test::source_path("data/vehicles/gsxr1000.toml"), dir / "gsxr1000.toml", fs::copy_options::overwrite_existing);
  std::ostringstream value;
  value.precision(17);
  value << "rolling_resistance = " << f_r << " ";
  std::ofstream(dir / "gsxr1000_realistic.toml")
      << test::replace_n(test::read_text(test::source_path("data/vehicles/gsxr1000_realistic.toml")), "rolling_resistance = 0.015 ",
                         value.str(), 2);
  for (const char* sc : {"straight_50kph", "straight_80kph", "straight_100kph"})
    std::ofstream(dir / "scenarios" / (std::string(sc) + ".toml"))
        << test::replace_once(test::read_text(test::source_path("scenarios/paper/" + std::string(sc) + ".toml")),
                              "\"data/vehicles/gsxr1000.toml\"", "\"" + (dir / "gsxr1000.toml").string() + "\"");
  return (dir / "scenarios").string();
}
}  // namespace

// The must of paper+aug's normal loads (docs/paper_suite.md "Where each mismatch must stands"; docs/observer.md
// sec. 11.7, 12): static error < 1 % of the static load, front and rear, on the realistic plant at 50 / 80 /
// 100 km/h, over the published range of the rolling resistance its prior stands for. The resistance is not
// detectable with the paper sensors (augmentation_test/paper_sensors_cannot_see_the_resistance), so the estimate
// rests on the prior; paper_aug.toml puts it at the range's centre, f_r0 = 0.015, which is also the realistic
// plant's own value (both from Cossalter's 0.01..0.02), so a run on the shipped plant proves nothing. The claim
// is the worst case over the range: the plant is run with f_r = 0.010 and 0.020 (the file's range ends, a test
// copy of its data), the prior at the centre. Required at both ends and all three speeds: |F_fz|, |F_rz|
// static error < 1 % (the must itself; predicted from paper_sensor_front_load_spread_over_the_undetectable_resistance,
// the estimate's front load moves by 1.28..1.34 % over f_r = 0..0.015, so a third of that at an end, plus the
// formula's own residual on this plant, up to 0.26 %); and the plant ran the end: its free front wheel brakes
// with -f_r F_fz (within 1 %, as above). Also required, as the other side of the same undetectability: the
// longitudinal musts stay out of reach over the range, worst of the two ends |F_fx| > 5 N (the truth's -f_r F_fz
// moves by (0.02 - 0.01) / 2 F_fz = 7.3 N while the estimate cannot) and |v_x| > 0.2 %, each end's v_x following
// the balance v_hat / v = sqrt(1 + (f_r (F_fz + F_rz) - d0 - d_hat) / D(v)) (paper_sensor_speed_tolerance).
// A prior ignored or applied with the wrong sign fails the loads at the ends (checked once by breaking
// obs::with_resistance_prior both ways).
BOOST_AUTO_TEST_CASE(paper_aug_over_the_prior_range_on_the_realistic_plant) {
  const obs::ResistancePrior& prior = suite_paper_augmentation().resistance_prior;
  BOOST_REQUIRE(prior.on());
  const VehicleParams& v = test::gsxr1000();
  const sim::RealisticParams rp = sim::load_realistic_params(test::source_path("data/vehicles/gsxr1000_realistic.toml"), v);
  BOOST_TEST(rp.front_tyre.rolling_resistance == prior.rolling_resistance);  // the shipped plant sits at the prior
  BOOST_REQUIRE(prior.low < prior.rolling_resistance && prior.rolling_resistance < prior.high);
  const StaticLoads sl = static_loads(v);
  const double d0 = prior.rolling_resistance * (sl.F_fz + sl.F_rz), d0_f = prior.rolling_resistance * sl.F_fz;  // [N]
  const fs::path dir = fs::temp_directory_path() / ("moto_aug_suite_range_" + std::to_string(::getpid()));
  std::map<std::string, double> worst_F_fx, worst_v_x;  // per scenario, over the two ends [N], [-]
  for (const double f_r : {prior.low, prior.high}) {
    const std::string tag = f_r < prior.rolling_resistance ? "low" : "high";
    suite::SuiteOptions o = realistic_options({"straight_50kph", "straight_80kph", "straight_100kph"}, ("range_" + tag + "_").c_str());
    o.scenario_dir = realistic_plant_with_rolling_resistance(dir / tag, f_r);
    o.settings = {suite::Setting::paper_aug};
    const suite::SuiteResult r = suite::run_paper_suite(o, nullptr);
    BOOST_REQUIRE_EQUAL(r.scenarios.size(), 3u);
    for (const suite::ScenarioOutcome& so : r.scenarios) {
      BOOST_REQUIRE_EQUAL(so.runs.size(), 1u);
      const suite::RunSummary& s = so.runs.front();
      const auto& m = s.metrics;
      const double F_fz = s.load_static_truth(0), F_rz = s.load_static_truth(1);  // [N] the plant's loads
      const double front = s.load_static_error(0) / F_fz, rear = s.load_static_error(1) / F_rz;  // [-]
      const double V = s.static_truth[ix::v_x], d_hat = s.static_disturbances(0);
      const double ratio = paper_sensor_speed_ratio(v, V, f_r * (F_fz + F_rz), d0 + d_hat);
      const double tol = paper_sensor_speed_tolerance(v, V, ratio, s.static_estimate[ix::F_fx] + d0_f);
      BOOST_TEST_MESSAGE("f_r " << f_r << ", " << so.scenario.name << ": F_fz " << 100 * front << " %, F_rz " << 100 * rear
                         << " %, F_fx " << m[ix::F_fx].static_error << " N, F_rx " << m[ix::F_rx].static_error << " N, v_x "
                         << 100 * m[ix::v_x].static_error_rel << " % (formula " << 100 * (ratio - 1.0) << " %), d_hat " << d_hat << " N");
      BOOST_TEST(std::abs(s.static_truth[ix::F_fx] + f_r * F_fz) < 0.01 * f_r * F_fz, so.scenario.name);
      BOOST_TEST(std::abs(front) < 0.01, so.scenario.name << " f_r " << f_r);
      BOOST_TEST(std::abs(rear) < 0.01, so.scenario.name << " f_r " << f_r);
      BOOST_TEST(std::abs(1.0 + m[ix::v_x].static_error_rel - ratio) < tol, so.scenario.name << " f_r " << f_r);
      worst_F_fx[so.scenario.name] = std::max(worst_F_fx[so.scenario.name], std::abs(m[ix::F_fx].static_error));
      worst_v_x[so.scenario.name] = std::max(worst_v_x[so.scenario.name], std::abs(m[ix::v_x].static_error_rel));
    }
    fs::remove_all(o.out_dir);
  }
  BOOST_REQUIRE_EQUAL(worst_F_fx.size(), 3u);
  for (const auto& [name, F] : worst_F_fx) {
    BOOST_TEST_MESSAGE(name << ": worst case over the range |F_fx| " << F << " N, |v_x| " << 100 * worst_v_x[name] << " %");
    BOOST_TEST(F > 5.0, name);                  // out of reach: not met over the range
    BOOST_TEST(worst_v_x[name] > 2e-3, name);  // likewise
  }
  fs::remove_all(dir);
}

// The rider-mass straights' normal-load must (< 1 % of the static load, docs/paper_suite.md "Where
// each mismatch must stands"): the sensors cannot tell the rider masses apart well enough, so no
// estimator meets it. Measured on the realistic plant, since that is what the observers' sensors see
// (runs::measurements: its own Simbody kinematics; the Jourdain model's equilibrium would make every
// kinematic channel exactly mass-free and hide the one channel that does move, the rear wheel's slip).
// The clean channels of both sets (data/sensors/paper.toml, imu.toml) at the end of
// rider_mass_minus30_50kph, straight_50kph, rider_mass_plus30_50kph (final-window means, T = 3 s):
// - kinematic channels (v_x_dot, v_y_dot, psi_dot, phi_dot, f, w): at steady straight running the rear
//   body does not accelerate or rotate, and the plant sets its suspension's static sag for the loads
//   of its own mass (docs/realistic_plant.md, "Static sag"; the truth's pitch moves by 7e-8 rad), so
//   the mass leaves them unchanged; what is left is the speed loop's unsettled remainder. Asserted: each change below 1 % of the noise
//   sigma_T = ND / sqrt(T) of a T-second mean of that channel (white noise of density ND; the biases
//   are the same in every run and cancel); measured at most 0.14 % (w_y).
// - wheel speeds: the rear slip kappa_r = F_rx / (C_kappa F_rz) moves with the load (the drive force
//   by the front resistance's f_r dF_fz, 1.55 N, the load by dF_rz, 118 N), and with it
//   Omega_r = V (1 + kappa_r) / R_r.
//   Asserted: the change of Omega_r is the change of the truth's V (1 + kappa_r) / R_r (to 1e-3: the
//   window mean of the product against the product of the means, V and kappa_r being constant there
//   to ~1e-5, and kappa's reference and contact speeds taken as v_x, off by the 2e-4 rad pitch's
//   cosine; measured 4e-5); reported in sigma_T.
// - the loads: the truth's front load moves by the static split of the mass change (static_loads of
//   with_rider_mass_change) and the change of the resistances' couple f_r (dF_fz R_f + dF_rz R_r) / w
//   (paper_sensor_front_load_spread_over_the_undetectable_resistance), asserted to 0.25 N, a third of
//   the couple's 0.72 N so that a form without it fails (what the form leaves out is the levers'
//   sub-millimetre change with the tyre deflections and the pitch; measured 0.05 N).
// The bound: two neighbouring truths A, B (-30 / 0 %, 0 / +30 %) whose channels differ by the whitened
// distance d = |(y_A - y_B) / sigma| (the T-second means are sufficient for a constant shift in white
// noise), and whose front loads differ by more than twice 1 % of the static load, so that the two
// must regions are disjoint: any estimator's chances of missing the must in A and in B sum to at
// least 1 - TV = 2 Phi(-d / 2) (the best test between two Gaussians of distance d). Evaluated with
// T = 3 s and, generous to the estimator, T = 15 s (the whole run as if steady). The merged set's d
// bounds either set alone (fewer channels: a smaller d); the paper set's noise is its file's density,
// the suite runs it noise-free. Asserted: the summed miss chance > 0.5 at 3 s and > 0.2 at 15 s
// (floors under the measured 0.67 / 0.34 and 0.71 / 0.41), and half the load spread, the miss of an
// estimator that does not tell the two apart, above 1 % (measured 3.44 %).
BOOST_AUTO_TEST_CASE(rider_mass_straights_look_alike_to_the_sensors_at_steady_running) {
  const VehicleParams& v = test::gsxr1000();
  const sim::RealisticParams rp = sim::load_realistic_params(test::source_path("data/vehicles/gsxr1000_realistic.toml"), v);
  const SensorSet merged = bridge::merged_sensor_set(io::load_sensor_set(test::source_path("data/sensors/paper.toml")),
                                                     io::load_sensor_set(test::source_path("data/sensors/imu.toml")));
  runs::RunOptions ro;
  ro.sensors = &merged;
  struct Steady {
    Eigen::VectorXd y;  // final-window means of the clean channels, merged order [channel units]
    double F_fz = 0.0, F_rz = 0.0, kappa_r = 0.0, V = 0.0;  // [N], [N], [-], [m/s]
    double rider = 0.0, height = 0.0, window = 0.0, duration = 0.0;  // [kg] mass change, [m] its height above G_r, [s], [s]
  };
  std::vector<Steady> st;
  for (const char* name : {"rider_mass_minus30_50kph", "straight_50kph", "rider_mass_plus30_50kph"}) {
    const rider::Scenario s = rider::load_scenario(test::source_path(std::string("scenarios/paper/") + name + ".toml"));
    const runs::RunRecord rec = runs::run_plant(runs::PlantKind::realistic, s, ro);
    BOOST_REQUIRE(rec.status.status == SimStatus::completed);
    Steady m;
    m.y = Eigen::VectorXd::Zero(merged.size());
    m.rider = s.estimation.rider_mass_change * s.estimation.rider_mass, m.height = s.estimation.rider_height;
    m.window = s.estimation.final_window, m.duration = s.duration;
    int n = 0;
    for (const runs::Sample& k : rec.samples)
      if (k.t >= rec.samples.back().t - m.window) {
        m.y += k.y, m.V += k.Z(ix::v_x), ++n;
        m.F_fz += k.extras(runs::icontact::F_fz), m.F_rz += k.extras(runs::icontact::F_rz), m.kappa_r += k.extras(runs::icontact::kappa_r);
      }
    m.y /= n, m.V /= n, m.F_fz /= n, m.F_rz /= n, m.kappa_r /= n;
    st.push_back(m);
  }
  const double T = st[1].window, T_run = st[1].duration;  // [s] the final window; the whole run
  const double F_fz0 = static_loads(v).F_fz, f_r = rp.front_tyre.rolling_resistance, w = v.l_f + v.l_r;  // [N], [-], [m]
  BOOST_REQUIRE(rp.rear_tyre.rolling_resistance == f_r);
  const auto Phi = [](double x) { return 0.5 * std::erfc(-x / std::sqrt(2.0)); };  // standard normal CDF
  for (const int a : {0, 2}) {  // the pair (a, 1): -30 / 0 % and +30 / 0 %
    const Steady &A = st[static_cast<std::size_t>(a)], &B = st[1];
    double d2 = 0.0;  // [-] squared whitened distance at T
    for (int i = 0; i < merged.size(); ++i) {
      const Channel c = merged.channels[static_cast<std::size_t>(i)].channel;
      const double sigma = merged.channels[static_cast<std::size_t>(i)].noise_density / std::sqrt(T);  // [channel unit]
      const double dy = A.y(i) - B.y(i);
      d2 += std::pow(dy / sigma, 2);
      BOOST_TEST_MESSAGE(to_string(c) << ": " << A.y(i) << " against " << B.y(i) << ", change " << dy << " = " << dy / sigma << " sigma_T");
      if (c == Channel::wheel_speed_rear) {
        const double slip = (A.V * (1.0 + A.kappa_r) - B.V * (1.0 + B.kappa_r)) / v.rear_wheel.radius;  // [rad/s]
        BOOST_TEST_MESSAGE("  change of V (1 + kappa_r) / R_r: " << slip << " rad/s");
        BOOST_TEST(std::abs(dy - slip) < 1e-3 * std::abs(slip));
      } else if (c != Channel::wheel_speed_front) {
        BOOST_TEST(std::abs(dy) < 0.01 * sigma, to_string(c));
      }
    }
    const double d = std::sqrt(d2), d_run = d * std::sqrt(T_run / T);  // [-]
    const VehicleParams vm = with_rider_mass_change(v, A.rider - B.rider, A.height);
    const double dF = A.F_fz - B.F_fz, dF_rz = A.F_rz - B.F_rz;  // [N]
    const double closed = static_loads(vm).F_fz - F_fz0 - f_r * (dF * v.front_wheel.radius + dF_rz * v.rear_wheel.radius) / w;  // [N]
    BOOST_TEST_MESSAGE("rider " << A.rider << " kg against none: front load " << A.F_fz << " against " << B.F_fz << " N, change " << dF
                       << " N (closed form " << closed << " N); half of it " << 0.5 * std::abs(dF) << " N = " << 50 * std::abs(dF) / F_fz0
                       << " % of the static load; whitened distance " << d << " at " << T << " s, " << d_run << " at " << T_run
                       << " s: summed miss chance >= " << 2 * Phi(-d / 2) << " / " << 2 * Phi(-d_run / 2));
    BOOST_TEST(std::abs(dF - closed) < 0.25);
    BOOST_TEST(0.5 * std::abs(dF) > 0.01 * F_fz0);  // the two must regions are disjoint
    BOOST_TEST(2 * Phi(-d / 2) > 0.5);
    BOOST_TEST(2 * Phi(-d_run / 2) > 0.2);
  }
}

// imu+aug's design weights (SuiteOptions::imu_aug_weights) are read only when that setting runs: a
// missing file is one InputError naming it when imu+aug is selected, and is not looked at otherwise
// (one short run on the Jourdain plant with the paper setting).
BOOST_AUTO_TEST_CASE(imu_aug_weights_are_read_only_for_imu_aug) {
  suite::SuiteOptions o = realistic_options({"straight_50kph"}, "weights_");
  o.plants = {"jourdain"};
  o.imu_aug_weights = (fs::temp_directory_path() / "moto_no_such_imu_aug_weights.toml").string();
  o.settings = {suite::Setting::imu_aug};
  try {
    suite::run_paper_suite(o, nullptr);
    BOOST_ERROR("a missing imu+aug weights file must throw");
  } catch (const InputError& e) {
    BOOST_TEST_MESSAGE(e.what());
    BOOST_TEST(std::string(e.what()).find("moto_no_such_imu_aug_weights.toml") != std::string::npos);
  }
  o.settings = {suite::Setting::paper};
  BOOST_CHECK_NO_THROW(suite::run_paper_suite(o, nullptr));
  fs::remove_all(o.out_dir);
}

// paper+aug has no standstill start (the suite calibrates imu+aug only, docs/observer.md sec. 11.9, 11.12):
// a paper augmentation with [calibration] is one InputError naming the file and the key when paper+aug
// runs, not a calibration dropped silently, and is not refused when only other settings run (one short run
// on the Jourdain plant with the paper setting).
BOOST_AUTO_TEST_CASE(paper_aug_refuses_a_standstill_calibration) {
  suite::SuiteOptions o = realistic_options({"straight_50kph"}, "paper_cal_");
  o.plants = {"jourdain"};
  fs::create_directories(o.out_dir + "_in");
  o.paper_augmentation = (fs::path(o.out_dir + "_in") / "paper_aug_calibrated.toml").string();
  {
    std::ifstream in(test::source_path("data/augmentation/paper_aug.toml"));
    std::ofstream out(o.paper_augmentation);
    // a yaw-gyro bias (on the paper set's psi_dot) for the loader to accept the table; the refusal is the suite's
    out << in.rdbuf() << "\n[[disturbance]]\nkind = \"gyro_bias_z\"\nprocess_weight = 1e-8\n[calibration]\nstandstill_s = 10.0\n";
  }
  BOOST_REQUIRE(io::load_augmentation(o.paper_augmentation).calibration.on());
  o.settings = {suite::Setting::paper_aug};
  try {
    suite::run_paper_suite(o, nullptr);
    BOOST_ERROR("a paper augmentation with [calibration] must throw");
  } catch (const InputError& e) {
    BOOST_TEST_MESSAGE(e.what());
    const std::string what = e.what();
    BOOST_TEST(what.find("paper_aug_calibrated.toml") != std::string::npos);
    BOOST_TEST(what.find("calibration: paper+aug runs without a standstill calibration") != std::string::npos);
  }
  o.settings = {suite::Setting::paper};
  BOOST_CHECK_NO_THROW(suite::run_paper_suite(o, nullptr));
  fs::remove_all(o.out_dir);
  fs::remove_all(o.out_dir + "_in");
}
