// The first part of the eleventh fresh held-out set's safe runs (docs/danger_history.md, "An eleventh fresh held-out set
// (2026-12-18)", "Safe runs, first part"): what each file states about its plant truth beyond the label that
// danger_scenarios_test checks for every file, and what its novelty does (the run without it). Plant truth only (the
// realistic plant as `moto danger` runs it, and event_truth); no monitor, no estimator. 40 plant runs: the 20 files and
// each of them without its novelty (13 frozen with the part, 7 added after its read-only review).
#define BOOST_TEST_MODULE danger_eleventh_set_safe1_test
#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <map>
#include <string>
#include <vector>

#include "danger_eleventh_set_safe1.hpp"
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

// Inputs scenario_inputs.hpp has no key for, read here.
enum class Own {
  front_ramp_s,     ///< [s] the first front brake action's ramp (the squeeze's rise time)
  transition_m,     ///< [m] the road's edge length (road.transition_m)
  speed_bandwidth,  ///< [rad/s] the rider's speed loop crossover (`[rider]` speed_bandwidth)
  throttle_s,       ///< [s] the first added drive action's duration
  drive_ramp_s,     ///< [s] the first added drive action's ramp (an engine brake's rise time)
  drive_limit_Nm,   ///< [N m] the rider's drive torque limit (`[rider]` drive_torque_limit)
  brake_limit_Nm,   ///< [N m] the rider's rear brake limit (`[rider]` brake_torque_limit)
};
struct OwnBand {
  Own key;
  double lo, hi;
};

// A figure of a plant run. Sample counts and times are exact (times on the 5 ms grid); loads, utilisations, leans and
// the lean's lead were printed to 1 N, 0.001 and 0.01 deg.
enum class Fig {
  sat_f,             ///< [samples] the front at or past its peak
  sat_r,             ///< [samples] the rear at or past its peak
  sat_f_end_s,       ///< [s] the front's last sample past its peak; -1 if none
  sat_r_end_s,       ///< [s] the rear's last sample past its peak; -1 if none
  locked_n,          ///< [samples] rear samples locked (kappa_r <= -0.9, plant_truth.hpp's rear_lock)
  front_lifted,      ///< [samples] the front's load at 0
  rear_lifted,       ///< [samples] the rear's load at 0
  front_load_min_N,  ///< [N] the front's least normal load
  rear_load_min_N,   ///< [N] the rear's least normal load
  util_f_max,        ///< [-] the front's largest combined utilisation (event_truth)
  util_r_max,        ///< [-] the rear's largest combined utilisation (event_truth)
  end_lean_deg,      ///< [deg] |phi| at the run's last sample
  lead_deg,          ///< [deg] |phi| - atan(|V r| / g) at the rear's first locked sample: > 0 the lean ahead of the turn
};

// The run without its novelty: one change to the loaded file.
enum class Change {
  front_step,          ///< the first front brake action's ramp 0.2 s (the seen stops' squeeze), not the file's slow one
  no_added_throttle,   ///< the added drive torque actions removed
  no_patches,          ///< the road without its patches (lines, strips, patch)
  first_patch_only,    ///< the road with its first patch only (one strip of a series)
  sharp_edge,          ///< road.transition_m 1 (the library's usual edge)
  default_rider,       ///< the `[rider]` keys the part sets at their defaults (bar torque limit 100 N m, speed bandwidth 1 rad/s,
                       ///< drive torque limit 500 N m, brake torque limit 1000 N m)
  no_front,            ///< the front brake actions removed
  no_engine_brake,     ///< the added negative drive (engine brake) actions removed
  engine_brake_step,   ///< the added negative drive (engine brake) actions stepped in (ramp 0), not ramped
  throttle_held,       ///< the first added drive action lasting 2.3 s (to the patch's end station), not the file's
  seen_torque,         ///< the first added drive action at +400 N m, the nearest seen launch's
  dry_road,            ///< road.friction 1
};
// What the run without its novelty shows against the file's own figure (what_acts.hpp: zero, more, less; d half the
// change measured, the headers' figures); label: a lowside caused by the tyre `tyre` (0 front, 1 rear), no figure.
using Claim = test::Claim;
struct Without {
  Change change;
  Fig fig;
  Claim claim;
  double d;
  int tyre = 1;  ///< the lowside's cause tyre for Claim::label
};

