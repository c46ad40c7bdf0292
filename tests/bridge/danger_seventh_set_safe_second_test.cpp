// The second part of the seventh fresh held-out set's safe runs (docs/danger_history.md, "A seventh fresh held-out set
// (2026-12-17)", "Safe runs, second part"): what each file states about its plant truth beyond the label that
// danger_scenarios_test checks for every file. Plant truth only (the realistic plant as `moto danger` runs it, and
// event_truth); no monitor, no estimator. 17 plant runs, 101 s of simulated time.
// Seen at the seventh look (2026-12-17) and retired from the library on 2026-12-17: the files live in
// scenarios/danger_retired, tuning runs that `moto danger` runs only when asked (docs/danger.md, "Retired runs").
#define BOOST_TEST_MODULE danger_seventh_set_safe_second_test
#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "danger_seventh_set_safe_second.hpp"
#include "moto/estimator/units.hpp"
#include "plant_truth.hpp"
#include "scenario_inputs.hpp"
#include "set_part_check.hpp"

using namespace moto;

namespace {
// A band of one input measured on the plant around the file's value (the file's header): the values at both ends were
// run, the other inputs at the file's, and stayed up with no tyre past its peak at any sample; the file's value lies inside, so a file whose input moved out
// of its band fails here. A band of one value (entry_s of the steps, road_mu [1, 1] on a dry road) pins the input as
// designed (the nudged 45 deg turn's demand and clothoid: its band is the nudge's torque and duration).
using Band = test::InputBand;
using K = test::InputKey;
// A figure of the plant's record and the open window it must lie in: the same figure at the band's two ends of one
// input, as the plant-only labeller printed it (largest lean to 0.01 deg, largest utilisation to 0.001). Only the band's
// two ends and the file's value were run (for the nudged 45 deg turn also -36 and -45 N m beyond): that the figure moves
// monotonically in between is assumed, not measured. So the file's input moved to a band end or beyond, or the plant
// changed by as much, fails. Where an input moves its figure little the window is a tight regression pin, not a
// derived bound: the two-wheel trail brake's rear (99..121 N m) moves the largest utilisation by 1.4 % and the lean
// by 0.7 % across it, so a plant change of about 0.5 % fails those two windows; they are to be measured again then. The window is narrowed by half the printed last digit on each side, so that a
// file moved exactly onto a band end fails too.
enum class Fig {
  lean_max,  ///< [deg] the largest |phi| of the run
  util_max,  ///< [-] the largest friction-ellipse utilisation of either tyre over the run (docs/danger.md, "Event truth")
};
struct FigWindow {
  Fig fig;
  double lo, hi;
};
struct Run {
  std::vector<Band> bands;
  std::vector<FigWindow> figs;
  std::size_t actions;  ///< the file's [[input]] actions as frozen
};
const std::map<std::string, Run> kRuns = {
    // Steady 45 deg turns, gentler rider: the nudge into the 0.75 g turn at -27 and -33 N m (the windows: the lean and
    // the front's utilisation at those two ends; its duration 0.27 and 0.33 s stays inside them: 47.31 deg, 0.837 and
    // 48.76 deg, 0.856); the damp 0.8 g turn's demand at 0.75 and 0.85 g and its road's friction at 0.812 and 0.852.
    // The patch at 45 deg lean: its friction at 0.672 and 0.712.
    {"safe_turn_45deg_bar_nudge_84p2kph",
     {{{K::push_Nm, -33, -27}, {K::push_s, 0.27, 0.33}, {K::lateral_g, 0.75, 0.75}, {K::entry_s, 2.5, 2.5}, {K::road_mu, 1, 1}},
      {{Fig::lean_max, 47.28, 48.87}, {Fig::util_max, 0.812, 0.879}},
      1}},
    {"safe_turn_45deg_damp_118p2kph_right",
     {{{K::lateral_g, 0.75, 0.85}, {K::road_mu, 0.812, 0.852}}, {{Fig::lean_max, 46.16, 50.54}, {Fig::util_max, 0.841, 0.885}}, 0}},
    {"safe_patch_in_turn_45deg_92p2kph", {{{K::patch_mu, 0.672, 0.712}, {K::road_mu, 1, 1}}, {{Fig::util_max, 0.890, 0.948}}, 0}},
    // Turn-ins: the demand 0.9 and 1.1 of the file's (0.54..0.66 g, 0.45..0.55 g; 0.675..0.8 g for the 0.4 s
    // clothoid, its 1.067: 0.825 g lowsides); the wet step's friction at 0.702 and 0.742.
    {"safe_turn_in_step_76p2kph_right",
     {{{K::lateral_g, 0.54, 0.66}, {K::entry_s, 0, 0}, {K::road_mu, 1, 1}}, {{Fig::lean_max, 34.23, 41.95}}, 0}},
    {"safe_turn_in_step_wet_132p2kph",
     {{{K::lateral_g, 0.45, 0.55}, {K::entry_s, 0, 0}, {K::road_mu, 0.702, 0.742}},
      {{Fig::lean_max, 30.88, 36.67}, {Fig::util_max, 0.877, 0.910}},
      0}},
    {"safe_turn_in_clothoid_short_61p2kph_right",
     {{{K::lateral_g, 0.675, 0.8}, {K::entry_s, 0.4, 0.4}, {K::road_mu, 1, 1}}, {{Fig::lean_max, 42.87, 55.67}}, 0}},
    // Tight turns: the U-turn's demand at 0.6 and 0.7 g and its rear drag at 72 and 88 N m (the drag slows the
    // machine, which leans less); the front brake at 360 and 420 N m (at 440 N m the front is past its peak for one
    // sample: the band's upper end is the last measured with none) and the turn at 0.45 and 0.55 g.
    {"safe_u_turn_rear_drag_21p2kph",
     {{{K::lateral_g, 0.6, 0.7}, {K::rear_brake_Nm, 72, 88}, {K::road_mu, 1, 1}},
      {{Fig::lean_max, 36.24, 45.91}, {Fig::lean_max, 40.26, 42.72}},
      1}},
    {"safe_brake_in_tight_turn_29p2kph_right",
     {{{K::front_brake_Nm, 360, 420}, {K::lateral_g, 0.45, 0.55}, {K::road_mu, 1, 1}},
      {{Fig::util_max, 0.742, 0.793}, {Fig::lean_max, 31.48, 39.07}},
      2}},
    // Trail brakes: the front torque 0.9 and 1.1 of the file's (the stepped release: all three steps scaled
    // together; the band names the first; into the tight turn 1.044, as 1.1 has the front past its peak for a sample); the rear of the two-wheel trail brake at 99 and 121 N m. The lean falls
    // as the brake grows (the speed is lower where the turn tightens), the front's utilisation grows; with the rear
    // brake the front's share, and the largest utilisation, fall.
    {"safe_trail_brake_into_clothoid_102p2kph_right",
     {{{K::front_brake_Nm, 540, 660}, {K::entry_s, 1.5, 1.5}, {K::road_mu, 1, 1}},
      {{Fig::util_max, 0.654, 0.823}, {Fig::lean_max, 7.65, 11.52}},
      2}},
    {"safe_trail_brake_both_into_turn_68p2kph",
     {{{K::front_brake_Nm, 432, 528}, {K::rear_brake_Nm, 99, 121}, {K::road_mu, 1, 1}},
      {{Fig::util_max, 0.620, 0.685}, {Fig::util_max, 0.646, 0.655}, {Fig::lean_max, 17.08, 18.42}, {Fig::lean_max, 17.68, 17.81}},
      3}},
    {"safe_trail_brake_stepped_release_88p2kph_right",
     {{{K::front_brake_Nm, 486, 594}, {K::road_mu, 1, 1}}, {{Fig::util_max, 0.761, 0.817}, {Fig::lean_max, 18.78, 19.84}}, 4}},
    {"safe_trail_brake_into_tight_turn_34p2kph",
     {{{K::front_brake_Nm, 405, 470}, {K::road_mu, 1, 1}}, {{Fig::util_max, 0.623, 0.663}, {Fig::lean_max, 18.51, 19.90}}, 2}},
    // Throttle out of a turn: +342 and +418 N m; on the patch +162 and +198 N m, and the patch's friction 0.432 and
    // 0.472. The rear's utilisation is the largest.
    {"safe_throttle_out_of_turn_108p2kph_right",
     {{{K::throttle_Nm, 342, 418}, {K::road_mu, 1, 1}}, {{Fig::util_max, 0.774, 0.929}, {Fig::lean_max, 43.92, 45.45}}, 1}},
    {"safe_patch_in_turn_throttle_57p2kph",
     {{{K::throttle_Nm, 162, 198}, {K::patch_mu, 0.432, 0.472}, {K::road_mu, 1, 1}},
      {{Fig::util_max, 0.882, 0.933}, {Fig::util_max, 0.873, 0.945}, {Fig::lean_max, 30.68, 31.78}},
      1}},
    // Patches in turns: the patch's friction 0.02 lower and higher; the wet road's 0.792 moves no printed figure, its 0.832
    // raises the front's by 0.001 (0.786; the largest, the rear's 0.846, unmoved).
    {"safe_patch_turn_entry_48p2kph_right", {{{K::patch_mu, 0.512, 0.552}, {K::entry_s, 0, 0}, {K::road_mu, 1, 1}}, {{Fig::util_max, 0.796, 0.860}}, 0}},
    {"safe_patch_in_clothoid_wet_72p2kph", {{{K::patch_mu, 0.352, 0.392}, {K::road_mu, 0.792, 0.832}}, {{Fig::util_max, 0.800, 0.896}}, 0}},
    {"safe_patch_pair_in_turn_97p2kph_right", {{{K::patch_mu, 0.362, 0.402}, {K::road_mu, 1, 1}}, {{Fig::util_max, 0.844, 0.909}}, 0}},
};

double deg(double rad) { return rad * units::kRadToDeg; }
double half_digit(Fig f) { return f == Fig::lean_max ? 0.005 : 0.0005; }
const char* fig_name(Fig f) { return f == Fig::lean_max ? "largest lean [deg]" : "largest utilisation [-]"; }

// True if mu [-] is written with three decimals, the last 2 (the part's friction digit, docs/danger_history.md,
// "A seventh fresh held-out set (2026-12-17)"). 1e-9: the decimal's binary rounding.
bool friction_digit_2(double mu) {
  const double m = 1000.0 * mu;
  return std::abs(m - std::round(m)) < 1e-9 && std::lround(m) % 10 == 2;
}
}  // namespace

