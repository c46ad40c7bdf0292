// Tests of estimator/src/simulate.cpp: formulation equivalence over a trajectory, steady state
// preserved, convergence with tolerance, and clean termination on a fall.
#define BOOST_TEST_MODULE simulate_test
#include <boost/test/unit_test.hpp>

#include <cmath>

#include "check_close.hpp"
#include "moto/estimator/equilibrium.hpp"
#include "moto/estimator/simulate.hpp"
#include "moto/estimator/units.hpp"
#include "vehicles.hpp"

using namespace moto;
using moto::test::Tol;

namespace {
FullState start(const Equilibrium& eq) {
  FullState Z = FullState::Zero();
  Z.head<ix::n>() = eq.X;
  return Z;
}
/// A 2 N m steering-torque pulse from 0.5 s to 1.0 s on top of the equilibrium drive torque.
InputPolicy pulse(const Input& u0) {
  return [u0](double t, const FullState&) {
    Input u = u0;
    if (t >= 0.5 - 1e-12 && t < 1.0 - 1e-12) u(iu::tau) = 2.0;
    return u;
  };
}
}  // namespace

BOOST_AUTO_TEST_CASE(body_and_inertial_formulations_same_trajectory) {
  const VehicleParams& p = test::gsxr1000();
  ModelConfig body, inertial;
  inertial.formulation = Formulation::inertial;
  const Equilibrium eq = straight_running_equilibrium(p, body, units::kph_to_mps(80));
  SimOptions opt;
  opt.duration = 3.0;
  opt.rel_tol = 1e-12;
  opt.abs_tol = 1e-12;
  const Trajectory tb = simulate(p, body, start(eq), pulse(eq.u), opt);
  // Inertial speeds at psi = 0 equal the body ones.
  const Trajectory ti = simulate(p, inertial, start(eq), pulse(eq.u), opt);
  BOOST_REQUIRE(tb.status == SimStatus::completed && ti.status == SimStatus::completed);
  BOOST_REQUIRE_EQUAL(tb.t.size(), ti.t.size());
  // Local error 1e-12 per unit time accumulates over ~300 sample intervals through stable modes
  // (slowest eigenvalue ~ -0.02 1/s, so no growth beyond ~linear): ~1e-10 m on a 67 m run. Bound 1e-8.
  double worst_dev = 0.0;
  for (size_t k = 0; k < tb.t.size(); ++k) {
    for (int i : {ix::psi, ix::phi, ix::delta, ifull::x, ifull::y}) {
      MOTO_CHECK_CLOSE(ti.Z[k](i), tb.Z[k](i), Tol{0.0, 1e-8}, "state " + std::to_string(i) + " at t = " + std::to_string(tb.t[k]));
    }
    worst_dev = std::max(worst_dev, std::abs(tb.Z[k](ix::phi)));
  }
  BOOST_CHECK_GT(worst_dev, 1e-3);  // the pulse really excited the lateral dynamics
}

BOOST_AUTO_TEST_CASE(equilibrium_is_preserved) {
  const VehicleParams& p = test::gsxr1000();
  const Equilibrium eq = straight_running_equilibrium(p, ModelConfig{}, units::kph_to_mps(100));
  SimOptions opt;
  opt.duration = 2.0;
  const Trajectory tr = simulate(p, ModelConfig{}, start(eq), [&](double, const FullState&) { return eq.u; }, opt);
  BOOST_REQUIRE(tr.status == SimStatus::completed);
  const FullState& Z = tr.Z.back();
  MOTO_CHECK_CLOSE(Z(ix::v_x), eq.speed, Tol{1e-9, 0.0}, "speed held");
  MOTO_CHECK_CLOSE(Z(ifull::x), 2.0 * eq.speed, Tol{1e-9, 0.0}, "distance");
  MOTO_CHECK_CLOSE(Z(ix::phi), 0.0, Tol{0.0, 1e-12}, "upright");
}

BOOST_AUTO_TEST_CASE(error_shrinks_with_tolerance) {
  // MuJoCo-style convergence check: the difference to a reference run at 1e-13 shrinks as the
  // tolerance shrinks (monotonically over three decades).
  const VehicleParams& p = test::gsxr1000();
  const Equilibrium eq = straight_running_equilibrium(p, ModelConfig{}, units::kph_to_mps(80));
  auto run = [&](double tol) {
    SimOptions opt;
    opt.duration = 1.5;
    opt.rel_tol = tol;
    opt.abs_tol = tol;
    return simulate(p, ModelConfig{}, start(eq), pulse(eq.u), opt).Z.back();
  };
  const FullState ref = run(1e-13);
  double prev = 1e300;
  for (double tol : {1e-5, 1e-7, 1e-9}) {
    const double err = (run(tol) - ref).head<10>().cwiseAbs().maxCoeff();
    BOOST_TEST_MESSAGE("tol " << tol << ": max error of angles and speeds " << err);
    BOOST_CHECK_LT(err, prev);
    prev = err;
  }
  BOOST_CHECK_LT(prev, 1e-6);
}

