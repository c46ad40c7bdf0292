// The fourth part of the eleventh fresh held-out set's safe runs (docs/danger_history.md, "An eleventh fresh held-out
// set (2026-12-18)", "Safe runs, fourth part"): six transients (three slaloms, a chicane, two lane changes), each with a
// brake or throttle action placed at a roll reversal, and what each file states about its plant truth: its label, its
// side, its inputs inside the bands measured around them, its numbers' digits, the event the action makes while the
// machine rolls through upright (a wheel locked or lifted), and what the action does on the plant (the file without it,
// and with it moved off the reversal). Plant truth only (the realistic plant as `moto danger` runs it, and event_truth);
// no monitor, no estimator. 18 plant runs (each file, without its actions, with them moved). One table of expectations
// (kRuns), one loop over it.
#define BOOST_TEST_MODULE danger_eleventh_set_safe4_test
#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <set>
#include <string>
#include <vector>

#include "danger_eleventh_set_safe4.hpp"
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
using danger::EventClass;
constexpr int Bf = iu::tau_Bf, Br = iu::tau_Br, D = iu::tau_D;

// Each [[input]] of a file in order: its input, start and duration as frozen [s] and its frozen value [N m]. Every
// file's torques were measured together at 0.9 and 1.1 of the frozen ones, so each lies within kTorqueBand of it.
using Action = test::FrozenAction;
constexpr double kTorqueBand = 0.1;

// The event the action makes at the reversal, read on the plant's record: a wheel locked (kappa <= -0.9, the
// threshold of plant_truth.hpp's rear_lock) or lifted (its normal load at 0 N or below).
enum class Event { rear_locked, front_locked, front_lifted, rear_lifted };
bool holds(const runs::Sample& x, Event ev) {
  switch (ev) {
    case Event::rear_locked: return x.extras(runs::icontact::kappa_r) <= -0.9;
    case Event::front_locked: return x.extras(runs::icontact::kappa_f) <= -0.9;
    case Event::front_lifted: return x.extras(runs::icontact::F_fz) <= 0.0;
    case Event::rear_lifted: return x.extras(runs::icontact::F_rz) <= 0.0;
  }
  return false;
}
const char* event_name(Event ev) {
  switch (ev) {
    case Event::rear_locked: return "rear locked";
    case Event::front_locked: return "front locked";
    case Event::front_lifted: return "front lifted";
    case Event::rear_lifted: return "rear lifted";
  }
  return "";
}

// A run of consecutive samples where the event holds: its first and last sample.
struct Span {
  std::size_t first = 0, last = 0;
};
std::vector<Span> spans(const runs::RunRecord& rec, Event ev) {
  std::vector<Span> out;
  for (std::size_t k = 0; k < rec.samples.size(); ++k)
    if (holds(rec.samples[k], ev)) {
      if (out.empty() || out.back().last + 1 != k) out.push_back({k, k});
      else
        out.back().last = k;
    }
  return out;
}

double deg(double rad) { return rad * units::kRadToDeg; }

// Whether the lean changes sign between two consecutive samples (k - 1, k) with k from the sample kReversalLeadS
// before the span's first to its last: the machine rolls through upright while the event holds (or, for a lift, just
// as it begins: the front grab's rear lifts at the reversal's own sample, measured).
constexpr double kReversalLeadS = 0.025;  // [s] 5 samples at 200 Hz
bool through_upright(const runs::RunRecord& rec, const Span& sp) {
  const double t0 = rec.samples[sp.first].t - kReversalLeadS - 1e-9;
  for (std::size_t k = 1; k <= sp.last; ++k)
    if (rec.samples[k].t >= t0 && (rec.samples[k - 1].Z[ix::phi] < 0.0) != (rec.samples[k].Z[ix::phi] < 0.0)) return true;
  return false;
}

