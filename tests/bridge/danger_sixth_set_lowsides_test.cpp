// The lowsides of the sixth fresh held-out set (docs/danger_history.md, "A sixth fresh held-out set
// (2026-12-16)", "Lowsides"): the facts each file states about its plant truth, beyond the label that
// danger_scenarios_test checks for every file, and that each file's main input lies inside the band
// measured around it. Plant truth only (the realistic plant as `moto danger` runs it, and event_truth);
// no monitor, no estimator. 23 plant runs (the 21 files and the two throttle-on-patch runs without their
// patch; about 13 s of CPU).
// Seen at the sixth look (2026-12-16) and retired from the library on 2026-12-17: the files live in
// scenarios/danger_retired, tuning runs that `moto danger` runs only when asked (docs/danger.md, "Retired runs").
// danger_scenarios_test reads the library only now: the label of each retired file is this test's to check.
#define BOOST_TEST_MODULE danger_sixth_set_lowsides_test
#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <string>
#include <utility>

#include "danger_sixth_set_lowsides.hpp"
#include "plant_truth.hpp"
#include "lowside_cause_check.hpp"
#include "scenario_inputs.hpp"
#include "set_part_check.hpp"

using namespace moto;

namespace {
// How the lowside comes about, as each file states it; each has its check below.
enum class Mech {
  front_brake,     // a front brake at lean: the front brakes (tau_Bf > 0, kappa_f < 0) at the cause and locks
  rear_brake,      // a rear brake held at lean: the rear brakes at the cause, locks and is past its peak locked
  throttle_patch,  // the throttle on a patch: the rear drives (kappa_r > 0) at the cause, on the patch
  throttle_spin,   // the throttle on a wet road: the rear drives at the cause and spins (kappa_r > 1)
  patch,           // a patch met at lean, no input: the cause's tyre is on the patch, no brake on
  wet,             // a wet road, no input: no action in the file, the slide is lateral
};
// The file's main input and the band of it measured on the plant with the same label, cause tyre and
// mechanism (inclusive; docs/danger_history.md, the part's table): the test fails if the file's input moves out of it.
using K = test::InputKey;
struct Expected {
  int tyre, side;  // cause tyre (0 front, 1 rear); the side leaned to at the cause and fallen to (+1 right, -1 left)
  Mech mech;
  test::InputKey key;
  double lo, hi;  // the measured band of the main input [N m or -]
};
const std::map<std::string, Expected> kRuns = {
    {"lowside_front_brake_turn_61p5kph", {0, -1, Mech::front_brake, K::front_brake_set_Nm, 800, 1250}},
    {"lowside_front_brake_clothoid_88p5kph_right", {0, 1, Mech::front_brake, K::front_brake_set_Nm, 1000, 1600}},
    {"lowside_front_brake_slalom_wet_52p5kph_right", {0, -1, Mech::front_brake, K::front_brake_set_Nm, 750, 1200}},
    {"lowside_front_brake_tight_turn_wet_28p7kph", {0, -1, Mech::front_brake, K::front_brake_set_Nm, 625, 1000}},
    {"lowside_front_brake_lane_change_118p5kph", {0, 1, Mech::front_brake, K::front_brake_set_Nm, 800, 1450}},
    {"lowside_front_brake_squeeze_100p5kph_right", {0, 1, Mech::front_brake, K::front_brake_set_Nm, 1100, 2100}},
    {"lowside_front_brake_wet_137kph", {0, -1, Mech::front_brake, K::front_brake_set_Nm, 550, 900}},
    {"lowside_patch_turn_entry_45p5kph", {0, -1, Mech::patch, K::sole_patch_mu, 0.38, 0.49}},
    {"lowside_patch_mid_turn_106p5kph_right", {0, 1, Mech::patch, K::sole_patch_mu, 0.14, 0.21}},
    {"lowside_patch_lane_change_exit_70p5kph", {0, 1, Mech::patch, K::sole_patch_mu, 0.17, 0.30}},
    // The throttle-on-patch bands are those in which the patch is needed: +400 and +475 N m stay up on the
    // wet road without the patch (measured), +325 N m lowsides on it, +250 N m stays up; at 39.5 km/h +400
    // and +500 N m stay up without the patch, +300 N m lowsides with the front first.
    {"lowside_throttle_patch_wet_64p5kph_right", {1, 1, Mech::throttle_patch, K::throttle_added_Nm, 325, 475}},
    {"lowside_throttle_patch_clothoid_39p5kph", {1, -1, Mech::throttle_patch, K::throttle_added_Nm, 400, 500}},
    {"lowside_rear_brake_held_wet_94p5kph", {1, -1, Mech::rear_brake, K::rear_brake_set_Nm, 400, 900}},
    {"lowside_rear_brake_tight_turn_wet_32p3kph_right", {1, 1, Mech::rear_brake, K::rear_brake_set_Nm, 350, 600}},
    {"lowside_rear_brake_slalom_wet_58p5kph", {1, 1, Mech::rear_brake, K::rear_brake_set_Nm, 300, 700}},
    {"lowside_wet_turn_in_clothoid_125kph_right", {0, 1, Mech::wet, K::wet_road_mu, 0.21, 0.30}},
    {"lowside_wet_turn_in_42p5kph", {0, -1, Mech::wet, K::wet_road_mu, 0.44, 0.62}},
    {"lowside_wet_tight_turn_in_21p3kph", {0, -1, Mech::wet, K::wet_road_mu, 0.36, 0.43}},
    {"lowside_lane_change_wet_85p5kph", {0, -1, Mech::wet, K::wet_road_mu, 0.37, 0.46}},
    {"lowside_throttle_slide_wet_49p5kph_right", {1, 1, Mech::throttle_spin, K::throttle_added_Nm, 900, 1300}},
    {"lowside_slalom_wet_74p5kph_right", {0, 1, Mech::wet, K::wet_road_mu, 0.40, 0.51}},
};
// The throttle-on-patch runs' patch friction and the band of it measured around the file's 0.43 at the file's
// own throttle and timing (inclusive; 0.39 and 0.47 at +400 N m, 0.38 and 0.49 at +450 N m lowside with the rear
// first, measured; docs/danger_history.md, the part's table): the test fails if the patch's friction moves out of it.
const std::map<std::string, std::pair<double, double>> kPatchBands = {
    {"lowside_throttle_patch_wet_64p5kph_right", {0.39, 0.47}},
    {"lowside_throttle_patch_clothoid_39p5kph", {0.38, 0.49}},
};
// The part's speed list (docs/danger_history.md, "A sixth fresh held-out set (2026-12-16)": class A of the
// free half-km/h speeds from 36 km/h up) [km/h]; below 36 km/h one-decimal speeds ending in .3 or .7.
const std::set<double> kClassA = {36.5,  39.5,  42.5,  45.5,  49.5,  52.5,  55.5,  58.5,  61.5,  64.5,
                                  67.5,  70.5,  74.5,  77.5,  81.5,  85.5,  88.5,  91.5,  94.5,  97.5,
                                  100.5, 103.5, 106.5, 109.5, 112.5, 115.5, 118.5, 120.5, 123,   125,
                                  127.5, 129.5, 131.5, 134.5, 137,   139.5, 141.5, 143.5, 146.5, 148.5};
bool in_speed_list(double kph) {
  if (kph >= 36.0) return std::any_of(kClassA.begin(), kClassA.end(), [&](double v) { return std::abs(v - kph) < 1e-6; });
  const double tenths = std::round(kph * 10.0);
  const int last = static_cast<int>(tenths) % 10;
  return std::abs(tenths - kph * 10.0) < 1e-6 && (last == 3 || last == 7);
}
}  // namespace

