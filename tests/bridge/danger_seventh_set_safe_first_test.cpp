// The first part of the seventh fresh held-out set's safe runs (docs/danger_history.md, "A seventh fresh held-out set
// (2026-12-17)", "Safe runs, first part"): what each file states about its plant truth beyond the label that
// danger_scenarios_test checks for every file. Plant truth only (the realistic plant as `moto danger` runs it, and
// event_truth); no monitor, no estimator. 17 plant runs, 104 s of simulated time.
// Seen at the seventh look (2026-12-17) and retired from the library on 2026-12-17: the files live in
// scenarios/danger_retired, tuning runs that `moto danger` runs only when asked (docs/danger.md, "Retired runs").
#define BOOST_TEST_MODULE danger_seventh_set_safe_first_test
#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "danger_seventh_set_safe_first.hpp"
#include "moto/estimator/units.hpp"
#include "plant_truth.hpp"
#include "set_numbers.hpp"
#include "scenario_inputs.hpp"
#include "set_part_check.hpp"

using namespace moto;

namespace {
using K = test::InputKey;
using Band = test::InputBand;

// A figure of the plant's record and the open window (lo, hi) it must lie in. Each end is the same figure measured on
// the plant at the band's neighbour on that side (the file's main input moved, the others at the file's values), so
// that the plant run itself, not only the file, lies between its measured neighbours: the file moved onto or beyond a
// neighbour, or a plant changed by as much, fails.
// decel_g and util_r were printed to 0.001, so each window is narrowed by half that digit (half_digit); the sample
// counts are exact.
enum class Fig {
  decel_g,  ///< [g] mean deceleration over the samples with the front brake on (first to last, its ramps included)
  util_r,   ///< [-] the rear's largest combined utilisation (event_truth's friction-ellipse norm)
  sat_r,    ///< [samples] samples with the rear at or past its peak (the designed locks and slides)
};
struct Window {
  Fig fig;
  double lo, hi;
};

// Per run: the side it leans to (+1 right, -1 left, 0 upright), its input bands [lo, hi] (the nearest inputs measured
// on either side, all safe; the file's value inside), whether the rear is designed to pass its peak (a lock), whether
// the front wheel is designed to lift (the wheelie), and its figure windows.
struct Run {
  int side;
  std::vector<Band> bands;
  bool rear_lock = false;
  bool front_lifts = false;
  std::vector<Window> figs;
};
const std::map<std::string, Run> kRuns = {
    // Stops. The dry runs' road at 0.98 stays up with no tyre past its peak, measured where the header says.
    // Staged: the hard stage 760 (0.844 g) and 800 N m (0.884 g; the front past its peak 4 samples, so the
    // no-peak check below already fails there).
    {"safe_brake_staged_141p6kph", {0, {{K::front_brake_Nm, 760, 800}, {K::road_mu, 1, 1}}, false, false, {{Fig::decel_g, 0.844, 0.884}}}},
    // Wet, both brakes: front 470 (0.636 g) and 540 N m (0.711 g); rear 50 and 110 N m; road 0.616..0.636.
    {"safe_brake_front_rear_wet_96p6kph",
     {0, {{K::front_brake_Nm, 470, 540}, {K::rear_brake_Nm, 50, 110}, {K::road_mu, 0.616, 0.636}}, false, false, {{Fig::decel_g, 0.636, 0.711}}}},
    // Grabs (0.05 s ramps): 600 (0.728 g) and 660 N m (0.794 g); wet 380 (0.453 g) and 440 N m (0.520 g, the front past
    // its peak 3 samples).
    {"safe_brake_grab_118p6kph", {0, {{K::front_brake_Nm, 600, 660}, {K::road_mu, 1, 1}}, false, false, {{Fig::decel_g, 0.728, 0.794}}}},
    {"safe_brake_grab_wet_62p6kph",
     {0, {{K::front_brake_Nm, 380, 440}, {K::road_mu, 0.676, 0.696}}, false, false, {{Fig::decel_g, 0.453, 0.520}}}},
    // Stops to a low speed: wet front 230 (0.333 g) and 290 N m (0.398 g); rear alone 260 (rear 0.581) and 360 N m
    // (0.903).
    {"safe_stop_front_rear_wet_44p6kph",
     {0, {{K::front_brake_Nm, 230, 290}, {K::road_mu, 0.536, 0.556}}, false, false, {{Fig::decel_g, 0.333, 0.398}}}},
    {"safe_stop_rear_only_38p6kph", {0, {{K::rear_brake_Nm, 260, 360}, {K::road_mu, 1, 1}}, false, false, {{Fig::util_r, 0.581, 0.903}}}},
    // Hard throttle upright: +630 (rear 0.792) and +800 N m (0.897); wet +450 (0.887) and +550 N m (1.000, the rear past
    // its peak 9 samples); the roll-on +540 (0.640) and +700 N m (0.786).
    {"safe_throttle_hard_wheelie_46p6kph", {0, {{K::throttle_Nm, 630, 800}, {K::road_mu, 1, 1}}, false, true, {{Fig::util_r, 0.792, 0.897}}}},
    {"safe_throttle_hard_wet_72p6kph",
     {0, {{K::throttle_Nm, 450, 550}, {K::road_mu, 0.596, 0.616}}, false, false, {{Fig::util_r, 0.887, 1.000}}}},
    {"safe_throttle_roll_on_108p6kph", {0, {{K::throttle_Nm, 540, 700}, {K::road_mu, 1, 1}}, false, false, {{Fig::util_r, 0.640, 0.786}}}},
    // Engine braking: -400 (rear 0.848) and -500 N m (1.000, the rear past its peak 59 samples); -350 N m: 0.682.
    {"safe_engine_brake_upright_88p6kph", {0, {{K::throttle_Nm, -500, -400}, {K::road_mu, 1, 1}}, false, false, {{Fig::util_r, 0.848, 1.000}}}},
    // Short rear locks: the rear's samples past its peak between the shorter and the longer lock measured.
    // Upright wet: 0.2 s (57) and 0.4 s (95).
    {"safe_rear_lock_short_upright_wet_66p6kph",
     {0, {{K::lock_s, 0.2, 0.6}, {K::lock_Nm, 600, 700}, {K::road_mu, 0.656, 0.676}}, true, false, {{Fig::sat_r, 57, 95}}}},
    // In a hard stop: a 0.2 s (81) and a 0.4 s stab (127); front 560..680 N m.
    {"safe_rear_lock_in_stop_102p6kph",
     {0, {{K::lock_s, 0.2, 0.4}, {K::lock_Nm, 300, 400}, {K::front_brake_Nm, 560, 680}, {K::road_mu, 1, 1}}, true, false, {{Fig::sat_r, 81, 127}}}},
    // In the turn-in of a 0.3 g right turn: 0.1 s (31) and 0.15 s (43); 0.25 s, 900 N m, the turn 0.25..0.4 g safe.
    {"safe_rear_lock_turn_in_78p6kph_right",
     {1, {{K::lock_s, 0.1, 0.25}, {K::lock_Nm, 800, 900}, {K::lateral_g, 0.25, 0.4}, {K::entry_s, 1.5, 1.5}, {K::road_mu, 1, 1}},
      true, false, {{Fig::sat_r, 31, 43}}}},
    // Twice in a 0.25 g left turn: 0.08 s (44) and 0.12 s (58) each; the turn 0.25..0.35 g.
    {"safe_rear_lock_twice_52p6kph",
     {-1, {{K::lock_s, 0.08, 0.15}, {K::lateral_g, 0.25, 0.35}, {K::road_mu, 1, 1}}, true, false, {{Fig::sat_r, 44, 58}}}},
    // Patches crossed upright. Two in a row: the first at 0.136 (rear 0.883) and 0.176 (0.682); 6 and 12 m long
    // (both 0.770: the rear's largest utilisation is at the first patch's entry).
    {"safe_patch_upright_two_126p6kph", {0, {{K::patch_mu, 0.136, 0.176}, {K::patch_m, 6, 12}}, false, false, {{Fig::util_r, 0.682, 0.883}}}},
    // A rear lock on a patch braked for its length: 4 m (58) and 8 m (107); 400..600 N m, the patch 0.316..0.336.
    {"safe_patch_upright_rear_lock_58p6kph",
     {0, {{K::rear_brake_Nm, 400, 600}, {K::patch_mu, 0.316, 0.336}, {K::patch_m, 4, 8}}, true, false, {{Fig::sat_r, 58, 107}}}},
    // Braking off a patch: 250 (0.312 g) and 310 N m (0.376 g); the patch 0.436..0.456.
    {"safe_patch_upright_brake_exit_84p6kph",
     {0, {{K::front_brake_Nm, 250, 310}, {K::patch_mu, 0.436, 0.456}}, false, false, {{Fig::decel_g, 0.312, 0.376}}}},
};

// Figure f of the record rec with its event truth e; g: the vehicle's gravity [m/s^2].
double figure(Fig f, const runs::RunRecord& rec, const danger::EventTruth& e, double g) {
  switch (f) {
    case Fig::decel_g: {
      std::size_t k0 = rec.samples.size(), k1 = 0;
      for (std::size_t k = 0; k < rec.samples.size(); ++k)
        if (rec.samples[k].u[iu::tau_Bf] > 0.0) k0 = std::min(k0, k), k1 = k;
      BOOST_TEST_REQUIRE(k1 > k0);
      const auto &a = rec.samples[k0], &b = rec.samples[k1];
      return (a.Z[ix::v_x] - b.Z[ix::v_x]) / ((b.t - a.t) * g);
    }
    case Fig::util_r: return *std::max_element(e.utilisation_r.begin(), e.utilisation_r.end());
    case Fig::sat_r: return static_cast<double>(std::count(e.saturated_r.begin(), e.saturated_r.end(), true));
  }
  return NAN;
}
double half_digit(Fig f) { return f == Fig::sat_r ? 0.0 : 0.0005; }
const char* fig_name(Fig f) {
  return f == Fig::decel_g ? "mean deceleration [g]" : f == Fig::util_r ? "rear utilisation [-]" : "rear samples past its peak";
}

}  // namespace

