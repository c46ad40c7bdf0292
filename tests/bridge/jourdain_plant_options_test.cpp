// The jourdain plant's run options (bridge/runs/src/jourdain_plant.cpp, plant.hpp RunOptions): its
// budgets come from RunOptions::budgets as on the Simbody plants (a tiny budget ends the run as
// integrator_failure naming the budget's `moto simulate` option; the defaults change nothing, bit
// for bit), and RunOptions::integrator chooses Dormand-Prince or Rosenbrock, which agree within
// the bound their tolerances imply (docs/reliability.md sec. 2).
#define BOOST_TEST_MODULE jourdain_plant_options_test
#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <string>

#include "moto/runs/jourdain_plant.hpp"
#include "moto/runs/trajectory_check.hpp"
#include "test_paths.hpp"

using namespace moto;

namespace {
rider::Scenario lane_change() {  // 100 km/h, 3.5 m lane change, 8 s at 100 Hz
  return rider::load_scenario(test::source_path("scenarios/lane_change_100kph.toml"));
}

bool has(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

/// The plant's trajectory recomputed by moto::simulate with options `so` (same initial state and rider).
Trajectory simulate_as_plant(const rider::Scenario& s, const ModelConfig& cfg, const SimOptions& so) {
  return simulate(s.vehicle, cfg, rider::initial_state(s, cfg), rider::make_policy(s, cfg), so);
}
}  // namespace

// Default budgets: the run is the one the scenario's own integrator options gave before the
// budgets moved to RunOptions (SimOptions defaults), bit for bit.
BOOST_AUTO_TEST_CASE(default_budgets_change_nothing) {
  const rider::Scenario s = lane_change();
  const runs::JourdainPlant plant;
  const runs::RunRecord r = plant.run(s, {});
  const Trajectory tr = simulate_as_plant(s, plant.config(), s.sim_options());
  BOOST_REQUIRE(r.status.status == SimStatus::completed);
  BOOST_REQUIRE_EQUAL(r.samples.size(), tr.t.size());
  for (std::size_t k = 0; k < tr.t.size(); ++k) {
    BOOST_REQUIRE_EQUAL(r.samples[k].t, tr.t[k]);
    BOOST_REQUIRE((r.samples[k].Z.array() == tr.Z[k].array()).all());
    BOOST_REQUIRE((r.samples[k].u.array() == tr.u[k].array()).all());
  }
}

// The 8 s run needs ~2e3 evaluations per simulated second (simulate.hpp): 1000 evaluations end it
// within the first seconds; a 1 ns wall budget ends it at the first wall check (256 evaluations).
BOOST_AUTO_TEST_CASE(tiny_budgets_end_the_run_naming_the_option) {
  const rider::Scenario s = lane_change();
  for (const bool noise : {false, true}) {
    runs::JourdainProcessNoise pn;
    if (noise) pn.q(ix::v0 + 2) = 1e-6;  // any positive intensity: the per-interval path
    const runs::JourdainPlant plant({}, pn);
    runs::RunOptions steps;
    steps.budgets.max_evaluations = 1000;
    const runs::RunRecord a = plant.run(s, steps);
    BOOST_TEST_MESSAGE("step budget (noise " << noise << "): " << a.status.message);
    BOOST_CHECK(a.status.status == SimStatus::integrator_failure);
    BOOST_CHECK_MESSAGE(has(a.status.message, "--max-evals "), a.status.message);
    BOOST_CHECK_LT(a.status.t_end, s.duration);
    runs::RunOptions wall;
    wall.budgets.max_wall_seconds = 1e-9;
    const runs::RunRecord b = plant.run(s, wall);
    BOOST_CHECK(b.status.status == SimStatus::integrator_failure);
    BOOST_CHECK_MESSAGE(has(b.status.message, "--max-wall-seconds"), b.status.message);
  }
}

// rk45 and rosenbrock on the same scenario at rel_tol = abs_tol = tol. Each integrator keeps its
// local error per step within tol (1 + |Z_i|) on each state (dopri5: max norm; the Rosenbrock RMS
// norm over the 16 states allows sqrt(16) = 4 times that on one state). On the stable closed loop
// (rider feedback, damped weave at 100 km/h) local errors add at most: the global error of each run
// is <= 4 tol (1 + |Z_i|) N, N <= evaluations / 6 steps (6 evaluations per step, simulate.hpp).
// Relative to the state scales of compare_trajectories: times f = max (1 + |Z_i|) / scale_i over
// the run. The two runs differ by at most the sum of both bounds.
BOOST_AUTO_TEST_CASE(rk45_and_rosenbrock_agree_within_their_tolerances) {
  rider::Scenario s = lane_change();
  const double tol = 1e-9;
  s.rel_tol = s.abs_tol = tol;
  const runs::JourdainPlant plant;
  runs::RunOptions ork, oro;
  oro.integrator = Integrator::rosenbrock;
  const runs::RunRecord a = plant.run(s, ork), b = plant.run(s, oro);
  BOOST_REQUIRE(a.status.status == SimStatus::completed);
  BOOST_REQUIRE_MESSAGE(b.status.status == SimStatus::completed, b.status.message);
  BOOST_REQUIRE_EQUAL(a.samples.size(), b.samples.size());
  // The step counts: the same runs by moto::simulate with the plant's options (and the plant
  // really used the chosen integrator: the trajectories are identical).
  const Trajectory ta = simulate_as_plant(s, plant.config(), runs::detail::jourdain_sim_options(s, ork));
  const Trajectory tb = simulate_as_plant(s, plant.config(), runs::detail::jourdain_sim_options(s, oro));
  BOOST_REQUIRE((ta.Z.back().array() == a.samples.back().Z.array()).all());
  BOOST_REQUIRE((tb.Z.back().array() == b.samples.back().Z.array()).all());
  const FullState scale = runs::trajectory_scales(s.vehicle, s.speed);
  double f = 0.0;  // max over samples and states of (1 + |Z_i|) / scale_i
  for (const runs::Sample& smp : a.samples) f = std::max(f, ((1.0 + smp.Z.array().abs()) / scale.array()).maxCoeff());
  const double bound = 4.0 * tol * f * static_cast<double>(ta.rhs_evaluations + tb.rhs_evaluations) / 6.0;
  const auto c = runs::compare_trajectories(runs::sample_times(a), runs::full_states(a), runs::full_states(b), scale);
  BOOST_TEST_MESSAGE("rk45 " << ta.rhs_evaluations << " / rosenbrock " << tb.rhs_evaluations
                             << " evaluations, f = " << f << "; worst relative difference " << c.max_rel_error << " (state "
                             << c.worst_state << " at t = " << c.worst_time << " s), bound " << bound);
  BOOST_CHECK_LE(c.max_rel_error, bound);
  BOOST_CHECK_GT(c.max_rel_error, 0.0);  // two different integrators really ran
}
