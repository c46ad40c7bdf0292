// The realistic plant's integrator settings (moto/reference_sim/realistic_integration.hpp): the
// step cap of the options, and the slip bound of the default accuracy on the danger library's
// hardest integration case, the 0.9 g braking run (largest slip error of the danger scenarios,
// docs/benchmarks.md "Realistic plant: fewer realizations").
#define BOOST_TEST_MODULE realistic_integration_test
#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <cmath>

#include "moto/reference_sim/realistic_integration.hpp"
#include "moto/rider/scenario.hpp"
#include "moto/runs/realistic_plant.hpp"
#include "test_paths.hpp"

using namespace moto;

// Exact: the cap is control_period / 3 unless the caller set a max step.
BOOST_AUTO_TEST_CASE(options_cap_the_step_at_a_third_of_the_control_period) {
  sim::SimulatorOptions o;
  o.control_period = 0.005;
  BOOST_TEST(sim::realistic_integrator_options(o).max_step == 0.005 / 3);
  o.max_step = 1e-3;
  BOOST_TEST(sim::realistic_integrator_options(o).max_step == 1e-3);
}

// The bound: slips within 1 % of the saturation test's 0.001 increment (1e-5), against the same plant at accuracy 1e-8 (the default 1e-6 of before was 1.2e-6 from
// accuracy 1e-9 here; 1e-8 is two decades tighter still, so the reference's own error is
// negligible against 1e-5). Run as `moto danger` runs it (3 s settling, 200 Hz rider).
BOOST_AUTO_TEST_CASE(default_accuracy_keeps_the_braking_slips_within_the_bound) {
  const rider::Scenario s = rider::load_scenario(test::source_path("scenarios/danger/safe_brake_09g_100kph.toml"));
  runs::RealisticSettings st;
  st.settle_time = runs::kRealisticSettleTime;
  BOOST_TEST(st.accuracy == sim::kRealisticAccuracy);
  const runs::RunRecord run = runs::RealisticPlant(st).run(s, {});
  st.accuracy = 1e-8;
  const runs::RunRecord ref = runs::RealisticPlant(st).run(s, {});
  BOOST_REQUIRE(run.status.status == SimStatus::completed);
  BOOST_REQUIRE(ref.status.status == SimStatus::completed);
  BOOST_REQUIRE(run.samples.size() == ref.samples.size());
  double dslip = 0, kappa_max = 0;
  for (std::size_t k = 0; k < run.samples.size(); ++k) {
    const Eigen::VectorXd& a = run.samples[k].extras;
    const Eigen::VectorXd& b = ref.samples[k].extras;
    for (int c : {runs::icontact::kappa_f, runs::icontact::kappa_r, runs::icontact::beta_f, runs::icontact::beta_r})
      dslip = std::max(dslip, std::abs(a(c) - b(c)));
    kappa_max = std::max({kappa_max, std::abs(b(runs::icontact::kappa_f)), std::abs(b(runs::icontact::kappa_r))});
  }
  BOOST_TEST_MESSAGE("0.9 g braking: max |d slip| " << dslip << " (max |kappa| " << kappa_max << "); realizations "
                                                    << run.realizations << " vs " << ref.realizations << " at 1e-8");
  BOOST_TEST(kappa_max > 0.05);  // the run does brake hard: the bound is checked where it matters
  BOOST_TEST(dslip < 1e-5);
}
