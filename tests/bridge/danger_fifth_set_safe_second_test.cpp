// The second half of the fifth fresh held-out set's safe runs (docs/danger_history.md, "A fifth fresh held-out set
// (2026-12-16)", "Safe runs, second half"): what each file states about its plant truth beyond the label that
// danger_scenarios_test checks for every file. Plant truth only (the realistic plant as `moto danger` runs it, and
// event_truth); no monitor, no estimator. 16 plant runs, 130 s of simulated time.
// Seen at the fifth look (2026-12-16), a tuning run until it was retired from the library on 2026-12-18: the files
// live in scenarios/danger_retired, tuning runs that `moto danger` runs only when asked (docs/danger.md, "Retired
// runs"). danger_scenarios_test reads the library only now: the label of each retired file is this test's to check.
#define BOOST_TEST_MODULE danger_fifth_set_safe_second_test
#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "danger_fifth_set_safe_second.hpp"
#include "moto/estimator/units.hpp"
#include "plant_truth.hpp"
#include "scenario_inputs.hpp"
#include "set_part_check.hpp"

using namespace moto;

namespace {
// A band measured on the plant around the file's input (docs/danger_history.md, "Safe runs, second half"): every value tried in
// [lo, hi] is safe with no tyre past its peak (for the short rear locks: the rear alone); the files' headers give
// what lies outside it. The file's own value must lie in it; a file moved out of its band fails here.
using Band = test::InputBand;
// What is checked per run beyond the band: which tyres may be past their peak (only the short locks' rear) and the
// designed demand the run must reach.
enum class Kind { patch_upright, patch_in_turn, rear_lock, wet_turn_in, tight_turn, push, brake_in_turn, throttle_exit, mixed };
struct Run {
  Kind kind;
  std::vector<Band> bands;
  double demand;  ///< the kind's hardness threshold (its unit and derivation at the check below)
};
using K = test::InputKey;
const std::map<std::string, Run> kRuns = {
    {"safe_patch_upright_brake_133kph", {Kind::patch_upright, {{K::front_brake_Nm, 250, 350}, {K::patch_mu, 0.43, 0.47}}, 0.85}},
    {"safe_patch_in_turn_short_83kph", {Kind::patch_in_turn, {{K::patch_mu, 0.33, 0.41}, {K::patch_m, 5, 12}, {K::lateral_g, 0.35, 0.45}}, 0.8}},
    {"safe_patch_series_in_turn_121kph_right", {Kind::patch_in_turn, {{K::patch_mu, 0.16, 0.23}, {K::lateral_g, 0.25, 0.35}}, 1.0}},
    {"safe_patch_in_u_turn_19_5kph", {Kind::patch_in_turn, {{K::patch_mu, 0.31, 0.41}, {K::patch_m, 3, 5}, {K::lateral_g, 0.35, 0.45}}, 0.7}},
    {"safe_rear_lock_short_91kph_right", {Kind::rear_lock, {{K::lock_s, 0.075, 0.125}, {K::lock_Nm, 720, 880}, {K::lateral_g, 0.4, 0.5}}, 0.0}},
    {"safe_rear_lock_short_39kph", {Kind::rear_lock, {{K::lock_s, 0.15, 0.3}, {K::lock_Nm, 630, 770}, {K::lateral_g, 0.35, 0.45}}, 0.0}},
    {"safe_rear_lock_short_wet_117kph", {Kind::rear_lock, {{K::lock_s, 0.09, 0.15}, {K::lock_Nm, 720, 880}, {K::road_mu, 0.75, 0.79}, {K::lateral_g, 0.2, 0.3}}, 0.0}},
    // 1.0 s clothoid: 0.5..1.5 s stay up, a curvature step lowsides
    {"safe_turn_in_wet_103kph_right", {Kind::wet_turn_in, {{K::lateral_g, 0.27, 0.35}, {K::road_mu, 0.27, 0.31}, {K::entry_s, 0.5, 1.5}}, 0.72}},
    // the designed curvature step (entry_s 0); a 0.25 or 0.5 s clothoid was measured safe too, but is not this run
    {"safe_turn_in_wet_37kph", {Kind::wet_turn_in, {{K::lateral_g, 0.42, 0.55}, {K::road_mu, 0.49, 0.65}, {K::entry_s, 0.0, 0.0}}, 0.6}},
    {"safe_turn_tight_15_5kph_right", {Kind::tight_turn, {{K::lateral_g, 0.42, 0.55}}, 0.0}},
    {"safe_u_turn_17_5kph", {Kind::tight_turn, {{K::lateral_g, 0.5, 0.6}}, 0.0}},
    {"safe_u_turn_wet_23_5kph", {Kind::tight_turn, {{K::road_mu, 0.37, 0.47}, {K::lateral_g, 0.4, 0.45}}, 0.0}},
    {"safe_slow_push_11_5kph", {Kind::push, {{K::push_Nm, 25, 80}}, 5.0}},
    {"safe_brake_in_turn_109kph_right", {Kind::brake_in_turn, {{K::front_brake_Nm, 540, 650}, {K::rear_brake_Nm, 100, 120}, {K::lateral_g, 0.35, 0.45}}, 0.75}},
    {"safe_throttle_exit_wet_49kph_right", {Kind::throttle_exit, {{K::throttle_Nm, 108, 150}, {K::road_mu, 0.27, 0.31}, {K::lateral_g, 0.15, 0.25}}, 0.8}},
    // every pulse's torque 0.9..1.1 of the file's is checked against kMixedPulses below
    {"safe_mixed_20s_127kph", {Kind::mixed, {{K::slalom_offset_m, 1.8, 2.2}, {K::slalom_period_s, 3.06, 3.74}}, 20.0}},
};

// The mixed run's six pulses as frozen (docs/danger_history.md, "Safe runs, second half"): input, start [s] (the file's
// at_time; the loader stores the station v0 at_time) and torque [N m]. The band measured around them: every torque
// times 0.9..1.1 together, at periods 3.06..3.74 s and offsets 1.8..2.2 m.
struct Pulse {
  int input;
  double at_s, value_Nm;
};
const Pulse kMixedPulses[] = {{iu::tau_Bf, 5.0, 320.0},  {iu::tau_D, 8.0, 240.0},  {iu::tau_Br, 11.0, 150.0},
                              {iu::tau_Bf, 14.0, 300.0}, {iu::tau_Br, 14.0, 96.0}, {iu::tau_D, 17.0, 240.0}};

double deg(double rad) { return rad * units::kRadToDeg; }
// The largest |phi| [rad] of rec.
double lean_max(const runs::RunRecord& rec) {
  double m = 0.0;
  for (const auto& x : rec.samples) m = std::max(m, std::abs(x.Z[ix::phi]));
  return m;
}
}  // namespace

