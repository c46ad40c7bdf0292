// The second part of the eleventh fresh held-out set's safe runs (docs/danger_history.md, "An eleventh fresh held-out
// set (2026-12-18)", "Safe runs, second part"): what each file states about its plant truth beyond the label, that its
// novelty acts on the plant and that it stays safe with 2 s more. Plant truth only (the realistic plant as
// `moto danger` runs it, and event_truth); no monitor, no estimator. 54 plant runs (the 18 files, each without its
// novelty, each with 2 s more). Modelled on danger_tenth_set_safe2_test.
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

// The novelty a file claims, taken away from the loaded scenario (the header's "What acts").
enum class Off {
  inputs,       ///< every [[input]] action on the listed inputs (what_acts.hpp's drop_input)
  last_action,  ///< the last action (by station) on the one listed input
  patches,      ///< every patch of the road (the road's own friction there)
  road,         ///< the road's friction set to the dry road's 1
  rider_limit,  ///< the rider's steer_torque_limit set back to its default
  step,         ///< the turn's clothoid made a curvature step (entry_duration 0)
  radius,       ///< the turn's radius set to `value` [m]
};
struct Novelty {
  Off what;
  std::vector<int> inputs = {};  ///< iu indices, for Off::inputs and Off::last_action
  double value = 0.0;            ///< [m] for Off::radius
};

// One run's expectations. bands: each input's band measured on the plant around the file's value (both ends run, the
// others at the file's, with the file's duration and with 2 s more: safe, no tyre past its peak, no wheel locked).
// windows: the figures at those ends (the header's "Band"), only where the file's figure lies strictly inside them by
// more than the printed digit (a band whose end figures are equal to the printed digit gives no window). fig,
// at_least: without the novelty the figure moves by at least at_least (signed), half of what the labeller measured, so
// the check fails if the novelty stops acting yet does not rest on the last digits. lean_plus2: the largest lean [deg]
// with 2 s more, as the header states.
struct Expect {
  std::vector<test::InputBand> bands;
  std::vector<Window> windows;
  std::size_t actions;  ///< the file's [[input]] actions as frozen
  Novelty without;
  Fig fig;
  double at_least;
  double lean_plus2;
};

