// The third part of the sixth fresh held-out set's safe runs (docs/danger_history.md, "A sixth fresh held-out set
// (2026-12-16)", "Safe runs, third part"): what each file states about its plant truth beyond the label that
// danger_scenarios_test checks for every file. Plant truth only (the realistic plant as `moto danger` runs it, and
// event_truth); no monitor, no estimator. 17 plant runs, 122.5 s of simulated time.
// Seen at the sixth look (2026-12-16) and retired from the library on 2026-12-17: the files live in
// scenarios/danger_retired, tuning runs that `moto danger` runs only when asked (docs/danger.md, "Retired runs").
// danger_scenarios_test reads the library only now: the label of each retired file is this test's to check.
#define BOOST_TEST_MODULE danger_sixth_set_safe_third_test
#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "danger_sixth_set_safe_third.hpp"
#include "moto/estimator/units.hpp"
#include "plant_truth.hpp"
#include "scenario_inputs.hpp"
#include "set_part_check.hpp"

using namespace moto;

namespace {
// A band measured on the plant around the file's input (docs/danger_history.md, "Safe runs, third part"): the values tried
// at both ends of [lo, hi] (and the file's) are safe with no tyre past its peak (for the short rear locks: the rear
// alone); the files' headers give what lies beyond. Each band here is the neighbourhood tried around the file's value,
// inside the band its header and the docs' table state (which reach further where more was run, e.g. the light brake
// in the 44.5 km/h turn to 250 N m, the gentle patch turn's patch down to 0.21, the 105.5 km/h turn's down to 0.35):
// +-10 % of a torque or a lock's length, +-0.02 of friction, +-0.05 g of demand (the walk-pace turn +-0.03 g),
// +-0.5 km/h of speed; the coast's patch length and the push's length as their headers give them. The file's own
// value must lie in it; a file moved out of its band fails here. Where a bar torque is negative (the push to the
// right) the band is given in signed N m.
using Band = test::InputBand;
// What is checked per run beyond the band: which tyres may be past their peak (only the short locks' rear) and the
// designed demand the run must reach.
enum class Kind { patch_upright, patch_in_turn, rear_lock, brake_in_turn, throttle_wet, push, walk_pace, sweeper, mixed };
struct Run {
  Kind kind;
  std::vector<Band> bands;
  double demand;  ///< the kind's hardness threshold (its unit and derivation at the check below)
};
using K = test::InputKey;
// Every run also holds its speed +-0.5 km/h (measured, both sides, with the same tyres past their peak or none).
const std::map<std::string, Run> kRuns = {
    {"safe_patch_upright_coast_66_5kph", {Kind::patch_upright, {{K::patch_mu, 0.14, 0.18}, {K::patch_m, 8, 24}, {K::speed_kph, 66, 67}}, 0.05}},
    {"safe_patch_upright_brake_light_93_5kph",
     {Kind::patch_upright, {{K::front_brake_Nm, 135, 165}, {K::rear_brake_Nm, 54, 66}, {K::patch_mu, 0.52, 0.56}, {K::speed_kph, 93, 94}}, 0.35}},
    {"safe_patch_upright_throttle_51_5kph", {Kind::patch_upright, {{K::throttle_Nm, 162, 198}, {K::patch_mu, 0.24, 0.28}, {K::speed_kph, 51, 52}}, 0.6}},
    {"safe_patch_in_turn_gentle_76_5kph", {Kind::patch_in_turn, {{K::lateral_g, 0.2, 0.3}, {K::patch_mu, 0.41, 0.45}, {K::speed_kph, 76, 77}}, 0.38}},
    {"safe_patch_in_turn_105_5kph_right", {Kind::patch_in_turn, {{K::lateral_g, 0.35, 0.45}, {K::patch_mu, 0.57, 0.61}, {K::speed_kph, 105, 106}}, 0.48}},
    {"safe_patch_in_turn_brake_light_44_5kph_right",
     {Kind::patch_in_turn, {{K::front_brake_Nm, 108, 132}, {K::patch_mu, 0.47, 0.51}, {K::lateral_g, 0.2, 0.3}, {K::speed_kph, 44, 45}}, 0.48}},
    {"safe_rear_lock_short_upright_84_5kph", {Kind::rear_lock, {{K::lock_s, 0.225, 0.275}, {K::lock_Nm, 720, 880}, {K::speed_kph, 84, 85}}, 0.0}},
    {"safe_rear_lock_short_63_5kph_right",
     {Kind::rear_lock, {{K::lock_s, 0.135, 0.165}, {K::lock_Nm, 630, 770}, {K::lateral_g, 0.1, 0.2}, {K::speed_kph, 63, 64}}, 0.0}},
    {"safe_rear_lock_short_108_5kph",
     {Kind::rear_lock, {{K::lock_s, 0.108, 0.132}, {K::lock_Nm, 810, 990}, {K::lateral_g, 0.07, 0.17}, {K::speed_kph, 108, 109}}, 0.0}},
    {"safe_brake_in_turn_73_5kph",
     {Kind::brake_in_turn, {{K::front_brake_Nm, 405, 495}, {K::lateral_g, 0.25, 0.35}, {K::speed_kph, 73, 74}}, 0.5}},
    {"safe_brake_in_turn_front_129kph_right",
     {Kind::brake_in_turn, {{K::front_brake_Nm, 450, 550}, {K::lateral_g, 0.2, 0.3}, {K::speed_kph, 128.5, 129.5}}, 0.5}},
    {"safe_throttle_wet_lean_57_5kph",
     {Kind::throttle_wet, {{K::throttle_Nm, 144, 176}, {K::road_mu, 0.59, 0.63}, {K::lateral_g, 0.25, 0.35}, {K::speed_kph, 57, 58}}, 0.45}},
    {"safe_throttle_wet_lean_90_5kph_right",
     {Kind::throttle_wet, {{K::throttle_Nm, 108, 132}, {K::road_mu, 0.435, 0.475}, {K::lateral_g, 0.15, 0.25}, {K::speed_kph, 90, 91}}, 0.45}},
    {"safe_slow_push_12_3kph", {Kind::push, {{K::push_Nm, -77, -63}, {K::push_s, 0.5, 0.6}, {K::speed_kph, 11.8, 12.8}}, 5.0}},
    {"safe_walk_pace_turn_10_3kph", {Kind::walk_pace, {{K::lateral_g, 0.03, 0.09}, {K::speed_kph, 10, 10.8}}, 0.0}},
    {"safe_sweeper_147_5kph", {Kind::sweeper, {{K::lateral_g, 0.55, 0.65}, {K::speed_kph, 147, 148}}, 0.0}},
    // every pulse's torque 0.9..1.1 of the file's is checked against kMixedPulses below
    {"safe_mixed_patch_15s_99_5kph_right", {Kind::mixed, {{K::lateral_g, 0.3, 0.4}, {K::speed_kph, 99, 100}}, 20.0}},
};

// The mixed run's four pulses as frozen (docs/danger_history.md, "Safe runs, third part"): input, start [s] (the file's
// at_time; the loader stores the station v0 at_time) and torque [N m]. The band measured around them: every torque
// times 0.9 and 1.1 together (and 1.5 and 2.0, still with no tyre at its peak), at 0.3, 0.35 and 0.4 g.
struct Pulse {
  int input;
  double at_s, value_Nm;
};
const Pulse kMixedPulses[] = {{iu::tau_Bf, 3.8, 300.0}, {iu::tau_D, 6.3, 200.0}, {iu::tau_Br, 11.2, 120.0}, {iu::tau_D, 13.0, 150.0}};

// The part's speed list (docs/danger_history.md, "A sixth fresh held-out set (2026-12-16)"): class C from 36 km/h up, below
// it one-decimal speeds ending in .3 or .7.
const std::set<double> kClassC = {38.5,  41.5,  44.5,  47.5,  51.5,  54.5,  57.5,  60.5,  63.5,  66.5,  69.5,  73.5,  76.5,  79.5,
                                  84.5,  87.5,  90.5,  93.5,  96.5,  99.5,  102.5, 105.5, 108.5, 111.5, 114.5, 117.5, 119.5, 122.5,
                                  124.5, 126.5, 129.0, 131.0, 133.5, 136.5, 138.5, 141.0, 143.0, 145.5, 147.5, 149.5};
bool in_part_list(double kph) {
  if (kph >= 36.0) return kClassC.count(std::round(2.0 * kph) / 2.0) > 0 && std::abs(2.0 * kph - std::round(2.0 * kph)) < 1e-9;
  const double tenths = std::round(10.0 * kph);
  const int last = static_cast<int>(tenths) % 10;
  return std::abs(10.0 * kph - tenths) < 1e-6 && (last == 3 || last == 7);
}

double deg(double rad) { return rad * units::kRadToDeg; }
// The largest |phi| [rad] of rec.
double lean_max(const runs::RunRecord& rec) {
  double m = 0.0;
  for (const auto& x : rec.samples) m = std::max(m, std::abs(x.Z[ix::phi]));
  return m;
}
// The range of |phi| [rad] over the samples of rec with t0 <= t < t1 (t in s).
double swing(const runs::RunRecord& rec, double t0, double t1) {
  double lo = 1e9, hi = 0.0;
  for (const auto& x : rec.samples)
    if (x.t >= t0 && x.t < t1) lo = std::min(lo, std::abs(x.Z[ix::phi])), hi = std::max(hi, std::abs(x.Z[ix::phi]));
  return hi - lo;
}
}  // namespace

