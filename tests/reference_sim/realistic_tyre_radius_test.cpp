// Realistic plant: which radius its compliant tyre uses where (docs/observer.md sec. 12, docs/model.md
// sec. 8.3). The slip kinematics roll on the unloaded radius R (kappa = (Omega R - V_cx)/V_ref, as the
// Jourdain model), while the tyre forces act at road level, i.e. on the loaded radius R - F_z/k about
// the axle. Both checked at steady straight running at 80 km/h against the alternative a wrong
// diagnosis would predict (effective rolling radius R - F_z/k; lever arm R), each ~3 % away.
#define BOOST_TEST_MODULE realistic_tyre_radius_test
#include <boost/test/unit_test.hpp>

#include <cmath>

#include "realistic_test_support.hpp"

namespace ix = moto::ix;
namespace iu = moto::iu;
using moto::sim::RealisticConfig;
using moto::sim::RealisticContact;
using moto::sim::RealisticPlant;
using moto::sim::RealisticSimulator;

namespace {

const double kV = moto::units::kph_to_mps(80.0);  // [m/s] straight running at 80 km/h

struct Steady {
  std::array<RealisticContact, 2> c;  ///< front, rear at the final state
  double v_x = 0;                     ///< [m/s]
  double tau_D = 0;                   ///< [N m] drive torque in force
};

/// 8 s of speed-held straight running from the settled start. The slowest mode involved is the speed
/// hold (200 N m per m/s on tau_D, i.e. ~670 N per m/s at the rear contact, on ~310 kg: time constant
/// ~0.46 s), so 8 s leave exp(-17) ~ 4e-8 of the start transient; the relaxation (sigma_x/V ~ 1 ms)
/// and the heave/pitch of tyres and suspension (damped within ~1 s) are faster. The final state is
/// steady far below the 1e-6 tolerances used.
Steady steady_running(const RealisticConfig& cfg) {
  RealisticPlant plant(moto::test::gsxr1000_realistic(), cfg);
  const auto st = moto::sim::realistic_straight_start(plant, kV);
  RealisticSimulator sim(plant);
  sim.initialize(st.Z, st.u, st.pose);
  const auto run = sim.run(8.0, moto::test::speed_hold(kV, st.u[iu::tau_D]));
  BOOST_REQUIRE(run.status == moto::SimStatus::completed);
  const auto& s = sim.state();
  plant.system().realize(s, SimTK::Stage::Dynamics);
  return {plant.contacts(s), plant.get_X(s)[ix::v_x], plant.actuators(s).drive_torque};
}

}  // namespace

// Rolling resistance off: the front wheel is free (no torque), so at steady state its slip force is
// zero and Omega_f r_e = V_cx defines the effective rolling radius r_e. The plant gives r_e = R_f:
// |Omega_f R_f / V_cx - 1| is measured ~1e-13 (integrator tolerance); a tyre rolling on its loaded
// radius would give -pen/R = -3.2 % (pen = F_fz/k_f = 9 mm). 1e-6 separates the two by 4 decades.
BOOST_AUTO_TEST_CASE(slip_kinematics_roll_on_the_unloaded_radius) {
  const auto& p = moto::test::gsxr1000_realistic();
  RealisticConfig cfg;
  cfg.rolling_resistance = false;
  const Steady st = steady_running(cfg);
  const RealisticContact& f = st.c[0];
  const double R = p.vehicle.front_wheel.radius;
  BOOST_TEST_MESSAGE("front: Omega R / V_cx - 1 = " << f.Omega * R / f.V_cx - 1 << ", kappa " << f.kappa << ", F_x "
                                                   << f.Fx << " N, penetration " << f.penetration << " m (F_z/k "
                                                   << f.Fz / p.front_tyre.radial_stiffness << " m)");
  BOOST_TEST(std::abs(f.Fx) < 1e-6 * f.Fz);              // free wheel: no slip force
  BOOST_TEST(std::abs(f.Omega * R / f.V_cx - 1) < 1e-6);  // r_e = R
  BOOST_TEST(std::abs(f.V_cx / st.v_x - 1) < 1e-6);      // straight, no pitch rate: V_cx = v_x
  BOOST_TEST(f.penetration > 0.005);                     // the tyre is deflected (~9 mm), r_e still R
  // The deflection is the static one of the linear carcass: pen = F_z / k (radial damping idle).
  BOOST_TEST(f.penetration == f.Fz / p.front_tyre.radial_stiffness, boost::test_tools::tolerance(1e-6));
}

// Rolling resistance on (the plant's default). Rear wheel at steady spin: the drive torque balances the
// longitudinal contact force (slip force + rolling resistance, both applied at road level below the
// crown point) on the loaded radius R_r - pen_r: tau_D = (R_r - pen_r)(F_rx + F_roll,r) to 1e-6; the
// model's lever arm R_r would be 2.7 % off (pen_r = 8 mm). Front wheel, free: the slip force
// balances the rolling resistance, F_fx = -F_roll,f = f_r F_fz, so the front contact's net
// longitudinal force is zero (to 1e-6 of F_fz, the same steady-state argument).
BOOST_AUTO_TEST_CASE(contact_forces_act_on_the_loaded_radius) {
  const auto& p = moto::test::gsxr1000_realistic();
  const Steady st = steady_running(RealisticConfig{});
  const RealisticContact& f = st.c[0];
  const RealisticContact& r = st.c[1];
  const double R_r = p.vehicle.rear_wheel.radius;
  const double F_r = r.Fx + r.F_roll;  // [N] along t at the rear contact
  BOOST_TEST_MESSAGE("rear: tau_D / (F_rx + F_roll) = " << st.tau_D / F_r << " m, R_r - pen_r = " << R_r - r.penetration
                                                        << " m, R_r = " << R_r << " m; front: F_fx " << f.Fx
                                                        << " N, F_roll " << f.F_roll << " N");
  BOOST_TEST(st.tau_D / F_r == R_r - r.penetration, boost::test_tools::tolerance(1e-6));
  BOOST_TEST(std::abs(st.tau_D / F_r / R_r - 1) > 0.02);  // not the unloaded radius
  BOOST_TEST(std::abs(f.Fx + f.F_roll) < 1e-6 * f.Fz);
  BOOST_TEST(f.Fx == p.front_tyre.rolling_resistance * f.Fz, boost::test_tools::tolerance(1e-6));
}
