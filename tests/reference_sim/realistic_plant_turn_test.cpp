// Realistic plant, steady turning: roll angle against lateral acceleration follows the thick-tyre
// relation over 0.1..0.8 g, to within the terms that relation neglects.
//
// Reference (moment balance about the contact line of a rigid machine with toroidal tyres,
// Cossalter, "Motorcycle Dynamics", ch. 4, steady turning):
//   phi_0 = atan(a_y/g (1 + (J_f/R_f + J_r/R_r)/(m h)))   zero-thickness roll with the gyroscopic
//           moment of the spinning wheels (H psi_dot = (J/R) a_y for rolling wheels);
//   phi = phi_0 + asin(t sin(phi_0)/(h - t))             crown-radius correction: the contacts move
//           by t sin(phi) towards the inside of the turn;
// with h the mass-centre height at upright (settled pose; the formula's h, not the height at
// lean) and t the crown radius weighted by the static loads (the contact line is shared by the
// two tyres: t = (t_f F_fz + t_r F_rz)/(m g)). a_y is the centripetal acceleration of the mass
// centre, measured.
//
// Bound. The relation is that of a rigid machine with rigid tyres in still air. The plant differs
// by terms of first order in small quantities, each evaluated below from the data and the run
// (angles, + = the plant leans more than the relation):
//   (a) tyre deflection pen = F_z/k (load-weighted, ~8.6 mm): the crown centres sit t - pen above
//       the road and h - t + pen below G, so the correction is asin((t-pen) sin phi_0/(h-t+pen))
//       (< 0, ~ -0.8 deg at 0.8 g);
//   (b) aerodynamic lift L = 0.5 rho C_L A V^2 at the centre of pressure z_cp: it lowers the
//       gravity moment by eps_L = L (z_cp - t)/(m g (h - t)), d phi = eps_L sin phi cos phi (> 0);
//   (c) suspension compression by the in-plane load factor 1/cos(atan(a_y/g)): the springs
//       compress by (n - 1) F_static/k, the mass centre drops by dh, and the crown correction
//       grows by t sin phi_0 dh/(h - t)^2 (> 0);
//   (d) gyroscopic term with the rolling radii R - r_c (1 - cos phi) - pen instead of R (> 0);
//   (e) steering: the front contact moves sideways by trail * delta, which moves the contact line
//       at the mass centre by (F_fz/(m g)) trail delta, d phi = that/(h - t) (sign not assumed).
// The test bounds |phi - phi_ref| by |a| + |b| + |c| + |d| + |e| plus the second-order remainder:
// the rear body's centrifugal inertia moment (I_zz - I_yy) psi_dot^2 sin phi cos phi, < 0.02 deg
// here (15 kg m^2, psi_dot <= 0.32 rad/s, against m g h ~ 1.6 kN m), and the window's transients:
// 0.05 deg in all (the rider has settled for 4 s; the 1 s mean is over 20 samples).
#define BOOST_TEST_MODULE realistic_plant_turn_test
#include <boost/test/unit_test.hpp>

#include <cmath>

#include "moto/estimator/kinematics.hpp"  // upright_geometry (trail)
#include "realistic_rider_test_support.hpp"

namespace ix = moto::ix;
using moto::sim::RealisticPlant;
using moto::sim::RealisticSimulator;
using moto::units::kDeg;

