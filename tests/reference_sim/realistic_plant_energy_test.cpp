// Realistic plant: with the tyres' slip forces, all damping and the aerodynamics off
// (a machine released with a lean on a frictionless floor), the total energy (kinetic,
// gravitational, tyre and suspension springs) is conserved; and the rolling resistance, a wheel
// moment (docs/model.md sec. 8.6), dissipates f_r F_z V of it when the machine coasts.
//
// Initial state: lean 5 deg, at rest, suspension 10 mm off its static sag at both ends, wheels
// spinning at 400 rad/s. The spin makes the machine a gyroscope (sum of wheel spin momenta
// H = 449 N m s > sqrt(m g h I_z) ~ 313 N m s), so it precesses instead of falling within the 2 s,
// which keeps the tyres on their crowns (no body contact is modelled); the lean, the tyre springs and
// the suspension springs all exchange energy.
#define BOOST_TEST_MODULE realistic_plant_energy_test
#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <cmath>
#include <utility>

#include "realistic_test_support.hpp"

namespace ix = moto::ix;
using moto::sim::RealisticConfig;
using moto::sim::RealisticPlant;
using moto::sim::RealisticSimulator;

namespace {

struct EnergyRun {
  double E0 = 0, max_drift = 0, exchanged = 0, spin_energy = 0, max_lean = 0;
  moto::SimStatus status = moto::SimStatus::completed;
};

EnergyRun release(const RealisticConfig& cfg, double accuracy) {
  RealisticPlant plant(moto::test::gsxr1000_realistic(), cfg);
  moto::FullState Z = moto::FullState::Zero();
  Z[ix::phi] = 5.0 * M_PI / 180.0;
  Z[ix::thf_dot] = 400.0;
  Z[ix::thr_dot] = 400.0;
  moto::sim::RealisticPose pose = plant.settled_pose();
  pose.fork = 0.01;   // m, compressed beyond static sag
  pose.arm = -0.01 / plant.params().swing_arm.length;  // rad, extended
  moto::sim::SimulatorOptions opt;
  opt.accuracy = accuracy;
  RealisticSimulator sim(plant, opt);
  sim.set_fall_checks(false);
  sim.initialize(Z, moto::Input::Zero(), pose);
  EnergyRun r;
  auto energy = [&](const SimTK::State& s) { return plant.kinetic_energy(s) + plant.potential_energy(s); };
  r.E0 = energy(sim.state());
  r.spin_energy = 0.5 * (plant.params().vehicle.front_wheel.body.I_Bcm_B(1, 1) + plant.params().vehicle.rear_wheel.body.I_Bcm_B(1, 1)) * 400.0 * 400.0;
  const double PE0 = plant.potential_energy(sim.state());
  double PE_min = PE0, PE_max = PE0;
  for (int k = 1; k <= 200; ++k) {
    const auto run = sim.run(0.01 * k);
    r.status = run.status;
    if (run.status != moto::SimStatus::completed) break;
    const auto& s = sim.state();
    r.max_drift = std::max(r.max_drift, std::abs(energy(s) - r.E0));
    const double PE = plant.potential_energy(s);
    PE_min = std::min(PE_min, PE);
    PE_max = std::max(PE_max, PE);
    r.max_lean = std::max(r.max_lean, std::abs(plant.get_X(s)[ix::phi]));
  }
  r.exchanged = PE_max - PE_min;
  return r;
}

RealisticConfig conservative() {
  RealisticConfig c;
  c.slip_forces = false;
  c.damping = false;
  c.aero = false;
  c.rolling_resistance = false;
  return c;
}

}  // namespace

// Bound: the integrator (RK-Merson, local relative accuracy 1e-10 here) commits a local error of
// about accuracy x |state| per step in every state; its energy effect is bounded by
// accuracy x (the energy scale of each state) per step. Over N ~ 1e4 steps that is
// N x 1e-10 x E_scale with E_scale ~ the spin energy 1.8e5 J (sensitivity of E to relative spin
// errors: 2 E_spin) => 0.2 J worst case. Stated bound: 0.2 J, 2 % of the energy exchanged
// between gravity, tyre and suspension springs (~10 J), so a missing preload term (600 N x 10 mm =
// 6 J) or a wrongly placed normal force would fail it.
BOOST_AUTO_TEST_CASE(energy_conserved_on_a_frictionless_floor) {
  const EnergyRun r = release(conservative(), 1e-10);
  BOOST_TEST_MESSAGE("frictionless release: E0 " << r.E0 << " J (spin " << r.spin_energy
                                                 << " J), exchanged potential energy " << r.exchanged
                                                 << " J, max |E - E0| " << r.max_drift << " J, max lean "
                                                 << r.max_lean / moto::units::kDeg << " deg");
  BOOST_REQUIRE(r.status == moto::SimStatus::completed);
  BOOST_TEST(r.exchanged > 5.0);  // the test exercises the springs and gravity
  BOOST_TEST(r.max_drift < 0.2);
}

