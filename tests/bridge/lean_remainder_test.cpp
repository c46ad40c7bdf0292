// What is left of imu+aug's static lean, F_fy and F_ry errors on the straights after the standstill gyro
// calibration (docs/observer.md sec. 11.10): the linear static response of the time-varying filter
// (obs::time_varying_window_error) against the suite's runs on the Jourdain plant, one input at a time,
// and why the lateral accelerometer bias is left: its step against the accel_bias_y process weight.
#define BOOST_TEST_MODULE lean_remainder_test
#include <boost/test/unit_test.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <tuple>
#include <string>
#include <vector>
#include <unistd.h>

#include "moto/bridge/sensor_noise.hpp"
#include "moto/bridge/standstill_calibration.hpp"
#include "moto/estimator/observer/augmented_tv_observer.hpp"
#include "moto/estimator/observer/design.hpp"
#include "moto/estimator/observer/tv_static_response.hpp"
#include "moto/estimator/units.hpp"
#include "moto/io/augmentation_loader.hpp"
#include "moto/io/sensor_loader.hpp"
#include "moto/io/vehicle_loader.hpp"
#include "moto/io/weights_loader.hpp"
#include "moto/suite/paper_suite.hpp"
#include "test_paths.hpp"

using namespace moto;
namespace fs = std::filesystem;

namespace {
const std::string kAug = "data/augmentation/imu_aug.toml";
constexpr double kDuration = 15.0, kWindow = 3.0;  // [s] scenarios/paper's straights
constexpr double kRequired = 0.049787068367863944;  // e^-3 [-]: what the f_y bias step may leave (imu_aug.toml)

const SensorSet& imu_set() {
  static const SensorSet s = io::load_sensor_set(test::source_path("data/sensors/imu.toml"));
  return s;
}
obs::AugmentedDesign design(double kph, const obs::Augmentation& a) {
  const VehicleParams p = io::load_vehicle(test::source_path("data/vehicles/gsxr1000.toml"));
  const obs::DesignWeights w = io::load_weights(test::source_path("data/weights/imu_aug.toml"));
  return obs::design_augmented(p, obs::design_observer(p, ModelConfig{}, imu_set(), units::kph_to_mps(kph), w), a);
}
int state_of(const obs::AugmentedDesign& d, obs::Disturbance k) {
  for (int i = 0; i < d.augmentation.size(); ++i)
    if (d.augmentation.states[static_cast<std::size_t>(i)].kind == k) return ix::n + i;
  return -1;
}
int row_of(obs::Disturbance k) { return obs::disturbance_channel(imu_set(), k); }
/// imu.toml with the f_y bias 0, in dir.
std::string imu_without_fy_bias(const std::string& dir) {
  std::ifstream in(test::source_path("data/sensors/imu.toml"));
  fs::create_directories(dir);
  const std::string path = (fs::path(dir) / "imu_no_fy_bias.toml").string();
  std::ofstream out(path);
  bool fy = false;
  for (std::string line; std::getline(in, line);) {
    if (line.find("name = \"f_y\"") != std::string::npos) fy = true;
    if (fy && line.rfind("bias", 0) == 0) {
      out << "bias = 0.0\n";
      fy = false;
      continue;
    }
    out << line << "\n";
  }
  return path;
}
suite::SuiteResult jourdain_run(const std::string& scenario, const std::string& imu, const std::string& tag) {
  suite::SuiteOptions o;
  o.scenario_dir = test::source_path("scenarios/paper");
  o.only = {scenario};
  o.plants = {"jourdain"};
  o.out_dir = (fs::temp_directory_path() / ("moto_lean_remainder_" + tag + std::to_string(::getpid()))).string();
  o.paper_sensors = test::source_path("data/sensors/paper.toml");
  o.imu_sensors = imu;
  o.weights = test::source_path("data/weights/default.toml");
  o.paper_augmentation = test::source_path("data/augmentation/paper_aug.toml");
  o.imu_augmentation = test::source_path(kAug);
  o.imu_aug_weights = test::source_path("data/weights/imu_aug.toml");
  o.settings = {suite::Setting::imu_aug};
  o.figures = false;
  o.jobs = 1;
  suite::SuiteResult r = suite::run_paper_suite(o, nullptr);
  fs::remove_all(o.out_dir);
  return r;
}
}  // namespace

