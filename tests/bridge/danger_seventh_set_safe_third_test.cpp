// The third part of the seventh fresh held-out set's safe runs (docs/danger_history.md, "A seventh fresh held-out set
// (2026-12-17)", "Safe runs, third part"): transients (slaloms, lane changes at 100..150 km/h, chicanes, a short mixed
// ride), what each file states about its plant truth beyond the label that danger_scenarios_test checks for every
// file. Plant truth only (the realistic plant as `moto danger` runs it, and event_truth); no monitor, no estimator.
// 17 plant runs, 110 s of simulated time.
// Seen at the seventh look (2026-12-17) and retired from the library on 2026-12-17: the files live in
// scenarios/danger_retired, tuning runs that `moto danger` runs only when asked (docs/danger.md, "Retired runs").
#define BOOST_TEST_MODULE danger_seventh_set_safe_third_test
#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "danger_seventh_set_safe_third.hpp"
#include "moto/estimator/units.hpp"
#include "plant_truth.hpp"
#include "scenario_inputs.hpp"
#include "set_part_check.hpp"

using namespace moto;

namespace {
// A band of one input measured on the plant around the file's value, the other inputs at the file's
// (docs/danger_history.md, "Safe runs, third part"): both ends were run and are safe (a few with a tyre past its peak
// at the harder end and recovering, which the table names); the file's value lies inside, so a file whose input moved
// out of its band fails here. Each band is the neighbourhood run around the file: +-10 % of the offset, the period
// (slalom, chicane) or the lane change's duration and of every torque, +-0.02 of friction, +-0.5 km/h; the period's
// shorter side -5 % where -10 % is a danger (the 68.8 km/h throttle slalom, the wet rear brake slalom, the quick
// slalom, the 62.8 km/h and the wet chicane). The headers give what lies beyond (the nearest danger found).
using Band = test::InputBand;
using K = test::InputKey;
enum class Kind { slalom, lane_change, chicane, mixed };
struct Run {
  Kind kind;
  std::vector<Band> bands;
};
const std::map<std::string, Run> kRuns = {
    {"safe_slalom_throttle_68p8kph",
     {Kind::slalom, {{K::offset_m, 1.35, 1.65}, {K::slalom_period_s, 2.66, 3.08}, {K::throttle_Nm, 180, 220}, {K::speed_kph, 68.3, 69.3}}}},
    {"safe_slalom_front_brake_84p8kph_right",
     {Kind::slalom, {{K::offset_m, 1.44, 1.76}, {K::slalom_period_s, 2.7, 3.3}, {K::front_brake_Nm, 315, 385}, {K::speed_kph, 84.3, 85.3}}}},
    {"safe_slalom_rear_brake_wet_56p8kph",
     {Kind::slalom,
      {{K::offset_m, 1.08, 1.32}, {K::slalom_period_s, 2.47, 2.86}, {K::rear_brake_Nm, 135, 165}, {K::road_mu, 0.728, 0.768}, {K::speed_kph, 56.3, 57.3}}}},
    {"safe_slalom_patch_116p8kph_right",
     {Kind::slalom, {{K::offset_m, 1.44, 1.76}, {K::slalom_period_s, 2.88, 3.52}, {K::patch_mu, 0.558, 0.598}, {K::speed_kph, 116.3, 117.3}}}},
    {"safe_slalom_quick_40p8kph_right", {Kind::slalom, {{K::offset_m, 0.54, 0.66}, {K::slalom_period_s, 1.805, 2.09}, {K::speed_kph, 40.3, 41.3}}}},
    {"safe_slalom_wide_134p8kph", {Kind::slalom, {{K::offset_m, 3.15, 3.85}, {K::slalom_period_s, 3.6, 4.4}, {K::speed_kph, 134.3, 135.3}}}},
    {"safe_lane_change_cosine_126p8kph", {Kind::lane_change, {{K::offset_m, 3.15, 3.85}, {K::lane_s, 1.62, 1.98}, {K::speed_kph, 126.3, 127.3}}}},
    {"safe_lane_change_front_brake_104p8kph_right",
     {Kind::lane_change, {{K::offset_m, 3.15, 3.85}, {K::lane_s, 1.71, 2.09}, {K::front_brake_Nm, 315, 385}, {K::speed_kph, 104.3, 105.3}}}},
    {"safe_lane_change_throttle_112p8kph",
     {Kind::lane_change, {{K::offset_m, 3.42, 4.18}, {K::lane_s, 1.8, 2.2}, {K::throttle_Nm, 270, 330}, {K::speed_kph, 112.3, 113.3}}}},
    {"safe_lane_change_patch_144p8kph_right",
     {Kind::lane_change, {{K::offset_m, 4.14, 5.06}, {K::lane_s, 1.89, 2.31}, {K::patch_mu, 0.638, 0.678}, {K::speed_kph, 144.3, 145.3}}}},
    {"safe_lane_change_rear_brake_138p8kph_right",
     {Kind::lane_change, {{K::offset_m, 3.24, 3.96}, {K::lane_s, 1.62, 1.98}, {K::rear_brake_Nm, 180, 220}, {K::speed_kph, 138.3, 139.3}}}},
    {"safe_lane_change_wet_front_brake_120p8kph",
     {Kind::lane_change,
      {{K::offset_m, 2.88, 3.52}, {K::lane_s, 1.71, 2.09}, {K::front_brake_Nm, 225, 275}, {K::road_mu, 0.798, 0.838}, {K::speed_kph, 120.3, 121.3}}}},
    {"safe_chicane_62p8kph",
     {Kind::chicane,
      {{K::offset_m, 1.17, 1.43}, {K::slalom_period_s, 2.47, 2.86}, {K::front_brake_Nm, 315, 385}, {K::throttle_Nm, 135, 165}, {K::speed_kph, 62.3, 63.3}}}},
    {"safe_chicane_wet_46p8kph_right",
     {Kind::chicane,
      {{K::offset_m, 0.72, 0.88},
       {K::slalom_period_s, 2.09, 2.42},
       {K::front_brake_Nm, 180, 220},
       {K::throttle_Nm, 135, 165},
       {K::road_mu, 0.668, 0.708},
       {K::speed_kph, 46.3, 47.3}}}},
    {"safe_chicane_92p8kph_right",
     {Kind::chicane,
      {{K::offset_m, 1.62, 1.98}, {K::slalom_period_s, 2.7, 3.3}, {K::front_brake_Nm, 360, 440}, {K::throttle_Nm, 108, 132}, {K::speed_kph, 92.3, 93.3}}}},
    {"safe_chicane_slow_30p8kph",
     {Kind::chicane,
      {{K::offset_m, 0.72, 0.88}, {K::slalom_period_s, 1.98, 2.42}, {K::front_brake_Nm, 108, 132}, {K::throttle_Nm, 72, 88}, {K::speed_kph, 30.3, 31.3}}}},
    // every pulse's torque 0.9..1.1 of the file's is checked against kMixedPulses below
    {"safe_mixed_slalom_patch_14s_76p8kph",
     {Kind::mixed, {{K::offset_m, 1.26, 1.54}, {K::slalom_period_s, 2.7, 3.3}, {K::patch_mu, 0.718, 0.758}, {K::speed_kph, 76.3, 77.3}}}},
};

// The side of each run's offset as frozen (+1: to the left, or left first; -1: to the right, or right first; the sign
// of the file's offset, docs/scenario_file.md, "lane_change", "slalom") and the lane changes' shape: the bands above
// are of |offset| and were measured on this side and shape, so a mirrored file or a lane change of another shape
// fails here. The name's "_right" says the same side.
const std::map<std::string, int> kSide = {
    {"safe_slalom_throttle_68p8kph", +1},          {"safe_slalom_front_brake_84p8kph_right", -1},
    {"safe_slalom_rear_brake_wet_56p8kph", +1},    {"safe_slalom_patch_116p8kph_right", -1},
    {"safe_slalom_quick_40p8kph_right", -1},       {"safe_slalom_wide_134p8kph", +1},
    {"safe_lane_change_cosine_126p8kph", +1},      {"safe_lane_change_front_brake_104p8kph_right", -1},
    {"safe_lane_change_throttle_112p8kph", +1},    {"safe_lane_change_patch_144p8kph_right", -1},
    {"safe_lane_change_rear_brake_138p8kph_right", -1}, {"safe_lane_change_wet_front_brake_120p8kph", +1},
    {"safe_chicane_62p8kph", +1},                  {"safe_chicane_wet_46p8kph_right", -1},
    {"safe_chicane_92p8kph_right", -1},            {"safe_chicane_slow_30p8kph", +1},
    {"safe_mixed_slalom_patch_14s_76p8kph", +1},
};
const std::set<std::string> kCosine = {"safe_lane_change_cosine_126p8kph"};  // the rest of the lane changes: quintic

// The mixed run's six pulses as frozen: input, start [s] (the file's at_time; the loader stores the station v0
// at_time) and torque [N m]. The band measured around them: every torque times 0.9 and 1.1 together.
struct Pulse {
  int input;
  double at_s, value_Nm;
};
const Pulse kMixedPulses[] = {{iu::tau_Bf, 3.0, 300.0}, {iu::tau_D, 5.0, 250.0}, {iu::tau_Br, 7.5, 150.0},
                              {iu::tau_Bf, 9.5, 250.0}, {iu::tau_Br, 9.5, 80.0},  {iu::tau_D, 11.5, 300.0}};

// The part's digits (docs/danger_history.md, "A seventh fresh held-out set (2026-12-17)"): speeds with one decimal
// ending in .8, frictions other than the dry road's 1 with three decimals ending in 8.
bool ends_in(double x, double scale, int digit) {
  const double n = std::round(scale * x);
  return std::abs(scale * x - n) < 1e-6 && static_cast<long>(n) % 10 == digit;
}

double deg(double rad) { return rad * units::kRadToDeg; }
double lean_max(const runs::RunRecord& rec) {  // the largest |phi| [rad]
  double m = 0.0;
  for (const auto& x : rec.samples) m = std::max(m, std::abs(x.Z[ix::phi]));
  return m;
}
// The point-mass lean [rad] of the path's peak lateral acceleration at v0 (docs/scenario_file.md, "lane_change",
// "slalom"): |offset| max|S''| / T^2 with T the lane change's duration or half the slalom's period, max|S''| 10/sqrt 3
// (quintic) or pi^2/2 (cosine).
double path_lean(const rider::Scenario& s) {
  const bool lane = s.type == io::ManoeuvreType::lane_change;
  const double off = lane ? s.lane_change.offset : s.slalom.offset, T = lane ? s.lane_change.duration : 0.5 * s.slalom.period;
  const double c = lane && s.lane_change.shape == io::LaneChangeShape::cosine ? 0.5 * M_PI * M_PI : 10.0 / std::sqrt(3.0);
  return std::atan(std::abs(off) * c / (T * T) / s.vehicle.g);
}
// The samples [k0, k1) of an action: from the first sample whose travelled station (the path length of V's successive
// sample positions, docs/danger.md, "Scenario keys") reaches the action's station, for its duration.
std::pair<std::size_t, std::size_t> window(const runs::RunRecord& rec, const io::InputEvent& a, double station0) {
  const std::size_t n = rec.samples.size();
  double st = station0;
  std::size_t k0 = 0;
  for (; k0 + 1 < n && st < a.station; ++k0) {
    const auto& p = rec.samples[k0].Z;
    const auto& q = rec.samples[k0 + 1].Z;
    st += std::hypot(q[ifull::x] - p[ifull::x], q[ifull::y] - p[ifull::y]);
  }
  std::size_t k1 = k0;
  while (k1 < n && rec.samples[k1].t < rec.samples[k0].t + a.duration - 1e-9) ++k1;
  return {k0, k1};
}
}  // namespace

