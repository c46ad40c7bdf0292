// Realistic plant: which radius its compliant tyre uses where (docs/realistic_plant.md, "Tyre contact
// point"; docs/model.md sec. 8.1 and 8.3). Slip and force at one point, P on the crown: kappa =
// (Omega R_P - V_cx)/V_ref with R_P = P's lever about the axle (R upright), the contact force applied
// to the wheel's material point at P, and the rolling resistance a moment -f_r F_z R_P about the axle.
// Checked at steady straight running at 80 km/h: the rolling radius, the spin balances and the power
// balance, which closes (the ground does no work) with the rolling resistance dissipating f_r F_z V.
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
  double drag = 0;                    ///< [N] |aerodynamic drag| (along -x_h at the centre of pressure)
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
  const auto a = plant.actuators(s);
  return {plant.contacts(s), plant.get_X(s)[ix::v_x], a.drive_torque, a.F_drag_O.norm()};
}

/// The plant as shipped (rolling resistance on), one steady state for the test cases that use it.
const Steady& shipped_steady() {
  static const Steady st = steady_running(RealisticConfig{});
  return st;
}

}  // namespace

// Rolling resistance off: the front wheel is free (no torque), so at steady state its slip force is
// zero, kappa_f = 0, i.e. Omega_f R_P = V_cx: the free wheel rolls on P's lever, which is the unloaded
// radius R_f upright (kappa is computed with R_P, so this follows from F_x = 0; shown for the reader).
// A tyre rolling on its loaded radius would have Omega = V / (R - pen): Omega R / V_cx - 1 =
// pen / (R - pen) = +3.3 % (pen = F_fz / k_f = 9.0 mm, R_f = 0.282 m).
BOOST_AUTO_TEST_CASE(slip_kinematics_roll_on_the_unloaded_radius) {
  const auto& p = moto::test::gsxr1000_realistic();
  RealisticConfig cfg;
  cfg.rolling_resistance = false;
  const Steady st = steady_running(cfg);
  const RealisticContact& f = st.c[0];
  const double R = p.vehicle.front_wheel.radius;
  BOOST_TEST_MESSAGE("front: Omega R / V_cx - 1 = " << f.Omega * R / f.V_cx - 1 << " (loaded radius: "
                                                   << f.penetration / (R - f.penetration) << "), kappa " << f.kappa
                                                   << ", F_x " << f.Fx << " N, penetration " << f.penetration
                                                   << " m, R_P - R " << f.rolling_radius - R << " m");
  BOOST_TEST(std::abs(f.Fx) < 1e-6 * f.Fz);          // free wheel: no slip force
  BOOST_TEST(std::abs(f.V_cx / st.v_x - 1) < 1e-6);  // straight, no pitch rate: V_cx = v_x
  // Upright: R_P = (R - r_c) + r_c cos(camber) = R to round-off (camber ~1e-9 rad here: 1e-18 relative).
  BOOST_TEST(std::abs(f.rolling_radius - R) < 1e-12 * R);
  BOOST_TEST(f.penetration > 0.005);                 // the tyre is deflected (~9 mm)
}

