// The realistic plant's force elements and fall check read each body's pose and velocity once per
// evaluation and add their body forces themselves (docs/simbody.md sec. 6: every MobilizedBody
// look-up is a checked cast in Debian's Simbody), instead of calling findStationAtGroundPoint,
// findStationVelocityInGround, getOneU, applyForceToBodyPoint, applyBodyTorque and
// findStationLocationInGround. They must compute what those calls compute, on the same body, to the
// last bit: the trajectories (and so every frozen label of the danger library) are defined by them.
// This test rebuilds each quantity with the Simbody calls at states that differ in every field
// (lean, steer, sideslip, pitch, suspension travel, wheel spins, relaxed tyre forces, inputs) and
// compares exactly (==, no tolerance: the same operations on the same operands give the same
// bits, so any difference is a wrong body, station, axis or a missing term):
//   - the tyre records: axle, carrier velocity of P, wheel speed (contact_frame, contact_slips);
//   - the rigid-body forces the system sums at Stage::Dynamics on both wheels and on the rear body,
//     against gravity (Force::Gravity's arithmetic, which the gravity element keeps), the tyre
//     forces and rolling-resistance moments, and the actuator's drive torque and aerodynamic force
//     added with applyForceToBodyPoint / applyBodyTorque in the force elements' order;
//   - RealisticPlant::roll against get_X's phi, lowest_touch_point against findStationLocationInGround.
// Suspension on (slider and pin mobilizers) and off (welded).
#define BOOST_TEST_MODULE realistic_plant_lookups_test
#include <boost/test/data/test_case.hpp>
#include <boost/test/unit_test.hpp>

#include <limits>

#include "realistic_test_support.hpp"

namespace ix = moto::ix;
namespace iu = moto::iu;
using SimTK::MobilizedBody;
using SimTK::SpatialVec;
using SimTK::Vec3;

namespace {

/// The straight start at V [m/s] moved by `sign` times offsets, distinct per field (a few degrees,
/// centimetres, tenths of rad/s, tyre forces of a few hundred N), tyres compressed.
SimTK::State state(const moto::sim::RealisticPlant& plant, double V, double sign) {
  const moto::sim::RealisticStart st = moto::sim::realistic_straight_start(plant, V);
  moto::State X = st.Z.head<ix::n>();
  moto::Input u = st.u;
  moto::sim::RealisticPose pose = st.pose;
  X[ix::psi] += 0.3 * sign;
  X[ix::phi] += 0.35 * sign;
  X[ix::delta] += 0.02 * sign;
  X[ix::v_y] += 0.3 * sign;
  X[ix::psi_dot] += 0.2 * sign;
  X[ix::phi_dot] += 0.15 * sign;
  X[ix::delta_dot] += 0.5 * sign;
  X[ix::thf_dot] += 0.7 * sign;
  X[ix::thr_dot] -= 0.9 * sign;
  X[ix::F_fx] = -150.0 * sign;
  X[ix::F_rx] = 300.0 + 100.0 * sign;
  X[ix::F_fy] = 400.0 * sign;
  X[ix::F_ry] = -250.0 * sign;
  u[iu::tau] = 5.0 * sign;
  u[iu::tau_D] += 100.0 + 40.0 * sign;
  u[iu::tau_Bf] = 30.0 + 10.0 * sign;
  u[iu::tau_Br] = 20.0 - 8.0 * sign;
  pose.x += 3.0 * sign;
  pose.y -= 1.5 * sign;
  pose.theta_f += 0.4 * sign;
  pose.theta_r -= 0.6 * sign;
  pose.heave_Gro -= 0.01 + 0.002 * sign;
  pose.pitch += 0.003 * sign;
  pose.fork += 0.006 * sign;
  pose.arm -= 0.01 * sign;
  pose.heave_Gro_rate += 0.05 * sign;
  pose.pitch_rate -= 0.04 * sign;
  pose.fork_rate += 0.08 * sign;
  pose.arm_rate -= 0.12 * sign;
  return plant.make_state(X, u, pose);
}

Vec3 vec3(const Eigen::Vector3d& v) { return Vec3(v[0], v[1], v[2]); }

bool same(const SpatialVec& a, const SpatialVec& b) { return a[0] == b[0] && a[1] == b[1]; }

/// What the gravity element adds to body b (Force::Gravity's arithmetic): m g at the mass centre.
void add_gravity(const moto::sim::RealisticPlant& plant, const SimTK::State& s, SimTK::MobilizedBodyIndex b,
                 SimTK::Vector_<SpatialVec>& F) {
  const MobilizedBody& body = plant.matter().getMobilizedBody(b);
  const SimTK::MassProperties& mp = body.getBodyMassProperties(s);
  const Vec3 g = plant.params().vehicle.g * SimTK::UnitVec3(-SimTK::ZAxis);
  const Vec3 F_G = mp.getMass() * g;
  F[b] += SpatialVec((body.getBodyTransform(s).R() * mp.getMassCenter()) % F_G, F_G);
}

}  // namespace