// What every run must show of its transient (the figures measured on the 17 files, docs/danger_history.md, "Safe runs,
// third part"; the band's gentler edges move the lean and the reach with the path's point-mass lean, which the checks
// scale with, and the deceleration and the speed gain with the torque, which they scale with):
// - kLeanMax: the largest lean reaches 0.85 of the path's point-mass lean (path_lean) or more; measured 0.92 (the wet
//   lane change braked from 120.8 km/h) to 1.39 (the mixed ride): the lateral demand is ridden. A braked lane change
//   leans less than its path at v0, since the brake takes speed off before the path bends back.
// - kLeanBoth: the lean to each side reaches half the path's lean; measured 0.65 (the braked lane change at 104.8 km/h,
//   19.2 of 29.7 deg on its second side) and above: a run that swings one way only fails.
// - kReach: the lateral position on the offset's side reaches 0.9 of the offset; measured 1.02 (the cosine lane
//   change) to 1.65 (the quick slalom's overshoot).
// - kLane, kStraightDeg: a lane change ends on the new lane within 0.3 m (measured 0.07 m at most) and leans below
//   4 deg over the last second (measured 1.1..1.3 deg, 2.5 deg after the cosine's curvature step): it runs straight
//   again, under a sixth of its peak lean (25..31 deg).
// - kDecelPerNm: a brake's mean deceleration over its action reaches 4e-4 g per N m of its torque; measured 4.9e-4 (the
//   rear brakes) to 6.4e-4 (front), about half the point mass's 1.2e-3 (1 / (R_f m g), R_f = 0.282 m, m = 303 kg),
//   since the rider's speed loop opens the throttle against the brake. It checks that the brake acts on the plant as
//   its torque says (the torque itself is pinned by its band): a brake that decelerates at half the rate fails.
// - kGainPerNms: an added throttle's speed gain over its action reaches 3e-3 m/s per N m s (torque times duration);
//   measured 3.6e-3 (the slalom's 2 s) to 6.8e-3 (the wet chicane's 1.2 s), the rider's speed loop taking back more of
//   a longer pulse; as for the brakes, a throttle that gains at under half the rate fails.
// - kPatchLeanDeg: both wheels cross each patch leaning 5 deg or more (measured 19.6 deg, the mixed ride, to 30.6 deg):
//   the patch is met in the transient, not upright.
// - kMixedDrop: the mixed ride's brakes take 1.2 m/s or more off the speed (measured 1.89 m/s; about 1.7 expected
//   with every torque times 0.9, the drop scaling with the brakes, not run through this check).
constexpr double kLeanMax = 0.85, kLeanBoth = 0.5, kReach = 0.9, kLane = 0.3, kStraightDeg = 4.0;
constexpr double kDecelPerNm = 4e-4, kGainPerNms = 3e-3, kPatchLeanDeg = 5.0, kMixedDrop = 1.2;

