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
// The matched plant's tyre element does the same (tyre_force_element.cpp): its records' carrier velocity of P and
// wheel speed, and the rigid-body forces on both wheels (gravity, tyre force at P, rolling-resistance moment; the
// matched actuator acts on the wheels through mobility forces only) against the same calls, thin-disc and round tyres.
#define BOOST_TEST_MODULE realistic_plant_lookups_test
#include <boost/test/data/test_case.hpp>
#include <boost/test/unit_test.hpp>

#include <limits>

#include "moto/simbody/plant.hpp"
#include "realistic_test_support.hpp"
#include "vehicles.hpp"

namespace ix = moto::ix;
namespace iu = moto::iu;
using SimTK::MobilizedBody;
using SimTK::SpatialVec;
using SimTK::Vec3;

namespace {

/// The realistic straight start at V [m/s] moved in every field (realistic_test_support.hpp): a lean of 0.35 rad
/// (times sign), tyres compressed by 10 mm (+-2 mm) below the settled pose.
SimTK::State state(const moto::sim::RealisticPlant& plant, double V, double sign) {
  const moto::test::PerturbedState x =
      moto::test::perturbed_state(moto::sim::realistic_straight_start(plant, V), sign, 0.35, 0.01);
  return plant.make_state(x.X, x.u, x.pose);
}

/// A matched-plant state at V [m/s] with every field set by `sign` (+1 or -1), not an equilibrium: lean, steer,
/// sideslip, rates of tenths of rad/s, wheel spins off rolling, relaxed tyre forces of a few hundred N, inputs.
SimTK::State matched_state(const moto::sim::Plant& plant, double V, double sign) {
  moto::State X;  // in X order (psi, phi, delta, v_x, v_y, rates, wheel spins, F_fx, F_rx, F_fy, F_ry)
  X << 0.3 * sign, 0.35 * sign, 0.02 * sign, V, 0.3 * sign, 0.2 * sign, 0.15 * sign, 0.5 * sign,
      V / plant.params().front_wheel.radius + 0.7 * sign, V / plant.params().rear_wheel.radius - 0.9 * sign,
      -150.0 * sign, 300.0 + 100.0 * sign, 400.0 * sign, -250.0 * sign;
  const moto::Input u(5.0 * sign, 100.0 + 40.0 * sign, 30.0 + 10.0 * sign, 20.0 - 8.0 * sign);
  return plant.make_state(X, u, moto::sim::PlantPose{3.0 * sign, -1.5 * sign, 0.4 * sign, -0.6 * sign});
}

Vec3 vec3(const Eigen::Vector3d& v) { return Vec3(v[0], v[1], v[2]); }

bool same(const SpatialVec& a, const SpatialVec& b) { return a[0] == b[0] && a[1] == b[1]; }

/// What the gravity element adds to body b of `matter` (Force::Gravity's arithmetic): m g at the mass centre, g
/// [m/s^2] along -z.
void add_gravity(const SimTK::SimbodyMatterSubsystem& matter, double g, const SimTK::State& s,
                 SimTK::MobilizedBodyIndex b, SimTK::Vector_<SpatialVec>& F) {
  const MobilizedBody& body = matter.getMobilizedBody(b);
  const SimTK::MassProperties& mp = body.getBodyMassProperties(s);
  const Vec3 g_O = g * SimTK::UnitVec3(-SimTK::ZAxis);
  const Vec3 F_G = mp.getMass() * g_O;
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
    for (const SimTK::MobilizedBodyIndex i : {b.rear_body, b.front_wheel, b.rear_wheel}) add_gravity(plant.matter(), plant.params().vehicle.g, s, i, F);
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

// The matched tyre element (tyre_force_element.cpp): thin discs (P = C - R d) and round tyres (the crown branch),
// both with rolling resistance so that the moment term is non-zero.
BOOST_DATA_TEST_CASE(matched_tyre_element_computes_what_the_simbody_calls_compute, boost::unit_test::data::make({0, 1}),
                     round) {
  const moto::VehicleParams& p = round ? moto::test::gsxr1000_round_rolling() : moto::test::gsxr1000_rolling();
  const moto::sim::Plant plant(p);
  const moto::sim::PlantBodies& b = plant.bodies();
  const MobilizedBody* wheels[2] = {&plant.matter().getMobilizedBody(b.front_wheel),
                                    &plant.matter().getMobilizedBody(b.rear_wheel)};
  const MobilizedBody* carriers[2] = {&plant.matter().getMobilizedBody(b.front_assembly),
                                      &plant.matter().getMobilizedBody(b.rear_body)};
  for (const double sign : {1.0, -1.0}) {
    const SimTK::State s = matched_state(plant, 20.0 + 2.5 * sign, sign);
    plant.system().realize(s, SimTK::Stage::Dynamics);
    const std::array<moto::sim::ContactSample, 2> c = plant.contacts(s);
    SimTK::Vector_<SpatialVec> F(plant.matter().getNumBodies(), SpatialVec(Vec3(0), Vec3(0)));
    for (int k = 0; k < 2; ++k) {
      const MobilizedBody& w = *wheels[k];
      const MobilizedBody& carrier = *carriers[k];
      // Not vacuous: loaded, force in both directions, a rolling-resistance moment, wheel spinning, P moving.
      BOOST_REQUIRE_GT(c[k].Fz, 0.0);
      BOOST_REQUIRE_NE(c[k].Fx, 0.0);
      BOOST_REQUIRE_NE(c[k].Fy, 0.0);
      BOOST_REQUIRE_NE(c[k].M_roll, 0.0);
      BOOST_REQUIRE_NE(c[k].Omega, 0.0);
      BOOST_TEST(c[k].Omega == w.getOneU(s, 0), "sign " << sign << ", tyre " << k << ": wheel speed");
      const Vec3 V_c = carrier.findStationVelocityInGround(s, carrier.findStationAtGroundPoint(s, c[k].p_OP_O));
      BOOST_TEST((c[k].V_c_O == V_c), "sign " << sign << ", tyre " << k << ": carrier velocity at P");
      // Rigid-body forces on the wheel in the elements' order: gravity, then the tyre.
      add_gravity(plant.matter(), p.g, s, w.getMobilizedBodyIndex(), F);
      w.applyForceToBodyPoint(s, w.findStationAtGroundPoint(s, c[k].p_OP_O), c[k].F_O, F);
      w.applyBodyTorque(s, c[k].M_roll * c[k].k_w_O, F);
    }
    const SimTK::Vector_<SpatialVec>& sum = plant.system().getRigidBodyForces(s, SimTK::Stage::Dynamics);
    for (const SimTK::MobilizedBodyIndex i : {b.front_wheel, b.rear_wheel})
      BOOST_TEST(same(sum[i], F[i]), "sign " << sign << ", body " << i << ": sum - Simbody calls " << sum[i] - F[i]);
  }
}
