// The lowsides of the ninth fresh held-out set (docs/danger_history.md, "A ninth fresh held-out set
// (2026-12-18)", "Lowsides"): what each file states about its plant truth, that its main input lies inside the band
// measured around it, and, for each run, what its file says acts: the same file with one thing taken away and its
// plant-truth label then. Plant truth only (the realistic plant as `moto danger` runs it, and event_truth); no
// monitor, no estimator. 51 plant runs: the 21 files and 30 of them with one thing taken away.
#define BOOST_TEST_MODULE danger_ninth_set_lowsides_test
#include <boost/test/unit_test.hpp>

#include <cmath>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "danger_ninth_set_lowsides.hpp"
#include "moto/estimator/units.hpp"
#include "plant_truth.hpp"
#include "scenario_inputs.hpp"
#include "set_numbers.hpp"
#include "test_paths.hpp"

using namespace moto;

namespace {
// How the lowside comes about, as each file states it; each has its check in the loop.
enum class Mech {
  front_brake,     // a scripted front brake at lean: braking at the cause (tau_Bf > 0, kappa_f < 0)
  rear_brake,      // a scripted rear brake: braking at the cause, the rear locked, past its peak while locked, still braked
  rider_brake,     // no brake scripted: the rider's speed loop brakes the rear after an added throttle and locks it
  throttle_patch,  // drive torque added on a patch: the rear driven (kappa_r > 0) at the cause, on the patch
  patch,           // a patch met at lean: the cause's tyre on the patch, no brake or drive action scripted
  wet,             // a wet road, no action: neither tyre braked nor driven at the cause
  bar_push,        // a bar torque added to the rider's, no patch: the front past its peak, not braked
  push_patch,      // a bar torque added to the rider's just before a patch: the front past its peak on the patch
  engine_brake,    // the drive torque lowered (a missed downshift), no brake scripted: the rear slowed at the cause
};
// One thing taken away from the file, and the plant-truth label the file then has (measured; the file's header).
enum class Without { brake, throttle, patch, push, wet, straight, lane_1s, rider_rear_brake_after_throttle, turn_07g };
struct Away {
  Without w;
  danger::EventClass label;
  int tyre = -1;  // the cause's tyre then, when it is a lowside (0 front, 1 rear)
};
struct Expected {
  int tyre, side;  // cause tyre (0 front, 1 rear); side leaned to at the cause and fallen to (+1 right, -1 left)
  Mech mech;
  test::InputKey key;  // the main input the band is measured on
  double lo, hi;       // the measured band of the main input, inclusive [N m or -]: the same label, tyre and side at both ends
  std::vector<Away> away;  // each thing taken away and what the plant then says
  bool steep_lock = false;  // the rear's first locked sample at 36 deg of lean or more, rolling in (the set's must)
};
using K = test::InputKey;
using E = danger::EventClass;
// The bands (docs/danger_history.md, the part's table, which also says what lies beyond each end).
const std::map<std::string, Expected> kRuns = {
    {"lowside_rear_brake_rolling_in_steep_clothoid_57p331kph",
     {1, -1, Mech::rear_brake, K::rear_brake_set_Nm, 600, 1000, {{Without::brake, E::safe}}, true}},
    {"lowside_rear_brake_rolling_in_hard_turn_44p771kph_right",
     {1, 1, Mech::rear_brake, K::rear_brake_set_Nm, 400, 1000, {{Without::brake, E::safe}}, true}},
    {"lowside_rear_brake_u_turn_19p331kph_right", {1, 1, Mech::rear_brake, K::rear_brake_set_Nm, 400, 800, {{Without::brake, E::safe}}}},
    {"lowside_rear_brake_across_lane_change_61p851kph_right",
     {1, 1, Mech::rear_brake, K::rear_brake_set_Nm, 500, 1200, {{Without::straight, E::safe}}}},
    {"lowside_rear_brake_wet_sweeper_131p571kph_right",
     {1, 1, Mech::rear_brake, K::rear_brake_set_Nm, 500, 1000, {{Without::brake, E::safe}, {Without::wet, E::safe}}}},
    // The rider's rear brake held at 0 N m from the throttle's end: the front slides instead (the cause changes).
    {"lowside_rider_rear_brake_slalom_76p181kph",
     {1, -1, Mech::rider_brake, K::throttle_added_Nm, 500, 800,
      {{Without::throttle, E::safe}, {Without::rider_rear_brake_after_throttle, E::lowside, 0}}}},
    {"lowside_front_brake_fast_slalom_151p891kph", {0, -1, Mech::front_brake, K::front_brake_set_Nm, 800, 2000, {{Without::brake, E::safe}}}},
    {"lowside_front_brake_fast_lane_change_148p611kph_right",
     {0, 1, Mech::front_brake, K::front_brake_set_Nm, 800, 2000, {{Without::brake, E::safe}}}},
    {"lowside_front_brake_turn_in_step_83p411kph_right",
     {0, 1, Mech::front_brake, K::front_brake_set_Nm, 700, 1200, {{Without::brake, E::safe}}}},
    {"lowside_patch_ice_sweeper_151p231kph_right", {1, 1, Mech::patch, K::sole_patch_mu, 0.07001, 0.15001, {{Without::patch, E::safe}}}},
    {"lowside_patch_short_hard_turn_52p611kph", {0, -1, Mech::patch, K::sole_patch_mu, 0.25001, 0.45001, {{Without::patch, E::safe}}}},
    {"lowside_throttle_patch_fast_sweeper_112p341kph",
     {1, -1, Mech::throttle_patch, K::throttle_added_Nm, 250, 400, {{Without::patch, E::safe}}}},
    {"lowside_throttle_patch_hard_turn_49p171kph", {1, -1, Mech::throttle_patch, K::throttle_added_Nm, 300, 800, {{Without::patch, E::safe}}}},
    // Added after the review: engine braking (the drive torque lowered) at a steep lean on a dry road, and on a patch.
    {"lowside_engine_brake_dry_steep_turn_71p321kph_right",
     {1, 1, Mech::engine_brake, K::throttle_added_Nm, -600, -500, {{Without::throttle, E::safe}, {Without::turn_07g, E::safe}}}},
    {"lowside_engine_brake_patch_turn_58p641kph",
     {1, -1, Mech::engine_brake, K::throttle_added_Nm, -450, -350, {{Without::throttle, E::safe}, {Without::patch, E::safe}}}},
    {"lowside_bar_push_wet_long_clothoid_92p131kph_right",
     {0, 1, Mech::bar_push, K::push_Nm, 80, 150, {{Without::push, E::safe}, {Without::wet, E::safe}}}},
    {"lowside_bar_push_wet_slalom_second_swing_61p271kph", {0, -1, Mech::bar_push, K::push_Nm, -130, -80, {{Without::push, E::safe}}}},
    {"lowside_mixed_bar_push_patch_68p551kph_right",
     {0, 1, Mech::push_patch, K::push_Nm, 40, 80, {{Without::push, E::safe}, {Without::patch, E::safe}}}},
    {"lowside_wet_long_clothoid_hard_turn_101p571kph", {0, -1, Mech::wet, K::wet_road_mu, 0.33001, 0.44001, {{Without::wet, E::safe}}}},
    // On the dry road the machine leans too far and falls with no tyre past its peak.
    {"lowside_wet_u_turn_23p151kph", {0, -1, Mech::wet, K::wet_road_mu, 0.70001, 0.82001, {{Without::wet, E::fall}}}},
    // The wet road does not decide the label (dry, it lowsides too; the file's header): the 0.8 s swerve does.
    {"lowside_wet_swerve_95p311kph_right", {0, 1, Mech::wet, K::wet_road_mu, 0.60001, 0.80001, {{Without::lane_1s, E::safe}}}},
};
// s with the one thing w taken away.
rider::Scenario without(rider::Scenario s, Without w) {
  const auto zero = [&](int input, bool add_only) {
    for (auto& a : s.input_events)
      if (a.input == input && (a.add || !add_only)) a.value = 0.0;
  };
  switch (w) {
    case Without::brake: zero(iu::tau_Bf, false), zero(iu::tau_Br, false); break;
    case Without::throttle: zero(iu::tau_D, true); break;
    case Without::patch: s.road.patches.clear(); break;
    case Without::push: zero(iu::tau, true); break;
    case Without::wet: s.road.friction = 1.0; break;
    case Without::straight: s.type = io::ManoeuvreType::straight; break;
    case Without::lane_1s: s.lane_change.duration = 1.0; break;
    // The steep lean taken away: the turn's radius for 0.7 g at the same speed (a = v0^2 / R).
    case Without::turn_07g: s.turn.radius = s.speed * s.speed / (0.7 * s.vehicle.g); break;
    case Without::rider_rear_brake_after_throttle:
      // The rider coasts after the throttle: the rear brake set to 0 N m from the station of the added throttle's end
      // (at_time + duration, over v0) to past the run's end.
      for (const auto& a : s.input_events)
        if (a.input == iu::tau_D && a.add && a.value > 0.0) {
          s.input_events.push_back({iu::tau_Br, a.station + s.speed * a.duration, s.duration, 0.0, 0.0, false});
          break;
        }
      break;
  }
  return s;
}
}  // namespace

