// The realistic plant's integrator settings (moto/reference_sim/realistic_integration.hpp): the
// step cap of the options; the registry's realistic plant on the default accuracy; the slip bound of
// the danger truth's setting (runs::danger_truth_settings) on the danger library's hardest
// integration cases (the two braking runs with the largest slip errors, docs/benchmarks.md "The
// realistic plant's integration at 200 Hz"); the settling's own setting, switched at the log's start.
#define BOOST_TEST_MODULE realistic_integration_test
#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <cmath>
#include <memory>

#include "moto/reference_sim/realistic_integration.hpp"
#include "moto/rider/scenario.hpp"
#include "moto/runs/plant.hpp"
#include "moto/runs/realistic_plant.hpp"
#include "test_paths.hpp"

using namespace moto;

// Exact: the cap is control_period / 3 unless the caller set a max step: 3.33 ms at 100 Hz (the lane
// change it was chosen on), 1.67 ms at 200 Hz (the plant's at 200 Hz, the suite's; the danger truth
// sets its own cap, kDangerTruthMaxStep).
BOOST_AUTO_TEST_CASE(options_cap_the_step_at_a_third_of_the_control_period) {
  sim::SimulatorOptions o;
  o.control_period = 0.01;
  BOOST_TEST(sim::realistic_integrator_options(o).max_step == 0.01 / 3);
  o.control_period = 0.005;
  BOOST_TEST(sim::realistic_integrator_options(o).max_step == 0.005 / 3);
  o.max_step = 1e-3;
  BOOST_TEST(sim::realistic_integrator_options(o).max_step == 1e-3);
}

// Exact: the registry's realistic plant (the suite's, `moto paper`) logs at the default accuracy
// kRealisticAccuracy = 5e-6 after its settling, on the loose settling setting; the danger truth
// differs from it in the logged run only: accuracy kDangerTruthAccuracy = 1e-6 (finer), steps up to
// kDangerTruthMaxStep = 5 ms (the 200 Hz control period; docs/benchmarks.md "The impact instant
// localized within the step") instead of the plant's T_c / 3.
BOOST_AUTO_TEST_CASE(the_registry_plant_runs_the_default_and_the_danger_truth_its_own_accuracy) {
  const std::unique_ptr<runs::Plant> p = runs::make_plant(runs::PlantKind::realistic);
  const auto* rp = dynamic_cast<const runs::RealisticPlant*>(p.get());
  BOOST_REQUIRE(rp != nullptr);
  const runs::RealisticSettings& reg = rp->settings();
  BOOST_TEST(sim::kRealisticAccuracy == 5e-6);
  BOOST_TEST(reg.accuracy == sim::kRealisticAccuracy);
  BOOST_TEST(reg.settle_time == runs::kRealisticSettleTime);
  BOOST_TEST(reg.settle_accuracy == sim::kRealisticSettleAccuracy);
  BOOST_TEST(reg.settle_max_step == sim::kRealisticSettleMaxStep);
  const runs::RealisticSettings dt = runs::danger_truth_settings();
  BOOST_TEST(sim::kDangerTruthAccuracy == 1e-6);
  BOOST_TEST(sim::kDangerTruthAccuracy < sim::kRealisticAccuracy);
  BOOST_TEST(dt.accuracy == sim::kDangerTruthAccuracy);
  BOOST_TEST(dt.settle_time == reg.settle_time);
  BOOST_TEST(reg.max_step == 0.0);  // the plant's rule, T_c / 3
  BOOST_TEST(sim::kDangerTruthMaxStep == 5e-3);
  BOOST_TEST(dt.max_step == sim::kDangerTruthMaxStep);
  BOOST_TEST(dt.settle_accuracy == reg.settle_accuracy);
  BOOST_TEST(dt.settle_max_step == reg.settle_max_step);
}