// The rear's first locked sample: no lock asked for at a lean (none), at 36 deg of lean or more rolling in with the lean
// ahead of the steady-turn lean atan(V r / g) (steep_ahead) or short of it (steep_short), or in a mild lean of 10..30 deg
// either way of rolling (mild_ahead, mild_short).
enum class Lock { none, steep_ahead, steep_short, mild_ahead, mild_short };

// One run's expectations. side: +1 leaning right, -1 left, 0 upright (below 1 deg). bands: the file's inputs and the band
// measured around each (all safe, the file's value inside). sat_f, sat_r: a tyre designed to pass its peak; every other
// tyre stays below it. lifts_f, lifts_r: a wheel leaving the road. locks_f, locks_r: a wheel locked (kappa <= -0.9).
// fig in (lo, hi): the figure between the same figure measured at the nearest band inputs on each side.
struct Expect {
  int side;
  Lock lock;
  std::vector<Band> bands;
  std::vector<OwnBand> own;
  bool sat_f, sat_r, lifts_f, lifts_r, locks_f, locks_r;
  Fig fig;
  double lo, hi;
  Without without;
};

// The table (docs/danger_history.md, "An eleventh fresh held-out set (2026-12-18)", "Safe runs, first part", the part's
// table; each file's header gives the same figures).
const std::map<std::string, Expect> kExpect = {
    // Hard straight braking. A front squeezed on over 1.2 s on a wet road: 545 (utilisation 0.964) and 585 N m (past its
    // peak, locked); squeezed over 0.2 s the front passes its peak 40 samples.
    {"safe_brake_front_slow_squeeze_wet_93p41276kph",
     {0, Lock::none, {{K::front_brake_Nm, 545, 585}, {K::wet_road_mu, 0.6300006, 0.6700006}}, {{Own::front_ramp_s, 1.0, 1.4}}, false, false, false,
      false, false, false, Fig::util_f_max, 0.964, 1.0, {Change::front_step, Fig::sat_f, Claim::more, 20}}},
    // Squeezed over 1 s on the dry road to the rear's lift: 780 (rear load 82 N) and 820 N m (lifted 4 samples); over 0.2 s
    // the rear lifts 208 samples.
    {"safe_brake_front_slow_squeeze_to_lift_limit_110p27856kph",
     {0, Lock::none, {{K::front_brake_Nm, 780, 820}}, {{Own::front_ramp_s, 0.8, 1.2}}, false, false, false, false, false, false, Fig::rear_load_min_N,
      0, 82, {Change::front_step, Fig::rear_lifted, Claim::more, 104}}},
    // Added after the review. Squeezed over 1.2 s in a steady 0.30 g right turn to the rear's lift: 860 (the rear's least
    // load 49 N) and 820 N m (82 N); stepped on over 0.2 s the front slides out (a lowside, front).
    {"safe_brake_front_slow_squeeze_turn_to_lift_limit_80p31406kph_right",
     {1, Lock::none, {{K::front_brake_Nm, 820, 860}, {K::lateral_g, 0.28, 0.32}}, {{Own::front_ramp_s, 1.0, 1.4}}, false, false, false, false, false,
      false, Fig::rear_load_min_N, 49, 82, {Change::front_step, Fig::sat_f, Claim::label, 0, 0}}},
    // A rear brake held turning by an added throttle on a wet road: 475 (no tyre past its peak) and 525 N m (172 samples);
    // without the throttle the rear locks 220 samples.
    {"safe_brake_rear_held_by_throttle_wet_71p53216kph",
     {0, Lock::none, {{K::rear_brake_Nm, 475, 525}, {K::throttle_added_Nm, 125, 175}, {K::wet_road_mu, 0.5300006, 0.5700006}}, {}, false, true, false,
      false, false, false, Fig::sat_r, 0, 172, {Change::no_added_throttle, Fig::locked_n, Claim::more, 110}}},
    // Both brakes across three 0.6 m tar strips: front 525 (23 samples past its peak) and 575 N m (29); with the first strip
    // only the front passes its peak 9 samples (the series acts on the front).
    {"safe_brake_both_three_tar_strips_82p64916kph",
     {0, Lock::none, {{K::front_brake_Nm, 525, 575}, {K::rear_brake_Nm, 125, 175}, {K::patch_mu, 0.2800006, 0.3200006}}, {}, true, true, false, false,
      false, false, Fig::sat_f, 23, 29, {Change::first_patch_only, Fig::sat_f, Claim::less, 8}}},
    // Both brakes on a wet road that dries over 10 m: edges 8 (the front's last sample past its peak 3.000 s) and 12 m
    // (3.140 s); with a 1 m edge 0.285 s sooner.
    {"safe_brake_both_wet_drying_gradual_edge_87p91536kph",
     {0, Lock::none, {{K::front_brake_Nm, 575, 625}, {K::road_mu, 0.5600006, 0.6000006}}, {{Own::transition_m, 8, 12}}, true, false, false, false, true,
      false, Fig::sat_f_end_s, 3.000, 3.140, {Change::sharp_edge, Fig::sat_f_end_s, Claim::less, 0.14}}},
    // Added after the review. A rear brake past its peak on a wet road that dries over 10 m: edges 8 (the rear's last sample
    // past its peak 2.525 s) and 12 m (2.670 s); with a 1 m edge 2.340 s, 0.25 s sooner.
    {"safe_rear_brake_wet_drying_gradual_edge_80p62106kph",
     {0, Lock::none, {{K::rear_brake_Nm, 230, 250}, {K::road_mu, 0.4836726, 0.5236726}}, {{Own::transition_m, 8, 12}}, false, true, false, false, false,
      false, Fig::sat_r_end_s, 2.525, 2.670, {Change::sharp_edge, Fig::sat_r_end_s, Claim::less, 0.125}}},
    // A weak rider's lock in a mild lean (21.78 deg, short of the steady-turn lean): bar torque limits 6 (the lean at the
    // end 22.79 deg) and 5 N m (28.93); the default rider ends at 19.20 deg.
    {"safe_rider_weak_rear_lock_mild_lean_64p93116kph",
     {-1, Lock::mild_short, {{K::lock_s, 0.13, 0.17}, {K::lock_Nm, 550, 650}, {K::rider_steer_limit_Nm, 5.0, 6.0}}, {}, false, true, false, false,
      false, true, Fig::end_lean_deg, 22.79, 28.93, {Change::default_rider, Fig::end_lean_deg, Claim::less, 3.3}}},
    // A lock in a mild lean (17.08 deg) with the front dragged: front 160 (lead 10.58 deg) and 140 N m (9.74); without the
    // front the lead is 1.69 deg.
    {"safe_rear_lock_mild_lean_front_drag_77p10836kph_right",
     {1, Lock::mild_ahead, {{K::lock_s, 0.13, 0.17}, {K::lock_Nm, 650, 750}, {K::front_brake_Nm, 140, 160}}, {}, false, true, false, false, false, true,
      Fig::lead_deg, 9.74, 10.58, {Change::no_front, Fig::lead_deg, Claim::less, 4.2}}},
    // Steep locks. With the front dragged (39.97 deg, 4.93 ahead): locks 0.07 (60 past the rear's peak) and 0.09 s (107);
    // 0.10 s lowsides; without the front drag the lock lowsides.
    {"safe_rear_lock_steep_front_drag_65p38276kph_right",
     {1, Lock::steep_ahead, {{K::lock_s, 0.07, 0.09}, {K::lock_Nm, 650, 750}, {K::front_brake_Nm, 70, 90}}, {}, false, true, false, false, false, true,
      Fig::sat_r, 60, 107, {Change::no_front, Fig::sat_r, Claim::label, 0}}},
    // After an engine-brake pulse (40.99 deg, 4.32 short): locks 0.09 (66) and 0.11 s (92); 0.12 s lowsides; without the
    // engine brake the lock lowsides.
    {"safe_rear_lock_steep_after_engine_brake_67p04536kph",
     {-1, Lock::steep_short, {{K::lock_s, 0.09, 0.11}, {K::lock_Nm, 650, 750}, {K::throttle_added_Nm, -220, -180}}, {}, false, true, false, false,
      false, true, Fig::sat_r, 66, 92, {Change::no_engine_brake, Fig::sat_r, Claim::label, 0}}},
    // Throttle spins. The rider's own throttle after a stop on a wet road, speed loop 2 rad/s: front 280 (362 samples past
    // the rear's peak) and 320 N m (417); the default loop, 19.
    {"safe_rider_own_throttle_spin_after_braking_wet_61p72936kph",
     {0, Lock::none, {{K::front_brake_Nm, 280, 320}, {K::wet_road_mu, 0.5800006, 0.6200006}}, {{Own::speed_bandwidth, 1.8, 2.2}}, false, true, false,
      false, false, false, Fig::sat_r, 362, 417, {Change::default_rider, Fig::sat_r, Claim::less, 185}}},
    // Added after the review. The rider's own throttle after a trail brake in a wet 0.20 g left turn, capped at 400 N m: caps
    // 380 (9 samples past the rear's peak) and 420 N m (17); with the default 500 N m a lowside (rear).
    {"safe_rider_capped_throttle_after_trail_brake_wet_75p18306kph",
     {-1, Lock::none, {{K::front_brake_Nm, 410, 450}, {K::wet_road_mu, 0.5812846, 0.6212846}}, {{Own::drive_limit_Nm, 380, 420}}, false, true, false,
      false, false, false, Fig::sat_r, 9, 17, {Change::default_rider, Fig::sat_r, Claim::label, 0}}},
    // Added after the review. The same with a slow speed loop (0.5 rad/s) in a wet 0.20 g right turn: 0.45 (7) and 0.55 rad/s
    // (23); with the default 1 rad/s a lowside (rear).
    {"safe_rider_slow_speed_loop_after_trail_brake_wet_68p73506kph_right",
     {1, Lock::none, {{K::front_brake_Nm, 410, 450}, {K::wet_road_mu, 0.5928546, 0.6328546}}, {{Own::speed_bandwidth, 0.45, 0.55}}, false, true, false,
      false, false, false, Fig::sat_r, 7, 23, {Change::default_rider, Fig::sat_r, Claim::label, 0}}},
    // Added after the review. The rider's own rear brake after a throttle burst in a wet 0.12 g right turn, capped at 250 N m:
    // caps 240 (the rear's utilisation 0.978) and 260 N m (1.025); with the default 1000 N m a lowside (rear).
    {"safe_rider_capped_rear_brake_after_throttle_wet_50p24806kph_right",
     {1, Lock::none, {{K::throttle_added_Nm, 380, 420}, {K::wet_road_mu, 0.5847236, 0.6247236}}, {{Own::brake_limit_Nm, 230, 270}}, false, false, false,
      false, false, false, Fig::util_r_max, 0.978, 1.025, {Change::default_rider, Fig::sat_r, Claim::label, 0}}},
    // Hard launches without a wheelie. Dry: +640 (front load 100 N) and +680 N m (lifted 6 samples); at the seen launch's
    // +400, 844 N.
    {"safe_launch_hard_no_wheelie_19p63416kph",
     {0, Lock::none, {{K::throttle_added_Nm, 640, 680}}, {{Own::throttle_s, 0.8, 1.2}}, false, false, false, false, false, false, Fig::front_load_min_N,
      0, 100, {Change::seen_torque, Fig::front_load_min_N, Claim::more, 409}}},
    // Across a damp patch: +625 (264 samples past the rear's peak) and +675 N m (281); without the patch no tyre past its
    // peak.
    {"safe_launch_hard_spin_patch_24p16836kph",
     {0, Lock::none, {{K::throttle_added_Nm, 625, 675}, {K::patch_mu, 0.4800006, 0.5200006}}, {}, false, true, false, false, false, false, Fig::sat_r,
      264, 281, {Change::no_patches, Fig::sat_r, Claim::zero, 0}}},
    // Added after the review. The same after a dry launch, capped at 350 N m: caps 330 (19 samples past the rear's peak) and
    // 370 N m (234, locked); with the default 1000 N m the rider's brake locks the rear 287 samples.
    {"safe_rider_capped_rear_brake_after_launch_17p35206kph",
     {0, Lock::none, {{K::throttle_added_Nm, 600, 640}}, {{Own::brake_limit_Nm, 330, 370}}, false, true, false, false, false, false, Fig::sat_r, 19, 234,
      {Change::default_rider, Fig::locked_n, Claim::more, 143}}},
    // Engine braking on a wet road. Upright: -340 (92) and -360 N m (106); on the dry road no tyre past its peak.
    {"safe_engine_brake_upright_wet_76p84596kph",
     {0, Lock::none, {{K::throttle_added_Nm, -360, -340}, {K::wet_road_mu, 0.5400006, 0.5600006}}, {}, false, true, false, false, false, false,
      Fig::sat_r, 92, 106, {Change::dry_road, Fig::sat_r, Claim::zero, 0}}},
    // Added after the review. Ramped in over 1 s in a wet 0.30 g left turn: -480 (the rear's utilisation 0.948) and -520 N m
    // (0.980); stepped in, a lowside (rear).
    {"safe_engine_brake_ramped_mild_lean_wet_70p52706kph",
     {-1, Lock::none, {{K::throttle_added_Nm, -520, -480}, {K::wet_road_mu, 0.6831436, 0.7231436}}, {{Own::drive_ramp_s, 0.9, 1.1}}, false, false, false,
      false, false, false, Fig::util_r_max, 0.948, 0.980, {Change::engine_brake_step, Fig::sat_r, Claim::label, 0}}},
};

