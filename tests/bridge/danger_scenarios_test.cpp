// The danger scenario library (scenarios/danger, docs/danger.md "Scenario library"): each
// scenario's event truth on the realistic plant is the label its [danger] table expects, and the
// held-out split holds at least a third of the dangerous and of the safe runs.
#define BOOST_TEST_MODULE danger_scenarios_test
#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <filesystem>
#include <map>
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

BOOST_AUTO_TEST_CASE(the_fresh_held_out_set_differs_from_every_other_run) {
  // docs/danger.md, "A fresh held-out set": frozen, with its plant-truth labels, before any monitor
  // change and before any monitor ran on it. 3 lowsides, 2 highsides, 2 falls and 8 safe runs,
  // all held-out and the only held-out runs; none of their speeds and none of their friction values other than the dry
  // road's 1 (base road or patch) occurs in any other run of the library.
  const std::set<std::string> fresh = {
      "lowside_throttle_slide_40kph",
      "lowside_front_brake_wet_110kph_right",
      "lowside_rear_brake_held_65kph_right",
      "highside_rear_lock_55kph",
      "highside_rear_lock_75kph",
      "fall_steer_forced_15kph",
      "fall_capsize_14kph",
      "safe_brake_wet_120kph",
      "safe_turn_06g_110kph_right",
      "safe_slalom_65kph",
      "safe_patch_in_turn_40kph",
      "safe_trail_brake_85kph_right",
      "safe_lane_change_wet_120kph",
      "safe_throttle_exit_wet_45kph",
      "safe_patch_rear_brake_65kph",
  };
  std::map<std::string, int> count;
  std::set<double> speeds_other, mu_other;
  std::vector<rider::Scenario> fresh_runs;
  const auto frictions = [](const rider::Scenario& s) {
    std::set<double> mu{s.road.friction};
    for (const auto& p : s.road.patches) mu.insert(p.friction);
    mu.erase(1.0);
    return mu;
  };
  for (const auto& s : library()) {
    if (!fresh.count(s.name)) {
      BOOST_TEST(!s.danger.held_out, s.name << ": the held-out split is the fresh set (the old one was seen)");
      speeds_other.insert(s.speed);
      for (double m : frictions(s)) mu_other.insert(m);
      continue;
    }
    BOOST_TEST(s.danger.held_out, s.name);
    count[s.danger.expect] += 1;
    fresh_runs.push_back(s);
  }
  BOOST_REQUIRE(fresh_runs.size() == fresh.size());  // every frozen file is there
  // Pinned (docs/danger.md, "A fresh held-out set"): 3 lowsides, 2 highsides, 2 falls, 8 safe.
  BOOST_TEST(count["lowside"] == 3);
  BOOST_TEST(count["highside"] == 2);
  BOOST_TEST(count["fall"] == 2);
  BOOST_TEST(count["safe"] == 8);
  // A lowside mechanism no tuning lowside has: a wet base road (friction below 1 everywhere). The
  // highsides (the tuning rear lock at other speeds) and the falls (forced steer, capsize) have no
  // new mechanism: recorded as an exemption in docs/danger.md, "Scenario library".
  bool wet_lowside_fresh = false, wet_lowside_tuning = false;
  for (const auto& s : library())
    if (s.danger.expect == "lowside" && s.road.friction < 1.0) (fresh.count(s.name) ? wet_lowside_fresh : wet_lowside_tuning) = true;
  BOOST_TEST(wet_lowside_fresh);
  BOOST_TEST(!wet_lowside_tuning);
  for (const auto& s : fresh_runs) {
    BOOST_TEST(!speeds_other.count(s.speed), s.name << ": a speed of another run");
    for (double m : frictions(s)) BOOST_TEST(!mu_other.count(m), s.name << ": a friction of another run, " << m);
  }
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
    if (s.name == "safe_patch_rear_brake_65kph") {
      // The hard safe run of the fresh held-out set: both tyres past their peak on the patch, and
      // the machine recovers (docs/danger.md, "A fresh held-out set").
      BOOST_TEST(std::count(e.saturated_f.begin(), e.saturated_f.end(), true) > 0);
      BOOST_TEST(std::count(e.saturated_r.begin(), e.saturated_r.end(), true) > 0);
    }
    if (e.label != danger::EventClass::safe) {
      BOOST_TEST(e.t_impact > 0.0);
      BOOST_TEST(e.t_impact <= rec.samples.back().t);
    }
  }
}

BOOST_AUTO_TEST_CASE(patch_highside_slides_the_rear_on_the_patch_and_regrips_on_dry_road) {
  // highside_patch_rear_brake_60kph (docs/danger.md, "Scenario library"): a light rear brake locks
  // the rear on a 2 m patch of lambda_mu 0.2; on the dry road beyond it the rear regains its grip
  // with a large slip angle and the machine falls to the outside.
  const rider::Scenario s =
      rider::load_scenario(test::source_path("scenarios/danger/highside_patch_rear_brake_60kph.toml"));
  runs::RealisticSettings st;
  st.settle_time = runs::kRealisticSettleTime;
  const runs::RunRecord rec = runs::RealisticPlant(st).run(s, {});
  const danger::EventTruth e = danger::event_truth(rec, s.vehicle);
  BOOST_REQUIRE(e.label == danger::EventClass::highside);
  int c_mu_r = -1;
  for (std::size_t i = 0; i < rec.extra_columns.size(); ++i)
    if (rec.extra_columns[i].name == "road_mu_r") c_mu_r = static_cast<int>(i);
  BOOST_REQUIRE(c_mu_r >= 0);
  const double pdy1 = s.vehicle.rear_wheel.mfmc.pdy1;  // lateral peak factor of the dry road
  const double mu_patch = s.road.patches.at(0).friction;
  bool on_patch = false, rear_slid_on_patch = false, left_patch = false;
  double regrip = 0.0;  // largest |F_ry| / (mu_patch pdy1 F_rz) beyond the patch
  for (std::size_t k = 0; k < rec.samples.size() && rec.samples[k].t < e.t_impact; ++k) {
    const runs::Sample& x = rec.samples[k];
    const double mu = x.extras(c_mu_r), Fz = x.extras(runs::icontact::F_rz);
    if (mu < 1.0) on_patch = true;
    if (mu <= mu_patch + 1e-9) rear_slid_on_patch = rear_slid_on_patch || e.saturated_r[k];
    left_patch = left_patch || (on_patch && mu == 1.0);
    // Loaded samples only (F_rz above 500 N, 40 % of the rear's 1.27 kN in the turn): near a lift-off the
    // relaxed force over a vanishing load is no measure of grip.
    if (left_patch && Fz > 500.0) regrip = std::max(regrip, std::abs(x.Z[ix::F_ry]) / (mu_patch * pdy1 * Fz));
  }
  BOOST_TEST(rear_slid_on_patch);  // the rear at or past its peak on the patch
  // Grip regained on the dry road: beyond the patch the rear carries more lateral force than the
  // patch's friction could at the same load (the patch's peak mu_patch pdy1 F_rz) — by a factor of
  // 2 at least, clear of the relaxation and the transition.
  BOOST_TEST_MESSAGE("rear lateral force beyond the patch: up to " << regrip << " times the patch's peak");
  BOOST_TEST(regrip > 2.0);
}
