// The second part of the eleventh fresh held-out set's safe runs (docs/danger_history.md, "An eleventh fresh held-out
// set (2026-12-18)", "Safe runs, second part"): what each file states about its plant truth beyond the label, that its
// novelty acts on the plant and that it stays safe, and settles, with 2 s more. Plant truth only (the realistic plant as
// `moto danger` runs it, and event_truth); no monitor, no estimator. 45 plant runs (the 15 files, each without its
// novelty, each with 2 s more). Modelled on danger_tenth_set_safe2_test. Mended after the part's read-only review: 11
// runs taken out, 7 kept and restated, 8 added (docs/danger_history.md, the part's subsection, "Mended after the
// review").
#define BOOST_TEST_MODULE danger_eleventh_set_safe2_test
#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "danger_eleventh_set_safe2.hpp"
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
using Label = danger::EventClass;

// The novelty a file claims, taken away from the loaded scenario (the header's "What acts").
enum class Off {
  inputs,         ///< every [[input]] action on the listed inputs (what_acts.hpp's drop_input)
  last_action,    ///< the last action (by station) on the one listed input
  later_actions,  ///< every action on the one listed input but its first (by station): one pulse left
  to_entry,       ///< the first action on the one listed input moved to the turn's entry (station v0 entry_time)
  patches,        ///< every patch of the road (the road's own friction there)
  rider_limit,    ///< the rider's steer_torque_limit set back to its default
  rider_scale,    ///< the rider's steer_torque_scale set back to its default (a slow-steering rider made the default)
  speed_loop,     ///< the rider's speed_bandwidth set back to its default
};
struct Novelty {
  Off what;
  std::vector<int> inputs = {};  ///< iu indices, for the Off kinds on actions
};

// A [rider] key a file's band is measured on (scenario_inputs.hpp reads the inputs and the road, not these).
enum class RiderKey { steer_torque_scale_Nm, speed_bandwidth_radps };
struct RiderBand {
  RiderKey key;
  double lo, hi;
};
double rider_value(const rider::Scenario& s, RiderKey k) {
  return k == RiderKey::steer_torque_scale_Nm ? s.rider.steer_torque_scale : s.rider.speed_bandwidth;
}

// One run's expectations. bands, rider_bands: each input's band measured on the plant around the file's value (both
// ends run, the others at the file's, with the file's duration and with 2 s more: safe, no tyre past its peak, no wheel
// locked). windows: the figures at those ends (the header's "Band"), only where the file's figure lies strictly inside
// them by more than the printed digit (a band whose end figures are equal to the printed digit gives no window). fig,
// at_least: without the novelty the figure moves by at least at_least (signed), half of what the labeller measured, so
// the check fails if the novelty stops acting yet does not rest on the last digits; without_label (and the lowside's
// tyre): the label then. lean_plus2: the largest lean [deg] with 2 s more, as the header states. past_road_lean: the
// largest lean passes its road's steady-turn lean atan(mu_y) for a moment (the header discloses it); the lean the run
// ends at with 2 s more is checked against that limit instead.
struct Expect {
  std::vector<test::InputBand> bands;
  std::vector<RiderBand> rider_bands;
  std::vector<Window> windows;
  std::size_t actions;  ///< the file's [[input]] actions as frozen
  Novelty without;
  Fig fig;
  double at_least;
  double lean_plus2;
  Label without_label = Label::safe;
  int without_tyre = -1;  ///< 0 front, 1 rear, for a lowside without the novelty
  bool past_road_lean = false;
};

