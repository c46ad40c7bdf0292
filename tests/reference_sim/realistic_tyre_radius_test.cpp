// Realistic plant: which radius its compliant tyre uses where (docs/observer.md sec. 12, docs/model.md
// sec. 8.3). The slip kinematics roll on the unloaded radius R (kappa = (Omega R - V_cx)/V_ref, as the
// Jourdain model), while the tyre forces act at road level, i.e. on the loaded radius R - F_z/k about
// the axle. Checked at steady straight running at 80 km/h: the lever arm, and the energy the two
// points create together (a KNOWN PLANT DEFECT, measured here so that a plant fix fails loudly).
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
// zero, kappa_f = 0, i.e. Omega_f R_f = V_cx: the free wheel rolls on the unloaded radius R_f
// (kappa is computed with R, so this follows from F_x = 0; shown for the reader). A tyre rolling
// on its loaded radius would have Omega = V / (R - pen): Omega R / V_cx - 1 = pen / (R - pen) =
// +3.3 % (pen = F_fz / k_f = 9.0 mm, R_f = 0.282 m).
BOOST_AUTO_TEST_CASE(slip_kinematics_roll_on_the_unloaded_radius) {
  const auto& p = moto::test::gsxr1000_realistic();
  RealisticConfig cfg;
  cfg.rolling_resistance = false;
  const Steady st = steady_running(cfg);
  const RealisticContact& f = st.c[0];
  const double R = p.vehicle.front_wheel.radius;
  BOOST_TEST_MESSAGE("front: Omega R / V_cx - 1 = " << f.Omega * R / f.V_cx - 1 << " (loaded radius: "
                                                   << f.penetration / (R - f.penetration) << "), kappa " << f.kappa
                                                   << ", F_x " << f.Fx << " N, penetration " << f.penetration << " m");
  BOOST_TEST(std::abs(f.Fx) < 1e-6 * f.Fz);          // free wheel: no slip force
  BOOST_TEST(std::abs(f.V_cx / st.v_x - 1) < 1e-6);  // straight, no pitch rate: V_cx = v_x
  BOOST_TEST(f.penetration > 0.005);                 // the tyre is deflected (~9 mm)
}

// KNOWN PLANT DEFECT, documented (docs/observer.md sec. 12, docs/model.md sec. 8.3): remove this
// test case when the plant computes the slip and applies the force at one point (e.g. an
// effective rolling radius with a matching moment); it then fails loudly and must be updated.
// The slip is computed at the crown point P (radius R) but the force acts at the wheel's material
// point at road level (radius R - pen), which moves forward at Omega pen relative to P's. So at
// steady straight running (no pitch rate, no suspension motion, relaxation states steady) the
// power balance of a consistent plant,
//   P_drive = P_drag + P_tyre,  P_drive = tau_D Omega_r,  P_drag = |F_drag| v_x,
//   P_tyre = sum_k (F_kx + F_roll,k)(Omega_k R_k - V_cx,k)   (slip power at P, >= 0),
// misses the work of the ground on the road-level point: P_drive - P_drag - P_tyre =
// -sum_k (F_kx + F_roll,k) Omega_k pen_k (the front's net force is zero: free wheel). P_tyre
// includes the rolling resistance: it is a contact force, so it dissipates only through the slip
// (on the free front wheel nothing). Measured at 80 km/h: P_drive 2016.3 W, P_drag 2065.6 W,
// P_tyre 6.2 W, imbalance -55.5 W: -2.69 % of P_drag = -(1 + kappa_r) pen_r / R_r (the rear net
// force is the drag, Omega_r R_r = (1 + kappa_r) V). Bound: each balance
// used (wheel spin, longitudinal force) holds to 1e-6 of its terms at this steady state (the other
// test case's tau_D check), so the measured imbalance equals the prediction to 1e-6 of P_drag
// (2 mW), while the defect is 2.7e-2 of P_drag. With the force applied at P instead (tried, not
// shipped) the imbalance is 1.1e-6 W: the balance itself is exact, so both checks then fail.
BOOST_AUTO_TEST_CASE(known_defect_slip_at_crown_force_at_road_level_creates_power) {
  const auto& p = moto::test::gsxr1000_realistic();
  const Steady& st = shipped_steady();
  const std::array<double, 2> R{p.vehicle.front_wheel.radius, p.vehicle.rear_wheel.radius};  // [m]
  const double P_drive = st.tau_D * st.c[1].Omega;  // [W]
  const double P_drag = st.drag * st.v_x;           // [W]
  double P_tyre = 0.0, predicted = 0.0;             // [W]
  for (int k = 0; k < 2; ++k) {
    const RealisticContact& c = st.c[k];
    P_tyre += (c.Fx + c.F_roll) * (c.Omega * R[k] - c.V_cx);
    predicted -= (c.Fx + c.F_roll) * c.Omega * c.penetration;
  }
  const double imbalance = P_drive - P_drag - P_tyre;  // [W] zero for a consistent plant
  const auto& v = p.vehicle;
  BOOST_TEST_MESSAGE("P_drive " << P_drive << " W, P_drag " << P_drag << " W (0.5 rho C_d A V^3 "
                                << 0.5 * v.rho_air * v.C_d * v.A_v * std::pow(st.v_x, 3) << " W), P_tyre " << P_tyre
                                << " W, imbalance " << imbalance << " W (predicted " << predicted << " W, off by "
                                << imbalance - predicted << " W; "
                                << imbalance / P_drag << " of P_drag); a real tyre's rolling resistance (a moment) "
                                << "would dissipate f_r (F_fz + F_rz) V = "
                                << (st.c[0].F_roll + st.c[1].F_roll) * -st.v_x << " W");
  BOOST_TEST(std::abs(imbalance - predicted) < 1e-6 * P_drag);
  BOOST_TEST(imbalance < -0.02 * P_drag);  // the defect is there (-2.7 %), not rounding
}

// Rolling resistance on (the plant's default). Rear wheel at steady spin: the drive torque balances the
// longitudinal contact force (slip force + rolling resistance, both applied at road level below the
// crown point) on the loaded radius R_r - pen_r: tau_D = (R_r - pen_r)(F_rx + F_roll,r) to 1e-6; the
// model's lever arm R_r would be 2.7 % off (pen_r = 8 mm). Front wheel, free: the slip force
// balances the rolling resistance, F_fx = -F_roll,f = f_r F_fz, so the front contact's net
// longitudinal force is zero (to 1e-6 of F_fz, the same steady-state argument).
BOOST_AUTO_TEST_CASE(contact_forces_act_on_the_loaded_radius) {
  const auto& p = moto::test::gsxr1000_realistic();
  const Steady& st = shipped_steady();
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
