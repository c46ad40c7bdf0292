// The highsides of the ninth fresh held-out set (docs/danger_history.md, "A ninth fresh held-out set (2026-12-18)",
// "Highsides"): the facts each file states about its plant truth, beyond the label that danger_scenarios_test checks
// for every file. Plant truth only (the realistic plant as `moto danger` runs it, and event_truth); no monitor, no
// estimator. Two plant runs per file: the file, and the file without its novelty.
// Seen at the ninth look (2026-12-18) and retired from the library on 2026-12-18: the files live in
// scenarios/danger_retired, tuning runs that `moto danger` runs only when asked (docs/danger.md, "Retired runs").
#define BOOST_TEST_MODULE danger_ninth_set_highsides_test
#include <boost/test/unit_test.hpp>

#include <cmath>
#include <map>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "danger_ninth_set_highsides.hpp"
#include "moto/estimator/state.hpp"
#include "plant_truth.hpp"
#include "highside_file_check.hpp"
#include "rear_regrip_check.hpp"
#include "scenario_inputs.hpp"
#include "set_numbers.hpp"
#include "set_part_check.hpp"

using namespace moto;

namespace {
using test::InputKey;

// A frozen value and the band measured around it on the plant (tests/support/highside_file_check.hpp).
using Band = test::FrozenBand;
using test::frozen;
using test::inside;

// Where on the path the lock is: the fractions [from, to] of the manoeuvre's length (a lane change's duration, a
// slalom's period) after its start within which the lock's first and last samples lie. A lane change's first half
// leans to its side, the second half (the lean back) to the other; a slalom's second swing (after the path's first
// curvature reversal, start + period / 4, before its second) leans to the side opposite its first, its third swing
// (after the second reversal) to its first side.
struct Place {
  double from, to;
};
constexpr Place kFirstHalf{0.0, 0.5}, kSecondHalf{0.5, 1.0}, kSecondSwing{0.25, 0.75}, kThirdSwing{0.75, 1.25};

// The file without its novelty (one plant run), and the plant truth it gives.
enum class Without {
  patch,             // the slick patch removed: the dry road everywhere
  seen_lane_change,  // the lane change of the seen runs (3 m in 2 s, to the file's side), the lock unchanged
  dry_road,          // the dry road (friction 1) everywhere
  seen_slalom,       // the slalom of the seen highside_slalom_third_swing_rear_lock_48p39kph (1.2 m, the file's first
                     // side and period), the lock unchanged
};

// What each file states (docs/danger_history.md, "A ninth fresh held-out set (2026-12-18)", "Highsides", the table):
// the side leaned to at the cause (+1 right, -1 left, event_truth's sign; thrown to the other); the lock's place on
// the path; the inputs with their bands: the lock's duration [s] and torque [N m], the lane change's |offset| [m], the
// road's friction, the speed [km/h] (its frozen value: every file was measured 2 km/h either side of its own,
// highside at both); the patch's friction and length [m] (NaN: no patch); the least lean [deg] toward the lean side
// at the lock's first sample, rolling in (NaN: not claimed); and the run without the novelty with its label and, for
// a lowside, the side it leans to. "Highside" in a band means a highside with the rear as the cause, passing the
// regrip and straight-throw checks (tests/support/rear_regrip_check.hpp).
struct Expected {
  int lean_side;
  Place place;
  Band lock_s, lock_Nm, offset_m, mu;
  double kph;
  Band patch_mu, patch_m;
  double onset_lean_deg;
  Without without;
  danger::EventClass without_label;
};
const double kNone = std::nan("");
const Band kNoPatch{kNone, kNone, kNone};
// Every file shuts the throttle while braking (a tau_D action of 0 over the brake's interval).
const std::map<std::string, Expected> kRuns = {
    // The slide on a slick patch in a lane change's first half to the right, 3.5 m in 2.2 s (3.50 m of 0.40009 from
    // the road station v0 2.3 s): patches ending at v0 2.45 and 2.55 s (2.63, 4.38 m) highside. Without the patch: safe.
    {"highside_lane_change_patch_rear_lock_63p009kph_right",
     {1, kFirstHalf, {0.20, 0.15, 0.25}, {950, 750, 1150}, {3.5, 3.15, 3.85}, {1, 1, 1}, 63.009, {0.40009, 0.38009, 0.42009},
      {3.50, 2.63, 4.38}, kNone, Without::patch, danger::EventClass::safe}},
    // The steep lean: a short lock begun at 39 deg of lean rolling in; locks of 0.08..0.14 s, offsets 3.6..4.0 m (4.2
    // m lowsides) highside. In the seen lane change (3 m in 2 s) the same lock stays up.
    {"highside_lane_change_steep_lean_rear_lock_60p139kph",
     {-1, kFirstHalf, {0.10, 0.08, 0.14}, {900, 700, 1100}, {3.8, 3.6, 4.0}, {1, 0.97, 1}, 60.139, kNoPatch, kNoPatch,
      36.0, Without::seen_lane_change, danger::EventClass::safe}},
    // The slide on a slick patch in the lean back: the brake lands the rear locked on the patch (3.59 m of 0.40009 from
    // the road station v0 3.2 s), it stays locked there past the brake's release and regrips on the dry road beyond;
    // patches ending at v0 3.37 s (3.05 m) highside, at v0 3.45 s (4.49 m) lowside. Without the patch: safe.
    {"highside_lane_change_lean_back_patch_rear_lock_64p609kph_right",
     {1, kSecondHalf, {0.17, 0.12, 0.23}, {950, 750, 1150}, {3.15, 3.0, 3.3}, {1, 1, 1}, 64.609, {0.40009, 0.38009, 0.42009},
      {3.59, 3.05, 3.59}, kNone, Without::patch, danger::EventClass::safe}},
    // The slide on a slick patch in a lane change's first half (3.49 m of 0.40009 from the road station v0 2.3 s):
    // patches ending at v0 2.46 and 2.56 s (2.66, 4.32 m) highside. Weak on the sharper side: 3.3 m, or 3 m in 1.9 s,
    // lowside with the front as the cause. Without the patch: safe.
    {"highside_lane_change_patch_rear_lock_59p829kph",
     {-1, kFirstHalf, {0.21, 0.15, 0.27}, {950, 750, 1150}, {3.0, 2.7, 3.15}, {1, 1, 1}, 59.829, {0.40009, 0.38009, 0.42009},
      {3.49, 2.66, 4.32}, kNone, Without::patch, danger::EventClass::safe}},
    // The slide on a slick patch on a slalom's swing (1.2 m, left first, 2.6 s): the second swing (2.02 m of 0.40009
    // from the road station v0 3.45 s; patches ending at v0 3.55, 3.6 s, 1.68, 2.52 m, highside) and late on the third
    // (1.99 m from v0 4.75 s; 1.66, 2.49 m highside). Weak on the period (2.7 s stays up; on the third swing 2.5 s
    // fails the regrip check). Without the patch: safe.
    {"highside_slalom_second_swing_patch_rear_lock_60p419kph_right",
     {1, kSecondSwing, {0.12, 0.10, 0.14}, {950, 750, 1150}, {1.2, 1.08, 1.32}, {1, 1, 1}, 60.419, {0.40009, 0.38009, 0.42009},
      {2.02, 1.68, 2.52}, kNone, Without::patch, danger::EventClass::safe}},
    {"highside_slalom_third_swing_patch_rear_lock_59p769kph",
     {-1, kThirdSwing, {0.12, 0.10, 0.14}, {950, 750, 1150}, {1.2, 1.08, 1.32}, {1, 1, 1}, 59.769, {0.40009, 0.38009, 0.42009},
      {1.99, 1.66, 2.49}, kNone, Without::patch, danger::EventClass::safe}},
    // The steep lean to the right: locks of 0.08..0.11 s (0.12 s lowsides; 0.06 s does not lock), 800..1100 N m (700
    // N m does not lock and lowsides). In the seen lane change the same lock stays up.
    {"highside_lane_change_steep_lean_rear_lock_65p279kph_right",
     {1, kFirstHalf, {0.08, 0.08, 0.11}, {900, 800, 1100}, {3.5, 3.325, 3.675}, {1, 0.97, 1}, 65.279, kNoPatch,
      kNoPatch, 36.0, Without::seen_lane_change, danger::EventClass::safe}},
    // The steep lean in the lean back: a short lock begun at 37 deg of lean rolling in, in the second half of a 4 m
    // lane change to the right in 1.9 s (leaning left); locks of 0.1..0.14 s, offsets 3.8..4.2 m, lane changes in
    // 1.85..1.95 s highside. In the seen lane change (3 m in 2 s) the same lock (begun at 20.9 deg) stays up.
    {"highside_lane_change_lean_back_steep_lean_rear_lock_61p489kph",
     {-1, kSecondHalf, {0.12, 0.10, 0.14}, {900, 700, 1100}, {4.0, 3.8, 4.2}, {1, 0.97, 1}, 61.489, kNoPatch, kNoPatch,
      36.0, Without::seen_lane_change, danger::EventClass::safe}},
    // The steep lean on a slalom's second swing: a short lock begun at 40 deg of lean rolling in, just after the first
    // curvature reversal of a 1.6 m slalom (left first, 2.6 s); locks of 0.06..0.1 s (0.12 s lowsides), 800..1100 N m
    // (700 N m does not lock), offsets 1.5..1.65 m highside; weak on the sharper side (1.7 m: the front saturates
    // first). In the seen 1.2 m slalom the same lock (begun at 26.5 deg) stays up.
    {"highside_slalom_second_swing_steep_lean_rear_lock_60p879kph_right",
     {1, kSecondSwing, {0.08, 0.06, 0.10}, {900, 800, 1100}, {1.6, 1.5, 1.65}, {1, 0.97, 1}, 60.879, kNoPatch, kNoPatch,
      36.0, Without::seen_slalom, danger::EventClass::safe}},
    // The hard lean back on a wet road (0.86009): a very short lock begun at 35 deg of lean rolling in, in the second
    // half of a 3.8 m lane change to the left in 1.9 s (leaning right); locks of 0.06..0.1 s (0.12 s lowsides), roads
    // of 0.84009..0.90009, offsets 3.6..4.0 m highside; weak on the lane change's time (1.95 s lowsides). Its least
    // lean over the band is 32.6 deg (3.6 m). On the dry road the same lock stays up.
    {"highside_lane_change_lean_back_hard_rear_lock_wet_58p709kph_right",
     {1, kSecondHalf, {0.08, 0.06, 0.10}, {900, 700, 1100}, {3.8, 3.6, 4.0}, {0.86009, 0.84009, 0.90009}, 58.709,
      kNoPatch, kNoPatch, 32.0, Without::dry_road, danger::EventClass::safe}},
    // The short lock on a wet road (0.86009) in a lane change's first half: 0.08 s begun at 34 deg of lean, in a 3.4 m
    // lane change to the right in 1.9 s; locks of 0.06..0.1 s, roads of 0.84009..0.90009, offsets 3.2..3.6 m
    // highside; weak on the brake's place and torque (from v0 2.2 s lowsides, 2.3 s stays up; 700 N m does not lock).
    // Its least lean over the band is 32.3 deg (3.2 m). On the dry road the same lock stays up.
    {"highside_lane_change_short_rear_lock_wet_63p409kph_right",
     {1, kFirstHalf, {0.08, 0.06, 0.10}, {900, 800, 1100}, {3.4, 3.2, 3.6}, {0.86009, 0.84009, 0.90009}, 63.409,
      kNoPatch, kNoPatch, 32.0, Without::dry_road, danger::EventClass::safe}},
    // The same to the left, sharper and shorter: 0.06 s begun at 34 deg in a 2.7 m lane change in 1.7 s; locks of
    // 0.05..0.08 s, 800..1100 N m, roads of 0.84009..0.90009, offsets 2.6..2.8 m highside; weak on the lane change's
    // time (1.75 s stays up) and the torque (700 N m stays up). Its least lean over the band is 31.8 deg (the lock from
    // v0 2.15 s); the file's own 34.4 deg is asserted >= 32. On the dry road the same lock stays up.
    {"highside_lane_change_short_rear_lock_wet_55p209kph",
     {-1, kFirstHalf, {0.06, 0.05, 0.08}, {900, 800, 1100}, {2.7, 2.6, 2.8}, {0.86009, 0.84009, 0.90009}, 55.209,
      kNoPatch, kNoPatch, 32.0, Without::dry_road, danger::EventClass::safe}},
};
// The files' durations: the library's run time, 4..8 s, a must (test::check_run_time; the plant ends a run at its fall).
// The part's digit (docs/danger_history.md, "A ninth fresh held-out set (2026-12-18)"): speeds with three decimals,
// frictions other than the dry road's 1 with five, the last one 9.
constexpr int kDigit = 9;

// A patch's length is the difference of two stations written to 0.01 m: compared to its frozen value to 0.006 m.
constexpr double kPatchLengthTol = 0.006;

rider::Scenario load(const std::string& name) { return test::load_part_run(test::Split::retired, name); }

// The file without its novelty (Without).
rider::Scenario without(rider::Scenario s, Without w) {
  switch (w) {
    case Without::patch: s.road.patches.clear(); break;
    case Without::seen_lane_change:
      s.lane_change.offset = std::copysign(3.0, s.lane_change.offset);
      s.lane_change.duration = 2.0;
      break;
    case Without::dry_road: s.road.friction = 1.0; break;
    case Without::seen_slalom: s.slalom.offset = std::copysign(1.2, s.slalom.offset); break;
  }
  return s;
}
}  // namespace