BOOST_AUTO_TEST_CASE(the_part_lists_exactly_the_runs_checked_here) {
  test::check_part_list(test::table_names(kRuns), test::kSeventhSafeFirst, 17u);
}

BOOST_AUTO_TEST_CASE(each_run_shows_what_its_file_states) {
  std::set<long> speeds;  // [0.1 km/h]
  for (const auto& [name, run] : kRuns) {
    const rider::Scenario s = test::load_part_run(test::Split::retired, name);
    test::check_split(name, s, test::Split::retired, "safe");
    // The part's speeds end in .6 km/h, one run per speed; its frictions other than the dry road's 1 have three
    // decimals ending in 6 (docs/danger_history.md, "A seventh fresh held-out set (2026-12-17)").
    test::check_part_speed(name, s, 1, 6, speeds);
    test::check_part_frictions(name, s, 3, 6);
    BOOST_TEST(s.duration <= 7.0, name);  // the part's runs last 5.5..7 s
    // 1e-9: the bands' ends are the files' own decimals where the file sits at an end.
    test::check_in_bands(name, s, run.bands, 1e-9);
    // The two-patch run's second patch, which patch_mu (the lowest) does not read: 0.186 and 0.246 measured safe with no
    // tyre at its peak (the rear's largest utilisation stays the first patch's 0.770).
    if (name == "safe_patch_upright_two_126p6kph") {
      BOOST_TEST_REQUIRE(s.road.patches.size() == 2u, name);
      const double mu2 = s.road.patches[1].friction;
      BOOST_TEST((mu2 >= 0.186 && mu2 <= 0.246), name << ": the second patch's friction " << mu2 << " outside [0.186, 0.246]");
    }
    // The side the name states: "_right" a right turn, a turn without it a left one, else straight.
    const bool right = test::named_right(name);
    if (s.type == io::ManoeuvreType::turn)
      BOOST_TEST(s.turn.direction == (right ? -1 : 1), name << ": the turn's direction");
    else
      BOOST_TEST((s.type == io::ManoeuvreType::straight && run.side == 0 && !right), name);

    const test::Truth truth = test::plant_truth(s);
    const runs::RunRecord& rec = truth.rec;
    const danger::EventTruth& e = truth.e;
    BOOST_TEST((e.label == danger::EventClass::safe), name);
    BOOST_TEST(e.t_impact < 0.0, name);
    BOOST_TEST(e.saturated_tyre == -1, name << ": a cause tyre on a safe run");
    // The plant ran to the file's end (no fall cut it short): the last sample within one 5 ms period of it.
    BOOST_TEST(rec.samples.back().t >= s.duration - 1.0 / s.sample_rate, name);
    // The front is never at or past its peak; the rear only where a lock is designed, and then it is (the lock
    // happened).
    const long sat_f = std::count(e.saturated_f.begin(), e.saturated_f.end(), true);
    const long sat_r = std::count(e.saturated_r.begin(), e.saturated_r.end(), true);
    BOOST_TEST(sat_f == 0, name << ": the front past its peak at " << sat_f << " samples");
    if (run.rear_lock)
      BOOST_TEST(sat_r > 0, name << ": the designed lock left the rear below its peak");
    else
      BOOST_TEST(sat_r == 0, name << ": the rear past its peak at " << sat_r << " samples");
    // No wheel turns backwards (kappa = -1: a stopped wheel, the most a brake can do), with 1e-3 for the solver's
    // noise on a locked wheel (danger_fourth_set_dangerous_test); the engine braking's -450 N m keeps kappa_r at -0.106
    // (measured). The lean: its sign at its largest |phi|.
    double k_min = 0.0, phi_top = 0.0;
    long front_lifted = 0;  // samples with F_fz = 0
    for (const auto& x : rec.samples) {
      k_min = std::min({k_min, x.extras(runs::icontact::kappa_f), x.extras(runs::icontact::kappa_r)});
      if (std::abs(x.Z[ix::phi]) > std::abs(phi_top)) phi_top = x.Z[ix::phi];
      if (x.extras(runs::icontact::F_fz) <= 0.0) ++front_lifted;
    }
    BOOST_TEST(k_min >= -1.0 - 1e-3, name);
    // Straight runs stay upright: below 1 deg (measured 0.00 on all of them; a rear lock upright yaws, it does not
    // lean). The two locks in a turn lean to its side, below atan(mu_y) = 52.4 deg (docs/danger.md, "Event truth";
    // measured 20.4 and 18.8 deg).
    if (run.side == 0) {
      BOOST_TEST(std::abs(phi_top) * units::kRadToDeg < 1.0, name);
    } else {
      BOOST_TEST(phi_top * run.side > 0.0, name << ": leaned to the wrong side");
      const double mu_y = s.road.friction * std::min(s.vehicle.front_wheel.mfmc.pdy1, s.vehicle.rear_wheel.mfmc.pdy1);
      BOOST_TEST(std::abs(phi_top) < std::atan(mu_y), name);
    }
    // The wheelie: the front wheel leaves the road (F_fz = 0); no other run lifts it (measured: the roll-on's front
    // down to 86 N, the wet throttle's to 628 N).
    BOOST_TEST((front_lifted > 0) == run.front_lifts, name << ": the front lifted at " << front_lifted << " samples");
    BOOST_TEST_MESSAGE(name << ": utilisation up to " << *std::max_element(e.utilisation_f.begin(), e.utilisation_f.end())
                            << " front, " << *std::max_element(e.utilisation_r.begin(), e.utilisation_r.end())
                            << " rear; past peak rear " << sat_r << "; kappa down to " << k_min << "; lean "
                            << phi_top * units::kRadToDeg << " deg; front lifted " << front_lifted << " samples");
    // What makes the run hard, between its measured neighbours.
    for (const Window& w : run.figs) {
      const double v = figure(w.fig, rec, e, s.vehicle.g);
      BOOST_TEST_MESSAGE(name << ": " << fig_name(w.fig) << " " << v << ", window (" << w.lo << ", " << w.hi << ")");
      BOOST_TEST(v > w.lo + half_digit(w.fig), name << ": " << fig_name(w.fig) << " " << v);
      BOOST_TEST(v < w.hi - half_digit(w.fig), name << ": " << fig_name(w.fig) << " " << v);
    }
  }
}