// The part's one table (the figures as the labeller printed them; the files' headers give them too).
const std::map<std::string, Expect> kExpect = {
    // The seven runs kept after the review.
    {"safe_turn_45deg_front_pulse_fast_128p64912kph",
     {{{K::front_brake_Nm, 240, 280}}, {},
      {{Fig::lean, 46.74, 46.97}, {Fig::util, 0.874, 0.941}},
      1, Novelty{Off::inputs, {iu::tau_Bf}}, Fig::util, -0.1035, 46.85}},  // without: utilisation 0.700 against 0.907
    {"safe_roll_in_bar_push_mid_clothoid_104p31772kph_right",
     {{{K::push_Nm, -44, -36}}, {},
      {{Fig::lean, 39.84, 40.39}, {Fig::util, 0.599, 0.618}},
      1, Novelty{Off::to_entry, {iu::tau}}, Fig::lean, -0.885, 40.12}},  // the push at the entry: 38.35 against 40.12 deg
    {"safe_roll_in_push_pull_67p25432kph",
     {{{K::push_Nm, 45, 55}}, {},
      {{Fig::lean, 42.61, 44.18}, {Fig::util, 0.753, 0.798}, {Fig::lean, 42.93, 43.86}, {Fig::util, 0.756, 0.795}},
      2, Novelty{Off::last_action, {iu::tau}}, Fig::lean, -1.39, 43.39}},  // without: lean 40.61 against 43.39 deg
    {"safe_trail_brake_into_steep_clothoid_108p37552kph_right",
     {{{K::front_brake_Nm, 405, 495}}, {},
      {{Fig::lean, 45.36, 45.53}, {Fig::util, 0.769, 0.9}},
      1, Novelty{Off::inputs, {iu::tau_Bf}}, Fig::util, -0.0845, 45.45}},  // without: utilisation 0.665 against 0.834
    {"safe_throttle_out_of_turn_bar_pickup_78p16052kph_right",
     {{{K::push_Nm, 13.5, 16.5}}, {},
      {{Fig::lean, 49.83, 50.41}, {Fig::util, 0.781, 0.799}},
      2, Novelty{Off::inputs, {iu::tau}}, Fig::lean, -1.03, 50.12}},  // without: lean 48.06 against 50.12 deg
    {"safe_turn_45deg_painted_line_88p27962kph",
     {{{K::patch_mu, 0.6400002, 0.6800002}}, {},
      {{Fig::util, 0.86, 0.901}},
      0, Novelty{Off::patches}, Fig::util, -0.1, 46.42}},  // without: utilisation 0.681 against 0.881
    {"safe_turn_weak_rider_fast_118p54172kph_right",
     {{{K::rider_steer_limit_Nm, 19.0, 21.0}}, {},
      {{Fig::lean, 38.74, 42.76}, {Fig::util, 0.53, 0.614}},
      0, Novelty{Off::rider_limit}, Fig::lean, -1.47, 40.36}},  // without: lean 37.42 against 40.36 deg
    // The eight made after the review.
    {"safe_turn_in_wet_slow_steering_rider_94p61002kph",
     {{{K::road_mu, 0.7000002, 0.7400002}}, {{RiderKey::steer_torque_scale_Nm, 2.7, 3.3}},
      {{Fig::lean, 46.32, 47.33}, {Fig::util, 0.916, 0.951}, {Fig::util, 0.908, 0.958}},
      0, Novelty{Off::rider_scale}, Fig::lean, -2.44, 46.81, Label::safe, -1, true}},  // without: 41.93 against 46.81 deg
    {"safe_turn_in_damp_slow_steering_rider_137p45002kph_right",
     {{{K::road_mu, 0.8300002, 0.8700002}}, {{RiderKey::steer_torque_scale_Nm, 3.15, 3.85}},
      {{Fig::lean, 50.18, 51.14}, {Fig::util, 0.882, 0.913}, {Fig::lean, 50.60, 50.69}, {Fig::util, 0.876, 0.919}},
      0, Novelty{Off::rider_scale}, Fig::lean, -2.765, 50.64, Label::safe, -1, true}},  // without: 45.11 against 50.64
    {"safe_turn_in_step_wet_slow_steering_rider_58p71002kph_right",
     {{{K::road_mu, 0.6300002, 0.6700002}}, {{RiderKey::steer_torque_scale_Nm, 3.6, 4.4}},
      {{Fig::lean, 38.79, 39.61}, {Fig::util, 0.921, 0.966}, {Fig::lean, 39.02, 39.45}, {Fig::util, 0.913, 0.978}},
      0, Novelty{Off::rider_scale}, Fig::lean, 10.405, 39.19, Label::lowside, 0}},  // without: a lowside (60 deg)
    {"safe_wet_sweeper_throttle_pulses_76p81002kph_right",
     {{{K::throttle_Nm, 153, 187}, {K::road_mu, 0.5800002, 0.6200002}}, {},
      {{Fig::lean, 36.27, 36.65}, {Fig::util, 0.857, 0.899}, {Fig::util, 0.847, 0.909}},
      4, Novelty{Off::later_actions, {iu::tau_D}}, Fig::util, -0.0245, 36.46}},  // one pulse: 0.828 against 0.877
    {"safe_damp_sweeper_throttle_pulses_112p91002kph",
     {{{K::throttle_Nm, 180, 220}, {K::road_mu, 0.6800002, 0.7200002}}, {},
      {{Fig::lean, 41.30, 41.64}, {Fig::util, 0.859, 0.901}, {Fig::util, 0.856, 0.905}},
      4, Novelty{Off::later_actions, {iu::tau_D}}, Fig::lean, -0.43, 41.47}},  // one pulse: 40.61 against 41.47 deg
    {"safe_throttle_out_of_damp_turn_bar_push_in_101p53002kph",
     {{{K::push_Nm, 7.2, 8.8}, {K::road_mu, 0.8600002, 0.9000002}}, {},
      {{Fig::lean, 50.95, 51.51}, {Fig::util, 0.909, 0.928}, {Fig::lean, 51.19, 51.27}, {Fig::util, 0.897, 0.942}},
      2, Novelty{Off::inputs, {iu::tau}}, Fig::lean, -1.375, 51.23, Label::safe, -1, true}},  // the throttle alone: 48.48
    {"safe_throttle_out_of_wet_turn_lazy_speed_loop_68p93002kph_right",
     {{{K::throttle_Nm, 207, 253}}, {{RiderKey::speed_bandwidth_radps, 0.27, 0.33}},
      {{Fig::lean, 43.41, 44.00}, {Fig::util, 0.866, 0.877}, {Fig::lean, 42.64, 44.86}, {Fig::util, 0.834, 0.910}},
      1, Novelty{Off::speed_loop}, Fig::lean, -1.255, 43.71}},  // the default speed loop: 41.20 against 43.71 deg
    {"safe_trail_brake_wet_fast_speed_loop_83p57002kph",
     {{{K::road_mu, 0.7800002, 0.8200002}}, {{RiderKey::speed_bandwidth_radps, 2.7, 3.3}},
      {{Fig::lean, 38.36, 38.68}, {Fig::lean, 38.53, 38.57}, {Fig::util, 0.974, 0.985}},
      2, Novelty{Off::speed_loop}, Fig::util, -0.085, 38.55}},  // the default speed loop: 0.810 against 0.980
};

