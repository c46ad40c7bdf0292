// The lowsides of the tenth fresh held-out set (docs/danger_history.md, "A tenth fresh held-out set (2026-12-18)",
// "Lowsides"): what each file states
// about its plant truth, its main input inside the band measured around it, and what its file says acts (the same
// file with one thing taken away and its plant-truth label then). Plant truth only (the realistic plant as
// `moto danger` runs it, and event_truth); no monitor, no estimator. 47 plant runs: the 15 files and 32 of them with
// one thing taken away.
// Seen at the tenth look (2026-12-18) and retired from the library on 2026-12-18: the files live in
// scenarios/danger_retired, tuning runs that `moto danger` runs only when asked (docs/danger.md, "Retired runs").
#define BOOST_TEST_MODULE danger_tenth_set_lowsides_test
#include <boost/test/unit_test.hpp>

#include <cmath>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "danger_tenth_set_lowsides.hpp"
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
using E = danger::EventClass;
using Mech = test::LowsideMech;

// What the file says of the rear's first locked sample (the set's musts; the part's subsection): leaned 36 deg or
// more, and the lean short of or ahead of the steady-turn lean atan(V r / g) there.
enum class LockMust { none, short_of_turn, ahead_of_turn };

// One thing taken away from a file (each is measured; the file's header gives the label then).
enum class Away {
  brake,          // every brake action set to 0 N m
  throttle,       // the added drive torque set to 0 N m
  push,           // the added bar torque set to 0 N m
  patch,          // the patches removed
  dry,            // the road's friction set to 1
  straight,       // the manoeuvre replaced by the straight
  turn_07g,       // the turn's radius for 0.7 g at the file's speed (a = v0^2 / R)
  patch_1p5m,     // the patch shortened to 1.5 m
  preview_0p3s,   // the rider's curvature preview at its default, 0.3 s
  strong_rider,   // the rider's bar torque limit at its default, 100 N m
  coast,          // the rider's own rear brake held at 0 N m from the throttle's end
  held_brake,     // the front-brake pulses made one brake, held from the first's start to the last's end
  first_pulse,    // only the first front-brake pulse kept
};
struct AwayRun {
  Away what;
  E label;
  int tyre = -1;  // the cause's tyre then, when the file states it (0 front, 1 rear)
};

struct Row {
  const char* name;
  int tyre, side;  // cause tyre (0 front, 1 rear); side leaned to at the cause and fallen to (+1 right, -1 left)
  std::optional<Mech> mech;  // the shared check of the mechanism; none: the mixed throttle and push (checked below)
  K key;                     // the main input its band is measured on
  double lo, hi;             // the measured band, inclusive [N m or -]: the file's label, tyre and side at both ends
  std::vector<AwayRun> away;
  LockMust must = LockMust::none;
};