// The bound is tighter than real dissipation: with the damping on, the same release loses far more.
BOOST_AUTO_TEST_CASE(damping_dissipates_beyond_the_bound) {
  RealisticConfig c = conservative();
  c.damping = true;
  const EnergyRun r = release(c, 1e-10);
  BOOST_TEST_MESSAGE("same release with damping: max |E - E0| " << r.max_drift << " J");
  BOOST_TEST(r.max_drift > 1.0);
}

namespace {

/// Energy lost [J] in 0.5 s of upright coasting (no drive torque, aero off) from the 80 km/h straight
/// start, and the integral of f_r (F_fz + F_rz) v_x over it [J] (trapezoid on 10 ms samples).
std::pair<double, double> coast(bool rolling) {
  RealisticConfig cfg;
  cfg.aero = false;
  cfg.rolling_resistance = rolling;
  RealisticPlant plant(moto::test::gsxr1000_realistic(), cfg);
  const auto st = moto::sim::realistic_straight_start(plant, moto::units::kph_to_mps(80.0));
  moto::Input u = st.u;
  u[moto::iu::tau_D] = 0.0;
  RealisticSimulator sim(plant);
  sim.initialize(st.Z, u, st.pose);
  auto energy = [&](const SimTK::State& s) { return plant.kinetic_energy(s) + plant.potential_energy(s); };
  const double f_r = plant.params().front_tyre.rolling_resistance;
  BOOST_REQUIRE_EQUAL(plant.params().rear_tyre.rolling_resistance, f_r);
  auto p_roll = [&](const SimTK::State& s) {
    plant.system().realize(s, SimTK::Stage::Dynamics);
    const auto c = plant.contacts(s);
    return f_r * (c[0].Fz + c[1].Fz) * plant.get_X(s)[ix::v_x];
  };
  const double E0 = energy(sim.state());
  double W = 0.0, p_prev = p_roll(sim.state());
  for (int k = 1; k <= 50; ++k) {
    BOOST_REQUIRE(sim.run(0.01 * k).status == moto::SimStatus::completed);
    const double p = p_roll(sim.state());
    W += 0.5 * (p_prev + p) * 0.01;
    p_prev = p;
  }
  return {E0 - energy(sim.state()), W};
}

}  // namespace

// Coasting upright at 80 km/h for 0.5 s with and without rolling resistance (f_r = 0.015): the extra
// energy lost is the moments' dissipation, f_r (F_fz + F_rz) V per second (~980 W: ~490 J), where a
// contact force (the former convention) lost only its slip power. Bound 0.5 % of it, three times the
// sum of the neglected terms: the moments' power is f_r F_z R_P Omega = f_r F_z V (1 + kappa),
// |kappa| ~ f_r / (K_x / F_z) = 5e-4; the braking slip of the free wheels adds F kappa V ~ 0.5 W
// (1e-3); the run without loses ~0.01 J in all (damping of the start transient), so the two runs'
// other losses differ by far less; the trapezoid on 10 ms samples of a smooth power is exact to ~1e-6.
// Measured: 2e-6.
BOOST_AUTO_TEST_CASE(rolling_resistance_dissipates_f_r_F_z_V_when_coasting) {
  const auto on = coast(true), off = coast(false);
  const double extra = on.first - off.first;  // [J]
  BOOST_TEST_MESSAGE("coast 0.5 s: lost " << on.first << " J with rolling resistance, " << off.first
                                          << " J without; extra " << extra << " J, integral of f_r F_z v_x "
                                          << on.second << " J");
  BOOST_TEST(std::abs(extra / on.second - 1) < 5e-3);
  BOOST_TEST(on.second > 400.0);  // ~490 J: a real dissipation
}