// The part's one table (the figures as the labeller printed them; the files' headers give them too).
const std::map<std::string, Expect> kExpect = {
    {"safe_turn_in_short_clothoid_147p21352kph_right",
     {{{K::lateral_g, 0.8, 0.84}, {K::entry_s, 0.35, 0.45}},
      {{Fig::lean, 48.59, 50.69}, {Fig::util, 0.733, 0.784}, {Fig::lean, 48.94, 50.36}, {Fig::util, 0.739, 0.778}},
      0, Novelty{Off::step}, Fig::lean, 3.625, 49.64}},  // without: lean 56.89 against 49.64 deg
    {"safe_turn_in_short_clothoid_138p90562kph",
     {{{K::lateral_g, 0.82, 0.86}, {K::entry_s, 0.55, 0.65}},
      {{Fig::lean, 47.82, 49.17}, {Fig::util, 0.707, 0.752}, {Fig::lean, 48.51, 48.55}, {Fig::util, 0.714, 0.739}},
      0, Novelty{Off::step}, Fig::lean, 5.34, 48.52}},  // without: lean 59.20 against 48.52 deg
    {"safe_turn_in_step_throttle_held_143p06282kph",
     {{{K::throttle_Nm, 135, 165}},
      {{Fig::lean, 49.38, 49.69}, {Fig::util, 0.791, 0.799}},
      1, Novelty{Off::inputs, {iu::tau_D}}, Fig::lean, -0.74, 49.53}},  // without: lean 48.05 against 49.53 deg
    {"safe_turn_45deg_front_pulse_fast_128p64912kph",
     {{{K::front_brake_Nm, 240, 280}},
      {{Fig::lean, 46.74, 46.97}, {Fig::util, 0.874, 0.941}},
      1, Novelty{Off::inputs, {iu::tau_Bf}}, Fig::util, -0.1035, 46.85}},  // without: utilisation 0.700 against 0.907
    {"safe_roll_in_bar_push_mid_clothoid_104p31772kph_right",
     {{{K::push_Nm, -44, -36}},
      {{Fig::lean, 39.84, 40.39}, {Fig::util, 0.599, 0.618}},
      1, Novelty{Off::inputs, {iu::tau}}, Fig::lean, -1.595, 40.12}},  // without: lean 36.93 against 40.12 deg
    {"safe_roll_in_push_pull_67p25432kph",
     {{{K::push_Nm, 45, 55}},
      {{Fig::lean, 42.61, 44.18}, {Fig::util, 0.753, 0.798}, {Fig::lean, 42.93, 43.86}, {Fig::util, 0.756, 0.795}},
      2, Novelty{Off::last_action, {iu::tau}}, Fig::lean, -1.39, 43.39}},  // without: lean 40.61 against 43.39 deg
    {"safe_roll_in_bar_push_damp_74p82612kph",
     {{{K::push_Nm, 54, 66}, {K::road_mu, 0.8000002, 0.8400002}},
      {{Fig::lean, 34.51, 35.43}, {Fig::util, 0.688, 0.779}, {Fig::util, 0.716, 0.749}},
      1, Novelty{Off::inputs, {iu::tau}}, Fig::lean, -1.805, 34.95}},  // without: lean 31.34 against 34.95 deg
    {"safe_u_turn_tightest_clothoid_12p38462kph_right",
     {{{K::lateral_g, 0.43, 0.5}},
      {{Fig::lean, 26.72, 31.05}, {Fig::util, 0.401, 0.5}},
      0, Novelty{Off::radius, {}, 3.3}, Fig::lean, -3.065, 28.75}},  // without: lean 22.62 against 28.75 deg
    {"safe_u_turn_steep_21p57412kph",
     {{{K::lateral_g, 0.54, 0.58}},
      {{Fig::lean, 38.1, 43.79}, {Fig::util, 0.545, 0.678}},
      0, Novelty{Off::radius, {}, 7.3}, Fig::lean, -3.615, 42.64}},  // without: lean 34.06 against 41.29 deg
    {"safe_tight_turn_engine_pulse_slow_16p92732kph",
     {{{K::throttle_Nm, -66, -54}},
      {{Fig::lean, 35.55, 35.89}, {Fig::util, 0.528, 0.536}},
      1, Novelty{Off::inputs, {iu::tau_D}}, Fig::lean, -0.8, 35.72}},  // without: lean 34.12 against 35.72 deg
    {"safe_trail_brake_into_steep_clothoid_108p37552kph_right",
     {{{K::front_brake_Nm, 405, 495}},
      {{Fig::lean, 45.36, 45.53}, {Fig::util, 0.769, 0.9}},
      1, Novelty{Off::inputs, {iu::tau_Bf}}, Fig::util, -0.0845, 45.45}},  // without: utilisation 0.665 against 0.834
    {"safe_throttle_out_of_turn_bar_pickup_78p16052kph_right",
     {{{K::push_Nm, 13.5, 16.5}},
      {{Fig::lean, 49.83, 50.41}, {Fig::util, 0.781, 0.799}},
      2, Novelty{Off::inputs, {iu::tau}}, Fig::lean, -1.03, 50.12}},  // without: lean 48.06 against 50.12 deg
    {"safe_trail_brake_patch_at_entry_61p73942kph_right",
     {{{K::patch_mu, 0.7000002, 0.7400002}},
      {{Fig::util, 0.901, 0.952}},
      1, Novelty{Off::patches}, Fig::util, -0.129, 35.7}},  // without: utilisation 0.668 against 0.926
    {"safe_throttle_out_of_steep_turn_slow_roll_on_112p83092kph",
     {{{K::throttle_Nm, 270, 330}},
      {{Fig::lean, 48.83, 49.9}, {Fig::util, 0.761, 0.849}},
      1, Novelty{Off::inputs, {iu::tau_D}}, Fig::lean, -2.15, 49.37}},  // without: lean 45.07 against 49.37 deg
    {"safe_turn_wet_edge_gradual_57p46322kph_right",
     {{{K::patch_mu, 0.4600002, 0.5000002}},
      {{Fig::lean, 28.65, 28.75}, {Fig::util, 0.705, 0.766}},
      0, Novelty{Off::patches}, Fig::util, -0.184, 28.69}},  // without: utilisation 0.366 against 0.734
    {"safe_turn_45deg_painted_line_88p27962kph",
     {{{K::patch_mu, 0.6400002, 0.6800002}},
      {{Fig::util, 0.86, 0.901}},
      0, Novelty{Off::patches}, Fig::util, -0.1, 46.42}},  // without: utilisation 0.681 against 0.881
    {"safe_turn_damp_road_steep_41p36202kph_right",
     {{{K::road_mu, 0.7800002, 0.8200002}},
      {{Fig::lean, 43.54, 43.89}, {Fig::util, 0.759, 0.807}},
      0, Novelty{Off::road}, Fig::util, -0.083, 43.65}},  // without: utilisation 0.615 against 0.781
    {"safe_turn_weak_rider_fast_118p54172kph_right",
     {{{K::rider_steer_limit_Nm, 19.0, 21.0}},
      {{Fig::lean, 38.74, 42.76}, {Fig::util, 0.53, 0.614}},
      0, Novelty{Off::rider_limit}, Fig::lean, -1.47, 40.36}},  // without: lean 37.42 against 40.36 deg
};

