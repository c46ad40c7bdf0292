// The highsides of the sixth fresh held-out set (docs/danger_history.md, "A sixth fresh held-out set (2026-12-16)",
// "Highsides"): the facts each file states about its plant truth, beyond the label that danger_scenarios_test checks
// for every file. Plant truth only (the realistic plant as `moto danger` runs it, and event_truth); no monitor, no
// estimator. 13 plant runs.
// Seen at the sixth look (2026-12-16) and retired from the library on 2026-12-17: the files live in
// scenarios/danger_retired, tuning runs that `moto danger` runs only when asked (docs/danger.md, "Retired runs").
// danger_scenarios_test reads the library only now: the label of each retired file is this test's to check.
#define BOOST_TEST_MODULE danger_sixth_set_highsides_test
#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <string>

#include "danger_sixth_set_highsides.hpp"
#include "moto/estimator/state.hpp"
#include "plant_truth.hpp"
#include "rear_regrip_check.hpp"
#include "set_part_check.hpp"

using namespace moto;

namespace {
constexpr double kG = 9.81;  // [m/s^2] the g of the files' lateral demands (radius = v0^2 / (g_demand kG))

// The part's speed list (docs/danger_history.md, "A sixth fresh held-out set (2026-12-16)": class B of the free half-km/h
// speeds from 36 km/h up, dealt to the highside part; below 36 km/h one-decimal speeds ending in .4 or .6, none used).
const std::set<double> kSpeedListKph = {37.5, 40.5,  43.5,  46.5,  50.5,  53.5,  56.5,  59.5,  62.5,  65.5,
                                        68.5, 71.5,  75.5,  78.5,  82.5,  86.5,  89.5,  92.5,  95.5,  98.5,
                                        101.5, 104.5, 107.5, 110.5, 113.5, 116.5, 119.0, 121.5, 123.5, 125.5,
                                        128.5, 130.5, 132.5, 135.5, 137.5, 140.5, 142.5, 144.5, 147.0, 149.0};

// What each file states: the side leaned to at the cause (+1 right, -1 left; thrown to the other); its main input as
// frozen and the band of it measured on the plant (highsides with the rear's regrip and a straight throw at both ends,
// the frozen value inside): the rear brake's duration [s] for a lock or stab (Band::duration), or its torque [N m] for
// the patch run (Band::torque); its geometry as frozen and the band of it measured on the plant (highsides at both
// ends; the 65.5 km/h turn's 0.33 g end without passing the regrip check): the lateral demand [g] of a turn, or the
// offset's magnitude [m] of a slalom or lane change; and its speed as frozen [km/h]. The test fails if a file's input,
// geometry or speed moved from its frozen value or out of its band.
enum class Band { duration, torque };
struct Expected {
  int lean_side;
  Band band;
  double input, lo, hi;          // the main input as frozen and its band (inclusive)
  double geo, geo_lo, geo_hi;    // the geometry as frozen and its band: g of a turn, |offset| [m] otherwise
  double kph;                    // the speed as frozen [km/h]
};
const std::map<std::string, Expected> kRuns = {
    {"highside_rear_lock_65_5kph", {-1, Band::duration, 0.5, 0.45, 0.55, 0.3, 0.27, 0.33, 65.5}},
    {"highside_rear_lock_86_5kph", {-1, Band::duration, 0.47, 0.43, 0.50, 0.28, 0.25, 0.33, 86.5}},
    {"highside_rear_lock_92_5kph", {-1, Band::duration, 0.52, 0.50, 0.65, 0.25, 0.25, 0.30, 92.5}},
    {"highside_rear_lock_75_5kph_right", {1, Band::duration, 0.365, 0.33, 0.40, 0.31, 0.28, 0.33, 75.5}},
    {"highside_rear_brake_stab_68_5kph", {-1, Band::duration, 0.44, 0.40, 0.48, 0.35, 0.32, 0.38, 68.5}},
    {"highside_slalom_rear_lock_59_5kph_right", {1, Band::duration, 0.22, 0.15, 0.30, 1.4, 1.26, 1.54, 59.5}},
    {"highside_slalom_rear_lock_71_5kph", {-1, Band::duration, 0.27, 0.20, 0.35, 1.5, 1.35, 1.65, 71.5}},
    {"highside_slalom_rear_lock_43_5kph", {-1, Band::duration, 0.22, 0.10, 0.30, 1.2, 1.08, 1.32, 43.5}},
    {"highside_slalom_rear_lock_82_5kph_right", {1, Band::duration, 0.27, 0.15, 0.35, 1.8, 1.62, 1.98, 82.5}},
    // weak: a 0.9 m offset stays up, so the geometry band's lower end is the frozen 1 m
    {"highside_slalom_rear_lock_37_5kph_right", {1, Band::duration, 0.26, 0.18, 0.35, 1.0, 1.0, 1.1, 37.5}},
    {"highside_lane_change_rear_lock_53_5kph", {-1, Band::duration, 0.3, 0.25, 0.35, 3.5, 3.15, 3.85, 53.5}},
    {"highside_lane_change_rear_lock_78_5kph_right", {1, Band::duration, 0.3, 0.25, 0.40, 3.5, 3.15, 3.85, 78.5}},
    {"highside_patch_rear_brake_89_5kph_right", {1, Band::torque, 340.0, 300.0, 375.0, 0.2, 0.2, 0.23, 89.5}},
};
// Every file's speed was measured 2 km/h either side of its own (highside at both).
constexpr double kSpeedBandKph = 2.0;
// The patch run's patch: friction and length [m] as frozen and their bands measured on the plant (0.26..0.345 and
// 4.5..5.5 m highside).
constexpr double kPatchFriction = 0.305, kPatchFrictionLo = 0.26, kPatchFrictionHi = 0.345;
constexpr double kPatchLength = 5.0, kPatchLengthLo = 4.5, kPatchLengthHi = 5.5;
const std::string kPatchRun = "highside_patch_rear_brake_89_5kph_right";
// The upper bound of the files' durations [s]: the plant ends a run at its fall; the latest impact (the patch run's,
// its brake at 5 s, its impact at 6.83 s) fits in 7.5 s (docs/danger_history.md, "A sixth fresh held-out set (2026-12-16)":
// a dangerous run needs its lead-in and its event only).
constexpr double kMaxDuration = 7.5;

// The straight throw (test::lowest_fall_rate_after_reversal, test::kRollBackRate): tests/support/rear_regrip_check.hpp.
// Measured on the 13 files (plant only): +0.048..+0.152 rad/s; the caught throws of the band's two-stage variants
// reach -0.3..-3.3 rad/s.

// The file's tau_Br action (each file has exactly one).
const io::InputEvent& rear_brake(const rider::Scenario& s) {
  const auto it = std::find_if(s.input_events.begin(), s.input_events.end(),
                               [](const io::InputEvent& a) { return a.input == iu::tau_Br; });
  BOOST_REQUIRE(it != s.input_events.end());
  return *it;
}
}  // namespace

