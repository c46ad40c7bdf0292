// The highsides and seven falls of the fifth fresh held-out set (docs/danger_history.md, "A fifth fresh held-out set
// (2026-12-16)", "Highsides and seven falls"): the facts each file states about its plant truth, beyond the label
// that danger_scenarios_test checks for every file. Plant truth only (the realistic plant as `moto danger` runs it,
// and event_truth); no monitor, no estimator. 16 plant runs.
// Seen at the fifth look (2026-12-16), a tuning run until it was retired from the library on 2026-12-18: the files
// live in scenarios/danger_retired, tuning runs that `moto danger` runs only when asked (docs/danger.md, "Retired
// runs"). danger_scenarios_test reads the library only now: the label of each retired file is this test's to check.
#define BOOST_TEST_MODULE danger_fifth_set_highsides_test
#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <string>
#include <utility>

#include "danger_fifth_set_highsides.hpp"
#include "plant_truth.hpp"
#include "rear_regrip_check.hpp"
#include "set_part_check.hpp"

using namespace moto;

namespace {
// How a highside's rear slides before it regrips: locked by the rear brake (a step or a ramped stab, then released),
// or sliding on a low-friction patch under a brake below the dry road's lock; none for a fall.
enum class Slide { none, lock, patch };
// What each run's file states: its class, the tyre whose saturation is the cause (0 front, 1 rear, -1 none: a fall),
// the side it leans to at the cause (+1 right, -1 left, 0 none), the side it falls to, and how the rear slides.
struct Expected {
  danger::EventClass label;
  int tyre, lean_side, fall_side;
  Slide slide;
};
using C = danger::EventClass;
const std::map<std::string, Expected> kRuns = {
    {"highside_rear_lock_91kph", {C::highside, 1, -1, 1, Slide::lock}},
    {"highside_rear_lock_83kph_right", {C::highside, 1, 1, -1, Slide::lock}},
    {"highside_rear_lock_103kph", {C::highside, 1, -1, 1, Slide::lock}},
    {"highside_rear_lock_37kph_right", {C::highside, 1, 1, -1, Slide::lock}},
    {"highside_rear_lock_117kph_right", {C::highside, 1, 1, -1, Slide::lock}},
    {"highside_rear_lock_39kph", {C::highside, 1, -1, 1, Slide::lock}},
    {"highside_patch_rear_brake_83_5kph_right", {C::highside, 1, 1, -1, Slide::patch}},
    {"highside_rear_brake_stab_49kph", {C::highside, 1, -1, 1, Slide::lock}},
    {"highside_rear_brake_stab_111kph", {C::highside, 1, -1, 1, Slide::lock}},
    {"fall_u_turn_hands_off_11_5kph", {C::fall, -1, 0, 1, Slide::none}},
    {"fall_stall_turn_13_5kph_right", {C::fall, -1, 0, 1, Slide::none}},
    {"fall_hands_off_slalom_15_5kph_right", {C::fall, -1, 0, -1, Slide::none}},
    {"fall_hands_off_turn_entry_17_5kph_right", {C::fall, -1, 0, 1, Slide::none}},
    {"fall_steer_forced_into_turn_21_5kph_right", {C::fall, -1, 0, 1, Slide::none}},
    {"fall_steer_forced_out_of_turn_23_5kph_right", {C::fall, -1, 0, -1, Slide::none}},
    {"fall_capsize_push_25_5kph", {C::fall, -1, 0, 1, Slide::none}},
};
// The falls in which neither tyre is ever past its peak, not even while falling (the U-turn's and the stall's
// capsizes are slow enough; measured: no saturated sample at all).
const std::set<std::string> kNoSaturationAtAll = {"fall_u_turn_hands_off_11_5kph", "fall_stall_turn_13_5kph_right"};


// The patch highside's rear slide: the run of samples from the cause (the rear's first past-peak sample, on the patch)
// over which the truth keeps the rear past its peak (saturated_r) without a break, before the impact; the slide ends
// where the truth's past-peak flag drops. That is not by itself a regrip (the flag also drops at a full lock, kappa_r
// -0.998, as in the run's first freeze at 0.25 g); the regrip is what check_rear_regrip asserts after it. grip_max is the most rear_grip of the dry
// road on those samples, as check_rear_regrip asks.
test::RearLock patch_slide(const rider::Scenario& s, const test::Truth& t) {
  const double pdy1 = s.vehicle.rear_wheel.mfmc.pdy1;
  test::RearLock l;
  for (std::size_t k = test::sample_at(t.rec, t.e.t_saturation);
       k < t.rec.samples.size() && t.rec.samples[k].t < t.e.t_impact && t.e.saturated_r[k]; ++k) {
    l.locked = l.past_peak = true;
    l.grip_max = std::max(l.grip_max, test::rear_grip(t.rec, k, pdy1));
    l.k_end = k;
  }
  return l;
}

// The highsides whose throw is caught and followed by a second roll: exempt from the straight-throw check (and
// asserted to stay two-stage, so the disclosure stays true). Why: above 100 km/h the plant catches the regrip's throw
// near upright (+-4..14 deg) in every rear-lock highside found (63 plant-only variants at these three speeds, locks and
// stabs of 0.2..0.6 s in 0.2..0.45 g turns); the machine rolls back and falls again under the rider's saturated bar
// torque. No re-freeze point with a straight throw and the regrip exists at their speeds, so each file's header and
// docs/danger_history.md ("Highsides and seven falls") state it as a two-stage fall instead.
const std::set<std::string> kTwoStageFalls = {"highside_rear_lock_103kph", "highside_rear_lock_117kph_right",
                                              "highside_rear_brake_stab_111kph"};

// A highside's throw runs straight to the impact: after the roll's first reversal following the slide (the largest
// lean to the lean side after the slide's last sample k_end, as check_rear_regrip finds it) the machine rolls toward
// the fall side until the impact, with no second reversal: fall_side * phi_dot never drops below -kRollBackRate.
// kRollBackRate = 0.1 rad/s is the hysteresis that keeps a ripple from counting as a reversal: the plant truth is
// noise-free to the integrator's tolerance (rel_tol 1e-6 of |phi_dot| <= 5 rad/s: 5e-6 rad/s), so only a physical
// ripple of the roll rate could cross zero, and a roll back slower than 0.1 rad/s held over the whole throw (measured
// 0.66..0.73 s from the reversal to the impact in the tuning rear-lock highsides, i.e. at most ~0.8 s) undoes at most
// 0.08 rad = 4.6 deg of a 50..60 deg throw: it cannot catch the throw. Measured (plant only): the tuning rear-lock
// highsides 55, 61R, 62R, 67, 68, 72, 75 km/h keep fall_side * phi_dot >= +0.03 rad/s from the reversal to the impact
// (it never turns negative), as do this part's clean throws (>= +0.03); a caught throw that rolls back and falls
// again reaches -0.3..-2.7 rad/s, three times the threshold or more.
// Returns the lowest fall_side * phi_dot [rad/s] after the reversal and the time [s] it occurs.
std::pair<double, double> roll_back_after_reversal(const test::Truth& t, std::size_t k_end) {
  const runs::RunRecord& rec = t.rec;
  const danger::EventTruth& e = t.e;
  double lean_peak = 0.0;
  std::size_t k_rev = k_end;
  for (std::size_t k = k_end + 1; k < rec.samples.size() && rec.samples[k].t < e.t_impact; ++k)
    if (e.lean_side * rec.samples[k].Z[ix::phi] > lean_peak) lean_peak = e.lean_side * rec.samples[k].Z[ix::phi], k_rev = k;
  std::pair<double, double> low{1e9, rec.samples[k_rev].t};
  for (std::size_t k = k_rev + 1; k < rec.samples.size() && rec.samples[k].t < e.t_impact; ++k)
    if (e.fall_side * rec.samples[k].Z[ix::phi_dot] < low.first) low = {e.fall_side * rec.samples[k].Z[ix::phi_dot], rec.samples[k].t};
  return low;
}
constexpr double kRollBackRate = 0.1;  // [rad/s], derived above

// The check of roll_back_after_reversal for one highside; name: the run, k_end: its slide's last sample.
void check_throw_is_straight(const std::string& name, const test::Truth& t, std::size_t k_end) {
  const auto [rate, at] = roll_back_after_reversal(t, k_end);
  BOOST_TEST_MESSAGE(name << ": after the reversal the roll toward the fall side is at least " << rate << " rad/s (at "
                          << at << " s)");
  if (kTwoStageFalls.count(name)) {
    // A two-stage fall: its throw is caught (a second reversal); pin that, so that the disclosure stays true.
    BOOST_TEST(rate < -kRollBackRate, name << ": stated as a two-stage fall but its throw runs straight through");
    return;
  }
  BOOST_TEST(rate >= -kRollBackRate, name << ": the throw is caught, a second roll reversal at " << at << " s");
}
}  // namespace

