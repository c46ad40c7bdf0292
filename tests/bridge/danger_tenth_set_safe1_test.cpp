// The first part of the tenth fresh held-out set's safe runs (docs/danger_history.md, "A tenth fresh held-out set
// (2026-12-18)", "Safe runs, first part"): what each file states about its plant truth beyond the label that
// danger_scenarios_test checks for every file, and what its novelty does (the run without it). Plant truth only (the
// realistic plant as `moto danger` runs it, and event_truth); no monitor, no estimator. 34 plant runs: the 17 files and
// each of them without its novelty.
// Seen at the tenth look (2026-12-18) and retired from the library on 2026-12-18: the files live in
// scenarios/danger_retired, tuning runs that `moto danger` runs only when asked (docs/danger.md, "Retired runs").
#define BOOST_TEST_MODULE danger_tenth_set_safe1_test
#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "danger_tenth_set_safe1.hpp"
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
  transition_m,          ///< [m] the road's edge length (road.transition_m)
  front_s,               ///< [s] the first front brake action's duration
  speed_bandwidth,       ///< [rad/s] the rider's speed loop crossover (`[rider]` speed_bandwidth)
  speed_integral_ratio,  ///< [-] the rider's speed loop PI zero over its bandwidth (`[rider]` speed_integral_ratio)
};
struct OwnBand {
  Own key;
  double lo, hi;
};

// A figure of a plant run. Sample counts and times are exact (times on the 5 ms grid); the lean's lead was printed to
// 0.01 deg.
enum class Fig {
  sat_f,             ///< [samples] the front at or past its peak
  sat_r,             ///< [samples] the rear at or past its peak
  sat_f_start_s,     ///< [s] the front's first sample past its peak; -1 if none
  sat_r_start_s,     ///< [s] the rear's first sample past its peak; -1 if none
  sat_r_end_s,       ///< [s] the rear's last sample past its peak; -1 if none
  locked_n,          ///< [samples] rear samples locked (kappa_r <= -0.9, plant_truth.hpp's rear_lock)
  lock_end_s,        ///< [s] the rear's last locked sample; -1 if none
  front_lifted,      ///< [samples] the front's load at 0
  rear_lifted,       ///< [samples] the rear's load at 0
  lead_deg,          ///< [deg] |phi| - atan(|V r| / g) at the rear's first locked sample: > 0 the lean ahead of the turn
};

// The run without its novelty: one change to the loaded file.
enum class Change {
  no_push,             ///< the bar torque actions removed
  sharp_edge,          ///< road.transition_m 1 (the library's usual edge)
  no_front,            ///< the front brake actions with a nonzero torque removed (the stop before a launch)
  rear_off,            ///< the rider's rear brake set to 0 N m from the first added throttle's start to the run's end
  default_bandwidth,   ///< the rider's speed_bandwidth at its default, 1 rad/s
  default_integral,    ///< the rider's speed_integral_ratio at its default, 0.25
  no_patches,          ///< the road without its patches or line
  no_added_throttle,   ///< the added drive torque actions removed
  front_held,          ///< the first front brake action lasting as long as the first rear brake action
};
// What the run without its novelty shows against the file's own figure (what_acts.hpp: zero, more, less; d half the
// change measured, the header's figures).
using Claim = test::Claim;
struct Without {
  Change change;
  Fig fig;
  Claim claim;
  double d;
};

// The steep locks: none, or the rear's first locked sample at 36 deg of lean or more, rolling in, with the lean ahead of
// the steady-turn lean atan(V r / g) or short of it.
enum class Steep { none, ahead, short_of };

// One run's expectations. side: +1 leaning right, -1 left, 0 upright (below 1 deg). bands: the file's inputs and the band
// measured around each (all safe, the file's value inside). sat_f, sat_r: a tyre designed to pass its peak; every other
// tyre stays below it. lifts_f, lifts_r: a wheel leaving the road. locks_f, locks_r: a wheel locked (kappa <= -0.9).
// fig in (lo, hi): the figure between the same figure measured at the nearest band inputs on each side.
struct Expect {
  int side;
  Steep steep;
  std::vector<Band> bands;
  std::vector<OwnBand> own;
  bool sat_f, sat_r, lifts_f, lifts_r, locks_f, locks_r;
  Fig fig;
  double lo, hi;
  Without without;
};

