// The third part of the eleventh fresh held-out set's safe runs (docs/danger_history.md, "An eleventh fresh held-out
// set (2026-12-18)", "Safe runs, third part"): transients (lane changes, slaloms and chicanes near the lean limit, a
// roll reversal with a bar push, a quick flick and a hard roll-in, hands-off stretches caught, kicks on the bars ridden
// out, a limited rider's overshoot cut by a kick, a mixed ride) and what each file states about its plant truth: its
// label, its side, its inputs inside the bands measured around them, its numbers' digits, how near a limit it rides and
// what its novelty does on the plant (the file with it removed). Plant truth only (the realistic plant as `moto danger`
// runs it, and event_truth); no monitor, no estimator. 28 plant runs (each of the 14 files and each file without its
// novelty). One table of expectations (kRuns), one loop.
#define BOOST_TEST_MODULE danger_eleventh_set_safe3_test
#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <cmath>
#include <set>
#include <string>
#include <vector>

#include "danger_eleventh_set_safe3.hpp"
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
// torque was measured at 0.9 and 1.1 of it (a file's torques all together), so the file's lies within kTorqueBand of it;
// a hands-off stretch (0 N m set) is checked exactly and its length has its own band (the table's "band").
using Action = test::FrozenAction;
constexpr double kTorqueBand = 0.1;

// What the file's novelty does on the plant: the file with it removed either has another label (label, a lowside's
// cause tyre front) or stays safe with the largest utilisation of one tyre (front or rear) moved by d_util (measured:
// without minus with). The check asks for at least kActsFraction of the measured move, in its sign: a novelty acting
// half as much as it did fails.
enum class Removal {
  dry_road,     // the road's friction set to 1 (a wet run's path on the dry road)
  all_actions,  // every [[input]] removed (the push, the kick, the hands-off stretch, a mixed ride's inputs)
  quintic,      // the cosine lane change as a quintic one (its curvature steps removed)
  stretched,    // the lane change's duration or the slalom's period 1.2 times the file's (the path near the limit eased)
};
constexpr double kStretch = 1.2;
struct Novelty {
  Removal remove;
  danger::EventClass label;  // without the novelty
  bool front;                // safe: the tyre whose largest utilisation moves; a lowside: its cause tyre
  double d_util;             // [-] the move measured (without minus with); 0 when the label changes
};
constexpr double kActsFraction = 0.5;

rider::Scenario without(rider::Scenario s, Removal r) {
  switch (r) {
    case Removal::dry_road: s.road.friction = 1.0; break;
    case Removal::all_actions: s.input_events.clear(); break;
    case Removal::quintic: s.lane_change.shape = io::LaneChangeShape::quintic; break;
    case Removal::stretched:
      if (s.type == io::ManoeuvreType::lane_change) s.lane_change.duration *= kStretch;
      else
        s.slalom.period *= kStretch;
      break;
  }
  return s;
}

enum class Kind { slalom, lane_change, chicane };
struct Run {
  const char* name;
  Kind kind;
  int side;  // +1: the offset to the left (a slalom left first), -1: to the right (docs/scenario_file.md)
  std::vector<test::InputBand> bands;
  std::vector<Action> actions;
  double near_util;  // [-] the larger tyre's largest utilisation reaches this (the file's measured value, floored to 0.05)
  Novelty novelty;
};