// Why the f_y bias is the remainder's cause, and the sweep's reading (docs/observer.md sec. 11.10): a step of
// the f_y bias (truth 1 m/s^2, the filter starting at 0 with the calibrated prior) leaves, as the
// final-window mean of its error, more than a third of it at every schedule speed 30..130 km/h with the
// weight before rule E (1e-6 (m/s^2)^2/s; 0.36..0.58 measured: a lean of 4.0..4.8 deg per m/s^2 of bias),
// at most e^-3 with sec. 11.10's candidate 2e-2 (m/s^2)^2/s (b_x's requirement, data/weights/imu_aug.toml),
// and more than e^-3 at 130 km/h with the grid's next lower 1e-2 (0.072): 2e-2 is the smallest of the grid.
// That candidate did not pass its ship rule (sec. 11.10); rule E (sec. 11.11) chose 5e-3, the shipped weight:
// it leaves less than a third at every speed (0.042 / 0.054 / 0.082 / 0.109 / 0.164 at 30 / 50 / 80 / 100 /
// 130 km/h) and, being below 1e-2, more than e^-3 at 130 km/h: it does not meet b_x's requirement either.
BOOST_AUTO_TEST_CASE(fy_bias_step_is_left_by_the_weight_before_rule_e_and_less_by_the_shipped_one) {
  const obs::Augmentation shipped = io::load_augmentation(test::source_path(kAug));
  const auto with_weight = [&](double q) {
    obs::Augmentation a = shipped;
    for (obs::DisturbanceSpec& s : a.states)
      if (s.kind == obs::Disturbance::accel_bias_y) s.process_weight = q;
    return a;
  };
  const bridge::RideSensors ride{&imu_set(), imu_set().rate_hz, 1};  // the prior std only: any seed
  const auto left = [&](double kph, const obs::Augmentation& a) {
    const obs::AugmentedDesign d = design(kph, a);
    const bridge::StandstillCalibration c = bridge::standstill_calibration(a, imu_set(), ride);
    std::vector<int> states;
    for (int s : c.states) states.push_back(ix::n + s);
    const int N = static_cast<int>(std::lround(kDuration / d.dt)) + 1;
    const obs::TimeVaryingGains g = obs::time_varying_gains(d, obs::time_varying_prior_with(d, states, c.std), N);
    const int by = state_of(d, obs::Disturbance::accel_bias_y);
    Eigen::VectorXd e0 = Eigen::VectorXd::Zero(d.states());
    e0(by) = -1.0;  // start 0, truth 1 m/s^2
    const Eigen::VectorXd e = obs::time_varying_window_error(d, g, e0, Eigen::VectorXd::Zero(imu_set().size()), {}, kWindow);
    return e(by) / e0(by);
  };
  bool lower_misses = false;
  for (double kph : {30.0, 50.0, 80.0, 100.0, 130.0}) {
    const double l_shipped = left(kph, shipped), l_before = left(kph, with_weight(1e-6));
    const double l_candidate = left(kph, with_weight(2e-2)), l_lower = left(kph, with_weight(1e-2));
    BOOST_TEST_MESSAGE(kph << " km/h: left " << l_shipped << " (shipped), " << l_before << " (1e-6), " << l_candidate << " (2e-2), "
                           << l_lower << " (1e-2)");
    BOOST_TEST(l_before > 1.0 / 3.0);
    BOOST_TEST(std::abs(l_shipped) < 1.0 / 3.0);
    if (kph == 130.0) BOOST_TEST(std::abs(l_shipped) > kRequired);
    BOOST_TEST(std::abs(l_candidate) <= kRequired);
    lower_misses = lower_misses || std::abs(l_lower) > kRequired;
  }
  BOOST_TEST(lower_misses);
}