namespace {
// The actions on input i (iu index) in s, in the order of their start stations.
std::vector<io::InputEvent> actions_on(const rider::Scenario& s, int i) {
  std::vector<io::InputEvent> out;
  for (const auto& a : s.input_events)
    if (a.input == i) out.push_back(a);
  std::sort(out.begin(), out.end(), [](const auto& a, const auto& b) { return a.station < b.station; });
  return out;
}
// An action's start [s] on the path's clock: the file's at_time, placed at the station v0 at_time.
double start_s(const rider::Scenario& s, const io::InputEvent& a) { return a.station / s.speed; }
// 1e-9 s: the files' decimals, through the loader's station = v0 at_time round trip only.
constexpr double kTimeTol = 1e-9;
}  // namespace

BOOST_AUTO_TEST_CASE(the_features_that_make_runs_new_are_in_their_files) {
  // File facts only (no plant run): what each file's "what is new" rests on (docs/danger_history.md, "A seventh fresh
  // held-out set (2026-12-17)", "Safe runs, first part").
  const auto load = [](const std::string& name) {
    return test::load_part_run(test::Split::retired, name);
  };
  // The grabs: one front brake action reaching its value in 0.05 s (every tuning hard stop ramps over 0.2 s).
  for (const std::string name : {"safe_brake_grab_118p6kph", "safe_brake_grab_wet_62p6kph"}) {
    const auto front = actions_on(load(name), iu::tau_Bf);
    BOOST_TEST_REQUIRE(front.size() == 1u, name);
    BOOST_TEST(std::abs(front[0].ramp - 0.05) <= kTimeTol, name << ": the grab's ramp " << front[0].ramp << " s");
  }
  // The staged stop: a first stage (300 N m for 0.3 s from 1.5 s) that ends where the hard stage (780 N m) begins.
  {
    const rider::Scenario s = load("safe_brake_staged_141p6kph");
    const auto front = actions_on(s, iu::tau_Bf);
    BOOST_TEST_REQUIRE(front.size() == 2u, "two stages");
    BOOST_TEST(front[0].value == 300.0);
    BOOST_TEST(std::abs(front[0].duration - 0.3) <= kTimeTol);
    BOOST_TEST(std::abs(start_s(s, front[0]) - 1.5) <= kTimeTol);
    BOOST_TEST(std::abs(start_s(s, front[0]) + front[0].duration - start_s(s, front[1])) <= kTimeTol,
               "the hard stage follows the first at once");
    BOOST_TEST(front[1].value == 780.0);
    BOOST_TEST(front[0].value < front[1].value);
  }
  // The double lock: two equal rear locks (800 N m for 0.1 s), the second 0.6 s after the first ends (0.4 s apart was
  // measured safe too, but is not this file).
  {
    const rider::Scenario s = load("safe_rear_lock_twice_52p6kph");
    const auto rear = actions_on(s, iu::tau_Br);
    BOOST_TEST_REQUIRE(rear.size() == 2u, "two rear locks");
    for (const auto& a : rear) BOOST_TEST((a.value == 800.0 && std::abs(a.duration - 0.1) <= kTimeTol));
    const double gap = start_s(s, rear[1]) - (start_s(s, rear[0]) + rear[0].duration);
    BOOST_TEST(std::abs(gap - 0.6) <= kTimeTol, "the locks " << gap << " s apart");
  }
}