BOOST_AUTO_TEST_CASE(the_list_is_the_part) {
  // The part's names (tests/bridge/danger_fifth_set_highsides.hpp) are exactly the runs checked here: 9 highsides and
  // 7 falls (docs/danger_history.md, "A fifth fresh held-out set (2026-12-16)").
  std::set<std::string> names;
  int highsides = 0, falls = 0;
  for (const auto& [name, x] : kRuns) {
    names.insert(name);
    highsides += x.label == C::highside;
    falls += x.label == C::fall;
  }
  BOOST_TEST((names == test::kFifthHighsidesAndFalls));
  BOOST_TEST(highsides == 9);
  BOOST_TEST(falls == 7);
}

BOOST_AUTO_TEST_CASE(each_run_shows_what_its_file_states) {
  for (const auto& [name, x] : kRuns) {
    const rider::Scenario s = test::load_part_run(test::Split::retired, name);
    const test::Truth truth = test::plant_truth(s);
    const runs::RunRecord& rec = truth.rec;
    const danger::EventTruth& e = truth.e;
    BOOST_TEST_MESSAGE(name << ": " << danger::to_string(e.label) << " (cause tyre " << e.saturated_tyre << " at "
                            << e.t_saturation << " s, leaning to " << e.lean_side << "), fallen to " << e.fall_side
                            << " at " << e.t_impact << " s");
    BOOST_TEST(!s.danger.held_out, name);  // seen at the look of 2026-12-16, retired since 2026-12-18
    // The class, the cause's tyre, the side leaned to at the cause and the side fallen to, as the file states.
    BOOST_TEST((e.label == x.label && e.saturated_tyre == x.tyre), name << ": the label or the cause's tyre");
    BOOST_TEST((e.lean_side == x.lean_side && e.fall_side == x.fall_side), name << ": the sides leaned and fallen to");
    // No wheel turns backwards before the impact: kappa = -1 is a stopped wheel, the limit of a brake (it only slows
    // a wheel). 1e-3 of slack: a locked wheel's kappa in the plant reaches -0.9993..-1.0000 (solver noise); a wheel
    // driven backwards passes -1 at about 12 /s, so it is below -1.001 within one 5 ms sample (docs/danger_history.md, "A
    // fourth fresh held-out set (2026-12-16): dangerous runs"). Also a check of the highsides' throws: at 700 N m
    // the 103 km/h lock's front wheel turns backwards in the throw (kappa_f -12), so the file's band stops there.
    for (std::size_t k = 0; k < rec.samples.size() && rec.samples[k].t < e.t_impact; ++k) {
      BOOST_TEST(rec.samples[k].extras(runs::icontact::kappa_r) >= -1.0 - 1e-3, name << " at " << rec.samples[k].t);
      BOOST_TEST(rec.samples[k].extras(runs::icontact::kappa_f) >= -1.0 - 1e-3, name << " at " << rec.samples[k].t);
    }
    if (x.slide == Slide::lock) {
      // The rear locks under the brake (kappa_r <= -0.9), past its peak, and regrips when released: the roll
      // reverses within 0.5 s of the lock's end, the rear then carrying more than half its dry-road peak, and more
      // than twice its most while locked (tests/support/rear_regrip_check.hpp, check_rear_lock_regrip: the check of the
      // tuning rear-lock highsides).
      test::check_rear_lock_regrip(s, truth);
      check_throw_is_straight(name, truth, test::rear_lock(rec, e, s.vehicle.rear_wheel.mfmc.pdy1).k_end);
    }
    if (x.slide == Slide::patch) {
      // The rear slides from the patch and regrips on the dry road beyond it: the cause is the rear past its peak on
      // the patch (the friction under it below the transition edge's midpoint between the patch's value and the
      // dry road's 1), its slide (patch_slide) ends on the dry road (the friction under it exactly 1: past the
      // patch's edge, where the smoothstep is complete), and check_rear_regrip with that slide: the roll reverses
      // within 0.5 s of the slide's end, the rear then carrying more than half its dry-road peak and more than
      // twice its most while sliding.
      const int c_mu_r = test::extra_column(rec, "road_mu_r");
      BOOST_REQUIRE(c_mu_r >= 0);
      const double mu_mid = 0.5 * (s.road.patches.at(0).friction + 1.0);
      BOOST_TEST(rec.samples[test::sample_at(rec, e.t_saturation)].extras(c_mu_r) < mu_mid, name << ": cause off the patch");
      const test::RearLock slide = patch_slide(s, truth);
      BOOST_TEST_REQUIRE(slide.locked, name << ": the rear not past its peak at the cause");
      BOOST_TEST_MESSAGE(name << ": the rear slides from " << e.t_saturation << " s to " << rec.samples[slide.k_end].t
                              << " s, friction under it at the end " << rec.samples[slide.k_end].extras(c_mu_r));
      BOOST_TEST(rec.samples[slide.k_end].extras(c_mu_r) == 1.0, name << ": the slide does not end on the dry road");
      test::check_rear_regrip(s, truth, slide, "the slide");
      check_throw_is_straight(name, truth, slide.k_end);
    }
    if (x.label == C::fall) {
      // A fall has no cause: no tyre past its peak below the cause's lean bound before the impact (the balance is
      // lost without a tyre at its peak; the front of the part's falls is past its peak only once the machine is
      // falling beyond 52.4 deg, or never).
      const double max_cause_roll = danger::EventTruthOptions{}.max_cause_roll;  // atan(1.3), the cause's lean bound
      for (std::size_t k = 0; k < rec.samples.size() && rec.samples[k].t < e.t_impact; ++k)
        if (e.saturated_f[k] || e.saturated_r[k])
          BOOST_TEST(std::abs(rec.samples[k].Z[ix::phi]) >= max_cause_roll, name << " at " << rec.samples[k].t << " s");
    }
    if (kNoSaturationAtAll.count(name)) {
      BOOST_TEST(std::count(e.saturated_f.begin(), e.saturated_f.end(), true) == 0, name);
      BOOST_TEST(std::count(e.saturated_r.begin(), e.saturated_r.end(), true) == 0, name);
    }
    if (name == "fall_stall_turn_13_5kph_right") {
      // A stall: the speed has decayed below a walking pace's 1 m/s before the machine falls.
      double v_min = 1e9;
      for (const auto& smp : rec.samples) v_min = std::min(v_min, smp.Z[ix::v_x]);
      BOOST_TEST_MESSAGE(name << ": lowest speed " << v_min << " m/s");
      BOOST_TEST(v_min < 1.0);
    }
  }
}