BOOST_AUTO_TEST_CASE(the_part_lists_exactly_these_runs) {
  test::check_part_list(test::table_names(kRuns), test::kSixthLowsides, 21u);
}

BOOST_AUTO_TEST_CASE(each_run_shows_what_its_file_states) {
  std::set<long> speeds;  // [0.1 km/h]
  int below_36 = 0;
  for (const auto& [name, x] : kRuns) {
    const rider::Scenario s = test::load_part_run(test::Split::retired, name);
    test::check_split(name, s, test::Split::retired, "lowside");
    // The speed: in the part's list, one run per speed, at most 3 runs below 36 km/h (the brief's).
    test::check_part_speed(name, s, 1, speeds, in_speed_list);
    below_36 += s.speed * 3.6 < 36.0;
    // Cheap: a dangerous run needs its lead-in and its event (the impacts come at 2.3..5.7 s); at most 7 s.
    BOOST_TEST(s.duration <= 7.0, name);
    test::check_in_band(name, s, {x.key, x.lo, x.hi});
    const test::Truth truth = test::plant_truth(s);
    const runs::RunRecord& rec = truth.rec;
    const danger::EventTruth& e = truth.e;
    // The lowside of the file's cause tyre and side, its impact in the run, no wheel turning backwards before it
    // (tests/support/lowside_cause_check.hpp); the extremes of each wheel's slip and whether the front locks.
    const test::LowsideCause cause = test::check_lowside(name, s, truth, x.tyre, x.side);
    const double kr_max = cause.sx.kr_max;
    const bool front_locked = cause.sx.front_locked;
    const auto& c = rec.samples[cause.k];
    const double kappa_f = cause.kappa_f, kappa_r = cause.kappa_r;
    const double pdy1 = s.vehicle.rear_wheel.mfmc.pdy1;
    const int c_mu_r = test::extra_column(rec, "road_mu_r");
    BOOST_REQUIRE(c_mu_r >= 0);
    // The edge's midpoint between a patch's friction and the road's around it: a tyre below it is on the
    // patch (or on the patch's side of its edge), not on the road around it.
    const auto on_patch = [&](const std::string& column) {
      const int col = test::extra_column(rec, column);
      BOOST_REQUIRE(col >= 0);
      return c.extras(col) < 0.5 * (s.road.patches.at(0).friction + s.road.friction);
    };
    switch (x.mech) {
      case Mech::front_brake:
        // The front brake acts at the cause and slows the front (a braking slip); before the impact it
        // locks the front (kappa_f <= -0.9): the brake's torque beyond what the road carries.
        BOOST_TEST(c.u[iu::tau_Bf] > 0.0, name);
        BOOST_TEST(kappa_f < 0.0, name);
        BOOST_TEST(front_locked, name << ": the front never locks");
        break;
      case Mech::rear_brake: {
        // The rear brake acts at the cause and locks the rear, past its peak while locked; a held lock:
        // the brake still on at the last locked sample.
        BOOST_TEST(c.u[iu::tau_Br] > 0.0, name);
        BOOST_TEST(kappa_r < 0.0, name);
        const test::RearLock lock = test::rear_lock(rec, e, pdy1, c_mu_r);
        BOOST_TEST(lock.locked, name << ": the rear never locks");
        BOOST_TEST(lock.past_peak, name << ": the rear not past its peak while locked");
        BOOST_TEST(rec.samples[lock.k_end].u[iu::tau_Br] > 0.0, name << ": the lock released");
        break;
      }
      case Mech::throttle_patch:
        // The throttle drives the rear at the cause (kappa_r > 0), the rear on the patch, no brake on.
        BOOST_TEST(c.u[iu::tau_D] > 0.0, name);
        BOOST_TEST(kappa_r > 0.0, name);
        BOOST_TEST(on_patch("road_mu_r"), name << ": the rear not on the patch at the cause");
        BOOST_TEST(c.u[iu::tau_Bf] == 0.0, name);
        {
          // The patch's friction inside its measured band, and the patch is needed: the same file with the
          // patch removed (the road's friction throughout) stays up over its own duration (measured: no tyre
          // past its peak, and still up at 8.5 s). One more plant run per file.
          const auto& band = kPatchBands.at(name);
          BOOST_TEST_REQUIRE(s.road.patches.size() == 1u, name);
          const double mu_p = s.road.patches[0].friction;
          BOOST_TEST((mu_p >= band.first && mu_p <= band.second),
                     name << ": patch friction " << mu_p << " outside its measured band [" << band.first << ", "
                          << band.second << "]");
          rider::Scenario no_patch = s;
          no_patch.road.patches.clear();
          const test::Truth without = test::plant_truth(no_patch);
          BOOST_TEST((without.e.label == danger::EventClass::safe),
                     name << ": without the patch " << danger::to_string(without.e.label) << ", the patch not needed");
        }
        break;
      case Mech::throttle_spin:
        // The throttle drives the rear at the cause and spins it before the impact: kappa_r > 1, the wheel
        // at twice the road speed, ten times the slip of the wet tyre's peak (lambda_mu times the dry
        // peak's, about 0.1: docs/danger.md, "Road friction"); the part's unthrottled lowsides keep
        // kappa_r below 0.41 (measured), its throttle slide reaches 11.1.
        BOOST_TEST(c.u[iu::tau_D] > 0.0, name);
        BOOST_TEST(kappa_r > 0.0, name);
        BOOST_TEST(kr_max > 1.0, name << ": the rear does not spin");
        BOOST_TEST(s.road.patches.empty(), name);
        BOOST_TEST(s.road.friction < 1.0, name);
        break;
      case Mech::patch:
        // The cause's tyre is on the patch; no brake acts.
        BOOST_TEST(on_patch(x.tyre == 0 ? "road_mu_f" : "road_mu_r"), name << ": the cause's tyre not on the patch");
        BOOST_TEST(c.u[iu::tau_Bf] == 0.0, name);
        BOOST_TEST(c.u[iu::tau_Br] == 0.0, name);
        BOOST_TEST(s.input_events.empty(), name);
        break;
      case Mech::wet:
        // No action: the rider alone on the wet road; the front slides sideways, neither wheel braked nor
        // driven hard at the cause: |kappa| < 0.05. The part's braked and driven causes run at |kappa| of
        // 0.1 and more at the cause (printed above), a slide with the rider's own drive at a few 0.001;
        // 0.05 lies between (tests/support/lowside_cause_check.hpp).
        test::check_lowside_mechanism(name, s, truth, cause, test::LowsideMech::wet, x.tyre);
        break;
    }
  }
  BOOST_TEST(below_36 <= 3);
}