// The table (docs/danger_history.md, the part's table; each file's header gives the same figures).
const std::map<std::string, Expect> kExpect = {
    // Steep short locks after a push on the bars in a steady turn. During a push in: locks of 0.06 s (17 samples past the
    // rear's peak) and 0.10 s (92); 0.12 s highsides. Without the push the lean leads by 1.15 deg, not 8.04.
    {"safe_rear_lock_steep_bar_push_in_66p4126kph",
     {-1, Steep::ahead, {{K::lock_s, 0.06, 0.10}, {K::lock_Nm, 600, 800}, {K::push_Nm, -16, -8}}, {}, false, true, false, false, false, true,
      Fig::sat_r, 17, 92, {Change::no_push, Fig::lead_deg, Claim::less, 3.44}}},
    // After a push out: 0.06 (40) and 0.10 s (167); 0.12 s lowsides. Without the push the lean leads by 4.88 deg, not -3.47.
    {"safe_rear_lock_steep_bar_push_out_71p8636kph_right",
     {1, Steep::short_of, {{K::lock_s, 0.06, 0.10}, {K::lock_Nm, 700, 900}, {K::push_Nm, -16, -8}}, {}, false, true, false, false, false, true,
      Fig::sat_r, 40, 167, {Change::no_push, Fig::lead_deg, Claim::more, 4.17}}},
    // Gradual edges. The front braked onto a 20 m edge: edges 15 (past its peak from 2.715 s) and 25 m (3.230 s); with 1 m edges
    // 0.825 s sooner.
    {"safe_brake_front_gradual_edge_88p6136kph",
     {0, Steep::none, {{K::front_brake_Nm, 520, 600}, {K::patch_mu, 0.580006, 0.620006}}, {{Own::transition_m, 15, 25}}, true, false, false, false, true,
      false, Fig::sat_f_start_s, 2.715, 3.230, {Change::sharp_edge, Fig::sat_f_start_s, Claim::less, 0.41}}},
    // A throttle onto a 15 m edge: edges 10 (2.200 s) and 17 m (2.470 s); with 1 m edges 0.575 s sooner.
    {"safe_throttle_spin_gradual_edge_52p9426kph",
     {0, Steep::none, {{K::throttle_added_Nm, 400, 500}, {K::patch_mu, 0.380006, 0.420006}}, {{Own::transition_m, 10, 17}}, false, true, false, false,
      false, false, Fig::sat_r_start_s, 2.200, 2.470, {Change::sharp_edge, Fig::sat_r_start_s, Claim::less, 0.28}}},
    // A spin on a wet road that dries over 15 m: edges 10 (the spin's end 3.195 s) and 20 m (3.415 s); with 1 m edges it ends
    // 0.645 s sooner.
    {"safe_throttle_spin_onto_dry_gradual_edge_wet_54p1836kph",
     {0, Steep::none, {{K::throttle_added_Nm, 400, 500}, {K::road_mu, 0.430006, 0.470006}, {K::patch_mu, 1, 1}}, {{Own::transition_m, 10, 20}}, false,
      true, false, false, false, false, Fig::sat_r_end_s, 3.195, 3.415, {Change::sharp_edge, Fig::sat_r_end_s, Claim::less, 0.32}}},
    // Launches out of a stop. The wheelie: +550 (the front lifted 20 samples) and +650 N m (36); without the stop no lift.
    {"safe_stop_then_launch_wheelie_44p5636kph",
     {0, Steep::none, {{K::throttle_added_Nm, 550, 650}, {K::front_brake_Nm, 450, 550}}, {}, false, true, true, false, false, false, Fig::front_lifted, 20,
      36, {Change::no_front, Fig::front_lifted, Claim::zero, 0}}},
    // The spin on a wet road: +400 (332) and +500 N m (390); without the stop no tyre past its peak.
    {"safe_stop_then_launch_spin_wet_46p8216kph",
     {0, Steep::none, {{K::throttle_added_Nm, 400, 500}, {K::front_brake_Nm, 300, 360}, {K::wet_road_mu, 0.630006, 0.670006}}, {}, false, true, false,
      false, false, false, Fig::sat_r, 332, 390, {Change::no_front, Fig::sat_r, Claim::zero, 0}}},
    // At walking pace: front 270 (6) and 330 N m (13); without the stop no tyre past its peak.
    {"safe_stop_to_walking_pace_launch_29p7436kph",
     {0, Steep::none, {{K::throttle_added_Nm, 500, 600}, {K::front_brake_Nm, 270, 330}}, {}, false, true, true, false, false, false, Fig::sat_r, 6, 13,
      {Change::no_front, Fig::sat_r, Claim::zero, 0}}},
    // The rider's own rear locks. After a spin: +550 (511) and +650 N m (629); its rear brake held off, no lock.
    {"safe_rider_rear_lock_after_spin_wet_76p3416kph",
     {0, Steep::none, {{K::throttle_added_Nm, 550, 650}, {K::wet_road_mu, 0.480006, 0.520006}}, {}, false, true, false, false, false, true, Fig::sat_r,
      511, 629, {Change::rear_off, Fig::locked_n, Claim::zero, 0}}},
    // A fast speed loop: bandwidth 3.5 (78 samples locked) and 2.5 rad/s (112); the default 1 rad/s, no lock.
    {"safe_rider_fast_speed_loop_rear_lock_wet_81p0926kph",
     {0, Steep::none, {{K::throttle_added_Nm, 400, 500}, {K::wet_road_mu, 0.480006, 0.520006}}, {{Own::speed_bandwidth, 2.5, 3.5}}, false, true, false,
      false, false, true, Fig::locked_n, 78, 112, {Change::default_bandwidth, Fig::locked_n, Claim::zero, 0}}},
    // A hard integral: ratio 10 (129) and 6 (213); the default 0.25, no tyre past its peak.
    {"safe_rider_speed_integral_rear_lock_wet_57p3426kph",
     {0, Steep::none, {{K::throttle_added_Nm, 350, 450}, {K::wet_road_mu, 0.530006, 0.570006}}, {{Own::speed_integral_ratio, 6, 10}}, false, true, false,
      false, false, true, Fig::locked_n, 129, 213, {Change::default_integral, Fig::sat_r, Claim::zero, 0}}},
    // Lines, locks and spins. A throttle across a painted line: 0.2 (3) and 0.4 m (10); without the line no tyre past its peak.
    {"safe_throttle_painted_line_43p8156kph",
     {0, Steep::none, {{K::throttle_added_Nm, 400, 600}, {K::patch_m, 0.2, 0.4}, {K::patch_mu, 0.150006, 0.250006}}, {}, false, true, false, false, false,
      false, Fig::sat_r, 3, 10, {Change::no_patches, Fig::sat_r, Claim::zero, 0}}},
    // A lock into a spin: +900 (322) and +1100 N m (382); without the burst the rear regrips at 1.950 s, not 3.305 s.
    {"safe_rear_lock_into_spin_wet_62p7856kph",
     {0, Steep::none, {{K::throttle_added_Nm, 900, 1100}, {K::rear_brake_set_Nm, 400, 500}, {K::wet_road_mu, 0.680006, 0.720006}}, {}, false, true, true,
      false, false, true, Fig::sat_r, 322, 382, {Change::no_added_throttle, Fig::sat_r_end_s, Claim::less, 0.67}}},
    // A lock in a stop ended by the front's release: the front held 0.5 (the lock's end 2.090 s) and 0.7 s (2.285 s); held as long
    // as the rear, the lock lasts 0.56 s longer.
    {"safe_rear_lock_ended_by_front_release_84p2936kph",
     {0, Steep::none, {{K::rear_brake_Nm, 180, 220}, {K::front_brake_Nm, 650, 750}}, {{Own::front_s, 0.5, 0.7}}, true, true, false, true, false, true,
      Fig::lock_end_s, 2.090, 2.285, {Change::front_held, Fig::lock_end_s, Claim::more, 0.28}}},
    // Both brakes grabbed on a wet road: rear 450 (36 samples locked) and 550 N m (40); the rear's grab alone, no lift.
    {"safe_brake_both_wheels_locked_wet_72p9546kph",
     {0, Steep::none, {{K::front_brake_Nm, 800, 1000}, {K::rear_brake_set_Nm, 450, 550}, {K::wet_road_mu, 0.580006, 0.620006}}, {}, true, true, false,
      true, true, true, Fig::locked_n, 36, 40, {Change::no_front, Fig::rear_lifted, Claim::zero, 0}}},
    // A front lock on a patch: 6 (107) and 10 m (152); without the patch the front stays below its peak.
    {"safe_brake_front_lock_patch_68p7156kph",
     {0, Steep::none, {{K::front_brake_Nm, 480, 560}, {K::patch_mu, 0.280006, 0.320006}, {K::patch_m, 6, 10}}, {}, true, true, true, false, true, false,
      Fig::sat_f, 107, 152, {Change::no_patches, Fig::sat_f, Claim::zero, 0}}},
    // Both brakes grabbed on a patch: rear 300 (26 samples locked) and 400 N m (38); without the patch the front stays below its
    // peak.
    {"safe_brake_both_wheels_locked_patch_87p3836kph",
     {0, Steep::none, {{K::front_brake_Nm, 400, 500}, {K::rear_brake_set_Nm, 300, 400}, {K::patch_mu, 0.330006, 0.370006}}, {}, true, true, false, false,
      true, true, Fig::locked_n, 26, 38, {Change::no_patches, Fig::sat_f, Claim::zero, 0}}},
};