BOOST_AUTO_TEST_CASE(the_list_is_the_part) {
  // The part's names (tests/bridge/danger_sixth_set_highsides.hpp) are exactly the runs checked here: 13 highsides,
  // each at its own speed from the part's list.
  test::check_part_list(test::table_names(kRuns), test::kSixthHighsides, 13u);
}

BOOST_AUTO_TEST_CASE(each_file_is_a_retired_highside_inside_its_band) {
  // File facts only (no plant run): split, label, speed in the part's list and unique, duration, and the speed, main
  // input, geometry (and the patch run's patch) at their frozen values and inside the bands measured on the plant.
  std::set<double> speeds;
  for (const auto& [name, x] : kRuns) {
    const rider::Scenario s = test::load_part_run(test::Split::retired, name);
    test::check_split(name, s, test::Split::retired, "highside");
    const double kph = std::round(s.speed * 3.6 * 10.0) / 10.0;  // the file's speed_kph (one decimal at most)
    BOOST_TEST(kSpeedListKph.count(kph) == 1u, name << ": " << kph << " km/h not in the part's list");
    BOOST_TEST(speeds.insert(kph).second, name << ": a second run of the part at " << kph << " km/h");
    BOOST_TEST(s.duration <= kMaxDuration, name);
    BOOST_TEST(std::abs(kph - x.kph) <= 1e-9, name << ": speed " << kph << " km/h, frozen at " << x.kph);
    BOOST_TEST(std::abs(kph - x.kph) <= kSpeedBandKph, name << ": speed " << kph << " km/h out of its band");
    // The main input: written in the file to the digits it was frozen with, so compared to 1e-9 (the parser's
    // rounding only).
    const io::InputEvent& br = rear_brake(s);
    const double input = x.band == Band::duration ? br.duration : br.value;
    BOOST_TEST(std::abs(input - x.input) <= 1e-9,
               name << ": the rear brake's input " << input << ", frozen at " << x.input);
    BOOST_TEST((input >= x.lo && input <= x.hi), name << ": the rear brake's input " << input << " out of its band");
    // The geometry: a turn's g from its radius, which the file gives to 0.1 m (v0^2 / (g kG) rounded to +-0.05 m), so
    // its g is the frozen g to within g * 0.05 m / radius (<= 1.7e-4 g for these files); an offset is written as
    // frozen (1e-9, the parser's rounding).
    double geo = 0.0, slack = 1e-9;
    if (s.type == io::ManoeuvreType::turn) {
      geo = s.speed * s.speed / (s.turn.radius * kG);
      slack = x.geo * 0.05 / s.turn.radius;
    }
    if (s.type == io::ManoeuvreType::slalom) geo = std::abs(s.slalom.offset);
    if (s.type == io::ManoeuvreType::lane_change) geo = std::abs(s.lane_change.offset);
    BOOST_TEST(std::abs(geo - x.geo) <= slack, name << ": geometry " << geo << ", frozen at " << x.geo);
    BOOST_TEST((geo >= x.geo_lo - slack && geo <= x.geo_hi + slack),
               name << ": geometry " << geo << " out of its band");
    if (name == kPatchRun) {
      BOOST_REQUIRE(s.road.patches.size() == 1u);
      const double mu = s.road.patches[0].friction, len = s.road.patches[0].end - s.road.patches[0].start;
      BOOST_TEST(std::abs(mu - kPatchFriction) <= 1e-9, name << ": patch friction " << mu);
      BOOST_TEST((mu >= kPatchFrictionLo && mu <= kPatchFrictionHi), name << ": patch friction out of its band");
      BOOST_TEST(std::abs(len - kPatchLength) <= 1e-9, name << ": patch length " << len << " m");
      BOOST_TEST((len >= kPatchLengthLo && len <= kPatchLengthHi), name << ": patch length out of its band");
    }
    // The side: a right turn / a slalom or lane change to the right first leans right (+1), and the reverse.
    const double first = s.type == io::ManoeuvreType::turn          ? s.turn.direction
                         : s.type == io::ManoeuvreType::slalom      ? s.slalom.offset
                         : s.type == io::ManoeuvreType::lane_change ? s.lane_change.offset
                                                                    : 0.0;
    BOOST_TEST((first > 0.0 ? -1 : 1) == x.lean_side, name << ": the manoeuvre's side");
  }
}

