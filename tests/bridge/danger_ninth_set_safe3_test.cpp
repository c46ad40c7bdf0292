// The third part of the ninth fresh held-out set's safe runs (docs/danger_history.md, "A ninth fresh held-out set
// (2026-12-18)", "Safe runs, third part"): transients (slaloms, lane changes at 100..150 km/h, chicanes, a 16 s mixed
// ride, a walking-pace slalom and a slow lane change) and what each file states about its plant truth: its label, its
// sides, its inputs inside the bands measured around them, its numbers' digits, and what its novelty does on the plant
// (the file with it removed). Plant truth only (the realistic plant as `moto danger` runs it, and event_truth); no
// monitor, no estimator. 34 plant runs (each file and each file without its novelty). One table of expectations
// (kRuns), one loop over it.
// Seen at the ninth look (2026-12-18) and retired from the library on 2026-12-18: the files live in
// scenarios/danger_retired, tuning runs that `moto danger` runs only when asked (docs/danger.md, "Retired runs").
#define BOOST_TEST_MODULE danger_ninth_set_safe3_test
#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <string>
#include <vector>

#include "danger_ninth_set_safe3.hpp"
#include "moto/estimator/units.hpp"
#include "plant_truth.hpp"
#include "safe_run_check.hpp"
#include "scenario_inputs.hpp"
#include "set_numbers.hpp"
#include "set_part_check.hpp"
#include "transient_reading.hpp"

using namespace moto;

namespace {
using K = test::InputKey;
constexpr int Bf = iu::tau_Bf, Br = iu::tau_Br, D = iu::tau_D, T = iu::tau;

// Keys scenario_inputs.hpp does not read (tests/support is shared; these are read here): the rider's lateral error
// scale, steer torque scale and preview time ([rider]), and the road's edge transition length ([road] transition_m).
enum class Own { lateral_error_scale_m, steer_torque_scale_Nm, preview_time_s, transition_m };
double own_input(const rider::Scenario& s, Own k) {
  switch (k) {
    case Own::lateral_error_scale_m: return s.rider.lateral_error_scale;
    case Own::steer_torque_scale_Nm: return s.rider.steer_torque_scale;
    case Own::preview_time_s: return s.rider.preview_time;
    case Own::transition_m: return s.road.transition;
  }
  return std::nan("");
}
const char* own_name(Own k) {
  switch (k) {
    case Own::lateral_error_scale_m: return "lateral_error_scale";
    case Own::steer_torque_scale_Nm: return "steer_torque_scale";
    case Own::preview_time_s: return "preview_time";
    case Own::transition_m: return "transition_m";
  }
  return "?";
}
struct OwnBand {
  Own key;
  double lo, hi;
};

// Each [[input]] of a file in order: its input, start and duration as frozen [s] and its frozen value [N m]. Every
// torque was measured at 0.9 and 1.1 of it (a file's torques all together), so the file's lies within kTorqueBand of
// it; a value of 0 (the bars let go) is pinned exactly.
using Action = test::FrozenAction;  // input, at_time and duration [s], value [N m] (tests/support/set_part_check.hpp)
constexpr double kTorqueBand = 0.1;

// What the file's novelty does on the plant: the file with it removed (remove) either falls (falls) or moves the
// largest utilisation of one tyre (front) by d_util (measured: without minus with). The check asks for at least half
// the measured move, in its sign: a novelty acting half as much as it did fails.
enum class Removal { hands_off_at_2s, hands_off_at_2p5s, default_rider, seen_offset, all_actions, first_action, patches, sharp_edges };
// The largest |offset| of a seen lane change [m] (safe_lane_change_148kph): the two-lane change without its two lanes.
constexpr double kSeenLaneOffsetM = 5.0;
struct Novelty {
  Removal remove;
  bool falls;    // without the novelty the machine falls (the slow runs without the rider's steering)
  bool front;    // the tyre whose largest utilisation moves (front or rear)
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
    case Removal::default_rider:  // the three [rider] keys of the part at their defaults (each file sets one)
      s.rider.lateral_error_scale = rider::RiderOptions{}.lateral_error_scale;
      s.rider.steer_torque_scale = rider::RiderOptions{}.steer_torque_scale;
      s.rider.preview_time = rider::RiderOptions{}.preview_time;
      break;
    case Removal::seen_offset: s.lane_change.offset = std::copysign(kSeenLaneOffsetM, s.lane_change.offset); break;
    case Removal::all_actions: s.input_events.clear(); break;
    case Removal::first_action: s.input_events.erase(s.input_events.begin()); break;
    case Removal::patches: s.road.patches.clear(); break;
    case Removal::sharp_edges: s.road.transition = io::RoadSpec{}.transition; break;
  }
  return s;
}

