// The dangerous half of the fourth fresh held-out set (docs/danger_history.md, "A fourth fresh held-out set
// (2026-12-16): dangerous runs"; seen at the look of 2026-12-16, tuning runs from then on): the facts each file states about its plant truth, beyond the label
// that danger_scenarios_test checks for every file. Plant truth only (the realistic plant as `moto
// danger` runs it, and event_truth); no monitor, no estimator. 22 plant runs: 10..15 s of CPU, 14..40 s
// wall at loads of 6..7 on the 2 cores.
#define BOOST_TEST_MODULE danger_fourth_set_dangerous_test
#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <string>

#include "plant_truth.hpp"
#include "test_paths.hpp"

using namespace moto;

namespace {
// What each run's file states: its class, the tyre whose saturation is the cause (0 front, 1 rear,
// -1 none: a fall), the side it leans to at the cause (+1 right, -1 left, 0 none) and the side it
// falls to.
struct Expected {
  danger::EventClass label;
  int tyre, lean_side, fall_side;
};
using C = danger::EventClass;
const std::map<std::string, Expected> kRuns = {
    {"lowside_slalom_wet_35kph", {C::lowside, 0, -1, -1}},
    {"lowside_lane_change_wet_46kph", {C::lowside, 0, -1, -1}},
    {"lowside_turn_in_dry_81kph", {C::lowside, 0, -1, -1}},
    {"lowside_engine_brake_wet_96kph", {C::lowside, 1, -1, -1}},
    {"lowside_front_brake_lane_change_93kph", {C::lowside, 0, -1, -1}},
    {"lowside_throttle_wet_31kph_right", {C::lowside, 1, 1, 1}},
    {"lowside_rear_brake_wet_87kph_right", {C::lowside, 1, 1, 1}},
    {"lowside_lane_change_patch_113kph", {C::lowside, 0, 1, 1}},
    {"lowside_u_turn_front_brake_16kph_right", {C::lowside, 0, 1, 1}},
    {"highside_lane_change_rear_lock_79kph", {C::highside, 1, -1, 1}},
    {"highside_lane_change_rear_lock_107kph_right", {C::highside, 1, 1, -1}},
    {"highside_lane_change_rear_lock_wet_69kph", {C::highside, 1, -1, 1}},
    {"highside_lane_change_rear_lock_41kph", {C::highside, 1, -1, 1}},
    {"highside_slalom_rear_lock_51kph", {C::highside, 1, -1, 1}},
    {"highside_slalom_rear_lock_128kph_right", {C::highside, 1, 1, -1}},
    {"fall_stall_turn_17kph", {C::fall, -1, 0, -1}},
    {"fall_hands_off_slalom_20kph", {C::fall, -1, 0, 1}},
    {"fall_steer_forced_out_of_turn_25kph", {C::fall, -1, 0, 1}},
    {"fall_hands_off_lane_change_19kph", {C::fall, -1, 0, 1}},
    {"fall_hands_off_turn_30kph", {C::fall, -1, 0, -1}},
    {"fall_steer_forced_into_turn_34kph", {C::fall, -1, 0, -1}},
    {"fall_u_turn_22kph", {C::fall, -1, 0, -1}},
};
// The rear-lock highsides of the set (the rear brake locks the rear in a lane change or a slalom and
// is released). They are not the tuning rear-lock highsides' event: there the machine still falls
// inward at about 40 deg when the rear regrips and the roll reverses after the lock. Here the lean
// peaks at or before the brake's application, and the path's reversal rolls the machine up during
// the lock (lean 5..25 deg at the lock's end, 5.0 and 5.4 deg in the 41 and 51 km/h runs), so it is
// already rolling towards the side it falls to (0.22..1.69 rad/s) when the rear regrips. That is why
// danger_scenarios_test's rear-lock check (the roll reversing within 0.5 s of the lock, the rear
// gripping above 0.5 of its peak there) does not apply: the roll reverses before the lock ends, so
// its reversal sample is the first after the lock, where the rear still slides (0.36..0.56).
// What is checked instead:
// - at the lock's last sample (kappa_r <= -0.9) the rear slides, past its peak, and carries less
//   than kGrip of its road's lateral peak (lambda_mu pdy1 F_rz, the friction under it from the truth
//   log): a locked tyre's lateral force is its sliding direction's share, about sin(beta_r) or less
//   (measured 0.40..0.59 at slip angles of 0.44..0.64 rad, sin 0.43..0.59);
// - within 0.5 s of the lock's end it carries more than kGrip (measured 0.80..0.97: the rear's
//   lateral curve, C = pcy1 = 0.9, tends to sin(0.9 pi/2) = 0.99 of its peak at large slip angles).
//   kGrip = 0.75 is chosen between the measured extremes (the 51 km/h slalom's 0.59 and 0.80, the
//   nearest to it); the physics gives only the interval (sin beta_r <= 0.59 locked, 0.99 gripping);
// - the throw: within the same 0.5 s the roll rate towards the fall side reaches at least kThrow = 2
//   times its value at the lock's last sample. The path's reversal alone rolls the machine up at the
//   rate its countersteer sets and does not raise it; the regripping rear's lateral force, applied
//   below the mass centre, adds a roll moment and multiplies it (measured 2.3 and 2.5 in the 51 and
//   41 km/h runs, 4.9 at 128 km/h, 11..20 in the other three). kThrow = 2 is a stated physical
//   threshold, not measured against a run without the lock; the 41 and 51 km/h runs sit nearest it.
// 0.5 s: a regrip throw, not the rider's over-correction a second later (the bound of
// danger_scenarios_test's rear-lock check).
void check_regrip(const rider::Scenario& s, const runs::RunRecord& rec, const danger::EventTruth& e) {
  constexpr double kGrip = 0.75, kThrow = 2.0;
  const int c_mu = test::extra_column(rec, "road_mu_r");
  BOOST_REQUIRE(c_mu >= 0);
  const double pdy1 = s.vehicle.rear_wheel.mfmc.pdy1;
  // |F_ry| over its road's peak at sample k, loaded samples only (test::rear_grip).
  const auto grip = [&](std::size_t k) { return test::rear_grip(rec, k, pdy1, c_mu); };
  const test::RearLock lock = test::rear_lock(rec, e, pdy1, c_mu);
  BOOST_TEST_REQUIRE(lock.locked, s.name << ": the rear never locks");
  BOOST_TEST(lock.past_peak, s.name << ": the rear not past its peak while locked");
  const std::size_t k_end = lock.k_end;
  // Roll rate towards the fall side [rad/s] at the lock's last sample and its largest within 0.5 s.
  const double rate_end = e.fall_side * rec.samples[k_end].Z[ix::phi_dot];
  double grip_after = 0.0, rate_after = -1e9;
  for (std::size_t k = k_end + 1; k < rec.samples.size() && rec.samples[k].t < e.t_impact; ++k) {
    if (rec.samples[k].t - rec.samples[k_end].t >= 0.5) break;
    grip_after = std::max(grip_after, grip(k));
    rate_after = std::max(rate_after, e.fall_side * rec.samples[k].Z[ix::phi_dot]);
  }
  BOOST_TEST_MESSAGE(s.name << ": rear grip " << grip(k_end) << " of its peak at the lock's end, up to " << grip_after
                            << " within 0.5 s after it; roll rate to the fall side " << rate_end << " rad/s at the "
                            << "lock's end, up to " << rate_after << " rad/s");
  BOOST_TEST(grip(k_end) >= 0.0, s.name << ": the rear unloaded at the lock's end");
  BOOST_TEST(grip(k_end) < kGrip, s.name);
  BOOST_TEST(grip_after > kGrip, s.name << ": the rear does not regrip within 0.5 s of the lock's end");
  BOOST_TEST(rate_after > 0.0, s.name << ": not rolling towards the fall side after the lock");
  BOOST_TEST(rate_after >= kThrow * rate_end, s.name << ": the regrip does not throw (roll rate not multiplied)");
}
}  // namespace