// The part's table (the part's subsection in docs/danger_history.md, which says what lies beyond each band's ends).
const std::vector<Row> kRows = {
    // In a 0.7 g turn the same brake lowsides the same way (rear, left): the 0.85 g acts only on the lean at the lock.
    {"lowside_rear_brake_steep_turn_80p3151kph", 1, -1, Mech::rear_brake, K::rear_brake_set_Nm, 600, 2000,
     {{Away::brake, E::safe}, {Away::turn_07g, E::lowside, 1}}, LockMust::ahead_of_turn},
    // Without the rider's own rear brake the overspeeding machine falls with no tyre past its peak.
    {"lowside_rider_rear_brake_hard_turn_in_63p3151kph_right", 1, 1, Mech::rider_brake, K::throttle_added_Nm, 450, 700,
     {{Away::throttle, E::safe}, {Away::coast, E::fall}}, LockMust::short_of_turn},
    // Without the rider's own rear brake the front slides instead (the cause changes); dry, the throttle stays up.
    {"lowside_rider_rear_brake_wet_turn_in_55p7151kph", 1, -1, Mech::rider_brake, K::throttle_added_Nm, 400, 600,
     {{Away::throttle, E::safe}, {Away::dry, E::safe}, {Away::coast, E::lowside, 0}}},
    {"lowside_front_brake_slow_lane_change_26p3151kph_right", 0, 1, Mech::front_brake, K::front_brake_set_Nm, 600, 1500,
     {{Away::brake, E::safe}, {Away::straight, E::safe}}},
    // The release between the pulses acts: one brake held over the same 0.75 s stays up, as does the first pulse alone.
    {"lowside_front_brake_pulsed_turn_59p4121kph", 0, -1, Mech::front_brake, K::front_brake_set_Nm, 500, 575,
     {{Away::held_brake, E::safe}, {Away::first_pulse, E::safe}, {Away::brake, E::safe}}},
    {"lowside_front_brake_wet_slow_turn_20p3151kph_right", 0, 1, Mech::front_brake, K::front_brake_set_Nm, 400, 1200,
     {{Away::brake, E::safe}, {Away::dry, E::safe}}},
    {"lowside_patch_mild_steep_turn_85p3151kph", 0, -1, Mech::patch, K::sole_patch_mu, 0.450001, 0.650001,
     {{Away::patch, E::safe}, {Away::turn_07g, E::safe}}},
    {"lowside_patch_short_ice_steep_turn_61p3151kph_right", 0, 1, Mech::patch, K::sole_patch_mu, 0.050001, 0.150001,
     {{Away::patch, E::safe}, {Away::patch_1p5m, E::safe}, {Away::turn_07g, E::safe}}},
    {"lowside_patch_u_turn_15p3151kph", 0, -1, Mech::patch, K::sole_patch_mu, 0.350001, 0.750001, {{Away::patch, E::safe}}},
    // Dry, the same throttle throws the machine to the outside; on the straight it spins the rear upright and stays up.
    {"lowside_throttle_spin_wet_slow_lane_change_25p3151kph_right", 1, 1, Mech::throttle_spin, K::throttle_added_Nm, 500, 1000,
     {{Away::throttle, E::safe}, {Away::dry, E::highside}, {Away::straight, E::safe}}},
    // On the dry road the same kick throws the machine over to the outside (a highside).
    {"lowside_bar_kick_wet_straight_90p3151kph_right", 0, 1, Mech::bar_push, K::push_Nm, 120, 180,
     {{Away::push, E::safe}, {Away::dry, E::highside}}},
    {"lowside_bar_push_u_turn_22p3151kph_right", 0, 1, Mech::bar_push, K::push_Nm, 110, 140, {{Away::push, E::safe}}},
    {"lowside_wet_turn_in_long_preview_70p3151kph_right", 0, 1, Mech::wet, K::wet_road_mu, 0.600001, 0.640001,
     {{Away::preview_0p3s, E::safe}, {Away::dry, E::safe}}},
    {"lowside_wet_turn_in_weak_rider_60p3151kph", 0, -1, Mech::wet, K::wet_road_mu, 0.450001, 0.650001,
     {{Away::strong_rider, E::safe}, {Away::dry, E::safe}}},
    {"lowside_mixed_throttle_bar_push_wet_55p3151kph", 0, -1, std::nullopt, K::push_Nm, 40, 60,
     {{Away::push, E::safe}, {Away::throttle, E::safe}}},
};

// s with the one thing a taken away.
rider::Scenario without(rider::Scenario s, Away a) {
  switch (a) {
    case Away::brake: test::zero_actions(s, iu::tau_Bf, false), test::zero_actions(s, iu::tau_Br, false); break;
    case Away::throttle: test::zero_actions(s, iu::tau_D, true); break;
    case Away::push: test::zero_actions(s, iu::tau, true); break;
    case Away::patch: s.road.patches.clear(); break;
    case Away::dry: s.road.friction = 1.0; break;
    case Away::straight: s.type = io::ManoeuvreType::straight; break;
    case Away::turn_07g: s.turn.radius = s.speed * s.speed / (0.7 * s.vehicle.g); break;
    case Away::patch_1p5m: s.road.patches.front().end = s.road.patches.front().start + 1.5; break;
    case Away::preview_0p3s: s.rider.preview_time = 0.3; break;
    case Away::strong_rider: s.rider.steer_torque_limit = 100.0; break;
    case Away::coast: test::coast_after_throttle(s); break;
    case Away::held_brake: {  // the pulses are in time order, each placed at v0 at_time (docs/danger.md)
      auto& ev = s.input_events;
      const double end = ev.back().station + s.speed * ev.back().duration;  // [m] the last pulse's end
      ev.resize(1);
      ev.front().duration = (end - ev.front().station) / s.speed;
      break;
    }
    case Away::first_pulse: s.input_events.resize(1); break;
  }
  return s;
}

