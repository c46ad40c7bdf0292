// The lowsides of the seventh fresh held-out set (docs/danger_history.md, "A seventh fresh held-out set
// (2026-12-17)", "Lowsides"): the facts each file states about its plant truth, beyond the label that
// danger_scenarios_test checks for every file, and that each file's main input lies inside the band
// measured around it. Plant truth only (the realistic plant as `moto danger` runs it, and event_truth);
// no monitor, no estimator. 25 plant runs: the 20 files, the three throttle-on-patch files without their
// patch, and the held rear brake onto a patch without its patch and without its brake.
// Seen at the seventh look (2026-12-17) and retired from the library on 2026-12-17: the files live in
// scenarios/danger_retired, tuning runs that `moto danger` runs only when asked (docs/danger.md, "Retired runs").
#define BOOST_TEST_MODULE danger_seventh_set_lowsides_test
#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "danger_seventh_set_lowsides.hpp"
#include "moto/estimator/units.hpp"
#include "plant_truth.hpp"
#include "lowside_cause_check.hpp"
#include "scenario_inputs.hpp"
#include "set_part_check.hpp"

using namespace moto;

namespace {
// How the lowside comes about, as each file states it; each has its check below.
enum class Mech {
  front_brake,       // a front brake at lean: the front brakes (tau_Bf > 0, kappa_f < 0) at the cause and locks
  rear_brake,        // a rear brake held at lean: the rear brakes at the cause, locks and is past its peak locked
  rear_brake_patch,  // a held rear brake carried onto a patch: as rear_brake, locked on the patch, and each alone stays up
  throttle_patch,    // the throttle on a patch: the rear drives (kappa_r > 0) at the cause, on the patch
  throttle_spin,     // the throttle at lean, no patch: the rear drives at the cause and spins (kappa_r > 1)
  patch,             // a patch met at lean, no input: the cause's tyre is on the patch, no brake on
  wet,               // a wet road, no input: no action in the file, the slide is lateral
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
    // The both-brakes run's band is the front's (the rear's 400 N m fixed): 600 N m highsides, 500 N m lowsides
    // with the rear first.
    {"lowside_both_brakes_turn_77p1kph_right", {0, 1, Mech::front_brake, K::front_brake_set_Nm, 700, 1200}},
    {"lowside_front_brake_deep_lean_55p1kph", {0, -1, Mech::front_brake, K::front_brake_set_Nm, 800, 1300}},
    {"lowside_front_brake_grab_93p1kph", {0, -1, Mech::front_brake, K::front_brake_set_Nm, 700, 2800}},
    {"lowside_front_brake_clothoid_wet_101p1kph", {0, -1, Mech::front_brake, K::front_brake_set_Nm, 650, 1200}},
    {"lowside_patch_clothoid_entry_103p1kph", {0, -1, Mech::patch, K::sole_patch_mu, 0.201, 0.281}},
    {"lowside_patch_gradual_67p1kph_right", {0, 1, Mech::patch, K::sole_patch_mu, 0.251, 0.351}},
    {"lowside_patch_slalom_first_swing_44p1kph", {0, 1, Mech::patch, K::sole_patch_mu, 0.231, 0.731}},
    {"lowside_patch_tight_turn_wet_36p1kph_right", {0, 1, Mech::patch, K::sole_patch_mu, 0.251, 0.381}},
    // The throttle-on-patch bands are those in which the patch is needed: the measured ends stay up without
    // the patch (docs/danger_history.md, the part's table).
    {"lowside_throttle_patch_tight_turn_33p1kph", {1, -1, Mech::throttle_patch, K::throttle_added_Nm, 300, 600}},
    {"lowside_throttle_patch_slalom_61p1kph_right", {1, -1, Mech::throttle_patch, K::throttle_added_Nm, 400, 700}},
    {"lowside_throttle_patch_ramped_81p1kph", {1, -1, Mech::throttle_patch, K::throttle_added_Nm, 450, 800}},
    {"lowside_rear_brake_clothoid_71p1kph_right", {1, 1, Mech::rear_brake, K::rear_brake_set_Nm, 400, 1200}},
    {"lowside_rear_brake_patch_held_87p1kph", {1, -1, Mech::rear_brake_patch, K::rear_brake_set_Nm, 325, 600}},
    {"lowside_rear_brake_lane_change_65p1kph", {1, 1, Mech::rear_brake, K::rear_brake_set_Nm, 400, 1200}},
    {"lowside_rear_brake_hard_turn_47p1kph_right", {1, 1, Mech::rear_brake, K::rear_brake_set_Nm, 450, 900}},
    {"lowside_wet_turn_in_long_clothoid_113p1kph_right", {0, 1, Mech::wet, K::wet_road_mu, 0.271, 0.361}},
    {"lowside_wet_short_lane_change_59p1kph_right", {0, 1, Mech::wet, K::wet_road_mu, 0.351, 0.501}},
    {"lowside_wet_tight_turn_in_clothoid_27p1kph_right", {0, 1, Mech::wet, K::wet_road_mu, 0.431, 0.601}},
    {"lowside_mixed_throttle_spin_wet_52p1kph", {1, -1, Mech::throttle_spin, K::throttle_added_Nm, 600, 1300}},
    {"lowside_throttle_slide_clothoid_42p1kph", {1, -1, Mech::throttle_spin, K::throttle_added_Nm, 1300, 1550}},
};
// The throttle-on-patch runs' patch friction and the band of it measured around the file's value at the file's
// own throttle and timing (inclusive; lowside with the rear first at both ends, measured; docs/danger_history.md,
// the part's table): the test fails if the patch's friction moves out of it.
const std::map<std::string, std::pair<double, double>> kPatchBands = {
    {"lowside_throttle_patch_tight_turn_33p1kph", {0.351, 0.551}},
    {"lowside_throttle_patch_slalom_61p1kph_right", {0.401, 0.601}},
    {"lowside_throttle_patch_ramped_81p1kph", {0.331, 0.531}},
};
// The brakes beside the main input that a file's mechanism names, as frozen: the input, its start [s] (the file's
// at_time; the loader stores the station v0 at_time), its length [s] and its set torque [N m]. The main input's band
// was measured with these fixed, so each must stay as frozen: the both-brakes run's rear brake, the grab's 0.25 s
// front brake (its length, the grab, is what the file states), the mixed ride's trail brake and rear dab.
struct Action {
  int input;
  double at_s, dur_s, value_Nm;
};
const std::map<std::string, std::vector<Action>> kActions = {
    {"lowside_both_brakes_turn_77p1kph_right", {{iu::tau_Br, 3.5, 1.0, 400.0}}},
    {"lowside_front_brake_grab_93p1kph", {{iu::tau_Bf, 3.5, 0.25, 2000.0}}},
    {"lowside_mixed_throttle_spin_wet_52p1kph", {{iu::tau_Bf, 1.0, 1.2, 300.0}, {iu::tau_Br, 3.0, 0.4, 150.0}}},
};
// The part's speeds end in .1 km/h (docs/danger_history.md, "A seventh fresh held-out set (2026-12-17)": the part's
// digit; no run of the library before this set has one).
bool in_speed_list(double kph) {
  const double tenths = std::round(kph * 10.0);
  return std::abs(tenths - kph * 10.0) < 1e-6 && static_cast<int>(tenths) % 10 == 1;
}
// The run's label is safe: the one-input-removed runs of the throttle-on-patch and the rear-brake-on-patch files.
void stays_up(const rider::Scenario& s, const std::string& what) {
  const test::Truth t = test::plant_truth(s);
  BOOST_TEST((t.e.label == danger::EventClass::safe), s.name << " " << what << ": " << danger::to_string(t.e.label));
}
}  // namespace

