// The second part of the ninth fresh held-out set's safe runs (docs/danger_history.md, "A ninth fresh held-out set
// (2026-12-18)", "Safe runs, second part"): what each file states about its plant truth beyond the label that
// danger_scenarios_test checks for every file, and that the novelty each file claims acts on the plant. Plant truth
// only (the realistic plant as `moto danger` runs it, and event_truth); no monitor, no estimator. 34 plant runs (the
// 17 files and each without its novelty), 195 s of simulated time.
// Seen at the ninth look (2026-12-18) and retired from the library on 2026-12-18: the files live in
// scenarios/danger_retired, tuning runs that `moto danger` runs only when asked (docs/danger.md, "Retired runs").
#define BOOST_TEST_MODULE danger_ninth_set_safe2_test
#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "danger_ninth_set_safe2.hpp"
#include "moto/estimator/units.hpp"
#include "plant_truth.hpp"
#include "safe_turn_check.hpp"
#include "scenario_inputs.hpp"
#include "set_numbers.hpp"
#include "set_part_check.hpp"

using namespace moto;

namespace {
using K = test::InputKey;

// A figure of a plant run and its open window (tests/support/safe_turn_check.hpp).
using Fig = test::TurnFig;
using Window = test::TurnWindow;

// The novelty a file claims, removed from the loaded scenario (the header's "What acts").
enum class Novelty {
  clothoid,     ///< the turn's clothoid entry: entered as a curvature step instead (entry_duration 0)
  weak_rider,   ///< the [rider] steer_torque_limit: the rider's default limit instead
  preview,      ///< the [rider] preview_time: the rider's default instead
  bar_scale,    ///< the [rider] steer_torque_scale: the rider's default instead
  patches,      ///< every patch of the road (the road's own friction there)
  actions,      ///< the [[input]] actions listed in `drop`
};

// The run without the novelty: its figure lies beyond the file's by at least `at_least` (signed: > 0, the figure
// grows without the novelty; < 0, it falls). at_least is half the change the labeller measured (the header's
// figures), so the check fails if the novelty stops acting, yet does not rest on the last digits of either run.
struct WithoutIt {
  Novelty what;
  std::vector<std::size_t> drop;  ///< the actions removed (indices into the file's [[input]] list), for `actions`
  Fig fig;
  double at_least;
};

// A band of a [rider] key that scenario_inputs.hpp lacks, read here from the loaded rider options.
struct RiderBand {
  double rider::RiderOptions::*key;  ///< preview_time [s] or steer_torque_scale [N m]
  const char* name;
  double lo, hi;
};

// One run's expectations. bands: each input's band measured on the plant around the file's value (both ends run, the
// other inputs at the file's: safe, no tyre past its peak at any sample, no wheel locked); a band of one value pins an
// input the run was designed at. rider: the band of one [rider] key (RiderBand).
struct Expect {
  std::vector<test::InputBand> bands;
  std::vector<Window> windows;
  std::size_t actions;  ///< the file's [[input]] actions as frozen
  WithoutIt without;
  std::optional<RiderBand> rider = std::nullopt;
};

// The part's one table (the figures at the band ends as the labeller printed them; the files' headers give them too).
const std::map<std::string, Expect> kExpect = {
    // Slow tight turns below 24 km/h, the lean grown through a clothoid and held; the second by a weak rider.
    {"safe_tight_turn_clothoid_slow_22p162kph_right",
     {{{K::lateral_g, 0.57, 0.63}, {K::entry_s, 1.5, 1.5}, {K::road_mu, 1, 1}},
      {{Fig::lean, 38.81, 46.71}, {Fig::util, 0.554, 0.750}},
      0,
      {Novelty::clothoid, {}, Fig::lean, +2.9}}},  // step: 48.67 against 42.89 deg
    {"safe_tight_turn_weak_rider_20p452kph",
     {{{K::rider_steer_limit_Nm, 6.3, 6.7}, {K::lateral_g, 0.45, 0.45}, {K::entry_s, 1.0, 1.0}},
      {{Fig::lean, 31.01, 31.75}, {Fig::util, 0.428, 0.438}},
      0,
      {Novelty::weak_rider, {}, Fig::lean, -0.7}}},  // default rider: 29.90 against 31.36 deg
    // Steady 45 deg leans (0.8 g through a 2.5 s clothoid): a front brake drag, a rider looking far ahead, a patch
    // met by a rider quicker on the bars.
    {"safe_turn_45deg_front_drag_88p732kph",
     {{{K::front_brake_Nm, 108, 132}, {K::lateral_g, 0.8, 0.8}, {K::entry_s, 2.5, 2.5}},
      {{Fig::lean, 49.12, 50.08}, {Fig::util, 0.744, 0.776}},
      1,
      {Novelty::actions, {0}, Fig::lean, -1.9}}},  // no drag: 45.69 against 49.60 deg
    {"safe_turn_45deg_long_preview_103p482kph_right",
     {{{K::lateral_g, 0.8, 0.8}, {K::entry_s, 2.5, 2.5}, {K::road_mu, 1, 1}},
      {{Fig::lean, 48.93, 50.69}, {Fig::util, 0.707, 0.755}},
      0,
      {Novelty::preview, {}, Fig::lean, -1.9},  // the default 0.3 s: 46.01 against 49.83 deg
      RiderBand{&rider::RiderOptions::preview_time, "preview_time", 0.8, 1.0}}},
    {"safe_patch_in_turn_45deg_stiff_rider_93p812kph_right",
     {{{K::patch_mu, 0.68132, 0.72132}, {K::lateral_g, 0.8, 0.8}, {K::entry_s, 2.5, 2.5}},
      {{Fig::util, 0.955, 0.985}, {Fig::lean, 46.59, 47.85}, {Fig::util, 0.940, 0.994}},  // bar scale's ends; patch's
      0,
      {Novelty::bar_scale, {}, Fig::util, -0.032},  // the default 10 N m: 0.905 (the rear) against 0.970 (the front)
      RiderBand{&rider::RiderOptions::steer_torque_scale, "steer_torque_scale", 18.0, 22.0}}},
    // Curvature steps and turn-ins: the throttle across the step, a push before it, a weak rider.
    {"safe_turn_in_step_throttle_on_58p312kph_right",
     {{{K::throttle_Nm, 225, 275}, {K::lateral_g, 0.55, 0.55}, {K::entry_s, 0, 0}},
      {{Fig::lean, 42.41, 44.06}, {Fig::util, 0.707, 0.749}},
      1,
      {Novelty::actions, {0}, Fig::lean, -2.6}}},  // no throttle: 38.01 against 43.21 deg
    {"safe_turn_in_step_early_push_71p622kph",
     {{{K::push_Nm, 40.5, 49.5}, {K::push_s, 0.3, 0.3}, {K::lateral_g, 0.6, 0.6}, {K::entry_s, 0, 0}},
      {{Fig::lean, 43.59, 46.23}, {Fig::util, 0.658, 0.730}},
      1,
      {Novelty::actions, {0}, Fig::lean, -3.0}}},  // no push: 38.97 against 44.92 deg
    {"safe_turn_in_step_weak_rider_64p892kph_right",
     {{{K::rider_steer_limit_Nm, 36, 44}, {K::lateral_g, 0.6, 0.6}, {K::entry_s, 0, 0}},
      {{Fig::lean, 42.44, 45.69}, {Fig::util, 0.642, 0.695}},
      0,
      {Novelty::weak_rider, {}, Fig::lean, -1.7}}},  // default rider: 40.34 against 43.79 deg
    // Tight turns: a whole corner (rear brake in, throttle out), rear brake pulses, engine braking.
    {"safe_tight_turn_rear_in_throttle_out_30p112kph",
     {{{K::rear_brake_Nm, 144, 176}, {K::throttle_added_Nm, 120, 120}, {K::lateral_g, 0.5, 0.5}},
      {{Fig::lean, 46.23, 47.96}, {Fig::util, 0.699, 0.740}},
      3,
      {Novelty::actions, {0, 1}, Fig::lean, -4.5}}},  // the throttle alone: 37.96 against 47.09 deg
    {"safe_tight_turn_rear_pulses_33p572kph_right",
     {{{K::rear_brake_Nm, 270, 330}, {K::lateral_g, 0.5, 0.5}},
      {{Fig::util, 0.755, 0.962}, {Fig::lean, 35.49, 36.15}},
      3,
      {Novelty::actions, {0, 1, 2}, Fig::util, -0.17}}},  // no pulses: 0.508 against 0.859
    {"safe_tight_turn_engine_brake_26p872kph_right",
     {{{K::throttle_Nm, -330, -270}, {K::lateral_g, 0.55, 0.55}}, {{Fig::util, 0.739, 0.870}}, 1,
      {Novelty::actions, {0}, Fig::util, -0.12}}},  // no engine braking: 0.568 against 0.801
    // Trail brakes: handed over to the throttle; the rear alone across a long clothoid.
    {"safe_trail_brake_to_throttle_76p252kph_right",
     {{{K::front_brake_Nm, 270, 330}, {K::throttle_added_Nm, 135, 165}, {K::lateral_g, 0.5, 0.5}},
      {{Fig::util, 0.871, 0.928}, {Fig::lean, 37.22, 37.99}},
      3,
      {Novelty::actions, {2}, Fig::lean, -1.9}}},  // the brake alone: 33.78 against 37.61 deg
    {"safe_trail_brake_rear_into_clothoid_62p382kph",
     {{{K::rear_brake_Nm, 90, 110}, {K::lateral_g, 0.7, 0.7}, {K::entry_s, 2.5, 2.5}},
      {{Fig::lean, 48.76, 49.97}, {Fig::util, 0.767, 0.838}},
      2,
      {Novelty::actions, {0, 1}, Fig::lean, -3.7}}},  // no brake: 41.97 against 49.37 deg
    // The bars: let go briefly; a wobble.
    {"safe_turn_hands_off_short_74p182kph",
     {{{K::push_s, 0.36, 0.44}, {K::lateral_g, 0.6, 0.6}, {K::entry_s, 1.0, 1.0}},
      {{Fig::lean, 41.64, 42.78}, {Fig::util, 0.689, 0.752}},
      1,
      {Novelty::actions, {0}, Fig::lean, -2.8}}},  // hands on: 36.49 against 42.22 deg
    {"safe_turn_bar_wobble_52p712kph",
     {{{K::push_Nm, 31.5, 38.5}, {K::lateral_g, 0.6, 0.6}, {K::entry_s, 1.0, 1.0}},
      {{Fig::lean, 42.66, 44.21}, {Fig::util, 0.633, 0.684}},
      2,
      {Novelty::actions, {0, 1}, Fig::lean, -2.9}}},  // no wobble: 37.60 against 43.45 deg
    // Patches under the throttle: a wet exit, a patch in a U-turn.
    {"safe_throttle_out_onto_wet_exit_54p712kph_right",
     {{{K::patch_mu, 0.62172, 0.66172}, {K::throttle_Nm, 135, 165}, {K::lateral_g, 0.55, 0.55}},
      {{Fig::util, 0.868, 0.930}, {Fig::util, 0.874, 0.923}, {Fig::lean, 40.67, 42.13}},
      1,
      {Novelty::patches, {}, Fig::util, -0.12}}},  // a dry exit: 0.660 against 0.898
    {"safe_patch_in_u_turn_throttle_24p632kph",
     {{{K::patch_mu, 0.50372, 0.54372}, {K::throttle_Nm, 54, 66}, {K::lateral_g, 0.45, 0.45}},
      {{Fig::util, 0.751, 0.813}, {Fig::util, 0.771, 0.790}, {Fig::lean, 33.19, 34.28}},
      1,
      {Novelty::patches, {}, Fig::util, -0.17}}},  // no patch: 0.453 against 0.781
};

// What a plant run shows (tests/support/safe_turn_check.hpp).
using Shown = test::TurnFigures;
Shown shown(const test::Truth& t) { return test::turn_figures(t); }
using test::turn_figure;

// s with its novelty removed (WithoutIt).
rider::Scenario without(rider::Scenario s, const WithoutIt& w) {
  const rider::RiderOptions defaults;
  switch (w.what) {
    case Novelty::clothoid: s.turn.entry_duration = 0.0; break;
    case Novelty::weak_rider: s.rider.steer_torque_limit = defaults.steer_torque_limit; break;
    case Novelty::preview: s.rider.preview_time = defaults.preview_time; break;
    case Novelty::bar_scale: s.rider.steer_torque_scale = defaults.steer_torque_scale; break;
    case Novelty::patches: s.road.patches.clear(); break;
    case Novelty::actions: {
      std::vector<io::InputEvent> kept;
      for (std::size_t i = 0; i < s.input_events.size(); ++i)
        if (std::find(w.drop.begin(), w.drop.end(), i) == w.drop.end()) kept.push_back(s.input_events[i]);
      BOOST_TEST_REQUIRE(kept.size() + w.drop.size() == s.input_events.size(), s.name << ": an action to drop is missing");
      s.input_events = kept;
      break;
    }
  }
  return s;
}
}  // namespace

