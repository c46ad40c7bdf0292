// The extra part "gradual grip loss" of the tenth fresh held-out set (docs/danger_history.md, "A tenth fresh held-out
// set (2026-12-18)", "Extra part: gradual grip loss"): each run is a machine held at a lean while the road's friction
// falls over a long transition (10..40 m, docs/danger.md "Road friction"), and the front saturates part-way into it.
// What each file states about its plant truth, that its inputs lie inside the bands measured around them, and what
// acts: the same file with a short (1 m) transition lowsides clearly earlier (and the braked run without its brake
// stays up). Plant truth only (the realistic plant as `moto danger` runs it, and event_truth); no monitor, no
// estimator. 9 plant runs: the 4 files, each with a 1 m transition, and the braked one without its brake.
// Seen at the tenth look (2026-12-18) and retired from the library on 2026-12-18: the files live in
// scenarios/danger_retired, tuning runs that `moto danger` runs only when asked (docs/danger.md, "Retired runs").
#define BOOST_TEST_MODULE danger_tenth_set_extra2_test
#include <boost/test/unit_test.hpp>

#include <cmath>
#include <string>
#include <vector>

#include "danger_tenth_set_extra2.hpp"
#include "lowside_cause_check.hpp"
#include "moto/estimator/units.hpp"
#include "plant_truth.hpp"
#include "scenario_inputs.hpp"
#include "set_numbers.hpp"
#include "set_part_check.hpp"
#include "what_acts.hpp"

using namespace moto;

namespace {
using K = test::InputKey;
using M = test::LowsideMech;
// One run's expectations (docs/danger_history.md, "A tenth fresh held-out set (2026-12-18)", "Extra part: gradual grip loss", its table, which also says what lies beyond each band's ends).
struct Row {
  std::string name;
  int side;                            // the side leaned to at the cause and fallen to (+1 right, -1 left); the front is the cause
  test::LowsideMech mech;              // patch (no action) or front_brake (a light front brake held, the file's one action)
  std::vector<test::InputBand> bands;  // inputs measured one at a time: a front lowside to the same side at both ends
  double transition_lo, transition_hi; // [m] the transition lengths measured, the same label, tyre and side at both ends
  double short_edge_lead;              // [s] how much earlier the impact comes with a 1 m transition (measured)
};
// The bands' ends are written as the files are (six-decimal frictions, four-decimal speeds), so each file's value is
// compared as written (slack 0).
const std::vector<Row> kRuns = {
    {"lowside_patch_gradual_steady_turn_95p3215kph", -1, M::patch,
     {{K::sole_patch_mu, 0.250005, 0.430005}, {K::speed_kph, 85.3215, 105.3215}, {K::lateral_g, 0.45, 0.65}}, 10, 40, 0.682},
    {"lowside_patch_gradual_long_clothoid_72p4135kph_right", 1, M::patch,
     {{K::sole_patch_mu, 0.250005, 0.450005}, {K::speed_kph, 62.4135, 82.4135}, {K::lateral_g, 0.5, 0.7},
      {K::entry_s, 1.5, 3.5}}, 10, 40, 0.364},
    {"lowside_patch_gradual_lane_change_exit_88p6145kph", -1, M::patch,
     {{K::sole_patch_mu, 0.200005, 0.330005}, {K::speed_kph, 80.6145, 96.6145}, {K::offset_m, 3.0, 4.0}}, 10, 27, 0.220},
    {"lowside_front_brake_patch_gradual_turn_66p2365kph_right", 1, M::front_brake,
     {{K::front_brake_set_Nm, 350, 500}, {K::sole_patch_mu, 0.400005, 0.700005}, {K::speed_kph, 58.2365, 74.2365},
      {K::lateral_g, 0.4, 0.5}}, 10, 30, 0.704},
};
// The impact lead of the 1 m transition is checked to 0.118 s (the part's brief: a timing that moves clearly, two
// dozen samples at 200 Hz), and to within 0.01 s of the figure measured (2 samples: the plant is deterministic, so this
// only guards a changed file or plant).
constexpr double kClearLead = 0.118, kLeadTol = 0.01;
}  // namespace

BOOST_AUTO_TEST_CASE(the_part_lists_exactly_these_runs) {
  test::check_part_list(test::table_names(kRuns), test::kTenthExtra2, 4u);
}