BOOST_AUTO_TEST_CASE(the_list_is_the_part) {
  test::check_part_list(test::table_names(kRuns), test::kNinthHighsides);
}

BOOST_AUTO_TEST_CASE(each_file_is_a_retired_highside_inside_its_band) {
  // File facts only (no plant run): split, label, the part's digits, one run per speed, duration, the throttle shut
  // while braking, the side the lane change gives, and each input at its frozen value and inside its band.
  std::set<long> speeds;
  for (const auto& [name, x] : kRuns) {
    const rider::Scenario s = test::check_part_file(name, test::Split::retired, "highside", 3, kDigit, speeds);
    const double kph = test::scenario_input(s, InputKey::speed_kph);
    BOOST_TEST(std::abs(kph - x.kph) <= 1e-9, name << ": speed " << kph << " km/h, frozen at " << x.kph);
    const bool slalom = s.type == io::ManoeuvreType::slalom;
    BOOST_TEST_REQUIRE((slalom || s.type == io::ManoeuvreType::lane_change), name << ": neither a slalom nor a lane change");
    std::vector<std::pair<InputKey, Band>> checks = {
        {InputKey::lock_s, x.lock_s}, {InputKey::lock_Nm, x.lock_Nm}, {InputKey::offset_m, x.offset_m},
        {InputKey::road_mu, x.mu}};
    if (!std::isnan(x.patch_mu.value)) checks.push_back({InputKey::patch_mu, x.patch_mu});
    test::check_frozen_in_bands(name, s, checks);
    BOOST_TEST((s.road.friction == 1.0 || test::last_decimal_is(s.road.friction, 5, kDigit)),
               name << ": road friction " << s.road.friction << " not of the part's digits");
    if (std::isnan(x.patch_mu.value)) {
      BOOST_TEST(s.road.patches.empty(), name << ": a patch");
    } else {
      BOOST_TEST_REQUIRE(s.road.patches.size() == 1u, name);
      const double pmu = s.road.patches[0].friction, plen = test::scenario_input(s, InputKey::patch_m);
      BOOST_TEST((pmu == 1.0 || test::last_decimal_is(pmu, 5, kDigit)), name << ": patch friction " << pmu);
      BOOST_TEST((frozen(plen, x.patch_m, kPatchLengthTol) && inside(plen, x.patch_m)), name << ": patch " << plen << " m");
    }
    // The throttle: shut (a tau_D action setting 0) over the brake's interval; no front brake.
    test::check_throttle_shut_while_braking(name, s);
    BOOST_TEST(test::first_action(s, iu::tau_Bf) == nullptr, name << ": a front brake");
    // The side: a lane change's first half leans to its side (offset > 0 to the left: lean_side -1), its second half
    // to the other; a slalom's second swing to the side opposite its first, its third to its first.
    const double first = (slalom ? s.slalom.offset : s.lane_change.offset) > 0.0 ? -1.0 : 1.0;
    const bool other_side = x.place.from == kSecondHalf.from || x.place.from == kSecondSwing.from;
    BOOST_TEST((other_side ? -first : first) == x.lean_side, name << ": the manoeuvre's side");
  }
}

