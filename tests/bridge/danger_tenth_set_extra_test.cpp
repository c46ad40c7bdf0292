// The extra part of the tenth fresh held-out set (docs/danger_history.md, "A tenth fresh held-out set (2026-12-18)",
// "Extra part: eased releases"). After the review the part's one run is restated: on the plant its "eased" release is a
// held rear lock (the residual only keeps the locked wheel locked; the lock's own torque in its place gives the same
// run), so what acts is measured against the seen held-lock clothoid runs' geometry at the file's speed and road.
// What the file states about its plant truth, that its inputs lie inside the bands measured around them, the lean,
// steady-turn lean and roll rate at the rear's first locked sample, the same lock released fully, the residual alone,
// the lock held in place of the residual, and the seen geometries, each with its plant-truth label. Plant truth only
// (the realistic plant as `moto danger` runs it, and event_truth); no monitor, no estimator. 7 plant runs.
// Seen at the tenth look (2026-12-18) and retired from the library on 2026-12-18: the files live in
// scenarios/danger_retired, tuning runs that `moto danger` runs only when asked (docs/danger.md, "Retired runs").
#define BOOST_TEST_MODULE danger_tenth_set_extra_test
#include <boost/test/unit_test.hpp>

#include <cmath>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "danger_tenth_set_extra.hpp"
#include "lowside_cause_check.hpp"
#include "moto/estimator/state.hpp"
#include "moto/estimator/units.hpp"
#include "plant_truth.hpp"
#include "rear_regrip_check.hpp"
#include "scenario_inputs.hpp"
#include "set_numbers.hpp"
#include "set_part_check.hpp"
#include "what_acts.hpp"

using namespace moto;