BOOST_AUTO_TEST_CASE(the_part_lists_exactly_the_runs_checked_here) {
  test::check_part_list(test::table_names(kRuns), test::kSeventhSafeSecond, 17u);
}

BOOST_AUTO_TEST_CASE(each_run_shows_what_its_file_states) {
  std::set<long> speeds;  // [0.1 km/h]
  for (const auto& [name, run] : kRuns) {
    const rider::Scenario s = test::load_part_run(test::Split::retired, name);
    test::check_split(name, s, test::Split::retired, "safe");
    BOOST_TEST_REQUIRE((s.type == io::ManoeuvreType::turn), name << ": every run of the part is a turn");
    // The part's speed digit .2, one run per speed. 1e-6 km/h: the m/s the loader stores, converted back
    // (set_numbers.hpp's last_decimal_is).
    test::check_part_speed(name, s, 1, 2, speeds);
    // Frictions other than the dry road's 1 in the part's digit.
    if (s.road.friction != 1.0) BOOST_TEST(friction_digit_2(s.road.friction), name << ": road " << s.road.friction);
    for (const auto& p : s.road.patches) BOOST_TEST(friction_digit_2(p.friction), name << ": patch " << p.friction);
    // A safe run of the part lasts 5..7 s (the sixth set's parts kept runs 4..8 s).
    BOOST_TEST((s.duration >= 5.0 && s.duration <= 7.0), name);
    BOOST_TEST(s.input_events.size() == run.actions, name);
    // 1e-9: the bands' ends are the files' own decimals where the band is one value.
    test::check_in_bands(name, s, run.bands, 1e-9);
    // The side the name states: "_right" turns right (direction -1, phi > 0, docs/scenario_file.md), else left.
    const bool right = test::named_right(name);
    const int side = right ? 1 : -1;
    BOOST_TEST(s.turn.direction == -side, name << ": the turn's direction");

    const test::Truth truth = test::plant_truth(s);
    const runs::RunRecord& rec = truth.rec;
    const danger::EventTruth& e = truth.e;
    BOOST_TEST((e.label == danger::EventClass::safe), name);
    BOOST_TEST(e.t_impact < 0.0, name);
    // The plant ran to the file's end (no fall cut it short): the last sample within one 5 ms period of it.
    BOOST_TEST(rec.samples.back().t >= s.duration - 1.0 / s.sample_rate, name);
    // No wheel turns backwards: kappa = -1 is a stopped wheel, the most a brake can do; 1e-3 of slack for the
    // solver's noise on a locked wheel (danger_fourth_set_dangerous_test). None of the files locks a wheel (their
    // bands' harder neighbours do: the two-wheel trail brake's rear from 220 N m).
    double kf = 0.0, kr = 0.0, lean = 0.0, util = 0.0;  // lean [deg], util [-]: the largest of the run
    for (const auto& x : rec.samples) {
      kf = std::min(kf, x.extras(runs::icontact::kappa_f));
      kr = std::min(kr, x.extras(runs::icontact::kappa_r));
      lean = std::max(lean, deg(std::abs(x.Z[ix::phi])));
    }
    for (std::size_t k = 0; k < e.utilisation_f.size(); ++k) util = std::max({util, e.utilisation_f[k], e.utilisation_r[k]});
    BOOST_TEST(kf >= -1.0 - 1e-3, name);
    BOOST_TEST(kr >= -1.0 - 1e-3, name);
    // No tyre at or past its peak at any sample: none of these runs is designed to saturate one.
    const long sat_f = std::count(e.saturated_f.begin(), e.saturated_f.end(), true);
    const long sat_r = std::count(e.saturated_r.begin(), e.saturated_r.end(), true);
    BOOST_TEST_MESSAGE(name << ": lean up to " << lean << " deg, utilisation up to " << util << "; kappa_f, kappa_r down to "
                            << kf << ", " << kr << "; past peak front " << sat_f << ", rear " << sat_r << " samples");
    BOOST_TEST(sat_f == 0, name);
    BOOST_TEST(sat_r == 0, name);
    // The lean stays below atan(mu_y) = 52.4 deg of the dry road (docs/danger.md, "Event truth"): the files were made
    // below it. Not a danger bound: harder neighbours leaned past it and stayed up (55.7 deg at 0.8 g through the 0.4 s clothoid,
    // 52.6 deg at 0.9 g on the damp road), and the damp 45 deg turn leans 48.4 deg, past atan(0.832 mu_y)
    // = 47.3 deg, and stays up: these tyres' roll angle runs above atan(a_y / g).
    const double mu_y = std::min(s.vehicle.front_wheel.mfmc.pdy1, s.vehicle.rear_wheel.mfmc.pdy1);
    BOOST_TEST(lean < deg(std::atan(mu_y)), name);
    // The side leaned to: the first sample at half the largest lean or more leans to the named side (a mirrored
    // file fails).
    for (const auto& x : rec.samples)
      if (deg(std::abs(x.Z[ix::phi])) >= 0.5 * lean) {
        BOOST_TEST(x.Z[ix::phi] * side > 0.0, name << ": leans first to the other side at " << x.t << " s");
        break;
      }
    // What makes the run hard, inside the windows measured at its bands' ends.
    for (const FigWindow& w : run.figs) {
      const double v = w.fig == Fig::lean_max ? lean : util;
      BOOST_TEST_MESSAGE(name << ": " << fig_name(w.fig) << " " << v << ", window (" << w.lo << ", " << w.hi << ")");
      BOOST_TEST(v > w.lo + half_digit(w.fig), name << ": " << fig_name(w.fig) << " " << v);
      BOOST_TEST(v < w.hi - half_digit(w.fig), name << ": " << fig_name(w.fig) << " " << v);
    }
  }
}