using EC = danger::EventClass;
// The bands (docs/danger_history.md, the part's table, "band"): the inputs measured around the file's, one at a time,
// the others at the file's, both ends safe: |offset| and the period or lane change duration at 0.95 and 1.05 of the
// file's (near a limit: at 1.15 of the offset several of them fall), the speed -0.5 and +0.5 km/h, each friction other
// than 1 -0.02 and +0.02, a hands-off stretch 0.05 s shorter and longer, the limited rider's bar torque limit at 0.9 and
// 1.1 of it (the torques: kTorqueBand).
// The quick lane change at 36.41278 km/h is on an edge in time: at 0.95 of its duration (1.425 s) it lowsides (front,
// 3.043 s), at 1.44 s it is safe with the front past its peak (5.114), so its band starts at 1.47 s, the shortest
// measured with every tyre below its peak (front 0.913). The wet slalom at 131.26948 km/h is safe at 0.95 of its period
// (3.42 s) with both tyre loads at 0 N on the way: a bare safe end, stated in its file. The bar torque limit is the
// default 100 N m but for the limited rider's kicked chicane (27..33 N m measured).
const std::vector<Run> kRuns = {
    {"safe_lane_change_near_limit_wet_88p52718kph", Kind::lane_change, +1,
     {{K::offset_m, 3.99, 4.41}, {K::lane_s, 1.9, 2.1}, {K::speed_kph, 88.02718, 89.02718}, {K::road_mu, 0.6612348, 0.7012348}, {K::rider_steer_limit_Nm, 100, 100}},
     {}, 0.80, {Removal::dry_road, EC::safe, false, -0.250}},
    {"safe_lane_change_near_limit_36p41278kph_right", Kind::lane_change, -1,
     {{K::offset_m, 1.71, 1.89}, {K::lane_s, 1.47, 1.575}, {K::speed_kph, 35.91278, 36.91278}, {K::road_mu, 1, 1}, {K::rider_steer_limit_Nm, 100, 100}},
     {}, 0.55, {Removal::stretched, EC::safe, true, -0.252}},
    {"safe_slalom_near_limit_wet_131p26948kph", Kind::slalom, +1,
     {{K::offset_m, 3.325, 3.675}, {K::slalom_period_s, 3.42, 3.78}, {K::speed_kph, 130.76948, 131.76948}, {K::road_mu, 0.8014738, 0.8414738}, {K::rider_steer_limit_Nm, 100, 100}},
     {}, 0.90, {Removal::dry_road, EC::safe, true, -0.151}},
    {"safe_chicane_near_limit_138p06528kph", Kind::chicane, +1,
     {{K::offset_m, 2.85, 3.15}, {K::slalom_period_s, 3.23, 3.57}, {K::speed_kph, 137.56528, 138.56528}, {K::road_mu, 1, 1}, {K::rider_steer_limit_Nm, 100, 100}},
     {}, 0.80, {Removal::stretched, EC::safe, false, -0.276}},
    {"safe_chicane_near_limit_wet_42p93178kph_right", Kind::chicane, -1,
     {{K::offset_m, 0.95, 1.05}, {K::slalom_period_s, 2.375, 2.625}, {K::speed_kph, 42.43178, 43.43178}, {K::road_mu, 0.5427318, 0.5827318}, {K::rider_steer_limit_Nm, 100, 100}},
     {}, 0.80, {Removal::dry_road, EC::safe, true, -0.347}},
    {"safe_chicane_first_reversal_push_wet_74p60958kph", Kind::chicane, +1,
     {{K::offset_m, 1.33, 1.47}, {K::slalom_period_s, 2.85, 3.15}, {K::speed_kph, 74.10958, 75.10958}, {K::road_mu, 0.7319438, 0.7719438}, {K::rider_steer_limit_Nm, 100, 100}},
     {{T, 2.45, 0.3, 60}}, 0.85, {Removal::all_actions, EC::safe, true, -0.353}},
    {"safe_lane_change_cosine_hard_roll_in_52p14738kph_right", Kind::lane_change, -1,
     {{K::offset_m, 1.33, 1.47}, {K::lane_s, 1.14, 1.26}, {K::speed_kph, 51.64738, 52.64738}, {K::road_mu, 1, 1}, {K::rider_steer_limit_Nm, 100, 100}},
     {}, 0.75, {Removal::quintic, EC::lowside, true, 0.000}},
    {"safe_lane_change_hands_off_lean_in_123p84558kph_right", Kind::lane_change, -1,
     {{K::offset_m, 3.325, 3.675}, {K::lane_s, 1.9, 2.1}, {K::speed_kph, 123.34558, 124.34558}, {K::road_mu, 1, 1}, {K::rider_steer_limit_Nm, 100, 100}, {K::push_s, 0.45, 0.55}},
     {{T, 1.2, 0.5, 0}}, 0.50, {Removal::all_actions, EC::safe, true, -0.160}},
    {"safe_lane_change_kick_wet_48p27368kph", Kind::lane_change, +1,
     {{K::offset_m, 1.9, 2.1}, {K::lane_s, 2.09, 2.31}, {K::speed_kph, 47.77368, 48.77368}, {K::road_mu, 0.6237218, 0.6637218}, {K::rider_steer_limit_Nm, 100, 100}},
     {{T, 2, 0.2, 50}}, 0.65, {Removal::all_actions, EC::safe, true, -0.364}},
    {"safe_chicane_kick_at_gate_limited_rider_86p95018kph_right", Kind::chicane, -1,
     {{K::offset_m, 1.52, 1.68}, {K::slalom_period_s, 2.85, 3.15}, {K::speed_kph, 86.45018, 87.45018}, {K::road_mu, 1, 1}, {K::rider_steer_limit_Nm, 27, 33}},
     {{T, 3.4, 0.15, 60}}, 0.55, {Removal::all_actions, EC::safe, true, 0.224}},
    {"safe_slalom_kick_inward_116p47098kph", Kind::slalom, +1,
     {{K::offset_m, 1.9, 2.1}, {K::slalom_period_s, 3.42, 3.78}, {K::speed_kph, 115.97098, 116.97098}, {K::road_mu, 1, 1}, {K::rider_steer_limit_Nm, 100, 100}},
     {{T, 3.1, 0.15, -100}}, 0.60, {Removal::all_actions, EC::safe, true, -0.111}},
    {"safe_mixed_slalom_8s_damp_79p05408kph_right", Kind::slalom, -1,
     {{K::offset_m, 1.805, 1.995}, {K::slalom_period_s, 2.85, 3.15}, {K::speed_kph, 78.55408, 79.55408}, {K::road_mu, 0.8516538, 0.8916538}, {K::rider_steer_limit_Nm, 100, 100}},
     {{Bf, 2.6, 0.6, 250}, {D, 3.6, 0.8, -200}, {D, 5.2, 0.8, 200}}, 0.85, {Removal::all_actions, EC::safe, true, -0.242}},
    {"safe_slalom_quick_flick_wet_33p71458kph_right", Kind::slalom, -1,
     {{K::offset_m, 0.475, 0.525}, {K::slalom_period_s, 1.71, 1.89}, {K::speed_kph, 33.21458, 34.21458}, {K::road_mu, 0.6438958, 0.6838958}, {K::rider_steer_limit_Nm, 100, 100}},
     {}, 0.75, {Removal::dry_road, EC::safe, true, -0.261}},
    {"safe_slalom_hands_off_reversal_101p69238kph", Kind::slalom, +1,
     {{K::offset_m, 1.71, 1.89}, {K::slalom_period_s, 3.23, 3.57}, {K::speed_kph, 101.19238, 102.19238}, {K::road_mu, 1, 1}, {K::rider_steer_limit_Nm, 100, 100}, {K::push_s, 0.45, 0.55}},
     {{T, 3.85, 0.5, 0}}, 0.80, {Removal::all_actions, EC::safe, false, -0.315}},

};

