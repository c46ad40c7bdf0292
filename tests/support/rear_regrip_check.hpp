// The regrip checks of the danger scenarios' highsides (docs/danger.md, "Event truth"): a rear slide or lock
// followed by the rear regaining its grip and throwing the machine over, asserted with Boost.Test on a scenario's
// plant truth (plant_truth.hpp). Test-only: include it in a Boost.Test module (after <boost/test/unit_test.hpp>);
// plant_truth.hpp itself stays free of Boost.Test. Used by danger_scenarios_test and danger_fifth_set_highsides_test.
#pragma once

#include <boost/test/unit_test.hpp>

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

}  // namespace moto::test