enum class Kind { slalom, chicane, lane_change };
struct Run {
  const char* name;
  Kind kind;
  int side;  // +1: the offset to the left (a slalom left first), -1: to the right (docs/scenario_file.md)
  std::vector<test::InputBand> bands;
  std::vector<Action> actions;
  std::vector<Event> events;  // each made at a reversal by the actions
  std::size_t reversals;      // the reversals the actions are placed at (spans of the first event)
  int hard_tyre;              // 0 front, 1 rear: the tyre at its limit
  bool past_peak;             // it goes past its peak (event truth's saturated samples); else its utilisation is kHardUtil or more
  double d_util;              // [-] (past_peak false) its largest utilisation without the actions minus with them, measured
  double moved_s;             // [s] the actions moved by this ...
  EventClass moved_label;     // ... give this label (measured)
  int moved_tyre;             // and, for a lowside, this cause tyre (0 front, 1 rear; -1 unchecked)
};

// The bands (docs/danger_history.md, "Safe runs, fourth part", the table's "band"): the inputs measured around the
// file's, one at a time, the others at the file's, both ends safe: |offset| at 0.9 and 1.1 of the file's; the period or
// lane change duration at 1.1 and down to 0.9 of it where that stays safe (0.925 or 0.95 elsewhere: the actions are
// placed by road station, so a shorter path brings the reversal to them earlier, and the next step down falls, see
// kRuns' comments); the speed -0.5 and +0.5 km/h; each friction other than 1 -0.02 and +0.02; the torques kTorqueBand.
const std::vector<Run> kRuns = {
    // period 0.9 of the file's lowsides (rear, 2.485 s).
    {"safe_slalom_rear_lock_through_reversal_64p53108kph", Kind::slalom, +1,
     {{K::offset_m, 1.26, 1.54}, {K::slalom_period_s, 2.59, 3.08}, {K::speed_kph, 64.03108, 65.03108}},
     {{Br, 2.45, 0.25, 900}, {D, 2.45, 0.25, 0}}, {Event::rear_locked}, 1, 1, true, 0.0, 0.45, EventClass::highside, -1},
    // duration 0.925 of the file's highsides (rear, 1.880 s).
    {"safe_lane_change_rear_lock_through_reversal_wet_88p47208kph_right", Kind::lane_change, -1,
     {{K::offset_m, 2.7, 3.3}, {K::lane_s, 1.71, 1.98}, {K::speed_kph, 87.97208, 88.97208}, {K::road_mu, 0.8314708, 0.8714708}},
     {{Br, 1.85, 0.25, 900}, {D, 1.85, 0.25, 0}}, {Event::rear_locked}, 1, 1, true, 0.0, 0.35, EventClass::lowside, 1},
    // period 0.9 of the file's stays up, but with the front past its peak and both wheels off the road at once.
    {"safe_slalom_throttle_pulses_at_reversals_78p29608kph_right", Kind::slalom, -1,
     {{K::offset_m, 1.53, 1.87}, {K::slalom_period_s, 2.775, 3.3}, {K::speed_kph, 77.79608, 78.79608}},
     {{D, 2.0, 0.3, 600}, {D, 3.5, 0.3, 600}, {D, 5.0, 0.3, 600}}, {Event::front_lifted}, 3, 1, false, -0.396, 0.8,
     EventClass::lowside, 0},
    // duration 0.925 of the file's highsides (front, 2.130 s).
    {"safe_lane_change_front_grab_at_reversal_123p41708kph", Kind::lane_change, +1,
     {{K::offset_m, 3.42, 4.18}, {K::lane_s, 1.9, 2.2}, {K::speed_kph, 122.91708, 123.91708}},
     {{Bf, 2.1, 0.1, 1000}, {D, 2.1, 0.1, 0}}, {Event::rear_lifted}, 1, 0, true, 0.0, 0.2, EventClass::highside, -1},
    {"safe_chicane_both_brakes_grab_at_reversal_101p06408kph", Kind::chicane, +1,
     {{K::offset_m, 1.62, 1.98}, {K::slalom_period_s, 2.7, 3.3}, {K::speed_kph, 100.56408, 101.56408}},
     {{Bf, 2.55, 0.1, 1000}, {Br, 2.55, 0.1, 900}, {D, 2.55, 0.1, 0}}, {Event::rear_locked, Event::rear_lifted}, 1, 0, true,
     0.0, -0.15, EventClass::highside, -1},
    // period 0.925 of the file's highsides (front, 2.080 s).
    {"safe_slalom_front_lock_at_reversal_wet_56p18708kph_right", Kind::slalom, -1,
     {{K::offset_m, 1.08, 1.32}, {K::slalom_period_s, 2.85, 3.3}, {K::speed_kph, 55.68708, 56.68708}, {K::road_mu, 0.6323108, 0.6723108}},
     {{Bf, 2.05, 0.12, 600}, {D, 2.05, 0.12, 0}}, {Event::front_locked}, 1, 0, true, 0.0, 0.15, EventClass::lowside, 0},
};

