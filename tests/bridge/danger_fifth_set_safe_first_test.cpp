// The first safe half of the fifth fresh held-out set (docs/danger_history.md, "A fifth fresh held-out set
// (2026-12-16)", "Safe runs, first half"): the facts each file states about its plant truth, beyond the
// label that danger_scenarios_test checks for every file. Plant truth only (the realistic plant as
// `moto danger` runs it, and event_truth); no monitor, no estimator. 16 plant runs, 115 s of simulated
// time: 11.5 s of CPU (measured).
// Seen at the fifth look (2026-12-16), a tuning run until it was retired from the library on 2026-12-18: the files
// live in scenarios/danger_retired, tuning runs that `moto danger` runs only when asked (docs/danger.md, "Retired
// runs"). danger_scenarios_test reads the library only now: the label of each retired file is this test's to check.
#define BOOST_TEST_MODULE danger_fifth_set_safe_first_test
#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <string>
#include <vector>

#include "danger_fifth_set_safe_first.hpp"
#include "moto/estimator/units.hpp"
#include "plant_truth.hpp"
#include "set_part_check.hpp"

using namespace moto;

namespace {
// What makes each run hard, measured on the run itself, and the window it must lie in.
//  - lean_max: the largest |phi| of the run [deg]. It grows with the manoeuvre's demand (the rider
//    leans to the path's lateral acceleration; the throttle out of a turn raises the speed and with it
//    the lean), so the window is the largest leans of the nearest inputs measured on either side of the
//    file's (its band, docs/danger_history.md): the file's input moved to a measured neighbour or beyond, or the
//    plant changed by as much, fails here.
//  - lean_late: the lean over the run's last 2 s [deg], both its least and its largest value within
//    the window (a steady turn: the window bounds the steady lean from both sides).
//  - decel: the mean deceleration [g] over the samples with the front brake applied (its ramp
//    included), the first to the last such sample: the braking runs' demand.
// A run braked in a turn has two demands, the brake and the turn: its deceleration does not pin the
// turn (a 0.45 g turn instead of 0.4 g still brakes at 0.609 g, measured), so such a run also has a
// window on its largest lean, from the turn's neighbours.
enum class Measure { lean_max, lean_late, decel };
constexpr double kNone = std::numeric_limits<double>::infinity();
struct Band {
  Measure m;
  double lo, hi;                               // the open window of m [deg or g]; see each run
  double lean_lo = -kNone, lean_hi = kNone;    // the open window of the largest |phi| [deg]; none by default
};
const std::map<std::string, Band> kRuns = {
    // 0.9 g straight-line braking nearly to a stop: at least 0.9 g, the demand the set asks for (measured
    // 0.913 g; 760 N m gives 0.891 g and fails); 800 N m gives 0.935 g with the front past its peak.
    {"safe_brake_09g_134kph", {Measure::decel, 0.9, 0.935}},
    // Wet stop (0.77): above 580 N m's 0.678 g (measured 0.721 g). No upper bound from the deceleration:
    // 700 N m and more lock the front, whose deceleration drops (0.563 g); the no-peak check catches it.
    {"safe_brake_wet_104kph", {Measure::decel, 0.678, kNone}},
    // About 45 deg over the last 2 s (measured 44.8..45.2 deg). The steady lean grows by about 0.4 deg
    // per 0.01 g (0.76 g: 44.4..44.8 deg, 0.8 g: 46.0..46.4 deg, measured), so about 0.03 g more (the top
    // at 46 deg) or about 0.02 g less (the bottom at 44 deg) fails.
    {"safe_turn_45deg_114kph_right", {Measure::lean_late, 44.0, 46.0}},
    // Steady wet turn: above 0.35 g's steady 22.2 deg and below 0.45 g's least late lean, 25.7 deg (it
    // swings there, to 30.1 deg; measured 24.7..25.5 deg).
    {"safe_turn_wet_32kph", {Measure::lean_late, 22.2, 25.7}},
    // Slaloms, the offset's neighbours -10 and +12 % (+12 %: at least 0.05 g more on the path):
    // 0.81 and 1.01 m (18.6, 23.3 deg; measured 20.7); 1.35 and 1.68 m (26.5, 32.0; measured 29.1);
    // 2.16 and 2.69 m (23.9, 29.0; measured 26.3). The period's -10 % gives more lean than the
    // window's top in each (25.6, 33.0, 32.8 deg, measured), +10 % less than its bottom (17.7, 24.2,
    // 23.1 deg), so a period moved by 10 % fails too.
    {"safe_slalom_wet_26kph_right", {Measure::lean_max, 18.6, 23.3}},
    {"safe_slalom_98kph", {Measure::lean_max, 26.5, 32.0}},
    {"safe_slalom_146kph_right", {Measure::lean_max, 23.9, 29.0}},
    // Lane changes, the duration's neighbours: 1.85 and 1.75 s (36.7, 41.7 deg; measured 39.0);
    // 2.1 and 1.8 s (33.7, 42.7; measured 39.5); 1.8 and 1.65 s (30.3, 34.7; measured 33.7);
    // 2.0 and 1.8 s (27.1, 33.1; measured 29.7).
    {"safe_lane_change_122kph_right", {Measure::lean_max, 36.7, 41.7}},
    {"safe_lane_change_148kph", {Measure::lean_max, 33.7, 42.7}},
    {"safe_lane_change_wet_136kph", {Measure::lean_max, 30.3, 34.7}},
    {"safe_lane_change_wet_106kph_right", {Measure::lean_max, 27.1, 33.1}},
    // Throttle out of a turn: +150 and +250 N m (41.1, 51.3 deg; measured 46.0); +270 and +330 N m
    // (-10, +10 %: 31.9, 36.4 deg; measured 34.1; the turn's 0.2 and 0.3 g give 27.3 and 41.2 deg,
    // outside too).
    {"safe_throttle_out_of_turn_28kph", {Measure::lean_max, 41.1, 51.3}},
    {"safe_throttle_exit_wet_24kph_right", {Measure::lean_max, 31.9, 36.4}},
    // Turn-in by a curvature step: 0.7 and 0.8 g overshoot to 46.4 and 53.6 deg (measured 49.5).
    {"safe_turn_in_dry_140kph", {Measure::lean_max, 46.4, 53.6}},
    // Trail brakes into a turn: 400 and 600 N m (0.523, 0.731 g; measured 0.615); 350 and 550 N m
    // (0.476, 0.669 g; measured 0.579). Their largest lean, the turn's neighbours -0.05 and +0.05 g:
    // 0.35 and 0.45 g (18.9, 22.3 deg; measured 21.0); 0.3 and 0.4 g (17.1, 21.8 deg; measured 19.6).
    {"safe_trail_brake_into_turn_138kph_right", {Measure::decel, 0.523, 0.731, 18.9, 22.3}},
    {"safe_trail_brake_into_turn_wet_144kph", {Measure::decel, 0.476, 0.669, 17.1, 21.8}},
};

// The measure m of a run's record rec [deg or g]; g: the vehicle's gravity [m/s^2]; late_lo, if not
// null: receives the least |phi| over the last 2 s [deg] for lean_late (infinity for lean_max; not
// written for decel).
double measure(Measure m, const runs::RunRecord& rec, double g, double* late_lo) {
  double hi = 0.0, lo = kNone;
  const double t_end = rec.samples.back().t;
  if (m == Measure::decel) {
    std::vector<std::size_t> braking;
    for (std::size_t k = 0; k < rec.samples.size(); ++k)
      if (rec.samples[k].u[iu::tau_Bf] > 0.0) braking.push_back(k);
    BOOST_REQUIRE(braking.size() > 1);
    const auto& a = rec.samples[braking.front()];
    const auto& b = rec.samples[braking.back()];
    return (a.Z[ix::v_x] - b.Z[ix::v_x]) / (b.t - a.t) / g;
  }
  for (const auto& x : rec.samples) {
    const double phi = std::abs(x.Z[ix::phi]) * units::kRadToDeg;
    if (m == Measure::lean_max) hi = std::max(hi, phi);
    if (m == Measure::lean_late && x.t >= t_end - 2.0) hi = std::max(hi, phi), lo = std::min(lo, phi);
  }
  if (late_lo) *late_lo = lo;
  return hi;
}
}  // namespace