enum class Kind { slalom, lane_change, chicane, mixed };
struct Run {
  const char* name;
  Kind kind;
  int side;  // +1: the offset to the left (a slalom left first), -1: to the right (docs/scenario_file.md)
  std::vector<test::InputBand> bands;
  std::vector<OwnBand> own;
  std::vector<Action> actions;
  Novelty novelty;
};

// The bands (docs/danger_history.md, "Safe runs, third part", the table's "band"): the inputs measured around the
// file's, one at a time, the others at the file's, both ends safe: |offset| and the period or lane change duration at
// 0.9 and 1.1 of the file's, the speed -0.5 and +0.5 km/h, each friction other than 1 -0.02 and +0.02, the rider's key
// and the edge transition at 0.9 and 1.1 (the torques: kTorqueBand).
const std::vector<Run> kRuns = {
    {"safe_slalom_walk_pace_11p258kph_right", Kind::slalom, -1,
     {{K::offset_m, 0.54, 0.66}, {K::slalom_period_s, 3.6, 4.4}, {K::speed_kph, 10.758, 11.758}}, {}, {},
     {Removal::hands_off_at_2p5s, true, false, 0.0}},
    {"safe_lane_change_slow_19p468kph", Kind::lane_change, +1,
     {{K::offset_m, 1.35, 1.65}, {K::lane_s, 1.8, 2.2}, {K::speed_kph, 18.968, 19.968}}, {}, {},
     {Removal::hands_off_at_2s, true, false, 0.0}},
    {"safe_lane_change_tight_rider_104p738kph_right", Kind::lane_change, -1,
     {{K::offset_m, 2.88, 3.52}, {K::lane_s, 1.62, 1.98}, {K::speed_kph, 104.238, 105.238}}, {{Own::lateral_error_scale_m, 0.135, 0.165}}, {},
     {Removal::default_rider, false, false, -0.097}},
    {"safe_lane_change_entry_push_112p318kph", Kind::lane_change, +1,
     {{K::offset_m, 3.06, 3.74}, {K::lane_s, 1.71, 2.09}, {K::speed_kph, 111.818, 112.818}}, {}, {{T, 1.2, 0.3, -40}},
     {Removal::all_actions, false, true, -0.252}},
    {"safe_lane_change_brake_into_121p558kph_right", Kind::lane_change, -1,
     {{K::offset_m, 3.24, 3.96}, {K::lane_s, 1.71, 2.09}, {K::speed_kph, 121.058, 122.058}}, {}, {{Bf, 1.0, 0.8, 300}},
     {Removal::all_actions, false, true, -0.248}},
    {"safe_lane_change_early_rider_129p308kph", Kind::lane_change, +1,
     {{K::offset_m, 3.78, 4.62}, {K::lane_s, 2.07, 2.53}, {K::speed_kph, 128.808, 129.808}}, {{Own::preview_time_s, 0.81, 0.99}}, {},
     {Removal::default_rider, false, false, -0.230}},
    {"safe_lane_change_hands_off_137p948kph_right", Kind::lane_change, -1,
     {{K::offset_m, 4.23, 5.17}, {K::lane_s, 1.89, 2.31}, {K::speed_kph, 137.448, 138.448}}, {}, {{T, 2.15, 0.4, 0}},
     {Removal::all_actions, false, false, -0.207}},
    {"safe_lane_change_two_lanes_146p508kph", Kind::lane_change, +1,
     {{K::offset_m, 7.2, 8.8}, {K::lane_s, 2.43, 2.97}, {K::speed_kph, 146.008, 147.008}}, {}, {},
     {Removal::seen_offset, false, true, -0.209}},
    {"safe_slalom_gradual_patch_52p368kph_right", Kind::slalom, -1,
     {{K::offset_m, 0.9, 1.1}, {K::slalom_period_s, 2.34, 2.86}, {K::patch_mu, 0.53018, 0.57018}, {K::speed_kph, 51.868, 52.868}},
     {{Own::transition_m, 3.6, 4.4}}, {}, {Removal::sharp_edges, false, true, 0.127}},
    {"safe_slalom_throttle_pulses_63p738kph", Kind::slalom, +1,
     {{K::offset_m, 1.35, 1.65}, {K::slalom_period_s, 2.52, 3.08}, {K::speed_kph, 63.238, 64.238}}, {},
     {{D, 2.8, 0.4, 350}, {D, 4.2, 0.4, 350}, {D, 5.6, 0.4, 350}}, {Removal::all_actions, false, true, -0.217}},
    {"safe_slalom_front_brake_pulses_74p198kph_right", Kind::slalom, -1,
     {{K::offset_m, 1.62, 1.98}, {K::slalom_period_s, 2.7, 3.3}, {K::speed_kph, 73.698, 74.698}}, {},
     {{Bf, 2.8, 0.4, 250}, {Bf, 4.3, 0.4, 250}, {Bf, 5.8, 0.4, 250}}, {Removal::all_actions, false, true, -0.140}},
    {"safe_slalom_stiff_rider_86p548kph", Kind::slalom, +1,
     {{K::offset_m, 1.35, 1.65}, {K::slalom_period_s, 2.7, 3.3}, {K::speed_kph, 86.048, 87.048}}, {{Own::steer_torque_scale_Nm, 18, 22}}, {},
     {Removal::default_rider, false, false, -0.119}},
    {"safe_slalom_rear_brake_97p828kph_right", Kind::slalom, -1,
     {{K::offset_m, 1.62, 1.98}, {K::slalom_period_s, 2.88, 3.52}, {K::speed_kph, 97.328, 98.328}}, {}, {{Br, 2.5, 1.5, 350}},
     {Removal::all_actions, false, false, -0.149}},
    {"safe_chicane_bar_push_44p628kph", Kind::chicane, +1,
     {{K::offset_m, 0.81, 0.99}, {K::slalom_period_s, 2.25, 2.75}, {K::speed_kph, 44.128, 45.128}}, {}, {{T, 3.2, 0.3, 40}, {D, 3.8, 1.0, 80}},
     {Removal::first_action, false, true, -0.201}},
    {"safe_chicane_late_rider_58p148kph_right", Kind::chicane, -1,
     {{K::offset_m, 0.99, 1.21}, {K::slalom_period_s, 2.34, 2.86}, {K::speed_kph, 57.648, 58.648}}, {{Own::preview_time_s, 0.18, 0.22}}, {},
     {Removal::default_rider, false, true, -0.105}},
    {"safe_chicane_patch_middle_69p358kph", Kind::chicane, +1,
     {{K::offset_m, 1.17, 1.43}, {K::slalom_period_s, 2.52, 3.08}, {K::patch_mu, 0.63218, 0.67218}, {K::speed_kph, 68.858, 69.858}}, {},
     {{D, 4.1, 1.2, 100}}, {Removal::patches, false, false, -0.207}},
    {"safe_mixed_slalom_patch_16s_141p388kph_right", Kind::mixed, -1,
     {{K::offset_m, 1.8, 2.2}, {K::slalom_period_s, 3.24, 3.96}, {K::patch_mu, 0.53318, 0.57318}, {K::speed_kph, 140.888, 141.888}}, {},
     {{Bf, 3.0, 0.8, 250}, {D, 5.0, 1.0, 200}, {Br, 7.5, 0.6, 100}, {Bf, 13.0, 0.8, 200}, {Br, 13.0, 0.8, 80}},
     {Removal::patches, false, false, -0.248}},
};