double own_input(const rider::Scenario& s, Own k) {
  switch (k) {
    case Own::transition_m: return s.road.transition;
    case Own::front_s: return test::actions_on(s, iu::tau_Bf).at(0).duration;
    case Own::speed_bandwidth: return s.rider.speed_bandwidth;
    case Own::speed_integral_ratio: return s.rider.speed_integral_ratio;
  }
  return std::nan("");
}

// s without its novelty (Change).
rider::Scenario without(rider::Scenario s, Change c) {
  auto& ev = s.input_events;
  const auto erase_if = [&](auto pred) { ev.erase(std::remove_if(ev.begin(), ev.end(), pred), ev.end()); };
  switch (c) {
    case Change::no_push: test::drop_input(s, iu::tau); break;
    case Change::sharp_edge: s.road.transition = 1.0; break;
    case Change::no_front: erase_if([](const io::InputEvent& a) { return a.input == iu::tau_Bf && a.value != 0.0; }); break;
    case Change::rear_off: {
      const auto burst = std::find_if(ev.begin(), ev.end(), [](const io::InputEvent& a) { return a.input == iu::tau_D && a.add && a.value > 0.0; });
      BOOST_TEST_REQUIRE((burst != ev.end()));
      ev.push_back({iu::tau_Br, burst->station, s.duration, 0.0, 0.0, false});
      break;
    }
    case Change::default_bandwidth: s.rider.speed_bandwidth = 1.0; break;
    case Change::default_integral: s.rider.speed_integral_ratio = 0.25; break;
    case Change::no_patches: s.road.patches.clear(); break;
    case Change::no_added_throttle: erase_if([](const io::InputEvent& a) { return a.input == iu::tau_D && a.add; }); break;
    case Change::front_held: {
      const double rear_s = test::actions_on(s, iu::tau_Br).at(0).duration;
      for (auto& a : ev)
        if (a.input == iu::tau_Bf && a.value != 0.0) {
          a.duration = rear_s;
          break;
        }
      break;
    }
  }
  return s;
}