// Power balance of steady straight running (shipped plant, rolling resistance on). Slip and force at
// one point: the contact force does work only through the slip velocity of the wheel's material point
// at P, -(Omega R_P - V_cx) along t, and the ground does none. So (no pitch rate, no suspension motion,
// relaxation states steady)
//   P_drive = P_drag + P_slip + P_roll,   P_drive = tau_D Omega_r,   P_drag = |F_drag| v_x,
//   P_slip = sum_k F_kx (Omega_k R_P,k - V_cx,k) >= 0,   P_roll = -sum_k M_roll,k Omega_k,
// the rolling-resistance moments dissipating f_r F_kz R_P Omega_k = f_r F_kz V (1 + kappa_k): ~980 W at
// 80 km/h, half the drive power (a contact force, the former convention, dissipated nothing on the
// free front wheel). Bound: each balance used (wheel spins, longitudinal force) holds to 1e-6 of its
// terms at this steady state (the state is steady to ~4e-8 of the start transient, steady_running),
// so the balance closes to 1e-6 of P_drive (2 mW); the former force at road level made -55.5 W
// (-2.7 % of P_drag), and a moment left out would miss ~980 W.
BOOST_AUTO_TEST_CASE(power_balance_closes_with_rolling_resistance_dissipating_f_r_F_z_V) {
  const auto& p = moto::test::gsxr1000_realistic();
  const Steady& st = shipped_steady();
  const double P_drive = st.tau_D * st.c[1].Omega;  // [W]
  const double P_drag = st.drag * st.v_x;           // [W]
  double P_slip = 0.0, P_roll = 0.0, fr_Fz_V = 0.0;  // [W]
  for (int k = 0; k < 2; ++k) {
    const RealisticContact& c = st.c[k];
    P_slip += c.Fx * (c.Omega * c.rolling_radius - c.V_cx);
    P_roll -= c.M_roll * c.Omega;
    fr_Fz_V += (k == 0 ? p.front_tyre : p.rear_tyre).rolling_resistance * c.Fz * st.v_x;
  }
  const double imbalance = P_drive - P_drag - P_slip - P_roll;  // [W]
  const auto& v = p.vehicle;
  BOOST_TEST_MESSAGE("P_drive " << P_drive << " W, P_drag " << P_drag << " W (0.5 rho C_d A V^3 "
                                << 0.5 * v.rho_air * v.C_d * v.A_v * std::pow(st.v_x, 3) << " W), P_slip " << P_slip
                                << " W, P_roll " << P_roll << " W (f_r F_z V " << fr_Fz_V << " W), imbalance "
                                << imbalance << " W (" << imbalance / P_drive << " of P_drive)");
  BOOST_TEST(std::abs(imbalance) < 1e-6 * P_drive);
  BOOST_TEST(P_slip >= 0.0);
  // P_roll / (f_r F_z V) - 1 = kappa-weighted: |kappa| < 1e-2 at this speed.
  BOOST_TEST(std::abs(P_roll / fr_Fz_V - 1) < 1e-2);
  BOOST_TEST(P_roll > 0.3 * P_drive);  // a real dissipation, not rounding
}

// Rolling resistance on (the plant's default). Spin balances at steady spin, the contact force on P's
// lever R_P (= R_r, R_f upright) and the rolling-resistance moment M = -f_r F_z R_P: rear,
// tau_D = R_r F_rx - M_r = R_r (F_rx + f_r F_rz); front, free: F_fx R_f = M_f, so F_fx = -f_r F_fz
// (backwards: the resistance retards the machine). To 1e-6, the same steady-state argument.
BOOST_AUTO_TEST_CASE(spin_balances_on_the_crown_lever_with_the_rolling_moment) {
  const auto& p = moto::test::gsxr1000_realistic();
  const Steady& st = shipped_steady();
  const RealisticContact& f = st.c[0];
  const RealisticContact& r = st.c[1];
  const double R_r = p.vehicle.rear_wheel.radius;
  BOOST_TEST_MESSAGE("rear: tau_D " << st.tau_D << " N m, R_r (F_rx + f_r F_rz) "
                                    << R_r * (r.Fx + p.rear_tyre.rolling_resistance * r.Fz) << " N m; front: F_fx "
                                    << f.Fx << " N, -f_r F_fz " << -p.front_tyre.rolling_resistance * f.Fz << " N");
  BOOST_TEST(st.tau_D == R_r * (r.Fx + p.rear_tyre.rolling_resistance * r.Fz), boost::test_tools::tolerance(1e-6));
  BOOST_TEST(st.tau_D == r.rolling_radius * r.Fx - r.M_roll, boost::test_tools::tolerance(1e-6));
  BOOST_TEST(f.Fx == -p.front_tyre.rolling_resistance * f.Fz, boost::test_tools::tolerance(1e-6));
  BOOST_TEST(f.Fx < 0.0);
}
