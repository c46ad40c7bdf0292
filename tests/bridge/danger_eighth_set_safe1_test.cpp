// The first part of the eighth fresh held-out set's safe runs (docs/danger_history.md, "An eighth fresh held-out set
// (2026-12-17)", "Safe runs, first part"): what each file states about its plant truth beyond the label that
// danger_scenarios_test checks for every file. Plant truth only (the realistic plant as `moto danger` runs it, and
// event_truth); no monitor, no estimator. 15 plant runs, 81.5 s of simulated time.
// Seen at the eighth look (2026-12-17) and retired from the library on 2026-12-18: the files live in
// scenarios/danger_retired, tuning runs that `moto danger` runs only when asked (docs/danger.md, "Retired runs").
#define BOOST_TEST_MODULE danger_eighth_set_safe1_test
#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "danger_eighth_set_safe1.hpp"
#include "moto/estimator/units.hpp"
#include "plant_truth.hpp"
#include "safe_run_check.hpp"
#include "scenario_inputs.hpp"
#include "set_numbers.hpp"
#include "set_part_check.hpp"
#include "wheels_forward_check.hpp"

using namespace moto;

namespace {
using K = test::InputKey;
using Band = test::InputBand;

// Inputs that scenario_inputs.hpp has no key for, read here: the second action on the front or rear brake in the order
// of their start stations (the eased brake across a patch, the first step of a stepped lock release) [N m].
enum class Own { second_front_Nm, second_rear_Nm };
struct OwnBand {
  Own key;
  double lo, hi;
};

// The figure that makes a run hard, and the open window (lo, hi) it must lie in: each end is the same figure measured
// on the plant at the nearest band input on that side (one input moved, the others at the file's), so the plant run
// itself lies between its measured neighbours. Utilisations and decelerations were printed to 0.001, so the window is
// narrowed by half that digit; sample counts are exact.
enum class Fig {
  util_f,   ///< [-] the front's largest combined utilisation (event_truth's friction-ellipse norm)
  util_r,   ///< [-] the rear's largest combined utilisation
  decel_g,  ///< [g] mean deceleration from the first to the last sample with the front brake on
  sat_f,    ///< [samples] samples with the front at or past its peak
  sat_r,    ///< [samples] samples with the rear at or past its peak
  lean_deg, ///< [deg] the largest |phi| (the straight stop pushed on the bars: the only straight run that leans)
};

// One run's expectations. side: +1 leaning right, -1 left, 0 straight and upright (the stop pushed on the bars is
// straight and leans). bands: the file's inputs and the
// measured band around each (all safe, the file's value inside). front_sat, rear_sat: a tyre designed to pass its peak
// (the front slide on a patch; the rear locks and spins); every other tyre stays below it. rear_lifts: the rear wheel
// designed to leave the road (the pulsed stop; the stop pushed on the bars); no front wheel lifts in this part.
struct Expect {
  int side;
  std::vector<Band> bands;
  std::vector<OwnBand> own;
  bool front_sat, rear_sat, rear_lifts;
  Fig fig;
  double lo, hi;
};

// The table (docs/danger_history.md, the part's table; each file's header gives the same figures).
const std::map<std::string, Expect> kExpect = {
    // Stops. Pulses of 700 N m (front 0.970) and 800 N m (1.007, the front past its peak 75 samples).
    {"safe_brake_pulsed_112p36kph", {0, {{K::front_brake_Nm, 700, 800}, {K::road_mu, 0.98, 1}}, {}, false, false, true, Fig::util_f, 0.970, 1.007}},
    // Very wet, rear first: front 280 (0.840) and 340 N m (0.965); rear 60..140 N m; road 0.4236..0.4636.
    {"safe_brake_rear_first_very_wet_86p46kph",
     {0, {{K::front_brake_Nm, 280, 340}, {K::rear_brake_Nm, 60, 140}, {K::road_mu, 0.4236, 0.4636}}, {}, false, false, false, Fig::util_f, 0.840, 0.965}},
    // A push on the bars in a hard stop: -30 (7.11 deg) and -60 N m (13.21 deg; -80 falls); front 600..700 N m.
    {"safe_brake_bar_push_92p16kph_right",
     {1, {{K::push_Nm, -60, -30}, {K::front_brake_Nm, 600, 700}, {K::road_mu, 1, 1}}, {}, false, false, true, Fig::lean_deg, 7.11, 13.21}},
    // Front and engine: front 560 (0.802 g) and 650 N m (0.898 g); engine -160..-80 N m.
    {"safe_brake_engine_front_131p56kph",
     {0, {{K::front_brake_Nm, 560, 650}, {K::throttle_added_Nm, -160, -80}, {K::road_mu, 1, 1}}, {}, false, false, false, Fig::decel_g, 0.802, 0.898}},
    // Onto a wet road: front 420 (0.840) and 510 N m (0.962); the wet road 0.6036..0.6236.
    {"safe_brake_onto_wet_98p26kph",
     {0, {{K::front_brake_Nm, 420, 510}, {K::patch_mu, 0.6036, 0.6236}, {K::road_mu, 1, 1}}, {}, false, false, false, Fig::util_f, 0.840, 0.962}},
    // Eased across a patch: to 50 N m (0.923) and 150 N m (1.018, the front past its peak 68 samples); patch 0.2036..0.2436.
    {"safe_brake_eased_patch_76p36kph",
     {0, {{K::patch_mu, 0.2036, 0.2436}, {K::road_mu, 1, 1}}, {{Own::second_front_Nm, 50, 150}}, false, false, false, Fig::util_f, 0.923, 1.018}},
    // A stop in a turn to walking pace: both brakes held 1.0 s (slowest 9.6 km/h, the front past its peak 1 sample) and
    // 1.4 s (0.8 km/h, 16 samples; lock_s reads the rear's, held as long as the front's; 1.5 s falls into the turn at a
    // stand); front 420..480 N m; radius 23..30 m (0.34..0.26 g). The front passes its peak as the machine slows to walking pace.
    {"safe_stop_in_turn_walking_pace_31p46kph",
     {-1, {{K::lock_s, 1.0, 1.4}, {K::front_brake_Nm, 420, 480}, {K::lateral_g, 0.26, 0.34}}, {}, true, false, false, Fig::sat_f, 1, 16}},
    // Throttle. Wheelspin on a wet road: +500 (138 samples) and +650 N m (213); road 0.5016..0.5216.
    {"safe_throttle_wheelspin_wet_54p16kph",
     {0, {{K::throttle_Nm, 500, 650}, {K::road_mu, 0.5016, 0.5216}}, {}, false, true, false, Fig::sat_r, 138, 213}},
    // Throttle then brake: +500..+700 N m; front 600 (0.686 g) and 750 N m (0.845 g).
    {"safe_throttle_then_brake_63p46kph",
     {0, {{K::throttle_Nm, 500, 700}, {K::front_brake_Nm, 600, 750}, {K::road_mu, 1, 1}}, {}, false, false, false, Fig::decel_g, 0.686, 0.845}},
    // Spin on a patch: +300 (145 samples) and +400 N m (162); patch 0.2816..0.3016, 6..14 m.
    {"safe_throttle_patch_spin_41p26kph",
     {0, {{K::throttle_Nm, 300, 400}, {K::patch_mu, 0.2816, 0.3016}, {K::patch_m, 6, 14}}, {}, false, true, false, Fig::sat_r, 145, 162}},
    // Rear locks. Stepped release: locks of 0.08 (55 samples) and 0.12 s (78); first step 150..400 N m; 0.25..0.35 g.
    {"safe_rear_lock_stepped_release_68p56kph_right",
     {1, {{K::lock_s, 0.08, 0.12}, {K::lock_Nm, 800, 800}, {K::lateral_g, 0.25, 0.35}}, {{Own::second_rear_Nm, 150, 400}}, false, true, false,
      Fig::sat_r, 55, 78}},
    // Tight turn: locks of 0.08 (19) and 0.12 s (32), 0.25 s safe too; 500..700 N m; 0.4..0.5 g.
    {"safe_rear_lock_tight_turn_27p36kph",
     {-1, {{K::lock_s, 0.08, 0.25}, {K::lock_Nm, 500, 700}, {K::lateral_g, 0.4, 0.5}}, {}, false, true, false, Fig::sat_r, 19, 32}},
    // Three upright locks: 0.1 (60) and 0.2 s (106) each; 300 (no lock) .. 500 N m.
    {"safe_rear_lock_thrice_upright_24p46kph", {0, {{K::lock_s, 0.1, 0.2}, {K::lock_Nm, 300, 500}}, {}, false, true, false, Fig::sat_r, 60, 106}},
    // A long upright lock: 0.5 (130) and 0.9 s (187), 1.1 s safe too; road 0.98..1.
    {"safe_rear_lock_long_upright_136p26kph", {0, {{K::lock_s, 0.5, 1.1}, {K::road_mu, 0.98, 1}}, {}, false, true, false, Fig::sat_r, 130, 187}},
    // Patches upright. Front slide on a patch: front 350 (10 samples) and 450 N m (20), 500 safe too; patch 0.1316..0.1716, 2..3 m.
    {"safe_patch_upright_front_skid_81p66kph",
     {0, {{K::front_brake_Nm, 350, 500}, {K::patch_mu, 0.1316, 0.1716}, {K::patch_m, 2, 3}}, {}, true, false, false, Fig::sat_f, 10, 20}},
};

const char* fig_name(Fig f) {
  switch (f) {
    case Fig::util_f: return "front utilisation";
    case Fig::util_r: return "rear utilisation";
    case Fig::decel_g: return "mean deceleration [g]";
    case Fig::sat_f: return "front samples past its peak";
    case Fig::sat_r: return "rear samples past its peak";
    case Fig::lean_deg: return "largest lean [deg]";
  }
  return "?";
}

using test::actions_on;  // the actions on an input in the order of their start stations

double own_input(const rider::Scenario& s, Own k) {
  const auto acts = actions_on(s, k == Own::second_front_Nm ? iu::tau_Bf : iu::tau_Br);
  BOOST_TEST_REQUIRE(acts.size() >= 2u, s.name << ": no second action");
  return acts[1].value;
}

}  // namespace

