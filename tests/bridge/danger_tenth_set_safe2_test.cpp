// The second part of the tenth fresh held-out set's safe runs (docs/danger_history.md, "A tenth fresh held-out set
// (2026-12-18)", "Safe runs, second part"): what each file states about its plant truth beyond the label, that its
// novelty acts on the plant and that it stays safe with 2 s more. Plant truth only (the realistic plant as
// `moto danger` runs it, and event_truth); no monitor, no estimator. 48 plant runs (the 16 files, each without its
// novelty, each with 2 s more).
// Seen at the tenth look (2026-12-18) and retired from the library on 2026-12-18: the files live in
// scenarios/danger_retired, tuning runs that `moto danger` runs only when asked (docs/danger.md, "Retired runs").
#define BOOST_TEST_MODULE danger_tenth_set_safe2_test
#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "danger_tenth_set_safe2.hpp"
#include "moto/estimator/state.hpp"
#include "moto/estimator/units.hpp"
#include "plant_truth.hpp"
#include "safe_run_check.hpp"
#include "safe_turn_check.hpp"
#include "scenario_inputs.hpp"
#include "set_numbers.hpp"
#include "set_part_check.hpp"
#include "what_acts.hpp"
#include "wheels_forward_check.hpp"

using namespace moto;

namespace {
using K = test::InputKey;
using Fig = test::TurnFig;        // a figure of a plant run (tests/support/safe_turn_check.hpp)
using Window = test::TurnWindow;  // its open window at a band's two ends

// The novelty a file claims, taken away from the loaded scenario (the header's "What acts").
enum class Off {
  inputs,   ///< every [[input]] action on the listed inputs (what_acts.hpp's drop_input)
  patches,  ///< every patch of the road (the road's own friction there)
  rider,    ///< one [rider] key set back to the rider's default
};
struct Novelty {
  Off what;
  std::vector<int> inputs;                       ///< iu indices, for Off::inputs
  double rider::RiderOptions::*key = nullptr;  ///< for Off::rider
};

// A band of a [rider] key that scenario_inputs.hpp lacks (lateral_integral_scale [m s], lateral_error_scale [m],
// speed_integral_ratio [-]), read here from the loaded rider options.
struct RiderBand {
  double rider::RiderOptions::*key;
  const char* name;
  double lo, hi;
};

// One run's expectations. bands: each input's band measured on the plant around the file's value (both ends run, the
// others at the file's: safe, no tyre past its peak, no wheel locked); a one-value band pins an input the run was
// designed at. windows: the figures at those ends (the header's "Band"). fig, at_least: without the novelty the figure
// moves by at least at_least (signed), half of what the labeller measured, so the check fails if the novelty stops
// acting yet does not rest on the last digits. lean_plus2: the largest lean [deg] with 2 s more, as the header states.
struct Expect {
  std::vector<test::InputBand> bands;
  std::vector<Window> windows;
  std::size_t actions;  ///< the file's [[input]] actions as frozen
  Novelty without;
  Fig fig;
  double at_least;
  double lean_plus2;
  std::optional<RiderBand> rider = std::nullopt;
};

// The part's one table (the figures as the labeller printed them; the files' headers give them too).
const std::map<std::string, Expect> kExpect = {
    {"safe_tight_turn_slow_throttle_held_21p3852kph",
     {{{K::throttle_Nm, 36, 44}, {K::lateral_g, 0.55, 0.55}, {K::entry_s, 1.5, 1.5}},
      {{Fig::lean, 39.81, 40.78}, {Fig::util, 0.585, 0.599}},
      1, Novelty{Off::inputs, {iu::tau_D}}, Fig::lean, -1.245, 40.30}},  // without: 37.81 against 40.30 deg
    {"safe_roll_in_bar_push_58p3452kph",
     {{{K::push_Nm, 45, 55}, {K::push_s, 0.25, 0.25}, {K::lateral_g, 0.6, 0.6}, {K::entry_s, 1.0, 1.0}},
      {{Fig::lean, 45.14, 47.27}, {Fig::util, 0.705, 0.761}},
      1, Novelty{Off::inputs, {iu::tau}}, Fig::lean, -4.65, 46.19}},  // without: 36.89 against 46.19 deg
    {"safe_roll_in_bar_push_96p7212kph_right",
     {{{K::push_Nm, -44, -36}, {K::push_s, 0.25, 0.25}, {K::lateral_g, 0.55, 0.55}, {K::entry_s, 1.0, 1.0}},
      {{Fig::lean, 36.37, 37.05}, {Fig::util, 0.551, 0.572}},
      1, Novelty{Off::inputs, {iu::tau}}, Fig::lean, -1.355, 36.71}},  // without: 34.00 against 36.71 deg
    {"safe_turn_45deg_path_integral_rider_84p6132kph",
     {{{K::lateral_g, 0.8, 0.8}, {K::entry_s, 2.5, 2.5}, {K::road_mu, 1, 1}},
      {{Fig::lean, 46.76, 47.8}, {Fig::util, 0.668, 0.693}},
      0, Novelty{Off::rider, {}, &rider::RiderOptions::lateral_integral_scale}, Fig::lean, -0.74, 47.22, RiderBand{&rider::RiderOptions::lateral_integral_scale, "lateral_integral_scale", 0.18, 0.22}}},  // without: 45.70 against 47.18 deg
    {"safe_turn_45deg_brake_with_outward_push_81p3452kph",
     {{{K::front_brake_Nm, 225, 275}, {K::push_Nm, -22, -18}, {K::speed_kph, 80.8452, 81.8452}, {K::lateral_g, 0.8, 0.8}, {K::entry_s, 2.5, 2.5}},
      {{Fig::lean, 48.32, 49.66}, {Fig::util, 0.72, 0.761}},
      2, Novelty{Off::inputs, {iu::tau}}, Fig::lean, 3.45, 49.04}},  // without the push: 55.91 against 49.01 deg
    {"safe_turn_in_step_tight_path_rider_68p5332kph_right",
     {{{K::lateral_g, 0.6, 0.6}, {K::entry_s, 0, 0}, {K::road_mu, 1, 1}},
      {{Fig::lean, 40.77, 41.46}, {Fig::util, 0.847, 0.887}},
      0, Novelty{Off::rider, {}, &rider::RiderOptions::lateral_error_scale}, Fig::lean, -0.745, 41.12, RiderBand{&rider::RiderOptions::lateral_error_scale, "lateral_error_scale", 0.18, 0.22}}},  // without: 39.63 against 41.12 deg
    {"safe_tight_turn_front_pulses_31p2652kph",
     {{{K::front_brake_Nm, 225, 275}, {K::lateral_g, 0.55, 0.55}, {K::entry_s, 0, 0}},
      {{Fig::util, 0.709, 0.783}},
      3, Novelty{Off::inputs, {iu::tau_Bf}}, Fig::util, -0.087, 39.14}},  // without: 0.567 against 0.741
    {"safe_tight_turn_throttle_blip_29p7452kph_right",
     {{{K::throttle_Nm, 180, 220}, {K::lateral_g, 0.55, 0.55}, {K::entry_s, 0, 0}},
      {{Fig::lean, 45.94, 47.5}, {Fig::util, 0.699, 0.74}},
      1, Novelty{Off::inputs, {iu::tau_D}}, Fig::lean, -3.42, 46.72}},  // without: 39.88 against 46.72 deg
    {"safe_throttle_out_of_turn_painted_line_47p8152kph_right",
     {{{K::patch_mu, 0.531232, 0.571232}, {K::throttle_Nm, 150, 150}, {K::lateral_g, 0.5, 0.5}},
      {{Fig::util, 0.794, 0.846}},
      1, Novelty{Off::patches, {}}, Fig::util, -0.1515, 38.14}},  // without: 0.516 against 0.819
    {"safe_trail_brake_late_in_clothoid_82p3472kph",
     {{{K::front_brake_Nm, 360, 440}, {K::lateral_g, 0.6, 0.6}, {K::entry_s, 1.5, 1.5}},
      {{Fig::lean, 38.34, 38.57}, {Fig::util, 0.725, 0.842}},
      2, Novelty{Off::inputs, {iu::tau_Bf, iu::tau_D}}, Fig::util, -0.14, 38.47}},  // without: 0.502 against 0.782
    {"safe_trail_brake_engine_into_clothoid_91p5832kph_right",
     {{{K::throttle_Nm, -385, -315}, {K::lateral_g, 0.55, 0.55}, {K::entry_s, 2.0, 2.0}},
      {{Fig::lean, 36.46, 37.09}, {Fig::util, 0.62, 0.69}},
      1, Novelty{Off::inputs, {iu::tau_D}}, Fig::util, -0.1, 36.78}},  // without: 0.455 against 0.655
    {"safe_tight_turn_speed_integral_rider_34p6872kph_right",
     {{{K::lateral_g, 0.55, 0.55}, {K::entry_s, 0, 0}, {K::road_mu, 1, 1}},
      {{Fig::lean, 41.99, 42.55}, {Fig::util, 0.595, 0.607}},
      0, Novelty{Off::rider, {}, &rider::RiderOptions::speed_integral_ratio}, Fig::lean, -0.915, 42.26, RiderBand{&rider::RiderOptions::speed_integral_ratio, "speed_integral_ratio", 2.7, 3.3}}},  // without: 40.43 against 42.26 deg
    {"safe_patch_in_tight_turn_front_pulses_32p8412kph",
     {{{K::patch_mu, 0.801232, 0.841232}, {K::front_brake_Nm, 250, 250}, {K::lateral_g, 0.55, 0.55}},
      {{Fig::util, 0.882, 0.921}},
      3, Novelty{Off::patches, {}}, Fig::util, -0.0745, 39.53}},  // without: 0.752 against 0.901
    {"safe_throttle_out_of_turn_rear_overlap_63p4692kph",
     {{{K::rear_brake_Nm, 225, 275}, {K::throttle_Nm, 200, 200}, {K::lateral_g, 0.5, 0.5}},
      {{Fig::lean, 40.36, 41}, {Fig::util, 0.601, 0.644}},
      2, Novelty{Off::inputs, {iu::tau_Br}}, Fig::lean, -1.54, 40.69}},  // without: 37.61 against 40.69 deg
    {"safe_tight_turn_hands_off_short_36p1492kph",
     {{{K::push_s, 0.27, 0.33}, {K::lateral_g, 0.5, 0.5}, {K::entry_s, 0.5, 0.5}},
      {{Fig::lean, 37.39, 38.72}, {Fig::util, 0.613, 0.677}},
      1, Novelty{Off::inputs, {iu::tau}}, Fig::lean, -2.03, 38.03}},  // without: 33.97 against 38.03 deg
    {"safe_turn_bar_bias_held_71p9052kph_right",
     {{{K::push_Nm, 27, 33}, {K::lateral_g, 0.6, 0.6}, {K::entry_s, 1.0, 1.0}},
      {{Fig::lean, 41.96, 43.37}, {Fig::util, 0.589, 0.622}},
      1, Novelty{Off::inputs, {iu::tau}}, Fig::lean, -3.115, 42.67}},  // without: 36.44 against 42.67 deg
};

// The hard roll-ins with a bar push (the brief's 1..2): the roll rate's peak [deg/s], its time [s], the lean there
// and the steady-turn lean atan(V r / g) there [deg] (magnitudes), whether the lean is then ahead of the turn (|phi| >
// the steady-turn lean) or short of it, as the headers state them, and the peak without the push. A hard roll-in is
// 60 deg/s or more; without the push these turn-ins are gentler than that.
using RollIn = test::RollIn;
const std::map<std::string, RollIn> kRollIns = {
    {"safe_roll_in_bar_push_58p3452kph", {116.7, 2.570, 20.32, 8.66, true, 41.9}},
    {"safe_roll_in_bar_push_96p7212kph_right", {97.3, 2.460, 14.26, 28.73, false, 35.8}},
};

// s with its novelty taken away.
rider::Scenario without(rider::Scenario s, const Novelty& n) {
  switch (n.what) {
    case Off::inputs:
      for (const int i : n.inputs) test::drop_input(s, i);
      break;
    case Off::patches: s.road.patches.clear(); break;
    case Off::rider: s.rider.*(n.key) = rider::RiderOptions{}.*(n.key); break;
  }
  return s;
}
}  // namespace

