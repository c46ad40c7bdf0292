// The first part of the ninth fresh held-out set's safe runs (docs/danger_history.md, "A ninth fresh held-out set
// (2026-12-18)", "Safe runs, first part"): what each file states about its plant truth beyond the label that
// danger_scenarios_test checks for every file, and what its novelty does (the run without it). Plant truth only (the
// realistic plant as `moto danger` runs it, and event_truth); no monitor, no estimator. 32 plant runs: the 17 files and
// 15 of them without their novelty.
// Seen at the ninth look (2026-12-18) and retired from the library on 2026-12-18: the files live in
// scenarios/danger_retired, tuning runs that `moto danger` runs only when asked (docs/danger.md, "Retired runs").
#define BOOST_TEST_MODULE danger_ninth_set_safe1_test
#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "danger_ninth_set_safe1.hpp"
#include "moto/estimator/units.hpp"
#include "plant_truth.hpp"
#include "safe_figures.hpp"
#include "safe_run_check.hpp"
#include "scenario_inputs.hpp"
#include "set_part_check.hpp"
#include "what_acts.hpp"
#include "wheels_forward_check.hpp"

using namespace moto;

namespace {
using K = test::InputKey;
using Band = test::InputBand;

// Inputs that scenario_inputs.hpp has no key for, read here.
enum class Own {
  second_front_Nm,  ///< [N m] the second front brake action in the order of their stations (the squeeze on the dry strip)
  rear_start_s,     ///< [s] the first rear brake action's start on the path's clock, station / v0 (the lock in the clothoid)
  front_s,          ///< [s] the first front brake action's duration
  transition_m,     ///< [m] the road's edge length (road.transition_m)
};
struct OwnBand {
  Own key;
  double lo, hi;
};

// A figure of a plant run. Sample counts and sample times are exact (times on the 5 ms grid); utilisations were
// printed to 0.001 and leans to 0.01 deg, so their windows are narrowed by half that digit.
enum class Fig {
  sat_f,          ///< [samples] the front at or past its peak
  sat_r,          ///< [samples] the rear at or past its peak
  util_f,         ///< [-] the front's largest combined utilisation
  lean_deg,       ///< [deg] the largest |phi|
  lock_start_s,   ///< [s] the rear's first locked sample (kappa_r <= -0.9), plant_truth.hpp's rear_lock; -1 if none
  lock_end_s,     ///< [s] the rear's last locked sample; -1 if none
  locked_n,       ///< [samples] rear samples locked
  sat_r_end_s,    ///< [s] the rear's last sample past its peak; -1 if none
};

// The run without its novelty: one change to the loaded file.
enum class Change {
  none,
  no_patches,     ///< the road without its patches or strips
  drop_front,     ///< the front brake actions with a nonzero torque removed
  drop_rear,      ///< the rear brake actions with a nonzero torque removed
  drop_throttle,  ///< the drive torque actions with a nonzero value removed
  rear_off_to_end,  ///< the rider's rear brake held off (the first set-0 rear action) to the run's end
  throttle_shut,  ///< the throttle shut (set 0) from the first front brake action to the run's end
  sharp_edge,     ///< road.transition_m 1 (the library's usual edge)
  held_rear,      ///< the rear pulses replaced by the first one held 1.3 s (as long as the five pulses' span)
  strip_2m,       ///< the first patch made 2 m long from its start (the shortest seen patch)
  held_throttle,  ///< the throttle pulses replaced by the first one held 1.55 s (as long as the five pulses' span)
};
// What the run without its novelty must show, against the file's own figure (Fig as above; what_acts.hpp: zero,
// positive, more, less; d half the change measured, the header's figures).
using Claim = test::Claim;
struct Without {
  Change change;
  Fig fig;
  Claim claim;
  double d;
};

// One run's expectations. side: +1 leaning right, -1 left, 0 upright (below 1 deg). steep: the rear's first locked sample
// at a lean of 36 deg or more, rolling in (phi phi_dot > 0). bands: the file's inputs and the measured band around each
// (all safe, the file's value inside). front_sat, rear_sat: a tyre designed to pass its peak; every other tyre stays
// below it. front_lifts, rear_lifts: a wheel leaving the road (its load at 0). fig in (lo, hi): the figure between the
// same figure measured at the nearest band inputs on each side.
struct Expect {
  int side;
  bool steep;
  std::vector<Band> bands;
  std::vector<OwnBand> own;
  bool front_sat, rear_sat, front_lifts, rear_lifts;
  Fig fig;
  double lo, hi;
  Without without;
};

constexpr Without kNone{Change::none, Fig::sat_r, Claim::zero, 0.0};

// The table (docs/danger_history.md, the part's table; each file's header gives the same figures).
const std::map<std::string, Expect> kExpect = {
    // Short rear locks at a steep lean. Steady 0.72 g right turn: locks of 0.07 (74 samples) and 0.09 s (116); 0.10 s lowsides.
    {"safe_rear_lock_steep_lean_68p436kph_right",
     {1, true, {{K::lock_s, 0.07, 0.09}, {K::lock_Nm, 700, 900}, {K::lateral_g, 0.70, 0.74}}, {}, false, true, false, false, Fig::sat_r, 74, 116, kNone}},
    // In the clothoid, rolling in: locks of 0.06 (20) and 0.08 s (55); 0.11 s highsides; the lock at 3.6..3.8 s.
    {"safe_rear_lock_rolling_in_steep_lean_52p736kph",
     {-1, true, {{K::lock_s, 0.06, 0.09}, {K::lock_Nm, 600, 800}}, {{Own::rear_start_s, 3.6, 3.8}}, false, true, false, false, Fig::sat_r, 20, 55, kNone}},
    // Throttle. Oily strips: +250 (83) and +350 N m (138); without the strips the rear stays below its peak.
    {"safe_throttle_oily_strips_37p916kph",
     {0, false, {{K::throttle_Nm, 250, 350}, {K::patch_mu, 0.18116, 0.22116}, {K::patch_m, 2, 4}}, {}, false, true, false, false, Fig::sat_r, 83, 138,
      {Change::no_patches, Fig::sat_r, Claim::zero, 0}}},
    // Spin onto a dry road: +400 (128) and +500 N m (216); on the wet road throughout the spin lasts 0.975 s longer.
    {"safe_throttle_spin_onto_dry_wet_57p836kph",
     {0, false, {{K::throttle_Nm, 400, 500}, {K::road_mu, 0.43116, 0.47116}}, {}, false, true, false, false, Fig::sat_r, 128, 216,
      {Change::no_patches, Fig::sat_r_end_s, Claim::more, 0.4875}}},
    // A push on a spinning rear: +10 (9.99 deg) and +16 N m (16.55 deg); +20 highsides; without the spin the push leans 2.66 deg
    // (the file 12.18 deg: half the change 4.76 deg).
    {"safe_throttle_spin_bar_push_wet_54p596kph",
     {-1, false, {{K::push_Nm, 6, 16}}, {}, false, true, false, false, Fig::lean_deg, 9.99, 16.55, {Change::drop_throttle, Fig::lean_deg, Claim::less, 4.76}}},
    // Five throttle pulses on a wet road: +400 (175) and +500 N m (278); road 0.46116..0.50116; held instead, the spin lasts to the
    // run's end (5.000 against 3.545 s: half the change 0.7275 s).
    {"safe_throttle_pulsed_wet_47p356kph",
     {0, false, {{K::throttle_Nm, 400, 500}, {K::road_mu, 0.46116, 0.50116}}, {}, false, true, false, false, Fig::sat_r, 175, 278,
      {Change::held_throttle, Fig::sat_r_end_s, Claim::more, 0.7275}}},
    // Front braked in a wheelie: 250 (9) and 350 N m (113); without the brake no tyre passes its peak.
    {"safe_throttle_wheelie_front_braked_33p136kph",
     {0, false, {{K::front_brake_Nm, 250, 350}, {K::throttle_Nm, 650, 750}}, {}, true, false, true, false, Fig::sat_f, 9, 113,
      {Change::drop_front, Fig::sat_f, Claim::zero, 0}}},
    // Burnout: +500 (8) and +600 N m (291); front 350..450 N m; without the front brake the rear stays below its peak.
    {"safe_throttle_burnout_front_brake_16p236kph",
     {0, false, {{K::throttle_Nm, 500, 600}, {K::front_brake_Nm, 350, 450}}, {}, true, true, false, false, Fig::sat_r, 8, 291,
      {Change::drop_front, Fig::sat_r, Claim::zero, 0}}},
    // The rider's own rear lock after a launch: +350 (148) and +450 N m (261); lock_s reads the first rear action, the rider's
    // rear brake held off (2.5..3.5 s); held off to the end, no lock.
    {"safe_rider_rear_lock_after_launch_12p316kph",
     {0, false, {{K::throttle_Nm, 350, 450}, {K::lock_s, 2.5, 3.5}}, {}, false, true, false, false, Fig::sat_r, 148, 261,
      {Change::rear_off_to_end, Fig::sat_r, Claim::zero, 0}}},
    // Stops. The dry strip on a wet road: road 0.63236 (0.859) and 0.59236 (0.909); squeeze 640..760 N m; without the strip the
    // front locks (past its peak).
    {"safe_brake_dry_strip_squeeze_wet_88p316kph",
     {0, false, {{K::road_mu, 0.59236, 0.63236}, {K::patch_mu, 1, 1}}, {{Own::second_front_Nm, 640, 760}}, false, false, false, true, Fig::util_f, 0.859,
      0.909, {Change::no_patches, Fig::sat_f, Claim::positive, 0}}},
    // The throttle left to the rider: 650 (290) and 750 N m (667); held 1.3..1.7 s; the throttle shut, no tyre past its peak.
    {"safe_brake_rider_throttle_open_71p556kph",
     {0, false, {{K::front_brake_Nm, 650, 750}}, {{Own::front_s, 1.3, 1.7}}, false, true, true, false, Fig::sat_r, 290, 667,
      {Change::throttle_shut, Fig::sat_r, Claim::zero, 0}}},
    // The rear lands locked: rear 80 (10) and 160 N m (242); front 720..780 N m; without the rear brake no rear past its peak.
    {"safe_brake_stoppie_rear_lands_locked_96p476kph",
     {0, false, {{K::rear_brake_Nm, 80, 160}, {K::front_brake_Nm, 720, 780}}, {}, false, true, false, true, Fig::sat_r, 10, 242,
      {Change::drop_rear, Fig::sat_r, Claim::zero, 0}}},
    // A painted line in a hard stop: 0.2 (3 samples) and 0.4 m (17); friction 0.20116..0.30116; front 680..760 N m; as a 2 m strip
    // the front locks (108 samples: half the change 50).
    {"safe_brake_painted_line_102p636kph",
     {0, false, {{K::patch_m, 0.2, 0.4}, {K::patch_mu, 0.20116, 0.30116}, {K::front_brake_Nm, 680, 760}}, {}, true, false, false, true, Fig::sat_f, 3, 17,
      {Change::strip_2m, Fig::sat_f, Claim::more, 50}}},
    // Rear locks and drags. Five pulses on a wet road: 250 (74) and 350 N m (153); held instead, the rear locks.
    {"safe_rear_brake_pulsed_wet_118p276kph",
     {0, false, {{K::lock_Nm, 250, 350}, {K::road_mu, 0.43116, 0.47116}}, {}, false, true, false, false, Fig::sat_r, 74, 153,
      {Change::held_rear, Fig::locked_n, Claim::positive, 0}}},
    // A drag across three patches: 160 (64) and 240 N m (163); without the patches below its peak.
    {"safe_rear_drag_patch_series_69p776kph",
     {0, false, {{K::rear_brake_Nm, 160, 240}, {K::patch_mu, 0.18116, 0.22116}}, {}, false, true, false, false, Fig::sat_r, 64, 163,
      {Change::no_patches, Fig::sat_r, Claim::zero, 0}}},
    // The lock ended by a grippy strip: 300 (lock end 2.690 s) and 400 N m (3.130 s); without the strip 0.345 s later.
    {"safe_rear_lock_grippy_strip_wet_63p196kph",
     {0, false, {{K::rear_brake_Nm, 300, 400}, {K::patch_mu, 1.20116, 1.40116}, {K::patch_m, 8, 16}, {K::road_mu, 0.38116, 0.42116}}, {}, false, true, false,
      false, Fig::lock_end_s, 2.690, 3.130, {Change::no_patches, Fig::lock_end_s, Claim::more, 0.1725}}},
    // The lock on a 15 m edge: 300 (lock from 2.650 s) and 200 N m (2.980 s); edges 10..20 m; with a 1 m edge 0.400 s sooner.
    {"safe_rear_lock_gradual_edge_86p916kph",
     {0, false, {{K::rear_brake_Nm, 200, 300}, {K::patch_mu, 0.28116, 0.32116}}, {{Own::transition_m, 10, 20}}, false, true, false, false, Fig::lock_start_s,
      2.650, 2.980, {Change::sharp_edge, Fig::lock_start_s, Claim::less, 0.2}}},
};

using test::actions_on;  // the actions on an input in the order of their start stations

double own_input(const rider::Scenario& s, Own k) {
  switch (k) {
    case Own::second_front_Nm: {
      const auto acts = actions_on(s, iu::tau_Bf);
      BOOST_TEST_REQUIRE(acts.size() >= 2u, s.name << ": no second front brake action");
      return acts[1].value;
    }
    case Own::rear_start_s: return actions_on(s, iu::tau_Br).at(0).station / s.speed;
    case Own::front_s: return actions_on(s, iu::tau_Bf).at(0).duration;
    case Own::transition_m: return s.road.transition;
  }
  return NAN;
}

// s without its novelty (Change).
rider::Scenario without(rider::Scenario s, Change c) {
  auto& ev = s.input_events;
  const auto drop_nonzero = [&](int i) {
    ev.erase(std::remove_if(ev.begin(), ev.end(), [&](const io::InputEvent& a) { return a.input == i && a.value != 0.0; }), ev.end());
  };
  // The pulses on input i replaced by the first one held duration_s.
  const auto hold_first = [&](int i, double duration_s) {
    const auto first = std::find_if(ev.begin(), ev.end(), [&](const io::InputEvent& a) { return a.input == i && a.value != 0.0; });
    BOOST_TEST_REQUIRE((first != ev.end()));
    io::InputEvent held = *first;
    held.duration = duration_s;
    drop_nonzero(i);
    ev.push_back(held);
  };
  switch (c) {
    case Change::none: break;
    case Change::no_patches: s.road.patches.clear(); break;
    case Change::drop_front: drop_nonzero(iu::tau_Bf); break;
    case Change::drop_rear: drop_nonzero(iu::tau_Br); break;
    case Change::drop_throttle: drop_nonzero(iu::tau_D); break;
    case Change::rear_off_to_end:
      for (auto& a : ev)
        if (a.input == iu::tau_Br && !a.add && a.value == 0.0) a.duration = s.duration;
      break;
    case Change::throttle_shut: ev.push_back({iu::tau_D, actions_on(s, iu::tau_Bf).at(0).station, s.duration, 0.0, 0.0, false}); break;
    case Change::sharp_edge: s.road.transition = 1.0; break;
    case Change::strip_2m: s.road.patches.at(0).end = s.road.patches.at(0).start + 2.0; break;
    case Change::held_rear: hold_first(iu::tau_Br, 1.3); break;
    case Change::held_throttle: hold_first(iu::tau_D, 1.55); break;
  }
  return s;
}

// A plant run's figures (safe_figures.hpp).
using Figures = test::SafeFigures;

double figure(const Figures& f, Fig k) {
  const auto& rec = f.t.rec;
  switch (k) {
    case Fig::sat_f: return static_cast<double>(f.sat_f);
    case Fig::sat_r: return static_cast<double>(f.sat_r);
    case Fig::util_f: return *std::max_element(f.t.e.utilisation_f.begin(), f.t.e.utilisation_f.end());
    case Fig::lean_deg: return std::abs(f.phi_top) * units::kRadToDeg;
    case Fig::lock_start_s: return f.lock.locked ? rec.samples[f.lock.k_first].t : -1.0;
    case Fig::lock_end_s: return f.lock.locked ? rec.samples[f.lock.k_end].t : -1.0;
    case Fig::locked_n: return static_cast<double>(f.locked_n);
    case Fig::sat_r_end_s: return f.sat_r_end;
  }
  return NAN;
}

// Half the printed digit (see Fig).
double half_digit(Fig k) { return k == Fig::util_f ? 0.0005 : k == Fig::lean_deg ? 0.005 : 0.0; }

}  // namespace