BOOST_AUTO_TEST_CASE(the_list_is_the_files) {
  // The part's list (danger_fifth_set_safe_first.hpp) and this test's table name the same 16 runs.
  BOOST_TEST(test::kFifthSafeFirst.size() == 16u);
  for (const auto& n : test::kFifthSafeFirst) BOOST_TEST(kRuns.count(n) == 1u, n);
  BOOST_TEST(kRuns.size() == test::kFifthSafeFirst.size());
}

BOOST_AUTO_TEST_CASE(each_run_shows_what_its_file_states) {
  for (const auto& [name, band] : kRuns) {
    const rider::Scenario s = test::load_part_run(test::Split::retired, name);
    test::check_split(name, s, test::Split::retired, "safe");
    // The part's speed class (docs/danger_history.md, "A fifth fresh held-out set (2026-12-16)"): twice the speed
    // in km/h is 0 or 1 modulo 4, in 0.5 km/h steps (so that no held-out safe run of the other half
    // shares it). 1e-6 km/h: the m/s the loader stores, converted back.
    const double two_kph = 2.0 * s.speed * 3.6;
    BOOST_TEST(std::abs(two_kph - std::round(two_kph)) < 1e-6, name);
    const long c = std::lround(two_kph) % 4;
    BOOST_TEST((c == 0 || c == 1), name << ": twice the speed " << two_kph << " km/h is " << c << " mod 4");

    const test::Truth truth = test::plant_truth(s);
    const runs::RunRecord& rec = truth.rec;
    const danger::EventTruth& e = truth.e;
    BOOST_TEST((e.label == danger::EventClass::safe), name);
    // No tyre at or past its peak at any sample: none of these runs is designed to saturate one, so
    // a saturation would be an event that was not designed (a burnout after a stop, a slide at a
    // brake's release, the front locked on the wet road).
    const auto n_f = std::count(e.saturated_f.begin(), e.saturated_f.end(), true);
    const auto n_r = std::count(e.saturated_r.begin(), e.saturated_r.end(), true);
    BOOST_TEST(n_f == 0, name << ": the front past its peak at " << n_f << " samples");
    BOOST_TEST(n_r == 0, name << ": the rear past its peak at " << n_r << " samples");
    // No wheel turns backwards: kappa = -1 is a stopped wheel, the limit of a brake (it only slows a
    // wheel); 1e-3 of slack for the solver's noise on a locked wheel (danger_fourth_set_dangerous_test).
    double kf = 0.0, kr = 0.0;
    for (const auto& x : rec.samples) {
      kf = std::min(kf, x.extras(runs::icontact::kappa_f));
      kr = std::min(kr, x.extras(runs::icontact::kappa_r));
    }
    BOOST_TEST(kf >= -1.0 - 1e-3, name);
    BOOST_TEST(kr >= -1.0 - 1e-3, name);
    // What makes the run hard, inside its measured band.
    double late_lo = 0.0;
    const double v = measure(band.m, rec, s.vehicle.g, &late_lo);
    BOOST_TEST_MESSAGE(name << ": " << (band.m == Measure::decel ? "mean deceleration " : "lean ") << v
                            << (band.m == Measure::lean_late ? " deg at most over the last 2 s, least " : "")
                            << (band.m == Measure::lean_late ? std::to_string(late_lo) : std::string())
                            << "; window (" << band.lo << ", " << band.hi << "); kappa_f, kappa_r down to " << kf
                            << ", " << kr);
    BOOST_TEST(v < band.hi, name);
    BOOST_TEST((band.m == Measure::lean_late ? late_lo : v) > band.lo, name);
    if (band.lean_lo > -kNone || band.lean_hi < kNone) {
      const double lean = measure(Measure::lean_max, rec, s.vehicle.g, nullptr);
      BOOST_TEST_MESSAGE(name << ": lean " << lean << " deg at most; window (" << band.lean_lo << ", "
                              << band.lean_hi << ")");
      BOOST_TEST(lean > band.lean_lo, name);
      BOOST_TEST(lean < band.lean_hi, name);
    }
  }
}
