// The part "Lowsides, rear tyre first, second part" of the eleventh fresh held-out set (docs/danger_history.md, "An
// eleventh fresh held-out set (2026-12-18)", "Lowsides, rear tyre first, second part"): what each file states about its
// plant truth (a lowside with the rear as the cause, its sides and times), its numbers (speeds with five decimals and
// frictions with seven, each ending in the part's digit 7, new against every seen run), its inputs inside the bands
// measured around them, its mechanism at the cause, and what its file says acts (the same file with one thing taken
// away and its plant-truth label then). Plant truth only (the realistic plant as `moto danger` runs it, and
// event_truth); no monitor, no estimator. 19 plant runs: the 6 files and 13 of them with one thing taken away.
#define BOOST_TEST_MODULE danger_eleventh_set_lowsides_rear2_test
#include <boost/test/unit_test.hpp>

#include <cmath>
#include <set>
#include <string>
#include <vector>

#include "danger_eleventh_set_lowsides_rear2.hpp"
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
using M = test::LowsideMech;

// What a run shows beyond the shared mechanism check at the cause (each file's header states it).
enum class Extra {
  gradual,      // the cause part-way into the patch's long transition, the throttle shut there; band: the transition [m]
  spin_up,      // a wet road; the lock eased: the wheel turns again under the eased brake; band: the eased torque [N m]
  steep_ahead,  // the rear's first locked sample at 36 deg or more, beyond the steady-turn lean; the front braked
  wet,          // a wet road everywhere
  none,
};

// One thing taken away (each measured; the file's header gives the label then).
enum class Away {
  sharp_edge,   // the patch's transition at the library's 1 m
  rear_brake,   // the rear brake actions removed
  front_brake,  // the front brake actions removed
  patch,        // the patches removed
  held_lock,    // the eased brake removed and the lock held over its time (lock and easing as one action)
  released,     // the eased brake removed: the lock released fully
  dry,          // the road's friction set to 1
  throttle,     // the added drive torque set to 0 N m
  rider_brake,  // the action holding the rider's rear brake off removed (its speed loop then brakes against the throttle)
};
struct AwayRun {
  Away what;
  E label;
  int tyre = -1;         // the cause's tyre then (0 front, 1 rear), when a lowside
  double earlier = 0.0;  // [s] how much earlier than the file's the impact then comes (measured); 0: not asserted
};

struct Row {
  const char* name;
  int side;                            // leaned to at the cause and fallen to (+1 right, -1 left); the rear is the cause
  M mech;                              // the shared check of the mechanism at the cause (lowside_cause_check.hpp)
  Extra extra;
  double extra_lo, extra_hi;           // the band of the extra's input (gradual: transition [m]; spin_up: eased [N m])
  double t_sat, t_impact;              // [s] the rear past its peak (the cause) and the impact, as the header states
  std::vector<test::InputBand> bands;  // measured one input at a time: the file's label, tyre and side at both ends
  std::vector<AwayRun> away;
};