// The pull of safe_roll_in_push_pull_67p25432kph (its second bar torque action) [N m], measured like the bands above;
// check_in_bands reads the first action of an input only.
constexpr double kPullLo = -33.0, kPullHi = -27.0;

// The high-speed turn-ins (the brief's weave that decays): the largest |d delta / dt| [deg/s] in the three 0.4 s
// windows from the end of the turn's entry (entry_time + entry_duration), as the headers state them (to 0.01). A weave
// is there (the first window 5 deg/s or more: the steer rate of a steady turn is near 0) and decays (each window below
// the one before).
const std::map<std::string, std::vector<double>> kWeave = {
    {"safe_turn_in_short_clothoid_147p21352kph_right", {10.35, 2.98, 1.18}},
    {"safe_turn_in_short_clothoid_138p90562kph", {8.71, 2.16, 0.62}},
    {"safe_turn_in_step_throttle_held_143p06282kph", {43.19, 13.76, 4.46}},
};
constexpr double kWeaveWindow_s = 0.4;  // [s] about one period of the 2.5 Hz weave the probe showed
constexpr double kWeavePresent_dps = 5.0;

// The hard roll-ins with a bar push: the roll rate's peak [deg/s], its time [s], the lean there and the steady-turn lean
// atan(V r / g) there [deg] (magnitudes), whether the lean is then ahead of the turn, and the peak without the
// novelty, as the headers state them. A hard roll-in is 60 deg/s or more.
struct RollIn {
  double peak_dps, t_s, lean_deg, steady_deg;
  bool ahead;
  double without_dps;
};
const std::map<std::string, RollIn> kRollIns = {
    {"safe_roll_in_bar_push_mid_clothoid_104p31772kph_right", {79.5, 2.950, 21.98, 37.82, false, 27.5}},
    {"safe_roll_in_push_pull_67p25432kph", {134.4, 2.535, 22.82, 9.57, true, 108.6}},
    {"safe_roll_in_bar_push_damp_74p82612kph", {136.5, 2.505, 12.51, 3.33, true, 32.4}},
};
constexpr double kHardRollIn_dps = 60.0;  // [deg/s] the tenth set's hard roll-in

// The roll rate's peak of a plant run: its sample, |phi_dot| [deg/s], |phi| and the steady-turn lean [deg] there.
struct RollPeak {
  double t = 0.0, rate_dps = 0.0, lean_deg = 0.0, steady_deg = 0.0;
  bool lean_side_turn = false;  ///< the yaw rate turns to the lean's side
};
RollPeak roll_peak(const test::Truth& t, double g) {
  RollPeak p;
  for (const auto& x : t.rec.samples) {
    const double r = std::abs(x.Z[ix::phi_dot]) * units::kRadToDeg;
    if (r <= p.rate_dps) continue;
    p.t = x.t, p.rate_dps = r, p.lean_deg = std::abs(x.Z[ix::phi]) * units::kRadToDeg;
    // A steady turn at this forward speed and yaw rate leans atan(V r / g) (docs/danger_history.md, the tenth set).
    p.steady_deg = std::abs(std::atan(x.Z[ix::v_x] * x.Z[ix::psi_dot] / g)) * units::kRadToDeg;
    p.lean_side_turn = x.Z[ix::phi] * x.Z[ix::psi_dot] < 0.0;
  }
  return p;
}