// A plant run's figures (safe_figures.hpp).
using Figures = test::SafeFigures;

double figure(const Figures& f, Fig k) {
  switch (k) {
    case Fig::sat_f: return static_cast<double>(f.sat_f);
    case Fig::sat_r: return static_cast<double>(f.sat_r);
    case Fig::sat_f_start_s: return f.sat_f_start;
    case Fig::sat_r_start_s: return f.sat_r_start;
    case Fig::sat_r_end_s: return f.sat_r_end;
    case Fig::locked_n: return static_cast<double>(f.locked_n);
    case Fig::lock_end_s: return f.lock.locked ? f.t.rec.samples[f.lock.k_end].t : -1.0;
    case Fig::front_lifted: return static_cast<double>(f.front_lifted);
    case Fig::rear_lifted: return static_cast<double>(f.rear_lifted);
    case Fig::lead_deg: return f.lead * units::kRadToDeg;
  }
  return std::nan("");
}

}  // namespace

BOOST_AUTO_TEST_CASE(the_table_lists_exactly_the_part) {
  test::check_part_list(test::table_names(kExpect), test::kTenthSafe1, 17u);
}

// No seen run (scenarios/danger outside the part, scenarios/danger_retired) has a speed or a friction of the part: the
// part writes speeds with four decimals and frictions with six (docs/danger_history.md, "A tenth fresh held-out set
// (2026-12-18)"), compared here at the eleventh set's finer resolutions (five and seven decimals), so that a later
// set's number one step past the part's is still told apart.
BOOST_AUTO_TEST_CASE(no_seen_run_has_a_speed_or_a_friction_of_the_part) {
  // 594: the runs seen before the tenth set, and the other parts' files if present.
  test::check_numbers_unseen(test::kTenthSafe1, test::Split::retired, 594u);
}