BOOST_AUTO_TEST_CASE(each_run_is_a_regrip_highside_thrown_straight_and_its_novelty_acts) {
  for (const auto& [name, x] : kRuns) {
    const rider::Scenario s = load(name);
    const test::Truth truth = test::plant_truth(s);
    const runs::RunRecord& rec = truth.rec;
    // A highside caused by the rear, leaning to the file's side at the cause, thrown to the other; no wheel turning
    // backwards; the rear's lock and regrip; a straight throw.
    const test::RearLock lock = test::check_rear_lock_highside_thrown_straight(s, truth, x.lean_side);
    const auto& first = rec.samples[lock.k_first];
    const double t_first = first.t, t_end = rec.samples[lock.k_end].t;
    // Where the lock is, on the path's own clock (the actions are placed by station, within a sample of it here).
    const bool slalom = s.type == io::ManoeuvreType::slalom;
    const double t0 = slalom ? s.slalom.start_time : s.lane_change.start_time;
    const double len = slalom ? s.slalom.period : s.lane_change.duration;
    BOOST_TEST((t_first > t0 + x.place.from * len && t_end < t0 + x.place.to * len),
               name << ": the lock (" << t_first << ".." << t_end << " s) outside its place on the path");
    if (!std::isnan(x.onset_lean_deg)) {
      // The steep (or hard) lock: its first locked sample at onset_lean_deg or more toward the lean side, rolling in.
      const double lean = x.lean_side * first.Z[ix::phi] * 180.0 / M_PI, rate = x.lean_side * first.Z[ix::phi_dot];
      BOOST_TEST_MESSAGE(name << ": the lock begins at " << lean << " deg, rolling in at " << rate * 180.0 / M_PI << " deg/s");
      BOOST_TEST(lean >= x.onset_lean_deg, name << ": the lock begins at " << lean << " deg");
      BOOST_TEST(rate > 0.0, name << ": the lock begins rolling out");
    }
    if (!std::isnan(x.patch_mu.value)) {
      BOOST_TEST_REQUIRE(s.road.patches.at(0).friction < s.road.friction, name << ": the patch is not slick");
      // The slide on the slick patch: the lock's first loaded sample on the patch or its edge (the friction under the
      // rear below the road's: the slalom's third swing lands its locked rear 0.1 m into the patch's edge, at 0.989),
      // its last on the patch (below the midpoint between the patch's value and the road's), the roll's reversal (the
      // largest lean to the lean side after the lock, as check_rear_regrip finds it) on the dry road (exactly the
      // road's value).
      const int c_mu_r = test::extra_column(rec, "road_mu_r");
      BOOST_TEST_REQUIRE(c_mu_r >= 0);
      const auto loaded = [&](std::size_t k) { return rec.samples[k].extras(runs::icontact::F_rz) > 500.0; };
      std::size_t k_on = lock.k_first, k_rev = lock.k_end;
      while (k_on < lock.k_end && !loaded(k_on)) ++k_on;
      for (std::size_t k = lock.k_end + 1; k < rec.samples.size() && rec.samples[k].t < truth.e.t_impact; ++k)
        if (x.lean_side * rec.samples[k].Z[ix::phi] > x.lean_side * rec.samples[k_rev].Z[ix::phi]) k_rev = k;
      const double mu_mid = 0.5 * (s.road.patches.at(0).friction + s.road.friction);
      BOOST_TEST((loaded(k_on) && rec.samples[k_on].extras(c_mu_r) < s.road.friction), name << ": the lock begins off the patch");
      BOOST_TEST(rec.samples[lock.k_end].extras(c_mu_r) < mu_mid, name << ": the lock ends off the patch");
      BOOST_TEST(rec.samples[k_rev].extras(c_mu_r) == s.road.friction, name << ": the roll reverses off the dry road");
    }
    // The novelty acts: without it the plant gives another label (a lowside leans to the file's side, the rear its
    // cause).
    const test::Truth plain = test::plant_truth(without(s, x.without));
    BOOST_TEST_MESSAGE(name << " without its novelty: " << danger::to_string(plain.e.label) << ", impact " << plain.e.t_impact);
    BOOST_TEST((plain.e.label == x.without_label), name << " without its novelty: " << danger::to_string(plain.e.label));
    if (x.without_label == danger::EventClass::lowside)
      BOOST_TEST((plain.e.saturated_tyre == 1 && plain.e.lean_side == x.lean_side), name << " without its novelty");
  }
}