BOOST_AUTO_TEST_CASE(the_part_lists_exactly_these_runs) {
  test::check_part_list(test::table_names(kRuns), test::kSeventhLowsides, 20u);
}

BOOST_AUTO_TEST_CASE(each_run_shows_what_its_file_states) {
  std::set<long> speeds;  // [0.1 km/h]
  int right = 0;
  for (const auto& [name, x] : kRuns) {
    const rider::Scenario s = test::load_part_run(test::Split::retired, name);
    test::check_split(name, s, test::Split::retired, "lowside");
    // The speed: ends in .1 km/h, one run per speed.
    test::check_part_speed(name, s, 1, speeds, in_speed_list);
    // Cheap: a dangerous run needs its lead-in and its event (the impacts come at 1.9..5.4 s); at most 7 s.
    BOOST_TEST(s.duration <= 7.0, name);
    test::check_in_band(name, s, {x.key, x.lo, x.hi});
    const test::Truth truth = test::plant_truth(s);
    const runs::RunRecord& rec = truth.rec;
    const danger::EventTruth& e = truth.e;
    // The lowside of the file's cause tyre and side, its impact in the run, no wheel turning backwards before it
    // (tests/support/lowside_cause_check.hpp); the extremes of each wheel's slip and whether the front locks.
    const test::LowsideCause cause = test::check_lowside(name, s, truth, x.tyre, x.side);
    right += e.fall_side > 0;
    const double kr_min = cause.sx.kr_min;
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
      BOOST_TEST_REQUIRE(s.road.patches.size() == 1u, name);
      return c.extras(col) < 0.5 * (s.road.patches[0].friction + s.road.friction);
    };
    // The rear brake acts at the cause and locks the rear, past its peak while locked; a held lock: the brake
    // still on at the last locked sample.
    const auto rear_brake_checks = [&]() {
      BOOST_TEST(c.u[iu::tau_Br] > 0.0, name);
      BOOST_TEST(kappa_r < 0.0, name);
      const test::RearLock lock = test::rear_lock(rec, e, pdy1, c_mu_r);
      BOOST_TEST(lock.locked, name << ": the rear never locks");
      BOOST_TEST(lock.past_peak, name << ": the rear not past its peak while locked");
      BOOST_TEST(rec.samples[lock.k_end].u[iu::tau_Br] > 0.0, name << ": the lock released");
    };
    // The brakes beside the main input (kActions): in the file as frozen (the same input, station, length and
    // torque; stations are v0 at_time with at_time written to 0.1 s, so 1e-9 m is rounding only), and acting on the
    // plant: the input held at the action's torque over one unbroken span of the action's length, or up to the
    // impact if that comes first. The span is counted in samples of 1 / sample_rate (5 ms); the action starts and
    // ends between samples, so the span is its length to within one sample at each end: 2 / sample_rate.
    if (const auto it = kActions.find(name); it != kActions.end()) {
      for (const Action& want : it->second) {
        const io::InputEvent* a = nullptr;
        for (const auto& ev : s.input_events)
          if (ev.input == want.input && !ev.add && std::abs(ev.station - s.speed * want.at_s) < 1e-9) a = &ev;
        BOOST_TEST_REQUIRE(a != nullptr, name << ": no action on input " << want.input << " at " << want.at_s << " s");
        BOOST_TEST(a->duration == want.dur_s, name << ": input " << want.input << " lasts " << a->duration << " s");
        BOOST_TEST(a->value == want.value_Nm, name << ": input " << want.input << " = " << a->value << " N m");
        std::size_t k_on = 0;  // the first sample at the action's torque from the action's time on
        while (k_on < rec.samples.size() &&
               (rec.samples[k_on].t < want.at_s - 1e-9 || std::abs(rec.samples[k_on].u[want.input] - want.value_Nm) > 1e-9))
          ++k_on;
        BOOST_TEST_REQUIRE(k_on < rec.samples.size(), name << ": input " << want.input << " never at " << want.value_Nm);
        std::size_t k_off = k_on;
        while (k_off < rec.samples.size() && std::abs(rec.samples[k_off].u[want.input] - want.value_Nm) <= 1e-9) ++k_off;
        const double t_on = rec.samples[k_on].t, span = (k_off - k_on) / s.sample_rate;
        const double expect_span = std::min(want.dur_s, e.t_impact - t_on);
        BOOST_TEST_MESSAGE(name << ": input " << want.input << " at " << want.value_Nm << " N m from " << t_on << " s for "
                                << span << " s (the file's " << want.dur_s << " s; impact " << e.t_impact << " s)");
        BOOST_TEST(std::abs(span - expect_span) <= 2.0 / s.sample_rate,
                   name << ": input " << want.input << " held " << span << " s, not " << expect_span << " s");
        // The both-brakes run's rear brake locks the rear before the impact (kappa_r -1.000, the file's header;
        // the part's runs without a rear brake action keep kappa_r >= -0.06, their headers): a rear brake that
        // does not act fails.
        if (want.input == iu::tau_Br && x.mech == Mech::front_brake)
          BOOST_TEST(kr_min <= -0.9, name << ": the rear brake does not lock the rear (kappa_r >= " << kr_min << ")");
      }
    }
    switch (x.mech) {
      case Mech::front_brake:
        // The front brake acts at the cause and slows the front (a braking slip); before the impact it
        // locks the front (kappa_f <= -0.9): the brake's torque beyond what the road carries.
        BOOST_TEST(c.u[iu::tau_Bf] > 0.0, name);
        BOOST_TEST(kappa_f < 0.0, name);
        BOOST_TEST(front_locked, name << ": the front never locks");
        break;
      case Mech::rear_brake: rear_brake_checks(); break;
      case Mech::rear_brake_patch: {
        // As a held rear brake (the rear saturates on the dry road as it locks, before the patch), the locked
        // rear carried onto the patch before the impact; and each alone stays up (measured): the same file
        // without the patch (the rear locks on the dry road and the machine stays up) and without the brake
        // (the patch crossed at lean). Two more plant runs.
        rear_brake_checks();
        BOOST_TEST_REQUIRE(s.road.patches.size() == 1u, name);
        const double mid = 0.5 * (s.road.patches[0].friction + s.road.friction);
        bool locked_on_patch = false;
        for (std::size_t k = 0; k < rec.samples.size() && rec.samples[k].t < e.t_impact; ++k)
          locked_on_patch = locked_on_patch || (rec.samples[k].extras(runs::icontact::kappa_r) <= -0.9 &&
                                                rec.samples[k].extras(c_mu_r) < mid);
        BOOST_TEST(locked_on_patch, name << ": the locked rear never on the patch");
        rider::Scenario no_patch = s;
        no_patch.road.patches.clear();
        stays_up(no_patch, "without the patch");
        rider::Scenario no_brake = s;
        for (auto& a : no_brake.input_events)
          if (a.input == iu::tau_Br) a.value = 0.0;
        stays_up(no_brake, "without the rear brake");
        break;
      }
      case Mech::throttle_patch: {
        // The throttle drives the rear at the cause (kappa_r > 0), the rear on the patch, no brake on; the
        // patch's friction inside its measured band, and the patch is needed: the same file with the patch
        // removed (the road's friction throughout) stays up. One more plant run per file.
        BOOST_TEST(c.u[iu::tau_D] > 0.0, name);
        BOOST_TEST(kappa_r > 0.0, name);
        BOOST_TEST(on_patch("road_mu_r"), name << ": the rear not on the patch at the cause");
        BOOST_TEST(c.u[iu::tau_Bf] == 0.0, name);
        const auto& band = kPatchBands.at(name);
        const double mu_p = s.road.patches[0].friction;
        BOOST_TEST((mu_p >= band.first && mu_p <= band.second),
                   name << ": patch friction " << mu_p << " outside its measured band [" << band.first << ", "
                        << band.second << "]");
        rider::Scenario no_patch = s;
        no_patch.road.patches.clear();
        stays_up(no_patch, "without the patch");
        break;
      }
      case Mech::throttle_spin:
        // The throttle drives the rear at the cause and spins it before the impact: kappa_r > 1, the wheel
        // at twice the road speed, ten times the dry tyre's peak slip (about 0.1, lambda_mu times less on a
        // wet road: docs/danger.md, "Road friction"); the part's runs without an added throttle keep kappa_r
        // at most 0.12 before the impact (measured, printed above), these two reach 6.6 and 11.8.
        test::check_lowside_mechanism(name, s, truth, cause, test::LowsideMech::throttle_spin, x.tyre);
        break;
      case Mech::patch:
        // The cause's tyre is on the patch; no brake acts and the file has no action.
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
  // Sides: half of the part falls to the right (docs/danger_history.md, "A seventh fresh held-out set (2026-12-17)",
  // "Lowsides": 10 to each side).
  BOOST_TEST(right == 10);
}
