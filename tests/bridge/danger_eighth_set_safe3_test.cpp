// The third part of the eighth fresh held-out set's safe runs (docs/danger_history.md, "An eighth fresh held-out set
// (2026-12-17)", "Safe runs, third part"): transients (slaloms, lane changes at 100..150 km/h, chicanes, a short mixed
// ride) and what each file states about its plant truth beyond the label that danger_scenarios_test checks for every
// file. Plant truth only (the realistic plant as `moto danger` runs it, and event_truth); no monitor, no estimator.
// 16 plant runs, 102 s of simulated time. One table of expectations (kRuns), one loop over it.
// Seen at the eighth look (2026-12-17) and retired from the library on 2026-12-18: the files live in
// scenarios/danger_retired, tuning runs that `moto danger` runs only when asked (docs/danger.md, "Retired runs").
#define BOOST_TEST_MODULE danger_eighth_set_safe3_test
#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <string>
#include <vector>

#include "danger_eighth_set_safe3.hpp"
#include "moto/estimator/units.hpp"
#include "plant_truth.hpp"
#include "safe_run_check.hpp"
#include "scenario_inputs.hpp"
#include "set_part_check.hpp"

using namespace moto;

namespace {
using K = test::InputKey;
enum class Kind { slalom, lane_change, chicane, mixed };

// One run as frozen. bands: inputs measured on the plant around the file's value, one at a time, the others at the
// file's, both ends safe (docs/danger_history.md, "Safe runs, third part", the table's "band"); the file's value lies
// inside, so a file whose input moved out of its band fails. actions: each [[input]] of the file in order, its input,
// start and duration as frozen and its frozen torque [N m]; every torque was measured at 0.9 and 1.1 of it (each alone;
// the mixed ride's all together), so the file's must lie within kTorqueBand of it. preview_lo, preview_hi: the rider's
// preview band [s] ([rider] preview_time, a key scenario_inputs.hpp does not read; NaN where the file has none).
// top_patch_lo, top_patch_hi: the band of the file's highest patch friction [-] where it has two different ones
// (K::patch_mu reads the lowest only); NaN otherwise.
// An action as frozen: input, the file's at_time and duration [s], value [N m] (tests/support/set_part_check.hpp).
using Action = test::FrozenAction;
struct Run {
  const char* name;
  Kind kind;
  int side;     // +1: the offset to the left (a slalom left first), -1: to the right (docs/scenario_file.md)
  bool cosine;  // a cosine lane change (the others quintic)
  std::vector<test::InputBand> bands;
  std::vector<Action> actions;
  double preview_lo = std::nan(""), preview_hi = std::nan("");
  double top_patch_lo = std::nan(""), top_patch_hi = std::nan("");
};
constexpr double kTorqueBand = 0.1;  // every torque measured at -10 % and +10 %
constexpr int Bf = iu::tau_Bf, Br = iu::tau_Br, D = iu::tau_D, T = iu::tau;

// The bands: offset, period or lane change duration +-10 %, friction +-0.02, speed +-0.5 km/h, the rider's key
// +-10 %; the period's short side at -5 % where -10 % is a danger (the weak rider's, the both-brakes and the wet
// throttle slaloms, the rear-trail chicane) or leaves the front past its peak (safe_chicane_trail_brake_66p38kph and
// the patch-exit chicane; the bar push slalom's -10 % is in its band with the front past its peak and recovering, as
// its file says).
const std::vector<Run> kRuns = {
    {"safe_slalom_weak_rider_72p38kph", Kind::slalom, +1, false,
     {{K::offset_m, 1.26, 1.54}, {K::slalom_period_s, 2.85, 3.3}, {K::rider_steer_limit_Nm, 36, 44}, {K::speed_kph, 71.88, 72.88}}, {}},
    {"safe_slalom_two_patches_94p58kph_right", Kind::slalom, -1, false,
     {{K::offset_m, 1.53, 1.87}, {K::slalom_period_s, 2.88, 3.52}, {K::patch_mu, 0.6038, 0.6438}, {K::speed_kph, 94.08, 95.08}}, {},
     std::nan(""), std::nan(""), 0.4838, 0.7038},  // the second patch 0.6838: measured at -0.2 (rear at its peak) and +0.02
    {"safe_slalom_bar_push_58p48kph", Kind::slalom, +1, false,
     {{K::offset_m, 1.08, 1.32}, {K::slalom_period_s, 2.52, 3.08}, {K::speed_kph, 57.98, 58.98}}, {{T, 3.0, 0.3, 30}}},
    {"safe_slalom_both_brakes_102p38kph", Kind::slalom, +1, false,
     {{K::offset_m, 1.62, 1.98}, {K::slalom_period_s, 3.04, 3.52}, {K::speed_kph, 101.88, 102.88}}, {{Bf, 3.2, 1.2, 300}, {Br, 3.2, 1.2, 120}}},
    {"safe_slalom_throttle_wet_48p78kph_right", Kind::slalom, -1, false,
     {{K::offset_m, 0.9, 1.1}, {K::slalom_period_s, 2.375, 2.75}, {K::road_mu, 0.7038, 0.7438}, {K::speed_kph, 48.28, 49.28}}, {{D, 2.9, 1.6, 150}}},
    {"safe_lane_change_both_brakes_108p48kph", Kind::lane_change, +1, false,
     {{K::offset_m, 2.88, 3.52}, {K::lane_s, 1.62, 1.98}, {K::speed_kph, 107.98, 108.98}}, {{Bf, 1.4, 1.2, 300}, {Br, 1.4, 1.2, 150}}},
    {"safe_lane_change_cosine_front_brake_132p18kph_right", Kind::lane_change, -1, true,
     {{K::offset_m, 3.06, 3.74}, {K::lane_s, 1.89, 2.31}, {K::speed_kph, 131.68, 132.68}}, {{Bf, 1.3, 1.2, 250}}},
    {"safe_lane_change_bar_push_146p38kph", Kind::lane_change, +1, false,
     {{K::offset_m, 3.78, 4.62}, {K::lane_s, 1.89, 2.31}, {K::speed_kph, 145.88, 146.88}}, {{T, 2.25, 0.3, 80}}},
    {"safe_lane_change_two_patches_wet_114p58kph_right", Kind::lane_change, -1, false,
     {{K::offset_m, 2.7, 3.3}, {K::lane_s, 1.71, 2.09}, {K::road_mu, 0.8038, 0.8438}, {K::patch_mu, 0.4438, 0.4838}, {K::speed_kph, 114.08, 115.08}},
     {}},
    {"safe_lane_change_late_rider_124p78kph", Kind::lane_change, +1, false,
     {{K::offset_m, 2.97, 3.63}, {K::lane_s, 1.8, 2.2}, {K::speed_kph, 124.28, 125.28}}, {}, 0.135, 0.165},
    {"safe_lane_change_throttle_wet_138p38kph_right", Kind::lane_change, -1, false,
     {{K::offset_m, 3.42, 4.18}, {K::lane_s, 1.89, 2.31}, {K::road_mu, 0.8338, 0.8738}, {K::speed_kph, 137.88, 138.88}}, {{D, 1.2, 1.8, 300}}},
    {"safe_chicane_trail_brake_66p38kph", Kind::chicane, +1, false,
     {{K::offset_m, 1.17, 1.43}, {K::slalom_period_s, 2.66, 3.08}, {K::speed_kph, 65.88, 66.88}}, {{Bf, 1.0, 1.3, 300}, {D, 4.1, 1.2, 120}}},
    {"safe_chicane_patch_exit_54p78kph_right", Kind::chicane, -1, false,
     {{K::offset_m, 1.08, 1.32}, {K::slalom_period_s, 2.47, 2.86}, {K::patch_mu, 0.5438, 0.5838}, {K::speed_kph, 54.28, 55.28}},
     {{Bf, 0.8, 1.0, 250}, {D, 3.95, 1.2, 100}}},
    {"safe_chicane_both_brakes_wet_78p58kph", Kind::chicane, +1, false,
     {{K::offset_m, 1.26, 1.54}, {K::slalom_period_s, 2.7, 3.3}, {K::road_mu, 0.7638, 0.8038}, {K::speed_kph, 78.08, 79.08}},
     {{Bf, 0.8, 1.0, 250}, {Br, 0.8, 1.0, 100}, {D, 4.25, 1.2, 120}}},
    {"safe_chicane_rear_trail_36p48kph_right", Kind::chicane, -1, false,
     {{K::offset_m, 0.9, 1.1}, {K::slalom_period_s, 2.09, 2.42}, {K::speed_kph, 35.98, 36.98}}, {{Br, 1.2, 1.5, 80}, {D, 3.65, 1.0, 60}}},
    {"safe_mixed_slalom_push_12s_wet_90p18kph_right", Kind::mixed, -1, false,
     {{K::offset_m, 1.35, 1.65}, {K::slalom_period_s, 2.88, 3.52}, {K::road_mu, 0.7738, 0.8138}, {K::patch_mu, 0.6338, 0.6738}, {K::speed_kph, 89.68, 90.68}},
     {{Bf, 3.0, 0.8, 250}, {D, 5.0, 1.0, 200}, {T, 7.0, 0.3, 15}, {Br, 8.5, 0.6, 120}, {Bf, 10.0, 0.8, 200}, {Br, 10.0, 0.8, 80}}},
};

// The part's number format (docs/danger_history.md, "An eighth fresh held-out set (2026-12-17)", "Protocol"): a speed
// [km/h] with two decimals, the last 8 and the first not 0; a friction other than 1 with four decimals, the last 8.
bool speed_format(double kph) {
  const double n = std::round(100.0 * kph);
  return std::abs(100.0 * kph - n) < 1e-6 && std::lround(n) % 10 == 8 && std::lround(n) / 10 % 10 != 0;
}
bool friction_format(double mu) {
  const double n = std::round(1e4 * mu);
  return std::abs(1e4 * mu - n) < 1e-7 && std::lround(n) % 10 == 8;
}

// The point-mass lean [rad] of the path's peak lateral acceleration at v0 (docs/scenario_file.md, "lane_change",
// "slalom"): atan(|offset| c / (T^2 g)), T the lane change's duration or half the slalom's period, c the shape's
// max |S''|: 10 / sqrt 3 (quintic) or pi^2 / 2 (cosine).
double path_lean(const rider::Scenario& s) {
  const bool lane = s.type == io::ManoeuvreType::lane_change;
  const double off = std::abs(lane ? s.lane_change.offset : s.slalom.offset);
  const double T = lane ? s.lane_change.duration : 0.5 * s.slalom.period;
  const double c = lane && s.lane_change.shape == io::LaneChangeShape::cosine ? 0.5 * M_PI * M_PI : 10.0 / std::sqrt(3.0);
  return std::atan(off * c / (T * T * s.vehicle.g));
}
double deg(double rad) { return rad * units::kRadToDeg; }
}  // namespace

