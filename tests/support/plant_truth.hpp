// A danger scenario's plant truth, as `moto danger` runs it (docs/danger.md, "Event truth"): the
// realistic plant's record with kRealisticSettleTime and event_truth on it; and a truth log's extra
// column by name; the rear's grip and its lock, read from the record. For the plant-truth tests of
// the danger scenarios; no monitor is involved. The regrip checks assert with Boost.Test: include this header after
// <boost/test/unit_test.hpp> in a test module.
#pragma once

#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <string>

#include "moto/danger/event_truth.hpp"
#include "moto/rider/scenario.hpp"
#include "moto/runs/realistic_plant.hpp"

namespace moto::test {

/// The plant's record of a scenario and its event truth.
struct Truth {
  runs::RunRecord rec;  ///< the realistic plant's record (state, inputs, contact extras)
  danger::EventTruth e;  ///< event_truth on rec: label, cause, impact, per-sample saturations
};

/// Runs s on the realistic plant as `moto danger` does. s: a loaded danger scenario.
inline Truth plant_truth(const rider::Scenario& s) {
  runs::RealisticSettings st;
  st.settle_time = runs::kRealisticSettleTime;
  Truth t{runs::RealisticPlant(st).run(s, {}), {}};
  t.e = danger::event_truth(t.rec, s.vehicle);
  return t;
}

/// The index of rec's extra column called name (e.g. road_mu_f, road_mu_r); -1 if absent.
inline int extra_column(const runs::RunRecord& rec, const std::string& name) {
  for (std::size_t i = 0; i < rec.extra_columns.size(); ++i)
    if (rec.extra_columns[i].name == name) return static_cast<int>(i);
  return -1;
}

/// The rear's lateral force over its road's lateral peak at sample k of rec, |F_ry| / (mu pdy1 F_rz)
/// [-]. pdy1: the rear tyre's dry-road lateral peak factor [-]; c_mu: rec's extra column of the
/// rear road's friction scale mu (road_mu_r, from extra_column), or -1 for the dry road (mu = 1).
/// Loaded samples only: -1 where F_rz <= 500 N (a third of the rear's static 1.5 kN), since near a
/// lift-off the force over a vanishing load is no measure of grip.
inline double rear_grip(const runs::RunRecord& rec, std::size_t k, double pdy1, int c_mu = -1) {
  const double Fz = rec.samples[k].extras(runs::icontact::F_rz);
  const double mu = c_mu >= 0 ? rec.samples[k].extras(c_mu) : 1.0;
  return Fz > 500.0 ? std::abs(rec.samples[k].Z[ix::F_ry]) / (mu * pdy1 * Fz) : -1.0;
}

/// The rear wheel's lock before the impact: the samples with kappa_r <= -0.9 and t < e.t_impact.
struct RearLock {
  bool locked = false;     ///< some sample is locked
  bool past_peak = false;  ///< the truth has the rear past its peak (saturated_r) on some locked sample
  std::size_t k_end = 0;   ///< the last locked sample
  double grip_max = 0.0;   ///< [-] the largest rear_grip on a locked sample (0 if none loaded)
};
/// rec, e: a plant record and its event truth; pdy1, c_mu: as rear_grip.
inline RearLock rear_lock(const runs::RunRecord& rec, const danger::EventTruth& e, double pdy1, int c_mu = -1) {
  RearLock l;
  for (std::size_t k = 0; k < rec.samples.size() && rec.samples[k].t < e.t_impact; ++k)
    if (rec.samples[k].extras(runs::icontact::kappa_r) <= -0.9) {
      l.locked = true;
      l.past_peak = l.past_peak || e.saturated_r[k];
      l.grip_max = std::max(l.grip_max, rear_grip(rec, k, pdy1, c_mu));
      l.k_end = k;
    }
  return l;
}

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
