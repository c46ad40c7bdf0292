// Realistic plant (issue 6), steady turning: roll angle against lateral acceleration follows the
// thick-tyre relation over 0.1..0.8 g within 0.5 deg.
//
// Reference (moment balance about the contact line of a rigid machine with toroidal tyres,
// Cossalter, "Motorcycle Dynamics", ch. 4, steady turning):
//   phi_0 = atan(a_y/g (1 + (J_f/R_f + J_r/R_r)/(m h)))   zero-thickness roll with the gyroscopic
//           moment of the spinning wheels (H psi_dot = (J/R) a_y for rolling wheels);
//   phi = phi_0 + asin(t sin(phi_0)/(h - t))             crown-radius correction: the contacts move
//           by t sin(phi) towards the inside of the turn;
// with h the mass-centre height at upright (settled pose; the formula's h, not the height at lean) and t the crown radius weighted by the static loads (the contact
// line is shared by the two tyres: t = (t_f F_fz + t_r F_rz)/(m g)). a_y is the centripetal
// acceleration of the mass centre, measured.
#define BOOST_TEST_MODULE realistic_turn
#include <boost/test/unit_test.hpp>

#include <cmath>
#include <cstdio>

#include "test_realistic_rider_support.hpp"

namespace ix = moto::ix;
using moto::sim::RealisticPlant;
using moto::sim::RealisticSimulator;

BOOST_AUTO_TEST_CASE(roll_against_lateral_acceleration) {
  const auto& p = moto::test::gsxr1000_realistic();
  const auto& v = p.vehicle;
  RealisticPlant plant(p);
  const auto& L = plant.static_loads();
  const double V = 25.0;  // m/s
  // Mass-centre height at upright on the settled pose (tyres compressed by the static loads).
  const double h = [&] {
    const auto st0 = moto::sim::realistic_straight_start(plant, V);
    return plant.mass_centre(plant.make_state(st0.Z.head<ix::n>(), st0.u, st0.pose))[2];
  }();
  const double gyro = v.front_wheel.body.I_Bcm_B(1, 1) / v.front_wheel.radius + v.rear_wheel.body.I_Bcm_B(1, 1) / v.rear_wheel.radius;
  const double t = (p.front_tyre.crown_radius * L.F_fz + p.rear_tyre.crown_radius * L.F_rz) / (L.m * v.g);
  double worst = 0;
  for (double ay_g : {0.1, 0.2, 0.4, 0.6, 0.7, 0.8}) {
    const double R = V * V / (ay_g * v.g);
    const auto st = moto::sim::realistic_straight_start(plant, V);
    RealisticSimulator sim(plant);
    sim.initialize(st.Z, st.u, st.pose);
    const auto rider = moto::test::turn_rider(V, R, V * 1.0);
    const double T = 1.0 + 0.5 * M_PI * R / V + 4.0;  // entry, a quarter lap, then settle
    auto run = sim.run(T - 1.0, rider);
    BOOST_REQUIRE_MESSAGE(run.status == moto::SimStatus::completed, run.message);
    double sum_phi = 0, sum_phi_ref = 0, sum_ay = 0;
    int n = 0;
    for (int k = 1; k <= 20; ++k) {  // last second, every 50 ms
      run = sim.run(T - 1.0 + 0.05 * k, rider);
      BOOST_REQUIRE_MESSAGE(run.status == moto::SimStatus::completed, run.message);
      const auto& s = sim.state();
            const SimTK::Vec3 aG = plant.mass_centre_acceleration(s);
      const double ay = std::hypot(aG[0], aG[1]);
      const double phi0 = std::atan(ay / v.g * (1.0 + gyro / (L.m * h)));
      sum_phi_ref += phi0 + std::asin(t * std::sin(phi0) / (h - t));
      sum_phi += -plant.get_X(s)[ix::phi];  // left turn: lean left, phi < 0
      sum_ay += ay;
      ++n;
    }
    const double phi = sum_phi / n, phi_ref = sum_phi_ref / n;
    const double err = (phi - phi_ref) * 180 / M_PI;
    worst = std::max(worst, std::abs(err));
    std::printf("a_y %.3f g (R %.1f m): roll %.3f deg, thick-tyre reference %.3f deg (atan(a_y/g) %.3f deg), error %+.3f deg\n",
                sum_ay / n / v.g, R, phi * 180 / M_PI, phi_ref * 180 / M_PI, std::atan(sum_ay / n / v.g) * 180 / M_PI, err);
    BOOST_TEST(std::abs(err) < 0.5);
  }
  std::printf("worst roll error %.3f deg\n", worst);
}
