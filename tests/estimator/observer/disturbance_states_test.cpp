// Tests of Observer::disturbance_states() (estimator/observer/observer.hpp): the augmented
// Luenberger forms (AugmentedScheduledObserver, AugmentedTimeVaryingObserver) expose their
// disturbance states through the runtime base, the same values as their own accessors, and their
// adaptive process noise (docs/observer.md sec. 11.2) only when the augmentation has one; every
// other form exposes none. The suite's normal-load tap reads the observer through this interface
// only (bridge/suite/src/normal_load_metrics.cpp).
#define BOOST_TEST_MODULE disturbance_states_test
#include <boost/test/unit_test.hpp>

#include <memory>
#include <vector>

#include "moto/estimator/observer/augmented_observer.hpp"
#include "moto/estimator/observer/augmented_tv_observer.hpp"
#include "moto/estimator/units.hpp"
#include "moto/io/augmentation_loader.hpp"
#include "moto/io/sensor_loader.hpp"
#include "moto/io/weights_loader.hpp"
#include "test_paths.hpp"
#include "vehicles.hpp"

using namespace moto;
using namespace moto::obs;

namespace {

/// The imu+aug design at 80 km/h on `aug_file` (the suite's setting: imu set, imu_aug weights).
AugmentedDesign design(const char* aug_file) {
  const VehicleParams& p = test::gsxr1000();
  const SensorSet set = io::load_sensor_set(test::source_path("data/sensors/imu.toml"));
  const Augmentation a = io::load_augmentation(test::source_path(aug_file));
  const DesignWeights w = io::load_weights(test::source_path("data/weights/imu_aug.toml"));
  return design_augmented(p, design_observer(p, ModelConfig{}, set, units::kph_to_mps(80.0), w), a);
}

/// 200 straight-running samples at the design point with a constant offset on every output, so
/// that the disturbance estimates move off zero.
void feed(Observer& o, const AugmentedDesign& d) {
  o.reset(d.base.X_star);
  const Eigen::VectorXd dy = Eigen::VectorXd::Constant(d.base.y_star.size(), 0.05);
  for (int k = 0; k < 200; ++k) o.update(SensorSample{k * d.dt, d.base.u_star, d.base.y_star + dy});
}

}  // namespace

BOOST_AUTO_TEST_CASE(augmented_forms_expose_their_disturbance_states) {
  const AugmentedDesign d = design("data/augmentation/imu_aug.toml");
  AugmentedScheduledObserver sch({d});
  AugmentedTimeVaryingObserver tv({d});
  for (Observer* o : {static_cast<Observer*>(&sch), static_cast<Observer*>(&tv)}) feed(*o, d);
  const Observer& base_sch = sch;
  const Observer& base_tv = tv;
  BOOST_REQUIRE(base_sch.disturbance_states() != nullptr);
  BOOST_REQUIRE(base_tv.disturbance_states() != nullptr);
  // The same object's values, bit for bit (no copy or recomputation behind the interface).
  BOOST_TEST(base_sch.disturbance_states()->disturbances() == sch.disturbances());
  BOOST_TEST(base_tv.disturbance_states()->disturbances() == tv.disturbances());
  BOOST_TEST(sch.disturbances().cwiseAbs().maxCoeff() > 0.0);  // the offset moved them: the check has teeth
  BOOST_TEST(&base_sch.disturbance_states()->augmentation() == &sch.augmentation());
  BOOST_TEST(&base_tv.disturbance_states()->augmentation() == &tv.augmentation());
  // imu_aug.toml has no [adaptation]: no window, s = 1 (sec. 11.2 off).
  BOOST_TEST(base_sch.disturbance_states()->nis_window() == 0);
  BOOST_TEST(base_tv.disturbance_states()->nis_window() == 0);
  BOOST_TEST(base_sch.disturbance_states()->noise_scale() == 1.0);
}

BOOST_AUTO_TEST_CASE(adaptive_noise_is_read_through_the_base) {
  const AugmentedDesign d = design("data/augmentation/imu_aug_adaptive.toml");
  AugmentedTimeVaryingObserver tv({d});
  feed(tv, d);
  const DisturbanceStates* s = static_cast<const Observer&>(tv).disturbance_states();
  BOOST_REQUIRE(s != nullptr);
  BOOST_TEST(s->nis_window() > 0);
  BOOST_TEST(s->nis_window() == tv.nis_window());
  BOOST_TEST(s->noise_scale() == tv.noise_scale());
  BOOST_TEST(s->nis_window_sum() == tv.nis_window_sum());
  BOOST_TEST(s->nis_window_bound() == tv.nis_window_bound());
  BOOST_TEST(s->nis_window_bound() > 0.0);
  BOOST_TEST(s->nis_resets() == tv.nis_resets());
  BOOST_TEST(s->input_resets() == tv.input_resets());
}

BOOST_AUTO_TEST_CASE(other_forms_expose_none) {
  const AugmentedDesign d = design("data/augmentation/imu_aug.toml");
  const LinearObserver linear(d.base);
  const DiscreteObserver<Eigen::Dynamic> discrete(d.base);
  // The single-design augmented form keeps no augmentation (its disturbances are its own accessor's only).
  const AugmentedDiscreteObserver single(d);
  BOOST_TEST(static_cast<const Observer&>(linear).disturbance_states() == nullptr);
  BOOST_TEST(static_cast<const Observer&>(discrete).disturbance_states() == nullptr);
  BOOST_TEST(static_cast<const Observer&>(single).disturbance_states() == nullptr);
}