BOOST_AUTO_TEST_CASE(the_table_lists_exactly_the_part) {
  test::check_part_list(test::table_names(kExpect), test::kNinthSafe2, 17u);
}

BOOST_AUTO_TEST_CASE(each_file_states_its_plant_truth_and_its_novelty_acts) {
  std::set<long> speeds;  // [0.001 km/h]
  int left = 0, slow = 0, slow_weak = 0;
  for (const auto& [name, x] : kExpect) {
    const rider::Scenario s = test::load_turn_part_run(name, test::Split::retired, "# A ninth fresh held-out run (docs/danger_history.md");
    // The part's numbers (docs/danger_history.md, "A ninth fresh held-out set (2026-12-18)"): speeds with three
    // decimals, frictions other than 1 with five, the last one 2; no two runs of the part at one speed.
    test::check_part_speed(name, s, 3, 2, speeds);
    if (s.road.friction != 1.0) BOOST_TEST(test::last_decimal_is(s.road.friction, 5, 2), name << ": road " << s.road.friction);
    for (const auto& p : s.road.patches) BOOST_TEST(test::last_decimal_is(p.friction, 5, 2), name << ": patch " << p.friction);
    test::check_run_time(name, s);
    BOOST_TEST(s.input_events.size() == x.actions, name);
    test::check_in_bands(name, s, x.bands, 1e-9);  // 1e-9: a one-value band is the file's own decimal
    if (x.rider) {
      const double v = s.rider.*(x.rider->key);
      BOOST_TEST((v >= x.rider->lo && v <= x.rider->hi), name << ": " << x.rider->name << " " << v);
    }
    const bool weak = s.rider.steer_torque_limit < rider::RiderOptions{}.steer_torque_limit;
    if (3.6 * s.speed < 24.0) ++slow, slow_weak += weak ? 1 : 0;
    // "_right" turns right (direction -1, phi > 0: docs/scenario_file.md), else left.
    const bool right = test::check_turn_side(name, s);
    left += s.turn.direction == 1 ? 1 : 0;  // the file's own side, so a mirrored file fails here too

    const test::Truth t = test::plant_truth(s);
    const Shown r = shown(t);
    // Safe, run to its end, no tyre past its peak, no wheel locked, leaning most to its name's side below atan(mu_y).
    test::check_safe_turn(name, s, t, r, right);
    test::check_turn_windows(name, r, x.windows);
    // What acts: the run without the novelty (the header's figures) is still safe, and its figure moves clearly.
    const test::Truth t0 = test::plant_truth(without(s, x.without));
    const Shown r0 = shown(t0);
    test::check_turn_novelty_moves(name, r, t0, r0, x.without.fig, x.without.at_least, danger::EventClass::safe);
  }
  BOOST_TEST(left == 8, "8 of the 17 files turn left, 9 right");
  // The brief's two slow tight turns below 24 km/h, one by a weak rider (docs/danger_history.md, the part's section).
  BOOST_TEST(slow == 2);
  BOOST_TEST(slow_weak == 1);
}