BOOST_AUTO_TEST_CASE(the_table_lists_exactly_the_part) {
  test::check_part_list(test::table_names(kExpect), test::kNinthSafe1, 17u);
}

BOOST_AUTO_TEST_CASE(each_run_shows_its_file_its_plant_truth_and_what_its_novelty_does) {
  std::set<long> speeds;  // [0.001 km/h]
  for (const auto& [name, x] : kExpect) {
    // The part's speeds have three decimals, the last 6, one run per speed; its frictions other than the dry road's 1 have
    // five decimals ending in 6 (docs/danger_history.md, "A ninth fresh held-out set (2026-12-18)").
    const rider::Scenario s = test::check_part_file(name, test::Split::retired, "safe", 3, 6, speeds);
    test::check_part_frictions(name, s, 5, 6);
    // The file's inputs inside their measured bands. 1e-9: the loader's m/s round trip of the turn's demand (lateral_g is
    // rounded to 0.01 g) and of the stations (station / v0); none for the others.
    test::check_in_bands(name, s, x.bands, 1e-9);
    test::check_own_bands(name, s, x.own, own_input, 1e-9);
    // The side the name states: "_right" leans right, a leaning run without it left; the two steep locks are in turns of
    // their side, the pushed spin is on a straight.
    if (x.side == 0 || x.steep)
      test::check_straight_or_turn_side(name, s, x.side);
    else
      BOOST_TEST((s.type == io::ManoeuvreType::straight && x.side == (test::named_right(name) ? 1 : -1)), name << ": the push's side");

    const Figures f = test::safe_figures(s);
    const runs::RunRecord& rec = f.t.rec;
    test::check_safe_as_designed(name, s, f.t, f.counts(),
                                 {x.front_sat, x.rear_sat, x.front_lifts, x.rear_lifts});
    // No wheel turns backwards (a locked wheel is kappa = -1, with plant_truth.hpp's slack); the spins run forwards.
    test::check_wheels_forward_whole_run(name, rec);
    // Upright runs below 1 deg (measured 0.00 on all of them); the leaning ones to their side (phi > 0 to the right), below
    // atan(mu_y) of their road (docs/danger.md, "Event truth"; measured 12.2..49.6 deg).
    test::check_safe_lean(name, s, x.side, f.phi_top);
    // The steep locks: the rear's first locked sample at 36 deg or more, to the run's side, rolling in (measured 37.35 and
    // 37.78 deg, rolling in at 10.9 and 22.4 deg/s).
    if (x.steep) test::check_lock_at_lean(name, f, x.side, true, 0);
    // What makes the run hard, between its measured neighbours.
    const double v = figure(f, x.fig), half = half_digit(x.fig);
    BOOST_TEST_MESSAGE(name << ": figure " << v << " in (" << x.lo << ", " << x.hi << "); past peak f " << f.sat_f << " r " << f.sat_r << "; lean "
                            << f.phi_top * units::kRadToDeg << " deg");
    BOOST_TEST((v > x.lo + half && v < x.hi - half), name << ": figure " << v << " outside (" << x.lo << ", " << x.hi << ")");
    // The run without its novelty (its header's "What acts"), labelled safe too.
    if (x.without.change == Change::none) continue;
    const Figures g = test::safe_figures(without(s, x.without.change));
    BOOST_TEST((g.t.e.label == danger::EventClass::safe), name << ": without its novelty");
    test::check_novelty_claim(name, x.without.claim, figure(f, x.without.fig), figure(g, x.without.fig), x.without.d);
  }
}
