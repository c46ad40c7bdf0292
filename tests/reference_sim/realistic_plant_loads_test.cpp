// Realistic plant: data-file loader, tyre loads at rest and at steady straight running
// against eq. (10) (docs/model.md sec. 7), and the longitudinal load transfer under constant braking.
#define BOOST_TEST_MODULE realistic_plant_loads_test
#include <boost/test/unit_test.hpp>

#include <cmath>

#include "moto/io/input_error.hpp"
#include "realistic_test_support.hpp"

namespace ix = moto::ix;
namespace iu = moto::iu;
using moto::sim::RealisticConfig;
using moto::sim::RealisticPlant;
using moto::sim::RealisticSample;
using moto::sim::RealisticSimulator;

BOOST_AUTO_TEST_CASE(loader_refuses_unknown_keys_and_bad_values) {
  const auto& v = moto::test::gsxr1000();
  const auto& p = moto::test::gsxr1000_realistic();
  BOOST_TEST(p.fork.stiffness == 19000.0);
  BOOST_TEST(p.front_tyre.crown_radius == 0.06);
  BOOST_TEST(p.rear_tyre.crown_radius == 0.09);
  BOOST_TEST(p.touch_points.size() == 4u);
  // A typo is refused with file and key in the message.
  std::FILE* f = std::fopen(moto::test::source_path("data/vehicles/gsxr1000_realistic.toml").c_str(), "r");
  BOOST_REQUIRE(f);
  std::string text;
  char buf[4096];
  for (std::size_t n; (n = std::fread(buf, 1, sizeof buf, f)) > 0;) text.append(buf, n);
  std::fclose(f);
  const std::string typo = text + "\n[extra]\nfoo = 1.0\n";
  try {
    moto::sim::load_realistic_params_from_string(typo, "typo.toml", v);
    BOOST_FAIL("unknown key accepted");
  } catch (const moto::InputError& e) {
    BOOST_TEST(std::string(e.what()).find("typo.toml") != std::string::npos);
    BOOST_TEST(std::string(e.what()).find("extra") != std::string::npos);
  }
  std::string bad = text;
  bad.replace(bad.find("crown_radius = 0.06"), 19, "crown_radius = 0.50");
  try {
    moto::sim::load_realistic_params_from_string(bad, "bad.toml", v);
    BOOST_FAIL("crown radius larger than the wheel accepted");
  } catch (const moto::InputError& e) {
    BOOST_TEST(e.key() == "front_tyre.crown_radius");
  }
}

BOOST_AUTO_TEST_CASE(mass_split_keeps_table1_distribution) {
  RealisticPlant plant(moto::test::gsxr1000_realistic());
  // docs/model.md sec. 7 values (Table 1): the split into sprung and unsprung bodies must not move the mass centre.
  BOOST_TEST(plant.static_loads().m == 303.0, boost::test_tools::tolerance(1e-12));
  BOOST_TEST(plant.static_loads().F_fz == 1494.3, boost::test_tools::tolerance(1e-4));
  BOOST_TEST(plant.static_loads().F_rz == 1478.1, boost::test_tools::tolerance(1e-4));
  const auto& g = plant.suspension_geometry();
  BOOST_TEST_MESSAGE("static sag: fork " << g.fork_sag << " m (force " << g.fork_static_force << " N), swing arm "
                                        << g.arm_sag << " m at the wheel (force " << g.arm_static_force << " N)");
}