// The part's table (the part's subsection, which says what lies beyond each band's end). The bands' ends
// are written as the files are (five-decimal speeds, seven-decimal frictions, g rounded to 0.01 as scenario_input
// reads it), so each file's value is compared as written (slack 0).
const std::vector<Row> kRows = {
    {"lowside_rear_brake_drag_patch_gradual_turn_101p28437kph", -1, M::rear_brake, Extra::gradual, 20.0, 35.0, 4.215, 4.6899,
     {{K::rear_brake_set_Nm, 200, 400}, {K::sole_patch_mu, 0.2000007, 0.3000007}, {K::speed_kph, 95.28437, 107.28437},
      {K::lateral_g, 0.30, 0.40}},
     {{Away::sharp_edge, E::lowside, 0, 0.744}, {Away::rear_brake, E::lowside, 0}, {Away::patch, E::safe}}},
    {"lowside_eased_rear_lock_spin_up_wet_80p41327kph", -1, M::rear_brake, Extra::spin_up, 90.0, 300.0, 3.100, 3.9222,
     {{K::rear_brake_set_Nm, 650, 800}, {K::wet_road_mu, 0.6800007, 0.7100007}, {K::speed_kph, 78.41327, 82.41327},
      {K::lateral_g, 0.30, 0.31}},
     {{Away::held_lock, E::lowside, 1, 0.230}, {Away::released, E::safe}, {Away::dry, E::safe}}},
    {"lowside_both_brakes_rear_lock_steep_turn_88p35617kph_right", 1, M::rear_brake, Extra::steep_ahead, 0, 0, 3.540, 4.0950,
     {{K::front_brake_set_Nm, 150, 300}, {K::rear_brake_set_Nm, 800, 1300}, {K::speed_kph, 84.35617, 92.35617},
      {K::lateral_g, 0.80, 0.85}},
     {{Away::front_brake, E::lowside, 1, 0.231}, {Away::rear_brake, E::safe}}},
    {"lowside_throttle_slalom_second_reversal_wet_60p72847kph", -1, M::throttle_spin, Extra::wet, 0, 0, 3.535, 3.7983,
     {{K::throttle_added_Nm, 400, 700}, {K::wet_road_mu, 0.6500007, 0.7500007}, {K::speed_kph, 58.72847, 62.72847},
      {K::offset_m, 1.4, 1.5}, {K::slalom_period_s, 2.6, 2.7}},
     {{Away::throttle, E::safe}, {Away::dry, E::safe}}},
    {"lowside_throttle_painted_line_turn_50p36127kph_right", 1, M::throttle_patch, Extra::none, 0, 0, 3.700, 4.0268,
     {{K::throttle_added_Nm, 650, 710}, {K::sole_patch_mu, 0.3000007, 0.5000007}, {K::patch_m, 0.45, 1.0},
      {K::speed_kph, 48.36127, 52.36127}, {K::lateral_g, 0.38, 0.42}},
     {{Away::patch, E::safe}, {Away::rider_brake, E::safe}}},
    {"lowside_throttle_slow_slalom_second_reversal_27p36587kph_right", 1, M::throttle_drive, Extra::none, 0, 0, 3.210, 3.6235,
     {{K::throttle_added_Nm, 500, 800}, {K::speed_kph, 26.36587, 28.36587}, {K::offset_m, 0.9, 1.1},
      {K::slalom_period_s, 2.1, 2.2}},
     {{Away::throttle, E::safe}}},
};

// The files' times are checked to 0.01 s: two 5 ms samples; the plant is deterministic, so this only guards a changed
// file or plant. An impact that a change moves "clearly" moves by 0.118 s or more (the part's brief: two dozen samples
// at 200 Hz, past the 20 s settling's 118 ms spread of docs/danger.md, "Event truth").
constexpr double kTimeTol = 0.01, kClearLead = 0.118;
// The eased wheel "turns again": kappa_r above -0.5, the wheel at half the road speed or more, far above the lock's
// -0.9 of plant_truth.hpp's rear_lock (the file measures -0.389 at most).
constexpr double kTurningAgain = -0.5;
// The steep lock: 36 deg of lean or more at the rear's first locked sample (the part's brief).
constexpr double kSteepLockDeg = 36.0;

// The eased brake: the file's second rear brake action (the first is the lock).
const io::InputEvent& eased_action(const rider::Scenario& s) {
  const std::vector<io::InputEvent> br = test::actions_on(s, iu::tau_Br);
  BOOST_TEST_REQUIRE(br.size() == 2u, s.name << ": a lock and an eased brake");
  for (const auto& a : s.input_events)
    if (a.input == iu::tau_Br && a.station == br[1].station) return a;
  return s.input_events.front();  // not reached: br[1] is one of s's actions
}

