// Time integration of the plant: sampling grid, sampled-data rider (zero-order hold at 100 Hz),
// integrator statistics, and a trajectory comparison against the Jourdain model's own simulator.
#define BOOST_TEST_MODULE simulator_test
#include <boost/test/unit_test.hpp>

#include <cmath>

#include "check_close.hpp"
#include "moto/estimator/equilibrium.hpp"
#include "moto/estimator/simulate.hpp"
#include "moto/reference_sim/initial_state.hpp"
#include "moto/simbody/simulator.hpp"
#include "vehicles.hpp"

using moto::test::Tol;
namespace ix = moto::ix;
namespace iu = moto::iu;

namespace {

struct Fixture {
  const moto::VehicleParams& p = moto::test::gsxr1000();
  moto::ModelConfig cfg;
  moto::sim::Plant plant{p, cfg};
  moto::Equilibrium eq = moto::straight_running_equilibrium(p, cfg, 80.0 / 3.6);
  moto::FullState Z0() const {
    moto::FullState Z = moto::FullState::Zero();
    Z.head<ix::n>() = eq.X;
    return Z;
  }
};

/// Steering-torque pulse of 5 N m for samples 10..29 (t in [0.1, 0.3) s at 100 Hz), on top of u*;
/// defined on the sample index so both simulators see the same hold intervals.
moto::Input pulse(double t, const moto::Input& u_star) {
  moto::Input u = u_star;
  const long k = std::lround(t / 0.01);
  if (k >= 10 && k < 30) u[iu::tau] = 5.0;
  return u;
}

}  // namespace

BOOST_FIXTURE_TEST_SUITE(simulator, Fixture)

// Straight running stays put; samples on the grid t_k = k Ts; statistics are filled in.
BOOST_AUTO_TEST_CASE(equilibrium_is_held_and_sampled_on_grid) {
  moto::sim::SimulatorOptions opt;
  opt.accuracy = 1e-9;
  moto::sim::Simulator sim(plant, opt);
  sim.initialize(Z0(), eq.u);
  const std::vector<moto::sim::Sample> out = sim.run(2.0);
  BOOST_REQUIRE_EQUAL(out.size(), 201u);
  for (std::size_t k = 0; k < out.size(); ++k) BOOST_TEST(out[k].t == 0.01 * static_cast<double>(k));
  // At X*, |h| <= 1e-9 m/s^2 (plant_equilibrium_test); over 2 s the drift is <= 2e-9 m/s amplified
  // at most by the unstable capsize mode (|lambda| < 1 1/s at 80 km/h: factor < e^2): 1e-7 covers it.
  for (const auto& s : out)
    for (int i = 0; i < ix::F_fx; ++i) MOTO_CHECK_CLOSE(s.X[i], eq.X[i], (Tol{0, 1e-7}), moto::kStateNames[i]);
  // Position: x advances at v_x*, y stays 0.
  MOTO_CHECK_CLOSE(out.back().X[moto::ifull::x], 2.0 * eq.X[ix::v_x], (Tol{1e-9, 0}), "x(2 s)");
  MOTO_CHECK_CLOSE(out.back().pose.theta_r, 2.0 * eq.X[ix::thr_dot], (Tol{1e-9, 0}), "theta_r(2 s)");
  const moto::sim::IntegratorStats st = sim.stats();
  BOOST_TEST(st.steps_taken > 0);
  BOOST_TEST(st.steps_attempted >= st.steps_taken);
  BOOST_TEST(st.realizations > st.steps_taken);
  BOOST_TEST(st.reinitializations == 0);
  BOOST_TEST_MESSAGE("stats: " << st.steps_taken << " steps, " << st.steps_attempted << " attempts, "
                               << st.realizations << " realizations");
}