// The pull of safe_roll_in_push_pull_67p25432kph (its second bar torque action) [N m], measured like the bands above;
// check_in_bands reads the first action of an input only. The sweepers' four pulses are checked against their
// throttle band each, in the test case.
constexpr double kPullLo = -33.0, kPullHi = -27.0;

// The hard roll-ins with a bar push: the roll rate's peak [deg/s], its time [s], the lean there and the steady-turn lean
// atan(V r / g) there [deg] (magnitudes), whether the lean is then ahead of the turn, and the peak without the novelty
// (as Off takes it away), as the headers state them. A hard roll-in is 60 deg/s or more.
using RollIn = test::RollIn;
const std::map<std::string, RollIn> kRollIns = {
    {"safe_roll_in_bar_push_mid_clothoid_104p31772kph_right", {79.5, 2.950, 21.98, 37.82, false, 85.5}},
    {"safe_roll_in_push_pull_67p25432kph", {134.4, 2.535, 22.82, 9.57, true, 108.6}},
};

// Settled (the brief: the lean not still growing at the end): the largest |phi| [deg] of the last second of a run and
// of the samples before it. A run whose lean still grows has its largest lean in its last second.
constexpr double kSettleWindow_s = 1.0;
struct EndLean {
  double last_deg = 0.0, before_deg = 0.0, end_rad = 0.0;  ///< end_rad: phi at the last sample (signed)
};
EndLean end_lean(const test::Truth& t) {
  EndLean e;
  const double t_end = t.rec.samples.back().t;
  for (const auto& x : t.rec.samples) {
    const double deg = std::abs(x.Z[ix::phi]) * units::kRadToDeg;
    double& m = x.t >= t_end - kSettleWindow_s ? e.last_deg : e.before_deg;
    m = std::max(m, deg);
  }
  e.end_rad = t.rec.samples.back().Z[ix::phi];
  return e;
}