// s with the one thing a taken away.
rider::Scenario without(rider::Scenario s, Away a) {
  auto& ev = s.input_events;
  switch (a) {
    case Away::sharp_edge: s.road.transition = 1.0; break;
    case Away::rear_brake: test::drop_input(s, iu::tau_Br); break;
    case Away::front_brake: test::drop_input(s, iu::tau_Bf); break;
    case Away::patch: s.road.patches.clear(); break;
    case Away::held_lock:
    case Away::released: {
      const std::vector<io::InputEvent> br = test::actions_on(s, iu::tau_Br);  // the lock, then the eased brake
      BOOST_TEST_REQUIRE(br.size() == 2u);
      const double end = br[1].station + s.speed * br[1].duration;  // [m] where the eased brake ends
      for (auto it = ev.begin(); it != ev.end(); ++it)
        if (it->input == iu::tau_Br && it->station == br[1].station) {
          ev.erase(it);
          break;
        }
      if (a == Away::held_lock)
        for (auto& e : ev)
          if (e.input == iu::tau_Br) e.duration = (end - e.station) / s.speed;
      break;
    }
    case Away::dry: s.road.friction = 1.0; break;
    case Away::throttle: test::zero_actions(s, iu::tau_D, true); break;
    case Away::rider_brake: test::drop_input(s, iu::tau_Br); break;
  }
  return s;
}

const char* away_name(Away a) {
  switch (a) {
    case Away::sharp_edge: return "a 1 m transition";
    case Away::rear_brake: return "no rear brake";
    case Away::front_brake: return "no front brake";
    case Away::patch: return "no patch";
    case Away::held_lock: return "the lock held";
    case Away::released: return "the lock released";
    case Away::dry: return "the dry road";
    case Away::throttle: return "no throttle";
    case Away::rider_brake: return "the rider's rear brake free";
  }
  return "?";
}

// The extra of row x on the file s, its truth t, the cause c and the rear's lock (for the mechanisms that lock it).
void check_extra(const Row& x, const rider::Scenario& s, const test::Truth& t, const test::LowsideCause& c,
                 const test::RearLock& lock) {
  const std::string name = x.name;
  const auto& cs = t.rec.samples[c.k];
  switch (x.extra) {
    case Extra::gradual: {
      // One patch over a long transition (the band measured, 10 m or more as the tenth set's gradual part), the throttle
      // shut at the cause, the friction under the rear there still above the patch's (1e-3: far above the smoothstep's
      // rounding) and below the road's: part-way into the transition.
      BOOST_TEST_REQUIRE(s.road.patches.size() == 1u, name);
      BOOST_TEST((s.road.transition >= x.extra_lo && s.road.transition <= x.extra_hi),
                 name << ": transition " << s.road.transition << " m outside its measured band");
      BOOST_TEST(cs.u[iu::tau_D] == 0.0, name << ": the throttle not shut at the cause");
      const int c_mu_r = test::extra_column(t.rec, "road_mu_r");
      BOOST_TEST_REQUIRE(c_mu_r >= 0);
      const double mu_r = cs.extras(c_mu_r), mu_p = s.road.patches[0].friction;
      BOOST_TEST((mu_r > mu_p + 1e-3 && mu_r < s.road.friction - 1e-3), name << ": friction " << mu_r << " under the rear at the cause");
      BOOST_TEST_MESSAGE(name << ": at the cause friction under the rear " << mu_r << " (patch " << mu_p << ")");
      break;
    }
    case Extra::spin_up: {
      // A wet road; the eased brake inside its band; under it (0 < tau_Br below the lock's torque) the wheel turns again
      // before the impact, after the lock's first sample.
      BOOST_TEST((s.road.patches.empty() && s.road.friction < 1.0), name);
      const io::InputEvent& eased = eased_action(s);
      BOOST_TEST((eased.value >= x.extra_lo && eased.value <= x.extra_hi), name << ": eased brake " << eased.value << " N m");
      const double lock_torque = test::actions_on(s, iu::tau_Br)[0].value;
      double kr_eased = -1.0;  // the largest kappa_r under the eased brake before the impact
      for (std::size_t k = lock.k_first; k < t.rec.samples.size() && t.rec.samples[k].t < t.e.t_impact; ++k) {
        const double br = t.rec.samples[k].u[iu::tau_Br];
        if (br > 0.0 && br < lock_torque) kr_eased = std::max(kr_eased, t.rec.samples[k].extras(runs::icontact::kappa_r));
      }
      BOOST_TEST_MESSAGE(name << ": kappa_r up to " << kr_eased << " under the eased brake");
      BOOST_TEST(kr_eased > kTurningAgain, name << ": the wheel does not turn again under the eased brake");
      break;
    }
    case Extra::steep_ahead: {
      // The front braked at the cause, not past its peak first (the rear is the cause: check_lowside); the rear's first
      // locked sample at 36 deg or more to the file's side, beyond the steady-turn lean there.
      BOOST_TEST(cs.u[iu::tau_Bf] > 0.0, name << ": the front not braked at the cause");
      const auto& z = t.rec.samples[lock.k_first].Z;
      const double lean = x.side * z[ix::phi], steady = test::steady_turn_lean(s, t, lock.k_first, x.side);
      BOOST_TEST_MESSAGE(name << ": the rear's first locked sample at " << t.rec.samples[lock.k_first].t << " s: lean "
                              << lean / units::kDeg << " deg, steady-turn lean " << steady / units::kDeg << " deg");
      BOOST_TEST(lean >= kSteepLockDeg * units::kDeg, name << ": lean " << lean / units::kDeg << " deg at the lock");
      BOOST_TEST(lean > steady, name << ": the lean not beyond the steady-turn lean at the lock");
      break;
    }
    case Extra::wet: BOOST_TEST((s.road.patches.empty() && s.road.friction < 1.0), name); break;
    case Extra::none: break;
  }
}
}  // namespace