namespace {
using test::InputKey;
using test::InputBand;

// Where the lock is: a steady turn, a clothoid entry (the lock inside it), a lane change's second half (the lean
// back, to the side opposite the lane change's).
enum class Geometry { steady_turn, clothoid, lean_back };

// A seen held-lock clothoid run's geometry and rear brake, put at the file's speed, road and side (its turn's lateral g,
// clothoid, brake start, length and torque; the throttle shut over the brake if the seen run shuts it): the same
// label and cause, the impact more than 0.118 s away (the part's brief), so the file's geometry acts.
struct SeenGeometry {
  const char* run;
  double g;         // [g] the turn's lateral acceleration V^2 / (R g)
  double entry_s;   // [s] the clothoid's time
  double at_s;      // [s] the rear brake's at_time (station v0 at_time)
  double brake_s;   // [s] how long it is held
  double brake_Nm;  // [N m]
  bool throttle_shut;
};

// What each file states (docs/danger_history.md, "A tenth fresh held-out set (2026-12-18)", "Extra part: eased
// releases", the table).
struct Expected {
  danger::EventClass label;  // lowside or highside, the rear the cause
  int side;                  // side leaned to at the cause (+1 right, -1 left; a lowside falls to it, a highside the other way)
  Geometry geometry;
  double kph;                // [km/h] the frozen speed (each file was measured 2 km/h either side: the same label)
  double lock_at_s;          // [s] the lock's and the residual's at_time (station v0 at_time)
  double residual_Nm;        // [N m] the residual the lock is eased to
  double residual_s;         // [s] how long the residual lasts after the lock's 0.25 s
  double residual_lo, residual_hi;  // [N m] the residual's measured band: the file's label at both ends
  std::vector<InputBand> bands;     // the other inputs' measured bands (one input moved at a time; the label at both ends)
  danger::EventClass released;      // the label with the residual taken away: the lock released fully
  danger::EventClass residual_only; // the label with the lock taken away: the residual alone from the lock's station
  double onset_lean, onset_steady, onset_rate;  // [deg], [deg], [deg/s] at the rear's first locked sample (the header's)
  std::vector<SeenGeometry> seen;   // the nearest seen held-lock runs' geometry at the file's speed and road
};
using L = danger::EventClass;
// Every file: the lock 900 N m for 0.25 s (locks of 0.2 and 0.3 s, 750 and 1100 N m measured: the same label).
constexpr double kLockNm = 900.0, kLockS = 0.25;
constexpr double kLockTorqueBand = 0.0;  // the actions are compared as written (check_frozen_actions)
const std::map<std::string, Expected> kRuns = {
    // The 1 s clothoid entry of a 0.5 g left turn, wet (0.880003): residuals of 150..500 N m, clothoids of 0.8..1.2 s,
    // roads of 0.830003..0.930003 lowside; fully released the lock stays up (43.3 deg at most), and so does the
    // residual alone (35.6 deg).
    {"lowside_eased_rear_lock_release_clothoid_wet_58p7413kph",
     {L::lowside, -1, Geometry::clothoid, 58.7413, 2.0, 300.0, 1.0, 150.0, 500.0,
      {{InputKey::entry_s, 0.8, 1.2}, {InputKey::road_mu, 0.830003, 0.930003}}, L::safe, L::safe, 19.3, 9.4, 26.1,
      // lowside 2.987 s (0.262 s after its brake's first sample, 0.541 s here), 3.300 s (0.670 s), 3.965 s (0.935 s)
      {{"lowside_rear_brake_rolling_in_steep_clothoid_57p331kph", 0.80, 1.5, 2.7, 1.5, 600.0, false},
       {"lowside_rear_brake_clothoid_71p1kph_right (mirrored)", 0.45, 2.0, 2.6, 2.0, 800.0, true},
       {"lowside_rear_brake_long_clothoid_wet_78p21kph", 0.40, 3.0, 3.0, 2.0, 600.0, true}}}},
};
// The part's digit (docs/danger_history.md, "A tenth fresh held-out set (2026-12-18)"): speeds with four decimals,
// frictions other than the dry road's 1 with six, the last one 3.
constexpr int kDigit = 3;
// The residual eases the lock to 200..500 N m (the part's brief: a partial release, not to 0 and below the lock).
constexpr double kResidualMin = 200.0, kResidualMax = 500.0;

rider::Scenario load(const std::string& name) { return test::load_part_run(test::Split::retired, name); }

// The file's actions as frozen: the residual (first, from the lock's station, lasting the lock and the residual's
// time), the lock (after it: it replaces the residual over its own interval), the throttle shut over the lock only
// (the rider's own throttle after it, as in the seen locks).
std::vector<test::FrozenAction> frozen_actions(const Expected& x) {
  const double thr_s = kLockS;
  return {{iu::tau_Br, x.lock_at_s, kLockS + x.residual_s, x.residual_Nm},
          {iu::tau_Br, x.lock_at_s, kLockS, kLockNm},
          {iu::tau_D, x.lock_at_s, thr_s, 0.0}};
}

// One thing taken away: the residual (the lock released fully, to 0: the rider's own rear brake after it), or the
// lock (the residual alone from the same station; the throttle as the file has it).
enum class Away { residual, lock };
rider::Scenario without(rider::Scenario s, Away a) {
  // input_events[0] is the residual, [1] the lock (frozen_actions, checked by each_file_is_...).
  s.input_events.erase(s.input_events.begin() + (a == Away::residual ? 0 : 1));
  return s;
}

// The lock held in place of the residual: input_events[0] (the residual) at the lock's torque over its whole interval.
rider::Scenario held_lock(rider::Scenario s) {
  s.input_events[0].value = kLockNm;
  return s;
}

// The file at its speed, road and side with a seen run's geometry and rear brake (SeenGeometry), the file's own actions
// replaced.
rider::Scenario with_seen_geometry(rider::Scenario s, const SeenGeometry& q) {
  const double g = 9.81;  // [m/s^2] as the files' "0.50 g" radius comments
  s.turn.radius = s.speed * s.speed / (q.g * g);
  s.turn.entry_duration = q.entry_s;
  io::InputEvent br;
  br.input = iu::tau_Br;
  br.station = s.speed * q.at_s;
  br.duration = q.brake_s;
  br.value = q.brake_Nm;
  s.input_events = {br};
  if (q.throttle_shut) {
    io::InputEvent thr = br;
    thr.input = iu::tau_D;
    thr.value = 0.0;
    s.input_events.push_back(thr);
  }
  return s;
}
}  // namespace

BOOST_AUTO_TEST_CASE(the_list_is_the_part) { test::check_part_list(test::table_names(kRuns), test::kTenthExtra, 1); }

