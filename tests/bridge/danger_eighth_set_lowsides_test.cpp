// The lowsides of the eighth fresh held-out set (docs/danger_history.md, "An eighth fresh held-out set
// (2026-12-17)", "Lowsides"): what each file states about its plant truth and that its main input lies inside the
// band measured around it. Plant truth only (the realistic plant as `moto danger` runs it, and event_truth); no
// monitor, no estimator. 28 plant runs: the 20 files, and eight of them with one thing taken away (the
// throttle-on-patch file without its patch, the late rider with the default preview, the mixed lane change
// without its throttle, the rider's drive after a brake without the brake, the two rider's rear brakes after a
// throttle held off from the throttle's end, the two bar pushes without their push), each of which stays
// up.
// Seen at the eighth look (2026-12-17) and retired from the library on 2026-12-18: the files live in
// scenarios/danger_retired, tuning runs that `moto danger` runs only when asked (docs/danger.md, "Retired runs").
#define BOOST_TEST_MODULE danger_eighth_set_lowsides_test
#include <boost/test/unit_test.hpp>

#include <cmath>
#include <map>
#include <set>
#include <string>

#include "danger_eighth_set_lowsides.hpp"
#include "moto/estimator/units.hpp"
#include "plant_truth.hpp"
#include "scenario_inputs.hpp"
#include "test_paths.hpp"

using namespace moto;

