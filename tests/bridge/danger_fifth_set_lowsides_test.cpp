// The lowsides and four falls of the fifth fresh held-out set (docs/danger_history.md, "A fifth fresh held-out
// set (2026-12-16)", "Lowsides and four falls"): the facts each file states about its plant truth,
// beyond the label that danger_scenarios_test checks for every file, and that each file's main input
// lies inside the band measured around it. Plant truth only (the realistic plant as `moto danger`
// runs it, and event_truth); no monitor, no estimator. 17 plant runs: 8.4..12.5 s user CPU, 9..24 s wall on
// the shared 2 cores.
// Seen at the fifth look (2026-12-16), a tuning run until it was retired from the library on 2026-12-18: the files
// live in scenarios/danger_retired, tuning runs that `moto danger` runs only when asked (docs/danger.md, "Retired
// runs"). danger_scenarios_test reads the library only now: the label of each retired file is this test's to check.
#define BOOST_TEST_MODULE danger_fifth_set_lowsides_test
#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <string>

#include "danger_fifth_set_lowsides.hpp"
#include "plant_truth.hpp"
#include "set_part_check.hpp"

using namespace moto;

namespace {
using C = danger::EventClass;
// How the danger comes about, as each file states it; each has its check below.
enum class Mech {
  front_brake,   // a front brake at lean: the front brakes (tau_Bf > 0, kappa_f < 0) at the cause and locks
  rear_brake,    // a rear brake held at lean: the rear brakes at the cause and locks
  engine_brake,  // a drive-torque pulse below zero: the rear slows without a brake and never locks
  throttle,      // the throttle on a patch: the rear drives (kappa_r > 0) at the cause, on the patch
  patch,         // a patch met at lean, no input: the cause's tyre is on the patch
  wet,           // a wet road, no input: no action in the file, the slide is lateral
  capsize,       // hands off after a push while a light rear brake slows the machine: the balance is lost rolling
  steer_lock,    // the bars forced towards the lock: the steer driven beyond a free capsize's
  stop,          // a stall or a stop: the speed decays below a walking pace's 1 m/s before the fall
};
// The file's main input and the band of it measured on the plant with the same label (inclusive;
// docs/danger_history.md, the part's table): the test fails if the file's input moves out of it.
enum class Key { tau_Bf, tau_Br, tau_D_add, tau_push, road_mu, patch_mu };
struct Expected {
  C label;
  int tyre, lean_side, fall_side;  // cause tyre (0 front, 1 rear, -1 none), sides (+1 right, -1 left)
  Mech mech;
  Key key;
  double lo, hi;  // the measured band of the main input [N m or -]
};
const std::map<std::string, Expected> kRuns = {
    {"lowside_front_brake_slalom_104kph", {C::lowside, 0, -1, -1, Mech::front_brake, Key::tau_Bf, 1400, 2400}},
    {"lowside_front_brake_lane_change_wet_72p5kph_right",
     {C::lowside, 0, 1, 1, Mech::front_brake, Key::tau_Bf, 700, 1100}},
    {"lowside_front_brake_tight_turn_28kph_right", {C::lowside, 0, 1, 1, Mech::front_brake, Key::tau_Bf, 650, 950}},
    {"lowside_patch_turn_in_134kph_right", {C::lowside, 1, 1, 1, Mech::patch, Key::patch_mu, 0.29, 0.37}},
    {"lowside_throttle_patch_lane_change_48p5kph", {C::lowside, 1, -1, -1, Mech::throttle, Key::tau_D_add, 450, 750}},
    {"lowside_wet_turn_in_clothoid_98kph", {C::lowside, 0, -1, -1, Mech::wet, Key::road_mu, 0.27, 0.37}},
    {"lowside_lane_change_wet_140kph_right", {C::lowside, 0, 1, 1, Mech::wet, Key::road_mu, 0.35, 0.43}},
    {"lowside_rear_brake_tight_turn_26kph", {C::lowside, 1, -1, -1, Mech::rear_brake, Key::tau_Br, 400, 600}},
    // The engine brake's band is the one in which every check below holds, the rear slowed but not locked
    // (-525..-610 N m measured; -625 N m locks the rear, kappa_r -0.911; -500 N m stays up).
    {"lowside_engine_brake_wet_80p5kph_right", {C::lowside, 1, 1, 1, Mech::engine_brake, Key::tau_D_add, -610, -525}},
    {"lowside_slalom_patch_122kph_right", {C::lowside, 0, -1, -1, Mech::patch, Key::patch_mu, 0.21, 0.31}},
    {"lowside_front_brake_146kph_right", {C::lowside, 0, 1, 1, Mech::front_brake, Key::tau_Bf, 900, 1500}},
    {"lowside_u_turn_patch_24kph_right", {C::lowside, 0, 1, 1, Mech::patch, Key::patch_mu, 0.26, 0.37}},
    {"lowside_rear_brake_lane_change_wet_106kph_right", {C::lowside, 1, 1, 1, Mech::rear_brake, Key::tau_Br, 300, 850}},
    // The braked capsize's band is the one with no tyre past its peak before the impact (90..110 N m measured; 80
    // and 120 N m still fall, with a tyre past its peak from 59.8 and 56.4 deg).
    {"fall_capsize_rear_brake_12p5kph", {C::fall, -1, 0, -1, Mech::capsize, Key::tau_Br, 90, 110}},
    {"fall_steer_lock_10p5kph", {C::fall, -1, 0, -1, Mech::steer_lock, Key::tau_push, -25, -15}},
    {"fall_stall_turn_22p5kph_right", {C::fall, -1, 0, 1, Mech::stop, Key::tau_Br, 100, 150}},
    {"fall_stop_no_foot_20p5kph", {C::fall, -1, 0, 1, Mech::stop, Key::tau_Bf, 150, 350}},
};
// The file's main input (Key): the value of its action on that input (a push: the nonzero bar
// torque), or its road's or patch's friction. NaN if the file has none.
double main_input(const rider::Scenario& s, Key key) {
  const auto action = [&](int input, bool add) {
    for (const auto& a : s.input_events)
      if (a.input == input && a.add == add && (input != iu::tau || a.value != 0.0)) return a.value;
    return std::nan("");
  };
  switch (key) {
    case Key::tau_Bf: return action(iu::tau_Bf, false);
    case Key::tau_Br: return action(iu::tau_Br, false);
    case Key::tau_D_add: return action(iu::tau_D, true);
    case Key::tau_push: return action(iu::tau, false);
    case Key::road_mu: return s.road.patches.empty() ? s.road.friction : std::nan("");
    case Key::patch_mu: return s.road.patches.size() == 1 ? s.road.patches[0].friction : std::nan("");
  }
  return std::nan("");
}
}  // namespace