BOOST_AUTO_TEST_CASE(each_run_is_a_regrip_highside_thrown_straight) {
  for (const auto& [name, x] : kRuns) {
    const rider::Scenario s = test::load_part_run(test::Split::retired, name);
    const test::Truth truth = test::plant_truth(s);
    const runs::RunRecord& rec = truth.rec;
    // A highside caused by the rear, leaning to the file's side at the cause, thrown to the other; no wheel turning
    // backwards; the rear's lock and regrip; a straight throw (tests/support/rear_regrip_check.hpp).
    const test::RearLock lock = test::check_rear_lock_highside_thrown_straight(s, truth, x.lean_side);
    // In a slalom or lane change the lock ends before the path's first curvature reversal (start + period / 4 of a
    // slalom's first half-wave, start + duration / 2 of a lane change; the quintic's curvature changes sign at its
    // middle). This alone does not show that the throw is the regrip's: the rider's own roll back is already under
    // way at the release (docs/danger_history.md, "A sixth fresh held-out set (2026-12-16)", "Highsides"). What does is
    // check_rear_lock_regrip above (the roll reversing within 0.5 s of the release with the rear regripped) and the
    // straight throw to the fall limit, past the path's own lean.
    const double t_lock_end = rec.samples[lock.k_end].t;
    if (s.type == io::ManoeuvreType::slalom)
      BOOST_TEST(t_lock_end < s.slalom.start_time + 0.25 * s.slalom.period, name);
    if (s.type == io::ManoeuvreType::lane_change)
      BOOST_TEST(t_lock_end < s.lane_change.start_time + 0.5 * s.lane_change.duration, name);
    if (name == kPatchRun) {
      // The rear's slide begins on the patch and its regrip is on the dry road: the cause (the rear's first past-peak
      // sample) and the lock's first sample with the friction under the rear below the patch edge's midpoint between
      // the patch's value and the dry road's 1; the lock's last sample (the brake's release) on the dry road, the
      // friction under the rear exactly 1 (past the patch's edge, where the smoothstep is complete).
      test::check_lock_across_edge(name, truth, lock, s.road.patches.at(0).friction, 1.0);
    }
  }
}