namespace {
// How the lowside comes about, as each file states it; each has its check in the loop.
enum class Mech {
  front_brake,     // a front brake at lean: braking at the cause (tau_Bf > 0, kappa_f < 0), locked before the impact
  rear_brake,      // a held rear brake: braking at the cause, the rear locked and past its peak while locked
  throttle_patch,  // drive torque added on a patch: the rear driven (kappa_r > 0) at the cause, on the patch
  throttle_spin,   // drive torque added on a wet road, no patch: the rear driven at the cause and spun (kappa_r > 1)
  rider_drive,     // no drive torque scripted: the rider's speed loop drives the rear past its peak on the wet patch
  rider_brake,     // no brake torque scripted: the rider's speed loop brakes the rear after an added throttle and locks it
  patch,           // a patch met at lean: the cause's tyre on the lowest patch, no brake or drive action at the cause
  wet,             // a wet road, no action: neither tyre braked nor driven at the cause
  bar_push,        // a bar torque added to the rider's: no brake or drive scripted, the front past its peak
};
// The one thing taken away in the file's second run, which stays up (measured; docs/danger_history.md, the part's
// table): it shows what the file's mechanism needs.
enum class Without { nothing, patch, preview, throttle, brake, rider_rear_brake_after_throttle, push };
struct Expected {
  int tyre, side;  // cause tyre (0 front, 1 rear); side leaned to at the cause and fallen to (+1 right, -1 left)
  Mech mech;
  test::InputKey key;  // the main input the band is measured on
  double lo, hi;   // the measured band of the main input, inclusive [N m or -]: the same label, tyre and side at both ends
  Without without = Without::nothing;
};
using K = test::InputKey;
// The bands (docs/danger_history.md, the part's table, which also says what lies beyond each end).
const std::map<std::string, Expected> kRuns = {
    {"lowside_front_brake_short_lane_change_exit_wet_108p51kph_right", {0, 1, Mech::front_brake, K::front_brake_set_Nm, 700, 1200}},
    {"lowside_front_brake_long_clothoid_131p41kph", {0, -1, Mech::front_brake, K::front_brake_set_Nm, 900, 1600}},
    {"lowside_front_brake_slalom_second_cycle_63p71kph", {0, -1, Mech::front_brake, K::front_brake_set_Nm, 1200, 2500}},
    {"lowside_mixed_lane_change_throttle_wet_37p21kph",
     {1, -1, Mech::throttle_spin, K::throttle_added_Nm, 550, 1100, Without::throttle}},
    {"lowside_patch_cosine_lane_change_57p61kph_right", {0, 1, Mech::patch, K::sole_patch_mu, 0.2501, 0.3501}},
    {"lowside_patch_hard_turn_74p61kph_right", {0, 1, Mech::patch, K::sole_patch_mu, 0.3501, 0.5001}},
    {"lowside_patch_slalom_second_cycle_88p91kph", {0, -1, Mech::patch, K::sole_patch_mu, 0.2001, 0.4001}},
    {"lowside_rider_drive_after_brake_wet_61p41kph",
     {1, -1, Mech::rider_drive, K::front_brake_set_Nm, 350, 600, Without::brake}},
    // Added after the review: the rider's own rear brake after a throttle (the band's throttle; +450 N m stays up).
    {"lowside_rider_rear_brake_after_throttle_71p81kph",
     {1, -1, Mech::rider_brake, K::throttle_added_Nm, 500, 1000, Without::rider_rear_brake_after_throttle}},
    {"lowside_rider_rear_brake_steady_turn_86p51kph_right",
     {1, 1, Mech::rider_brake, K::throttle_added_Nm, 500, 1000, Without::rider_rear_brake_after_throttle}},
    {"lowside_rear_brake_across_turn_in_58p91kph", {1, -1, Mech::rear_brake, K::rear_brake_set_Nm, 500, 1200}},
    {"lowside_rear_brake_long_clothoid_wet_78p21kph", {1, -1, Mech::rear_brake, K::rear_brake_set_Nm, 360, 840}},
    {"lowside_rear_brake_low_lean_142p71kph_right", {1, 1, Mech::rear_brake, K::rear_brake_set_Nm, 540, 1260}},
    {"lowside_rear_brake_squeeze_92p81kph_right", {1, 1, Mech::rear_brake, K::rear_brake_set_Nm, 600, 1400}},
    {"lowside_rear_brake_slalom_68p31kph", {1, -1, Mech::rear_brake, K::rear_brake_set_Nm, 500, 1300}},
    // The throttle-on-patch bands are those in which the patch is needed: the file without its patch stays up at the
    // file's torque and at the band's upper end (measured).
    {"lowside_throttle_patch_lane_change_exit_53p41kph_right",
     {1, 1, Mech::throttle_patch, K::throttle_added_Nm, 400, 600, Without::patch}},
    {"lowside_wet_cosine_lane_change_122p31kph_right", {0, 1, Mech::wet, K::wet_road_mu, 0.2501, 0.3501}},
    {"lowside_wet_turn_in_short_preview_44p81kph_right", {0, 1, Mech::wet, K::wet_road_mu, 0.4501, 0.6001, Without::preview}},
    // Added after the review (second round): a bar push added to the rider's steering (the band's push in N m, signed
    // as the file writes it; -40 N m and no push stay up).
    {"lowside_bar_push_wet_turn_66p31kph", {0, -1, Mech::bar_push, K::push_Nm, -130, -50, Without::push}},
    {"lowside_bar_push_lane_change_wet_77p41kph_right", {0, 1, Mech::bar_push, K::push_Nm, 100, 150, Without::push}},
};
// s with the one thing of w taken away.
rider::Scenario without(rider::Scenario s, Without w) {
  switch (w) {
    case Without::nothing: break;
    case Without::patch: s.road.patches.clear(); break;
    case Without::preview: s.rider.preview_time = rider::RiderOptions{}.preview_time; break;
    case Without::throttle:
      for (auto& a : s.input_events)
        if (a.input == iu::tau_D && a.add) a.value = 0.0;
      break;
    case Without::brake:
      for (auto& a : s.input_events)
        if (a.input == iu::tau_Bf) a.value = 0.0;
      break;
    case Without::push:
      for (auto& a : s.input_events)
        if (a.input == iu::tau && a.add) a.value = 0.0;
      break;
    case Without::rider_rear_brake_after_throttle: {
      // The rider coasts after the throttle: the rear brake set to 0 N m from the station v0 (at_time + duration) of
      // the added throttle to past the run's end, as the file's header measured it.
      for (const auto& a : s.input_events)
        if (a.input == iu::tau_D && a.add && a.value > 0.0) {
          s.input_events.push_back({iu::tau_Br, a.station + s.speed * a.duration, s.duration, 0.0, 0.0, false});
          break;
        }
      break;
    }
  }
  return s;
}
// The part's speeds have two decimals, the last one 1 and the first one not 0 (docs/danger_history.md, "An eighth
// fresh held-out set (2026-12-17)": the part's digit; no run seen before this set has a second decimal).
bool has_part_digit(double kph) {
  const double hundredths = std::round(kph * 100.0);
  const long h = static_cast<long>(hundredths);
  return std::abs(hundredths - kph * 100.0) < 1e-6 && h % 10 == 1 && (h / 10) % 10 != 0;
}
}  // namespace

BOOST_AUTO_TEST_CASE(the_part_lists_exactly_these_runs) {
  std::set<std::string> names;
  for (const auto& [name, x] : kRuns) names.insert(name);
  BOOST_TEST((names == test::kEighthLowsides));
  BOOST_TEST(names.size() == 20u);
}

