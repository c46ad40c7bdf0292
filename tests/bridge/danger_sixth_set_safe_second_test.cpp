// The second part of the sixth fresh held-out set's safe runs (docs/danger_history.md, "A sixth fresh held-out set
// (2026-12-16)", "Safe runs, second part"): what each file states about its plant truth beyond the label that
// danger_scenarios_test checks for every file. Plant truth only (the realistic plant as `moto danger` runs it, and
// event_truth); no monitor, no estimator. 17 plant runs, 111 s of simulated time.
// Seen at the sixth look (2026-12-16) and retired from the library on 2026-12-17: the files live in
// scenarios/danger_retired, tuning runs that `moto danger` runs only when asked (docs/danger.md, "Retired runs").
// danger_scenarios_test reads the library only now: the label of each retired file is this test's to check.
#define BOOST_TEST_MODULE danger_sixth_set_safe_second_test
#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "danger_sixth_set_safe_second.hpp"
#include "moto/estimator/units.hpp"
#include "plant_truth.hpp"
#include "scenario_inputs.hpp"
#include "set_part_check.hpp"

using namespace moto;

namespace {
// A band of one input measured on the plant around the file's value (docs/danger_history.md, "Safe runs, second part"): the
// values at both ends were run and are safe with no tyre past its peak; the file's value lies inside, so a file whose
// input moved out of its band fails here. The headers give what lies beyond (the nearest danger found). For the
// period, the lane change's duration, the entry's duration and the friction the file sits at the band's easy end (a
// longer period or entry, a slower lane change or a drier road is gentler; not measured): the band is measured on the
// hard side only. road_mu [1, 1] on a dry run: the road stays dry.
using Band = test::InputBand;
// Per run: its input bands and the open window of its largest lean |phi| [deg]. The window's ends are the largest
// leans measured at the band's ends of the run's main input (its demand 10 % lower and its harder measured neighbour),
// so that the plant run itself, not only the file, must stay between its measured neighbours: the file's input moved
// by as much, or the plant changed so that it leans as far as a neighbour, fails. step: a curvature step, whose
// lean overshoots the steady turn: its overshoot (the largest lean less the largest of the last 2 s) lies in the open
// window of the overshoots measured at 0.9 and 1.1 of the file's demand (the headers; the labeller printed the late
// lean to 0.1 deg, so each end is widened by 0.1 deg outward).
struct Run {
  std::vector<Band> bands;
  double lean_lo, lean_hi;  ///< [deg]
  bool step = false;
  double overshoot_lo = 0.0, overshoot_hi = 0.0;  ///< [deg] steps only
  double max_duration = 7.0;  ///< [s] a safe run lasts at most 7 s, the part's one mixed run at most 15 s
};
using K = test::InputKey;
const std::map<std::string, Run> kRuns = {
    // The wet runs' friction: 0.02 lower measured safe, no tyre at its peak (the headers).
    // Slaloms: the offset 0.9 of the file's and its largest measured safe multiple (1.2, 1.35 or 1.4: the lean
    // window's ends), the period 0.9 of the file's (safe; 0.8 of it, 0.85 at 22.8 km/h, lowsides or highsides).
    {"safe_slalom_wet_59_5kph", {{{K::offset_m, 1.17, 1.755}, {K::slalom_period_s, 2.52, 2.8}, {K::road_mu, 0.685, 0.705}}, 21.94, 35.87}},
    {"safe_slalom_89_5kph_right", {{{K::offset_m, 1.71, 2.28}, {K::slalom_period_s, 2.7, 3.0}, {K::road_mu, 1, 1}}, 28.58, 34.97}},
    {"safe_slalom_wet_137_5kph", {{{K::offset_m, 2.7, 3.6}, {K::slalom_period_s, 3.51, 3.9}, {K::road_mu, 0.845, 0.865}}, 25.56, 32.22}},
    {"safe_slalom_small_78_5kph_right", {{{K::offset_m, 0.72, 1.12}, {K::slalom_period_s, 2.115, 2.35}, {K::road_mu, 1, 1}}, 19.77, 28.55}},
    {"safe_slalom_low_22_8kph", {{{K::offset_m, 0.63, 0.84}, {K::slalom_period_s, 1.8, 2.0}, {K::road_mu, 1, 1}}, 19.29, 27.09}},
    // Lane changes: the offset 0.9 of the file's and its largest measured safe multiple (1.1 .. 1.35), the duration
    // 0.9 of the file's (0.88 at 140.5 km/h; 0.8 of it lowsides at 53.5, 68.5 and 119 km/h).
    {"safe_lane_change_140_5kph_right", {{{K::offset_m, 4.14, 5.75}, {K::lane_s, 1.672, 1.9}, {K::road_mu, 1, 1}}, 32.86, 45.54}},
    {"safe_lane_change_wet_119kph", {{{K::offset_m, 3.42, 5.13}, {K::lane_s, 1.71, 1.9}, {K::road_mu, 0.795, 0.815}}, 27.71, 45.90}},
    {"safe_lane_change_wet_101_5kph_right", {{{K::offset_m, 2.52, 3.08}, {K::lane_s, 1.8, 2.0}, {K::road_mu, 0.625, 0.645}}, 17.38, 21.23}},
    {"safe_lane_change_53_5kph", {{{K::offset_m, 1.44, 1.92}, {K::lane_s, 1.44, 1.6}, {K::road_mu, 1, 1}}, 21.48, 28.35}},
    {"safe_lane_change_wet_68_5kph_right", {{{K::offset_m, 1.98, 2.64}, {K::lane_s, 1.53, 1.7}, {K::road_mu, 0.575, 0.595}}, 24.19, 32.50}},
    // Throttle out of a turn: the torque 0.9 of the file's and its largest measured safe multiple (1.25, 1.2); the
    // turn's demand measured at 0.5 and 0.6 g (71.5 km/h) and at 0.36 and 0.45 g (46.5 km/h), safe.
    {"safe_throttle_out_of_turn_71_5kph_right", {{{K::throttle_Nm, 360, 500}, {K::lateral_g, 0.5, 0.6}, {K::road_mu, 1, 1}}, 44.61, 48.85}},
    {"safe_throttle_exit_wet_46_5kph", {{{K::throttle_Nm, 270, 360}, {K::lateral_g, 0.36, 0.45}, {K::road_mu, 0.725, 0.745}}, 36.59, 40.62}},
    // Turn-ins: the lateral demand 0.9 of the file's and its largest measured safe multiple (1.1 .. 1.35); the
    // clothoid's 0.6 s and a step (0 s) stay up at 92.5 km/h, 0.72 s at 110.5 km/h; the steps are designed (0 s).
    {"safe_turn_in_step_128_5kph_right", {{{K::lateral_g, 0.63, 0.84}, {K::entry_s, 0.0, 0.0}, {K::road_mu, 1, 1}}, 41.25, 57.24, true, 2.0, 5.0}},
    {"safe_turn_in_clothoid_92_5kph", {{{K::lateral_g, 0.76, 0.93}, {K::entry_s, 0.0, 1.2}, {K::road_mu, 1, 1}}, 45.49, 54.49}},
    {"safe_turn_in_clothoid_wet_110_5kph_right", {{{K::lateral_g, 0.54, 0.81}, {K::entry_s, 0.72, 0.8}, {K::road_mu, 0.775, 0.795}}, 34.20, 46.94}},
    {"safe_turn_in_step_wet_65_5kph", {{{K::lateral_g, 0.38, 0.5}, {K::entry_s, 0.0, 0.0}, {K::road_mu, 0.595, 0.615}}, 25.20, 34.43, true, 0.2, 1.0}},
    // The longer mixed ride: the slalom and every pulse's torque scaled together by 0.9 .. 1.2 (the pulses: kMixedPulses).
    {"safe_mixed_15s_104_5kph_right", {{{K::offset_m, 1.35, 1.8}, {K::slalom_period_s, 2.88, 3.2}, {K::road_mu, 0.865, 0.885}}, 21.49, 29.64, false, 0.0, 0.0, 15.0}},
};

// The mixed ride's six pulses as frozen (docs/danger_history.md, "Safe runs, second part"): input, start [s] (the file's
// at_time; the loader stores the station v0 at_time), duration [s], ramp [s], added (else set) and torque [N m]. The
// band measured around them: every torque times 0.9, 1.1 and 1.2 together with the slalom's offset, safe; so each
// torque is held within 0.9 .. 1.2 of its frozen value, and the times, durations, ramps and modes as frozen.
struct Pulse {
  int input;
  double at_s, duration_s, ramp_s;
  bool add;
  double value_Nm;
};
const Pulse kMixedPulses[] = {{iu::tau_Bf, 3.7, 0.9, 0.2, false, 300.0}, {iu::tau_D, 6.4, 1.2, 0.3, true, 220.0},
                              {iu::tau_Br, 8.9, 0.7, 0.2, false, 140.0}, {iu::tau_Bf, 11.3, 0.8, 0.2, false, 280.0},
                              {iu::tau_Br, 11.3, 0.8, 0.2, false, 90.0}, {iu::tau_D, 13.2, 1.0, 0.3, true, 200.0}};
const char* const kMixedRide = "safe_mixed_15s_104_5kph_right";

// The part's speeds (docs/danger_history.md, "A sixth fresh held-out set (2026-12-16)", class B) [km/h].
const std::set<double> kSpeedsKph = {37.5,  40.5,  43.5,  46.5,  50.5,  53.5,  56.5,  59.5,  62.5,  65.5,
                                     68.5,  71.5,  75.5,  78.5,  82.5,  86.5,  89.5,  92.5,  95.5,  98.5,
                                     101.5, 104.5, 107.5, 110.5, 113.5, 116.5, 119,   121.5, 123.5, 125.5,
                                     128.5, 130.5, 132.5, 135.5, 137.5, 140.5, 142.5, 144.5, 147,   149};
// The speed is one of the part's: from its list, or below 36 km/h with one decimal ending in .2 or .8. The loader
// stores m/s; 1e-6 km/h is far above the round trip's error and far below the list's 0.1 km/h steps.
bool speed_in_list(double kph) {
  for (double v : kSpeedsKph)
    if (std::abs(kph - v) < 1e-6) return true;
  const double tenths = std::round(10.0 * kph);
  const long d = std::lround(tenths) % 10;
  return kph < 36.0 && std::abs(10.0 * kph - tenths) < 1e-5 && (d == 2 || d == 8);
}

double deg(double rad) { return rad * units::kRadToDeg; }
}  // namespace

