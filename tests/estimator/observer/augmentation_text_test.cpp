// Tests of estimator/src/observer/augmentation_text.cpp: obs::describe names exactly the kinds and
// runtime options an augmentation has (the report's and estimate's words, docs/paper_suite.md
// "Input files"), independent of the order of the file's states, each bias named by the channel it
// acts on in the sensor set (disturbance_channel).
#define BOOST_TEST_MODULE augmentation_text_test
#include <boost/test/unit_test.hpp>

#include "moto/estimator/observer/augmentation_text.hpp"

using namespace moto::obs;
using moto::Channel;

namespace {
/// The channels of data/sensors/imu.toml (noise and mount do not enter the text).
moto::SensorSet imu_set() {
  moto::SensorSet s;
  s.name = "imu";
  for (Channel c : {Channel::f_x, Channel::f_y, Channel::f_z, Channel::w_x, Channel::w_y, Channel::w_z,
                    Channel::wheel_speed_front, Channel::wheel_speed_rear})
    s.channels.push_back({c});
  return s;
}
const moto::SensorSet imu = imu_set();
const moto::SensorSet paper = moto::paper_sensor_set();
Augmentation of(std::initializer_list<Disturbance> kinds, double prior_std = 0.0) {
  Augmentation a;
  for (Disturbance k : kinds) a.states.push_back({k, 0.0, 1.0, prior_std});
  return a;
}
}  // namespace

BOOST_AUTO_TEST_CASE(kinds_listed_in_fixed_order) {
  using D = Disturbance;
  // data/augmentation/imu_aug.toml's six kinds, in the file's order and reversed: the same text.
  const std::string expect = "front and rear resistances, the w_x, w_z, f_y biases and the longitudinal "
                             "specific-force offset, f_x bias plus g times a static pitch";
  BOOST_TEST(describe(of({D::resistance_front, D::resistance_rear, D::gyro_bias_x, D::gyro_bias_z, D::accel_bias_y,
                          D::accel_bias_x}), imu).states == expect);
  BOOST_TEST(describe(of({D::accel_bias_x, D::accel_bias_y, D::gyro_bias_z, D::gyro_bias_x, D::resistance_rear,
                          D::resistance_front}), imu).states == expect);
  BOOST_TEST(describe(of({D::resistance_total}), imu).states == "a total resistance state");
  Augmentation prior = of({D::resistance_total, D::gyro_bias_z});  // the rolling-resistance prior (docs/observer.md sec. 11.7)
  prior.resistance_prior = {true, 0.015, 0.01, 0.02};
  BOOST_TEST(describe(prior, paper).states ==
             "a total resistance state about a rolling-resistance prior f_r0 = 0.015, range 0.01..0.02 and the psi_dot bias");
  BOOST_TEST(describe(of({D::resistance_rear, D::gyro_bias_y}), imu).states == "a rear resistance and the w_y bias");
  BOOST_TEST(describe(of({D::accel_bias_z, D::wheel_scale_front}), imu).states == "the f_z bias and a front wheel-speed scale factor");
  BOOST_TEST(describe(of({D::wheel_scale_rear, D::wheel_scale_front}), imu).states == "front and rear wheel-speed scale factors");
  BOOST_TEST(describe(Augmentation{}, imu).states == "");
}

BOOST_AUTO_TEST_CASE(runtime_follows_prior_and_adaptation) {
  using D = Disturbance;
  BOOST_TEST(describe(of({D::resistance_total}), imu).runtime == "");  // no prior_std: the steady gain, nothing said
  Augmentation a = of({D::resistance_total}, 30.0);
  const std::string tv = ", time-varying gain (Riccati recursion from the augmentation's prior_std, docs/observer.md sec. 11.1)";
  BOOST_TEST(describe(a, imu).runtime == tv);
  a.adaptation.floor = 1e-6;
  BOOST_TEST(describe(a, imu).runtime == tv + ", adaptive process noise (NIS window, docs/observer.md sec. 11.2)");
  a.adaptation.input_threshold = 2.0;
  BOOST_TEST(describe(a, imu).runtime ==
             tv + ", adaptive process noise (NIS window, docs/observer.md sec. 11.2), steering-torque trigger (sec. 11.3)");
  a.adaptation.alarm_fall_time = 1.0;  // the fall after an alarm (sec. 11.6) is named too
  BOOST_TEST(describe(a, imu).runtime == tv + ", adaptive process noise (NIS window, docs/observer.md sec. 11.2), steering-torque "
                                              "trigger (sec. 11.3), a slower fall after the first NIS alarm (sec. 11.6)");
  a.adaptation.input_threshold = 0.0;
  BOOST_TEST(describe(a, imu).runtime ==
             tv + ", adaptive process noise (NIS window, docs/observer.md sec. 11.2), a slower fall after the first NIS alarm (sec. 11.6)");
  // The standstill gyro calibration (sec. 11.9) is named after the rest, with its time.
  Augmentation c = of({D::gyro_bias_z}, 0.01);
  c.calibration.standstill_s = 10.0;
  BOOST_TEST(describe(c, imu).runtime == tv + ", gyro biases from a 10 s standstill calibration before the ride (sec. 11.9)");
}

BOOST_AUTO_TEST_CASE(paper_set_names_its_own_channels) {
  using D = Disturbance;
  // On the paper set gyro_bias_x acts on phi_dot, gyro_bias_z on psi_dot, accel_bias_x on v_x_dot,
  // accel_bias_y on v_y_dot (docs/observer.md sec. 11); v_x_dot has no gravity term, so no static pitch.
  const std::string t = describe(of({D::accel_bias_x, D::resistance_total, D::gyro_bias_x}), paper).states;
  BOOST_TEST(t == "a total resistance state and the phi_dot, v_x_dot biases");
  for (const char* imu_word : {"w_x", "f_x", "static pitch", "specific-force"}) BOOST_TEST(t.find(imu_word) == std::string::npos);
  BOOST_TEST(describe(of({D::gyro_bias_z, D::accel_bias_y, D::accel_bias_x, D::gyro_bias_x}), paper).states ==
             "the phi_dot, psi_dot, v_x_dot, v_y_dot biases");
  BOOST_TEST(describe(of({D::resistance_total, D::gyro_bias_z}), paper).states == "a total resistance state and the psi_dot bias");
  // The same accel_bias_x on the IMU set is the f_x offset with the static pitch.
  BOOST_TEST(describe(of({D::accel_bias_x}), imu).states ==
             "the longitudinal specific-force offset, f_x bias plus g times a static pitch");
}

BOOST_AUTO_TEST_CASE(unused_text_names_what_a_runtime_drops) {
  using D = Disturbance;
  BOOST_TEST(unused_text(of({D::resistance_total}), "steady gain") == "");  // nothing to drop
  Augmentation a = of({D::resistance_total}, 30.0);
  BOOST_TEST(unused_text(a, "steady gain") == "; prior_std not used (steady gain)");
  a.adaptation.floor = 1e-6;
  BOOST_TEST(unused_text(a, "continuous form") == "; prior_std and adaptation not used (continuous form)");
}
