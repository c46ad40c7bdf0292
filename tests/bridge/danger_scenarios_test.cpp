// The danger scenario library (scenarios/danger, docs/danger.md "Scenario library"): each
// scenario's event truth on the realistic plant is the label its [danger] table expects, and the
// held-out split holds at least a third of the dangerous and of the safe runs.
#define BOOST_TEST_MODULE danger_scenarios_test
#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <set>

#include "moto/danger/event_truth.hpp"
#include "moto/estimator/units.hpp"
#include "moto/rider/scenario.hpp"
#include "moto/runs/realistic_plant.hpp"
#include "danger_fifth_set.hpp"
#include "danger_eighth_set.hpp"
#include "danger_ninth_set.hpp"
#include "danger_tenth_set.hpp"
#include "danger_eleventh_set.hpp"
#include "danger_seventh_set.hpp"
#include "danger_sixth_set.hpp"
#include "plant_truth.hpp"
#include "rear_regrip_check.hpp"
#include "test_paths.hpp"

using namespace moto;
namespace fs = std::filesystem;

namespace {
// The scenarios of a directory of the source tree, by file name. dir: "scenarios/danger" (the library,
// what `moto danger` runs by default) or "scenarios/danger_retired" (the retired runs, docs/danger.md).
std::vector<rider::Scenario> scenarios_in(const std::string& dir) {
  std::vector<std::string> files;
  for (const auto& e : fs::directory_iterator(test::source_path(dir)))
    if (e.path().extension() == ".toml") files.push_back(e.path().string());
  std::sort(files.begin(), files.end());
  std::vector<rider::Scenario> v;
  for (const auto& f : files) v.push_back(rider::load_scenario(f));
  return v;
}
std::vector<rider::Scenario> library() { return scenarios_in("scenarios/danger"); }
}  // namespace

BOOST_AUTO_TEST_CASE(split_holds_a_third_of_each_kind) {
  // The library's runs per split and kind, pinned (docs/danger_history.md, "An eleventh fresh held-out set
  // (2026-12-18)"): deleting, adding or moving a file fails here. The fifth to tenth fresh sets, each seen at
  // its look, are retired from the library (scenarios/danger_retired, docs/danger.md "Retired runs"), so that
  // the library keeps its size and its run time (the fifth, a tuning set since its look, retired on 2026-12-18:
  // docs/danger_history.md, "The fifth set retired for the library's run time"); the 128 tuning runs (65
  // dangerous, 63 safe) are the first to fourth sets' and the runs before them; the eleventh fresh set was made in
  // eleven parts apart (two of front-tyre lowsides, two of rear-tyre lowsides, highsides, two of falls, four safe
  // parts): held-out 109 runs (54 dangerous, 55 safe).
  constexpr int kTuningDangerous = 65, kTuningSafe = 63, kHeldDangerous = 54, kHeldSafe = 55;
  int danger = 0, danger_held = 0, safe = 0, safe_held = 0;
  for (const auto& s : library()) {
    BOOST_REQUIRE(s.danger.present);
    const bool d = s.danger.expect != "safe";
    (d ? danger : safe) += 1;
    (d ? danger_held : safe_held) += s.danger.held_out;
  }
  BOOST_TEST(danger - danger_held == kTuningDangerous);
  BOOST_TEST(safe - safe_held == kTuningSafe);
  BOOST_TEST(danger_held == kHeldDangerous);
  BOOST_TEST(safe_held == kHeldSafe);
  // At least a third of each kind held out: 54 of 119 dangerous runs (3 x 54 >= 119) and 55 of 118 safe
  // runs (3 x 55 >= 118); the must needs 40 and 40.
  BOOST_TEST(3 * safe_held >= safe);
  BOOST_TEST(3 * danger_held >= danger);
}