BOOST_DATA_TEST_CASE(force_elements_compute_what_the_simbody_calls_compute, boost::unit_test::data::make({true, false}),
                     suspension) {
  moto::sim::RealisticConfig cfg;
  cfg.suspension = suspension;
  const moto::sim::RealisticPlant plant(moto::test::gsxr1000_realistic(), cfg);
  const moto::sim::RealisticBodies& b = plant.bodies();
  const MobilizedBody& fw = plant.matter().getMobilizedBody(b.front_wheel);
  const MobilizedBody& rw = plant.matter().getMobilizedBody(b.rear_wheel);
  const MobilizedBody& rear = plant.matter().getMobilizedBody(b.rear_body);
  const MobilizedBody* wheels[2] = {&fw, &rw};
  const MobilizedBody* carriers[2] = {&plant.matter().getMobilizedBody(b.lower_fork),
                                      &plant.matter().getMobilizedBody(b.swing_arm)};
  for (const double sign : {1.0, -1.0}) {
    const SimTK::State s = state(plant, 20.0 + 2.5 * sign, sign);
    plant.system().realize(s, SimTK::Stage::Dynamics);
    const std::array<moto::sim::RealisticContact, 2> c = plant.contacts(s);
    const moto::sim::RealisticActuatorSample a = plant.actuators(s);
    // Not vacuous: both tyres loaded and sliding, a rolling-resistance moment, drive torque, drag.
    for (int k = 0; k < 2; ++k) {
      BOOST_REQUIRE_GT(c[k].Fz, 0.0);
      BOOST_REQUIRE_NE(c[k].Fx, 0.0);
      BOOST_REQUIRE_NE(c[k].Fy, 0.0);
      BOOST_REQUIRE_NE(c[k].M_roll, 0.0);
    }
    BOOST_REQUIRE_NE(a.drive_torque, 0.0);
    BOOST_REQUIRE_NE(a.F_drag_O.norm(), 0.0);

    for (int k = 0; k < 2; ++k) {  // the tyre records (contact_frame, contact_slips)
      const MobilizedBody& w = *wheels[k];
      const MobilizedBody& carrier = *carriers[k];
      BOOST_TEST((c[k].k_w_O == Vec3(w.getBodyRotation(s).y())), "sign " << sign << ", tyre " << k << ": axle");
      BOOST_TEST(c[k].Omega == w.getOneU(s, 0), "sign " << sign << ", tyre " << k << ": wheel speed");
      const Vec3 V_c = carrier.findStationVelocityInGround(s, carrier.findStationAtGroundPoint(s, c[k].p_OP_O));
      BOOST_TEST((c[k].V_c_O == V_c), "sign " << sign << ", tyre " << k << ": carrier velocity at P");
    }

    // Rigid-body forces in the elements' order: gravity, tyres, (suspension: mobility forces only), actuator.
    SimTK::Vector_<SpatialVec> F(plant.matter().getNumBodies(), SpatialVec(Vec3(0), Vec3(0)));
    for (const SimTK::MobilizedBodyIndex i : {b.rear_body, b.front_wheel, b.rear_wheel}) add_gravity(plant, s, i, F);
    for (int k = 0; k < 2; ++k) {
      const MobilizedBody& w = *wheels[k];
      w.applyForceToBodyPoint(s, w.findStationAtGroundPoint(s, c[k].p_OP_O), c[k].F_O, F);
      w.applyBodyTorque(s, c[k].M_roll * c[k].k_w_O, F);
    }
    const Vec3 k_r(rw.getBodyRotation(s).y());
    rw.applyBodyTorque(s, a.drive_torque * k_r, F);
    rear.applyBodyTorque(s, -a.drive_torque * k_r, F);
    rear.applyForceToBodyPoint(s, vec3(plant.params().p_GroCp_Gr), a.F_drag_O + a.F_lift_O, F);
    const SimTK::Vector_<SpatialVec>& sum = plant.system().getRigidBodyForces(s, SimTK::Stage::Dynamics);
    for (const SimTK::MobilizedBodyIndex i : {b.rear_body, b.front_wheel, b.rear_wheel})
      BOOST_TEST(same(sum[i], F[i]), "sign " << sign << ", body " << i << ": sum - Simbody calls " << sum[i] - F[i]);

    // The fall check.
    BOOST_TEST(plant.roll(s) == plant.get_X(s)[ix::phi], "sign " << sign);
    std::pair<double, int> lowest{std::numeric_limits<double>::infinity(), -1};
    for (std::size_t i = 0; i < plant.params().touch_points.size(); ++i) {
      const double z =
          rear.findStationLocationInGround(s, vec3(plant.params().touch_points[i].p_GroP_Gr))[2];
      if (z < lowest.first) lowest = {z, static_cast<int>(i)};
    }
    BOOST_REQUIRE_GE(lowest.second, 0);
    BOOST_TEST(plant.lowest_touch_point(s).first == lowest.first, "sign " << sign);
    BOOST_TEST(plant.lowest_touch_point(s).second == lowest.second, "sign " << sign);
  }
}
