// The third part of the tenth fresh held-out set's safe runs (docs/danger_history.md, "A tenth fresh held-out set
// (2026-12-18)", "Safe runs, third part"): transients (slaloms, lane changes at 100..150 km/h, chicanes, two short mixed
// rides, a walking-pace lane change and a slow chicane, two roll reversals flicked by a bar push) and what each file
// states about its plant truth: its label, its sides, its inputs inside the bands measured around them, its numbers'
// digits, and what its novelty does on the plant (the file with it removed). Plant truth only (the realistic plant as
// `moto danger` runs it, and event_truth); no monitor, no estimator. 34 plant runs (each file and each file without its
// novelty). One table of expectations (kRuns), one loop over it.
// Seen at the tenth look (2026-12-18) and retired from the library on 2026-12-18: the files live in
// scenarios/danger_retired, tuning runs that `moto danger` runs only when asked (docs/danger.md, "Retired runs").
#define BOOST_TEST_MODULE danger_tenth_set_safe3_test
#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <cmath>
#include <set>
#include <string>
#include <vector>

#include "danger_tenth_set_safe3.hpp"
#include "moto/estimator/units.hpp"
#include "plant_truth.hpp"
#include "safe_run_check.hpp"
#include "scenario_inputs.hpp"
#include "set_numbers.hpp"
#include "set_part_check.hpp"
#include "transient_reading.hpp"
#include "what_acts.hpp"
#include "wheels_forward_check.hpp"

using namespace moto;