// s with its novelty taken away.
rider::Scenario without(rider::Scenario s, const Novelty& n) {
  auto& ev = s.input_events;
  const auto on_input = [&](const io::InputEvent& a) { return a.input == n.inputs.at(0); };
  switch (n.what) {
    case Off::inputs:
      for (const int i : n.inputs) test::drop_input(s, i);
      break;
    case Off::last_action:
    case Off::later_actions: {
      // The actions on the input by station; keep all but the last, or the first only.
      std::vector<double> stations;
      for (const auto& a : ev)
        if (on_input(a)) stations.push_back(a.station);
      BOOST_TEST_REQUIRE(stations.size() >= 2u, s.name << ": fewer than two actions on the input");
      std::sort(stations.begin(), stations.end());
      const bool last = n.what == Off::last_action;
      ev.erase(std::remove_if(ev.begin(), ev.end(),
                              [&](const auto& a) {
                                return on_input(a) && (last ? a.station == stations.back() : a.station != stations.front());
                              }),
               ev.end());
      break;
    }
    case Off::to_entry: {
      const auto it = std::find_if(ev.begin(), ev.end(), on_input);
      BOOST_TEST_REQUIRE((it != ev.end()), s.name << ": no action to move");
      it->station = s.speed * s.turn.entry_time;  // at_time = entry_time (docs/danger.md, "Scenario keys")
      break;
    }
    case Off::patches: s.road.patches.clear(); break;
    case Off::rider_limit: s.rider.steer_torque_limit = rider::RiderOptions{}.steer_torque_limit; break;
    case Off::rider_scale: s.rider.steer_torque_scale = rider::RiderOptions{}.steer_torque_scale; break;
    case Off::speed_loop: s.rider.speed_bandwidth = rider::RiderOptions{}.speed_bandwidth; break;
  }
  return s;
}
}  // namespace

BOOST_AUTO_TEST_CASE(the_table_lists_exactly_the_part) {
  test::check_part_list(test::table_names(kExpect), test::kEleventhSafe2, 15u);
  for (const auto& kv : kRollIns) BOOST_TEST(kExpect.count(kv.first) == 1u, kv.first);
}

