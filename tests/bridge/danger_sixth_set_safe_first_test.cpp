// The first part of the sixth fresh held-out set's safe runs (docs/danger_history.md, "A sixth fresh held-out set
// (2026-12-16)", "Safe runs, first part"): what each file states about its plant truth beyond the label that
// danger_scenarios_test checks for every file. Plant truth only (the realistic plant as `moto danger` runs it, and
// event_truth); no monitor, no estimator. 17 plant runs, 116 s of simulated time.
// Seen at the sixth look (2026-12-16) and retired from the library on 2026-12-17: the files live in
// scenarios/danger_retired, tuning runs that `moto danger` runs only when asked (docs/danger.md, "Retired runs").
// danger_scenarios_test reads the library only now: the label of each retired file is this test's to check.
#define BOOST_TEST_MODULE danger_sixth_set_safe_first_test
#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "danger_sixth_set_safe_first.hpp"
#include "moto/estimator/units.hpp"
#include "plant_truth.hpp"
#include "set_part_check.hpp"

using namespace moto;

namespace {
// The part's speed list [km/h] (docs/danger_history.md, "A sixth fresh held-out set (2026-12-16)": class A from 36 km/h up
// and the free half-km/h speeds below 36 km/h, shared with the fall part).
const double kSpeedList[] = {36.5,  39.5,  42.5,  45.5,  49.5,  52.5,  55.5,  58.5,  61.5,  64.5,  67.5,  70.5,  74.5,
                             77.5,  81.5,  85.5,  88.5,  91.5,  94.5,  97.5,  100.5, 103.5, 106.5, 109.5, 112.5, 115.5,
                             118.5, 120.5, 123,   125,   127.5, 129.5, 131.5, 134.5, 137,   139.5, 141.5, 143.5, 146.5,
                             148.5, 14.5,  16.5,  18.5,  24.5,  26.5,  27.5,  28.5,  29.5,  30.5,  31.5,  32.5,  33.5,
                             34.5,  35.5};

// A file input whose band the file's header states; the file's value must lie in [lo, hi], the nearest values
// measured on either side (all safe). Inside the two dry stops' bands the front already passes its peak short of the
// upper edge (from 800 N m at 123 km/h, from 780 N m at 85.5 km/h): a file moved there fails the no-tyre-past-its-peak
// check below, and the deceleration window is the sharper check.
enum class In {
  front_Nm,     ///< [N m] value of the first front brake action
  rear_Nm,      ///< [N m] value of the first rear brake action
  add_Nm,       ///< [N m] value of the first throttle action added to the rider's
  lateral_g,    ///< [g] v0^2 / (g R) of the turn, rounded to 0.01 g (below)
  road_mu,      ///< [-] lambda_mu of the whole road
};
struct InBand {
  In in;
  double lo, hi;
};
// A figure of the plant's record and the open window it must lie in: the same figure measured at the nearest inputs
// of the band on either side, as the plant-only labeller printed it (to 0.001 g, 0.01 deg; the figure grows with that
// input, so the file's input moved to a neighbour or beyond, or a plant changed by as much, fails here). The window
// is narrowed by half the printed figure's last digit on each side (kHalfDigit), so that a file moved exactly onto a
// neighbour, whose figure lies within that half digit of the printed one, fails too.
enum class Fig {
  decel_g,      ///< [g] mean deceleration over the samples with the front brake on (first to last, its ramp included)
  lean_max,     ///< [deg] the largest |phi| of the run
  lean_late,    ///< [deg] the mean |phi| over the run's last 2 s (a steady turn's lean; its swing averages out)
};
struct FigWindow {
  Fig fig;
  double lo, hi;
};
struct Run {
  int side;  ///< +1 a right turn (phi > 0), -1 a left turn (phi < 0), 0 straight (upright)
  std::vector<InBand> in;
  std::vector<FigWindow> fig;
};
const std::map<std::string, Run> kRuns = {
    // 0.9 g stop: at least the designed 0.9 g (measured 0.906; 760 N m gives 0.884 g, 790 N m 0.916 g: the lower edge
    // is the design's, about 2.5 % of the torque away); 820 N m gives 0.947 g with the front past its peak.
    {"safe_brake_09g_123kph", {0, {{In::front_Nm, 740, 820}}, {{Fig::decel_g, 0.9, 0.947}}}},
    // The front's limit at 85.5 km/h: 740 and 800 N m give 0.836 and 0.903 g (800: the front past its peak).
    {"safe_brake_hard_85_5kph", {0, {{In::front_Nm, 740, 800}}, {{Fig::decel_g, 0.836, 0.903}}}},
    // Wet stops: 490 and 590 N m on 0.69 (0.558, 0.665 g); 380 and 462 N m on 0.59 (0.470, 0.557 g).
    {"safe_brake_wet_70_5kph", {0, {{In::front_Nm, 490, 590}, {In::road_mu, 0.67, 0.69}}, {{Fig::decel_g, 0.558, 0.665}}}},
    {"safe_brake_wet_112_5kph", {0, {{In::front_Nm, 380, 462}, {In::road_mu, 0.57, 0.59}}, {{Fig::decel_g, 0.470, 0.557}}}},
    // 45 deg turns, the lean's mean over the last 2 s at the turn's -0.05 and +0.05 g neighbours.
    {"safe_turn_45deg_64_5kph", {-1, {{In::lateral_g, 0.75, 0.85}}, {{Fig::lean_late, 42.80, 46.75}}}},
    {"safe_turn_45deg_97_5kph_right", {1, {{In::lateral_g, 0.78, 0.88}}, {{Fig::lean_late, 42.89, 46.74}}}},
    {"safe_turn_45deg_137kph", {-1, {{In::lateral_g, 0.74, 0.84}}, {{Fig::lean_late, 42.67, 47.14}}}},
    // Wet turns, the largest lean at -0.05 and +0.05 g.
    {"safe_turn_wet_52_5kph_right", {1, {{In::lateral_g, 0.5, 0.6}, {In::road_mu, 0.59, 0.61}}, {{Fig::lean_max, 31.42, 38.43}}}},
    {"safe_turn_wet_91_5kph", {-1, {{In::lateral_g, 0.65, 0.75}, {In::road_mu, 0.69, 0.71}}, {{Fig::lean_max, 39.62, 44.57}}}},
    // Trail brakes into a turn: the deceleration at the torque's neighbours and the largest lean at the turn's
    // (the deceleration alone does not pin the turn: it moves by 0.003..0.007 g between them, measured).
    {"safe_trail_brake_into_turn_58_5kph_right",
     {1, {{In::front_Nm, 500, 600}, {In::lateral_g, 0.4, 0.5}}, {{Fig::decel_g, 0.556, 0.661}, {Fig::lean_max, 16.69, 20.67}}}},
    // Re-frozen at 450 N m: 405 and 495 N m (0.535, 0.615 g); 0.4 and 0.5 g (21.22, 25.25 deg).
    {"safe_trail_brake_into_turn_143_5kph_right",
     {1, {{In::front_Nm, 405, 495}, {In::lateral_g, 0.4, 0.5}}, {{Fig::decel_g, 0.535, 0.615}, {Fig::lean_max, 21.22, 25.25}}}},
    {"safe_trail_brake_into_turn_wet_106_5kph",
     {-1,
      {{In::front_Nm, 420, 500}, {In::lateral_g, 0.3, 0.4}, {In::road_mu, 0.72, 0.74}},
      {{Fig::decel_g, 0.506, 0.589}, {Fig::lean_max, 14.83, 19.11}}}},
    {"safe_trail_brake_into_turn_wet_45_5kph_right",
     {1,
      {{In::front_Nm, 360, 440}, {In::lateral_g, 0.35, 0.45}, {In::road_mu, 0.64, 0.66}},
      {{Fig::decel_g, 0.402, 0.485}, {Fig::lean_max, 16.48, 20.96}}}},
    // Slow tight turns and U-turns, the largest lean at -0.05 and +0.05 g.
    {"safe_u_turn_14_5kph", {-1, {{In::lateral_g, 0.45, 0.55}}, {{Fig::lean_max, 29.57, 37.77}}}},
    {"safe_turn_tight_18_5kph_right", {1, {{In::lateral_g, 0.45, 0.55}}, {{Fig::lean_max, 29.92, 38.63}}}},
    {"safe_u_turn_damp_27_5kph_right", {1, {{In::lateral_g, 0.45, 0.55}, {In::road_mu, 0.77, 0.79}}, {{Fig::lean_max, 31.13, 40.22}}}},
    // The mixed ride: its turn at -0.05 and +0.05 g; every pulse's torque 0.9..1.1 of the file's (the band was
    // measured with all of them scaled together).
    {"safe_mixed_14s_77_5kph",
     {-1,
      {{In::lateral_g, 0.45, 0.55}, {In::front_Nm, 450, 550}, {In::rear_Nm, 108, 132}, {In::add_Nm, 180, 220}},
      {{Fig::lean_max, 34.17, 40.34}}}},
};

// The file's value of input k.
double file_value(const rider::Scenario& s, In k) {
  const auto first = [&](int i, bool add) -> double {
    for (const auto& a : s.input_events)
      if (a.input == i && a.add == add) return a.value;
    BOOST_TEST_REQUIRE(false, s.name << ": no " << (add ? "added " : "") << "action on input " << i);
    return NAN;
  };
  switch (k) {
    case In::front_Nm: return first(iu::tau_Bf, false);
    case In::rear_Nm: return first(iu::tau_Br, false);
    case In::add_Nm: return first(iu::tau_D, true);
    case In::lateral_g:
      // The radius is written to 0.1 m, which moves v0^2 / (g R) from the demand the variants were made at by at
      // most 0.05 / R of it: 0.008 g at the smallest radius (3.3 m at 0.5 g). Rounded to 0.01 g it is that demand.
      BOOST_TEST_REQUIRE((s.type == io::ManoeuvreType::turn), s.name);
      return std::round(100.0 * s.speed * s.speed / (s.vehicle.g * s.turn.radius)) / 100.0;
    case In::road_mu:
      BOOST_TEST_REQUIRE(s.road.patches.empty(), s.name);  // one friction for the whole road
      return s.road.friction;
  }
  return NAN;
}

// Figure f of record rec [g or deg]; g: the vehicle's gravity [m/s^2].
double figure(Fig f, const runs::RunRecord& rec, double g) {
  if (f == Fig::decel_g) {
    std::size_t k0 = rec.samples.size(), k1 = 0;
    for (std::size_t k = 0; k < rec.samples.size(); ++k)
      if (rec.samples[k].u[iu::tau_Bf] > 0.0) k0 = std::min(k0, k), k1 = k;
    BOOST_TEST_REQUIRE(k1 > k0);
    const auto &a = rec.samples[k0], &b = rec.samples[k1];
    return (a.Z[ix::v_x] - b.Z[ix::v_x]) / ((b.t - a.t) * g);
  }
  const double t_late = rec.samples.back().t - 2.0;
  double top = 0.0, sum = 0.0;
  int n = 0;
  for (const auto& x : rec.samples) {
    const double phi = std::abs(x.Z[ix::phi]) * units::kRadToDeg;
    top = std::max(top, phi);
    if (x.t >= t_late) sum += phi, ++n;
  }
  return f == Fig::lean_max ? top : sum / n;
}
// Half the last digit of figure f as the windows above give it [g or deg].
double half_digit(Fig f) { return f == Fig::decel_g ? 0.0005 : 0.005; }
const char* fig_name(Fig f) {
  return f == Fig::decel_g ? "mean deceleration [g]" : f == Fig::lean_max ? "largest lean [deg]" : "late mean lean [deg]";
}
}  // namespace

