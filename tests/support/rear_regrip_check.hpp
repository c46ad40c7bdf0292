// The regrip checks of the danger scenarios' highsides (docs/danger.md, "Event truth"): a rear slide or lock
// followed by the rear regaining its grip and throwing the machine over, asserted with Boost.Test on a scenario's
// plant truth (plant_truth.hpp). Test-only: include it in a Boost.Test module (after <boost/test/unit_test.hpp>);
// plant_truth.hpp itself stays free of Boost.Test. Used by danger_scenarios_test and the sets' highside tests.
#pragma once

#include <boost/test/unit_test.hpp>

#include <string>

#include "plant_truth.hpp"

namespace moto::test {

/// A rear slide ends in a highside thrown to the outside by the rear regaining its grip (docs/danger.md, "Event
/// truth"): the rear carries little lateral force while it slides; after the slide's last sample it carries more
/// than twice the most it carried sliding, and the roll reverses (the largest lean to the lean side after the
/// slide) within 0.5 s of the slide's end with the rear then carrying more than half its dry-road peak pdy1 F_rz.
/// An over-correction by the rider a second later would reverse the roll later, or with the rear not gripping.
/// s, t: the scenario and its plant truth; slide: the slide's samples (k_end its last sample, grip_max the most
/// rear_grip of the dry road on a sliding sample, as rear_lock gives them for a lock); what: the slide's name in
/// the messages (e.g. "the lock").
inline void check_rear_regrip(const rider::Scenario& s, const Truth& t, const RearLock& slide, const char* what) {
  const runs::RunRecord& rec = t.rec;
  const danger::EventTruth& e = t.e;
  const double pdy1 = s.vehicle.rear_wheel.mfmc.pdy1;  // lateral peak factor of the dry road
  // |F_ry| / (pdy1 F_rz) at sample k, loaded samples only (rear_grip), as in the patch test.
  const auto grip = [&](std::size_t k) { return rear_grip(rec, k, pdy1); };
  const std::size_t k_end = slide.k_end;  // the slide's last sample
  const double grip_locked = slide.grip_max;
  double grip_after = 0.0, lean_peak = 0.0;
  std::size_t k_rev = k_end;
  for (std::size_t k = k_end + 1; k < rec.samples.size() && rec.samples[k].t < e.t_impact; ++k) {
    grip_after = std::max(grip_after, grip(k));
    if (e.lean_side * rec.samples[k].Z[ix::phi] > lean_peak) lean_peak = e.lean_side * rec.samples[k].Z[ix::phi], k_rev = k;
  }
  const double t_rev = rec.samples[k_rev].t - rec.samples[k_end].t;
  BOOST_TEST_MESSAGE(s.name << ": rear grip in " << what << " up to " << grip_locked << ", after " << what << " up to "
                            << grip_after
                            << " of the dry peak; roll reverses " << t_rev << " s after " << what << " with grip "
                            << grip(k_rev));
  BOOST_TEST(grip_after > 2.0 * grip_locked, s.name);
  BOOST_TEST(t_rev < 0.5, s.name);
  BOOST_TEST(grip(k_rev) > 0.5, s.name);
}

/// A rear-lock highside is thrown to the outside by the rear regaining its grip: the rear locks (kappa_r <= -0.9;
/// the truth has it past its peak there) and carries little lateral force while locked; then check_rear_regrip
/// with the lock as the slide. s, t: the scenario and its plant truth.
inline void check_rear_lock_regrip(const rider::Scenario& s, const Truth& t) {
  const RearLock lock = rear_lock(t.rec, t.e, s.vehicle.rear_wheel.mfmc.pdy1);
  BOOST_TEST_REQUIRE(lock.locked, s.name << ": the rear never locks");
  BOOST_TEST(lock.past_peak, s.name << ": the rear not past its peak while locked");
  check_rear_regrip(s, t, lock, "the lock");
}

/// The throw runs straight to the impact: after the roll's reversal (the largest lean to the lean side after the
/// lock's last sample k_end, as check_rear_regrip finds it) fall_side * phi_dot stays >= -kRollBackRate until the
/// impact: no second reversal (no throw caught near upright, then a second fall: the fifth set's two-stage falls).
/// 0.1 rad/s is the hysteresis derived in danger_fifth_set_highsides_test (a roll back that slow, held over the ~0.8 s
/// throw, undoes at most 4.6 deg of a 50..60 deg throw; the plant's truth is noise-free to 5e-6 rad/s). Returns the
/// lowest fall_side * phi_dot [rad/s] after the reversal. t: a scenario's plant truth; k_end: the lock's last sample.
inline double lowest_fall_rate_after_reversal(const Truth& t, std::size_t k_end) {
  const auto& smp = t.rec.samples;
  const auto before_impact = [&](std::size_t k) { return k < smp.size() && smp[k].t < t.e.t_impact; };
  std::size_t k_rev = k_end;
  for (std::size_t k = k_end + 1; before_impact(k); ++k)
    if (t.e.lean_side * smp[k].Z[ix::phi] > t.e.lean_side * smp[k_rev].Z[ix::phi]) k_rev = k;
  double low = 1e9;
  for (std::size_t k = k_rev + 1; before_impact(k); ++k) low = std::min(low, t.e.fall_side * smp[k].Z[ix::phi_dot]);
  return low;
}
constexpr double kRollBackRate = 0.1;  ///< [rad/s], the hysteresis above

/// The first part of check_rear_lock_highside_thrown_straight, for a part whose throws are not all straight (the
/// eleventh set's two-stage throws): the plant truth a highside caused by the rear, leaning to lean_side at the cause
/// and thrown to the other, the impact inside the run, and no wheel turning backwards before it (kBackwardsSlack).
inline void check_rear_highside_sides_and_wheels(const rider::Scenario& s, const Truth& truth, double lean_side) {
  const runs::RunRecord& rec = truth.rec;
  const danger::EventTruth& e = truth.e;
  const std::string& name = s.name;
  BOOST_TEST_MESSAGE(name << ": plant truth " << danger::to_string(e.label) << ", the cause tyre " << e.saturated_tyre
                          << " at " << e.t_saturation << " s leaning to " << e.lean_side << ", the impact at "
                          << e.t_impact << " s to " << e.fall_side);
  BOOST_TEST((e.label == danger::EventClass::highside && e.saturated_tyre == 1), name);
  BOOST_TEST((e.lean_side == lean_side && e.fall_side == -lean_side), name << ": the sides");
  BOOST_TEST((e.t_impact > 0.0 && e.t_impact < s.duration), name << ": the impact inside the run");
  const SlipExtremes sx = slip_extremes(rec, e.t_impact);
  BOOST_TEST(sx.kr_min >= -1.0 - kBackwardsSlack, name << ": the rear turns backwards, kappa_r " << sx.kr_min);
  BOOST_TEST(sx.kf_min >= -1.0 - kBackwardsSlack, name << ": the front turns backwards, kappa_f " << sx.kf_min);
}

/// A rear-lock highside of a set's part test, thrown straight: the plant truth a highside caused by the rear
/// (saturated_tyre 1), leaning to lean_side (event_truth's sign of phi: +1 right, -1 left) at the cause and thrown
/// to the other, the impact inside the run, no wheel turning backwards before it (kBackwardsSlack), the rear's lock
/// and regrip (check_rear_lock_regrip) and a straight throw (lowest_fall_rate_after_reversal). Returns the lock
/// (rear_lock).
inline RearLock check_rear_lock_highside_thrown_straight(const rider::Scenario& s, const Truth& truth, double lean_side) {
  const runs::RunRecord& rec = truth.rec;
  const std::string& name = s.name;
  check_rear_highside_sides_and_wheels(s, truth, lean_side);
  check_rear_lock_regrip(s, truth);
  const RearLock lock = rear_lock(rec, truth.e, s.vehicle.rear_wheel.mfmc.pdy1);
  const double rate = lowest_fall_rate_after_reversal(truth, lock.k_end);
  BOOST_TEST_MESSAGE(name << ": lock ends at " << rec.samples[lock.k_end].t << " s; lowest roll rate toward the fall "
                          << "side after the reversal " << rate << " rad/s");
  BOOST_TEST(rate >= -kRollBackRate, name << ": the throw is caught (a two-stage fall)");
  return lock;
}

/// A lock that crosses a friction edge: the cause (the rear's first past-peak sample, t.e.t_saturation) and the lock's
/// first sample with the friction under the rear below the midpoint between the friction the lock begins on (mu_from)
/// and the one it ends on (mu_to, the higher: a patch's edge or the road's), and the lock's last sample (the brake's
/// release) exactly on mu_to, past the edge where the smoothstep is complete. name: the run's, for the messages.
inline void check_lock_across_edge(const std::string& name, const Truth& t, const RearLock& lock, double mu_from, double mu_to) {
  const runs::RunRecord& rec = t.rec;
  const int c_mu_r = extra_column(rec, "road_mu_r");
  BOOST_TEST_REQUIRE(c_mu_r >= 0);
  const double mu_mid = 0.5 * (mu_from + mu_to);
  BOOST_TEST(rec.samples[sample_at(rec, t.e.t_saturation)].extras(c_mu_r) < mu_mid, name << ": the cause past the edge");
  BOOST_TEST(rec.samples[lock.k_first].extras(c_mu_r) < mu_mid, name << ": the lock begins past the edge");
  BOOST_TEST(rec.samples[lock.k_end].extras(c_mu_r) == mu_to, name << ": the lock is not released at " << mu_to);
}

}  // namespace moto::test