double deg(double rad) { return rad * units::kRadToDeg; }
rider::Scenario load(const std::string& name) { return test::load_part_run(test::Split::held_out, name); }
}  // namespace

// Thresholds of the plant checks (the figures this test prints on the frozen files; docs/danger_history.md, the part's
// subsection):
// - kEachWay: the least of the largest leans to either side reaches this fraction of the path's point-mass lean at v0
//   (measured 0.66..1.40 of it on the frozen files): the transient is ridden both ways, a run swinging one way only fails. The first lean past that
//   fraction must be to the offset's side (phi < 0 is a lean to the left).
// - kLaneEnd [m]: a lane change ends nearer its new lane than half the part's smallest lane offset (1.4 m, the cosine
//   roll-in): measured 0.08 m at most (the hands-off lean-in); a run that ends nearer its old lane fails.
constexpr double kEachWay = 0.5, kLaneEnd = 0.7;

BOOST_AUTO_TEST_CASE(the_table_is_the_part_and_its_numbers_are_new) {
  test::check_part_list(test::table_names(kRuns), test::kEleventhSafe3, 14u);
  // Every speed of the part has five decimals ending in 8 and every friction other than 1 seven ending in 8 (docs/
  // danger_history.md, "An eleventh fresh held-out set (2026-12-18)"); no seen run has such a number (checked at 1e-5
  // km/h and 1e-7 against every file outside the part, set_part_check.hpp), and no two runs of the part share a speed.
  // 693: the runs seen (292 in scenarios/danger, 401 retired) at least.
  test::check_numbers_are_new(test::table_names(kRuns), test::kEleventhSafe3, test::Split::held_out, 693u, 5, 7, 8);
}