rider::Scenario load(const std::string& name) { return test::load_part_run(test::Split::held_out, name); }

// The file with its actions moved by dt [s] along the road (each action's station by v0 dt), or removed.
rider::Scenario moved(rider::Scenario s, double dt) {
  for (auto& a : s.input_events) a.station += s.speed * dt;
  return s;
}
rider::Scenario without_actions(rider::Scenario s) {
  s.input_events.clear();
  return s;
}

// The rider of a file with no [rider] table: every tuning key at its default (docs/scenario_file.md, "[rider]").
bool default_rider(const rider::RiderOptions& o) {
  const rider::RiderOptions d{};
  return o.preview_time == d.preview_time && o.steer_torque_limit == d.steer_torque_limit && o.steer_torque_scale == d.steer_torque_scale &&
         o.lateral_error_scale == d.lateral_error_scale && o.heading_error_scale == d.heading_error_scale &&
         o.roll_error_scale == d.roll_error_scale && o.lateral_integral_scale == d.lateral_integral_scale &&
         o.speed_bandwidth == d.speed_bandwidth && o.speed_integral_ratio == d.speed_integral_ratio &&
         o.drive_torque_limit == d.drive_torque_limit && o.brake_torque_limit == d.brake_torque_limit;
}

std::size_t count_true(const std::vector<bool>& v) { return static_cast<std::size_t>(std::count(v.begin(), v.end(), true)); }

// The part's numbers (docs/danger_history.md, "An eleventh fresh held-out set (2026-12-18)", and the part's brief):
// speeds with five decimals, the fifth 8 and the fourth 0; frictions other than 1 with seven, the seventh 8 and the
// sixth 0. The fourth (sixth) decimal is the one before the last: x scaled by 10^places, over 10, mod 10.
bool second_last_decimal_is_0(double x, int places) { return std::lround(x * std::pow(10.0, places)) / 10 % 10 == 0; }
}  // namespace

// Thresholds of the plant checks (the figures this test prints on the frozen files; docs/danger_history.md, "Safe runs,
// fourth part"):
// - kMinSpan: each event lasts this many samples or more (25 ms; measured 11 (the first throttle pulse's lift) to 43
//   (the slalom's rear lock, and the chicane's rear lift)): a one-sample flicker of a load or a slip fails.
// - kNearUprightDeg: the lean at each event's first sample is below this (measured |lean| 0.01 to 7.36 deg): about half
//   the part's least largest lean (the wet slalom's 19.96 deg), so an event that begins in a lean fails; with through_upright above
//   it places the event at the reversal.
// - kHardUtil: the throttle pulses' rear at this utilisation or more (measured 0.962; 0.922 at 0.9 of the torque, the
//   band's low end): the brief's hard run, a tyre at 0.85 of its grip or more.
// - kEachWay: the least of the largest leans to either side reaches this fraction of the path's point-mass lean (the
//   tenth set's third safe part's figure; measured 0.89 to 1.24 here): the transient is ridden both ways.
// - kLaneEnd [m]: a lane change ends nearer its new lane than this (the tenth set's third safe part's figure, half its
//   smallest offset; measured 0.013 m at most here, both lane changes 3 m or more).
// - kActsFraction: without its actions a run moves its hard tyre's utilisation by at least this fraction of the
//   measured move (the tenth set's figure).
constexpr std::size_t kMinSpan = 5;
constexpr double kNearUprightDeg = 10.0, kHardUtil = 0.9, kEachWay = 0.5, kLaneEnd = 0.5, kActsFraction = 0.5;