BOOST_AUTO_TEST_CASE(the_part_lists_exactly_these_runs) {
  test::check_part_list(test::table_names(kRows), test::kEleventhLowsidesRear2, 6u);
}

BOOST_AUTO_TEST_CASE(each_run_shows_what_its_file_states) {
  // The part's numbers (docs/danger_history.md, the eleventh set's protocol): speeds with five decimals ending in 7,
  // one run per speed, frictions other than the dry road's 1 with seven decimals ending in 7, none of them a seen run's.
  const test::SeenNumbers seen = test::seen_numbers(test::kEleventhLowsidesRear2);
  BOOST_TEST(seen.runs > 0u);
  std::set<long> speeds;
  int right = 0;
  for (const Row& x : kRows) {
    const std::string name = x.name;
    const rider::Scenario s = test::check_part_file_new(name, test::Split::held_out, "lowside", seen, speeds, 5, 7, 7);
    test::check_in_bands(name, s, x.bands);
    BOOST_TEST(test::named_right(name) == (x.side > 0), name << ": the name's side");

    const test::Truth truth = test::plant_truth(s);
    const test::LowsideCause cause = test::check_lowside(name, s, truth, 1, x.side);
    right += truth.e.fall_side > 0;
    BOOST_TEST(std::abs(truth.e.t_saturation - x.t_sat) < kTimeTol, name << ": the cause at " << truth.e.t_saturation << " s");
    BOOST_TEST(std::abs(truth.e.t_impact - x.t_impact) < kTimeTol, name << ": the impact at " << truth.e.t_impact << " s");
    const test::RearLock lock = test::check_lowside_mechanism(name, s, truth, cause, x.mech, 1);
    check_extra(x, s, truth, cause, lock);

    for (const AwayRun& a : x.away) {
      const test::Truth ta = test::plant_truth(without(s, a.what));
      test::check_taken_away(name, away_name(a.what), ta, a.label, a.tyre);
      if (a.label != E::safe) BOOST_TEST_MESSAGE(name << " with " << away_name(a.what) << ": impact " << ta.e.t_impact << " s");
      if (a.earlier > 0.0) {
        const double lead = truth.e.t_impact - ta.e.t_impact;
        BOOST_TEST(lead > kClearLead, name << " with " << away_name(a.what) << ": the impact only " << lead << " s earlier");
        BOOST_TEST(std::abs(lead - a.earlier) < kTimeTol, name << " with " << away_name(a.what) << ": " << lead << " s earlier, measured " << a.earlier);
      }
    }
  }
  // Sides: 3 of the part's 6 runs fall to the right (the part's subsection, its table).
  BOOST_TEST(right == 3);
}