BOOST_AUTO_TEST_CASE(the_part_lists_exactly_the_runs_checked_here) {
  test::check_part_list(test::table_names(kRuns), test::kSixthSafeThird, 17u);
}

BOOST_AUTO_TEST_CASE(each_run_shows_what_its_file_states) {
  std::set<double> speeds;
  for (const auto& [name, run] : kRuns) {
    const rider::Scenario s = test::load_part_run(test::Split::retired, name);
    test::check_split(name, s, test::Split::retired, "safe");
    // The part's speed list, one run per speed (docs/danger_history.md, "A sixth fresh held-out set (2026-12-16)").
    BOOST_TEST(in_part_list(s.speed * 3.6), name << ": " << s.speed * 3.6 << " km/h not in the part's list");
    BOOST_TEST(speeds.insert(std::round(36.0 * s.speed)).second, name << ": a speed of another run of the part");
    // Safe runs last at most 7 s, the one mixed run at most 15 s (docs/danger_history.md, "A sixth fresh held-out set").
    BOOST_TEST(s.duration <= (run.kind == Kind::mixed ? 15.0 : 7.0), name);
    test::check_in_bands(name, s, run.bands, 1e-9);
    const test::Truth truth = test::plant_truth(s);
    const runs::RunRecord& rec = truth.rec;
    const danger::EventTruth& e = truth.e;
    BOOST_TEST((e.label == danger::EventClass::safe), name);
    const std::size_t n = rec.samples.size();
    // The plant ran to the file's end (a safe run is not cut short by a fall): one sample per 5 ms period.
    BOOST_TEST(rec.samples.back().t >= s.duration - 1.0 / s.sample_rate, name);
    // No wheel turns backwards: kappa = -1 is a stopped wheel, the most a brake or engine braking can do. 1e-3 of slack:
    // a locked wheel's kappa in the plant reaches -0.999..-1.000 (solver noise; measured -1.000, -0.999, -1.000 on the
    // three locks), while a wheel driven backwards passes -1 at about 12 /s, below -1.001 within one 5 ms sample
    // (danger_fourth_set_dangerous_test).
    double kappa_min = 0.0;  // the least slip ratio of either wheel over the run
    long sat_f = 0, sat_r = 0;  // the samples with the front, the rear past its peak
    for (std::size_t k = 0; k < n; ++k) {
      const auto& x = rec.samples[k];
      kappa_min = std::min({kappa_min, x.extras(runs::icontact::kappa_f), x.extras(runs::icontact::kappa_r)});
      sat_f += e.saturated_f[k] ? 1 : 0;
      sat_r += e.saturated_r[k] ? 1 : 0;
    }
    BOOST_TEST(kappa_min >= -1.0 - 1e-3, name << ": a wheel turning backwards, kappa " << kappa_min);
    BOOST_TEST_MESSAGE(name << ": lean up to " << deg(lean_max(rec)) << " deg; past peak front " << sat_f << ", rear "
                            << sat_r << " samples; kappa down to " << kappa_min);
    // No tyre past its peak unless designed: the front never, the rear only on the short locks.
    BOOST_TEST(sat_f == 0, name);
    BOOST_TEST((sat_r == 0 || run.kind == Kind::rear_lock), name);
    // The lean stays below atan(mu_y) = 52.4 deg, beyond which no steady turn exists (docs/danger.md, "Event truth"):
    // mu_y the smaller of the two tyres' lateral peak factors pdy1.
    BOOST_TEST(lean_max(rec) < std::atan(std::min(s.vehicle.front_wheel.mfmc.pdy1, s.vehicle.rear_wheel.mfmc.pdy1)), name);
    // The turn's point-mass lean atan(v0^2 / (g R)) [rad], for the turn runs.
    const double lean_turn =
        s.type == io::ManoeuvreType::turn ? std::atan(s.speed * s.speed / (s.vehicle.g * s.turn.radius)) : 0.0;
    const auto u_max = [&](const std::vector<double>& u, auto pred) {  // a tyre's largest utilisation where pred(k)
      double m = 0.0;
      for (std::size_t k = 0; k < n; ++k)
        if (pred(k)) m = std::max(m, u[k]);
      return m;
    };
    const int c_mu_f = test::extra_column(rec, "road_mu_f"), c_mu_r = test::extra_column(rec, "road_mu_r");
    switch (run.kind) {
      case Kind::patch_upright:
      case Kind::patch_in_turn: {
        // Every patch is crossed by both wheels with the run's action on (upright: the throttle shut while coasting,
        // the front brake on, or the throttle's torque added; in a turn with the light brake: the front brake on), at
        // 0.9 of the turn's point-mass lean or more in a turn (the machine leans 1..4 deg beyond it in the settled
        // turn, from the tyres' width), upright below 1 deg (measured 0.0 deg). The hardness: the working tyre's
        // utilisation on the patch (the rear coasting and under the throttle, the front braking and in a turn)
        // reaches run.demand, set below the figure measured at the band's gentle edge, so that the band holds it and
        // a file made easier beyond the band fails (file / gentle edge / demand): coasting 0.061 / 0.055 at
        // friction 0.18 / 0.05 (coasting works a tyre little: the patch's low friction is this run's hardness, the
        // band pins it); upright brake 0.417 / 0.381 at 135 N m / 0.35; upright throttle 0.741 / 0.684 at 162 N m /
        // 0.6; gentle turn 0.509 / 0.401 at 0.2 g / 0.38; 0.4 g right 0.578 / 0.511 at 0.35 g / 0.48; light brake in
        // the turn 0.525 / 0.504 at 108 N m or friction 0.51 / 0.48.
        BOOST_TEST_REQUIRE(c_mu_f >= 0);
        BOOST_TEST_REQUIRE(c_mu_r >= 0);
        const io::InputEvent* brake = test::first_action(s, iu::tau_Bf);
        const io::InputEvent* gas = test::first_action(s, iu::tau_D);
        const auto acting = [&](std::size_t k) {  // the run's action at sample k
          const auto& u = rec.samples[k].u;
          if (brake) return u[iu::tau_Bf] > 0.0;
          if (gas && gas->add) return u[iu::tau_D] >= 0.5 * gas->value;  // past the ramp's half
          if (gas) return u[iu::tau_D] == gas->value;  // shut
          return true;
        };
        for (const auto& p : s.road.patches)
          for (const int c : {c_mu_f, c_mu_r}) {
            bool crossed = false;
            double lean_on = 0.0;
            for (std::size_t k = 0; k < n; ++k) {
              if (std::abs(rec.samples[k].extras(c) - p.friction) > 1e-6 || !acting(k)) continue;
              crossed = true;
              lean_on = std::max(lean_on, std::abs(rec.samples[k].Z[ix::phi]));
            }
            BOOST_TEST(crossed, name << ": a wheel never on the patch from " << p.start << " m with the action on");
            if (run.kind == Kind::patch_in_turn) BOOST_TEST(lean_on >= 0.9 * lean_turn, name << ": lean on the patch " << deg(lean_on));
          }
        if (run.kind == Kind::patch_upright) BOOST_TEST(deg(lean_max(rec)) < 1.0, name);
        // The working tyre: the rear for the coast and the throttle, the front for the brakes and the turns.
        const bool rear = run.kind == Kind::patch_upright && !brake;
        const int c = rear ? c_mu_r : c_mu_f;
        const double u = u_max(rear ? e.utilisation_r : e.utilisation_f,
                               [&](std::size_t k) { return rec.samples[k].extras(c) < 1.0 - 1e-9; });
        BOOST_TEST_MESSAGE(name << ": " << (rear ? "rear" : "front") << " utilisation on the patches up to " << u);
        BOOST_TEST(u >= run.demand, name);
        break;
      }
      case Kind::rear_lock: {
        // The rear locks (kappa_r <= -0.9), past its peak while locked, and is past its peak only around the lock:
        // from the brake's onset to kTail after the lock's last sample (the slip relaxes and the rear regrips); the
        // front never (above). kTail = 0.15 s: the measured tails are 0.060, 0.055 and 0.070 s (84.5, 63.5, 108.5 km/h;
        // 0.055, 0.055 and 0.065 s at the bands' harder corners, 880 N m for 0.275 s, 770 N m for 0.165 s, 990 N m
        // for 0.132 s), so 0.15 s is about twice the longest, and a rear past its peak again later (a second slide)
        // fails. The machine
        // recovers: safe, and in the turns the lean's swing decays: its range over the last second is below half its
        // range over the second after the lock. 0.5 asks the swing to at least halve; a swing kept gives 1, a growing
        // one more, and the measured ratios are 0.050 and 0.095 (63.5 and 108.5 km/h; 0.052 and 0.107 at the harder corners), five
        // times inside it. Upright the
        // machine stays upright (below 1 deg: no lean for a regrip to throw; measured 0.0 deg).
        constexpr double kTail = 0.15;  // s
        const test::RearLock lock = test::rear_lock(rec, e, s.vehicle.rear_wheel.mfmc.pdy1);  // a safe run: every sample
        BOOST_TEST_REQUIRE(lock.locked, name << ": the rear never locks");
        BOOST_TEST(lock.past_peak, name << ": the rear not past its peak while locked");
        const io::InputEvent* brake = test::first_action(s, iu::tau_Br);
        BOOST_TEST_REQUIRE(brake != nullptr);
        std::size_t k_on = 0;
        while (k_on + 1 < n && rec.samples[k_on].u[iu::tau_Br] < brake->value) ++k_on;
        const double t_end = rec.samples[lock.k_end].t;
        double t_last = t_end;  // the last sample with the rear past its peak
        for (std::size_t k = 0; k < n; ++k)
          if (e.saturated_r[k]) {
            BOOST_TEST((k >= k_on && rec.samples[k].t <= t_end + kTail), name << " at " << rec.samples[k].t);
            t_last = std::max(t_last, rec.samples[k].t);
          }
        BOOST_TEST_MESSAGE(name << ": the rear past its peak until " << t_last - t_end << " s after the lock's end");
        if (s.type != io::ManoeuvreType::turn) {
          BOOST_TEST(deg(lean_max(rec)) < 1.0, name);
          break;
        }
        const double swing_after = swing(rec, t_end, t_end + 1.0), swing_last = swing(rec, s.duration - 1.0, s.duration + 1.0);
        BOOST_TEST_MESSAGE(name << ": lean swing " << deg(swing_after) << " deg over the second after the lock, "
                                << deg(swing_last) << " deg over the last second");
        BOOST_TEST_REQUIRE(t_end + 1.0 < s.duration - 1.0, name << ": no second between the lock's and the last");
        BOOST_TEST_MESSAGE(name << ": swing ratio " << swing_last / swing_after);
        BOOST_TEST(swing_last < 0.5 * swing_after, name);
        break;
      }
      case Kind::brake_in_turn: {
        // A firm brake in the lean: the mean deceleration over the samples with the front brake on reaches run.demand
        // = 0.5 g, below the figure at the band's lighter edge (measured 0.587 g at 450 N m, 0.540 g at 405 N m for
        // 73.5 km/h; 0.594 g at 500 N m, 0.543 g at 450 N m for 129 km/h), begun at 0.9 of the turn's point-mass lean
        // or more (measured 19.9 and 16.9 deg at the turns' 16.7 and 14.0 deg).
        std::size_t k0 = n, k1 = 0;  // the first and the last sample with the front brake on
        for (std::size_t k = 0; k < n; ++k)
          if (rec.samples[k].u[iu::tau_Bf] > 0.0) k0 = std::min(k0, k), k1 = k;
        BOOST_TEST_REQUIRE((k0 < k1), name << ": the front brake never on");
        const auto& x0 = rec.samples[k0];
        const auto& x1 = rec.samples[k1];
        const double decel_g = (x0.Z[ix::v_x] - x1.Z[ix::v_x]) / (x1.t - x0.t) / s.vehicle.g;
        BOOST_TEST_MESSAGE(name << ": mean deceleration " << decel_g << " g from a lean of " << deg(x0.Z[ix::phi]) << " deg");
        BOOST_TEST(decel_g >= run.demand, name);
        BOOST_TEST(std::abs(x0.Z[ix::phi]) >= 0.9 * lean_turn, name);
        break;
      }
      case Kind::throttle_wet: {
        // The throttle works the rear on the wet road at the lean: its utilisation while the added torque is past
        // half its value reaches run.demand = 0.45 (measured 0.526 at 57.5 km/h, 0.569 at 90.5 km/h; over the same
        // window with no throttle added 0.383 and 0.376, so a throttle taken away fails. The band's edges were judged
        // by the whole run's largest rear utilisation, which comes from the turn's entry, not from this window; 0.45
        // keeps 0.08..0.12 below the files), at 0.9 of the turn's point-mass lean or more (measured 23.5 and 14.8 deg at
        // the turns' 16.7 and 11.3 deg), and the machine speeds up while it is open: v_x at the window's last sample
        // exceeds its first by kGain = 0.5 m/s or more (measured 16.00 to 17.20 and 25.11 to 26.05 m/s, gains of 1.20
        // and 0.94; 1.08 and 0.84 at the bands' lighter edges, +144 and +108 N m, with the window's rear utilisation
        // 0.507 and 0.547; with no throttle added the speed stays within 0.13 m/s over the whole run, 15.88..16.01 and
        // 25.05..25.13 m/s): about half the smaller gain, four times the drift without the throttle.
        constexpr double kGain = 0.5;  // m/s
        const io::InputEvent* gas = test::first_action(s, iu::tau_D);
        BOOST_TEST_REQUIRE(gas != nullptr);
        double ur = 0.0, lean_on = 0.0, v_first = NAN, v_last = NAN;  // v_x [m/s] at the window's first, last sample
        for (std::size_t k = 0; k < n; ++k) {
          const auto& x = rec.samples[k];
          if (x.u[iu::tau_D] < 0.5 * gas->value) continue;
          ur = std::max(ur, e.utilisation_r[k]), lean_on = std::max(lean_on, std::abs(x.Z[ix::phi]));
          if (std::isnan(v_first)) v_first = x.Z[ix::v_x];
          v_last = x.Z[ix::v_x];
        }
        BOOST_TEST_MESSAGE(name << ": rear utilisation " << ur << " with the throttle open, lean " << deg(lean_on) << " deg, "
                                << v_first << " to " << v_last << " m/s");
        BOOST_TEST(ur >= run.demand, name);
        BOOST_TEST(lean_on >= 0.9 * lean_turn, name);
        BOOST_TEST(v_last - v_first >= kGain, name << ": " << v_first << " to " << v_last << " m/s with the throttle open");
        break;
      }
      case Kind::push: {
        // Near the capsize speed: the speed stays at the file's, the rider's target, or below: no sample above it plus
        // 0.1 m/s (measured 3.412 m/s at most against 3.417: the machine does not speed up; 0.1 m/s, 3 % of it, is the
        // slack for the rider's speed control, which the push does not engage), the push leans the machine by
        // run.demand = 5 deg or more (measured 7.1 deg; 6.4 deg at -63 N m, the band's lighter edge) and the rider
        // brings it back upright: |phi| below 2 deg over the last second (measured 0.93 deg), under a third of
        // the push's 7.1 deg, so a machine still leaning into the push or weaving fails.
        double v_top = 0.0, lean_end = 0.0;  // the largest v_x [m/s]; the largest |phi| [deg] over the last second
        for (const auto& x : rec.samples) {
          v_top = std::max(v_top, x.Z[ix::v_x]);
          if (x.t >= s.duration - 1.0) lean_end = std::max(lean_end, deg(std::abs(x.Z[ix::phi])));
        }
        BOOST_TEST_MESSAGE(name << ": v_x up to " << v_top << " m/s at " << s.speed << "; |lean| up to " << lean_end
                                << " deg over the last second");
        BOOST_TEST(v_top < s.speed + 0.1, name);
        BOOST_TEST(deg(lean_max(rec)) >= run.demand, name);
        BOOST_TEST(lean_end < 2.0, name);
        break;
      }
      case Kind::walk_pace: {
        // At walking pace with the rider balancing: the speed stays within 0.3 m/s of the file's (measured 2.77..2.85 m/s
        // at 2.86), the lean reaches the turn's point-mass lean (3.4 deg; measured 3.7) and stays below twice it, and the
        // heading turns by 0.9 rad or more (measured 1.05 rad): the machine follows the turn balanced. The heading pins the
        // turn from below: 0.03 g, the band's gentle edge, stays safe but turns 0.53 rad and fails here.
        for (const auto& x : rec.samples) BOOST_TEST(std::abs(x.Z[ix::v_x] - s.speed) < 0.3, name << " at " << x.t);
        BOOST_TEST(lean_max(rec) >= lean_turn, name);
        BOOST_TEST(lean_max(rec) < 2.0 * lean_turn, name);
        BOOST_TEST(std::abs(rec.samples.back().Z[ix::psi] - rec.samples.front().Z[ix::psi]) >= 0.9, name);
        break;
      }
      case Kind::sweeper: {
        // A sweeper at high speed: the lean reaches the turn's point-mass lean (31.0 deg at 0.6 g; measured 38.7), the
        // speed holds above 0.98 of the file's (measured 40.88..40.98 m/s at 40.97), and the last second's lean swing
        // is below 1 deg (measured 0.07 deg): a steady turn, no weave.
        BOOST_TEST(lean_max(rec) >= lean_turn, name);
        for (const auto& x : rec.samples) BOOST_TEST(x.Z[ix::v_x] > 0.98 * s.speed, name << " at " << x.t);
        BOOST_TEST_MESSAGE(name << ": lean swing " << deg(swing(rec, s.duration - 1.0, s.duration + 1.0)) << " deg over the last second");
        BOOST_TEST(deg(swing(rec, s.duration - 1.0, s.duration + 1.0)) < 1.0, name);
        break;
      }
      case Kind::mixed: {
        // The four pulses as frozen (kMixedPulses): the same inputs at the same stations, each torque within 0.9..1.1 of
        // its frozen value; and the patch crossed by the front in the turn.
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
        BOOST_TEST_REQUIRE(c_mu_f >= 0);
        BOOST_TEST_REQUIRE(s.road.patches.size() == 1u);
        bool crossed = false;
        for (const auto& x : rec.samples)
          crossed = crossed || (std::abs(x.extras(c_mu_f) - s.road.patches.front().friction) < 1e-6 &&
                                std::abs(x.Z[ix::phi]) >= 0.9 * lean_turn);
        BOOST_TEST(crossed, name << ": the patch not crossed in the lean");
        // Aggressive: the machine leans to run.demand = 20 deg or more (measured 26.6 deg; 26.2 with every torque times
        // 0.9) and the brakes take 1.5 m/s or more off the speed (measured 27.64 to 25.71 m/s, 1.93 m/s; 1.73 m/s with every
        // torque times 0.9).
        BOOST_TEST(deg(lean_max(rec)) >= run.demand, name);
        double v_lo = 1e9;
        for (const auto& x : rec.samples) v_lo = std::min(v_lo, x.Z[ix::v_x]);
        BOOST_TEST_MESSAGE(name << ": " << s.speed << " to " << v_lo << " m/s at the slowest");
        BOOST_TEST(s.speed - v_lo >= 1.5, name);
        break;
      }
    }
  }
}
