// The arithmetic of rule E's expected error (docs/observer.md sec. 11.11, `moto_lean_remainder OUT
// expected`): how a draw's biases enter the linear prediction (tools/lean_remainder/bias_inputs.hpp) and
// the root mean square over the draws, against a hand-computed case and against the prediction's closed
// form for a pure f_y bias (the recursion is linear: a draw's error is its bias times the unit response).
#define BOOST_TEST_MODULE lean_expected_test
#include <boost/test/unit_test.hpp>

#include <cmath>
#include <string>
#include <vector>

#include "../../tools/lean_remainder/bias_inputs.hpp"
#include "moto/estimator/observer/augmented_tv_observer.hpp"
#include "moto/estimator/observer/design.hpp"
#include "moto/estimator/observer/tv_static_response.hpp"
#include "moto/estimator/units.hpp"
#include "moto/io/augmentation_loader.hpp"
#include "moto/io/sensor_loader.hpp"
#include "moto/io/vehicle_loader.hpp"
#include "moto/io/weights_loader.hpp"
#include "test_paths.hpp"

using namespace moto;

namespace {
obs::AugmentedDesign design_80() {
  const VehicleParams p = io::load_vehicle(test::source_path("data/vehicles/gsxr1000.toml"));
  const SensorSet set = io::load_sensor_set(test::source_path("data/sensors/imu.toml"));
  const obs::DesignWeights w = io::load_weights(test::source_path("data/weights/imu_aug.toml"));
  const obs::Augmentation a = io::load_augmentation(test::source_path("data/augmentation/imu_aug.toml"));
  return obs::design_augmented(p, obs::design_observer(p, ModelConfig{}, set, units::kph_to_mps(80.0), w), a);
}
}  // namespace

BOOST_AUTO_TEST_CASE(rms_over_draws_against_a_hand_computed_case) {
  // Two draws: lean 3, -4 deg -> sqrt((9 + 16) / 2) = sqrt(12.5); F_fy 1, 1 N -> 1; F_ry -2, 2 N -> 2.
  const Eigen::Vector3d r = tools::rms_over_draws({Eigen::Vector3d(3.0, 1.0, -2.0), Eigen::Vector3d(-4.0, 1.0, 2.0)});
  // Tolerance: a sum of two squares, a division and a square root, each rounded once (<= 4 ulp).
  BOOST_TEST(std::abs(r(0) - std::sqrt(12.5)) <= 4e-16 * std::sqrt(12.5));
  BOOST_TEST(std::abs(r(1) - 1.0) <= 4e-16);
  BOOST_TEST(std::abs(r(2) - 2.0) <= 4e-16);
  BOOST_CHECK_THROW(tools::rms_over_draws({}), std::invalid_argument);
}

BOOST_AUTO_TEST_CASE(bias_inputs_enter_as_state_error_offset_or_calibrated) {
  const obs::AugmentedDesign d = design_80();
  const int n = d.states(), m = static_cast<int>(d.model.C.rows());
  const int by = tools::bias_state(d, "f_y"), wx = tools::bias_state(d, "w_x");
  BOOST_REQUIRE(by >= 0);
  BOOST_REQUIRE(wx >= 0);
  BOOST_REQUIRE(tools::bias_state(d, "w_y") < 0);  // imu_aug.toml: no w_y state, an output offset
  std::vector<bool> calibrated(static_cast<std::size_t>(n), false);
  calibrated[static_cast<std::size_t>(wx)] = true;
  Eigen::VectorXd e0 = Eigen::VectorXd::Zero(n), o = Eigen::VectorXd::Zero(m);
  // A state's start 0 minus its truth: exactly -b (no arithmetic but the sign).
  BOOST_TEST(!tools::add_bias_input(d, "f_y", 0.02, calibrated, e0, o));
  BOOST_TEST(e0(by) == -0.02);
  // A calibrated state: its share is the residual, added by the caller; nothing here.
  BOOST_TEST(tools::add_bias_input(d, "w_x", 0.002, calibrated, e0, o));
  BOOST_TEST(e0(wx) == 0.0);
  // No state: the output offset b on its channel's row.
  BOOST_TEST(!tools::add_bias_input(d, "w_y", -0.001, calibrated, e0, o));
  BOOST_TEST(o(tools::channel_row(d, "w_y")) == -0.001);
  BOOST_TEST(o.cwiseAbs().sum() == 0.001);
  BOOST_TEST(e0.cwiseAbs().sum() == 0.02);
}