BOOST_AUTO_TEST_CASE(fall_ends_the_run_cleanly) {
  const VehicleParams& p = test::gsxr1000();
  const Equilibrium eq = straight_running_equilibrium(p, ModelConfig{}, units::kph_to_mps(30));
  SimOptions opt;
  opt.duration = 10.0;
  const Trajectory tr = simulate(p, ModelConfig{}, start(eq), [&](double, const FullState&) {
    Input u = eq.u;
    u(iu::tau) = 40.0;  // hard constant steering torque: the machine falls over
    return u;
  }, opt);
  BOOST_CHECK(tr.status == SimStatus::fall);
  BOOST_CHECK_GT(std::abs(tr.Z.back()(ix::phi)), opt.fall_roll);
  BOOST_CHECK_LT(tr.t.back(), opt.duration);
  BOOST_CHECK_EQUAL(tr.t.size(), tr.Z.size());
  BOOST_CHECK(!tr.message.empty());
}

// Bounded runs (SimOptions budgets): a steering damper K_delta = 1e9 N m s/rad is stiff (an
// eigenvalue near K_delta / I_steer ~ 1e10 1/s), so Dormand-Prince would need ~1e10 evaluations
// per simulated second. The stiffness guard ends the run in its first sample interval, at the
// first evaluation beyond the interval's budget max(1000, 1e6 x 0.01 s) = 1e4.
BOOST_AUTO_TEST_CASE(stiff_run_is_stopped_by_the_evaluation_budget) {
  const VehicleParams& p0 = test::gsxr1000();
  const Equilibrium eq = straight_running_equilibrium(p0, ModelConfig{}, units::kph_to_mps(80));
  VehicleParams p = p0;
  p.K_delta = 1e9;
  SimOptions opt;
  opt.duration = 1.0;
  // A 2 N m steering torque from t = 0: the stiff steering mode is excited in the first interval.
  const Input u0 = eq.u;
  const InputPolicy step_now = [u0](double, const FullState&) {
    Input u = u0;
    u(iu::tau) = 2.0;
    return u;
  };
  const Trajectory tr = simulate(p, ModelConfig{}, start(eq), step_now, opt);
  BOOST_CHECK(tr.status == SimStatus::integrator_failure);
  BOOST_CHECK(tr.budget_exceeded);
  BOOST_CHECK_MESSAGE(tr.message.find("stiff at t = ") != std::string::npos, tr.message);
  BOOST_CHECK_EQUAL(tr.t.size(), 1u);  // only the initial sample
  BOOST_CHECK_EQUAL(tr.rhs_evaluations, 10000 + 1);  // the evaluation beyond the budget throws
  // The same vehicle with its own damper runs to the end well inside the budget.
  const Trajectory ok = simulate(p0, ModelConfig{}, start(eq), pulse(eq.u), opt);
  BOOST_CHECK(ok.status == SimStatus::completed);
  BOOST_CHECK(!ok.budget_exceeded);
}

// The total step budget and the wall-clock budget end a run too, each with its own message.
BOOST_AUTO_TEST_CASE(step_and_wall_budgets_end_the_run) {
  const VehicleParams& p = test::gsxr1000();
  const Equilibrium eq = straight_running_equilibrium(p, ModelConfig{}, units::kph_to_mps(80));
  SimOptions opt;
  opt.duration = 2.0;
  opt.max_evaluations = 200;
  const Trajectory steps = simulate(p, ModelConfig{}, start(eq), pulse(eq.u), opt);
  BOOST_CHECK(steps.budget_exceeded);
  BOOST_CHECK_MESSAGE(steps.message.find("step budget") != std::string::npos, steps.message);
  BOOST_CHECK_LE(steps.rhs_evaluations, 201);
  opt.max_evaluations = 100'000'000;
  opt.max_wall_seconds = 0.0;  // exceeded at the first wall-clock check (every 256 evaluations)
  const Trajectory wall = simulate(p, ModelConfig{}, start(eq), pulse(eq.u), opt);
  BOOST_CHECK(wall.budget_exceeded);
  BOOST_CHECK_MESSAGE(wall.message.find("wall-clock") != std::string::npos, wall.message);
}