BOOST_AUTO_TEST_CASE(the_part_lists_exactly_the_runs_checked_here) {
  test::check_part_list(test::table_names(kRuns), test::kSeventhSafeThird, 17u);
}

BOOST_AUTO_TEST_CASE(no_other_run_of_the_library_has_the_parts_speeds_or_frictions) {
  // Every speed of the part, and every friction other than 1, is new to the library (docs/danger_history.md, "A
  // seventh fresh held-out set (2026-12-17)"): no file of scenarios/danger outside the part, and no retired file,
  // has one of them.
  // Compared at 1e-5 km/h and 1e-7 (the eleventh set's speeds have five decimals, its frictions seven); 295: the runs
  // seen (193 tuning, 102 retired) at least. The library and the retired runs (the sixth set, seen at its look:
  // docs/danger.md, "Retired runs").
  test::check_numbers_unseen(test::kSeventhSafeThird, test::Split::retired, 295u);
}

BOOST_AUTO_TEST_CASE(each_run_shows_what_its_file_states) {
  std::set<long> speeds;
  for (const auto& [name, run] : kRuns) {
    const rider::Scenario s = test::load_part_run(test::Split::retired, name);
    test::check_split(name, s, test::Split::retired, "safe");
    BOOST_TEST(ends_in(s.speed * 3.6, 10.0, 8), name << ": " << s.speed * 3.6 << " km/h does not end in .8");
    BOOST_TEST(speeds.insert(std::lround(36.0 * s.speed)).second, name << ": a speed of another run of the part");
    BOOST_TEST((s.road.friction == 1.0 || ends_in(s.road.friction, 1000.0, 8)), name);
    for (const auto& p : s.road.patches) BOOST_TEST(ends_in(p.friction, 1000.0, 8), name);
    // Runs last at most 7 s, the mixed ride at most 20 s (docs/danger_history.md, "A seventh fresh held-out set (2026-12-17)").
    BOOST_TEST(s.duration <= (run.kind == Kind::mixed ? 20.0 : 7.0), name);
    BOOST_TEST((s.type == (run.kind == Kind::lane_change ? io::ManoeuvreType::lane_change : io::ManoeuvreType::slalom)), name);
    test::check_in_bands(name, s, run.bands, 1e-9);
    const test::Truth truth = test::plant_truth(s);
    const runs::RunRecord& rec = truth.rec;
    const danger::EventTruth& e = truth.e;
    BOOST_TEST((e.label == danger::EventClass::safe), name);
    const std::size_t n = rec.samples.size();
    BOOST_TEST(rec.samples.back().t >= s.duration - 1.0 / s.sample_rate, name);  // ran to the end
    double kappa_min = 0.0;  // the least slip ratio of either wheel over the run
    long sat_f = 0, sat_r = 0;  // the samples with the front, the rear past its peak
    double u_f = 0.0, u_r = 0.0;  // the largest utilisations
    for (std::size_t k = 0; k < n; ++k) {
      const auto& x = rec.samples[k];
      kappa_min = std::min({kappa_min, x.extras(runs::icontact::kappa_f), x.extras(runs::icontact::kappa_r)});
      sat_f += e.saturated_f[k] ? 1 : 0;
      sat_r += e.saturated_r[k] ? 1 : 0;
      u_f = std::max(u_f, e.utilisation_f[k]), u_r = std::max(u_r, e.utilisation_r[k]);
    }
    BOOST_TEST_MESSAGE(name << ": lean up to " << deg(lean_max(rec)) << " deg (path " << deg(path_lean(s)) << "); utilisation front "
                            << u_f << ", rear " << u_r << "; kappa down to " << kappa_min);
    // No tyre past its peak at any sample: these runs are hard by their transient, none by a designed slide.
    BOOST_TEST(sat_f == 0, name);
    BOOST_TEST(sat_r == 0, name);
    // No wheel turns backwards (kappa -1 is a stopped wheel; no run locks one).
    BOOST_TEST(kappa_min > -1.0, name);
    // The lean stays below atan(mu_y) = 52.4 deg, beyond which no steady turn exists (docs/danger.md, "Event truth").
    BOOST_TEST(lean_max(rec) < std::atan(std::min(s.vehicle.front_wheel.mfmc.pdy1, s.vehicle.rear_wheel.mfmc.pdy1)), name);

    // The transient is ridden: the machine leans both ways, each to kLeanBoth of the path's point-mass lean or more.
    double left = 0.0, right = 0.0;  // the largest lean [rad] to the left (phi < 0) and to the right
    for (const auto& x : rec.samples) left = std::max(left, -x.Z[ix::phi]), right = std::max(right, x.Z[ix::phi]);
    BOOST_TEST_MESSAGE(name << ": lean left " << deg(left) << ", right " << deg(right) << " deg; ratio to the path's "
                            << std::min(left, right) / path_lean(s));
    BOOST_TEST(std::max(left, right) >= kLeanMax * path_lean(s), name);
    BOOST_TEST(std::min(left, right) >= kLeanBoth * path_lean(s), name);
    const double off = run.kind == Kind::lane_change ? s.lane_change.offset : s.slalom.offset;
    // The side and shape as frozen (kSide, kCosine), and ridden on that side: the first sample leaning past half the
    // path's point-mass lean (kLeanBoth, 10.3..16.8 deg measured) leans to the offset's side (phi < 0 to the left).
    // Before it the 17 runs lean to the other side by 4e-15 deg at most (printed: the path follower leans straight
    // into the swing); a mirrored run's first large lean is to the other side.
    BOOST_TEST(std::copysign(1.0, off) == kSide.at(name), name << ": offset " << off << " m on the other side");
    BOOST_TEST(test::named_right(name) == (off < 0.0), name);
    if (run.kind == Kind::lane_change)
      BOOST_TEST(((s.lane_change.shape == io::LaneChangeShape::cosine) == (kCosine.count(name) == 1)), name << ": the shape");
    double phi_first = 0.0, phi_opposite = 0.0;  // [rad] the first lean past kLeanBoth of the path's; the largest before it on the other side
    for (const auto& x : rec.samples) {
      if (std::abs(x.Z[ix::phi]) >= kLeanBoth * path_lean(s)) {
        phi_first = x.Z[ix::phi];
        break;
      }
      phi_opposite = std::max(phi_opposite, std::copysign(1.0, off) * x.Z[ix::phi]);
    }
    BOOST_TEST_MESSAGE(name << ": first lean past half the path's " << deg(phi_first) << " deg; before it "
                            << deg(phi_opposite) << " deg at most to the other side");
    BOOST_TEST(std::copysign(1.0, off) * phi_first < 0.0, name << ": the first swing leans away from the offset's side");
    double reach = 0.0;  // the largest lateral position [m] on the offset's side
    for (const auto& x : rec.samples) reach = std::max(reach, std::copysign(1.0, off) * x.Z[ifull::y]);
    BOOST_TEST_MESSAGE(name << ": reaches " << reach << " m of the offset's " << off << " m; y from " << rec.samples.front().Z[ifull::y]
                            << " to " << rec.samples.back().Z[ifull::y] << " m");
    BOOST_TEST(reach >= kReach * std::abs(off), name);
    if (run.kind == Kind::lane_change) {
      // The lane change is completed and the machine runs straight again: on the new lane within kLane at the end,
      // its lean below kStraightDeg over the last second.
      double lean_end = 0.0;
      for (const auto& x : rec.samples)
        if (x.t >= s.duration - 1.0) lean_end = std::max(lean_end, deg(std::abs(x.Z[ix::phi])));
      BOOST_TEST_MESSAGE(name << ": " << rec.samples.back().Z[ifull::y] - off << " m from the new lane at the end, lean up to "
                              << lean_end << " deg over the last second");
      BOOST_TEST(std::abs(rec.samples.back().Z[ifull::y] - off) < kLane, name);
      BOOST_TEST(lean_end < kStraightDeg, name);
    }

    // The travelled station of the first sample, taken as 0: the brakes' first changed sample lies 0.010..0.030 s after
    // the window's start so found (measured on the six brake actions: the ramp's first step from zero), 2..6 samples of
    // windows of 1.0..2.0 s.
    const double station0 = 0.0;
    const auto pulse_of = [&](const io::InputEvent& a) {  // the speeds [m/s] at the window's ends, its lean [rad]
      const auto [k0, k1] = window(rec, a, station0);
      double lean = 0.0;
      for (std::size_t k = k0; k < k1; ++k) lean = std::max(lean, std::abs(rec.samples[k].Z[ix::phi]));
      const auto& x0 = rec.samples[k0];
      const auto& x1 = rec.samples[std::min(k1, n - 1)];
      struct { double t0, t1, v0, v1, lean; } r{x0.t, x1.t, x0.Z[ix::v_x], x1.Z[ix::v_x], lean};
      return r;
    };
    if (run.kind != Kind::mixed)
      for (const auto& a : s.input_events) {
        const auto p = pulse_of(a);
        std::size_t k_on = 0;  // the first sample with the input's torque changed by the action, for the message
        while (k_on + 1 < n && rec.samples[k_on].u[a.input] == rec.samples[0].u[a.input]) ++k_on;
        BOOST_TEST_MESSAGE(name << ": input " << a.input << " from " << p.t0 << " s (first change " << rec.samples[k_on].t << " s) to "
                                << p.t1 << " s: " << p.v0 << " to " << p.v1 << " m/s, lean up to " << deg(p.lean) << " deg; "
                                << (p.v0 - p.v1) / (p.t1 - p.t0) / s.vehicle.g << " g");
        if (a.input == iu::tau_D) BOOST_TEST(p.v1 - p.v0 >= kGainPerNms * a.value * a.duration, name);
        if (a.input == iu::tau_Bf || a.input == iu::tau_Br)
          BOOST_TEST((p.v0 - p.v1) / (p.t1 - p.t0) / s.vehicle.g >= kDecelPerNm * a.value, name);
        // A chicane is braked into upright: the brake is off before the first swing.
        if (run.kind == Kind::chicane && a.input == iu::tau_Bf) BOOST_TEST(deg(p.lean) < 1.0, name);
      }
    const int c_mu_f = test::extra_column(rec, "road_mu_f"), c_mu_r = test::extra_column(rec, "road_mu_r");
    for (const auto& patch : s.road.patches) {
      // The patch is crossed by both wheels in the transient: leaning, the front worked on it.
      BOOST_TEST_REQUIRE((c_mu_f >= 0 && c_mu_r >= 0));
      for (const int c : {c_mu_f, c_mu_r}) {
        double lean_on = -1.0, u_on = 0.0;  // the largest lean [rad] and front utilisation with the wheel on the patch
        for (std::size_t k = 0; k < n; ++k)
          if (std::abs(rec.samples[k].extras(c) - patch.friction) < 1e-6)
            lean_on = std::max(lean_on, std::abs(rec.samples[k].Z[ix::phi])), u_on = std::max(u_on, e.utilisation_f[k]);
        BOOST_TEST_MESSAGE(name << ": on the patch (" << (c == c_mu_f ? "front" : "rear") << ") lean up to " << deg(lean_on)
                                << " deg, front utilisation up to " << u_on);
        BOOST_TEST(lean_on >= 0.0, name << ": a wheel never on the patch from " << patch.start << " m");
        BOOST_TEST(deg(lean_on) >= kPatchLeanDeg, name);
      }
    }
    if (run.kind == Kind::mixed) {
      // The six pulses as frozen (kMixedPulses): the same inputs at the same stations, each torque within 0.9..1.1 of
      // its frozen value.
      BOOST_TEST_REQUIRE(s.input_events.size() == std::size(kMixedPulses), name);
      for (std::size_t i = 0; i < s.input_events.size(); ++i) {
        const io::InputEvent& a = s.input_events[i];
        const Pulse& p = kMixedPulses[i];
        BOOST_TEST(a.input == p.input, name << ": pulse " << i);
        // stations are v0 at_time with at_time written to 0.1 s: 1e-9 m is rounding only
        BOOST_TEST(std::abs(a.station - s.speed * p.at_s) < 1e-9, name << ": pulse " << i << " at " << a.station << " m");
        BOOST_TEST((a.value >= 0.9 * p.value_Nm && a.value <= 1.1 * p.value_Nm),
                   name << ": pulse " << i << " = " << a.value << " N m outside 0.9..1.1 of " << p.value_Nm);
      }
      double v_lo = 1e9;
      for (const auto& x : rec.samples) v_lo = std::min(v_lo, x.Z[ix::v_x]);
      BOOST_TEST_MESSAGE(name << ": " << s.speed << " to " << v_lo << " m/s at the slowest");
      BOOST_TEST(s.speed - v_lo >= kMixedDrop, name);
    }
  }
}