BOOST_AUTO_TEST_CASE(each_run_is_as_frozen_safe_on_the_plant_near_a_limit_and_its_novelty_acts) {
  for (const Run& r : kRuns) {
    const std::string name = r.name;
    const rider::Scenario s = load(name);
    // --- The file as frozen.
    test::check_split(name, s, test::Split::held_out, "safe");
    test::check_run_time(name, s);
    const bool lane = r.kind == Kind::lane_change;
    BOOST_TEST((s.type == (lane ? io::ManoeuvreType::lane_change : io::ManoeuvreType::slalom)), name);
    if (lane)  // the hard roll-in is the part's one cosine lane change
      BOOST_TEST(((s.lane_change.shape == io::LaneChangeShape::cosine) == (r.novelty.remove == Removal::quintic)), name);
    if (r.kind == Kind::chicane)  // one cycle, then 0.85 s into the next swing
      BOOST_TEST(std::abs(s.duration - (s.slalom.start_time + s.slalom.period + 0.85)) < 1e-9, name);
    test::check_in_bands(name, s, r.bands, 1e-9);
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
    BOOST_TEST_MESSAGE(name << ": lean left " << deg(tr.to_left) << ", right " << deg(tr.to_right) << " deg (path "
                            << deg(test::point_mass_lean(s)) << ", the lesser " << std::min(tr.to_left, tr.to_right) / test::point_mass_lean(s)
                            << " of it); utilisation front " << tr.u_f << ", rear " << tr.u_r << "; speed " << tr.v_lo << ".." << tr.v_hi << " km/h");
    test::check_safe_lean(name, s, tr.to_right > tr.to_left ? +1 : -1, tr.to_right > tr.to_left ? tr.to_right : -tr.to_left);
    BOOST_TEST(std::min(tr.to_left, tr.to_right) >= kEachWay * test::point_mass_lean(s), name);
    BOOST_TEST(std::copysign(1.0, off) * tr.first < 0.0, name << ": the first large lean is away from the offset's side");
    BOOST_TEST(std::max(tr.u_f, tr.u_r) >= r.near_util, name << ": not near a limit (" << std::max(tr.u_f, tr.u_r) << ")");
    if (lane) {
      const double miss = rec.samples.back().Z[ifull::y] - off;
      BOOST_TEST_MESSAGE(name << ": " << miss << " m from the new lane at the end");
      BOOST_TEST(std::abs(miss) < kLaneEnd, name);
    }

    // --- What acts: the file without its novelty (the part's table, "what acts").
    const test::Truth bare = test::plant_truth(without(s, r.novelty.remove));
    if (r.novelty.label != EC::safe) {
      test::check_taken_away(name, "its novelty", bare, r.novelty.label, r.novelty.front ? 0 : 1);
    } else {
      const auto& u = r.novelty.front ? bare.e.utilisation_f : bare.e.utilisation_r;
      const double moved = *std::max_element(u.begin(), u.end()) - (r.novelty.front ? tr.u_f : tr.u_r);
      BOOST_TEST_MESSAGE(name << " without its novelty: the " << (r.novelty.front ? "front" : "rear") << "'s largest utilisation moves by " << moved);
      test::check_taken_away(name, "its novelty", bare, EC::safe);
      BOOST_TEST(moved / r.novelty.d_util >= kActsFraction, name << ": its novelty moves " << moved << ", measured " << r.novelty.d_util);
    }
  }
}
