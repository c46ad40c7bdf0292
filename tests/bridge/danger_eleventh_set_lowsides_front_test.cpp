// The front-tyre-first lowsides of the eleventh fresh held-out set (docs/danger_history.md, "An eleventh fresh held-out
// set (2026-12-18)", "Lowsides, front tyre first"): what each file states about its plant truth (label, cause tyre,
// side, the saturation and impact times), its main inputs inside the bands measured around them, its numbers new and
// of the part, and what its file says acts (the same file with one thing changed and its plant-truth label then).
// Plant truth only (the realistic plant as `moto danger` runs it, and event_truth); no monitor, no estimator. 15 plant
// runs: the 5 files and 10 of them with one thing changed.
#define BOOST_TEST_MODULE danger_eleventh_set_lowsides_front_test
#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <set>
#include <string>
#include <vector>

#include "danger_eleventh_set_lowsides_front.hpp"
#include "lowside_cause_check.hpp"
#include "plant_truth.hpp"
#include "scenario_inputs.hpp"
#include "set_numbers.hpp"
#include "set_part_check.hpp"
#include "what_acts.hpp"

using namespace moto;

namespace {
using K = test::InputKey;
using E = danger::EventClass;
using Mech = test::LowsideMech;

// The event times a file states [s] are written to 1 ms and compared within one 5 ms sample of the run (200 Hz): the
// plant is deterministic, and a saturation is seen on samples, so the smallest change the truth can show is one sample;
// the impact, localized within its step, is held to the same.
constexpr double kTimeTol = 0.005 + 0.0005;  // one sample plus the half millisecond of the written figure

// One thing changed in a file (each measured; the file's header gives the label then).
enum class Change {
  no_action,       // every scripted action's value set to 0
  dry,             // the road's friction set to 1 (patches kept)
  no_patch,        // the patches removed
  strong_rider,    // the rider's bar torque limit at its default, 100 N m
  preview_0p3s,    // the rider's curvature preview at its default, 0.3 s
  first_strip,     // only the first patch kept
  second_strip,    // only the second patch kept
  edge_1m,         // every edge's transition 1 m (the library's usual)
};
struct ChangedRun {
  Change what;
  E label;
  double t_sat = -1.0;     // [s] the cause's saturation then, when the file states it (< 0: not stated)
  double t_impact = -1.0;  // [s] the impact then, when the file states it (< 0: not stated)
};

struct Row {
  const char* name;
  int side;                  // side leaned to at the cause and fallen to (+1 right, -1 left); the cause is the front's
  Mech mech;                 // the shared check of the mechanism
  std::vector<test::InputBand> bands;  // the measured bands, inclusive: the file's label, tyre and side at both ends
  double t_sat, t_impact;    // [s] the file's plant truth
  std::vector<ChangedRun> changed;
};

// The part's table (docs/danger_history.md, "An eleventh fresh held-out set (2026-12-18)", "Lowsides, front tyre
// first", which says what lies beyond each band's ends). The bands of
// frictions were measured at values of six decimals or fewer (0.46, 0.5, ...): their ends are written as measured.
const std::vector<Row> kRows = {
    {"lowside_bar_push_weak_rider_tight_turn_18p52121kph_right", 1, Mech::bar_push,
     {{K::push_Nm, 50, 70}, {K::rider_steer_limit_Nm, 20, 30}}, 2.925, 3.027,
     {{Change::no_action, E::safe}, {Change::strong_rider, E::safe}}},
    {"lowside_front_brake_wet_sweeper_143p61521kph", -1, Mech::front_brake, {{K::front_brake_set_Nm, 300, 450}}, 3.620,
     3.997, {{Change::no_action, E::safe}, {Change::dry, E::safe}}},
    // The long transition: with 1 m edges the front saturates 2.09 s earlier.
    {"lowside_patch_wet_edge_long_transition_124p57321kph_right", 1, Mech::patch, {{K::sole_patch_mu, 0.2, 0.36}}, 4.145,
     4.576, {{Change::no_patch, E::safe}, {Change::edge_1m, E::lowside, 2.055}}},
    // Two stages: the first strip alone stays up; the second alone lowsides with its cause 0.64 s later but its impact
    // only 0.011 s later (3.854 against 3.843 s): the first strip moves the cause, hardly the impact.
    {"lowside_patch_two_strips_steep_turn_70p61441kph", -1, Mech::patch, {{K::patch_mu, 0.05, 0.2}}, 3.010, 3.843,
     {{Change::first_strip, E::safe}, {Change::second_strip, E::lowside, 3.650, 3.854}}},
    // Dry, the early rider's lane change highsides; the default rider's stays up.
    {"lowside_wet_lane_change_swing_back_early_rider_70p85631kph_right", 1, Mech::wet, {{K::wet_road_mu, 0.46, 0.5}},
     1.980, 2.313, {{Change::preview_0p3s, E::safe}, {Change::dry, E::highside}}},
};

// s with the one thing c changed.
rider::Scenario changed(rider::Scenario s, Change c) {
  switch (c) {
    case Change::no_action: for (auto& a : s.input_events) a.value = 0.0; break;
    case Change::dry: s.road.friction = 1.0; break;
    case Change::no_patch: s.road.patches.clear(); break;
    case Change::strong_rider: s.rider.steer_torque_limit = 100.0; break;
    case Change::preview_0p3s: s.rider.preview_time = 0.3; break;
    case Change::first_strip: s.road.patches.resize(1); break;
    case Change::second_strip: s.road.patches.erase(s.road.patches.begin()); break;
    case Change::edge_1m: s.road.transition = 1.0; break;
  }
  return s;
}

// The two stages of the strips' run: the front past its peak at the cause (on the first strip), then a regrip of at
// least kRegrip, then past its peak again with the front on the second strip (road_mu_f below the edge's midpoint,
// as on_patch). kRegrip: 0.1 s, 20 samples, far beyond a one-sample flicker at the peak. Prints the front's
// saturated intervals from the cause to the impact.
constexpr double kRegrip = 0.1;  // [s]
void check_two_stages(const std::string& name, const rider::Scenario& s, const test::Truth& t, std::size_t k_cause) {
  const auto& sat = t.e.saturated_f;
  const auto& rec = t.rec;
  const int c_mu = test::extra_column(rec, "road_mu_f");
  BOOST_TEST_REQUIRE(c_mu >= 0);
  const std::size_t k_impact = test::sample_at(rec, t.e.t_impact);
  const auto& second = s.road.patches[1];
  const double mid = 0.5 * (second.friction + s.road.friction);
  std::string intervals;
  double t_free = 0.0;       // [s] the longest unsaturated stretch so far
  bool second_stage = false;  // past its peak again, after a regrip of kRegrip, on the second strip
  for (std::size_t k = k_cause; k < k_impact;) {
    const std::size_t k0 = k;
    const bool on = sat[k];
    while (k < k_impact && sat[k] == on) ++k;
    if (on) {
      intervals += " [" + std::to_string(rec.samples[k0].t) + ", " + std::to_string(rec.samples[k - 1].t) + "]";
      // The second strip is the only patch past the first; below the midpoint the front is on it.
      second_stage = second_stage || (t_free >= kRegrip && rec.samples[k0].extras(c_mu) < mid && k0 > k_cause);
    } else {
      t_free = std::max(t_free, rec.samples[k - 1].t - rec.samples[k0].t);
    }
  }
  BOOST_TEST_MESSAGE(name << ": the front past its peak over" << intervals << " s; longest regrip " << t_free << " s");
  BOOST_TEST(sat[k_cause], name << ": the front not past its peak at the cause");
  BOOST_TEST(second_stage, name << ": no second stage on the second strip after a regrip of " << kRegrip << " s");
}
}  // namespace