// The bound: slips within 1 % of the saturation test's 0.001 increment (1e-5) on the danger library's
// two hardest integration cases, the 0.9 g braking run and the end of the 116 km/h braking (the largest
// slip error of the 295 runs at the default 5e-6: 1.6e-5, docs/benchmarks.md "The realistic plant's
// integration at 200 Hz"), against the same plant at accuracy 1e-8 throughout (settling included, so
// the loose settling's share is in the difference; 1e-8 is over two decades below the danger truth's 1e-6,
// its own error against 1e-9 negligible against 1e-5). Run on the danger truth's settings, as
// `moto danger` runs it (runs::danger_truth_settings: 3 s settling, 1e-6 logged with steps up to 5 ms;
// 200 Hz rider).
BOOST_AUTO_TEST_CASE(danger_truth_accuracy_keeps_the_braking_slips_within_the_bound) {
  for (const char* file : {"scenarios/danger/safe_brake_09g_100kph.toml", "scenarios/danger/safe_brake_116kph.toml"}) {
    const rider::Scenario s = rider::load_scenario(test::source_path(file));
    runs::RealisticSettings st = runs::danger_truth_settings();
    BOOST_TEST(st.accuracy == sim::kDangerTruthAccuracy);
    BOOST_TEST(st.settle_accuracy == sim::kRealisticSettleAccuracy);
    BOOST_TEST(st.settle_max_step == sim::kRealisticSettleMaxStep);
    const runs::RunRecord run = runs::RealisticPlant(st).run(s, {});
    st.accuracy = 1e-8;
    st.max_step = 0.0;         // the plant's cap, T_c / 3
    st.settle_accuracy = 0.0;  // as the log: 1e-8 with that cap
    st.settle_max_step = 0.0;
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
    BOOST_TEST_MESSAGE(file << ": max |d slip| " << dslip << " (max |kappa| " << kappa_max << "); realizations "
                            << run.realizations << " vs " << ref.realizations << " at 1e-8");
    BOOST_TEST(kappa_max > 0.05);  // the run does brake hard: the bound is checked where it matters
    BOOST_TEST(dslip < 1e-5);
  }
}

// The settling's own integration (RealisticSettings::settle_accuracy, settle_max_step) ends at the log's
// start. A loose settling (accuracy 1e-3, steps up to the control period) before the default logged
// setting: the record's first sample (t_0 = 0, the end of the settling) is that of a run loose
// throughout, to the bit (the same integration up to it, the switch comes after that sample); after it
// the run integrates on the logged setting, whose cap (control period / kRealisticStepsPerControlPeriod)
// forces at least that many steps in every logged control interval, which the loose run does not take;
// and the loose settling did move the log's start away from the default run's (else the first check
// would test nothing).
BOOST_AUTO_TEST_CASE(the_settling_switches_to_the_logged_setting_at_the_log_start) {
  const rider::Scenario s = rider::load_scenario(test::source_path("scenarios/danger/safe_slow_push_13kph.toml"));
  runs::RealisticSettings st;
  st.settle_time = runs::kRealisticSettleTime;
  const runs::RunRecord def = runs::RealisticPlant(st).run(s, {});
  st.settle_accuracy = 1e-3;
  st.settle_max_step = 1.0 / s.sample_rate;
  const runs::RunRecord sw = runs::RealisticPlant(st).run(s, {});
  st.accuracy = st.settle_accuracy;
  st.max_step = st.settle_max_step;
  const runs::RunRecord loose = runs::RealisticPlant(st).run(s, {});
  for (const runs::RunRecord* r : {&def, &sw, &loose}) BOOST_REQUIRE(r->status.status == SimStatus::completed);
  BOOST_REQUIRE(sw.samples.size() == def.samples.size());
  BOOST_REQUIRE(sw.samples.size() == loose.samples.size());
  BOOST_TEST(sw.samples.front().t == 0.0);
  // the log's start: the loose settling's state, bit for bit
  BOOST_TEST((sw.samples[0].Z.array() == loose.samples[0].Z.array()).all());
  BOOST_TEST((sw.samples[0].extras.array() == loose.samples[0].extras.array()).all());
  BOOST_TEST(sw.samples[0].Z[ix::F_fx] != def.samples[0].Z[ix::F_fx]);
  // after it: another integration than the loose one
  BOOST_TEST(sw.samples[1].Z[ix::F_fx] != loose.samples[1].Z[ix::F_fx]);
  // the logged intervals on the default's cap: >= kRealisticStepsPerControlPeriod steps each
  const long n_log = static_cast<long>(sw.samples.size()) - 1;  // control intervals of the log
  BOOST_TEST_MESSAGE("steps: switched " << sw.steps_taken << ", loose " << loose.steps_taken << ", default "
                                        << def.steps_taken << "; logged intervals " << n_log);
  BOOST_TEST(sw.steps_taken >= sim::kRealisticStepsPerControlPeriod * n_log);
  BOOST_TEST(loose.steps_taken < sim::kRealisticStepsPerControlPeriod * n_log);
}