BOOST_AUTO_TEST_CASE(each_run_shows_what_its_file_states) {
  std::set<long> speeds;
  int right = 0;
  for (const auto& [name, x] : kRuns) {
    const rider::Scenario s = rider::load_scenario(test::source_path("scenarios/danger_retired/" + name + ".toml"));
    BOOST_TEST(!s.danger.held_out, name);  // seen at the eighth look, retired from the library (docs/danger.md, "Retired runs")
    BOOST_TEST(s.danger.expect == "lowside", name);
    const double kph = s.speed * 3.6;
    BOOST_TEST(has_part_digit(kph), name << ": " << kph << " km/h");
    BOOST_TEST(speeds.insert(std::lround(kph * 100.0)).second, name << ": a second run at " << kph << " km/h");
    // The library's run time: 4..8 s a run (docs/danger_history.md, the set's protocol).
    BOOST_TEST((s.duration >= 4.0 && s.duration <= 8.0), name);
    const double input = test::scenario_input(s, x.key);
    BOOST_TEST((input >= x.lo && input <= x.hi),
               name << ": main input " << input << " outside its measured band [" << x.lo << ", " << x.hi << "]");

    const test::Truth truth = test::plant_truth(s);
    const runs::RunRecord& rec = truth.rec;
    const danger::EventTruth& e = truth.e;
    BOOST_TEST((e.label == danger::EventClass::lowside), name << ": " << danger::to_string(e.label));
    BOOST_TEST(e.saturated_tyre == x.tyre, name << ": the cause's tyre");
    BOOST_TEST(e.lean_side == x.side, name << ": the side leaned to at the cause");
    BOOST_TEST(e.fall_side == x.side, name << ": the side fallen to");
    right += e.fall_side > 0;
    BOOST_TEST_REQUIRE(e.t_impact > 0.0, name);
    BOOST_TEST(e.t_impact < s.duration, name);
    // No wheel turns backwards before the impact (test::kBackwardsSlack).
    const test::SlipExtremes sx = test::slip_extremes(rec, e.t_impact);
    BOOST_TEST(sx.kf_min >= -1.0 - test::kBackwardsSlack, name << ": the front turns backwards");
    BOOST_TEST(sx.kr_min >= -1.0 - test::kBackwardsSlack, name << ": the rear turns backwards");
    const auto& c = rec.samples[test::sample_at(rec, e.t_saturation)];
    // The rear locked (kappa_r <= -0.9) and past its peak while locked, on the road's own friction (rear_lock).
    const auto locked_rear = [&] {
      const int c_mu_r = test::extra_column(rec, "road_mu_r");
      BOOST_TEST_REQUIRE(c_mu_r >= 0);
      const test::RearLock lock = test::rear_lock(rec, e, s.vehicle.rear_wheel.mfmc.pdy1, c_mu_r);
      // s.name, not name: a structured binding cannot be captured in C++17.
      BOOST_TEST(lock.locked, s.name << ": the rear never locks");
      BOOST_TEST(lock.past_peak, s.name << ": the rear not past its peak while locked");
      return lock;
    };
    const double kappa_f = c.extras(runs::icontact::kappa_f), kappa_r = c.extras(runs::icontact::kappa_r);
    BOOST_TEST_MESSAGE(name << ": cause tyre " << e.saturated_tyre << " at " << e.t_saturation << " s, lean "
                            << c.Z[ix::phi] / units::kDeg << " deg, impact " << e.t_impact << " s; kappa_f in ["
                            << sx.kf_min << ", " << sx.kf_max << "], kappa_r in [" << sx.kr_min << ", " << sx.kr_max
                            << "] before the impact; at the cause kappa_f " << kappa_f << ", kappa_r " << kappa_r
                            << ", u = [" << c.u.transpose() << "] N m");
    // The lowest patch's friction under a tyre at the cause: below the edge's midpoint between it and the road's.
    const auto on_patch = [&](const char* column) {
      const int col = test::extra_column(rec, column);
      BOOST_TEST_REQUIRE(col >= 0);
      return c.extras(col) < 0.5 * (test::scenario_input(s, K::patch_mu) + s.road.friction);
    };
    switch (x.mech) {
      case Mech::front_brake:
        // The front brakes at the cause and locks before the impact (kappa_f <= -0.9, test::slip_extremes): the
        // brake's torque beyond what the road carries.
        BOOST_TEST(c.u[iu::tau_Bf] > 0.0, name);
        BOOST_TEST(kappa_f < 0.0, name);
        BOOST_TEST(sx.front_locked, name << ": the front never locks");
        break;
      case Mech::rear_brake: {
        BOOST_TEST(c.u[iu::tau_Br] > 0.0, name);
        BOOST_TEST(kappa_r < 0.0, name);
        const test::RearLock lock = locked_rear();
        BOOST_TEST(rec.samples[lock.k_end].u[iu::tau_Br] > 0.0, name << ": the lock released");
        break;
      }
      case Mech::throttle_patch:
        BOOST_TEST(c.u[iu::tau_D] > 0.0, name);
        BOOST_TEST(kappa_r > 0.0, name);
        BOOST_TEST(c.u[iu::tau_Bf] == 0.0, name);
        BOOST_TEST(on_patch("road_mu_r"), name << ": the rear not on the patch at the cause");
        break;
      case Mech::throttle_spin:
        // Spun: kappa_r > 1, the wheel at twice the road speed, ten times the dry tyre's peak slip (about 0.1).
        BOOST_TEST(c.u[iu::tau_D] > 0.0, name);
        BOOST_TEST(kappa_r > 0.0, name);
        BOOST_TEST(sx.kr_max > 1.0, name << ": the rear does not spin");
        BOOST_TEST(s.road.patches.empty(), name);
        break;
      case Mech::rider_drive:
        // The rider's own drive: no drive torque scripted, the brake released, the rear driven on the wet patch and
        // spun (kappa_r > 1, as throttle_spin).
        for (const auto& a : s.input_events) BOOST_TEST(!(a.input == iu::tau_D && a.value > 0.0), name);
        BOOST_TEST(c.u[iu::tau_D] > 0.0, name);
        BOOST_TEST(c.u[iu::tau_Bf] == 0.0, name);
        BOOST_TEST(kappa_r > 0.0, name);
        BOOST_TEST(sx.kr_max > 1.0, name << ": the rear does not spin");
        BOOST_TEST(on_patch("road_mu_r"), name << ": the rear not on the wet patch at the cause");
        break;
      case Mech::rider_brake: {
        // The rider's own rear brake: no brake torque scripted, the throttle over at the cause (the rider's drive 0),
        // the rear braked and locked past its peak while locked (as rear_brake).
        for (const auto& a : s.input_events) BOOST_TEST(!(a.input == iu::tau_Br || a.input == iu::tau_Bf), name);
        BOOST_TEST(c.u[iu::tau_D] == 0.0, name);
        BOOST_TEST(c.u[iu::tau_Br] > 0.0, name);
        BOOST_TEST(kappa_r < 0.0, name);
        locked_rear();
        break;
      }
      case Mech::patch:
        BOOST_TEST(on_patch(x.tyre == 0 ? "road_mu_f" : "road_mu_r"), name << ": the cause's tyre not on the patch");
        BOOST_TEST(c.u[iu::tau_Bf] == 0.0, name);
        BOOST_TEST(c.u[iu::tau_Br] == 0.0, name);
        break;
      case Mech::wet:
        // No action: the rider alone on the wet road. Neither tyre braked nor driven at the cause: |kappa| < 0.05,
        // half the dry tyre's peak slip (about 0.1) and above the rider's own drive and braking at a few 0.001
        // (printed above).
        BOOST_TEST(s.input_events.empty(), name);
        BOOST_TEST(s.road.patches.empty(), name);
        BOOST_TEST(s.road.friction < 1.0, name);
        BOOST_TEST(std::abs(kappa_f) < 0.05, name);
        BOOST_TEST(std::abs(kappa_r) < 0.05, name);
        break;
      case Mech::bar_push:
        // Only the bar torque scripted (added to the rider's); the front past its peak with no brake on, no patch.
        for (const auto& a : s.input_events) BOOST_TEST((a.input == iu::tau && a.add), name);
        BOOST_TEST(!s.input_events.empty(), name);
        BOOST_TEST(s.road.patches.empty(), name);
        BOOST_TEST(c.u[iu::tau_Bf] == 0.0, name);
        BOOST_TEST(std::abs(kappa_f) < 0.05, name << ": the front braked or driven at the cause");
        break;
    }
    if (x.without != Without::nothing) {
      const test::Truth t = test::plant_truth(without(s, x.without));
      BOOST_TEST((t.e.label == danger::EventClass::safe),
                 name << " with one thing taken away (" << static_cast<int>(x.without) << "): " << danger::to_string(t.e.label));
    }
  }
  // Sides: 10 of the part's 20 runs fall to the right (docs/danger_history.md, the part's table).
  BOOST_TEST(right == 10);
}