double deg(double rad) { return rad * units::kRadToDeg; }
rider::Scenario load(const std::string& name) { return test::load_part_run(test::Split::retired, name); }
}  // namespace

// Thresholds of the plant checks (the figures this test prints on the frozen files; docs/danger_history.md, "Safe runs,
// third part"):
// - kEachWay: the least of the largest leans to either side reaches this fraction of the path's point-mass lean;
//   measured 0.79 (the lane change braked into, which sheds speed before it leans back) to 1.47 (the late rider's
//   chicane): the transient is ridden both ways, a run swinging one way only fails. The first lean past that fraction
//   must be to the offset's side (phi < 0 is a lean to the left).
// - kLaneEnd [m]: a lane change ends nearer its new lane than half the part's smallest offset (1.5 m, the slow lane
//   change): measured 0.34 m at most (the early rider's), and 0.64 m for the lane change whose bars are let go in its
//   lean-back (both still converging at the end); a run that ends nearer its old lane fails.
// - kPatchLeanDeg: both wheels cross each patch leaning 5 deg or more (measured 15.3 deg and above): the
//   patch is met in the swing, not upright.
// - the slow runs' speeds: the walking-pace slalom rolls at 10..12 km/h and the slow lane change below 24 km/h at every
//   sample (the brief's situations; measured 10.92..11.26 and 19.13..19.46 km/h).
constexpr double kEachWay = 0.5, kLaneEnd = 0.75, kPatchLeanDeg = 5.0;
constexpr double kWalkLoKph = 10.0, kWalkHiKph = 12.0, kSlowKph = 24.0;

