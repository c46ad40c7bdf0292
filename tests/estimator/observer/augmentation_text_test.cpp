// Tests of estimator/src/observer/augmentation_text.cpp: obs::describe names exactly the kinds and
// runtime options an augmentation has (the report's and estimate's words, docs/paper_suite.md
// "Input files"), independent of the order of the file's states.
#define BOOST_TEST_MODULE augmentation_text_test
#include <boost/test/unit_test.hpp>

#include "moto/estimator/observer/augmentation_text.hpp"

using namespace moto::obs;

namespace {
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
                          D::accel_bias_x})).states == expect);
  BOOST_TEST(describe(of({D::accel_bias_x, D::accel_bias_y, D::gyro_bias_z, D::gyro_bias_x, D::resistance_rear,
                          D::resistance_front})).states == expect);
  BOOST_TEST(describe(of({D::resistance_total})).states == "a total resistance state");
  BOOST_TEST(describe(of({D::resistance_rear, D::gyro_bias_y})).states == "a rear resistance and the w_y bias");
  BOOST_TEST(describe(of({D::accel_bias_z, D::wheel_scale_front})).states == "the f_z bias and a front wheel-speed scale factor");
  BOOST_TEST(describe(of({D::wheel_scale_rear, D::wheel_scale_front})).states == "front and rear wheel-speed scale factors");
  BOOST_TEST(describe(Augmentation{}).states == "");
}

BOOST_AUTO_TEST_CASE(runtime_follows_prior_and_adaptation) {
  using D = Disturbance;
  BOOST_TEST(describe(of({D::resistance_total})).runtime == "");  // no prior_std: the steady gain, nothing said
  Augmentation a = of({D::resistance_total}, 30.0);
  const std::string tv = ", time-varying gain (Riccati recursion from the prior_std of the augmentation file, docs/observer.md sec. 11.1)";
  BOOST_TEST(describe(a).runtime == tv);
  a.adaptation.floor = 1e-6;
  BOOST_TEST(describe(a).runtime == tv + ", adaptive process noise (NIS window, docs/observer.md sec. 11.2)");
  a.adaptation.input_threshold = 2.0;
  BOOST_TEST(describe(a).runtime ==
             tv + ", adaptive process noise (NIS window, docs/observer.md sec. 11.2), steering-torque trigger (sec. 11.3)");
}