BOOST_AUTO_TEST_CASE(expected_error_of_pure_fy_bias_draws_is_the_unit_response_times_their_rms) {
  const obs::AugmentedDesign d = design_80();
  const int n = d.states(), m = static_cast<int>(d.model.C.rows());
  const int N = 3001;            // 15 s at 200 Hz, scenarios/paper's straights
  constexpr double kWindow = 3.0;  // [s] their final window
  const obs::TimeVaryingGains g = obs::time_varying_gains(d, obs::time_varying_prior(d), N);
  const int by = tools::bias_state(d, "f_y");
  // The closed form: the window error of a unit f_y bias (truth 1 m/s^2, start 0).
  Eigen::VectorXd unit0 = Eigen::VectorXd::Zero(n);
  unit0(by) = -1.0;
  const Eigen::VectorXd r = obs::time_varying_window_error(d, g, unit0, Eigen::VectorXd::Zero(m), {}, kWindow);
  const Eigen::Vector3d r3(r(ix::phi) / units::kDeg, r(ix::F_fy), r(ix::F_ry));
  // The response is not ~0, so the relative checks below are not of zeros: measured 0.98 deg per m/s^2 at
  // 80 km/h with the shipped weight 5e-3 (sec. 11.11; 4.4 with the weight before, 1e-6, sec. 11.10);
  // required above a tenth of that, still ~1e9 times the recursion's rounding.
  BOOST_TEST_MESSAGE("lean per m/s^2 of f_y bias at 80 km/h: " << r3(0) << " deg, F_fy " << r3(1) << " N, F_ry " << r3(2) << " N");
  BOOST_REQUIRE(std::abs(r3(0)) > 0.1);
  const std::vector<double> b{-0.015, 0.03, 0.004, -0.021};  // [m/s^2] f_y biases, the others 0
  std::vector<Eigen::Vector3d> x;
  double s2 = 0.0;
  for (double bi : b) {
    std::vector<double> bias{0.0, bi, 0.0, 0.0, 0.0, 0.0};  // imu.toml's order
    Eigen::VectorXd e0 = Eigen::VectorXd::Zero(n), o = Eigen::VectorXd::Zero(m);
    for (int i = 0; i < 6; ++i) tools::add_bias_input(d, tools::kBiasNames[i], bias[static_cast<std::size_t>(i)], {}, e0, o);
    const Eigen::VectorXd e = obs::time_varying_window_error(d, g, e0, o, {}, kWindow);
    const Eigen::Vector3d e3(e(ix::phi) / units::kDeg, e(ix::F_fy), e(ix::F_ry));
    // Per draw, linearity: e = b r. Tolerance: the recursion's rounding, ~3000 steps of ~20-term products
    // at 1.1e-16 each, 7e-12 relative, times a safety factor ~15: 1e-10 of the response.
    for (int q = 0; q < 3; ++q) BOOST_TEST(std::abs(e3(q) - bi * r3(q)) <= 1e-10 * std::abs(bi * r3(q)));
    x.push_back(e3);
    s2 += bi * bi;
  }
  const Eigen::Vector3d rms = tools::rms_over_draws(x);
  const double b_rms = std::sqrt(s2 / static_cast<double>(b.size()));
  for (int q = 0; q < 3; ++q) BOOST_TEST(std::abs(rms(q) - b_rms * std::abs(r3(q))) <= 1e-10 * b_rms * std::abs(r3(q)));
}