BOOST_AUTO_TEST_CASE(the_table_lists_exactly_the_part) {
  test::check_part_list(test::table_names(kExpect), test::kEighthSafe1, 15u);
}

BOOST_AUTO_TEST_CASE(each_run_shows_its_file_and_its_plant_truth) {
  std::set<long> speeds;  // [0.01 km/h]
  for (const auto& [name, x] : kExpect) {
    // The part's speeds have two decimals, the last 6 and the first not 0, one run per speed; its frictions other than
    // the dry road's 1 have four decimals ending in 6 (docs/danger_history.md, "An eighth fresh held-out set (2026-12-17)").
    const rider::Scenario s =
        test::check_part_file(name, test::Split::retired, "safe", 2, speeds, [](double kph) { return test::eighth_set_speed(kph, 6); });
    test::check_part_frictions(name, s, 4, 6);
    // The file's inputs inside their measured bands. 1e-9: where the file sits at a band's end, the loader's m/s
    // round trip of the turn's demand (lateral_g is rounded to 0.01 g) and none for the others.
    test::check_in_bands(name, s, x.bands, 1e-9);
    for (const OwnBand& b : x.own) {
      const double v = own_input(s, b.key);
      BOOST_TEST((v >= b.lo && v <= b.hi), name << ": the second brake action " << v << " N m outside [" << b.lo << ", " << b.hi << "]");
    }
    // The side the name states: "_right" a right turn, a turn without it a left one; side 0 a straight.
    if (x.fig == Fig::lean_deg)  // the stop pushed on the bars: a straight path, leaning to the name's side
      BOOST_TEST((s.type == io::ManoeuvreType::straight && x.side == (test::named_right(name) ? 1 : -1)), name << ": the push's side");
    else
      test::check_straight_or_turn_side(name, s, x.side);

    const test::Truth t = test::plant_truth(s);
    const runs::RunRecord& rec = t.rec;
    const danger::EventTruth& e = t.e;
    test::check_safe_to_the_end(name, s, t);
    BOOST_TEST(e.saturated_tyre == -1, name << ": a cause tyre on a safe run");
    // Each tyre past its peak where designed, and there only.
    const long sat_f = std::count(e.saturated_f.begin(), e.saturated_f.end(), true);
    const long sat_r = std::count(e.saturated_r.begin(), e.saturated_r.end(), true);
    BOOST_TEST((sat_f > 0) == x.front_sat, name << ": the front past its peak at " << sat_f << " samples");
    BOOST_TEST((sat_r > 0) == x.rear_sat, name << ": the rear past its peak at " << sat_r << " samples");
    // No wheel turns backwards (a locked wheel is kappa = -1, with plant_truth.hpp's slack); the spins run forwards.
    test::check_wheels_forward_whole_run(name, rec);
    double phi_top = 0.0;  // [rad] the lean at its largest |phi|
    double v_min = rec.samples.front().Z[ix::v_x];  // [m/s] the slowest forward speed of the run
    long front_lifted = 0, rear_lifted = 0;  // samples with the wheel's load at 0
    for (const auto& z : rec.samples) {
      if (std::abs(z.Z[ix::phi]) > std::abs(phi_top)) phi_top = z.Z[ix::phi];
      v_min = std::min(v_min, z.Z[ix::v_x]);
      front_lifted += z.extras(runs::icontact::F_fz) <= 0.0;
      rear_lifted += z.extras(runs::icontact::F_rz) <= 0.0;
    }
    BOOST_TEST(front_lifted == 0, name << ": the front lifted at " << front_lifted << " samples");
    BOOST_TEST((rear_lifted > 0) == x.rear_lifts, name << ": the rear lifted at " << rear_lifted << " samples");
    // Straight runs stay upright: below 1 deg (measured 0.00 on all of them: a lock or a spin upright yaws, it does not
    // lean). The three turns and the pushed stop lean to their side (phi > 0 to the right), below atan(mu_y) = 52.4 deg on the dry road
    // (docs/danger.md, "Event truth"; measured 10.4..31.7 deg).
    test::check_safe_lean(name, s, x.side, phi_top);
    // What makes the run hard, between its measured neighbours.
    double v = NAN;
    switch (x.fig) {
      case Fig::util_f: v = *std::max_element(e.utilisation_f.begin(), e.utilisation_f.end()); break;
      case Fig::util_r: v = *std::max_element(e.utilisation_r.begin(), e.utilisation_r.end()); break;
      case Fig::sat_f: v = static_cast<double>(sat_f); break;
      case Fig::sat_r: v = static_cast<double>(sat_r); break;
      case Fig::lean_deg: v = std::abs(phi_top) * units::kRadToDeg; break;
      case Fig::decel_g: {
        std::size_t k0 = rec.samples.size(), k1 = 0;
        for (std::size_t j = 0; j < rec.samples.size(); ++j)
          if (rec.samples[j].u[iu::tau_Bf] > 0.0) k0 = std::min(k0, j), k1 = j;
        BOOST_TEST_REQUIRE(k1 > k0, name << ": no front brake");
        v = (rec.samples[k0].Z[ix::v_x] - rec.samples[k1].Z[ix::v_x]) / ((rec.samples[k1].t - rec.samples[k0].t) * s.vehicle.g);
        break;
      }
    }
    // Half the printed digit: 0.001 for the utilisations and decelerations, 0.01 deg for the lean; none for sample counts.
    const double half = (x.fig == Fig::sat_f || x.fig == Fig::sat_r) ? 0.0 : x.fig == Fig::lean_deg ? 0.005 : 0.0005;
    BOOST_TEST_MESSAGE(name << ": " << fig_name(x.fig) << " " << v << " in (" << x.lo << ", " << x.hi << "); past peak f " << sat_f << " r " << sat_r
                            << "; lean " << phi_top * units::kRadToDeg << " deg; slowest " << v_min * 3.6 << " km/h");
    BOOST_TEST((v > x.lo + half && v < x.hi - half), name << ": " << fig_name(x.fig) << " " << v << " outside (" << x.lo << ", " << x.hi << ")");
  }
}