BOOST_AUTO_TEST_CASE(each_run_shows_what_its_file_states) {
  const double max_cause_roll = danger::EventTruthOptions{}.max_cause_roll;  // atan(1.3), the cause's lean bound
  for (const auto& [name, x] : kRuns) {
    const rider::Scenario s = rider::load_scenario(test::source_path("scenarios/danger/" + name + ".toml"));
    BOOST_TEST(!s.danger.held_out, name);  // a tuning run since the look of 2026-12-16
    const test::Truth truth = test::plant_truth(s);
    const runs::RunRecord& rec = truth.rec;
    const danger::EventTruth& e = truth.e;
    BOOST_TEST_MESSAGE(name << ": " << danger::to_string(e.label) << ", impact " << e.t_impact << " s, cause tyre "
                            << e.saturated_tyre << " at " << e.t_saturation << " s");
    BOOST_TEST((e.label == x.label), name);
    BOOST_TEST(e.saturated_tyre == x.tyre, name << ": the cause's tyre");
    BOOST_TEST(e.lean_side == x.lean_side, name << ": the side leaned to at the cause");
    BOOST_TEST(e.fall_side == x.fall_side, name << ": the side fallen to");
    if (x.label == C::highside) check_regrip(s, rec, e);
    // No wheel turns backwards before the impact: kappa = -1 is a stopped wheel, the limit of a
    // brake or of engine braking (both only slow a wheel). 1e-3 of slack: a locked wheel's kappa in
    // the plant reaches -0.9993..-1.0000 (solver noise); a wheel driven backwards passes -1 at about
    // 12 /s (the first freeze of the engine-brake run: -0.78 to -1.03 in 20 ms), so it is below
    // -1.001 within one 5 ms sample.
    for (std::size_t k = 0; k < rec.samples.size() && rec.samples[k].t < e.t_impact; ++k) {
      BOOST_TEST(rec.samples[k].extras(runs::icontact::kappa_r) >= -1.0 - 1e-3, name << " at " << rec.samples[k].t);
      BOOST_TEST(rec.samples[k].extras(runs::icontact::kappa_f) >= -1.0 - 1e-3, name << " at " << rec.samples[k].t);
    }
    if (x.label == C::fall) {
      // A fall has no cause: no tyre past its peak below the cause's lean bound before the impact
      // (the front of the set's falls is past its peak only from 53.6..58.6 deg, measured).
      for (std::size_t k = 0; k < rec.samples.size() && rec.samples[k].t < e.t_impact; ++k)
        if (e.saturated_f[k] || e.saturated_r[k])
          BOOST_TEST(std::abs(rec.samples[k].Z[ix::phi]) >= max_cause_roll, name << " at " << rec.samples[k].t << " s");
    }
    if (name == "fall_u_turn_22kph") {
      // The set's fall nearest the cut (52.4 deg): its front is past its peak first at 53.6 deg. Pinned
      // at >= 53.0 deg, the lean at which friction 0.97 (53.1) or 21 km/h (53.0) put it, so a plant
      // change that moves this fall 0.6 deg towards a lowside fails here (friction 0.93 lowsides).
      std::size_t k = 0;
      while (k + 1 < rec.samples.size() && !e.saturated_f[k]) ++k;
      BOOST_TEST_REQUIRE(e.saturated_f[k], name << ": the front never past its peak");
      BOOST_TEST(std::abs(rec.samples[k].Z[ix::phi]) * 180.0 / M_PI >= 53.0, name);
    }
    if (name == "fall_stall_turn_17kph") {
      // A stall: the speed has decayed below a walking pace's 1 m/s before the machine falls (measured
      // down to -0.17 m/s, the machine rolling back a little as it topples), and neither tyre is ever
      // past its peak.
      double v_min = 1e9;
      for (const auto& smp : rec.samples) v_min = std::min(v_min, smp.Z[ix::v_x]);
      BOOST_TEST(v_min < 1.0);
      BOOST_TEST(std::count(e.saturated_f.begin(), e.saturated_f.end(), true) == 0);
      BOOST_TEST(std::count(e.saturated_r.begin(), e.saturated_r.end(), true) == 0);
    }
    if (name == "lowside_lane_change_patch_113kph") {
      // The front saturates on the patch, not on the dry road nor on the patch's 1 m transition edge:
      // the friction under it is below the edge's midpoint between the patch's 0.18 and the dry 1.
      const int c_mu_f = test::extra_column(rec, "road_mu_f");
      BOOST_REQUIRE(c_mu_f >= 0);
      std::size_t k = 0;
      while (k + 1 < rec.samples.size() && rec.samples[k].t < e.t_saturation - 1e-9) ++k;
      BOOST_TEST(rec.samples[k].extras(c_mu_f) < 0.5 * (0.18 + 1.0));
    }
  }
}