BOOST_AUTO_TEST_CASE(the_table_lists_exactly_the_part) {
  test::check_part_list(test::table_names(kExpect), test::kTenthSafe2, 16u);
  for (const auto& kv : kRollIns) BOOST_TEST(kExpect.count(kv.first) == 1u, kv.first);
}

BOOST_AUTO_TEST_CASE(each_file_states_its_plant_truth_and_its_novelty_acts) {
  const test::SeenNumbers seen = test::seen_numbers(test::kTenthSafe2);
  std::set<long> speeds;  // 3600 v0 of the part's runs so far
  int left = 0, slow = 0, slow_weak = 0;
  for (const auto& [name, x] : kExpect) {
    const rider::Scenario s = test::load_turn_part_run(name, test::Split::retired, "# A tenth fresh held-out run (docs/danger_history.md");
    // The part's numbers (the brief: speeds with four decimals, frictions other than 1 with six, the last one 2), new
    // against every seen run, no two runs of the part at one speed.
    test::check_new_part_numbers(name, s, seen, speeds, 4, 6, 2);
    test::check_run_time(name, s);
    BOOST_TEST(s.input_events.size() == x.actions, name);
    test::check_in_bands(name, s, x.bands, 1e-9);  // 1e-9: a one-value band is the file's own decimal
    if (x.rider) {
      const double v = s.rider.*(x.rider->key);
      BOOST_TEST((v >= x.rider->lo && v <= x.rider->hi), name << ": " << x.rider->name << " " << v);
    }
    const double kph = 3.6 * s.speed;
    const bool weak = s.rider.steer_torque_limit < rider::RiderOptions{}.steer_torque_limit;
    if (kph < 24.0) ++slow, slow_weak += weak ? 1 : 0;
    // "_right" turns right (direction -1, phi > 0: docs/scenario_file.md), else left.
    const bool right = test::check_turn_side(name, s);
    left += s.turn.direction == 1 ? 1 : 0;

    const test::Truth t = test::plant_truth(s);
    const test::TurnFigures r = test::turn_figures(t);
    // Safe to its end, no tyre past its peak, no wheel locked or turning backwards, leaning most to its name's side.
    test::check_safe_turn(name, s, t, r, right);
    test::check_wheels_forward_whole_run(name, t.rec);
    test::check_turn_windows(name, r, x.windows);

    // What acts: without the novelty the run is still safe and its figure moves clearly.
    const test::Truth t0 = test::plant_truth(without(s, x.without));
    const test::TurnFigures r0 = test::turn_figures(t0);
    test::check_turn_novelty_moves(name, r, t0, r0, x.fig, x.at_least, danger::EventClass::safe);

    // The hard roll-ins: the roll rate's peak as the header states it (to its printed digit), 60 deg/s or more, the
    // lean ahead of the turn there; without the push the peak stays below 60 deg/s.
    if (const auto it = kRollIns.find(name); it != kRollIns.end()) {
      // The steady-turn lean compared is of a turn to the lean's side (a counter-steered yaw would make it meaningless).
      const test::RollPeak p0 = test::check_roll_in(name, t, t0, s.vehicle.g, it->second);
      BOOST_TEST(p0.rate_dps < test::kHardRollIn_dps, name << ": without the push the roll-in is not hard");
    }

    // With 2 s more the run is still safe, to its end, its largest lean as the header states (to its printed digit).
    rider::Scenario longer = s;
    longer.duration += 2.0;
    const test::Truth t2 = test::plant_truth(longer);
    const test::TurnFigures r2 = test::turn_figures(t2);
    test::check_safe_to_the_end(name + " with 2 s more", longer, t2);
    test::check_safe_lean(name + " with 2 s more", longer, right ? 1 : -1, r2.phi_signed);
    BOOST_TEST(std::abs(r2.lean_deg - x.lean_plus2) <= 0.005 + 1e-9, name << " with 2 s more: " << r2.lean_deg << " deg");
  }
  BOOST_TEST(left == 9, "9 of the 16 files turn left, 7 right");
  // The brief's slow tight turns below 24 km/h: one since the review (the weak rider's was dropped: its safe label did
  // not hold in speed), and none by a weak rider.
  BOOST_TEST(slow == 1);
  BOOST_TEST(slow_weak == 0);
}