// Rider at 100 Hz: called at every control instant, inputs held; the run equals a manual restart
// at the switching time (zero-order hold = piecewise-constant inputs).
BOOST_AUTO_TEST_CASE(sampled_data_rider_zero_order_hold) {
  moto::sim::SimulatorOptions opt;
  opt.accuracy = 1e-10;
  moto::sim::Simulator sim(plant, opt);
  sim.initialize(Z0(), eq.u);
  int calls = 0;
  const moto::Input u_star = eq.u;
  const auto rider = [&](double t, const moto::FullState&, const moto::Input&) {
    ++calls;
    moto::Input u = u_star;
    if (t >= 0.5 - 1e-9) u[iu::tau_D] += 20.0;
    return u;
  };
  const std::vector<moto::sim::Sample> out = sim.run(1.0, rider);
  BOOST_TEST(calls == 100);  // t = 0, 0.01, ..., 0.99 (the call at t_end belongs to the next run)
  BOOST_TEST(sim.stats().reinitializations == 1);
  BOOST_REQUIRE_EQUAL(out.size(), 101u);
  BOOST_TEST(out[49].u[iu::tau_D] == u_star[iu::tau_D]);
  BOOST_TEST(out[50].u[iu::tau_D] == u_star[iu::tau_D] + 20.0);
  BOOST_TEST(out.back().X[ix::v_x] > eq.X[ix::v_x] + 1e-3);  // the extra drive accelerates

  // Manual: constant u* to 0.5 s, then a fresh integration from that state with the new input.
  moto::sim::Simulator a(plant, opt);
  a.initialize(Z0(), u_star);
  const auto first = a.run(0.5);
  moto::Input u2 = u_star;
  u2[iu::tau_D] += 20.0;
  moto::sim::Simulator b(plant, opt);
  b.initialize(first.back().X, u2, 0.5, first.back().pose);
  const auto second = b.run(1.0);
  // Both are integrations of the same ODE at accuracy 1e-10 over ~1e2 steps: global error
  // ~1e2 x 1e-10 relative, so 1e-7 relative to each state's scale (1 m/s, 1 rad/s, 1 N floors).
  for (int i = 0; i < moto::ifull::n; ++i)
    MOTO_CHECK_CLOSE(out.back().X[i], second.back().X[i], (Tol{1e-7, 1e-7}), std::string("restart ") + std::to_string(i));
}

// The default control period is 100 Hz and the options are validated.
BOOST_AUTO_TEST_CASE(options) {
  const moto::sim::SimulatorOptions opt;
  BOOST_TEST(opt.control_period == 0.01);
  moto::sim::SimulatorOptions bad;
  bad.sample_period = 0.0;
  BOOST_CHECK_THROW(moto::sim::Simulator(plant, bad), std::invalid_argument);
  BOOST_TEST((moto::sim::parse_integrator_kind("cpodes") == moto::sim::IntegratorKind::cpodes));
  BOOST_CHECK_THROW(moto::sim::parse_integrator_kind("euler"), std::invalid_argument);
}