namespace {
using K = test::InputKey;
constexpr int Bf = iu::tau_Bf, Br = iu::tau_Br, D = iu::tau_D, T = iu::tau;

// Each [[input]] of a file in order: its input, start and duration as frozen [s] and its frozen value [N m]. Every
// torque was measured at 0.9 and 1.1 of it (a file's torques all together), so the file's lies within kTorqueBand of it.
using Action = test::FrozenAction;
constexpr double kTorqueBand = 0.1;

// What the file's novelty does on the plant: the file with it removed either falls (falls) or stays safe with the
// largest utilisation of one tyre (front or rear) moved by d_util (measured: without minus with). The check asks for at
// least kActsFraction of the measured move, in its sign: a novelty acting half as much as it did fails.
enum class Removal { hands_off_at_2s, hands_off_at_2p5s, default_rider, all_actions, patches, quintic, seen_duration, straight };
// The shortest safe lane change of the library [s] (safe_lane_change_118kph_right, safe_lane_change_53_5kph): the
// swerve without its shortness.
constexpr double kSeenShortestLaneS = 1.6;
struct Novelty {
  Removal remove;
  bool falls;     // without the novelty the machine falls (the slow runs with the bars let go)
  bool front;     // the tyre whose largest utilisation moves (front or rear)
  double d_util;  // [-] the move measured (without minus with)
};
constexpr double kActsFraction = 0.5;

rider::Scenario without(rider::Scenario s, Removal r) {
  switch (r) {
    case Removal::hands_off_at_2s:
    case Removal::hands_off_at_2p5s: {  // the bars let go (0 N m set) from that time to the run's end
      const double t = r == Removal::hands_off_at_2s ? 2.0 : 2.5;
      s.input_events.push_back({T, s.speed * t, s.duration - t, 0.0, 0.0, false});
      break;
    }
    case Removal::default_rider: s.rider = rider::RiderOptions{}; break;  // each file with a [rider] sets one key
    case Removal::all_actions: s.input_events.clear(); break;
    case Removal::patches: s.road.patches.clear(); break;
    case Removal::quintic: s.lane_change.shape = io::LaneChangeShape::quintic; break;
    case Removal::seen_duration: s.lane_change.duration = kSeenShortestLaneS; break;
    case Removal::straight: s.type = io::ManoeuvreType::straight; break;  // the manoeuvre removed, its actions kept (a mixed ride's)
  }
  return s;
}

// A flick: a bar push (the file's first action) just before a roll reversal, in its direction. Its peak |roll rate|
// from the push's start to kFlickWindowS after it [deg/s], measured on the file (the brief asks 60 deg/s or more) and
// without the push (the move, peak_dps - bare_dps, checked to kActsFraction of it).
struct Flick {
  double peak_dps, bare_dps;
};
constexpr double kFlickWindowS = 1.0;  // the reversal comes 0.2..0.3 s after the push's start (measured), well inside
constexpr double kFlickMinDps = 60.0;

enum class Kind { slalom, lane_change, chicane, mixed_slalom, mixed_lane_change };
struct Run {
  const char* name;
  Kind kind;
  int side;  // +1: the offset to the left (a slalom left first), -1: to the right (docs/scenario_file.md)
  std::vector<test::InputBand> bands;
  double preview_lo, preview_hi;  // [s] the rider's preview_time band (read here: scenario_inputs.hpp has no key); 0, 0: default
  std::vector<Action> actions;
  Novelty novelty;
  Flick flick;  // {0, 0}: not a flick
};

// The bands (docs/danger_history.md, "Safe runs, third part", the table's "band"): the inputs measured around the
// file's, one at a time, the others at the file's, both ends safe: |offset| and the period or lane change duration at
// 0.9 and 1.1 of the file's (the two flicks' periods from 0.93: at 0.9 the reversal comes before the fixed push and
// they fall), the speed -0.5 and +0.5 km/h, each friction other than 1 -0.02 and +0.02, the rider's key at 0.9 and 1.1
// (the torques: kTorqueBand).
const std::vector<Run> kRuns = {
    {"safe_lane_change_walk_pace_11p6428kph", Kind::lane_change, +1,
     {{K::offset_m, 0.9, 1.1}, {K::lane_s, 1.98, 2.42}, {K::speed_kph, 11.1428, 12.1428}}, 0, 0, {},
     {Removal::hands_off_at_2p5s, true, false, 0.0}, {0, 0}},
    {"safe_chicane_slow_21p3478kph_right", Kind::chicane, -1,
     {{K::offset_m, 0.63, 0.77}, {K::slalom_period_s, 2.7, 3.3}, {K::speed_kph, 20.8478, 21.8478}}, 0, 0, {},
     {Removal::hands_off_at_2s, true, false, 0.0}, {0, 0}},
    {"safe_chicane_flick_push_82p4168kph", Kind::chicane, +1,
     {{K::offset_m, 1.44, 1.76}, {K::slalom_period_s, 2.883, 3.41}, {K::speed_kph, 81.9168, 82.9168}}, 0, 0, {{T, 3.95, 0.3, -60}},
     {Removal::all_actions, false, true, -0.240}, {137.8, 73.4}},
    {"safe_slalom_flick_push_96p7038kph_right", Kind::slalom, -1,
     {{K::offset_m, 1.62, 1.98}, {K::slalom_period_s, 3.069, 3.63}, {K::speed_kph, 96.2038, 97.2038}}, 0, 0, {{T, 3.7, 0.3, 80}},
     {Removal::all_actions, false, true, -0.271}, {150.3, 75.0}},
    {"safe_chicane_hands_off_flick_71p9268kph_right", Kind::chicane, -1,
     {{K::offset_m, 1.17, 1.43}, {K::slalom_period_s, 2.52, 3.08}, {K::speed_kph, 71.4268, 72.4268}}, 0, 0, {{T, 2.5, 0.4, 0}},
     {Removal::all_actions, false, true, -0.173}, {0, 0}},
    {"safe_slalom_engine_brake_68p2718kph", Kind::slalom, +1,
     {{K::offset_m, 1.35, 1.65}, {K::slalom_period_s, 2.52, 3.08}, {K::speed_kph, 67.7718, 68.7718}}, 0, 0, {{D, 2.5, 2.5, -350}},
     {Removal::all_actions, false, false, -0.212}, {0, 0}},
    {"safe_lane_change_swerve_101p9368kph_right", Kind::lane_change, -1,
     {{K::offset_m, 1.8, 2.2}, {K::lane_s, 1.17, 1.43}, {K::speed_kph, 101.4368, 102.4368}}, 0, 0, {},
     {Removal::seen_duration, false, false, -0.324}, {0, 0}},
    {"safe_lane_change_engine_brake_143p7128kph", Kind::lane_change, +1,
     {{K::offset_m, 3.78, 4.62}, {K::lane_s, 1.8, 2.2}, {K::speed_kph, 143.2128, 144.2128}}, 0, 0, {{D, 1.1, 1.5, -250}},
     {Removal::all_actions, false, false, -0.073}, {0, 0}},
    {"safe_mixed_slalom_18s_wet_108p5578kph_right", Kind::mixed_slalom, -1,
     {{K::offset_m, 1.62, 1.98}, {K::slalom_period_s, 3.06, 3.74}, {K::speed_kph, 108.0578, 109.0578}, {K::road_mu, 0.782518, 0.822518}}, 0, 0,
     {{Bf, 3.0, 0.8, 200}, {D, 5.5, 1.0, 150}, {D, 8.0, 1.5, -150}, {T, 11.0, 0.3, 30}, {Br, 13.5, 1.0, 100}},
     {Removal::all_actions, false, true, -0.185}, {0, 0}},
    {"safe_lane_change_reversal_line_121p4738kph_right", Kind::lane_change, -1,
     {{K::offset_m, 3.24, 3.96}, {K::lane_s, 1.71, 2.09}, {K::speed_kph, 120.9738, 121.9738}, {K::patch_mu, 0.332318, 0.372318}}, 0, 0, {},
     {Removal::patches, false, false, -0.367}, {0, 0}},
    {"safe_slalom_brake_throttle_alternate_88p1458kph_right", Kind::slalom, -1,
     {{K::offset_m, 1.44, 1.76}, {K::slalom_period_s, 2.7, 3.3}, {K::speed_kph, 87.6458, 88.6458}}, 0, 0,
     {{Bf, 2.3, 0.5, 250}, {D, 3.0, 0.6, 250}, {Bf, 3.8, 0.5, 250}, {D, 4.5, 0.6, 250}},
     {Removal::all_actions, false, true, -0.079}, {0, 0}},
    {"safe_chicane_fast_early_rider_124p9778kph", Kind::chicane, +1,
     {{K::offset_m, 2.16, 2.64}, {K::slalom_period_s, 3.06, 3.74}, {K::speed_kph, 124.4778, 125.4778}}, 0.495, 0.605, {},
     {Removal::default_rider, false, false, 0.133}, {0, 0}},
    {"safe_lane_change_cosine_swerve_112p8438kph", Kind::lane_change, +1,
     {{K::offset_m, 1.98, 2.42}, {K::lane_s, 1.35, 1.65}, {K::speed_kph, 112.3438, 113.3438}}, 0, 0, {},
     {Removal::quintic, false, true, -0.460}, {0, 0}},
    {"safe_slalom_rear_brake_pulses_118p6178kph", Kind::slalom, +1,
     {{K::offset_m, 1.62, 1.98}, {K::slalom_period_s, 2.88, 3.52}, {K::speed_kph, 118.1178, 119.1178}}, 0, 0,
     {{Br, 3.0, 0.4, 300}, {Br, 4.6, 0.4, 300}, {Br, 6.2, 0.4, 300}}, {Removal::all_actions, false, false, -0.183}, {0, 0}},
    // The lane change's duration band from 1.7 s: at 1.62 s (0.9 of the file's) the loader refuses the path (past 45 deg).
    {"safe_mixed_lane_change_in_lean_7s_139p4268kph_right", Kind::mixed_lane_change, -1,
     {{K::offset_m, 4.05, 4.95}, {K::lane_s, 1.7, 1.98}, {K::speed_kph, 138.9268, 139.9268}}, 0, 0,
     {{Bf, 2.9, 1.0, 300}, {D, 3.9, 0.9, 300}, {D, 4.8, 0.8, -250}}, {Removal::straight, false, true, -0.220}, {0, 0}},
    {"safe_slalom_throttle_chop_84p3558kph", Kind::slalom, +1,
     {{K::offset_m, 1.44, 1.76}, {K::slalom_period_s, 2.88, 3.52}, {K::speed_kph, 83.8558, 84.8558}}, 0, 0,
     {{D, 2.25, 0.75, 150}, {D, 3.05, 0.75, -150}, {D, 3.8, 0.75, 150}, {D, 4.6, 0.75, -150}},
     {Removal::all_actions, false, false, -0.151}, {0, 0}},
    {"safe_chicane_mid_flick_front_brake_93p6618kph_right", Kind::chicane, -1,
     {{K::offset_m, 1.53, 1.87}, {K::slalom_period_s, 2.7, 3.3}, {K::speed_kph, 93.1618, 94.1618}}, 0, 0, {{Bf, 3.8, 0.6, 400}},
     {Removal::all_actions, false, true, -0.337}, {0, 0}},
};

double deg(double rad) { return rad * units::kRadToDeg; }
rider::Scenario load(const std::string& name) { return test::load_part_run(test::Split::retired, name); }

// The peak |roll rate| [deg/s] of rec from t0 to t0 + kFlickWindowS [s], the lean there and the steady-turn lean
// atan(V r / g) there [deg] (the brief's terms; V, r the plant's forward speed and yaw rate; r > 0 turns left, so a
// lean and its turn's steady-turn lean have opposite signs: phi < 0 leans left).
struct FlickPeak {
  double dps = 0.0, lean_deg = 0.0, steady_deg = 0.0;
};
FlickPeak flick_peak(const runs::RunRecord& rec, double t0, double g) {
  FlickPeak p;
  for (const auto& x : rec.samples)
    if (x.t >= t0 && x.t <= t0 + kFlickWindowS && deg(std::abs(x.Z[ix::phi_dot])) > p.dps)
      p = {deg(std::abs(x.Z[ix::phi_dot])), deg(x.Z[ix::phi]), deg(std::atan(x.Z[ix::v_x] * x.Z[ix::psi_dot] / g))};
  return p;
}

// Both wheels on a patch of friction mu (the samples where the road under a wheel is the patch's own, to 1e-9: past
// its edges): the largest |lean| [deg] and the least |roll rate| [deg/s] there; a wheel never on it gives 90 and 0.
// (tests/support/safe_run_check.hpp has the patch's lean from below only.)
struct LineCrossing {
  double lean_max_deg = 0.0, roll_min_dps = 1e9;
};
LineCrossing line_crossing(const runs::RunRecord& rec, double mu) {
  LineCrossing c;
  for (const char* col : {"road_mu_f", "road_mu_r"}) {
    const int k = test::extra_column(rec, col);
    bool on = false;
    for (const auto& x : rec.samples)
      if (k >= 0 && std::abs(x.extras(k) - mu) < 1e-9) {
        on = true;
        c.lean_max_deg = std::max(c.lean_max_deg, deg(std::abs(x.Z[ix::phi])));
        c.roll_min_dps = std::min(c.roll_min_dps, deg(std::abs(x.Z[ix::phi_dot])));
      }
    if (!on) c = {90.0, 0.0};
  }
  return c;
}
}  // namespace