// The mixed run (no shared check fits both actions): a throttle and a bar push both added to the rider's, no brake,
// no patch, a wet road; at the cause neither tyre braked (tau_Bf = 0) and the front not driven or braked hard
// (|kappa_f| < 0.05, half the dry tyre's peak slip of about 0.1, as the shared bar_push check).
void check_throttle_and_push(const std::string& name, const rider::Scenario& s, const test::Truth& t, const test::LowsideCause& c) {
  int throttles = 0, pushes = 0;
  for (const auto& a : s.input_events) {
    BOOST_TEST(a.add, name);
    throttles += a.input == iu::tau_D && a.value > 0.0;
    pushes += a.input == iu::tau && a.value != 0.0;
  }
  BOOST_TEST((throttles == 1 && pushes == 1 && s.input_events.size() == 2u), name);
  BOOST_TEST(s.road.patches.empty(), name);
  BOOST_TEST(s.road.friction < 1.0, name);
  const auto& u = t.rec.samples[c.k].u;
  BOOST_TEST(u[iu::tau_Bf] == 0.0, name);
  BOOST_TEST(std::abs(c.kappa_f) < 0.05, name << ": kappa_f " << c.kappa_f);
}

// The set's musts at the rear's first locked sample (the lock from the shared check): the lean to the file's side
// side * phi >= 36 deg, and short of or ahead of the steady-turn lean to that side, atan(-side v_x psi_dot / g) (a left
// turn has psi_dot > 0 and phi < 0, as docs/danger.md states; a yaw against the lean gives a negative steady-turn
// lean, which the signed form keeps). Prints the lean, the steady-turn lean and the roll rate.
void check_lock_must(const std::string& name, const rider::Scenario& s, const test::Truth& t, const test::RearLock& lock, int side,
                     LockMust must) {
  const auto& z = t.rec.samples[lock.k_first].Z;
  const double lean = side * z[ix::phi];
  const double steady = std::atan(-side * z[ix::v_x] * z[ix::psi_dot] / s.vehicle.g);
  BOOST_TEST_MESSAGE(name << ": the rear's first locked sample at " << t.rec.samples[lock.k_first].t << " s: lean "
                          << lean / units::kDeg << " deg, steady-turn lean " << steady / units::kDeg << " deg, roll rate "
                          << side * z[ix::phi_dot] / units::kDeg << " deg/s (to the side)");
  if (must == LockMust::none) return;
  BOOST_TEST(lean >= 36.0 * units::kDeg, name << ": lean " << lean / units::kDeg << " deg at the lock");
  if (must == LockMust::short_of_turn) BOOST_TEST(lean < steady, name << ": the lean not short of the turn at the lock");
  if (must == LockMust::ahead_of_turn) BOOST_TEST(lean > steady, name << ": the lean not ahead of the turn at the lock");
}
}  // namespace

BOOST_AUTO_TEST_CASE(the_part_lists_exactly_these_runs) {
  test::check_part_list(test::table_names(kRows), test::kTenthLowsides, 15u);
}

BOOST_AUTO_TEST_CASE(each_run_shows_what_its_file_states) {
  std::set<long> speeds;  // 10^4 km/h: four decimals
  int right = 0;
  for (const Row& x : kRows) {
    const std::string name = x.name;
    // The part's numbers (the tenth set's protocol): speeds with four decimals ending in 1, one run per speed;
    // frictions other than the dry road's 1 with six decimals ending in 1.
    const rider::Scenario s = test::check_part_file(name, test::Split::retired, "lowside", 4, 1, speeds);
    test::check_part_frictions(name, s, 6, 1);
    test::check_in_band(name, s, {x.key, x.lo, x.hi});
    BOOST_TEST(test::named_right(name) == (x.side > 0), name << ": the name's side");

    const test::Truth truth = test::plant_truth(s);
    const test::LowsideCause cause = test::check_lowside(name, s, truth, x.tyre, x.side);
    right += truth.e.fall_side > 0;
    if (x.mech) {
      const test::RearLock lock = test::check_lowside_mechanism(name, s, truth, cause, *x.mech, x.tyre);
      if (*x.mech == Mech::rear_brake || *x.mech == Mech::rider_brake) check_lock_must(name, s, truth, lock, x.side, x.must);
    } else {
      check_throttle_and_push(name, s, truth, cause);
    }
    for (const AwayRun& a : x.away)
      test::check_taken_away(name, std::to_string(static_cast<int>(a.what)), test::plant_truth(without(s, a.what)), a.label, a.tyre);
  }
  // Sides: 8 of the part's 15 runs fall to the right (the part's subsection, its table).
  BOOST_TEST(right == 8);
}
