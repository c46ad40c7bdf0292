// Geometry of the Simbody plant read back from Simbody body positions (docs/model.md sec. 1, 7, Table 0, Table 1).
#define BOOST_TEST_MODULE plant_geometry_test
#include <boost/test/unit_test.hpp>

#include <cmath>

#include "check_close.hpp"
#include "moto/estimator/jourdain.hpp"
#include "moto/simbody/plant.hpp"
#include "vehicles.hpp"

using moto::test::Tol;
namespace ix = moto::ix;

namespace {

struct Fixture {
  moto::VehicleParams p = moto::test::gsxr1000();
  moto::sim::Plant plant{p};

  SimTK::State at(double phi, double delta, double psi = 0.0) const {
    moto::State X = moto::State::Zero();
    X[ix::psi] = psi;
    X[ix::phi] = phi;
    X[ix::delta] = delta;
    SimTK::State s = plant.make_state(X);
    plant.system().realize(s, SimTK::Stage::Position);
    return s;
  }
  const SimTK::MobilizedBody& body(SimTK::MobilizedBodyIndex i) const { return plant.matter().getMobilizedBody(i); }
  SimTK::Vec3 com(SimTK::MobilizedBodyIndex i, const SimTK::State& s) const {
    return body(i).findStationLocationInGround(s, body(i).getBodyMassCenterStation(s));
  }
};

}  // namespace

BOOST_FIXTURE_TEST_SUITE(geometry, Fixture)

// docs/model.md sec. 1: front wheel centre at delta = 0 is (l_f, 0, R_f) to 1e-3 m with Table 1 data (Table 1
// rounds a, c, s to 0.1 mm, so the composed position agrees only to ~0.1 mm: 1e-3 m is the bound of docs/model.md sec. 16).
BOOST_AUTO_TEST_CASE(front_wheel_centre_upright) {
  const SimTK::State s = at(0, 0);
  const SimTK::Vec3 C = body(plant.bodies().front_wheel).getBodyOriginLocation(s);
  MOTO_CHECK_CLOSE(C[0], p.l_f, (Tol{0, 1e-3}), "front wheel centre x");
  MOTO_CHECK_CLOSE(C[1], 0.0, (Tol{0, 1e-15}), "front wheel centre y");
  MOTO_CHECK_CLOSE(C[2], p.front_wheel.radius, (Tol{0, 1e-3}), "front wheel centre z");
  // Rear wheel centre (exact Table 0 data): (-l_r, 0, R_r); round-off of a few flops on 1 m.
  const SimTK::Vec3 Cr = body(plant.bodies().rear_wheel).getBodyOriginLocation(s);
  MOTO_CHECK_CLOSE(Cr[0], -p.l_r, (Tol{0, 1e-15}), "rear wheel centre x");
  MOTO_CHECK_CLOSE(Cr[2], p.rear_wheel.radius, (Tol{0, 1e-15}), "rear wheel centre z");
}

// docs/model.md sec. 1: the steering axis meets the ground 0.0965 m ahead of the front contact (trail).
BOOST_AUTO_TEST_CASE(trail) {
  const SimTK::State s = at(0, 0);
  const SimTK::MobilizedBody& front = body(plant.bodies().front_assembly);
  // Steering axis = z of the front-assembly frame (Pin axis), through its origin.
  const SimTK::Vec3 A = front.getBodyOriginLocation(s);
  const SimTK::Vec3 k = SimTK::Vec3(front.getBodyRotation(s).z());
  const double lambda = -A[2] / k[2];
  const double x_axis_ground = A[0] + lambda * k[0];
  const double x_contact = plant.contacts(s)[0].p_OP_O[0];
  // Table 1 gives 4 significant digits: the trail is quoted to 0.1 mm.
  MOTO_CHECK_CLOSE(x_axis_ground - x_contact, 0.0965, (Tol{0, 1e-4}), "trail [m]");
  // Rake: the axis leans back by eps.
  MOTO_CHECK_CLOSE(std::atan2(-k[0], k[2]), p.eps, (Tol{0, 1e-15}), "rake [rad]");
}

// docs/model.md sec. 1: positive phi leans the machine to its right (CoM moves to -y).
BOOST_AUTO_TEST_CASE(roll_sign) {
  const SimTK::State s = at(0.2, 0);
  const SimTK::Vec3 G = plant.matter().calcSystemMassCenterLocationInGround(s);
  BOOST_TEST(G[1] < -0.05);
  MOTO_CHECK_CLOSE(com(plant.bodies().rear_body, s)[1], -p.h * std::sin(0.2), (Tol{0, 1e-15}), "G_r y");
  MOTO_CHECK_CLOSE(com(plant.bodies().rear_body, s)[2], p.h * std::cos(0.2), (Tol{0, 1e-15}), "G_r z");
}

// docs/model.md sec. 1: positive delta turns the front wheel to the left (+y): its heading t gets a +y part.
BOOST_AUTO_TEST_CASE(steer_sign) {
  const SimTK::State s = at(0, 0.2);
  const moto::sim::ContactSample c = plant.contacts(s)[0];
  BOOST_TEST(c.t_O[1] > 0.1);
  // The front wheel's axle rotates towards -x when steering left.
  BOOST_TEST(c.k_w_O[0] < -0.1);
}

