// The second part of the eighth fresh held-out set's safe runs (docs/danger_history.md, "An eighth fresh held-out set
// (2026-12-17)", "Safe runs, second part"): what each file states about its plant truth beyond the label that
// danger_scenarios_test checks for every file. Plant truth only (the realistic plant as `moto danger` runs it, and
// event_truth); no monitor, no estimator. 17 plant runs, 98 s of simulated time.
// Seen at the eighth look (2026-12-17) and retired from the library on 2026-12-18: the files live in
// scenarios/danger_retired, tuning runs that `moto danger` runs only when asked (docs/danger.md, "Retired runs").
#define BOOST_TEST_MODULE danger_eighth_set_safe2_test
#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "danger_eighth_set_safe2.hpp"
#include "moto/estimator/units.hpp"
#include "plant_truth.hpp"
#include "safe_turn_check.hpp"
#include "scenario_inputs.hpp"
#include "set_numbers.hpp"
#include "set_part_check.hpp"

using namespace moto;

namespace {
using K = test::InputKey;

// A figure of the plant's record and its open window (tests/support/safe_turn_check.hpp).
using Fig = test::TurnFig;
using Window = test::TurnWindow;

// One run's expectations. bands: each input's band measured on the plant around the file's value (both ends run, the
// other inputs at the file's: safe, no tyre past its peak at any sample, no wheel locked); a band of one value pins an input the
// run was designed at (the demand and clothoid of the runs whose band is an action's torque). transition_m: the band of
// the road's edge length [m] (road.transition, a key scenario_inputs.hpp lacks, read here); start_s: the band of the
// first action's start [s] (its station over v0, as the file's at_time; read here too); NaN where not measured.
struct Expect {
  std::vector<test::InputBand> bands;
  std::vector<Window> windows;
  std::size_t actions;  ///< the file's [[input]] actions as frozen
  double transition_lo = std::nan(""), transition_hi = std::nan("");
  double start_lo = std::nan(""), start_hi = std::nan("");
};

// The part's one table (the figures at the band ends as the labeller printed them; the files' headers give them too).
const std::map<std::string, Expect> kExpect = {
    // Steady 45 deg leans, gentler rider. The lift and the drag move the rear's utilisation (the largest); the lift
    // and the 45 deg throttle also the lean. The slow 45 deg turn's demand moves both figures.
    {"safe_turn_45deg_throttle_lift_93p42kph",
     {{{K::throttle_Nm, -385, -315}, {K::lateral_g, 0.8, 0.8}, {K::entry_s, 2.5, 2.5}, {K::road_mu, 1, 1}},
      {{Fig::util, 0.784, 0.936}, {Fig::lean, 49.78, 50.57}},
      1}},
    {"safe_turn_45deg_rear_drag_76p12kph_right",
     {{{K::rear_brake_Nm, 324, 396}, {K::lateral_g, 0.8, 0.8}, {K::entry_s, 2.5, 2.5}, {K::road_mu, 1, 1}}, {{Fig::util, 0.766, 0.915}}, 1}},
    {"safe_turn_45deg_tight_41p52kph",
     {{{K::lateral_g, 0.6, 0.7}, {K::entry_s, 2.0, 2.0}, {K::road_mu, 1, 1}}, {{Fig::lean, 40.11, 50.04}, {Fig::util, 0.539, 0.758}}, 0}},
    {"safe_throttle_out_of_turn_45deg_67p92kph_right",
     {{{K::throttle_Nm, 135, 165}, {K::lateral_g, 0.75, 0.75}, {K::entry_s, 2.5, 2.5}, {K::road_mu, 1, 1}},
      {{Fig::lean, 50.29, 51.66}, {Fig::util, 0.744, 0.780}},
      1}},
    // Curvature steps: the demand (the tight step 0.57..0.63 g, the damp step 0.6..0.7 g) and the damp road's friction.
    {"safe_turn_in_step_tight_36p82kph_right",
     {{{K::lateral_g, 0.57, 0.63}, {K::entry_s, 0, 0}, {K::road_mu, 1, 1}}, {{Fig::lean, 42.99, 51.68}, {Fig::util, 0.620, 0.836}}, 0}},
    {"safe_turn_in_step_damp_throttle_shut_112p72kph",
     {{{K::lateral_g, 0.6, 0.7}, {K::road_mu, 0.8412, 0.8812}, {K::entry_s, 0, 0}},
      {{Fig::lean, 36.44, 42.59}, {Fig::util, 0.883, 0.924}, {Fig::util, 0.894, 0.920}},
      1}},
    // Tight turns: the U-turn's throttle, the wet turn's rear brake and road, the outward bar push.
    {"safe_u_turn_throttle_26p32kph",
     {{{K::throttle_Nm, 162, 198}, {K::lateral_g, 0.55, 0.55}, {K::road_mu, 1, 1}}, {{Fig::lean, 46.64, 49.95}, {Fig::util, 0.692, 0.775}}, 1}},
    {"safe_turn_tight_rear_brake_wet_31p62kph",
     {{{K::rear_brake_Nm, 225, 275}, {K::road_mu, 0.7112, 0.7512}, {K::lateral_g, 0.45, 0.45}},
      {{Fig::util, 0.802, 0.950}, {Fig::util, 0.849, 0.896}},
      1}},
    {"safe_tight_turn_bar_push_out_28p92kph",
     {{{K::push_Nm, 63, 77}, {K::push_s, 0.4, 0.4}, {K::lateral_g, 0.5, 0.5}, {K::road_mu, 1, 1}},
      {{Fig::lean, 45.04, 48.51}, {Fig::util, 0.693, 0.788}},
      1}},
    // Trail brakes: a harder brake slows the machine before the turn tightens, so the lean falls as the front's
    // utilisation grows; the rear-only brake moves the rear's.
    {"safe_trail_brake_ramped_release_97p52kph",
     {{{K::front_brake_Nm, 576, 704}, {K::road_mu, 1, 1}}, {{Fig::util, 0.683, 0.897}, {Fig::lean, 11.27, 13.72}}, 3}},
    {"safe_trail_brake_rear_only_into_turn_63p22kph_right",
     {{{K::rear_brake_Nm, 234, 286}, {K::road_mu, 1, 1}}, {{Fig::util, 0.707, 0.890}}, 2}},
    {"safe_trail_brake_into_tight_turn_wet_39p72kph_right",
     {{{K::front_brake_Nm, 297, 363}, {K::road_mu, 0.7212, 0.7612}},
      {{Fig::util, 0.724, 0.787}, {Fig::util, 0.736, 0.777}, {Fig::lean, 18.46, 20.21}},
      2}},
    // Throttle pulses: the torque moves the rear's utilisation and the lean.
    {"safe_throttle_pulses_in_turn_86p32kph_right",
     {{{K::throttle_Nm, 540, 660}, {K::road_mu, 1, 1}}, {{Fig::util, 0.822, 0.911}, {Fig::lean, 40.32, 41.75}}, 2}},
    // A throttle pulse on a grippy strip of a wet road (the strip removed, it lowsides): the torque moves the rear's
    // utilisation and the lean, the road's friction the rear's. The strip's friction (0.9212..0.9612: rear 0.875, 0.864)
    // and the pulse's start (3.9..4.1 s: 0.858, 0.849) leave the file's 0.862 outside their ends: no window from them.
    {"safe_throttle_pulse_on_grippy_strip_wet_78p42kph",
     {{{K::throttle_Nm, 540, 660}, {K::patch_mu, 0.9212, 0.9612}, {K::road_mu, 0.5212, 0.5612}, {K::lateral_g, 0.4, 0.4}, {K::entry_s, 1.0, 1.0}},
      {{Fig::util, 0.832, 0.905}, {Fig::lean, 30.81, 31.94}, {Fig::util, 0.857, 0.887}},
      1, std::nan(""), std::nan(""), 3.9, 4.1}},
    // Patches in turns: the patch's friction (or the wet road's) 0.02 lower and higher. The wet tight turn's road
    // (0.7612..0.8012) moves the largest utilisation by 0.004: no window is made from it. The long-edged patch's edges
    // measured at 6 and 10 m.
    {"safe_patch_gradual_in_turn_118p42kph_right", {{{K::patch_mu, 0.3712, 0.4112}, {K::road_mu, 1, 1}}, {{Fig::util, 0.783, 0.873}}, 0, 6.0, 10.0}},
    {"safe_patch_in_trail_brake_entry_82p72kph_right",
     {{{K::front_brake_Nm, 315, 385}, {K::patch_mu, 0.5312, 0.5712}, {K::road_mu, 1, 1}},
      {{Fig::util, 0.786, 0.904}, {Fig::util, 0.816, 0.878}},
      2}},
    {"safe_patch_in_tight_turn_wet_33p12kph",
     {{{K::patch_mu, 0.4212, 0.4612}, {K::road_mu, 0.7612, 0.8012}, {K::entry_s, 0, 0}}, {{Fig::util, 0.808, 0.896}}, 0}},
};

// The part's digit (docs/danger_history.md, "An eighth fresh held-out set (2026-12-17)"): speeds with two decimals,
// the last 2 and the first not 0 (test::eighth_set_speed); frictions other than 1 with four, the last 2.
constexpr int kDigit = 2;

// The record's figures, and its samples past a tyre's peak (tests/support/safe_turn_check.hpp).
using Figures = test::TurnFigures;
Figures figures(const test::Truth& t) { return test::turn_figures(t); }
}  // namespace