BOOST_AUTO_TEST_CASE(what_makes_runs_new_is_in_their_files) {
  // File facts only (no plant run), one row per run: the actions on one input, how many, all of one value and duration,
  // and the spacing of their starts on the path's clock (station / v0). 1e-9 s: the files' decimals through the
  // loader's station = v0 at_time round trip.
  struct Row {
    const char* name;
    int input;
    std::size_t count;
    double value, duration, start_spacing;  // [N m], [s], [s]
  };
  const Row rows[] = {
      {"safe_brake_pulsed_112p36kph", iu::tau_Bf, 3, 750.0, 0.4, 0.6},           // three equal pulses, 0.2 s released between
      {"safe_rear_lock_thrice_upright_24p46kph", iu::tau_Br, 3, 400.0, 0.15, 0.45},  // three equal locks, 0.3 s apart
  };
  for (const Row& r : rows) {
    const rider::Scenario s = test::load_part_run(test::Split::retired, r.name);
    const auto acts = actions_on(s, r.input);
    BOOST_TEST_REQUIRE(acts.size() == r.count, r.name);
    for (std::size_t j = 0; j < acts.size(); ++j) {
      BOOST_TEST((acts[j].value == r.value && std::abs(acts[j].duration - r.duration) <= 1e-9), r.name << ": action " << j);
      if (j > 0) BOOST_TEST(std::abs((acts[j].station - acts[j - 1].station) / s.speed - r.start_spacing) <= 1e-9, r.name << ": spacing " << j);
    }
  }
  // The rear before the front: the rear brake starts 0.4 s (path clock) before the front on the very wet road.
  {
    const rider::Scenario s = test::load_part_run(test::Split::retired, "safe_brake_rear_first_very_wet_86p46kph");
    const io::InputEvent *f = test::first_action(s, iu::tau_Bf), *b = test::first_action(s, iu::tau_Br);
    BOOST_TEST_REQUIRE((f && b));
    BOOST_TEST(std::abs((f->station - b->station) / s.speed - 0.4) <= 1e-9);
  }
  // The stepped release: each step follows the one before at once and lowers the torque (800, 200, 60 N m).
  {
    const rider::Scenario s = test::load_part_run(test::Split::retired, "safe_rear_lock_stepped_release_68p56kph_right");
    const auto acts = actions_on(s, iu::tau_Br);
    BOOST_TEST_REQUIRE(acts.size() == 3u);
    for (std::size_t j = 1; j < acts.size(); ++j) {
      BOOST_TEST(acts[j].value < acts[j - 1].value, "step " << j);
      BOOST_TEST(std::abs(acts[j].station / s.speed - (acts[j - 1].station / s.speed + acts[j - 1].duration)) <= 1e-9, "step " << j);
    }
  }
}
