// The plant-truth checks of a lowside the held-out sets' lowside parts share (docs/danger.md, "Event truth";
// docs/danger_history.md, the parts' tables): the label, the cause's tyre and side, the impact inside the run, no
// wheel turning backwards, and, at the cause's sample, what the file's mechanism shows (a brake at the cause, the
// rear locked past its peak, a tyre on its patch, no action on a wet road, ...). Test-only: include it in a
// Boost.Test module. Used by the danger_sixth_set .. danger_ninth_set lowside parts (the sixth and seventh for the
// lowside, its wet road and, the seventh, its spun rear) and the eleventh set's second rear-first lowside part.
#pragma once

#include <boost/test/unit_test.hpp>

#include <cmath>
#include <cstddef>
#include <string>

#include "moto/estimator/units.hpp"
#include "plant_truth.hpp"
#include "scenario_inputs.hpp"
#include "wheels_forward_check.hpp"

namespace moto::test {

/// How a lowside comes about, as its file states it; check_lowside_mechanism holds the check of each.
enum class LowsideMech {
  front_brake,     ///< a scripted front brake at lean: braking at the cause (tau_Bf > 0, kappa_f < 0)
  rear_brake,      ///< a scripted rear brake: braking at the cause, the rear locked, past its peak while locked, still braked
  rider_brake,     ///< no brake scripted: the rider's speed loop brakes the rear after an added throttle and locks it
  throttle_patch,  ///< drive torque added on a patch: the rear driven (kappa_r > 0) at the cause, on the patch
  throttle_spin,   ///< drive torque added on a wet road, no patch: the rear driven at the cause and spun (kappa_r > 1)
  rider_drive,     ///< no drive torque scripted: the rider's speed loop drives the rear past its peak on the wet patch
  patch,           ///< a patch met at lean: the cause's tyre on the lowest patch, no brake at the cause
  wet,             ///< a wet road, no action: neither tyre braked nor driven at the cause
  bar_push,        ///< a bar torque added to the rider's, no patch: the front past its peak, not braked
  push_patch,      ///< a bar torque added to the rider's just before a patch: the front past its peak on the patch
  engine_brake,    ///< the drive torque lowered (a missed downshift), no brake scripted: the rear slowed at the cause
  throttle_drive,  ///< drive torque added, no patch: the rear driven (kappa_r > 0) at the cause, neither wheel braked
};

/// What the plant shows at a lowside's cause.
struct LowsideCause {
  SlipExtremes sx;     ///< the wheels' slips before the impact
  std::size_t k = 0;   ///< the cause's sample (the first at or after e.t_saturation)
  double kappa_f = 0.0, kappa_r = 0.0;  ///< [-] the slip ratios at the cause
};

/// A lowside of the file's cause tyre (0 front, 1 rear), leaning to side at the cause and falling to it (+1 right,
/// -1 left), the impact inside the run, no wheel turning backwards before it (kBackwardsSlack). name: the run's, for
/// the messages; s, t: its scenario and plant truth. A run without an impact ends the test case (the checks after it
/// need one).
inline LowsideCause check_lowside(const std::string& name, const rider::Scenario& s, const Truth& t, int tyre, int side) {
  const danger::EventTruth& e = t.e;
  BOOST_TEST((e.label == danger::EventClass::lowside), name << ": " << danger::to_string(e.label));
  BOOST_TEST(e.saturated_tyre == tyre, name << ": the cause's tyre");
  BOOST_TEST(e.lean_side == side, name << ": the side leaned to at the cause");
  BOOST_TEST(e.fall_side == side, name << ": the side fallen to");
  BOOST_TEST_REQUIRE(e.t_impact > 0.0, name);
  BOOST_TEST(e.t_impact < s.duration, name);
  LowsideCause cause;
  cause.sx = check_wheels_forward(name, t.rec, e.t_impact);
  cause.k = sample_at(t.rec, e.t_saturation);
  const auto& c = t.rec.samples[cause.k];
  cause.kappa_f = c.extras(runs::icontact::kappa_f), cause.kappa_r = c.extras(runs::icontact::kappa_r);
  BOOST_TEST_MESSAGE(name << ": cause tyre " << e.saturated_tyre << " at " << e.t_saturation << " s, lean "
                          << c.Z[ix::phi] / units::kDeg << " deg, impact " << e.t_impact << " s; kappa_f in ["
                          << cause.sx.kf_min << ", " << cause.sx.kf_max << "], kappa_r in [" << cause.sx.kr_min << ", "
                          << cause.sx.kr_max << "] before the impact; at the cause kappa_f " << cause.kappa_f
                          << ", kappa_r " << cause.kappa_r << ", u = [" << c.u.transpose() << "] N m");
  return cause;
}

/// The rear locked (kappa_r <= -0.9) and past its peak while locked, on the road's own friction (rear_lock).
inline RearLock check_locked_rear(const std::string& name, const rider::Scenario& s, const Truth& t) {
  const int c_mu_r = extra_column(t.rec, "road_mu_r");
  BOOST_TEST_REQUIRE(c_mu_r >= 0);
  const RearLock lock = rear_lock(t.rec, t.e, s.vehicle.rear_wheel.mfmc.pdy1, c_mu_r);
  BOOST_TEST(lock.locked, name << ": the rear never locks");
  BOOST_TEST(lock.past_peak, name << ": the rear not past its peak while locked");
  return lock;
}

/// Whether a tyre is on the file's lowest patch at sample k: the friction under it (column road_mu_f or road_mu_r)
/// below the edge's midpoint between the patch's and the road's.
inline bool on_patch(const rider::Scenario& s, const Truth& t, std::size_t k, const char* column) {
  const int col = extra_column(t.rec, column);
  BOOST_TEST_REQUIRE(col >= 0);
  return t.rec.samples[k].extras(col) < 0.5 * (scenario_input(s, InputKey::patch_mu) + s.road.friction);
}

/// What mechanism mech shows at the cause c of the lowside of t (check_lowside), tyre the cause's (0 front, 1 rear).
/// Returns the rear's lock for the mechanisms that lock it (rear_brake, rider_brake), a default RearLock otherwise.
inline RearLock check_lowside_mechanism(const std::string& name, const rider::Scenario& s, const Truth& t,
                                        const LowsideCause& cause, LowsideMech mech, int tyre) {
  const auto& c = t.rec.samples[cause.k];
  const double kappa_f = cause.kappa_f, kappa_r = cause.kappa_r;
  const auto only_added_bar_torque = [&] {
    BOOST_TEST(!s.input_events.empty(), name);
    for (const auto& a : s.input_events) BOOST_TEST((a.input == iu::tau && a.add), name);
  };
  const auto no_brake_scripted = [&] {
    for (const auto& a : s.input_events) BOOST_TEST(!(a.input == iu::tau_Br || a.input == iu::tau_Bf), name);
  };
  RearLock lock;
  switch (mech) {
    case LowsideMech::front_brake:
      BOOST_TEST(c.u[iu::tau_Bf] > 0.0, name);
      BOOST_TEST(kappa_f < 0.0, name);
      break;
    case LowsideMech::rear_brake:
      BOOST_TEST(c.u[iu::tau_Br] > 0.0, name);
      BOOST_TEST(kappa_r < 0.0, name);
      lock = check_locked_rear(name, s, t);
      BOOST_TEST(t.rec.samples[lock.k_end].u[iu::tau_Br] > 0.0, name << ": the lock released");
      break;
    case LowsideMech::rider_brake:
      // The rider's own rear brake: no brake torque scripted, the throttle over at the cause (the rider's drive 0),
      // the rear braked and locked past its peak while locked (as rear_brake).
      no_brake_scripted();
      BOOST_TEST(c.u[iu::tau_D] == 0.0, name);
      BOOST_TEST(c.u[iu::tau_Br] > 0.0, name);
      BOOST_TEST(kappa_r < 0.0, name);
      lock = check_locked_rear(name, s, t);
      break;
    case LowsideMech::throttle_patch:
      BOOST_TEST(c.u[iu::tau_D] > 0.0, name);
      BOOST_TEST(kappa_r > 0.0, name);
      BOOST_TEST(c.u[iu::tau_Bf] == 0.0, name);
      BOOST_TEST(on_patch(s, t, cause.k, "road_mu_r"), name << ": the rear not on the patch at the cause");
      break;
    case LowsideMech::throttle_spin:
      // Spun: kappa_r > 1, the wheel at twice the road speed, ten times the dry tyre's peak slip (about 0.1).
      BOOST_TEST(c.u[iu::tau_D] > 0.0, name);
      BOOST_TEST(kappa_r > 0.0, name);
      BOOST_TEST(cause.sx.kr_max > 1.0, name << ": the rear does not spin");
      BOOST_TEST(s.road.patches.empty(), name);
      break;
    case LowsideMech::rider_drive:
      // The rider's own drive: no drive torque scripted, the brake released, the rear driven on the wet patch and
      // spun (kappa_r > 1, as throttle_spin).
      for (const auto& a : s.input_events) BOOST_TEST(!(a.input == iu::tau_D && a.value > 0.0), name);
      BOOST_TEST(c.u[iu::tau_D] > 0.0, name);
      BOOST_TEST(c.u[iu::tau_Bf] == 0.0, name);
      BOOST_TEST(kappa_r > 0.0, name);
      BOOST_TEST(cause.sx.kr_max > 1.0, name << ": the rear does not spin");
      BOOST_TEST(on_patch(s, t, cause.k, "road_mu_r"), name << ": the rear not on the wet patch at the cause");
      break;
    case LowsideMech::patch:
      BOOST_TEST(on_patch(s, t, cause.k, tyre == 0 ? "road_mu_f" : "road_mu_r"), name << ": the cause's tyre not on the patch");
      BOOST_TEST(c.u[iu::tau_Bf] == 0.0, name);
      BOOST_TEST(c.u[iu::tau_Br] == 0.0, name);
      break;
    case LowsideMech::wet:
      // No action: the rider alone on the wet road. Neither tyre braked nor driven at the cause: |kappa| < 0.05,
      // half the dry tyre's peak slip (about 0.1) and above the rider's own drive and braking at a few 0.001
      // (printed by check_lowside).
      BOOST_TEST(s.input_events.empty(), name);
      BOOST_TEST(s.road.patches.empty(), name);
      BOOST_TEST(s.road.friction < 1.0, name);
      BOOST_TEST(std::abs(kappa_f) < 0.05, name);
      BOOST_TEST(std::abs(kappa_r) < 0.05, name);
      break;
    case LowsideMech::bar_push:
      // Only the bar torque scripted (added to the rider's); the front past its peak with no brake on, no patch.
      only_added_bar_torque();
      BOOST_TEST(s.road.patches.empty(), name);
      BOOST_TEST(c.u[iu::tau_Bf] == 0.0, name);
      BOOST_TEST(std::abs(kappa_f) < 0.05, name << ": the front braked or driven at the cause");
      break;
    case LowsideMech::push_patch:
      only_added_bar_torque();
      BOOST_TEST(on_patch(s, t, cause.k, "road_mu_f"), name << ": the front not on the patch at the cause");
      BOOST_TEST(c.u[iu::tau_Bf] == 0.0, name);
      BOOST_TEST(std::abs(kappa_f) < 0.05, name << ": the front braked or driven at the cause");
      break;
    case LowsideMech::engine_brake:
      // The drive torque lowered at the cause, the rear slowed (kappa_r < 0) but not locked (above -kappa_lock's 0.7
      // of docs/danger.md), neither brake set; on the patch when the file has one.
      no_brake_scripted();
      BOOST_TEST(c.u[iu::tau_D] < 0.0, name);
      BOOST_TEST((kappa_r < 0.0 && kappa_r > -0.7), name << ": kappa_r " << kappa_r);
      if (!s.road.patches.empty()) BOOST_TEST(on_patch(s, t, cause.k, "road_mu_r"), name << ": the rear not on the patch at the cause");
      break;
    case LowsideMech::throttle_drive:
      // Driven past its peak, not necessarily spun (throttle_spin asks kappa_r > 1): an added drive torque at the
      // cause, the rear driven, neither brake on there (the rider's own speed loop may brake the rear at other times).
      BOOST_TEST(c.u[iu::tau_D] > 0.0, name);
      BOOST_TEST(kappa_r > 0.0, name);
      BOOST_TEST(c.u[iu::tau_Br] == 0.0, name);
      BOOST_TEST(c.u[iu::tau_Bf] == 0.0, name);
      BOOST_TEST(s.road.patches.empty(), name);
      break;
  }
  return lock;
}

/// The steady-turn lean to side (+1 right, -1 left) at sample k of t, atan(-side v_x psi_dot / g) [rad]: the lean a
/// steady turn at the sample's speed and yaw rate would have (docs/danger_history.md, the tenth set's musts). A left
/// turn has psi_dot > 0 and phi < 0 (docs/danger.md); a yaw against the lean gives a negative value, which the signed
/// form keeps. s: the run's scenario (its g).
inline double steady_turn_lean(const rider::Scenario& s, const Truth& t, std::size_t k, int side) {
  const auto& z = t.rec.samples[k].Z;
  return std::atan(-side * z[ix::v_x] * z[ix::psi_dot] / s.vehicle.g);
}

}  // namespace moto::test