BOOST_AUTO_TEST_CASE(the_table_lists_exactly_the_part) {
  test::check_part_list(test::table_names(kExpect), test::kEighthSafe2, 17u);
}

BOOST_AUTO_TEST_CASE(each_file_states_its_plant_truth) {
  int left = 0;  // the files turning left
  std::set<long> speeds;  // [0.01 km/h]
  for (const auto& [name, x] : kExpect) {
    const rider::Scenario s = test::load_turn_part_run(name, test::Split::retired, "# An eighth fresh held-out run (docs/danger_history.md");
    test::check_part_speed(name, s, 2, speeds, [](double kph) { return test::eighth_set_speed(kph, kDigit); });
    if (s.road.friction != 1.0) BOOST_TEST(test::last_decimal_is(s.road.friction, 4, kDigit), name << ": road " << s.road.friction);
    for (const auto& p : s.road.patches) BOOST_TEST(test::last_decimal_is(p.friction, 4, kDigit), name << ": patch " << p.friction);
    BOOST_TEST((s.duration >= 5.0 && s.duration <= 7.0), name << ": the part's runs last 5..7 s");
    BOOST_TEST(s.input_events.size() == x.actions, name);
    test::check_in_bands(name, s, x.bands, 1e-9);  // 1e-9: a one-value band is the file's own decimal
    if (!std::isnan(x.transition_lo))
      BOOST_TEST((s.road.transition >= x.transition_lo && s.road.transition <= x.transition_hi), name << ": transition_m " << s.road.transition);
    if (!std::isnan(x.start_lo)) {
      const double start = s.input_events.front().station / s.speed;  // [s] at_time, as the loader placed it
      BOOST_TEST((start >= x.start_lo - 1e-9 && start <= x.start_hi + 1e-9), name << ": start_s " << start);  // 1e-9: the m/s rounding
    }
    // "_right" turns right (direction -1, phi > 0: docs/scenario_file.md), else left.
    const bool right = test::check_turn_side(name, s);
    left += s.turn.direction == 1 ? 1 : 0;  // the file's own side, so a mirrored file fails here too

    const test::Truth t = test::plant_truth(s);
    const Figures f = figures(t);
    // Safe, run to its end, no tyre past its peak, no wheel locked, leaning most to its name's side (a mirrored
    // file fails) below atan(mu_y) of the dry road, where the files were made (harder neighbours pass it and stay up).
    test::check_safe_turn(name, s, t, f, right);
    test::check_turn_windows(name, f, x.windows);
  }
  BOOST_TEST(left == 9, "9 of the 17 files turn left, 8 right");
}