BOOST_AUTO_TEST_CASE(roll_against_lateral_acceleration) {
  const auto& p = moto::test::gsxr1000_realistic();
  const auto& v = p.vehicle;
  RealisticPlant plant(p);
  const auto& L = plant.static_loads();
  const auto& geo = plant.suspension_geometry();
  const double V = 25.0;  // m/s
  const double mg = L.m * v.g;  // [N]
  // Mass-centre height at upright on the settled pose (tyres compressed by the static loads).
  const double h = [&] {
    const auto st0 = moto::sim::realistic_straight_start(plant, V);
    return plant.mass_centre(plant.make_state(st0.Z.head<ix::n>(), st0.u, st0.pose))[2];
  }();
  const double J_f = v.front_wheel.body.I_Bcm_B(1, 1), J_r = v.rear_wheel.body.I_Bcm_B(1, 1);  // [kg m^2]
  const double gyro = J_f / v.front_wheel.radius + J_r / v.rear_wheel.radius;  // [kg m]
  const double t = (p.front_tyre.crown_radius * L.F_fz + p.rear_tyre.crown_radius * L.F_rz) / mg;
  // (a) static deflections [m] and their load-weighted mean.
  const double pen_f = L.F_fz / p.front_tyre.radial_stiffness, pen_r = L.F_rz / p.rear_tyre.radial_stiffness;
  const double pen = (pen_f * L.F_fz + pen_r * L.F_rz) / mg;
  // (c) spring compression per unit of extra load factor, at the mass centre [m]: fork along the
  // steering axis (vertical part cos eps), swing arm at the wheel, weighted by the static loads.
  const double dh_per_n = (L.F_fz * geo.fork_static_force / p.fork.stiffness * std::cos(v.eps) +
                           L.F_rz * geo.arm_static_force / p.swing_arm.stiffness) / mg;
  const double trail = moto::upright_geometry(v).trail;  // [m]
  const double second_order = 0.05 * kDeg;                // [rad] remainder, file comment
  double worst_margin = 1e9;
  for (double ay_g : {0.1, 0.2, 0.4, 0.6, 0.7, 0.8}) {
    const double R = V * V / (ay_g * v.g);
    const auto st = moto::sim::realistic_straight_start(plant, V);
    RealisticSimulator sim(plant);
    sim.initialize(st.Z, st.u, st.pose);
    const auto rider = moto::test::turn_rider(V, R, V * 1.0);
    const double T = 1.0 + 0.5 * M_PI * R / V + 4.0;  // entry, a quarter lap, then settle
    auto run = sim.run(T - 1.0, rider);
    BOOST_REQUIRE_MESSAGE(run.status == moto::SimStatus::completed, run.message);
    double sum_phi = 0, sum_phi_ref = 0, sum_ay = 0, sum_bound = 0;
    double sum_a = 0, sum_b = 0, sum_c = 0, sum_d = 0, sum_e = 0;
    int n = 0;
    for (int k = 1; k <= 20; ++k) {  // last second, every 50 ms
      run = sim.run(T - 1.0 + 0.05 * k, rider);
      BOOST_REQUIRE_MESSAGE(run.status == moto::SimStatus::completed, run.message);
      const auto& s = sim.state();
      const SimTK::Vec3 aG = plant.mass_centre_acceleration(s);
      const moto::State X = plant.get_X(s);
      const double ay = std::hypot(aG[0], aG[1]);
      const double phi = -X[ix::phi];  // left turn: lean left, phi < 0
      const double phi0 = std::atan(ay / v.g * (1.0 + gyro / (L.m * h)));
      const double crown = std::asin(t * std::sin(phi0) / (h - t));
      const double da = std::asin((t - pen) * std::sin(phi0) / (h - t + pen)) - crown;
      const double z_cp = plant.get_pose(s).heave_Gro + p.p_GroCp_Gr[2];  // [m] upright height of the centre of pressure
      const double eps_L = plant.actuators(s).F_lift_O[2] * (z_cp - t) / (mg * (h - t));
      const double db = eps_L * std::sin(phi) * std::cos(phi);
      const double dh = (1.0 / std::cos(std::atan(ay / v.g)) - 1.0) * dh_per_n;
      const double dc = t * std::sin(phi0) * dh / ((h - t) * (h - t));
      const double rho_f = v.front_wheel.radius - p.front_tyre.crown_radius * (1 - std::cos(phi)) - pen_f;
      const double rho_r = v.rear_wheel.radius - p.rear_tyre.crown_radius * (1 - std::cos(phi)) - pen_r;
      const double dd = std::pow(std::cos(phi0), 2) * ay / v.g * (J_f / rho_f + J_r / rho_r - gyro) / (L.m * h);
      const double de = L.F_fz / mg * trail * std::abs(X[ix::delta]) / (h - t);
      sum_phi_ref += phi0 + crown;
      sum_phi += phi;
      sum_ay += ay;
      sum_bound += std::abs(da) + std::abs(db) + std::abs(dc) + std::abs(dd) + std::abs(de) + second_order;
      sum_a += da, sum_b += db, sum_c += dc, sum_d += dd, sum_e += de;
      ++n;
    }
    const double phi = sum_phi / n, phi_ref = sum_phi_ref / n, bound = sum_bound / n;
    const double err = phi - phi_ref;
    worst_margin = std::min(worst_margin, (bound - std::abs(err)) / kDeg);
    BOOST_TEST_MESSAGE("a_y " << sum_ay / n / v.g << " g (R " << R << " m): roll " << phi / kDeg
                              << " deg, thick-tyre reference " << phi_ref / kDeg << " deg, error " << err / kDeg
                              << " deg, bound " << bound / kDeg << " deg (a " << sum_a / n / kDeg << ", b "
                              << sum_b / n / kDeg << ", c " << sum_c / n / kDeg << ", d " << sum_d / n / kDeg
                              << ", e " << sum_e / n / kDeg << ")");
    BOOST_TEST(std::abs(err) <= bound);
  }
  BOOST_TEST_MESSAGE("smallest margin below the bound " << worst_margin << " deg");
}