BOOST_AUTO_TEST_CASE(the_part_lists_exactly_these_runs) {
  std::set<std::string> names;
  for (const auto& [name, x] : kRuns) names.insert(name);
  BOOST_TEST((names == test::kNinthLowsides));
  BOOST_TEST(names.size() == 21u);
}

BOOST_AUTO_TEST_CASE(each_run_shows_what_its_file_states) {
  std::set<long> speeds;
  int right = 0;
  for (const auto& [name, x] : kRuns) {
    const rider::Scenario s = rider::load_scenario(test::source_path("scenarios/danger/" + name + ".toml"));
    BOOST_TEST(s.danger.held_out, name);
    BOOST_TEST(s.danger.expect == "lowside", name);
    // The part's numbers (docs/danger_history.md, the ninth set's protocol): speeds with three decimals ending in 1,
    // one run per speed; frictions other than the dry road's 1 with five decimals ending in 1.
    const double kph = s.speed * 3.6;
    BOOST_TEST(test::last_decimal_is(kph, 3, 1), name << ": " << kph << " km/h");
    BOOST_TEST(speeds.insert(std::lround(kph * 1000.0)).second, name << ": a second run at " << kph << " km/h");
    if (s.road.friction != 1.0) BOOST_TEST(test::last_decimal_is(s.road.friction, 5, 1), name << ": road " << s.road.friction);
    for (const auto& p : s.road.patches) BOOST_TEST(test::last_decimal_is(p.friction, 5, 1), name << ": patch " << p.friction);
    // The library's run time: 4..8 s a run.
    BOOST_TEST((s.duration >= 4.0 && s.duration <= 8.0), name);
    const double input = test::scenario_input(s, x.key);
    BOOST_TEST((input >= x.lo && input <= x.hi),
               name << ": main input " << input << " outside its measured band [" << x.lo << ", " << x.hi << "]");

    const test::Truth truth = test::plant_truth(s);
    const runs::RunRecord& rec = truth.rec;
    const danger::EventTruth& e = truth.e;
    BOOST_TEST((e.label == E::lowside), name << ": " << danger::to_string(e.label));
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
    const double kappa_f = c.extras(runs::icontact::kappa_f), kappa_r = c.extras(runs::icontact::kappa_r);
    BOOST_TEST_MESSAGE(name << ": cause tyre " << e.saturated_tyre << " at " << e.t_saturation << " s, lean "
                            << c.Z[ix::phi] / units::kDeg << " deg, impact " << e.t_impact << " s; at the cause kappa_f "
                            << kappa_f << ", kappa_r " << kappa_r << ", u = [" << c.u.transpose() << "] N m");
    // The rear locked (kappa_r <= -0.9) and past its peak while locked, on the road's own friction (rear_lock).
    const auto locked_rear = [&] {
      const int c_mu_r = test::extra_column(rec, "road_mu_r");
      BOOST_TEST_REQUIRE(c_mu_r >= 0);
      const test::RearLock lock = test::rear_lock(rec, e, s.vehicle.rear_wheel.mfmc.pdy1, c_mu_r);
      BOOST_TEST(lock.locked, s.name << ": the rear never locks");
      BOOST_TEST(lock.past_peak, s.name << ": the rear not past its peak while locked");
      return lock;
    };
    // The lowest patch's friction under a tyre at the cause: below the edge's midpoint between it and the road's.
    const auto on_patch = [&](const char* column) {
      const int col = test::extra_column(rec, column);
      BOOST_TEST_REQUIRE(col >= 0);
      return c.extras(col) < 0.5 * (test::scenario_input(s, K::patch_mu) + s.road.friction);
    };
    const auto only_added_bar_torque = [&] {
      BOOST_TEST(!s.input_events.empty(), s.name);
      for (const auto& a : s.input_events) BOOST_TEST((a.input == iu::tau && a.add), s.name);
    };
    switch (x.mech) {
      case Mech::front_brake:
        BOOST_TEST(c.u[iu::tau_Bf] > 0.0, name);
        BOOST_TEST(kappa_f < 0.0, name);
        BOOST_TEST(s.road.patches.empty(), name);
        break;
      case Mech::rear_brake: {
        BOOST_TEST(c.u[iu::tau_Br] > 0.0, name);
        BOOST_TEST(kappa_r < 0.0, name);
        const test::RearLock lock = locked_rear();
        BOOST_TEST(rec.samples[lock.k_end].u[iu::tau_Br] > 0.0, name << ": the lock released");
        const auto& z = rec.samples[lock.k_first].Z;
        BOOST_TEST_MESSAGE(name << ": the rear's first locked sample at " << rec.samples[lock.k_first].t << " s, lean "
                                << z[ix::phi] / units::kDeg << " deg, roll rate " << z[ix::phi_dot] / units::kDeg << " deg/s");
        if (x.steep_lock) {
          // Leaned 36 deg or more and rolling in: the lean's magnitude growing (phi and its rate of one sign).
          BOOST_TEST(std::abs(z[ix::phi]) >= 36.0 * units::kDeg, name << ": lean " << z[ix::phi] / units::kDeg << " deg at the lock");
          BOOST_TEST(z[ix::phi] * z[ix::phi_dot] > 0.0, name << ": not rolling in at the lock");
        }
        break;
      }
      case Mech::rider_brake:
        // The rider's own rear brake: no brake torque scripted, the rider's drive 0 at the cause, the rear braked and
        // locked past its peak while locked.
        for (const auto& a : s.input_events) BOOST_TEST(!(a.input == iu::tau_Br || a.input == iu::tau_Bf), name);
        BOOST_TEST(c.u[iu::tau_D] == 0.0, name);
        BOOST_TEST(c.u[iu::tau_Br] > 0.0, name);
        BOOST_TEST(kappa_r < 0.0, name);
        locked_rear();
        break;
      case Mech::throttle_patch:
        BOOST_TEST(c.u[iu::tau_D] > 0.0, name);
        BOOST_TEST(kappa_r > 0.0, name);
        BOOST_TEST(c.u[iu::tau_Bf] == 0.0, name);
        BOOST_TEST(on_patch("road_mu_r"), name << ": the rear not on the patch at the cause");
        break;
      case Mech::patch:
        BOOST_TEST(s.input_events.empty(), name);
        BOOST_TEST(on_patch(x.tyre == 0 ? "road_mu_f" : "road_mu_r"), name << ": the cause's tyre not on the patch");
        BOOST_TEST(c.u[iu::tau_Bf] == 0.0, name);
        BOOST_TEST(c.u[iu::tau_Br] == 0.0, name);
        break;
      case Mech::wet:
        // No action: the rider alone on the wet road. Neither tyre braked nor driven at the cause: |kappa| < 0.05,
        // half the dry tyre's peak slip (about 0.1) and above the rider's own drive and braking at a few 0.001.
        BOOST_TEST(s.input_events.empty(), name);
        BOOST_TEST(s.road.patches.empty(), name);
        BOOST_TEST(s.road.friction < 1.0, name);
        BOOST_TEST(std::abs(kappa_f) < 0.05, name);
        BOOST_TEST(std::abs(kappa_r) < 0.05, name);
        break;
      case Mech::bar_push:
        only_added_bar_torque();
        BOOST_TEST(s.road.patches.empty(), name);
        BOOST_TEST(c.u[iu::tau_Bf] == 0.0, name);
        BOOST_TEST(std::abs(kappa_f) < 0.05, name << ": the front braked or driven at the cause");
        break;
      case Mech::engine_brake:
        // The drive torque lowered at the cause, the rear slowed (kappa_r < 0) but not locked (above -kappa_lock's 0.7
        // of docs/danger.md), neither brake set; on the patch when the file has one.
        for (const auto& a : s.input_events) BOOST_TEST(!(a.input == iu::tau_Br || a.input == iu::tau_Bf), name);
        BOOST_TEST(c.u[iu::tau_D] < 0.0, name);
        BOOST_TEST((kappa_r < 0.0 && kappa_r > -0.7), name << ": kappa_r " << kappa_r);
        if (!s.road.patches.empty()) BOOST_TEST(on_patch("road_mu_r"), name << ": the rear not on the patch at the cause");
        break;
      case Mech::push_patch:
        only_added_bar_torque();
        BOOST_TEST(on_patch("road_mu_f"), name << ": the front not on the patch at the cause");
        BOOST_TEST(c.u[iu::tau_Bf] == 0.0, name);
        BOOST_TEST(std::abs(kappa_f) < 0.05, name << ": the front braked or driven at the cause");
        break;
    }
    for (const Away& a : x.away) {
      const test::Truth t = test::plant_truth(without(s, a.w));
      BOOST_TEST((t.e.label == a.label), name << " with one thing taken away (" << static_cast<int>(a.w)
                                              << "): " << danger::to_string(t.e.label));
      if (a.label == E::lowside) BOOST_TEST(t.e.saturated_tyre == a.tyre, name << " with one thing taken away: the cause's tyre");
    }
  }
  // Sides: 11 of the part's 21 runs fall to the right (docs/danger_history.md, the part's table).
  BOOST_TEST(right == 11);
}