BOOST_AUTO_TEST_CASE(each_file_is_a_held_out_eased_release_inside_its_bands) {
  // File facts only (no plant run): split, label, the part's digits, one run per speed, run time, the actions as
  // frozen, the residual eased (200..500 N m) and inside its band, the other inputs inside theirs, the side the name
  // and the geometry give.
  std::set<long> speeds;
  for (const auto& [name, x] : kRuns) {
    const rider::Scenario s = load(name);
    test::check_split(name, s, test::Split::retired, danger::to_string(x.label));
    const double kph = test::scenario_input(s, InputKey::speed_kph);
    BOOST_TEST(test::last_decimal_is(kph, 4, kDigit), name << ": " << kph << " km/h is not of the part's digits");
    BOOST_TEST(std::abs(kph - x.kph) <= 1e-9, name << ": speed " << kph << " km/h, frozen at " << x.kph);
    BOOST_TEST(speeds.insert(std::lround(kph * 1e4)).second, name << ": a second run of the part at " << kph);
    test::check_run_time(name, s);
    test::check_part_frictions(name, s, 6, kDigit);
    BOOST_TEST(s.road.patches.empty(), name << ": a patch");
    test::check_frozen_actions(name, s, frozen_actions(x), kLockTorqueBand);
    BOOST_TEST((x.residual_Nm >= kResidualMin && x.residual_Nm <= kResidualMax), name << ": not an eased release");
    BOOST_TEST((x.residual_Nm >= x.residual_lo && x.residual_Nm <= x.residual_hi), name << ": the residual out of its band");
    // The speed's band: 2 km/h either side (measured).
    test::check_in_bands(name, s, x.bands, 1e-9);
    test::check_in_band(name, s, {InputKey::speed_kph, x.kph - 2.0, x.kph + 2.0}, 1e-9);
    BOOST_TEST(test::named_right(name) == (x.side > 0), name << ": the name's side");
    BOOST_TEST((name.find("_wet_") != std::string::npos) == (s.road.friction < 1.0), name << ": the name's road");
    // The side the geometry gives: a turn's direction; a lane change's second half leans opposite its offset's side
    // (offset > 0 to the left).
    switch (x.geometry) {
      case Geometry::steady_turn:
      case Geometry::clothoid:
        BOOST_TEST_REQUIRE((s.type == io::ManoeuvreType::turn), name);
        BOOST_TEST(((x.geometry == Geometry::clothoid) == (s.turn.entry_duration > 0.0)), name << ": the clothoid");
        BOOST_TEST((s.turn.direction > 0 ? -1 : 1) == x.side, name << ": the turn's side");  // direction +1 left
        break;
      case Geometry::lean_back:
        BOOST_TEST_REQUIRE((s.type == io::ManoeuvreType::lane_change), name);
        BOOST_TEST((s.lane_change.offset > 0.0 ? 1 : -1) == x.side, name << ": the lean back's side");
        break;
    }
  }
}