double own_input(const rider::Scenario& s, Own k) {
  switch (k) {
    case Own::front_ramp_s: return test::actions_on(s, iu::tau_Bf).at(0).ramp;
    case Own::transition_m: return s.road.transition;
    case Own::speed_bandwidth: return s.rider.speed_bandwidth;
    case Own::throttle_s:
    case Own::drive_ramp_s: {
      for (const auto& a : test::actions_on(s, iu::tau_D))
        if (a.add && a.value != 0.0) return k == Own::throttle_s ? a.duration : a.ramp;
      return std::nan("");
    }
    case Own::drive_limit_Nm: return s.rider.drive_torque_limit;
    case Own::brake_limit_Nm: return s.rider.brake_torque_limit;
  }
  return std::nan("");
}

// The first added drive action with a nonzero value (by station), for the changes that move it.
io::InputEvent& first_added_throttle(rider::Scenario& s) {
  auto& ev = s.input_events;
  io::InputEvent* first = nullptr;
  for (auto& a : ev)
    if (a.input == iu::tau_D && a.add && a.value != 0.0 && (!first || a.station < first->station)) first = &a;
  BOOST_TEST_REQUIRE(first != nullptr);
  return *first;
}

// s without its novelty (Change).
rider::Scenario without(rider::Scenario s, Change c) {
  auto& ev = s.input_events;
  const auto erase_if = [&](auto pred) { ev.erase(std::remove_if(ev.begin(), ev.end(), pred), ev.end()); };
  switch (c) {
    case Change::front_step:
      for (auto& a : ev)
        if (a.input == iu::tau_Bf) {
          a.ramp = 0.2;
          break;
        }
      break;
    case Change::no_added_throttle: erase_if([](const io::InputEvent& a) { return a.input == iu::tau_D && a.add; }); break;
    case Change::no_patches: s.road.patches.clear(); break;
    case Change::first_patch_only: s.road.patches.resize(1); break;
    case Change::sharp_edge: s.road.transition = 1.0; break;
    case Change::default_rider: {
      const rider::RiderOptions defaults;
      s.rider.steer_torque_limit = defaults.steer_torque_limit;
      s.rider.speed_bandwidth = defaults.speed_bandwidth;
      s.rider.drive_torque_limit = defaults.drive_torque_limit;
      s.rider.brake_torque_limit = defaults.brake_torque_limit;
      break;
    }
    case Change::no_front: test::drop_input(s, iu::tau_Bf); break;
    case Change::no_engine_brake: erase_if([](const io::InputEvent& a) { return a.input == iu::tau_D && a.add && a.value < 0.0; }); break;
    case Change::engine_brake_step:
      for (auto& a : ev)
        if (a.input == iu::tau_D && a.add && a.value < 0.0) a.ramp = 0.0;
      break;
    case Change::throttle_held: first_added_throttle(s).duration = 2.3; break;
    case Change::seen_torque: first_added_throttle(s).value = 400.0; break;
    case Change::dry_road: s.road.friction = 1.0; break;
  }
  return s;
}