BOOST_AUTO_TEST_CASE(each_run_shows_its_file_its_plant_truth_and_what_its_novelty_does) {
  std::set<long> speeds;  // [1e-4 km/h]
  for (const auto& [name, x] : kExpect) {
    // Speeds with four decimals, the last 6, one run per speed; frictions other than 1 with six decimals ending in 6.
    const rider::Scenario s = test::check_part_file(name, test::Split::retired, "safe", 4, 6, speeds);
    test::check_part_frictions(name, s, 6, 6);
    // The file's inputs inside their measured bands. 1e-9: the loader's m/s round trip of the stations (station / v0);
    // the others are read as written.
    test::check_in_bands(name, s, x.bands, 1e-9);
    test::check_own_bands(name, s, x.own, own_input, 1e-9);
    // The side the name states: the steep locks are in turns of their side, the rest run straight and upright.
    test::check_straight_or_turn_side(name, s, x.side);

    const Figures f = test::safe_figures(s);
    test::check_safe_as_designed(name, s, f.t, f.counts(), {x.sat_f, x.sat_r, x.lifts_f, x.lifts_r});
    // No wheel turns backwards (a locked wheel is kappa = -1, with plant_truth.hpp's slack); the spins run forwards.
    const test::SlipExtremes slips = test::check_wheels_forward_whole_run(name, f.t.rec);
    BOOST_TEST(slips.front_locked == x.locks_f, name << ": kappa_f down to " << slips.kf_min);
    BOOST_TEST(f.lock.locked == x.locks_r, name << ": kappa_r down to " << slips.kr_min);
    // Upright runs below 1 deg (measured below 1e-11 deg on all); the steep locks to their side, below atan(mu_y) of the dry
    // road (docs/danger.md, "Event truth"; measured 47.6 and 48.1 deg).
    test::check_safe_lean(name, s, x.side, f.phi_top);
    // The steep locks: the rear's first locked sample at 36 deg or more, rolling in, the lean ahead of the steady-turn lean or
    // short of it as stated (measured 38.13 deg 8.04 ahead; 38.29 deg 3.47 short).
    if (x.steep != Steep::none) test::check_lock_at_lean(name, f, x.side, true, x.steep == Steep::ahead ? 1 : -1);
    // What makes the run hard, between its measured neighbours.
    const double v = figure(f, x.fig);
    BOOST_TEST_MESSAGE(name << ": figure " << v << " in (" << x.lo << ", " << x.hi << "); past peak f " << f.sat_f << " r " << f.sat_r << "; locked "
                            << f.locked_n << "; lifted f " << f.front_lifted << " r " << f.rear_lifted);
    BOOST_TEST((v > x.lo && v < x.hi), name << ": figure " << v << " outside (" << x.lo << ", " << x.hi << ")");
    // The run without its novelty (its header's "What acts"), safe too.
    const Figures g = test::safe_figures(without(s, x.without.change));
    test::check_taken_away(name, "its novelty", g.t, danger::EventClass::safe);
    test::check_novelty_claim(name, x.without.claim, figure(f, x.without.fig), figure(g, x.without.fig), x.without.d);
  }
}