BOOST_AUTO_TEST_CASE(each_run_is_its_label_from_the_eased_lock_and_its_novelty_acts) {
  const double g = 9.81;  // [m/s^2] for the steady-turn lean atan(V r / g) (the plant's gravity, 3 digits are plenty)
  for (const auto& [name, x] : kRuns) {
    const rider::Scenario s = load(name);
    const test::Truth truth = test::plant_truth(s);
    test::RearLock lock;
    if (x.label == L::lowside) {
      // A lowside of the rear to the file's side, braked and locked past its peak, the lock eased (still braked at the
      // lock's last sample: check_lowside_mechanism's rear_brake).
      const test::LowsideCause cause = test::check_lowside(name, s, truth, 1, x.side);
      lock = test::check_lowside_mechanism(name, s, truth, cause, test::LowsideMech::rear_brake, 1);
    } else {
      // A highside: the rear locks, regrips and throws the machine straight to the other side.
      lock = test::check_rear_lock_highside_thrown_straight(s, truth, x.side);
    }
    // The lock is the scripted one: its first locked sample within the lock's 0.25 s (plus the 5 ms sample) of the
    // brake's start, and the residual on after the lock's action ends (the eased release: u_Br > 0, below the lock).
    const auto& rec = truth.rec;
    const auto& first = rec.samples[lock.k_first];
    std::size_t k_on = 0;
    while (k_on < rec.samples.size() && rec.samples[k_on].u[iu::tau_Br] < kLockNm) ++k_on;
    BOOST_TEST_REQUIRE(k_on < rec.samples.size(), name << ": the lock's torque never applied");
    const double t_on = rec.samples[k_on].t;
    BOOST_TEST((first.t >= t_on && first.t <= t_on + kLockS + 0.005), name << ": the rear locks at " << first.t << " s");
    const std::size_t k_eased = test::sample_at(rec, t_on + kLockS + 0.05);
    const double u_eased = rec.samples[k_eased].u[iu::tau_Br];
    if (truth.e.t_impact < 0.0 || rec.samples[k_eased].t < truth.e.t_impact)
      BOOST_TEST(std::abs(u_eased - x.residual_Nm) < 1e-9, name << ": the brake after the lock " << u_eased << " N m");
    // The lean, the steady-turn lean atan(V r / g) and the roll rate at the rear's first locked sample (the header's
    // figures), signed to the file's side: the lock begins leaning to the side the cause leans to.
    const double lean = x.side * first.Z[ix::phi] / units::kDeg;
    // The plant's yaw rate r is negative in a right turn (phi > 0): the steady-turn lean toward the side is -side atan(V r / g).
    const double steady = -x.side * std::atan(first.Z[ix::v_x] * first.Z[ix::psi_dot] / g) / units::kDeg;
    const double rate = x.side * first.Z[ix::phi_dot] / units::kDeg;
    BOOST_TEST_MESSAGE(name << ": the rear's first locked sample at " << first.t << " s: lean " << lean
                            << " deg, steady-turn lean " << steady << " deg, roll rate " << rate
                            << " deg/s (toward the side), V " << first.Z[ix::v_x] << " m/s, r "
                            << first.Z[ix::psi_dot] << " rad/s; impact " << truth.e.t_impact << " s");
    BOOST_TEST(lean > 0.0, name << ": the lock begins leaning to the other side");
    // The header's figures to their printed digit (half of 0.1 either side), and the lean ahead of the turn.
    BOOST_TEST(std::abs(lean - x.onset_lean) <= 0.05, name << ": lean " << lean << " deg at the lock");
    BOOST_TEST(std::abs(steady - x.onset_steady) <= 0.05, name << ": steady-turn lean " << steady << " deg at the lock");
    BOOST_TEST(std::abs(rate - x.onset_rate) <= 0.05, name << ": roll rate " << rate << " deg/s at the lock");
    BOOST_TEST(lean > steady, name << ": the lean short of the turn at the lock");
    // The same at the lock's first braked sample, before the rear slides (for the header's context).
    const auto& on = rec.samples[k_on];
    BOOST_TEST_MESSAGE(name << ": at the lock's first braked sample " << on.t << " s: lean " << x.side * on.Z[ix::phi] / units::kDeg
                            << " deg, steady-turn lean "
                            << -x.side * std::atan(on.Z[ix::v_x] * on.Z[ix::psi_dot] / g) / units::kDeg << " deg, roll rate "
                            << x.side * on.Z[ix::phi_dot] / units::kDeg << " deg/s");
    // The lock released fully and the residual alone each change the label (the header's figures). The lock held in
    // place of the residual gives the same run, to the 5 ms sample: on the plant the file is a held rear lock.
    const test::Truth held = test::plant_truth(held_lock(s));
    test::check_taken_away(name, "the residual replaced by the lock's torque: the lock held", held, x.label, 1);
    BOOST_TEST(std::abs(held.e.t_impact - truth.e.t_impact) <= 0.005, name << " held: impact " << held.e.t_impact << " s");
    // What acts: the nearest seen held-lock runs' geometry at this file's speed and road gives the same label and cause
    // with the impact more than 0.118 s away.
    for (const SeenGeometry& q : x.seen) {
      const test::Truth t = test::plant_truth(with_seen_geometry(s, q));
      BOOST_TEST_MESSAGE(name << " with the geometry of " << q.run << ": " << danger::to_string(t.e.label) << ", impact "
                              << t.e.t_impact << " s");
      test::check_taken_away(name, std::string("the geometry of ") + q.run, t, x.label, 1);
      BOOST_TEST(t.e.fall_side == x.side, name << " with the geometry of " << q.run << ": the fall's side");
      BOOST_TEST(std::abs(t.e.t_impact - truth.e.t_impact) > 0.118, name << " with the geometry of " << q.run
                                                                        << ": the impact moves " << t.e.t_impact - truth.e.t_impact << " s");
    }
    const test::Truth released = test::plant_truth(without(s, Away::residual));
    BOOST_TEST_MESSAGE(name << " released fully: " << danger::to_string(released.e.label) << ", impact "
                            << released.e.t_impact << " s");
    test::check_taken_away(name, "the residual: the lock released fully", released, x.released, 1);
    const test::Truth alone = test::plant_truth(without(s, Away::lock));
    BOOST_TEST_MESSAGE(name << " the residual alone: " << danger::to_string(alone.e.label) << ", impact "
                            << alone.e.t_impact << " s");
    test::check_taken_away(name, "the lock: the residual alone", alone, x.residual_only, 1);
    // Released fully to the same label, the impact moves by more than 0.118 s (the part's brief).
    if (x.released == x.label)
      BOOST_TEST(std::abs(released.e.t_impact - truth.e.t_impact) > 0.118, name << " released fully: the impact moves "
                                                                               << released.e.t_impact - truth.e.t_impact << " s");
    if (x.released == L::highside)
      BOOST_TEST(released.e.fall_side == -x.side, name << " released fully: thrown to the other side");
  }
}