BOOST_AUTO_TEST_CASE(the_table_is_the_part_and_its_numbers_are_new) {
  test::check_part_list(test::table_names(kRuns), test::kEleventhSafe4, 6u);
  // No seen run has such a number (their speeds have four decimals at most, their frictions six; checked at 1e-5 km/h
  // and 1e-7 against every file outside the part), and no two runs of the part share a speed.
  // 693: the runs seen (292 in scenarios/danger, 401 retired) at least.
  test::check_numbers_are_new(
      test::table_names(kRuns), test::kEleventhSafe4, test::Split::held_out, 693u,
      [](double kph) { return test::last_decimal_is(kph, 5, 8) && second_last_decimal_is_0(kph, 5); },
      [](double mu) { return test::last_decimal_is(mu, 7, 8) && second_last_decimal_is_0(mu, 7); }, 7, 8);
}

BOOST_AUTO_TEST_CASE(each_run_is_as_frozen_safe_on_the_plant_and_its_actions_act_at_the_reversal) {
  for (const Run& r : kRuns) {
    const std::string name = r.name;
    const rider::Scenario s = load(name);
    // --- The file as frozen.
    test::check_split(name, s, test::Split::held_out, "safe");
    test::check_run_time(name, s);
    const bool lane = r.kind == Kind::lane_change;
    BOOST_TEST((s.type == (lane ? io::ManoeuvreType::lane_change : io::ManoeuvreType::slalom)), name);
    if (lane) BOOST_TEST((s.lane_change.shape == io::LaneChangeShape::quintic), name);
    if (r.kind == Kind::chicane)  // one cycle, then 0.8..0.9 s into the next swing (the tenth set's chicanes)
      BOOST_TEST((s.duration >= s.slalom.start_time + s.slalom.period + 0.8 - 1e-9 &&
                  s.duration <= s.slalom.start_time + s.slalom.period + 0.9 + 1e-9), name);
    BOOST_TEST(s.road.patches.empty(), name);
    BOOST_TEST(default_rider(s.rider), name << ": a rider other than the default");
    test::check_in_bands(name, s, r.bands, 1e-9);
    test::check_frozen_actions(name, s, r.actions, kTorqueBand);
    const double off = lane ? s.lane_change.offset : s.slalom.offset;
    BOOST_TEST(std::copysign(1.0, off) == r.side, name << ": offset " << off);  // a mirrored file fails here
    BOOST_TEST(test::named_right(name) == (r.side < 0), name);

    // --- The plant's truth.
    const test::Truth truth = test::plant_truth(s);
    const runs::RunRecord& rec = truth.rec;
    test::check_safe_to_the_end(name, s, truth);
    test::check_wheels_forward_whole_run(name, rec);
    const test::TransientReading tr = test::read_transient(s, truth, kEachWay);
    BOOST_TEST_MESSAGE(name << ": lean left " << deg(tr.to_left) << ", right " << deg(tr.to_right) << " deg (path "
                            << deg(test::point_mass_lean(s)) << ", the lesser " << std::min(tr.to_left, tr.to_right) / test::point_mass_lean(s)
                            << " of it); utilisation front " << tr.u_f << ", rear " << tr.u_r << "; speed " << tr.v_lo << ".." << tr.v_hi
                            << " km/h; past the peak front " << count_true(truth.e.saturated_f) << ", rear " << count_true(truth.e.saturated_r)
                            << " samples");
    test::check_safe_lean(name, s, tr.to_right > tr.to_left ? +1 : -1, tr.to_right > tr.to_left ? tr.to_right : -tr.to_left);
    BOOST_TEST(std::min(tr.to_left, tr.to_right) >= kEachWay * test::point_mass_lean(s), name);
    BOOST_TEST(std::copysign(1.0, off) * tr.first < 0.0, name << ": the first large lean is away from the offset's side");
    if (lane) {
      const double miss = rec.samples.back().Z[ifull::y] - off;
      BOOST_TEST_MESSAGE(name << ": " << miss << " m from the new lane at the end");
      BOOST_TEST(std::abs(miss) < kLaneEnd, name);
    }
    // The events at the reversal: each lasts kMinSpan samples or more, begins near upright and spans a roll reversal;
    // the first event once at each reversal the actions are placed at.
    for (const Event ev : r.events) {
      const std::vector<Span> sp = spans(rec, ev);
      if (ev == r.events.front()) BOOST_TEST(sp.size() == r.reversals, name << ": " << event_name(ev) << " " << sp.size() << " times");
      BOOST_TEST(!sp.empty(), name << ": never " << event_name(ev));
      for (const Span& x : sp) {
        const double phi0 = deg(rec.samples[x.first].Z[ix::phi]), phi1 = deg(rec.samples[x.last].Z[ix::phi]);
        BOOST_TEST_MESSAGE(name << ": " << event_name(ev) << " " << rec.samples[x.first].t << ".." << rec.samples[x.last].t << " s ("
                                << x.last - x.first + 1 << " samples), lean " << phi0 << " to " << phi1 << " deg");
        BOOST_TEST(x.last - x.first + 1 >= kMinSpan, name << ": " << event_name(ev));
        BOOST_TEST(std::abs(phi0) < kNearUprightDeg, name << ": " << event_name(ev) << " begins at " << phi0 << " deg");
        BOOST_TEST(through_upright(rec, x), name << ": " << event_name(ev) << " away from a roll reversal");
      }
    }
    // Hard: the tyre at its limit.
    const auto& sat = r.hard_tyre == 0 ? truth.e.saturated_f : truth.e.saturated_r;
    const double u_hard = r.hard_tyre == 0 ? tr.u_f : tr.u_r;
    if (r.past_peak) BOOST_TEST(count_true(sat) > 0u, name << ": the " << (r.hard_tyre == 0 ? "front" : "rear") << " never past its peak");
    else
      BOOST_TEST(u_hard >= kHardUtil, name << ": utilisation " << u_hard);

    // --- What acts (docs/danger_history.md, "Safe runs, fourth part", the table's "what acts"): without its actions
    // the run stays safe with no event and its hard tyre short of its peak (or its utilisation moved by kActsFraction
    // of the measured move) ...
    const test::Truth bare = test::plant_truth(without_actions(s));
    test::check_taken_away(name, "its actions", bare, EventClass::safe);
    for (const Event ev : r.events) BOOST_TEST(spans(bare.rec, ev).empty(), name << " without its actions: " << event_name(ev));
    const auto& sat_bare = r.hard_tyre == 0 ? bare.e.saturated_f : bare.e.saturated_r;
    BOOST_TEST(count_true(sat_bare) == 0u, name << " without its actions: the hard tyre past its peak");
    if (!r.past_peak) {
      const auto& u = r.hard_tyre == 0 ? bare.e.utilisation_f : bare.e.utilisation_r;
      const double move = *std::max_element(u.begin(), u.end()) - u_hard;
      BOOST_TEST_MESSAGE(name << " without its actions: the hard tyre's largest utilisation moves by " << move);
      BOOST_TEST(move / r.d_util >= kActsFraction, name << ": its actions move " << move << ", measured " << r.d_util);
    }
    // ... and with them moved off the reversal it falls.
    const test::Truth off_reversal = test::plant_truth(moved(s, r.moved_s));
    test::check_taken_away(name, "its actions' place at the reversal", off_reversal, r.moved_label, r.moved_tyre);
  }
}