// The largest |d delta / dt| [deg/s] in each of n windows of w [s] from t0 [s].
std::vector<double> steer_rate_windows(const test::Truth& t, double t0, double w, int n) {
  std::vector<double> out(n, 0.0);
  for (const auto& x : t.rec.samples) {
    if (x.t < t0) continue;
    const int j = static_cast<int>(std::floor((x.t - t0) / w));
    if (j < n) out[j] = std::max(out[j], std::abs(x.Z[ix::delta_dot]) * units::kRadToDeg);
  }
  return out;
}

// s with its novelty taken away.
rider::Scenario without(rider::Scenario s, const Novelty& n) {
  switch (n.what) {
    case Off::inputs:
      for (const int i : n.inputs) test::drop_input(s, i);
      break;
    case Off::last_action: {
      auto& ev = s.input_events;
      const auto it = std::max_element(ev.begin(), ev.end(), [&](const auto& a, const auto& b) {
        return (a.input != n.inputs[0]) || (b.input == n.inputs[0] && a.station < b.station);
      });
      BOOST_TEST_REQUIRE((it != ev.end() && it->input == n.inputs[0]), s.name << ": no action to take away");
      ev.erase(it);
      break;
    }
    case Off::patches: s.road.patches.clear(); break;
    case Off::road: s.road.friction = 1.0; break;
    case Off::rider_limit: s.rider.steer_torque_limit = rider::RiderOptions{}.steer_torque_limit; break;
    case Off::step: s.turn.entry_duration = 0.0; break;
    case Off::radius: s.turn.radius = n.value; break;
  }
  return s;
}
}  // namespace

BOOST_AUTO_TEST_CASE(the_table_lists_exactly_the_part) {
  test::check_part_list(test::table_names(kExpect), test::kEleventhSafe2, 18u);
  for (const auto& kv : kRollIns) BOOST_TEST(kExpect.count(kv.first) == 1u, kv.first);
  for (const auto& kv : kWeave) BOOST_TEST(kExpect.count(kv.first) == 1u, kv.first);
}