// Thresholds of the plant checks, from the figures measured on the frozen files (printed by this test; the table
// of docs/danger_history.md, "Safe runs, third part"):
// - kLeanEach: the lean to each side reaches half the path's point-mass lean; measured 0.63 (the braked lane change
//   at 108.48 km/h, 18.9 of 30.2 deg on its second side: the brakes take speed off before it leans back) to 1.38: the
//   transient is ridden both ways, a run that swings one way only fails. The same fraction marks the first large
//   lean (10.1..15.4 deg measured), whose side must be the offset's.
// - kReach: the lateral position on the offset's side reaches 0.9 of |offset|; measured 1.02 (the damp lane change
//   with two patches) to 1.42 (the slow chicane's overshoot).
// - kLaneEnd [m]: a lane change ends within 0.3 m of its new lane; measured 0.15 m at most (the later rider).
// - kDecelPerNm [g / N m]: a brake action's mean deceleration over its window per N m of the brake torque of the
//   actions starting with it reaches half the smallest measured (5.4e-4..7.3e-4, about half the point mass's
//   1 / (R_f m g) = 1.2e-3, the rider's speed loop opening the throttle against the brake): a brake that decelerates
//   at half the rate it did fails; the torque itself is pinned by its band.
// - kGainPerNms [m/s / N m s]: a throttle action's speed gain over its window per N m s of its torque times its
//   duration reaches half the smallest measured (4.2e-3, the damp lane change's 1.8 s, to 9.8e-3, the slow chicane's
//   1 s: the speed loop takes back more of a longer pulse).
// - kPatchLeanDeg: both wheels cross each patch leaning 5 deg or more (measured 21.5 deg and above): the patch is met
//   in the transient, not upright.
constexpr double kLeanEach = 0.5, kReach = 0.9, kLaneEnd = 0.3;
constexpr double kDecelPerNm = 2.7e-4, kGainPerNms = 2.1e-3, kPatchLeanDeg = 5.0;
// - kUprightDeg, kTrailLeanDeg: a chicane braked into upright leans below 1 deg over its brake's window (the brake
//   ends 0.2 s before the first swing), a trail-braked one 5 deg or more (the brake held 0.3 s into the first flick,
//   or through it); measured 2e-15..3e-15 deg upright, 17.3 deg (the front trailed 0.3 s) and 24.4 deg (the rear
//   trailed through the flick).
constexpr double kUprightDeg = 1.0, kTrailLeanDeg = 5.0;