// Thresholds of the plant checks (the figures this test prints on the frozen files; docs/danger_history.md, "Safe runs,
// third part"):
// - kEachWay: the least of the largest leans to either side reaches this fraction of the path's point-mass lean at v0;
//   measured 0.74 (the early rider's fast chicane) to 1.29 (the hands-off chicane): the transient is ridden both ways,
//   a run swinging one way only fails. The first lean past that fraction must be to the offset's side (phi < 0 is a
//   lean to the left).
// - kLaneEnd [m]: a lane change ends nearer its new lane than half the part's smallest lane offset (1 m, the walking
//   pace): measured 0.09 m at most (the engine-braked one); a run that ends nearer its old lane fails.
// - the painted line (the part's one patch) is crossed by both wheels at the lane change's roll reversal: leaning
//   kLineLeanDeg at most (two thirds of its path's point-mass lean, 30.4 deg; measured 15.8, the lean-in and lean-back
//   lean 28.8 deg and more) and rolling at kLineRollDps or more on it (half the measured least, 60.4 deg/s): a line
//   met at a lean's peak, where the roll stops, fails.
// - the slow runs' speeds: the walking-pace lane change rolls at 10..12 km/h and the slow chicane below 24 km/h at every
//   sample (the brief's situations; measured 11.30..11.59 and 21.01..21.37 km/h).
constexpr double kEachWay = 0.5, kLaneEnd = 0.5, kLineLeanDeg = 20.0, kLineRollDps = 30.0;
constexpr double kWalkLoKph = 10.0, kWalkHiKph = 12.0, kSlowKph = 24.0;