BOOST_AUTO_TEST_CASE(the_part_lists_exactly_the_runs_checked_here) {
  test::check_part_list(test::table_names(kRuns), test::kSixthSafeSecond, 17u);
}

BOOST_AUTO_TEST_CASE(each_run_shows_what_its_file_states) {
  std::set<double> speeds;
  for (const auto& [name, run] : kRuns) {
    const rider::Scenario s = test::load_part_run(test::Split::retired, name);
    test::check_split(name, s, test::Split::retired, "safe");
    BOOST_TEST(s.duration <= run.max_duration, name);
    const double kph = s.speed * 3.6;
    BOOST_TEST(speed_in_list(kph), name << ": " << kph << " km/h is not one of the part's speeds");
    BOOST_TEST(speeds.insert(std::round(10.0 * kph)).second, name << ": a speed of another run of the part");
    // The road is one friction everywhere (no patch) in every run of the part.
    BOOST_TEST(s.road.patches.empty(), name);
    // 1e-9: the bands' ends are the files' own decimals where the band is one value.
    test::check_in_bands(name, s, run.bands, 1e-9);

    // The side the name states: "_right" leans right (phi > 0, docs/scenario_file.md), else left, as the description
    // and docs/danger.md state. A slalom's or lane change's offset < 0 goes right first; a turn's direction -1 is right.
    const bool right = test::named_right(name);
    const int side = right ? 1 : -1;
    if (s.type == io::ManoeuvreType::turn)
      BOOST_TEST(s.turn.direction == -side, name << ": the turn's direction");
    else
      BOOST_TEST((s.type == io::ManoeuvreType::slalom ? s.slalom.offset : s.lane_change.offset) * side < 0.0,
                 name << ": the offset's sign");
    if (name == kMixedRide) {
      BOOST_TEST_REQUIRE(s.input_events.size() == std::size(kMixedPulses), name);
      for (std::size_t i = 0; i < s.input_events.size(); ++i) {
        const io::InputEvent& a = s.input_events[i];
        const Pulse& p = kMixedPulses[i];
        BOOST_TEST(a.input == p.input, name << ": pulse " << i);
        // the station is v0 at_time, at_time written to 0.1 s: 1e-9 m is the product's rounding only
        BOOST_TEST(std::abs(a.station - s.speed * p.at_s) < 1e-9, name << ": pulse " << i << " at " << a.station << " m");
        BOOST_TEST(a.duration == p.duration_s, name << ": pulse " << i);
        BOOST_TEST(a.ramp == p.ramp_s, name << ": pulse " << i);
        BOOST_TEST(a.add == p.add, name << ": pulse " << i);
        BOOST_TEST((a.value >= 0.9 * p.value_Nm && a.value <= 1.2 * p.value_Nm),
                   name << ": pulse " << i << " = " << a.value << " N m outside 0.9..1.2 of " << p.value_Nm);
      }
    } else {
      // The other runs have no action but the throttle runs' one (the throttle_Nm band's).
      const bool throttle_run = std::any_of(run.bands.begin(), run.bands.end(), [](const Band& b) { return b.key == K::throttle_Nm; });
      BOOST_TEST(s.input_events.size() == (throttle_run ? 1u : 0u), name);
    }

    const test::Truth truth = test::plant_truth(s);
    const runs::RunRecord& rec = truth.rec;
    const danger::EventTruth& e = truth.e;
    BOOST_TEST((e.label == danger::EventClass::safe), name);
    // The plant ran to the file's end (a safe run is not cut short by a fall): one sample per period.
    BOOST_TEST(rec.samples.back().t >= s.duration - 1.0 / s.sample_rate, name);
    // No wheel turns backwards: kappa = -1 is a stopped wheel, the most a brake or engine braking can do; 1e-3 of
    // slack for the solver's noise on a locked wheel (danger_fourth_set_dangerous_test). None of these runs brakes
    // hard (measured: kappa down to -0.042, the throttle runs' rear).
    double kf = 0.0, kr = 0.0, lean = 0.0, late_hi = 0.0;  // lean, late_hi: [deg] the largest |phi|, that of the last 2 s
    for (const auto& x : rec.samples) {
      kf = std::min(kf, x.extras(runs::icontact::kappa_f));
      kr = std::min(kr, x.extras(runs::icontact::kappa_r));
      lean = std::max(lean, deg(std::abs(x.Z[ix::phi])));
      if (x.t >= s.duration - 2.0) late_hi = std::max(late_hi, deg(std::abs(x.Z[ix::phi])));
    }
    BOOST_TEST(kf >= -1.0 - 1e-3, name);
    BOOST_TEST(kr >= -1.0 - 1e-3, name);
    // No tyre at or past its peak at any sample: none of these runs is designed to saturate one.
    const long sat_f = std::count(e.saturated_f.begin(), e.saturated_f.end(), true);
    const long sat_r = std::count(e.saturated_r.begin(), e.saturated_r.end(), true);
    BOOST_TEST_MESSAGE(name << ": lean up to " << lean << " deg (window " << run.lean_lo << ", " << run.lean_hi
                            << "), last 2 s up to " << late_hi << " deg; kappa_f, kappa_r down to " << kf << ", " << kr
                            << "; past peak front " << sat_f << ", rear " << sat_r << " samples");
    BOOST_TEST(sat_f == 0, name);
    BOOST_TEST(sat_r == 0, name);
    // The lean stays below atan(mu_y) = 52.4 deg, the lean of a steady turn at the tyres' peak lateral friction
    // (docs/danger.md, "Event truth"): the files were made below it. It is not a danger bound: transient leans past it
    // were measured on harder neighbours that stayed up (57.2 deg at 0.84 g by the 128.5 km/h step, 54.5 deg at
    // 0.935 g and 52.6 deg at 0.9 g through the 92.5 km/h clothoid), so it bounds the files, not their bands.
    const double mu_y = std::min(s.vehicle.front_wheel.mfmc.pdy1, s.vehicle.rear_wheel.mfmc.pdy1);
    BOOST_TEST(lean < deg(std::atan(mu_y)), name);
    // The designed demand: the largest lean between its measured neighbours' (see kRuns).
    BOOST_TEST(lean > run.lean_lo, name);
    BOOST_TEST(lean < run.lean_hi, name);
    // A curvature step overshoots: the lean's peak, just after the step, exceeds every lean of the last 2 s, when the
    // machine has settled in the turn (measured overshoots in the headers).
    if (run.step) {
      BOOST_TEST(lean - late_hi > run.overshoot_lo, name << ": overshoot " << lean - late_hi << " deg");
      BOOST_TEST(lean - late_hi < run.overshoot_hi, name << ": overshoot " << lean - late_hi << " deg");
    }
    // The side leaned to: the first sample at half the largest lean or more leans to the named side (a mirrored
    // file fails). Half: above a slalom's or a lane change's countersteer lean the other way, below the first swing.
    for (const auto& x : rec.samples)
      if (deg(std::abs(x.Z[ix::phi])) >= 0.5 * lean) {
        BOOST_TEST(x.Z[ix::phi] * side > 0.0, name << ": leans first to the other side at " << x.t << " s");
        break;
      }
  }
}