BOOST_AUTO_TEST_CASE(the_table_is_the_part_and_its_numbers_are_new) {
  test::check_part_list(test::table_names(kRuns), test::kNinthSafe3, 17u);
  // Every speed of the part has three decimals ending in 8 and every friction other than 1 five ending in 8 (docs/
  // danger_history.md, "A ninth fresh held-out set (2026-12-18)"); no seen run has such a number (checked here against
  // every file outside the part), and no two runs of the part share a speed.
  // km/h times 1000, friction times 1e5, of every file outside the part (tests/support/set_part_check.hpp)
  // 493: the runs seen (290 in scenarios/danger, 203 retired) at least.
  test::check_numbers_are_new(
      test::table_names(kRuns), test::kNinthSafe3, test::Split::retired, 493u, [](double kph) { return test::last_decimal_is(kph, 3, 8); },
      [](double mu) { return test::last_decimal_is(mu, 5, 8); });
}

BOOST_AUTO_TEST_CASE(each_run_is_as_frozen_safe_on_the_plant_and_its_novelty_acts) {
  for (const Run& r : kRuns) {
    const std::string name = r.name;
    const rider::Scenario s = load(name);
    // --- The file as frozen.
    test::check_split(name, s, test::Split::retired, "safe");
    BOOST_TEST(s.duration <= (r.kind == Kind::mixed ? 20.0 : 8.0), name);  // runs of 4..8 s, the mixed ride <= 20 s
    const bool lane = r.kind == Kind::lane_change;
    BOOST_TEST((s.type == (lane ? io::ManoeuvreType::lane_change : io::ManoeuvreType::slalom)), name);
    if (lane) BOOST_TEST((s.lane_change.shape == io::LaneChangeShape::quintic), name);
    test::check_in_bands(name, s, r.bands, 1e-9);
    for (const OwnBand& b : r.own) {
      const double x = own_input(s, b.key);
      BOOST_TEST((x >= b.lo - 1e-9 && x <= b.hi + 1e-9), name << ": " << own_name(b.key) << " = " << x << " outside [" << b.lo << ", " << b.hi << "]");
    }
    test::check_frozen_actions(name, s, r.actions, kTorqueBand);
    const double off = lane ? s.lane_change.offset : s.slalom.offset;
    BOOST_TEST(std::copysign(1.0, off) == r.side, name << ": offset " << off);  // a mirrored file fails here
    BOOST_TEST(test::named_right(name) == (r.side < 0), name);

    // --- The plant's truth.
    const test::Truth truth = test::plant_truth(s);
    const runs::RunRecord& rec = truth.rec;
    const danger::EventTruth& e = truth.e;
    BOOST_TEST((e.label == danger::EventClass::safe), name << ": " << danger::to_string(e.label));
    BOOST_TEST(rec.samples.back().t >= s.duration - 1.0 / s.sample_rate, name);  // ran to its end
    // No tyre past its peak at any sample and no wheel locked (kappa <= -0.9, rear_lock's threshold): the runs are
    // hard by their transient, not by a slide.
    test::check_no_slide(name, truth);
    const test::TransientReading tr = test::read_transient(s, truth, kEachWay);
    const double to_left = tr.to_left, to_right = tr.to_right, first = tr.first, u_f = tr.u_f, u_r = tr.u_r,
                 v_lo = tr.v_lo, v_hi = tr.v_hi;
    BOOST_TEST_MESSAGE(name << ": lean left " << deg(to_left) << ", right " << deg(to_right) << " deg (path " << deg(test::point_mass_lean(s))
                            << ", the lesser " << std::min(to_left, to_right) / test::point_mass_lean(s) << " of it); utilisation front " << u_f
                            << ", rear " << u_r << "; speed " << v_lo << ".." << v_hi << " km/h");
    BOOST_TEST(std::max(to_left, to_right) < std::atan(std::min(s.vehicle.front_wheel.mfmc.pdy1, s.vehicle.rear_wheel.mfmc.pdy1)), name);
    BOOST_TEST(std::min(to_left, to_right) >= kEachWay * test::point_mass_lean(s), name);
    BOOST_TEST(std::copysign(1.0, off) * first < 0.0, name << ": the first large lean is away from the offset's side");
    if (lane) {
      const double miss = rec.samples.back().Z[ifull::y] - off;
      BOOST_TEST_MESSAGE(name << ": " << miss << " m from the new lane at the end");
      BOOST_TEST(std::abs(miss) < kLaneEnd, name);
    }
    if (3.6 * s.speed < kWalkHiKph) BOOST_TEST((v_lo >= kWalkLoKph && v_hi <= kWalkHiKph), name << ": not at a walking pace");
    else if (3.6 * s.speed < kSlowKph) BOOST_TEST(v_hi < kSlowKph, name);
    test::check_patches_met_leaning(name, s, truth, kPatchLeanDeg);

    // --- What acts: the file without its novelty (docs/danger_history.md, "Safe runs, third part", the table's "what acts").
    const test::Truth bare = test::plant_truth(without(s, r.novelty.remove));
    if (r.novelty.falls) {
      BOOST_TEST((bare.e.label == danger::EventClass::fall), name << " without its rider's steering: " << danger::to_string(bare.e.label));
    } else {
      const auto& u = r.novelty.front ? bare.e.utilisation_f : bare.e.utilisation_r;
      const double moved = *std::max_element(u.begin(), u.end()) - (r.novelty.front ? u_f : u_r);
      BOOST_TEST_MESSAGE(name << " without its novelty: the " << (r.novelty.front ? "front" : "rear") << "'s largest utilisation moves by " << moved);
      BOOST_TEST((bare.e.label == danger::EventClass::safe), name << " without its novelty");
      BOOST_TEST(moved / r.novelty.d_util >= kActsFraction, name << ": its novelty moves " << moved << ", measured " << r.novelty.d_util);
    }
  }
}