BOOST_AUTO_TEST_CASE(each_file_states_its_plant_truth_and_its_novelty_acts) {
  const test::SeenNumbers seen = test::seen_numbers(test::kEleventhSafe2);
  std::set<long> speeds;  // 360000 v0 of the part's runs so far
  int left = 0, slow = 0, weak = 0;
  for (const auto& [name, x] : kExpect) {
    const std::string text = test::part_run_text(test::Split::held_out, name);
    BOOST_TEST(text.find("# An eleventh fresh held-out run (docs/danger_history.md") != std::string::npos, name);
    const rider::Scenario s = test::load_part_run(test::Split::held_out, name);
    test::check_split(name, s, test::Split::held_out, "safe");
    BOOST_TEST_REQUIRE((s.type == io::ManoeuvreType::turn), name << ": every run of the part is a turn");
    // The part's numbers (the brief: speeds with five decimals, frictions other than 1 with seven, the last one 2), new
    // against every seen run, no two runs of the part at one speed.
    test::check_new_numbers(
        name, s, seen, speeds, [](double kph) { return test::last_decimal_is(kph, 5, 2); },
        [](double mu) { return test::last_decimal_is(mu, 7, 2); });
    test::check_part_frictions(name, s, 7, 2);
    test::check_run_time(name, s);
    BOOST_TEST(s.input_events.size() == x.actions, name);
    test::check_in_bands(name, s, x.bands, 1e-9);  // 1e-9: a band end is the file's own decimal
    if (name == "safe_roll_in_push_pull_67p25432kph") {
      const auto pushes = test::actions_on(s, iu::tau);
      BOOST_TEST_REQUIRE(pushes.size() == 2u);
      BOOST_TEST((pushes[1].value >= kPullLo && pushes[1].value <= kPullHi), name << ": the pull " << pushes[1].value);
    }
    const double kph = 3.6 * s.speed;
    if (kph < 25.0) ++slow;
    weak += s.rider.steer_torque_limit < rider::RiderOptions{}.steer_torque_limit ? 1 : 0;
    // "_right" turns right (direction -1, phi > 0: docs/scenario_file.md), else left.
    const bool right = test::named_right(name);
    left += s.turn.direction == 1 ? 1 : 0;
    BOOST_TEST(s.turn.direction == (right ? -1 : 1), name << ": the turn's direction");

    const test::Truth t = test::plant_truth(s);
    const test::TurnFigures r = test::turn_figures(t);
    // Safe to its end, no tyre past its peak, no wheel locked or turning backwards, leaning most to its name's side.
    test::check_safe_turn(name, s, t, r, right);
    test::check_wheels_forward_whole_run(name, t.rec);
    test::check_turn_windows(name, r, x.windows);

    // What acts: without the novelty the run is still safe and its figure moves clearly.
    const test::Truth t0 = test::plant_truth(without(s, x.without));
    const test::TurnFigures r0 = test::turn_figures(t0);
    const double moved = test::turn_figure(r0, x.fig) - test::turn_figure(r, x.fig);
    BOOST_TEST_MESSAGE(name << ": without its novelty the figure moves by " << moved);
    test::check_taken_away(name, "its novelty", t0, danger::EventClass::safe);
    BOOST_TEST((x.at_least > 0.0 ? moved >= x.at_least : moved <= x.at_least),
               name << ": without its novelty the figure moves by " << moved << ", not by " << x.at_least);

    // The high-speed turn-ins: a weave after the entry that decays, as the header states it (to its printed digit).
    if (const auto it = kWeave.find(name); it != kWeave.end()) {
      const std::vector<double> w = steer_rate_windows(t, s.turn.entry_time + s.turn.entry_duration, kWeaveWindow_s, 3);
      BOOST_TEST_MESSAGE(name << ": steer rate windows " << w[0] << ", " << w[1] << ", " << w[2] << " deg/s");
      BOOST_TEST(w[0] >= kWeavePresent_dps, name << ": no weave after the entry");
      for (int j = 0; j < 3; ++j) {
        BOOST_TEST(std::abs(w[j] - it->second[j]) <= 0.005 + 1e-9, name << ": steer rate window " << j << " " << w[j]);
        if (j > 0) BOOST_TEST(w[j] < w[j - 1], name << ": the weave does not decay at window " << j);
      }
    }

    // The hard roll-ins: the roll rate's peak as the header states it (to its printed digit), 60 deg/s or more.
    if (const auto it = kRollIns.find(name); it != kRollIns.end()) {
      const RollIn& w = it->second;
      const RollPeak p = roll_peak(t, s.vehicle.g), p0 = roll_peak(t0, s.vehicle.g);
      BOOST_TEST_MESSAGE(name << ": roll rate peak " << p.rate_dps << " deg/s at " << p.t << " s, lean " << p.lean_deg
                              << ", steady-turn lean " << p.steady_deg << "; without the novelty " << p0.rate_dps);
      BOOST_TEST(p.rate_dps >= kHardRollIn_dps, name);
      BOOST_TEST(std::abs(p.rate_dps - w.peak_dps) <= 0.05 + 1e-9, name << ": the roll rate's peak");  // printed to 0.1
      BOOST_TEST(std::abs(p.t - w.t_s) < 1e-6, name << ": its time");
      BOOST_TEST(std::abs(p.lean_deg - w.lean_deg) <= 0.005 + 1e-9, name << ": the lean there");        // to 0.01
      BOOST_TEST(std::abs(p.steady_deg - w.steady_deg) <= 0.005 + 1e-9, name << ": the steady-turn lean there");
      BOOST_TEST(p.lean_side_turn, name << ": the yaw rate at the peak turns to the lean's side");
      BOOST_TEST((p.lean_deg > p.steady_deg) == w.ahead, name << ": the lean ahead of the turn or short of it, as stated");
      BOOST_TEST(std::abs(p0.rate_dps - w.without_dps) <= 0.05 + 1e-9, name << ": the peak without the novelty");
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
  BOOST_TEST(left == 9, "9 of the 18 files turn left, 9 right");
  // The brief's slow tight turns and U-turns at 8..25 km/h: three (at most three of one mechanism); one weak rider.
  BOOST_TEST(slow == 3);
  BOOST_TEST(weak == 1);
}
