// Budgets of the Simbody runs (reference_sim/src/run_budget.hpp, docs/reliability.md sec. 2):
// a run that exceeds its step budget, its wall clock or the stiffness guard stops as
// integrator_failure with a message naming the budget and its `moto simulate` option, and its
// truth log ends with the status line; a normal run is unchanged by the budgets.
#define BOOST_TEST_MODULE sampled_loop_budget_test
#include <boost/test/unit_test.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "moto/runs/matched_plant.hpp"
#include "moto/runs/realistic_plant.hpp"
#include "moto/runs/truth_log.hpp"
#include "moto/rider/scenario.hpp"
#include "realistic_test_support.hpp"

namespace fs = std::filesystem;
using moto::SimStatus;
using moto::runs::RunOptions;
using moto::runs::RunRecord;

namespace {

moto::rider::Scenario lane_change() {
  return moto::rider::load_scenario(moto::test::source_path("scenarios/lane_change_100kph.toml"));
}

moto::runs::RealisticPlant realistic_plant(const moto::sim::RealisticParams* params = nullptr) {
  moto::runs::RealisticSettings set;
  set.realistic_params_file = moto::test::source_path("data/vehicles/gsxr1000_realistic.toml");
  set.params = params;
  return moto::runs::RealisticPlant(set);
}

bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

std::vector<std::string> lines_of(const std::string& path) {
  std::ifstream in(path);
  std::vector<std::string> v;
  for (std::string l; std::getline(in, l);) v.push_back(l);
  return v;
}

}  // namespace

BOOST_AUTO_TEST_CASE(realistic_step_budget_stops_the_run_and_the_log_says_so) {
  RunOptions ro;
  ro.budgets.max_evaluations = 3000;  // ~1.1 s of the lane change (~2,700 realizations per simulated second)
  const RunRecord r = realistic_plant().run(lane_change(), ro);
  BOOST_REQUIRE(r.status.status == SimStatus::integrator_failure);
  BOOST_TEST_MESSAGE(r.status.message);
  BOOST_TEST(r.status.message.rfind("step budget exceeded at t = ", 0) == 0);
  BOOST_TEST(contains(r.status.message, "(--max-evals 3000)"));
  // The realistic loop returns after every internal step and checks there, so the run stops within
  // one step of the budget: one accepted RK-Merson step and its rejected attempts, 5 realizations
  // each; 20 attempts (a step shrunk by 0.9 twenty times over) bound it generously.
  BOOST_TEST(r.realizations >= 3000);
  BOOST_TEST(r.realizations <= 3000 + 20 * 5);
  BOOST_TEST(!r.samples.empty());
  BOOST_TEST(r.status.t_end < 2.0);  // far from the 8 s of the scenario

  const fs::path dir = fs::temp_directory_path() / "moto_sampled_loop_budget_test";
  fs::create_directories(dir);
  const std::string log = (dir / "truth.csv").string();
  moto::runs::write_truth_log(log, r);
  const std::vector<std::string> lines = lines_of(log);
  BOOST_REQUIRE_EQUAL(lines.size(), r.samples.size() + 2);  // header, samples, status line
  BOOST_TEST(lines.back() == moto::runs::status_line(r.status));
  BOOST_TEST(lines.back().rfind("# status: integrator_failure: step budget exceeded at t = ", 0) == 0);
  BOOST_TEST(contains(lines_of(moto::runs::status_path(log)).at(1), "integrator_failure"));  // the sidecar too
  fs::remove_all(dir);
}

BOOST_AUTO_TEST_CASE(matched_wall_clock_budget_stops_at_the_first_step) {
  RunOptions ro;
  ro.budgets.max_wall_seconds = 1e-9;  // exceeded by the time the integrator first returns
  const RunRecord r = moto::runs::MatchedPlant().run(lane_change(), ro);
  BOOST_REQUIRE(r.status.status == SimStatus::integrator_failure);
  BOOST_TEST_MESSAGE(r.status.message);
  BOOST_TEST(contains(r.status.message, "wall-clock budget exceeded at t = "));
  BOOST_TEST(contains(r.status.message, "(--max-wall-seconds 1e-09)"));
  BOOST_TEST(r.samples.size() == 1u);  // t = 0 is recorded before the first step
  // A completed run, a fall: no status line (the log is the plain table).
  std::ostringstream os;
  RunRecord ok = r;
  ok.status.status = SimStatus::completed;
  moto::runs::write_truth_csv(os, ok);
  BOOST_TEST(!contains(os.str(), "# status"));
}

BOOST_AUTO_TEST_CASE(matched_step_budget_names_its_option) {
  RunOptions ro;
  ro.budgets.max_evaluations = 500;
  const RunRecord r = moto::runs::MatchedPlant().run(lane_change(), ro);
  BOOST_REQUIRE(r.status.status == SimStatus::integrator_failure);
  BOOST_TEST(contains(r.status.message, "step budget exceeded at t = "));
  BOOST_TEST(contains(r.status.message, "(--max-evals 500)"));
  BOOST_TEST(r.realizations >= 500);
}

// A steering damper of K_delta = 1e6 N m s/rad puts a real eigenvalue near -K_delta / I_steer
// ~ -1e6 (steering inertia of the order of 1 kg m^2): the explicit RK-Merson step is bounded by
// its stability limit ~3 / 1e6 s, so a 10 ms sample interval needs ~1e4 steps of 5 realizations,
// far more than the default guard allows (1e6 realizations per simulated second: 1e4 per interval).
// It stops in the first interval instead of running ~5e6 realizations per simulated second.
BOOST_AUTO_TEST_CASE(default_stiffness_guard_stops_a_stiff_realistic_run) {
  moto::sim::RealisticParams p = moto::test::gsxr1000_realistic();
  p.vehicle.K_delta = 1e6;
  const RunRecord r = realistic_plant(&p).run(lane_change(), {});
  BOOST_REQUIRE(r.status.status == SimStatus::integrator_failure);
  BOOST_TEST_MESSAGE(r.status.message);
  BOOST_TEST(r.status.message.rfind("stiff at t = ", 0) == 0);
  BOOST_TEST(contains(r.status.message, "more than 10000 realizations for one 0.01 s sample interval"));
  BOOST_TEST(contains(r.status.message, "--max-evals-per-second"));
  BOOST_TEST(r.status.t_end <= 0.01);  // within the first sample interval
}

// The budgets only read the integrator's counters and the clock: a run with the defaults and one
// with budgets far beyond reach give the same samples to the last bit.
BOOST_AUTO_TEST_CASE(normal_run_is_unaffected) {
  RunOptions huge;
  huge.budgets.max_evaluations = 1'000'000'000'000L;
  huge.budgets.max_evaluations_per_second = 1e12;
  huge.budgets.max_wall_seconds = 1e6;
  const moto::rider::Scenario s = lane_change();
  const RunRecord a = realistic_plant().run(s, {});
  const RunRecord b = realistic_plant().run(s, huge);
  BOOST_REQUIRE(a.status.status == SimStatus::completed);
  BOOST_REQUIRE(b.status.status == SimStatus::completed);
  BOOST_REQUIRE_EQUAL(a.samples.size(), b.samples.size());
  BOOST_TEST(a.realizations == b.realizations);
  for (std::size_t k = 0; k < a.samples.size(); ++k) BOOST_TEST((a.samples[k].Z == b.samples[k].Z));
  std::ostringstream os;
  moto::runs::write_truth_csv(os, a);
  BOOST_TEST(!contains(os.str(), "# status"));
}