// Trajectory cross-check: a 5 N m steering pulse at 80 km/h, 1 s, inputs held at 100 Hz, the
// Simbody plant (RK-Merson, and CPodes) against moto::simulate (Dormand-Prince on the Jourdain
// model), thin discs and round tyres (crowns 0.06 / 0.09 m: the roll about the rear crown line
// changes the roll dynamics at first order in phi). The instantaneous models agree to 1e-13
// (crosscheck_test, both vehicles), so the trajectories
// differ by the integrators' global errors only: local tolerances 1e-11 accumulated over <= 1e4
// steps give <= 1e-7 relative, and the bound keeps a factor 10 over that estimate; each state is compared relative to its own amplitude over the run (floors
// 1e-6 rad, 1e-6 m/s, 1e-3 N for states the pulse leaves near zero), bound 1e-6.
BOOST_AUTO_TEST_CASE(trajectory_matches_jourdain_simulator) {
  moto::SimOptions jo;
  jo.duration = 1.0;
  jo.sample_dt = 0.01;
  jo.rel_tol = 1e-11;
  jo.abs_tol = 1e-11;
  const moto::Input u_star = eq.u;  // upright the crown changes nothing: the same equilibrium
  double phi_end[2] = {0.0, 0.0};
  for (const bool round : {false, true}) {
    const moto::VehicleParams& pv = round ? moto::test::gsxr1000_round() : p;
    const moto::sim::Plant plant_v(pv, cfg);
    const moto::Trajectory tj =
        moto::simulate(pv, cfg, Z0(), [&](double t, const moto::FullState&) { return pulse(t, u_star); }, jo);
    BOOST_REQUIRE_MESSAGE(tj.status == moto::SimStatus::completed, tj.message);
    BOOST_REQUIRE_EQUAL(tj.Z.size(), 101u);
    phi_end[round] = tj.Z.back()[ix::phi];

    for (moto::sim::IntegratorKind kind : {moto::sim::IntegratorKind::runge_kutta_merson, moto::sim::IntegratorKind::cpodes}) {
      moto::sim::SimulatorOptions opt;
      opt.integrator = kind;
      opt.accuracy = 1e-11;
      moto::sim::Simulator sim(plant_v, opt);
      sim.initialize(Z0(), u_star);
      const auto out =
          sim.run(1.0, [&](double t, const moto::FullState&, const moto::Input&) { return pulse(t, u_star); });
      BOOST_REQUIRE_EQUAL(out.size(), tj.Z.size());
      double worst = 0.0;
      int wi = -1;
      std::size_t wk = 0;
      // Each state is measured against its own amplitude over the run (plus the floor).
      moto::FullState amp = moto::FullState::Zero();
      for (const auto& Z : tj.Z) amp = amp.cwiseMax(Z.cwiseAbs());
      for (std::size_t k = 0; k < out.size(); ++k) {
        for (int i = 0; i < moto::ifull::n; ++i) {
          const double floor = (i >= ix::F_fx && i < ix::n) ? 1e-3 : 1e-6;
          const double scale = amp[i] + floor;
          const double e = std::abs(out[k].X[i] - tj.Z[k][i]) / scale;
          if (e > worst) { worst = e; wi = i; wk = k; }
        }
      }
      BOOST_TEST_MESSAGE((round ? "round tyres, " : "thin discs, ") << "worst at sample " << wk << " state " << wi << ": "
                                                                    << out[wk].X[wi] << " vs " << tj.Z[wk][wi]);
      BOOST_TEST_MESSAGE(moto::sim::to_string(kind) << ": worst scaled trajectory difference " << worst << ", "
                                                    << sim.stats().steps_taken << " steps");
      BOOST_TEST(worst <= 1e-6);
      BOOST_TEST(std::abs(tj.Z.back()[ix::phi]) > 1e-4);  // the pulse did something
    }
  }
  // Not vacuous for the crowns: the two vehicles' roll angles at 1 s differ far beyond the bound.
  BOOST_TEST_MESSAGE("phi(1 s): thin discs " << phi_end[0] << " rad, round tyres " << phi_end[1] << " rad");
  BOOST_TEST(std::abs(phi_end[1] - phi_end[0]) > 1e-3 * std::abs(phi_end[0]));
}

// A run without rider followed by one with a rider picks up the control grid at the current time,
// and straight_running_start gives the equilibrium start.
BOOST_AUTO_TEST_CASE(continue_with_rider_and_start_helper) {
  const moto::sim::StartCondition sc = moto::sim::straight_running_start(p, cfg, 80.0 / 3.6);
  BOOST_TEST((sc.Z.head<ix::n>() - eq.X).cwiseAbs().maxCoeff() == 0.0);
  moto::sim::Simulator sim(plant);
  sim.initialize(sc.Z, sc.u);
  const auto first = sim.run(0.2);
  BOOST_TEST(first.size() == 21u);
  std::vector<double> call_times;
  const auto second = sim.run(0.3, [&](double t, const moto::FullState&, const moto::Input& u) {
    call_times.push_back(t);
    return u;
  });
  BOOST_REQUIRE_EQUAL(call_times.size(), 10u);  // 0.20, 0.21, ..., 0.29
  MOTO_CHECK_CLOSE(call_times.front(), 0.2, (Tol{0, 1e-15}), "first control instant");
  BOOST_TEST(second.size() == 10u);  // 0.21 ... 0.30 (0.20 was recorded by the first run)
  MOTO_CHECK_CLOSE(second.front().t, 0.21, (Tol{0, 1e-15}), "first new sample");
}

BOOST_AUTO_TEST_SUITE_END()