// A plant run's figures (safe_figures.hpp).
using Figures = test::SafeFigures;

double figure(const Figures& f, Fig k) {
  switch (k) {
    case Fig::sat_f: return static_cast<double>(f.sat_f);
    case Fig::sat_r: return static_cast<double>(f.sat_r);
    case Fig::sat_f_end_s: return f.sat_f_end;
    case Fig::sat_r_end_s: return f.sat_r_end;
    case Fig::locked_n: return static_cast<double>(f.locked_n);
    case Fig::front_lifted: return static_cast<double>(f.front_lifted);
    case Fig::rear_lifted: return static_cast<double>(f.rear_lifted);
    case Fig::front_load_min_N: return f.fz_f_min;
    case Fig::rear_load_min_N: return f.fz_r_min;
    case Fig::util_f_max: return f.u_f_max;
    case Fig::util_r_max: return f.u_r_max;
    case Fig::end_lean_deg: return std::abs(f.t.rec.samples.back().Z[ix::phi]) * units::kRadToDeg;
    case Fig::lead_deg: return f.lead * units::kRadToDeg;
  }
  return std::nan("");
}

}  // namespace

BOOST_AUTO_TEST_CASE(the_table_is_the_part_and_its_numbers_are_new) {
  test::check_part_list(test::table_names(kExpect), test::kEleventhSafe1, 20u);
  // Every speed of the part has five decimals ending in 6 and every friction other than 1 seven ending in 6
  // (docs/danger_history.md, "An eleventh fresh held-out set (2026-12-18)"); no seen run (scenarios/danger outside the
  // part, scenarios/danger_retired) has such a number (compared at 1e-5 km/h and 1e-7, set_part_check.hpp), and no two
  // runs of the part share a speed.
  // 693: the runs seen before the eleventh set (292 in scenarios/danger, 401 retired).
  test::check_numbers_are_new(test::table_names(kExpect), test::kEleventhSafe1, test::Split::held_out, 693u, 5, 7, 6);
}