BOOST_AUTO_TEST_CASE(the_table_is_the_part_and_its_numbers_are_new) {
  test::check_part_list(test::table_names(kRuns), test::kTenthSafe3, 17u);
  // Every speed of the part has four decimals ending in 8 and every friction other than 1 six ending in 8 (docs/
  // danger_history.md, "A tenth fresh held-out set (2026-12-18)"); no seen run has such a number (its speeds have three
  // decimals at most, its frictions five; checked here at those resolutions against every file outside the part, so a
  // seen value that rounds to the part's fails), and no two runs of the part share a speed.
  // 594: the runs seen (294 in scenarios/danger, 300 retired) at least.
  test::check_numbers_are_new(test::table_names(kRuns), test::kTenthSafe3, test::Split::retired, 594u, 4, 6, 8);
}

BOOST_AUTO_TEST_CASE(each_run_is_as_frozen_safe_on_the_plant_and_its_novelty_acts) {
  for (const Run& r : kRuns) {
    const std::string name = r.name;
    const rider::Scenario s = load(name);
    // --- The file as frozen.
    test::check_split(name, s, test::Split::retired, "safe");
    const bool mixed = r.kind == Kind::mixed_slalom || r.kind == Kind::mixed_lane_change;
    if (mixed) BOOST_TEST(s.duration <= 20.0, name);  // a short mixed ride (the brief: 20 s at most)
    else
      test::check_run_time(name, s);
    const bool lane = r.kind == Kind::lane_change || r.kind == Kind::mixed_lane_change;
    BOOST_TEST((s.type == (lane ? io::ManoeuvreType::lane_change : io::ManoeuvreType::slalom)), name);
    if (lane)  // the cosine swerve is the part's one cosine lane change
      BOOST_TEST(((s.lane_change.shape == io::LaneChangeShape::cosine) == (r.novelty.remove == Removal::quintic)), name);
    test::check_in_bands(name, s, r.bands, 1e-9);
    if (r.preview_hi > 0.0)
      BOOST_TEST((s.rider.preview_time >= r.preview_lo - 1e-9 && s.rider.preview_time <= r.preview_hi + 1e-9), name << ": preview_time " << s.rider.preview_time);
    else
      BOOST_TEST(s.rider.preview_time == rider::RiderOptions{}.preview_time, name);
    test::check_frozen_actions(name, s, r.actions, kTorqueBand);
    const double off = lane ? s.lane_change.offset : s.slalom.offset;
    BOOST_TEST(std::copysign(1.0, off) == r.side, name << ": offset " << off);  // a mirrored file fails here
    BOOST_TEST(test::named_right(name) == (r.side < 0), name);

    // --- The plant's truth.
    const test::Truth truth = test::plant_truth(s);
    const runs::RunRecord& rec = truth.rec;
    test::check_safe_to_the_end(name, s, truth);
    test::check_no_slide(name, truth);  // no tyre past its peak, no wheel locked: hard by the transient, not a slide
    test::check_wheels_forward_whole_run(name, rec);
    const test::TransientReading tr = test::read_transient(s, truth, kEachWay);
    const double to_left = tr.to_left, to_right = tr.to_right, first = tr.first, u_f = tr.u_f, u_r = tr.u_r,
                 v_lo = tr.v_lo, v_hi = tr.v_hi;
    BOOST_TEST_MESSAGE(name << ": lean left " << deg(to_left) << ", right " << deg(to_right) << " deg (path " << deg(test::point_mass_lean(s))
                            << ", the lesser " << std::min(to_left, to_right) / test::point_mass_lean(s) << " of it); utilisation front " << u_f
                            << ", rear " << u_r << "; speed " << v_lo << ".." << v_hi << " km/h; at the end lean "
                            << deg(rec.samples.back().Z[ix::phi]) << " deg, roll rate " << deg(rec.samples.back().Z[ix::phi_dot]) << " deg/s");
    test::check_safe_lean(name, s, to_right > to_left ? +1 : -1, to_right > to_left ? to_right : -to_left);
    BOOST_TEST(std::min(to_left, to_right) >= kEachWay * test::point_mass_lean(s), name);
    BOOST_TEST(std::copysign(1.0, off) * first < 0.0, name << ": the first large lean is away from the offset's side");
    if (lane) {
      const double miss = rec.samples.back().Z[ifull::y] - off;
      BOOST_TEST_MESSAGE(name << ": " << miss << " m from the new lane at the end");
      BOOST_TEST(std::abs(miss) < kLaneEnd, name);
    }
    if (3.6 * s.speed < kWalkHiKph) BOOST_TEST((v_lo >= kWalkLoKph && v_hi <= kWalkHiKph), name << ": not at a walking pace");
    else if (3.6 * s.speed < kSlowKph) BOOST_TEST(v_hi < kSlowKph, name);
    for (const auto& p : s.road.patches) {  // the line crossed at the reversal: near upright, rolling fast
      const LineCrossing c = line_crossing(rec, p.friction);
      BOOST_TEST_MESSAGE(name << ": on the line leaning " << c.lean_max_deg << " deg at most, rolling at " << c.roll_min_dps << " deg/s at least");
      BOOST_TEST(c.lean_max_deg <= kLineLeanDeg, name);
      BOOST_TEST(c.roll_min_dps >= kLineRollDps, name);
    }

    // --- What acts: the file without its novelty (docs/danger_history.md, "Safe runs, third part", the table's "what acts").
    const test::Truth bare = test::plant_truth(without(s, r.novelty.remove));
    if (r.novelty.falls) {
      test::check_taken_away(name, "the rider's steering", bare, danger::EventClass::fall);
    } else {
      const auto& u = r.novelty.front ? bare.e.utilisation_f : bare.e.utilisation_r;
      const double moved = *std::max_element(u.begin(), u.end()) - (r.novelty.front ? u_f : u_r);
      BOOST_TEST_MESSAGE(name << " without its novelty: the " << (r.novelty.front ? "front" : "rear") << "'s largest utilisation moves by " << moved);
      test::check_taken_away(name, "its novelty", bare, danger::EventClass::safe);
      BOOST_TEST(moved / r.novelty.d_util >= kActsFraction, name << ": its novelty moves " << moved << ", measured " << r.novelty.d_util);
    }
    if (r.flick.peak_dps > 0.0) {  // the flick: the push's reversal rolls at 60 deg/s or more, and by the push
      const double t0 = s.input_events.front().station / s.speed;
      const FlickPeak with = flick_peak(rec, t0, s.vehicle.g), no = flick_peak(bare.rec, t0, s.vehicle.g);
      BOOST_TEST_MESSAGE(name << ": the flick's peak roll rate " << with.dps << " deg/s at a lean of " << with.lean_deg << " deg (steady-turn lean "
                              << with.steady_deg << "); without the push " << no.dps << " deg/s");
      BOOST_TEST(with.dps >= kFlickMinDps, name);
      // Both flicks' headers: at the peak the lean is short of the steady-turn lean of a turn to its side (r > 0 turns
      // left, phi < 0 leans left: opposite signs of lean_deg and steady_deg).
      BOOST_TEST(with.lean_deg * with.steady_deg < 0.0, name << ": the yaw rate at the peak turns to the lean's side");
      BOOST_TEST(std::abs(with.lean_deg) < std::abs(with.steady_deg), name << ": the lean short of the steady-turn lean");
      BOOST_TEST((with.dps - no.dps) / (r.flick.peak_dps - r.flick.bare_dps) >= kActsFraction, name);
    }
  }
}