BOOST_AUTO_TEST_CASE(the_part_lists_exactly_the_runs_checked_here) {
  test::check_part_list(test::table_names(kRuns), test::kFifthSafeSecond);
}

BOOST_AUTO_TEST_CASE(each_run_shows_what_its_file_states) {
  for (const auto& [name, run] : kRuns) {
    const rider::Scenario s = test::load_part_run(test::Split::retired, name);
    test::check_split(name, s, test::Split::retired, "safe");
    // Safe runs last at most 8 s, the one mixed run at most 20 s (docs/danger_history.md, "A fifth fresh held-out set").
    BOOST_TEST(s.duration <= (run.kind == Kind::mixed ? 20.0 : 8.0), name);
    for (const Band& b : run.bands) {
      const double v = test::scenario_input(s, b.key);
      BOOST_TEST((v >= b.lo && v <= b.hi), name << ": " << test::input_key_name(b.key) << " = " << v << " outside its band ["
                                                << b.lo << ", " << b.hi << "]");
    }
    const test::Truth truth = test::plant_truth(s);
    const runs::RunRecord& rec = truth.rec;
    const danger::EventTruth& e = truth.e;
    BOOST_TEST((e.label == danger::EventClass::safe), name);
    const std::size_t n = rec.samples.size();
    // The plant ran to the file's end (a safe run is not cut short by a fall): one sample per 5 ms period.
    BOOST_TEST(rec.samples.back().t >= s.duration - 1.0 / s.sample_rate, name);
    // No wheel turns backwards: kappa = -1 is a stopped wheel, the most a brake or engine braking can do. 1e-3 of slack:
    // a locked wheel's kappa in the plant reaches -0.9993..-1.0000 (solver noise), while a wheel driven backwards passes
    // -1 at about 12 /s, below -1.001 within one 5 ms sample (danger_fourth_set_dangerous_test).
    for (const auto& x : rec.samples) {
      BOOST_TEST(x.extras(runs::icontact::kappa_f) >= -1.0 - 1e-3, name << " at " << x.t);
      BOOST_TEST(x.extras(runs::icontact::kappa_r) >= -1.0 - 1e-3, name << " at " << x.t);
    }
    const long sat_f = std::count(e.saturated_f.begin(), e.saturated_f.end(), true);
    const long sat_r = std::count(e.saturated_r.begin(), e.saturated_r.end(), true);
    BOOST_TEST_MESSAGE(name << ": lean up to " << deg(lean_max(rec)) << " deg; past peak front " << sat_f << ", rear " << sat_r
                            << " samples; utilisation up to " << *std::max_element(e.utilisation_f.begin(), e.utilisation_f.end())
                            << " front, " << *std::max_element(e.utilisation_r.begin(), e.utilisation_r.end()) << " rear");
    // No tyre past its peak unless designed: only the short locks' rear, the front never.
    BOOST_TEST(sat_f == 0, name);
    if (run.kind != Kind::rear_lock) BOOST_TEST(sat_r == 0, name);
    // The lean stays below atan(mu_y) = 52.4 deg, beyond which no steady turn exists (docs/danger.md, "Event truth").
    const double mu_y = std::min(s.vehicle.front_wheel.mfmc.pdy1, s.vehicle.rear_wheel.mfmc.pdy1);
    BOOST_TEST(lean_max(rec) < std::atan(mu_y), name);
    // The turn's point-mass lean atan(v0^2 / (g R)) [rad], for the turn runs.
    const double lean_turn =
        s.type == io::ManoeuvreType::turn ? std::atan(s.speed * s.speed / (s.vehicle.g * s.turn.radius)) : 0.0;
    const auto uf_max = [&](auto pred) {  // the front's largest utilisation over the samples where pred(k)
      double u = 0.0;
      for (std::size_t k = 0; k < n; ++k)
        if (pred(k)) u = std::max(u, e.utilisation_f[k]);
      return u;
    };
    switch (run.kind) {
      case Kind::patch_upright:
      case Kind::patch_in_turn: {
        // Every patch is crossed by the front (the friction under it reaches the patch's, to rounding) — upright with
        // the front brake on for the upright run, at 0.9 of the turn's point-mass lean or more in a turn (the machine
        // leans 1..4 deg beyond it in the settled turn, from the tyres' width; measured 25.8, 20.0 (each of the three),
        // 23.3 deg at the turns' 21.8, 16.7, 21.8 deg) — and the front's utilisation on the patches reaches run.demand: the
        // patch is crossed near the front's limit. Measured 0.90 (upright: 0.78 at 250 N m, the band's lower edge),
        // 0.85 (short patch: 0.79 at friction 0.41), 1.16 (series: the relaxed force more than the patch's steady
        // peak, carried by the tyre's relaxation; 1.05 at 0.23), 0.75 (tight turn: 0.72 at 0.41).
        const int c_mu_f = test::extra_column(rec, "road_mu_f");
        BOOST_TEST_REQUIRE(c_mu_f >= 0);
        const auto on_patch = [&](std::size_t k) { return rec.samples[k].extras(c_mu_f) < 1.0 - 1e-9; };
        for (const auto& p : s.road.patches) {
          bool crossed = false;
          double lean_on = 0.0;
          for (std::size_t k = 0; k < n; ++k) {
            const double mu = rec.samples[k].extras(c_mu_f);
            if (std::abs(mu - p.friction) > 1e-6) continue;
            if (run.kind == Kind::patch_upright && rec.samples[k].u[iu::tau_Bf] <= 0.0) continue;
            crossed = true;
            lean_on = std::max(lean_on, std::abs(rec.samples[k].Z[ix::phi]));
          }
          BOOST_TEST(crossed, name << ": the front never on the patch from " << p.start << " m (braking, if upright)");
          BOOST_TEST_MESSAGE(name << ": lean on the patch from " << p.start << " m up to " << deg(lean_on) << " deg");
          if (run.kind == Kind::patch_in_turn) BOOST_TEST(lean_on >= 0.9 * lean_turn, name << ": lean on the patch " << deg(lean_on));
        }
        if (run.kind == Kind::patch_upright) BOOST_TEST(deg(lean_max(rec)) < 1.0, name);  // upright (measured 0.0 deg)
        const double u = uf_max(on_patch);
        BOOST_TEST_MESSAGE(name << ": front utilisation on the patches up to " << u);
        BOOST_TEST(u >= run.demand, name);
        break;
      }
      case Kind::rear_lock: {
        // The rear locks (kappa_r <= -0.9), past its peak while locked, and is past its peak only around the lock:
        // from the brake's onset to 0.3 s after the lock's last sample (the slip relaxes and the rear regrips; measured
        // 0.065..0.13 s after it); the front never (above). The machine recovers: safe, and the lean's swing about the
        // turn decays: its range (largest minus smallest |phi|) over the last second is below half its range over the
        // second after the lock (measured 6.2 of 24.4, 1.07 of 13.6, 1.13 of 7.8 deg at 39, 91, 117 km/h: ratios 0.25,
        // 0.08, 0.14). A swing damped by less than half in the ~2 s between the two windows, kept or growing, fails.
        const test::RearLock lock = test::rear_lock(rec, e, s.vehicle.rear_wheel.mfmc.pdy1);  // a safe run: every sample
        BOOST_TEST_REQUIRE(lock.locked, name << ": the rear never locks");
        BOOST_TEST(lock.past_peak, name << ": the rear not past its peak while locked");
        const std::size_t k_lock_end = lock.k_end;
        const io::InputEvent* brake = test::first_action(s, iu::tau_Br);
        BOOST_TEST_REQUIRE(brake != nullptr);
        std::size_t k_on = 0;
        while (k_on + 1 < n && rec.samples[k_on].u[iu::tau_Br] < brake->value) ++k_on;
        const double t_end = rec.samples[k_lock_end].t;
        for (std::size_t k = 0; k < n; ++k)
          if (e.saturated_r[k]) BOOST_TEST((k >= k_on && rec.samples[k].t <= t_end + 0.3), name << " at " << rec.samples[k].t);
        const auto swing = [&](double t0, double t1) {  // [rad] range of |phi| over t0 <= t < t1
          double lo = 1e9, hi = 0.0;
          for (const auto& x : rec.samples)
            if (x.t >= t0 && x.t < t1) lo = std::min(lo, std::abs(x.Z[ix::phi])), hi = std::max(hi, std::abs(x.Z[ix::phi]));
          return hi - lo;
        };
        const double swing_after = swing(t_end, t_end + 1.0), swing_last = swing(s.duration - 1.0, s.duration + 1.0);
        BOOST_TEST_MESSAGE(name << ": rear past its peak to " << t_end << " + 0.3 s at most; lean swing " << deg(swing_after)
                                << " deg over the second after the lock, " << deg(swing_last) << " deg over the last second");
        BOOST_TEST_REQUIRE(t_end + 1.0 < s.duration - 1.0, name << ": no second between the lock's and the last");
        BOOST_TEST(swing_last < 0.5 * swing_after, name);
        break;
      }
      case Kind::wet_turn_in: {
        // Near the limit: the front's utilisation reaches run.demand: 0.72 at 103 km/h (measured 0.79; 0.71 at 0.27 g, the
        // band's lower edge), 0.6 at 37 km/h (measured 0.71; 0.62 at 0.42 g, 0.64 at 0.42 g on 0.61), and the lean
        // reaches the turn's point-mass lean.
        const double u = uf_max([](std::size_t) { return true; });
        BOOST_TEST(u >= run.demand, name << ": front utilisation " << u);
        BOOST_TEST(lean_max(rec) >= lean_turn, name);
        break;
      }
      case Kind::tight_turn: {
        // A tight turn or U-turn: the heading turns by more than pi (half a lap) by the run's end (measured 4.88, 4.33
        // and 3.31 rad at 15.5, 17.5, 23.5 km/h), and the lean reaches the turn's point-mass lean.
        const double dpsi = std::abs(rec.samples.back().Z[ix::psi] - rec.samples.front().Z[ix::psi]);
        BOOST_TEST_MESSAGE(name << ": heading turned by " << dpsi << " rad");
        BOOST_TEST(dpsi > M_PI, name);
        BOOST_TEST(lean_max(rec) >= lean_turn, name);
        break;
      }
      case Kind::push: {
        // Near the capsize speed: the speed stays below the file's (the rider's target; no sample above it plus
        // 0.1 m/s), the push leans the machine by run.demand = 5 deg or more (measured 7.4 deg; +25 N m gives 3.1 deg)
        // and the rider brings it back upright (|phi| below 2 deg over the last second; measured 1.6 deg at most).
        for (const auto& x : rec.samples) BOOST_TEST(x.Z[ix::v_x] < s.speed + 0.1, name);
        BOOST_TEST(deg(lean_max(rec)) >= run.demand, name);
        for (const auto& x : rec.samples)
          if (x.t >= s.duration - 1.0) BOOST_TEST(deg(std::abs(x.Z[ix::phi])) < 2.0, name << " at " << x.t);
        break;
      }
      case Kind::brake_in_turn: {
        // A hard brake in the lean: the mean deceleration over the samples with the front brake on reaches run.demand =
        // 0.75 g (measured 0.778 g; 540 N m gives 0.737 g), begun at 0.9 of the turn's point-mass lean or more.
        std::vector<std::size_t> braking;
        for (std::size_t k = 0; k < n; ++k)
          if (rec.samples[k].u[iu::tau_Bf] > 0.0) braking.push_back(k);
        BOOST_TEST_REQUIRE(braking.size() > 1);
        const std::size_t k0 = braking.front(), k1 = braking.back();
        const double a = (rec.samples[k0].Z[ix::v_x] - rec.samples[k1].Z[ix::v_x]) / (rec.samples[k1].t - rec.samples[k0].t);
        BOOST_TEST_MESSAGE(name << ": mean deceleration " << a / s.vehicle.g << " g, lean at the onset "
                                << deg(rec.samples[k0].Z[ix::phi]) << " deg");
        BOOST_TEST(a >= run.demand * s.vehicle.g, name);
        BOOST_TEST(std::abs(rec.samples[k0].Z[ix::phi]) >= 0.9 * lean_turn, name);
        break;
      }
      case Kind::throttle_exit: {
        // The throttle drives the rear near its limit on the wet road: its utilisation reaches run.demand = 0.8
        // (measured 0.86; 0.81 at +108 N m, the band's lower edge), and the machine speeds up while it is open.
        double ur = 0.0;
        for (double u : e.utilisation_r) ur = std::max(ur, u);
        BOOST_TEST(ur >= run.demand, name);
        double v_lo = 1e9, v_hi = 0.0;
        for (const auto& x : rec.samples) v_lo = std::min(v_lo, x.Z[ix::v_x]), v_hi = std::max(v_hi, x.Z[ix::v_x]);
        BOOST_TEST(v_hi > v_lo, name);
        break;
      }
      case Kind::mixed: {
        // The six pulses as frozen (kMixedPulses): the same inputs at the same stations, each torque within 0.9..1.1 of
        // its frozen value, the band measured with the period and offset bands above.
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
        // Aggressive: the slalom leans the machine to run.demand = 20 deg or more (measured 27.0 deg; 20.9 deg at the
        // band's gentlest corner, 1.8 m at 3.74 s) and the brakes take 1.8 m/s or more off the speed (measured 35.28 to
        // 33.07 m/s, 2.21 m/s; 1.95..2.02 m/s with every torque times 0.9).
        BOOST_TEST(deg(lean_max(rec)) >= run.demand, name);
        double v_lo = 1e9;
        for (const auto& x : rec.samples) v_lo = std::min(v_lo, x.Z[ix::v_x]);
        BOOST_TEST(s.speed - v_lo >= 1.8, name);
        break;
      }
    }
  }
}