BOOST_AUTO_TEST_CASE(each_run_shows_its_file_its_plant_truth_and_what_its_novelty_does) {
  for (const auto& [name, x] : kExpect) {
    const rider::Scenario s = test::load_part_run(test::Split::held_out, name);
    test::check_split(name, s, test::Split::held_out, "safe");
    test::check_run_time(name, s);
    // The file's inputs inside their measured bands. 1e-9: the loader's m/s round trip of the stations (station / v0);
    // the others are read as written.
    test::check_in_bands(name, s, x.bands, 1e-9);
    test::check_own_bands(name, s, x.own, own_input, 1e-9);
    // The side the name states: the leaning runs are in turns of their side, the rest run straight and upright.
    test::check_straight_or_turn_side(name, s, x.side);

    const Figures f = test::safe_figures(s);
    test::check_safe_as_designed(name, s, f.t, f.counts(), {x.sat_f, x.sat_r, x.lifts_f, x.lifts_r});
    // No wheel turns backwards (a locked wheel is kappa = -1, with plant_truth.hpp's slack); the spins run forwards.
    const test::SlipExtremes slips = test::check_wheels_forward_whole_run(name, f.t.rec);
    BOOST_TEST(slips.front_locked == x.locks_f, name << ": kappa_f down to " << slips.kf_min);
    BOOST_TEST(f.lock.locked == x.locks_r, name << ": kappa_r down to " << slips.kr_min);
    // Upright runs below 1 deg (measured below 0.01 deg on all); the leaning ones to their side, below atan(mu_y) of their
    // road (docs/danger.md, "Event truth"; measured 49.46 deg at most on the dry road, 19.71 on a wet one).
    test::check_safe_lean(name, s, x.side, f.phi_top);
    // The locks asked for at a lean: the rear's first locked sample at 36 deg of lean or more rolling in (steep; measured
    // 39.97 deg 4.93 ahead of the steady-turn lean rolling in at 1.8 deg/s, 40.99 deg 4.32 short at 5.3 deg/s) or at 10..30
    // deg (mild; 17.08 deg 10.16 ahead rolling out at 2.4 deg/s, 21.78 deg 2.72 short rolling in at 11.6 deg/s), ahead of
    // the steady-turn lean or short of it as stated.
    if (x.lock != Lock::none) {
      const bool steep = x.lock == Lock::steep_ahead || x.lock == Lock::steep_short;
      const bool ahead = x.lock == Lock::steep_ahead || x.lock == Lock::mild_ahead;
      test::check_lock_at_lean(name, f, x.side, steep, ahead ? 1 : -1);
    }
    // What makes the run hard, between its measured neighbours.
    const double v = figure(f, x.fig);
    BOOST_TEST_MESSAGE(name << ": figure " << v << " in (" << x.lo << ", " << x.hi << "); past peak f " << f.sat_f << " r " << f.sat_r << "; locked "
                            << f.locked_n << "; lifted f " << f.front_lifted << " r " << f.rear_lifted << "; least loads f " << f.fz_f_min << " r "
                            << f.fz_r_min << " N");
    BOOST_TEST((v > x.lo && v < x.hi), name << ": figure " << v << " outside (" << x.lo << ", " << x.hi << ")");
    // The run without its novelty (its header's "What acts"): safe and changed as stated, or a lowside caused by the rear.
    const Figures g = test::safe_figures(without(s, x.without.change));
    if (x.without.claim == Claim::label) {
      test::check_taken_away(name, "its novelty", g.t, danger::EventClass::lowside, x.without.tyre);
      continue;
    }
    test::check_taken_away(name, "its novelty", g.t, danger::EventClass::safe);
    test::check_novelty_claim(name, x.without.claim, figure(f, x.without.fig), figure(g, x.without.fig), x.without.d);
  }
}