// On the Jourdain plant (the model itself, straight running at X*) the static errors of a suite run are the
// linear response of the filter's error recursion to what the run feeds it, term by term (header of
// tv_static_response.hpp): the f_y bias (accel_bias_y's truth, the filter starting at 0), the standstill
// calibration's residual b_hat - b on the calibrated gyro states (computed with the run's own seed), and the
// ride's noise (the run's SensorNoise stream, the same seed). The other biases have no first-order share:
// w_y and f_z have no state and their channels' rows of C_a do not reach the lateral states at straight
// running, f_x's state is longitudinal (decoupled on the straight), w_x and w_z are calibrated (their share
// is the residual's). Two runs per speed, with imu.toml and with its f_y bias 0 (the same noise stream):
// their difference is the f_y bias's share alone, the second run the residual's and the noise's.
// Tolerance: what the linear recursion leaves out is second order in the run's excursion (lean ~2e-3 rad,
// relative ~1e-3) and the schedule's interpolation at the estimated speed (within 1e-4 of v*: gains
// differ by about as much), both relative to the run's whole linear response in that state, not to one
// term of it (a term near 0, as 80 km/h's lean rest, is not exact to 1e-3 of itself): 2e-3 (the 1e-3
// estimate, an order of magnitude, times a safety factor 2) of S = |f_y share| + |rest| predicted, plus
// the integrator's rounding in the two runs' window means, 2 x rel_tol 1e-8 of the state's scale (1 rad of
// lean: 1.2e-6 deg; the ~1.5 kN static wheel load the forces sit beside: 3e-5 N). Measured agreement at
// most 1.6e-4 S (50 km/h F_fy rest); a 1 % error of either term fails somewhere (the 50 km/h lean: 1 % of the
// share, 6.2e-4 deg, and of the rest, 3.3e-4 deg, against 2e-3 S = 1.9e-4 deg).
BOOST_AUTO_TEST_CASE(jourdain_straight_errors_are_the_predicted_linear_response) {
  const std::string tmp = (fs::temp_directory_path() / ("moto_lean_remainder_in_" + std::to_string(::getpid()))).string();
  const std::string no_fy = imu_without_fy_bias(tmp);
  const obs::Augmentation a = io::load_augmentation(test::source_path(kAug));
  BOOST_REQUIRE(a.calibration.on());
  const double b_y = imu_set().channels[static_cast<std::size_t>(row_of(obs::Disturbance::accel_bias_y))].bias;  // [m/s^2]
  BOOST_REQUIRE(b_y != 0.0);
  const auto near = [](double measured, double predicted, double scale, double abs_tol) {
    return std::abs(measured - predicted) <= 2e-3 * scale + abs_tol;
  };
  for (int kph : {50, 80, 100}) {
    const std::string scenario = "straight_" + std::to_string(kph) + "kph";
    const suite::SuiteResult with = jourdain_run(scenario, test::source_path("data/sensors/imu.toml"), "with_");
    const suite::SuiteResult without = jourdain_run(scenario, no_fy, "without_");
    BOOST_REQUIRE(with.scenarios.size() == 1u && without.scenarios.size() == 1u);
    const suite::RunSummary& rw = with.scenarios.front().runs.front();
    const suite::RunSummary& ro = without.scenarios.front().runs.front();
    // The prediction: the design at the straight's speed (a schedule point), the run's calibration.
    const obs::AugmentedDesign d = design(kph, a);
    const int n = d.states(), m = imu_set().size();
    const std::uint64_t seed = bridge::run_noise_seed(scenario, "jourdain", bridge::kSuiteNoiseSeed);
    const bridge::StandstillCalibration c = bridge::standstill_calibration(a, imu_set(), {&imu_set(), imu_set().rate_hz, seed});
    std::vector<int> states;
    Eigen::VectorXd resid = Eigen::VectorXd::Zero(n);  // n: b_hat - b on the calibrated states
    for (std::size_t j = 0; j < c.states.size(); ++j) {
      const int s = ix::n + c.states[j];
      states.push_back(s);
      const int row = row_of(a.states[static_cast<std::size_t>(c.states[j])].kind);
      resid(s) = c.mean(static_cast<Eigen::Index>(j)) - imu_set().channels[static_cast<std::size_t>(row)].bias;
    }
    const int N = static_cast<int>(std::lround(kDuration / d.dt)) + 1;
    const obs::TimeVaryingGains g = obs::time_varying_gains(d, obs::time_varying_prior_with(d, states, c.std), N);
    Eigen::VectorXd e_fy = Eigen::VectorXd::Zero(n);
    e_fy(state_of(d, obs::Disturbance::accel_bias_y)) = -b_y;
    const Eigen::VectorXd zero_o = Eigen::VectorXd::Zero(m);
    const Eigen::VectorXd p_fy = obs::time_varying_window_error(d, g, e_fy, zero_o, {}, kWindow);
    bridge::SensorNoise noise(imu_set(), imu_set().rate_hz, seed, true);
    std::vector<Eigen::VectorXd> v;
    for (int k = 0; k < N; ++k) v.push_back(noise.apply(Eigen::VectorXd::Zero(m)) - noise.bias());
    const Eigen::VectorXd p_rest = obs::time_varying_window_error(d, g, resid, zero_o, v, kWindow);
    for (const auto& [state, unit, abs_tol] : {std::tuple<int, double, double>{ix::phi, units::kDeg, 1.2e-6},
                                               {ix::F_fy, 1.0, 3e-5}, {ix::F_ry, 1.0, 3e-5}}) {
      const double share = (rw.metrics[state].static_error - ro.metrics[state].static_error) / unit;
      const double rest = ro.metrics[state].static_error / unit;
      BOOST_TEST_MESSAGE(kph << " km/h state " << state << ": f_y share measured " << share << " predicted " << p_fy(state) / unit
                             << "; rest measured " << rest << " predicted " << p_rest(state) / unit);
      const double scale = (std::abs(p_fy(state)) + std::abs(p_rest(state))) / unit;  // S (above)
      BOOST_TEST(near(share, p_fy(state) / unit, scale, abs_tol));
      BOOST_TEST(near(rest, p_rest(state) / unit, scale, abs_tol));
    }
  }
  fs::remove_all(tmp);
}