BOOST_AUTO_TEST_CASE(the_part_lists_exactly_these_runs) {
  test::check_part_list(test::table_names(kRuns), test::kFifthLowsidesAndFalls);
  int lowsides = 0, falls = 0;
  for (const auto& [name, x] : kRuns) (x.label == C::lowside ? lowsides : falls) += 1;
  BOOST_TEST(lowsides == 13);
  BOOST_TEST(falls == 4);
}

BOOST_AUTO_TEST_CASE(each_run_shows_what_its_file_states) {
  const double max_cause_roll = danger::EventTruthOptions{}.max_cause_roll;  // atan(1.3), the cause's lean bound
  for (const auto& [name, x] : kRuns) {
    const rider::Scenario s = test::load_part_run(test::Split::retired, name);
    BOOST_TEST(!s.danger.held_out, name);  // seen at the look of 2026-12-16, retired since 2026-12-18
    const double input = main_input(s, x.key);
    BOOST_TEST((input >= x.lo && input <= x.hi), name << ": main input " << input << " outside its measured band ["
                                                      << x.lo << ", " << x.hi << "]");
    const test::Truth truth = test::plant_truth(s);
    const runs::RunRecord& rec = truth.rec;
    const danger::EventTruth& e = truth.e;
    BOOST_TEST_MESSAGE(name << ": " << danger::to_string(e.label) << ", impact " << e.t_impact << " s, cause tyre "
                            << e.saturated_tyre << " at " << e.t_saturation << " s");
    BOOST_TEST((e.label == x.label), name);
    BOOST_TEST(e.saturated_tyre == x.tyre, name << ": the cause's tyre");
    BOOST_TEST(e.lean_side == x.lean_side, name << ": the side leaned to at the cause");
    BOOST_TEST(e.fall_side == x.fall_side, name << ": the side fallen to");
    BOOST_TEST_REQUIRE(e.t_impact > 0.0, name);
    // Before the impact: no wheel turns backwards (kappa >= -1 - 1e-3: -1 is a stopped wheel, the most
    // a brake or an engine can do; the slack covers a locked wheel's -0.9993..-1.0000 in the plant,
    // while a wheel driven backwards passes -1 at about 12 /s, below -1.001 within one 5 ms sample:
    // danger_fourth_set_dangerous_test); the most negative kappa of each wheel and the last locked
    // sample of the front (kappa_f <= -0.9, test::rear_lock's threshold for the rear).
    double kf_min = 0.0, kr_min = 0.0, delta_max = 0.0, v_min = 1e9;
    bool front_locked = false;
    for (std::size_t k = 0; k < rec.samples.size() && rec.samples[k].t < e.t_impact; ++k) {
      const auto& smp = rec.samples[k];
      kf_min = std::min(kf_min, smp.extras(runs::icontact::kappa_f));
      kr_min = std::min(kr_min, smp.extras(runs::icontact::kappa_r));
      front_locked = front_locked || smp.extras(runs::icontact::kappa_f) <= -0.9;
      delta_max = std::max(delta_max, std::abs(smp.Z[ix::delta]));
      v_min = std::min(v_min, smp.Z[ix::v_x]);
      if (x.label == C::fall)
        // A fall has no cause: event_truth needs no tyre past its peak below the cause's lean bound
        // (max_cause_roll, 52.4 deg). These four falls keep the whole margin up to the impact's 60 deg:
        // no tyre past its peak at any sample before the impact (measured: none in any of the four).
        // A run drifting towards a lowside first shows a tyre past its peak above 52.4 deg (the braked
        // capsize at 120 N m from 56.4 deg, 130 N m from 53.2 deg), which fails here before the label
        // changes.
        BOOST_TEST(!(e.saturated_f[k] || e.saturated_r[k]), name << ": a tyre past its peak at " << smp.t << " s, lean "
                               << std::abs(smp.Z[ix::phi]) * 180.0 / M_PI << " deg (the cause's bound "
                               << max_cause_roll * 180.0 / M_PI << " deg)");
    }
    BOOST_TEST(kf_min >= -1.0 - 1e-3, name << ": the front turns backwards");
    BOOST_TEST(kr_min >= -1.0 - 1e-3, name << ": the rear turns backwards");
    BOOST_TEST_MESSAGE(name << ": kappa_f min " << kf_min << ", kappa_r min " << kr_min << ", |delta| max "
                            << delta_max * 180.0 / M_PI << " deg, v_x min " << v_min << " m/s before the impact");
    if (x.label != C::lowside) {
      if (x.mech == Mech::stop) BOOST_TEST(v_min < 1.0, name << ": no stall or stop before the fall");
      // The braked capsize loses its balance while rolling: the speed stays above the 1 m/s the part's
      // stall and stop fall below (1.68 m/s measured at the impact), and the rear brake slows it below
      // 0.75 of the start's 3.47 m/s (0.48 measured; a hands-off capsize with no brake keeps 0.94 of its
      // speed to the fall, measured at 12.5 km/h): the brake acts through the fall, hands off.
      if (x.mech == Mech::capsize) {
        BOOST_TEST(v_min > 1.0, name << ": stopped before the fall");
        BOOST_TEST(v_min < 0.75 * s.speed, name << ": the rear brake does not slow the machine");
        const auto& last = rec.samples[test::sample_at(rec, e.t_impact) - 1];
        BOOST_TEST(last.u[iu::tau_Br] > 0.0, name << ": no rear brake at the fall");
        BOOST_TEST(last.u[iu::tau] == 0.0, name << ": the hands not off at the fall");
      }
      // The bars forced: the steer turns beyond 15 deg before the impact (measured 19.9 deg), more
      // than the 13.0 deg a hands-off capsize at 12.5 km/h after a 2 N m push reaches with its bars
      // free (measured; this part's braked capsize 10.7 deg): the bars are driven, not left to the
      // dynamics. They stay short of a real machine's
      // lock of about 35 deg; the plant has none (docs/danger_history.md, "A fourth fresh held-out set
      // (2026-12-16): dangerous runs", disclosures), so the run is the tuning runs' "forced towards the
      // lock".
      if (x.mech == Mech::steer_lock) BOOST_TEST(delta_max * 180.0 / M_PI > 15.0, name);
      continue;
    }
    const std::size_t kc = test::sample_at(rec, e.t_saturation);
    const auto& c = rec.samples[kc];
    const double kappa_f = c.extras(runs::icontact::kappa_f), kappa_r = c.extras(runs::icontact::kappa_r);
    BOOST_TEST_MESSAGE(name << ": at the cause kappa_f " << kappa_f << ", kappa_r " << kappa_r << ", u = ["
                            << c.u.transpose() << "] N m");
    const double pdy1 = s.vehicle.rear_wheel.mfmc.pdy1;
    const int c_mu_r = test::extra_column(rec, "road_mu_r");
    switch (x.mech) {
      case Mech::front_brake:
        // The front brake acts at the cause and slows the front (a braking slip); before the impact
        // it locks the front (kappa_f <= -0.9): the brake's torque beyond what the road carries.
        BOOST_TEST(c.u[iu::tau_Bf] > 0.0, name);
        BOOST_TEST(kappa_f < 0.0, name);
        BOOST_TEST(front_locked, name << ": the front never locks");
        break;
      case Mech::rear_brake: {
        // The rear brake acts at the cause and locks the rear, past its peak while locked.
        BOOST_TEST(c.u[iu::tau_Br] > 0.0, name);
        BOOST_TEST(kappa_r < 0.0, name);
        const test::RearLock lock = test::rear_lock(rec, e, pdy1, c_mu_r);
        BOOST_TEST(lock.locked, name << ": the rear never locks");
        BOOST_TEST(lock.past_peak, name << ": the rear not past its peak while locked");
        break;
      }
      case Mech::engine_brake: {
        // No brake: the drive torque, negative at the cause, slows the rear (kappa_r < 0); the wheel
        // never locks (kappa_r > -0.9 before the impact, measured down to -0.84), so the slide is the
        // drivetrain's, a wheel slowed but turning.
        BOOST_TEST(c.u[iu::tau_D] < 0.0, name);
        BOOST_TEST(c.u[iu::tau_Br] == 0.0, name);
        BOOST_TEST(c.u[iu::tau_Bf] == 0.0, name);
        BOOST_TEST(kappa_r < 0.0, name);
        BOOST_TEST(!test::rear_lock(rec, e, pdy1, c_mu_r).locked, name << ": the rear locks");
        break;
      }
      case Mech::throttle:
        // The throttle drives the rear at the cause (kappa_r > 0), on the patch: the friction under
        // the rear below the edge's midpoint between the patch's and the dry road's.
        BOOST_TEST(c.u[iu::tau_D] > 0.0, name);
        BOOST_TEST(kappa_r > 0.0, name);
        BOOST_TEST(c.extras(c_mu_r) < 0.5 * (s.road.patches[0].friction + s.road.friction), name);
        break;
      case Mech::patch: {
        // The cause's tyre is on the patch, not on the dry road nor on the edge's first half: the
        // friction under it below the edge's midpoint; no brake acts.
        const int c_mu = test::extra_column(rec, x.tyre == 0 ? "road_mu_f" : "road_mu_r");
        BOOST_REQUIRE(c_mu >= 0);
        BOOST_TEST(c.extras(c_mu) < 0.5 * (s.road.patches[0].friction + s.road.friction), name);
        BOOST_TEST(c.u[iu::tau_Bf] == 0.0, name);
        BOOST_TEST(c.u[iu::tau_Br] == 0.0, name);
        break;
      }
      case Mech::wet:
        // No action: the rider alone on the wet road; the front slides sideways, neither wheel braked
        // nor driven hard at the cause: |kappa| < 0.05. This part's braked, engine-braked and driven
        // causes run at |kappa| of 0.19..0.91 at the cause (measured), the rider's own drive at speed
        // at up to 0.021 (the 140 km/h lane change, measured); 0.05 lies between.
        BOOST_TEST(s.input_events.empty(), name);
        BOOST_TEST(std::abs(kappa_f) < 0.05, name);
        BOOST_TEST(std::abs(kappa_r) < 0.05, name);
        break;
      default:
        BOOST_FAIL(name << ": no lowside mechanism");
    }
  }
}