// Heading: positive psi turns x_V towards +y; geometry rotates rigidly with psi.
BOOST_AUTO_TEST_CASE(yaw_rotates_rigidly) {
  const double psi = 0.7;
  const SimTK::State s0 = at(0.3, -0.1, 0.0), s1 = at(0.3, -0.1, psi);
  const SimTK::Vec3 a = body(plant.bodies().front_wheel).getBodyOriginLocation(s0);
  const SimTK::Vec3 b = body(plant.bodies().front_wheel).getBodyOriginLocation(s1);
  MOTO_CHECK_CLOSE(b[0], std::cos(psi) * a[0] - std::sin(psi) * a[1], (Tol{0, 1e-15}), "rotated x");
  MOTO_CHECK_CLOSE(b[1], std::sin(psi) * a[0] + std::cos(psi) * a[1], (Tol{0, 1e-15}), "rotated y");
  MOTO_CHECK_CLOSE(b[2], a[2], (Tol{0, 1e-15}), "z unchanged");
}

// Total mass 303.0 kg and the static loads of docs/model.md sec. 7 (Table 1 values, quoted to 0.1 N / 0.1 mm).
BOOST_AUTO_TEST_CASE(mass_and_static_loads) {
  const SimTK::State s = at(0, 0);
  MOTO_CHECK_CLOSE(plant.matter().calcSystemMass(s), 303.0, (Tol{0, 1e-12}), "total mass [kg]");
  const moto::sim::PlantStaticLoads& L = plant.static_loads();
  MOTO_CHECK_CLOSE(L.m, p.total_mass(), (Tol{1e-15, 0}), "m");
  MOTO_CHECK_CLOSE(L.l_m, 0.0457, (Tol{0, 5e-5}), "l_m [m]");
  MOTO_CHECK_CLOSE(L.F_fz, 1494.3, (Tol{0, 0.05}), "F_fz [N]");
  MOTO_CHECK_CLOSE(L.F_rz, 1478.1, (Tol{0, 0.05}), "F_rz [N]");
  MOTO_CHECK_CLOSE(L.F_fz + L.F_rz, L.m * p.g, (Tol{1e-15, 0}), "loads carry the weight");
  // Same numbers as the Jourdain side's eq. (10) (independent computation from Table 0).
  const moto::StaticLoads J = moto::static_loads(p);
  MOTO_CHECK_CLOSE(L.l_m, J.l_m, (Tol{0, 1e-14}), "l_m vs moto::static_loads");
  MOTO_CHECK_CLOSE(L.F_fz, J.F_fz, (Tol{1e-13, 0}), "F_fz vs moto::static_loads");
  MOTO_CHECK_CLOSE(L.F_rz, J.F_rz, (Tol{1e-13, 0}), "F_rz vs moto::static_loads");
}

// Upright contact points lie below the wheel centres on the ground; gamma = -phi at the rear (docs/model.md sec. 8.3).
BOOST_AUTO_TEST_CASE(contact_points_and_camber) {
  const SimTK::State s = at(0.3, 0.0);
  const auto c = plant.contacts(s);
  MOTO_CHECK_CLOSE(c[1].p_OP_O[2], 0.0, (Tol{0, 1e-15}), "rear contact on the ground");
  // Table 1 rounds a, c, s, eps: the front wheel centre sits at (a + c) sin eps - s cos eps
  // = 0.281960 m instead of R_f = 0.282 m, so the front contact is 40 um below the ground at
  // upright (the model has no pitch freedom to close the loop). Both models share this.
  const double zc0 = (p.a + p.c) * std::sin(p.eps) - p.s * std::cos(p.eps);
  const double P0z = plant.contacts(at(0, 0))[0].p_OP_O[2];
  MOTO_CHECK_CLOSE(P0z, zc0 - p.front_wheel.radius, (Tol{0, 1e-15}), "front contact height at upright");
  BOOST_TEST(std::abs(P0z) < 1e-4);
  BOOST_TEST(std::abs(c[0].p_OP_O[2]) < 1e-4);
  MOTO_CHECK_CLOSE(c[1].gamma, -0.3, (Tol{0, 1e-15}), "rear camber");
  // Thin disc rolled about x_V at ground level: centre C = R1(phi)[-l_r, 0, R_r], axle
  // k = (0, cos phi, sin phi), d = unit(z - (z.k)k) = (0, -sin phi, cos phi), so P = C - R_r d
  // = (-l_r, 0, 0): the rear contact stays on the roll axis.
  MOTO_CHECK_CLOSE(c[1].p_OP_O[0], -p.l_r, (Tol{0, 1e-15}), "rear contact x");
  MOTO_CHECK_CLOSE(c[1].p_OP_O[1], 0.0, (Tol{0, 1e-15}), "rear contact y");
}

BOOST_AUTO_TEST_SUITE_END()