BOOST_AUTO_TEST_CASE(each_run_shows_what_its_file_states) {
  std::set<long> speeds;
  int right = 0;
  for (const Row& x : kRuns) {
    // The part's numbers (docs/danger_history.md, the tenth set's protocol): speeds with four decimals ending in 5 and
    // frictions other than 1 with six ending in 5. No seen run has a fourth speed decimal or a sixth friction one, and
    // no other part of the set has the digit 5, so these numbers are new by their digits alone.
    const rider::Scenario s = test::check_part_file(x.name, test::Split::retired, "lowside", 4, 5, speeds);
    test::check_part_frictions(x.name, s, 6, 5);
    test::check_in_bands(x.name, s, x.bands);
    BOOST_TEST((s.road.transition >= x.transition_lo && s.road.transition <= x.transition_hi),
               x.name << ": transition " << s.road.transition << " m outside its measured band");
    // The part's family: one patch, a long transition (docs/danger.md "Road friction": 10..40 m), no action but the
    // braked run's one front brake.
    BOOST_TEST(s.road.patches.size() == 1u, x.name);
    BOOST_TEST(s.input_events.size() == (x.mech == M::front_brake ? 1u : 0u), x.name);
    if (x.mech == M::front_brake && !s.input_events.empty()) BOOST_TEST(s.input_events[0].input == iu::tau_Bf, x.name);
    BOOST_TEST((s.road.transition >= 10.0 && s.road.transition <= 40.0), x.name);

    const test::Truth truth = test::plant_truth(s);
    const test::LowsideCause cause = test::check_lowside(x.name, s, truth, 0, x.side);
    right += truth.e.fall_side > 0;
    test::check_lowside_mechanism(x.name, s, truth, cause, x.mech, 0);
    // Part-way into the transition: the friction under the front at the cause still above the patch's (1e-3: far
    // above the smoothstep's rounding, below a millimetre of the edge) and below the road's.
    const int c_mu_f = test::extra_column(truth.rec, "road_mu_f");
    BOOST_TEST_REQUIRE(c_mu_f >= 0);
    const double mu_f = truth.rec.samples[cause.k].extras(c_mu_f), mu_p = s.road.patches[0].friction;
    BOOST_TEST((mu_f > mu_p + 1e-3 && mu_f < s.road.friction), x.name << ": friction " << mu_f << " under the front at the cause");
    const auto& z = truth.rec.samples[cause.k].Z;
    BOOST_TEST_MESSAGE(x.name << ": at the cause friction under the front " << mu_f << " (patch " << mu_p << "), lean "
                              << z[ix::phi] / units::kDeg << " deg, roll rate " << z[ix::phi_dot] / units::kDeg << " deg/s");

    // What acts: the same patch with a 1 m transition (the library's usual edge) lowsides on the same tyre and side,
    // clearly earlier.
    rider::Scenario sharp = s;
    sharp.road.transition = 1.0;
    const test::Truth t1 = test::plant_truth(sharp);
    BOOST_TEST((t1.e.label == danger::EventClass::lowside), x.name << " with a 1 m transition: " << danger::to_string(t1.e.label));
    BOOST_TEST(t1.e.saturated_tyre == 0, x.name << " with a 1 m transition");
    const double lead = truth.e.t_impact - t1.e.t_impact;
    BOOST_TEST_MESSAGE(x.name << ": with a 1 m transition the impact at " << t1.e.t_impact << " s, " << lead << " s earlier");
    BOOST_TEST(lead > kClearLead, x.name << ": the 1 m transition's impact only " << lead << " s earlier");
    BOOST_TEST(std::abs(lead - x.short_edge_lead) < kLeadTol, x.name << ": lead " << lead << " s, measured " << x.short_edge_lead);
    // The braked run's brake acts too: without it the turn stays up (the file's header).
    if (x.mech == M::front_brake) {
      rider::Scenario unbraked = s;
      test::zero_actions(unbraked, iu::tau_Bf, false);
      test::check_taken_away(x.name, "the front brake", test::plant_truth(unbraked), danger::EventClass::safe);
    }
  }
  // Sides: 2 of the part's 4 runs fall to the right (the part's subsection, its table).
  BOOST_TEST(right == 2);
}