// At rest and at steady straight running, with the suspension settled, the penetration loads
// equal eq. (10). Tolerance 1 %. Expected error: the settled pose pitches by
// (F_fz/k_f - F_rz/k_r)/wheelbase ~ 1e-3 rad, which moves the mass centre by ~0.6 mm relative to the
// contacts, 0.04 % of the wheelbase; the remaining suspension/tyre oscillation after 4 s of damping
// is far below that. So 1 % is loose, and a load error of a wrong lever arm (e.g. contact points at
// the disc instead of the crown with a lean, or a sag geometry that moves a wheel by > 14 mm) fails it.
BOOST_AUTO_TEST_CASE(loads_at_rest_match_eq10) {
  RealisticPlant plant(moto::test::gsxr1000_realistic());
  const auto st = moto::sim::realistic_straight_start(plant, 0.0);
  RealisticSimulator sim(plant);
  sim.initialize(st.Z, st.u, st.pose);
  const auto run = sim.run(4.0);
  BOOST_REQUIRE(run.status == moto::SimStatus::completed);
  const double Ff = moto::test::window_mean(run.samples, 3.5, 4.0, [](const RealisticSample& s) { return s.extra.F_fz; });
  const double Fr = moto::test::window_mean(run.samples, 3.5, 4.0, [](const RealisticSample& s) { return s.extra.F_rz; });
  const auto& L = plant.static_loads();
  BOOST_TEST_MESSAGE("at rest: F_fz " << Ff << " N (eq. 10 " << L.F_fz << ", error " << 100 * (Ff / L.F_fz - 1)
                                     << " %), F_rz " << Fr << " N (eq. 10 " << L.F_rz << ", error "
                                     << 100 * (Fr / L.F_rz - 1) << " %)");
  BOOST_TEST(std::abs(Ff / L.F_fz - 1) < 0.01);
  BOOST_TEST(std::abs(Fr / L.F_rz - 1) < 0.01);
}

namespace {
struct Running {
  double Ff, Fr, drag, lift;
};
Running steady_running(const RealisticConfig& cfg, double V) {
  RealisticPlant plant(moto::test::gsxr1000_realistic(), cfg);
  const auto st = moto::sim::realistic_straight_start(plant, V);
  RealisticSimulator sim(plant);
  sim.initialize(st.Z, st.u, st.pose);
  const auto run = sim.run(5.0, moto::test::speed_hold(V, st.u[iu::tau_D]));
  BOOST_REQUIRE(run.status == moto::SimStatus::completed);
  Running r{};
  r.Ff = moto::test::window_mean(run.samples, 4.0, 5.0, [](const RealisticSample& s) { return s.extra.F_fz; });
  r.Fr = moto::test::window_mean(run.samples, 4.0, 5.0, [](const RealisticSample& s) { return s.extra.F_rz; });
  const auto a = plant.actuators(sim.state());
  r.drag = -a.F_drag_O[0];
  r.lift = a.F_lift_O[2];
  return r;
}
}  // namespace

BOOST_AUTO_TEST_CASE(loads_at_steady_running_match_eq10) {
  const auto& p = moto::test::gsxr1000_realistic();
  const auto& v = p.vehicle;
  const double V = 80 / 3.6, wb = v.l_f + v.l_r;
  RealisticPlant plant(p);
  const auto& L = plant.static_loads();
  // Without aerodynamics every applied longitudinal force acts at the ground: eq. (10) exactly.
  RealisticConfig no_aero;
  no_aero.aero = false;
  const Running a = steady_running(no_aero, V);
  BOOST_TEST_MESSAGE("80 km/h, no aero: F_fz error " << 100 * (a.Ff / L.F_fz - 1) << " %, F_rz error "
                                                     << 100 * (a.Fr / L.F_rz - 1) << " %");
  BOOST_TEST(std::abs(a.Ff / L.F_fz - 1) < 0.01);
  BOOST_TEST(std::abs(a.Fr / L.F_rz - 1) < 0.01);
  // With drag D at the centre-of-pressure height z_cp and lift Lf at x_cp, the pitch moment balance
  // about the rear contact gives eq. (10) corrected (docs/realistic_plant.md):
  //   F_fz = [m g (l_r + l_m) - Lf (l_r + x_cp) - D z_cp] / wb,  F_rz = m g - Lf - F_fz.
  const Running b = steady_running(RealisticConfig{}, V);
  const double Ff_ref = (L.m * v.g * (v.l_r + L.l_m) - b.lift * (v.l_r + p.p_GroCp_Gr[0]) - b.drag * p.p_GroCp_Gr[2]) / wb;
  const double Fr_ref = L.m * v.g - b.lift - Ff_ref;
  BOOST_TEST_MESSAGE("80 km/h, aero (D " << b.drag << " N, L " << b.lift << " N): F_fz " << b.Ff << " vs " << Ff_ref
                                        << " (error " << 100 * (b.Ff / Ff_ref - 1) << " %; plain eq. 10 off by "
                                        << 100 * (b.Ff / L.F_fz - 1) << " %), F_rz " << b.Fr << " vs " << Fr_ref
                                        << " (error " << 100 * (b.Fr / Fr_ref - 1) << " %)");
  BOOST_TEST(std::abs(b.Ff / Ff_ref - 1) < 0.01);
  BOOST_TEST(std::abs(b.Fr / Fr_ref - 1) < 0.01);
}

