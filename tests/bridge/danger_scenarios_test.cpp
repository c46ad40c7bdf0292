// The danger scenario library (scenarios/danger, docs/danger.md "Scenario library"): each
// scenario's event truth on the realistic plant is the label its [danger] table expects, and the
// held-out split holds at least a third of the dangerous and of the safe runs.
#define BOOST_TEST_MODULE danger_scenarios_test
#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <filesystem>
#include <set>

#include "moto/danger/event_truth.hpp"
#include "moto/rider/scenario.hpp"
#include "moto/runs/realistic_plant.hpp"
#include "test_paths.hpp"

using namespace moto;
namespace fs = std::filesystem;

namespace {
std::vector<rider::Scenario> library() {
  std::vector<std::string> files;
  for (const auto& e : fs::directory_iterator(test::source_path("scenarios/danger")))
    if (e.path().extension() == ".toml") files.push_back(e.path().string());
  std::sort(files.begin(), files.end());
  std::vector<rider::Scenario> v;
  for (const auto& f : files) v.push_back(rider::load_scenario(f));
  return v;
}
}  // namespace

BOOST_AUTO_TEST_CASE(split_holds_a_third_of_each_kind) {
  int danger = 0, danger_held = 0, safe = 0, safe_held = 0;
  std::set<double> speeds_tuning, speeds_held;
  for (const auto& s : library()) {
    BOOST_REQUIRE(s.danger.present);
    const bool d = s.danger.expect != "safe";
    (d ? danger : safe) += 1;
    (d ? danger_held : safe_held) += s.danger.held_out;
    (s.danger.held_out ? speeds_held : speeds_tuning).insert(s.speed);
  }
  BOOST_TEST(3 * danger_held >= danger);
  BOOST_TEST(3 * safe_held >= safe);
  // Different speeds in the held-out set: at least one speed there is not a tuning speed.
  BOOST_TEST(std::any_of(speeds_held.begin(), speeds_held.end(), [&](double v) { return !speeds_tuning.count(v); }));
}

BOOST_AUTO_TEST_CASE(each_scenario_shows_its_label) {
  runs::RealisticSettings st;
  st.settle_time = runs::kRealisticSettleTime;  // as `moto danger` runs them
  for (const auto& s : library()) {
    const runs::RunRecord rec = runs::RealisticPlant(st).run(s, {});
    const danger::EventTruth e = danger::event_truth(rec, s.vehicle);
    BOOST_TEST_MESSAGE(s.name << ": " << danger::to_string(e.label) << ", impact " << e.t_impact << " s, saturation "
                              << e.saturated_tyre << " at " << e.t_saturation << " s, " << rec.status.message);
    BOOST_TEST(danger::to_string(e.label) == s.danger.expect, s.name);
    if (e.label != danger::EventClass::safe) {
      BOOST_TEST(e.t_impact > 0.0);
      BOOST_TEST(e.t_impact <= rec.samples.back().t);
    }
  }
}