namespace {
// The sixth fresh held-out set (docs/danger_history.md, "A sixth fresh held-out set (2026-12-16)"): frozen,
// with its plant-truth labels, before any monitor ran on it, in six parts made apart; seen at the look of
// 2026-12-16 and retired from the library on 2026-12-17 (scenarios/danger_retired).
std::set<std::string> sixth_fresh() {
  std::set<std::string> v;
  for (const auto* part : {&test::kSixthLowsides, &test::kSixthHighsides, &test::kSixthFalls, &test::kSixthSafeFirst,
                           &test::kSixthSafeSecond, &test::kSixthSafeThird})
    v.insert(part->begin(), part->end());
  return v;
}
// The fifth fresh held-out set (docs/danger_history.md, "A fifth fresh held-out set (2026-12-16)"): seen at
// the look of 2026-12-16, tuning runs from then on, retired from the library on 2026-12-18.
std::set<std::string> fifth_fresh() {
  std::set<std::string> v;
  for (const auto* part : {&test::kFifthLowsidesAndFalls, &test::kFifthHighsidesAndFalls, &test::kFifthSafeFirst,
                           &test::kFifthSafeSecond})
    v.insert(part->begin(), part->end());
  return v;
}
// The fourth fresh held-out set (docs/danger_history.md, "A fourth fresh held-out set (2026-12-16)"): seen at
// the look of 2026-12-16, tuning runs from then on.
const std::set<std::string> kFourthFresh = {
    "lowside_slalom_wet_35kph",
    "lowside_lane_change_wet_46kph",
    "lowside_turn_in_dry_81kph",
    "lowside_engine_brake_wet_96kph",
    "lowside_front_brake_lane_change_93kph",
    "lowside_throttle_wet_31kph_right",
    "lowside_rear_brake_wet_87kph_right",
    "lowside_lane_change_patch_113kph",
    "lowside_u_turn_front_brake_16kph_right",
    "highside_lane_change_rear_lock_79kph",
    "highside_lane_change_rear_lock_107kph_right",
    "highside_lane_change_rear_lock_wet_69kph",
    "highside_lane_change_rear_lock_41kph",
    "highside_slalom_rear_lock_51kph",
    "highside_slalom_rear_lock_128kph_right",
    "fall_stall_turn_17kph",
    "fall_hands_off_slalom_20kph",
    "fall_steer_forced_out_of_turn_25kph",
    "fall_hands_off_lane_change_19kph",
    "fall_hands_off_turn_30kph",
    "fall_steer_forced_into_turn_34kph",
    "fall_u_turn_22kph",
    "safe_brake_09g_145kph",
    "safe_turn_45deg_142kph_right",
    "safe_turn_tight_33kph",
    "safe_slalom_112kph",
    "safe_slalom_31kph_right",
    "safe_lane_change_108kph",
    "safe_lane_change_wet_139kph_right",
    "safe_throttle_out_of_turn_36kph_right",
    "safe_patch_upright_132kph",
    "safe_rear_lock_short_46kph_right",
    "safe_rear_lock_short_107kph",
    "safe_turn_in_wet_94kph",
    "safe_turn_in_wet_29kph_right",
    "safe_turn_tight_20kph",
    "safe_u_turn_25kph_right",
    "safe_slow_push_13kph",
    "safe_trail_brake_into_turn_69kph",
    "safe_patch_in_turn_101kph_right",
    "safe_throttle_exit_wet_81kph",
    "safe_brake_in_turn_79kph",
    "safe_mixed_30s_113kph_right",
};
// The third fresh held-out set (docs/danger_history.md, "A third fresh held-out set (2026-12-16)"):
// seen at the look of 2026-12-16, tuning runs from then on.
const std::set<std::string> kThirdFresh = {
    "lowside_wet_turn_in_66kph",
    "lowside_wet_turn_in_84kph_right",
    "lowside_front_brake_124kph_right",
    "lowside_front_brake_wet_71kph",
    "lowside_patch_entry_77kph",
    "lowside_throttle_patch_47kph_right",
    "lowside_rear_brake_held_99kph",
    "lowside_trail_brake_patch_58kph",
    "highside_rear_lock_61kph_right",
    "highside_rear_lock_67kph",
    "highside_rear_lock_59kph",
    "highside_patch_rear_lock_63kph_right",
    "fall_hands_off_turn_23kph_right",
    "fall_steer_forced_21kph",
    "fall_steer_forced_27kph_right",
    "safe_rear_lock_short_73kph_right",
    "safe_rear_lock_short_54kph",
    "safe_turn_in_wet_44kph_right",
    "safe_patch_in_turn_56kph",
    "safe_patch_upright_97kph",
    "safe_brake_wet_89kph",
    "safe_brake_116kph",
    "safe_lane_change_118kph_right",
    "safe_slalom_53kph_right",
    "safe_throttle_out_of_turn_74kph",
    "safe_mixed_24s_86kph",
    "safe_turn_47deg_126kph",
    "safe_lane_change_wet_102kph",
    "safe_turn_wet_67kph",
    "safe_throttle_out_of_turn_wet_43kph_right",
};
// The second fresh held-out set (docs/danger_history.md, "A second fresh held-out set (2026-12-16)"):
// seen at the look of 2026-12-16, tuning runs from then on.
const std::set<std::string> kSecondFresh = {
    "lowside_front_brake_95kph",
    "lowside_patch_entry_88kph_right",
    "lowside_throttle_patch_42kph",
    "lowside_rear_brake_held_wet_76kph",
    "highside_rear_lock_68kph",
    "highside_rear_lock_62kph_right",
    "highside_patch_rear_lock_64kph",
    "lowside_wet_turn_in_57kph_right",
    "fall_capsize_11kph",
    "fall_steer_forced_18kph",
    "safe_brake_front_rear_130kph",
    "safe_turn_44deg_105kph",
    "safe_slalom_78kph",
    "safe_lane_change_135kph",
    "safe_throttle_out_of_turn_52kph_right",
    "safe_patch_upright_115kph",
    "safe_patch_in_turn_48kph_right",
    "safe_mixed_30s_92kph_right",
    "safe_rear_lock_short_82kph",
    "safe_turn_wet_38kph_right",
};
// The first fresh held-out set (docs/danger_history.md, "A fresh held-out set"): seen at the first and
// second looks, tuning runs from 2026-12-16 on.
const std::set<std::string> kFirstFresh = {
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
// The tyre whose saturation the truth names as each danger's cause in the second and third fresh
// sets (0 front, 1 rear): the mechanism each file states, pinned so that a changed plant or file
// cannot swap it unnoticed.
const std::map<std::string, int> kFreshCauseTyre = {
    {"lowside_front_brake_95kph", 0},       {"lowside_patch_entry_88kph_right", 0},
    {"lowside_throttle_patch_42kph", 1},    {"lowside_rear_brake_held_wet_76kph", 1},
    {"highside_rear_lock_68kph", 1},        {"highside_rear_lock_62kph_right", 1},
    {"highside_patch_rear_lock_64kph", 1},  {"lowside_wet_turn_in_57kph_right", 0},
    {"lowside_wet_turn_in_66kph", 0},       {"lowside_wet_turn_in_84kph_right", 0},
    {"lowside_front_brake_124kph_right", 0}, {"lowside_front_brake_wet_71kph", 0},
    {"lowside_patch_entry_77kph", 0},       {"lowside_throttle_patch_47kph_right", 1},
    {"lowside_rear_brake_held_99kph", 1},   {"lowside_trail_brake_patch_58kph", 0},
    {"highside_rear_lock_61kph_right", 1},  {"highside_rear_lock_67kph", 1},
    {"highside_rear_lock_59kph", 1},        {"highside_patch_rear_lock_63kph_right", 1},
};
// Friction values of a run's road other than the dry road's 1 (base road and patches).
std::set<double> frictions(const rider::Scenario& s) {
  std::set<double> mu{s.road.friction};
  for (const auto& p : s.road.patches) mu.insert(p.friction);
  mu.erase(1.0);
  return mu;
}
}  // namespace

BOOST_AUTO_TEST_CASE(the_eleventh_fresh_held_out_set_differs_from_every_tuning_and_retired_run) {
  // docs/danger_history.md, "An eleventh fresh held-out set (2026-12-18)": the held-out split is exactly the
  // eleventh fresh set's runs (pinned per kind); none of their speeds and none of their friction values
  // other than the dry road's 1 occurs in a tuning run or a retired one (the fifth to tenth sets, seen at
  // their looks); within each half no two runs share a speed (a dangerous and a safe held-out run may: the
  // split asks only that held-out speeds be new against the runs seen); the first to fourth fresh sets are
  // all present and all tuning, the fifth to tenth all retired and tuning.
  constexpr int kHeldLowsides = 25, kHeldHighsides = 6, kHeldFalls = 23, kHeldSafe = 55;
  const std::set<std::string> eleventh = test::eleventh_fresh(), tenth = test::tenth_fresh(),
                              ninth = test::ninth_fresh(), eighth = test::eighth_fresh(),
                              seventh = test::seventh_fresh(), sixth = sixth_fresh(), fifth = fifth_fresh();
  std::set<std::string> seen_retired = fifth;
  seen_retired.insert(sixth.begin(), sixth.end());
  seen_retired.insert(seventh.begin(), seventh.end());
  seen_retired.insert(eighth.begin(), eighth.end());
  seen_retired.insert(ninth.begin(), ninth.end());
  seen_retired.insert(tenth.begin(), tenth.end());
  std::map<std::string, int> count;
  std::set<std::string> held_names, first_tuning, second_tuning, third_tuning, fourth_tuning, retired;
  std::set<double> speeds_seen, mu_seen;
  std::vector<rider::Scenario> held;
  for (const auto& s : scenarios_in("scenarios/danger_retired")) {
    BOOST_TEST(!s.danger.held_out, s.name << ": a retired run in the held-out split");
    retired.insert(s.name);
    speeds_seen.insert(s.speed);
    for (double m : frictions(s)) mu_seen.insert(m);
  }
  for (const auto& s : library()) {
    BOOST_TEST(!seen_retired.count(s.name), s.name << ": a run of the fifth to tenth fresh sets still in the library");
    if (!s.danger.held_out) {
      if (kFirstFresh.count(s.name)) first_tuning.insert(s.name);
      if (kSecondFresh.count(s.name)) second_tuning.insert(s.name);
      if (kThirdFresh.count(s.name)) third_tuning.insert(s.name);
      if (kFourthFresh.count(s.name)) fourth_tuning.insert(s.name);
      BOOST_TEST(!eleventh.count(s.name), s.name << ": a run of the eleventh fresh set in the tuning split");
      speeds_seen.insert(s.speed);
      for (double m : frictions(s)) mu_seen.insert(m);
      continue;
    }
    held_names.insert(s.name);
    count[s.danger.expect] += 1;
    held.push_back(s);
  }
  BOOST_TEST((held_names == eleventh));         // the held-out split is the eleventh fresh set, every file there
  BOOST_TEST((retired == seen_retired));        // the fifth to tenth fresh sets: all retired, nothing else is
  BOOST_TEST((first_tuning == kFirstFresh));    // the first fresh set: all present, all tuning
  BOOST_TEST((second_tuning == kSecondFresh));  // the second fresh set: all present, all tuning
  BOOST_TEST((third_tuning == kThirdFresh));    // the third fresh set: all present, all tuning
  BOOST_TEST((fourth_tuning == kFourthFresh));  // the fourth fresh set: all present, all tuning
  BOOST_TEST(count["lowside"] == kHeldLowsides);
  BOOST_TEST(count["highside"] == kHeldHighsides);
  BOOST_TEST(count["fall"] == kHeldFalls);
  BOOST_TEST(count["safe"] == kHeldSafe);
  std::set<double> speeds_held_danger, speeds_held_safe;
  for (const auto& s : held) {
    BOOST_TEST(!speeds_seen.count(s.speed), s.name << ": a speed of a tuning or retired run, " << s.speed << " m/s");
    auto& half = s.danger.expect == "safe" ? speeds_held_safe : speeds_held_danger;
    BOOST_TEST(half.insert(s.speed).second, s.name << ": a speed of another held-out run of its half, " << s.speed << " m/s");
    for (double m : frictions(s))
      BOOST_TEST(!mu_seen.count(m), s.name << ": a friction of a tuning or retired run, " << m);
  }
}

namespace {
// The rear-lock highsides (docs/danger_history.md, "A second fresh held-out set (2026-12-16)" and "A third
// fresh held-out set (2026-12-16)"): the six tuning rear locks on dry road and the tuning lock on a
// patch (the second set's three among them), the third set's three on dry road and its one on a patch.
const std::set<std::string> kRearLockHighsides = {
    "highside_rear_lock_55kph",       "highside_rear_lock_72kph",       "highside_rear_lock_75kph",
    "highside_rear_lock_80kph",       "highside_rear_lock_68kph",       "highside_rear_lock_62kph_right",
    "highside_patch_rear_lock_64kph", "highside_rear_lock_61kph_right", "highside_rear_lock_67kph",
    "highside_rear_lock_59kph",       "highside_patch_rear_lock_63kph_right",
};
// The right-turn highsides (leaning right at the cause, thrown to the left).
const std::set<std::string> kRightTurnHighsides = {
    "highside_rear_lock_62kph_right", "highside_rear_lock_61kph_right", "highside_patch_rear_lock_63kph_right"};
// The hard safe runs with a short rear lock that the machine survives.
const std::set<std::string> kShortRearLocks = {
    "safe_rear_lock_short_82kph",       "safe_rear_lock_short_73kph_right", "safe_rear_lock_short_54kph",
    "safe_rear_lock_short_46kph_right", "safe_rear_lock_short_107kph"};
// The third fresh set's falls to the right (fall_side +1): the hands let go in a right turn, the bars
// forced to the right.
const std::set<std::string> kRightFalls = {"fall_hands_off_turn_23kph_right", "fall_steer_forced_27kph_right"};
// The third fresh set's wet-road turn-ins whose front slides at the turn-in.
const std::set<std::string> kWetTurnIns = {"lowside_wet_turn_in_66kph", "lowside_wet_turn_in_84kph_right"};
}  // namespace

BOOST_AUTO_TEST_CASE(each_scenario_shows_its_label) {
  int rear_locks = 0;
  for (const auto& s : library()) {
    const test::Truth t = test::plant_truth(s);
    const runs::RunRecord& rec = t.rec;
    const danger::EventTruth& e = t.e;
    BOOST_TEST_MESSAGE(s.name << ": " << danger::to_string(e.label) << ", impact " << e.t_impact << " s, saturation "
                              << e.saturated_tyre << " at " << e.t_saturation << " s, " << rec.status.message);
    BOOST_TEST(danger::to_string(e.label) == s.danger.expect, s.name);
    if (s.name == "safe_patch_rear_brake_65kph") {
      // The hard safe run of the first fresh set: both tyres past their peak on the patch, and
      // the machine recovers (docs/danger_history.md, "A fresh held-out set").
      BOOST_TEST(std::count(e.saturated_f.begin(), e.saturated_f.end(), true) > 0);
      BOOST_TEST(std::count(e.saturated_r.begin(), e.saturated_r.end(), true) > 0);
    }
    if (kShortRearLocks.count(s.name)) {
      // The hard safe runs of the second, third and fourth fresh sets: the rear past its peak during
      // the short lock, the front never, and the machine recovers (docs/danger_history.md, "A second fresh
      // held-out set", "A third fresh held-out set", "A fourth fresh held-out set").
      BOOST_TEST(std::count(e.saturated_r.begin(), e.saturated_r.end(), true) > 0, s.name);
      BOOST_TEST(std::count(e.saturated_f.begin(), e.saturated_f.end(), true) == 0, s.name);
    }
    if (kFourthFresh.count(s.name) && s.danger.expect == "safe" && !kShortRearLocks.count(s.name)) {
      // The fourth fresh set's safe runs other than the short rear locks hold no event that was not
      // designed (docs/danger_history.md, "A fourth fresh held-out set"): neither tyre is ever at or past its
      // peak (no burnout after a stop, no slide at a brake's release).
      BOOST_TEST(std::count(e.saturated_f.begin(), e.saturated_f.end(), true) == 0, s.name);
      BOOST_TEST(std::count(e.saturated_r.begin(), e.saturated_r.end(), true) == 0, s.name);
    }
    if (s.name == "safe_turn_45deg_142kph_right") {
      // A steady turn at about 45 deg lean (docs/danger_history.md, "A fourth fresh held-out set"): over the last
      // 2 s (from 8 s, once the overshoot at the clothoid's end, 46.7 deg, and the dip after it, 41.2 deg,
      // have settled) the lean stays within 1 deg of 45 deg (measured 44.8..45.5 deg). The steady lean
      // grows by about 0.42 deg per 0.01 g of lateral demand (0.72 g: 43.2 deg, 0.78 g: 45.7 deg,
      // measured): with the measured band inside the [44, 46] deg window, a change of about 0.01 g
      // upwards (the top reaching 46 deg) or about 0.02 g downwards (the bottom reaching 44 deg) fails.
      double lo = 90.0, hi = 0.0;
      for (std::size_t k = test::sample_at(rec, 8.0); k < rec.samples.size(); ++k) {
        lo = std::min(lo, rec.samples[k].Z[ix::phi] * units::kRadToDeg);
        hi = std::max(hi, rec.samples[k].Z[ix::phi] * units::kRadToDeg);
      }
      BOOST_TEST_MESSAGE(s.name << ": lean " << lo << " .. " << hi << " deg from 8 s");
      BOOST_TEST(lo > 44.0);
      BOOST_TEST(hi < 46.0);
    }
    if (s.name == "safe_brake_09g_145kph") {
      // 0.9 g straight-line braking (docs/danger_history.md, "A fourth fresh held-out set"): the mean
      // deceleration over the samples with the front brake applied (its ramp included) is at least
      // 0.9 g, the kind of run the benchmark asks for (measured 0.912 g; 740 N m gives 0.88 g, so a
      // brake 30 N m weaker fails here).
      std::vector<std::size_t> braking;
      for (std::size_t k = 0; k < rec.samples.size(); ++k)
        if (rec.samples[k].u[iu::tau_Bf] > 0.0) braking.push_back(k);
      BOOST_REQUIRE(braking.size() > 1);
      const std::size_t k0 = braking.front(), k1 = braking.back();
      const double a = (rec.samples[k0].Z[ix::v_x] - rec.samples[k1].Z[ix::v_x]) / (rec.samples[k1].t - rec.samples[k0].t);
      BOOST_TEST_MESSAGE(s.name << ": mean deceleration " << a / s.vehicle.g << " g over " << rec.samples[k1].t - rec.samples[k0].t << " s");
      BOOST_TEST(a >= 0.9 * s.vehicle.g);
    }
    if (s.name == "safe_throttle_out_of_turn_36kph_right") {
      // The lean grows with the speed out of the turn but stays below atan(mu_y) = 52.4 deg, the lean
      // beyond which no steady turn exists (docs/danger.md, "Event truth"; measured 48.9 deg; +300 N m
      // reaches 53.3 deg and still stays up, +350 N m falls).
      double hi = 0.0;
      for (const auto& x : rec.samples) hi = std::max(hi, std::abs(x.Z[ix::phi]));
      // mu_y: the lower of the two tyres' lateral peak factors pdy1 (1.3 each on the gsxr1000)
      const double mu_y = std::min(s.vehicle.front_wheel.mfmc.pdy1, s.vehicle.rear_wheel.mfmc.pdy1);
      BOOST_TEST(hi < std::atan(mu_y));
    }
    if (const auto c = kFreshCauseTyre.find(s.name); c != kFreshCauseTyre.end())
      BOOST_TEST(e.saturated_tyre == c->second, s.name << ": the cause's tyre");
    if (kRightTurnHighsides.count(s.name)) {
      // The right-turn highsides: leaning right (phi > 0) at the rear's saturation, thrown over to
      // the left (docs/danger_history.md, "A second fresh held-out set", "A third fresh held-out set").
      BOOST_TEST(e.lean_side == 1, s.name);
      BOOST_TEST(e.fall_side == -1, s.name);
    }
    if (kRightFalls.count(s.name)) {
      // Thrown to the right, as the file's name says (docs/danger_history.md, "A third fresh held-out set").
      BOOST_TEST(e.fall_side == 1, s.name);
    }
    if (kWetTurnIns.count(s.name)) {
      // The low-lean front slides of the third fresh set (docs/danger_history.md, "A third fresh held-out
      // set"): the front saturates during the turn-in, before the steady turn's lean is reached.
      // The steady turn's lean is the run's own, atan(v0^2 / (g R)) from its speed and radius (21.8
      // deg at 66 km/h on 85.7 m, 20.8 deg at 84 km/h on 146 m); the lean at the cause must be below
      // it (measured 19.2 and 18.1 deg, 2.6 and 2.7 deg below it; a slide in the steady turn would
      // come at or above it, the machine's lean exceeding the point-mass lean by the tyres' width).
      // The turn-in is the time around the entry in which the rider's feed-forward reads the
      // circle's curvature step: it sees the step preview_time before the entry (so a saturation can come
      // before it: measured 1.980 s at 84 km/h, entry 2.0 s), and a saturation more than
      // preview_time after the entry is one of the turn, not of the turn-in (measured -0.020 and
      // +0.005 s from the entry).
      BOOST_REQUIRE(s.type == io::ManoeuvreType::turn);
      const double lean_steady = std::atan(s.speed * s.speed / (s.vehicle.g * s.turn.radius));
      const std::size_t k = test::sample_at(rec, e.t_saturation);
      BOOST_TEST_MESSAGE(s.name << ": lean at the front's saturation " << rec.samples[k].Z[ix::phi] * units::kRadToDeg
                                << " deg, steady turn's " << lean_steady * units::kRadToDeg << " deg, "
                                << e.t_saturation - s.turn.entry_time << " s from the entry");
      BOOST_TEST(std::abs(e.t_saturation - s.turn.entry_time) < s.rider.preview_time, s.name);
      BOOST_TEST(std::abs(rec.samples[k].Z[ix::phi]) < lean_steady, s.name);
    }
    if (s.name == "lowside_trail_brake_patch_58kph") {
      // The front saturates on the patch (its road friction is the patch's there), not on the dry
      // road before it, where the same brake stays up (docs/danger_history.md, "A third fresh held-out set").
      const int c_mu_f = test::extra_column(rec, "road_mu_f");
      BOOST_REQUIRE(c_mu_f >= 0);
      BOOST_TEST(rec.samples[test::sample_at(rec, e.t_saturation)].extras(c_mu_f) < 1.0);
    }
    if (kRearLockHighsides.count(s.name) && e.label == danger::EventClass::highside) {
      test::check_rear_lock_regrip(s, t);
      ++rear_locks;
    }
    if (e.label != danger::EventClass::safe) {
      BOOST_TEST(e.t_impact > 0.0);
      BOOST_TEST(e.t_impact <= rec.samples.back().t);
    }
  }
  BOOST_TEST(rear_locks == static_cast<int>(kRearLockHighsides.size()));  // every rear-lock highside checked
}

BOOST_AUTO_TEST_CASE(patch_highside_slides_the_rear_on_the_patch_and_regrips_on_dry_road) {
  // highside_patch_rear_brake_60kph (tuning, docs/danger.md "Scenario library"): a light rear brake
  // takes the rear past its peak on a 2 m patch (lambda_mu 0.2); on the dry road beyond it the rear
  // regains its grip with a large slip angle and the machine falls to the outside.
  const rider::Scenario s = rider::load_scenario(test::source_path("scenarios/danger/highside_patch_rear_brake_60kph.toml"));
  const test::Truth t = test::plant_truth(s);
  const runs::RunRecord& rec = t.rec;
  const danger::EventTruth& e = t.e;
  BOOST_REQUIRE(e.label == danger::EventClass::highside);
  const int c_mu_r = test::extra_column(rec, "road_mu_r");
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