BOOST_AUTO_TEST_CASE(the_part_lists_exactly_the_runs_checked_here) {
  test::check_part_list(test::table_names(kRuns), test::kSixthSafeFirst, 17u);
}

BOOST_AUTO_TEST_CASE(each_run_shows_what_its_file_states) {
  std::set<long> speeds;  // [0.1 km/h]
  for (const auto& [name, run] : kRuns) {
    const rider::Scenario s = test::load_part_run(test::Split::retired, name);
    test::check_split(name, s, test::Split::retired, "safe");
    // Its speed from the part's list, one run per speed. 1e-6 km/h: the m/s the loader stores, converted back.
    test::check_part_speed(name, s, 1, speeds, [](double kph) {
      return std::any_of(std::begin(kSpeedList), std::end(kSpeedList), [&](double v) { return std::abs(v - kph) < 1e-6; });
    });
    // A safe run lasts at most 7 s, the part's one longer run at most 15 s (docs/danger_history.md, "A sixth fresh held-out
    // set (2026-12-16)").
    const bool longer = name.rfind("safe_mixed_", 0) == 0;
    BOOST_TEST(s.duration <= (longer ? 15.0 : 7.0), name);
    for (const InBand& b : run.in) {
      const double v = file_value(s, b.in);
      BOOST_TEST((v >= b.lo && v <= b.hi), name << ": input " << static_cast<int>(b.in) << " = " << v
                                                << " outside its measured band [" << b.lo << ", " << b.hi << "]");
    }

    const test::Truth truth = test::plant_truth(s);
    const runs::RunRecord& rec = truth.rec;
    const danger::EventTruth& e = truth.e;
    BOOST_TEST((e.label == danger::EventClass::safe), name);
    BOOST_TEST(e.t_impact < 0.0, name);
    // The plant ran to the file's end (no fall cut it short): the last sample within one 5 ms period of it.
    BOOST_TEST(rec.samples.back().t >= s.duration - 1.0 / s.sample_rate, name);
    // No tyre at or past its peak at any sample: none of these runs is designed to saturate one.
    const long sat_f = std::count(e.saturated_f.begin(), e.saturated_f.end(), true);
    const long sat_r = std::count(e.saturated_r.begin(), e.saturated_r.end(), true);
    BOOST_TEST(sat_f == 0, name << ": the front past its peak at " << sat_f << " samples");
    BOOST_TEST(sat_r == 0, name << ": the rear past its peak at " << sat_r << " samples");
    // No wheel turns backwards (kappa = -1: a stopped wheel, the most a brake can do), with 1e-3 for the solver's
    // noise on a locked wheel (danger_fourth_set_dangerous_test); and the side leaned to is the turn's. The lean's
    // sign is read at its largest |phi|; the stops stay upright (below 1 deg: they are straight, measured 0.0).
    double k_min = 0.0, phi_top = 0.0;
    for (const auto& x : rec.samples) {
      k_min = std::min({k_min, x.extras(runs::icontact::kappa_f), x.extras(runs::icontact::kappa_r)});
      if (std::abs(x.Z[ix::phi]) > std::abs(phi_top)) phi_top = x.Z[ix::phi];
    }
    BOOST_TEST(k_min >= -1.0 - 1e-3, name);
    if (run.side == 0) {
      BOOST_TEST(std::abs(phi_top) * units::kRadToDeg < 1.0, name);
    } else {
      BOOST_TEST(phi_top * run.side > 0.0, name << ": leaned to the wrong side");
      // The lean stays below atan(mu_y) (docs/danger.md, "Event truth"), mu_y the tyres' peak lateral friction scaled
      // by the road's lambda_mu (its lowest value on the run): 52.4 deg on the dry road, 38.4 deg on 0.61, 42.7 deg on
      // 0.71. It is the lean of a thin tyre's steady turn at the road's limit; the roll angle of these tyres runs above
      // atan(a_y / g) (0.7 g: 35.0 deg, measured 42.1), so the bound is how hard a file's turn may be, not a fall's
      // threshold (the wet 91.5 km/h turn's 0.75 g neighbour leans 44.6 deg on 0.71 and stays up; the file leans
      // 42.1 deg, the closest to its bound of the part).
      double lambda_mu = s.road.friction;
      for (const auto& p : s.road.patches) lambda_mu = std::min(lambda_mu, p.friction);
      const double mu_y = lambda_mu * std::min(s.vehicle.front_wheel.mfmc.pdy1, s.vehicle.rear_wheel.mfmc.pdy1);
      BOOST_TEST(std::abs(phi_top) < std::atan(mu_y), name << ": " << std::abs(phi_top) * units::kRadToDeg
                                                         << " deg, the road's limit " << std::atan(mu_y) * units::kRadToDeg);
    }
    BOOST_TEST_MESSAGE(name << ": utilisation up to "
                            << *std::max_element(e.utilisation_f.begin(), e.utilisation_f.end()) << " front, "
                            << *std::max_element(e.utilisation_r.begin(), e.utilisation_r.end())
                            << " rear; kappa down to " << k_min);
    // What makes the run hard, inside the window measured at its band's edges.
    for (const FigWindow& w : run.fig) {
      const double v = figure(w.fig, rec, s.vehicle.g);
      BOOST_TEST_MESSAGE(name << ": " << fig_name(w.fig) << " " << v << ", window (" << w.lo << ", " << w.hi << ")");
      BOOST_TEST(v > w.lo + half_digit(w.fig), name << ": " << fig_name(w.fig) << " " << v);
      BOOST_TEST(v < w.hi - half_digit(w.fig), name << ": " << fig_name(w.fig) << " " << v);
    }
  }
}