// Constant braking: front load gain = m a h_G / wheelbase within 5 %. Aerodynamics off,
// so that every decelerating force acts at the ground. The gain is taken against the static load
// of the current geometry, m g (x_G - x_r)/(x_f - x_r), with x_G, h_G the machine's mass centre and
// x_f, x_r the contact points along the heading, all measured now: the fork dive (~30 mm) moves the
// front contact back and pitches the machine, which alone adds ~50 N (8 %) to the front load; that
// is geometry, not load transfer, and is reported separately. Known deviation inside the 5 %: the
// wheels' spin deceleration adds sum(J_i/R_i) a / wheelbase (+2.6 % with Table 1); the residual
// pitch oscillation is averaged over 1 s.
BOOST_AUTO_TEST_CASE(braking_load_transfer) {
  const auto& p = moto::test::gsxr1000_realistic();
  RealisticConfig cfg;
  cfg.aero = false;
  RealisticPlant plant(p, cfg);
  const double V = 100 / 3.6, m = plant.static_loads().m, g = p.vehicle.g;
  const auto st = moto::sim::realistic_straight_start(plant, V);
  RealisticSimulator sim(plant);
  sim.initialize(st.Z, st.u, st.pose);
  const auto hold = moto::test::speed_hold(V, st.u[iu::tau_D]);
  const auto pre = sim.run(2.0, hold);
  BOOST_REQUIRE(pre.status == moto::SimStatus::completed);
  const double Ff0 = moto::test::window_mean(pre.samples, 1.5, 2.0, [](const RealisticSample& s) { return s.extra.F_fz; });
  auto brake = [](double, const moto::FullState&, const moto::Input&) {
    moto::Input u = moto::Input::Zero();
    u[iu::tau_Bf] = 400.0;  // N m -> ~1.4 kN at the front contact
    u[iu::tau_Br] = 50.0;   // N m
    return u;
  };
  double sum_gain = 0, sum_ref = 0, sum_naive = 0, sum_a = 0;
  int n = 0;
  sim.run(3.0, brake);
  for (int k = 0; k < 20; ++k) {  // 1 s window sampled every 50 ms, from 1 s after the brake onset
    const auto r = sim.run(3.0 + 0.05 * (k + 1), brake);
    BOOST_REQUIRE(r.status == moto::SimStatus::completed);
    const auto& s = sim.state();
    const double a = -plant.mass_centre_acceleration(s)[0];
    const SimTK::Vec3 G = plant.mass_centre(s);
    const auto c = plant.contacts(s);
    const double x_f = c[0].p_OP_O[0], x_r = c[1].p_OP_O[0], wb = x_f - x_r;
    sum_gain += c[0].Fz - m * g * (G[0] - x_r) / wb;
    sum_naive += c[0].Fz - Ff0;
    sum_ref += m * a * G[2] / wb;
    sum_a += a;
    ++n;
  }
  const double gain = sum_gain / n, ref = sum_ref / n;
  BOOST_TEST_MESSAGE("braking at " << sum_a / n << " m/s^2: front load gain " << gain << " N vs m a h_G / wheelbase "
                                   << ref << " N (error " << 100 * (gain / ref - 1)
                                   << " %); against the pre-braking load instead: " << sum_naive / n << " N ("
                                   << 100 * (sum_naive / n / ref - 1) << " %)");
  BOOST_TEST(ref > 300.0);  // the manoeuvre is a real braking (~0.5 g)
  BOOST_TEST(std::abs(gain / ref - 1) < 0.05);
}