BOOST_AUTO_TEST_CASE(each_file_states_its_plant_truth_and_its_novelty_acts) {
  const test::SeenNumbers seen = test::seen_numbers(test::kEleventhSafe2);
  std::set<long> speeds;  // 360000 v0 of the part's runs so far
  int left = 0, weak = 0, slow_steering = 0, speed_loops = 0;
  for (const auto& [name, x] : kExpect) {
    const rider::Scenario s = test::load_turn_part_run(name, test::Split::held_out, "# An eleventh fresh held-out run (docs/danger_history.md");
    // The part's numbers (the brief: speeds with five decimals, frictions other than 1 with seven, the last one 2), new
    // against every seen run, no two runs of the part at one speed.
    test::check_new_part_numbers(name, s, seen, speeds, 5, 7, 2);
    test::check_run_time(name, s);
    BOOST_TEST(s.input_events.size() == x.actions, name);
    test::check_in_bands(name, s, x.bands, 1e-9);  // 1e-9: a band end is the file's own decimal
    for (const RiderBand& b : x.rider_bands) {
      const double v = rider_value(s, b.key);
      BOOST_TEST((v >= b.lo - 1e-9 && v <= b.hi + 1e-9), name << ": a [rider] key " << v << " outside [" << b.lo << ", " << b.hi << "]");
    }
    if (name == "safe_roll_in_push_pull_67p25432kph") {
      const auto pushes = test::actions_on(s, iu::tau);
      BOOST_TEST_REQUIRE(pushes.size() == 2u);
      BOOST_TEST((pushes[1].value >= kPullLo && pushes[1].value <= kPullHi), name << ": the pull " << pushes[1].value);
    }
    if (x.without.what == Off::later_actions)  // the sweepers: every pulse inside the throttle's band
      for (const auto& a : test::actions_on(s, iu::tau_D))
        BOOST_TEST((a.add && a.value >= x.bands.at(0).lo && a.value <= x.bands.at(0).hi), name << ": a pulse " << a.value);
    weak += s.rider.steer_torque_limit < rider::RiderOptions{}.steer_torque_limit ? 1 : 0;
    slow_steering += s.rider.steer_torque_scale < rider::RiderOptions{}.steer_torque_scale ? 1 : 0;
    speed_loops += s.rider.speed_bandwidth != rider::RiderOptions{}.speed_bandwidth ? 1 : 0;
    // "_right" turns right (direction -1, phi > 0: docs/scenario_file.md), else left.
    const bool right = test::check_turn_side(name, s);
    left += s.turn.direction == 1 ? 1 : 0;

    const test::Truth t = test::plant_truth(s);
    const test::TurnFigures r = test::turn_figures(t);
    // Safe to its end, no tyre past its peak, no wheel locked or turning backwards, leaning most to its name's side.
    test::check_safe_turn(name, s, t, r, right);
    test::check_wheels_forward_whole_run(name, t.rec);
    test::check_turn_windows(name, r, x.windows);

    // What acts: without the novelty the run has the stated label and its figure moves clearly.
    const test::Truth t0 = test::plant_truth(without(s, x.without));
    const test::TurnFigures r0 = test::turn_figures(t0);
    test::check_turn_novelty_moves(name, r, t0, r0, x.fig, x.at_least, x.without_label, x.without_tyre);

    // The hard roll-ins: the roll rate's peak as the header states it (to its printed digit), 60 deg/s or more.
    if (const auto it = kRollIns.find(name); it != kRollIns.end()) {
      test::check_roll_in(name, t, t0, s.vehicle.g, it->second);
    }

    // With 2 s more the run is still safe, to its end, its largest lean as the header states (to its printed digit),
    // and settled: its largest lean before the last second. Its lean stays below atan(mu_y) of its road; where the
    // header discloses a moment past it, the lean it ends at.
    rider::Scenario longer = s;
    longer.duration += 2.0;
    const test::Truth t2 = test::plant_truth(longer);
    const test::TurnFigures r2 = test::turn_figures(t2);
    const EndLean e2 = end_lean(t2);
    test::check_safe_to_the_end(name + " with 2 s more", longer, t2);
    BOOST_TEST(std::abs(r2.lean_deg - x.lean_plus2) <= 0.005 + 1e-9, name << " with 2 s more: " << r2.lean_deg << " deg");
    BOOST_TEST(e2.last_deg < e2.before_deg, name << " with 2 s more: the lean still grows in the last second, "
                                                 << e2.last_deg << " against " << e2.before_deg << " deg");
    const double road_lean_deg = std::atan(s.road.friction * std::min(s.vehicle.front_wheel.mfmc.pdy1, s.vehicle.rear_wheel.mfmc.pdy1)) *
                                 units::kRadToDeg;
    BOOST_TEST((r2.lean_deg > road_lean_deg) == x.past_road_lean,
               name << ": the largest lean " << r2.lean_deg << " deg against its road's " << road_lean_deg);
    test::check_safe_lean(name + " with 2 s more", longer, right ? 1 : -1, x.past_road_lean ? e2.end_rad : r2.phi_signed);
  }
  BOOST_TEST(left == 7, "7 of the 15 files turn left, 8 right");
  // The part's riders: one weak, three slow-steering (at most three of one mechanism), two other speed loops.
  BOOST_TEST(weak == 1);
  BOOST_TEST(slow_steering == 3);
  BOOST_TEST(speed_loops == 2);
}