BOOST_AUTO_TEST_CASE(the_part_lists_exactly_these_runs) {
  test::check_part_list(test::table_names(kRows), test::kEleventhLowsidesFront, 5u);
}

BOOST_AUTO_TEST_CASE(each_run_shows_what_its_file_states) {
  const test::SeenNumbers seen = test::seen_numbers(test::kEleventhLowsidesFront);
  BOOST_TEST(seen.runs > 0u);
  std::set<long> speeds;
  int right = 0;
  for (const Row& x : kRows) {
    const std::string name = x.name;
    // The part's numbers (the eleventh set's protocol): speeds with five decimals ending in 1, frictions other than
    // the dry road's 1 with seven ending in 1; none of a seen run, one run a speed.
    const rider::Scenario s = test::check_part_file_new(name, test::Split::held_out, "lowside", seen, speeds, 5, 7, 1);
    test::check_in_bands(name, s, x.bands);
    BOOST_TEST(test::named_right(name) == (x.side > 0), name << ": the name's side");

    const test::Truth truth = test::plant_truth(s);
    const test::LowsideCause cause = test::check_lowside(name, s, truth, 0, x.side);
    test::check_lowside_mechanism(name, s, truth, cause, x.mech, 0);
    BOOST_TEST(std::abs(truth.e.t_saturation - x.t_sat) <= kTimeTol, name << ": saturation " << truth.e.t_saturation << " s");
    BOOST_TEST(std::abs(truth.e.t_impact - x.t_impact) <= kTimeTol, name << ": impact " << truth.e.t_impact << " s");
    if (s.road.patches.size() == 2u) check_two_stages(name, s, truth, cause.k);
    right += truth.e.fall_side > 0;
    for (const ChangedRun& c : x.changed) {
      const test::Truth t = test::plant_truth(changed(s, c.what));
      const std::string what = std::to_string(static_cast<int>(c.what));
      test::check_taken_away(name, what, t, c.label, 0);
      if (c.t_sat >= 0.0)
        BOOST_TEST(std::abs(t.e.t_saturation - c.t_sat) <= kTimeTol, name << " changed (" << what << "): saturation "
                                                                        << t.e.t_saturation << " s");
      if (c.t_impact >= 0.0)
        BOOST_TEST(std::abs(t.e.t_impact - c.t_impact) <= kTimeTol, name << " changed (" << what << "): impact "
                                                                      << t.e.t_impact << " s");
    }
  }
  // Sides: 3 of the part's 5 runs fall to the right (docs/danger_history.md, "An eleventh fresh held-out set
  // (2026-12-18)", "Lowsides, front tyre first", the table).
  BOOST_TEST(right == 3);
}