BOOST_AUTO_TEST_CASE(the_table_is_the_part_and_its_numbers_are_new) {
  test::check_part_list(test::table_names(kRuns), test::kEighthSafe3, 16u);
  // Every speed and every friction other than 1 of the part is absent from the library and the retired runs
  // (docs/danger_history.md, "An eighth fresh held-out set (2026-12-17)", "Protocol"), and no two runs of the part
  // share a speed.
  // km/h times 1000, friction times 1e5, of every file outside the part (tests/support/set_part_check.hpp)
  // 396: the runs seen (294 in scenarios/danger, 102 retired) at least.
  test::check_numbers_are_new(test::table_names(kRuns), test::kEighthSafe3, test::Split::retired, 396u, speed_format, friction_format);
}

BOOST_AUTO_TEST_CASE(each_run_is_as_frozen_and_safe_on_the_plant) {
  for (const Run& r : kRuns) {
    const std::string name = r.name;
    const rider::Scenario s = test::load_part_run(test::Split::retired, name);
    // --- The file as frozen.
    test::check_split(name, s, test::Split::retired, "safe");
    BOOST_TEST(s.duration <= (r.kind == Kind::mixed ? 20.0 : 8.0), name);  // the set: 4..8 s, the mixed ride <= 20 s
    const bool lane = r.kind == Kind::lane_change;
    BOOST_TEST((s.type == (lane ? io::ManoeuvreType::lane_change : io::ManoeuvreType::slalom)), name);
    test::check_in_bands(name, s, r.bands, 1e-9);
    if (!std::isnan(r.preview_lo))
      BOOST_TEST((s.rider.preview_time >= r.preview_lo - 1e-9 && s.rider.preview_time <= r.preview_hi + 1e-9), name << ": preview " << s.rider.preview_time);
    if (!std::isnan(r.top_patch_lo)) {
      double top = 0.0;  // [-] the highest patch friction
      for (const auto& p : s.road.patches) top = std::max(top, p.friction);
      BOOST_TEST((top >= r.top_patch_lo - 1e-9 && top <= r.top_patch_hi + 1e-9), name << ": the highest patch " << top);
    }
    test::check_frozen_actions(name, s, r.actions, kTorqueBand);
    const double off = lane ? s.lane_change.offset : s.slalom.offset;
    // The bands are of |offset|, measured on this side and shape: a mirrored or reshaped file fails here.
    BOOST_TEST(std::copysign(1.0, off) == r.side, name << ": offset " << off);
    BOOST_TEST(test::named_right(name) == (r.side < 0), name);
    if (lane) BOOST_TEST(((s.lane_change.shape == io::LaneChangeShape::cosine) == r.cosine), name << ": the shape");

    // --- The plant's truth.
    const test::Truth truth = test::plant_truth(s);
    const runs::RunRecord& rec = truth.rec;
    const danger::EventTruth& e = truth.e;
    const std::size_t n = rec.samples.size();
    BOOST_TEST((e.label == danger::EventClass::safe), name);
    BOOST_TEST(rec.samples.back().t >= s.duration - 1.0 / s.sample_rate, name);  // ran to its end
    // No tyre past its peak at any sample and no wheel locked (the brakes stay far below a lock): these runs are hard
    // by their transient, not by a slide.
    test::check_no_slide(name, truth);
    double left = 0.0, right = 0.0, reach = 0.0;  // largest lean [rad] to the left (phi < 0), to the right; lateral reach [m] on the offset's side
    double u_f = 0.0, u_r = 0.0;                   // largest utilisations [-]
    double phi_first = 0.0;                        // [rad] the first lean past kLeanEach of the path's
    for (std::size_t k = 0; k < n; ++k) {
      const auto& x = rec.samples[k];
      left = std::max(left, -x.Z[ix::phi]), right = std::max(right, x.Z[ix::phi]);
      reach = std::max(reach, std::copysign(1.0, off) * x.Z[ifull::y]);
      u_f = std::max(u_f, e.utilisation_f[k]), u_r = std::max(u_r, e.utilisation_r[k]);
      if (phi_first == 0.0 && std::abs(x.Z[ix::phi]) >= kLeanEach * path_lean(s)) phi_first = x.Z[ix::phi];
    }
    BOOST_TEST_MESSAGE(name << ": lean left " << deg(left) << ", right " << deg(right) << " deg (path " << deg(path_lean(s)) << ", ratio of the lesser "
                            << std::min(left, right) / path_lean(s) << "); utilisation front " << u_f << ", rear " << u_r << "; reach "
                            << reach / std::abs(off) << " of the offset; first lean " << deg(phi_first) << " deg");
    // The lean stays below atan(mu_y) = 52.4 deg, beyond which no steady turn exists (docs/danger.md, "Event truth").
    BOOST_TEST(std::max(left, right) < std::atan(std::min(s.vehicle.front_wheel.mfmc.pdy1, s.vehicle.rear_wheel.mfmc.pdy1)), name);
    // The transient is ridden both ways and on the file's side: the first large lean is to the offset's side (phi < 0
    // is a lean to the left), and the path's lateral reach is met.
    BOOST_TEST(std::min(left, right) >= kLeanEach * path_lean(s), name);
    BOOST_TEST(std::copysign(1.0, off) * phi_first < 0.0, name << ": the first large lean is away from the offset's side");
    BOOST_TEST(reach >= kReach * std::abs(off), name);
    if (lane) {
      const double miss = rec.samples.back().Z[ifull::y] - off;
      BOOST_TEST_MESSAGE(name << ": " << miss << " m from the new lane at the end");
      BOOST_TEST(std::abs(miss) < kLaneEnd, name);
    }
    // Each action acts on the plant as its torque says. Its window: the samples from its station's time at v0 (the
    // record's speed is within 0.1 m/s of v0 until the actions, so the window starts 0.01..0.03 s late, 2..6 samples of
    // windows of 0.6..1.8 s) for its duration. A brake's speed loss is taken per N m of all the brake actions starting
    // with it (the both-brakes runs), a throttle's gain per N m s; a bar push is pinned by its torque above only.
    for (const io::InputEvent& a : s.input_events) {
      if (a.input == T) continue;
      const std::size_t k0 = test::sample_at(rec, a.station / s.speed), k1 = test::sample_at(rec, a.station / s.speed + a.duration);
      const double dv = rec.samples[k1].Z[ix::v_x] - rec.samples[k0].Z[ix::v_x], dt = rec.samples[k1].t - rec.samples[k0].t;
      if (a.input == D) {
        BOOST_TEST_MESSAGE(name << ": throttle from " << rec.samples[k0].t << " s: " << dv / (a.value * a.duration) << " m/s per N m s");
        BOOST_TEST(dv >= kGainPerNms * a.value * a.duration, name << ": throttle at " << rec.samples[k0].t << " s");
      } else {
        double torque = 0.0;  // [N m] the brake torques starting at this action's station
        for (const io::InputEvent& b : s.input_events)
          if ((b.input == Bf || b.input == Br) && std::abs(b.station - a.station) < 1e-9) torque += b.value;
        BOOST_TEST_MESSAGE(name << ": brake from " << rec.samples[k0].t << " s: " << -dv / dt / s.vehicle.g / torque << " g per N m");
        BOOST_TEST(-dv / dt / s.vehicle.g >= kDecelPerNm * torque, name << ": brake at " << rec.samples[k0].t << " s");
        if (r.kind == Kind::chicane) {
          // A chicane's brake as frozen: braked into upright when it ends before the first swing's start (x = v0
          // start_time), trailed into the first flick otherwise (docs/danger_history.md, "Safe runs, third part").
          double lean = 0.0;  // [rad] the largest |phi| over the brake's window
          for (std::size_t k = k0; k <= k1; ++k) lean = std::max(lean, std::abs(rec.samples[k].Z[ix::phi]));
          const bool trailed = a.station + s.speed * a.duration > s.speed * s.slalom.start_time;
          BOOST_TEST_MESSAGE(name << ": " << (trailed ? "trailed" : "upright") << " brake, lean up to " << deg(lean) << " deg");
          BOOST_TEST((trailed ? deg(lean) >= kTrailLeanDeg : deg(lean) < kUprightDeg), name << ": the chicane's brake at " << rec.samples[k0].t << " s");
        }
      }
    }
    // Both wheels cross each patch leaning: the patch is met in the transient.
    test::check_patches_met_leaning(name, s, truth, kPatchLeanDeg);
  }
}
