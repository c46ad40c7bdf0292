// RealisticSimulation::measure (reference_sim/src/realistic_simulation.cpp) reuses one scratch
// State per object: the first call builds it with make_state, later calls overwrite it with
// set_state and set_inputs. That is correct only if those write every state variable a
// measurement reads (the mobilizers' q and u, the four relaxed tyre forces Z, the input discrete
// variable): a variable written only in some states, or not at all, would carry the previous
// sample into the next one. The test measures two states that differ in every field (X, pose, u;
// nonzero tyre forces) one after the other on one object, in both orders and with the sensor sets
// alternating, and compares each result with a fresh object's measurement of the same state.
// Equality is exact (==, no tolerance): Simbody computes the measurement from the state variables
// alone, so the same variables give the same operations on the same operands and the same bits;
// any difference is a value left over from an earlier call. Suspension on (the slider and pin
// mobilizers set from the pose) and off (welded), a set with acceleration channels (realized to
// Acceleration: tyre forces and inputs enter) and one without (Velocity only).
#define BOOST_TEST_MODULE realistic_simulation_measure_test
#include <boost/test/data/test_case.hpp>
#include <boost/test/unit_test.hpp>

#include <array>
#include <utility>
#include <vector>

#include <Eigen/Geometry>

#include "moto/estimator/sensors.hpp"
#include "moto/reference_sim/realistic_simulation.hpp"
#include "realistic_test_support.hpp"
#include "sensor_sets.hpp"

namespace ix = moto::ix;
namespace iu = moto::iu;
using moto::Channel;

namespace {

/// Every channel (accelerations included), the offset and rotated mount (the lever-arm and rotation terms non-zero).
moto::SensorSet with_accelerations() { return moto::test::all_channels_offset_mount(); }

/// The rate and copy channels only: measure realizes to Velocity.
moto::SensorSet without_accelerations() {
  moto::SensorSet s = with_accelerations();
  s.name = "no acceleration channels";
  s.channels.clear();
  for (Channel c : {Channel::psi_dot, Channel::phi_dot, Channel::w_x, Channel::w_y, Channel::w_z,
                    Channel::wheel_speed_front, Channel::wheel_speed_rear, Channel::steer_angle})
    s.channels.push_back({c, 0.0, 0.0});
  return s;
}

using Sample = moto::test::PerturbedState;

/// Two samples (V 20 m/s, sign +1; V 25 m/s, sign -1) that differ in every field of X, u and the pose: a moderate
/// lean (0.12 rad) and steer, tyres compressed (heave 4 mm below the settled pose, +-2 mm).
Sample sample(const moto::sim::RealisticSimulation& sim, double V, double sign) {
  return moto::test::perturbed_state(sim.straight_start(V), sign, 0.12, 0.004);
}

}  // namespace

BOOST_DATA_TEST_CASE(a_measurement_does_not_depend_on_the_previous_one, boost::unit_test::data::make({true, false}),
                     suspension) {
  moto::sim::RealisticConfig cfg;
  cfg.suspension = suspension;
  const moto::sim::SimulatorOptions opt;
  auto fresh = [&] { return moto::sim::RealisticSimulation(moto::test::gsxr1000_realistic(), cfg, opt); };
  const std::array<moto::SensorSet, 2> sets = {with_accelerations(), without_accelerations()};
  std::array<Sample, 2> smp;
  {
    auto sim = fresh();
    smp = {sample(sim, 20.0, 1.0), sample(sim, 25.0, -1.0)};
  }
  for (int f = 0; f < ix::n; ++f) BOOST_REQUIRE_NE(smp[0].X[f], smp[1].X[f]);
  for (int f = 0; f < iu::n; ++f) BOOST_REQUIRE_NE(smp[0].u[f], smp[1].u[f]);
  for (int i = 0; i < 2; ++i)
    for (int f = ix::F_fx; f <= ix::F_ry; ++f) BOOST_REQUIRE_NE(smp[i].X[f], 0.0);

  // ref[i][j]: sample i, set j, each on a fresh object (make_state: nothing reused).
  std::array<std::array<Eigen::VectorXd, 2>, 2> ref;
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2; ++j) {
      auto sim = fresh();
      ref[i][j] = sim.measure(smp[i].X, smp[i].u, smp[i].pose, sets[j]);
      BOOST_REQUIRE_EQUAL(ref[i][j].size(), sets[j].size());
    }
  // Not vacuous: the two samples give a different value on every channel of both sets, so a value
  // carried over from the other sample shows.
  for (int j = 0; j < 2; ++j)
    for (int c = 0; c < sets[j].size(); ++c) BOOST_TEST(ref[0][j](c) != ref[1][j](c), sets[j].name << " channel " << c);

  // {sample, set} sequences on one object each: both orders per set, then the sets alternating
  // (an Acceleration-realized state followed by a Velocity-only one and back).
  const std::vector<std::vector<std::pair<int, int>>> sequences = {
      {{0, 0}, {1, 0}, {0, 0}}, {{1, 0}, {0, 0}, {1, 0}}, {{0, 1}, {1, 1}, {0, 1}},
      {{1, 1}, {0, 1}, {1, 1}}, {{0, 0}, {1, 1}, {1, 0}, {0, 1}, {0, 0}}};
  for (std::size_t q = 0; q < sequences.size(); ++q) {
    auto sim = fresh();
    for (std::size_t k = 0; k < sequences[q].size(); ++k) {
      const auto [i, j] = sequences[q][k];
      const Eigen::VectorXd y = sim.measure(smp[i].X, smp[i].u, smp[i].pose, sets[j]);
      BOOST_TEST((y == ref[i][j]), "suspension " << suspension << ", sequence " << q << ", call " << k
                                                 << ": max |y - fresh| " << (y - ref[i][j]).cwiseAbs().maxCoeff());
    }
  }
}
