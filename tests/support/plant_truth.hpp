// A danger scenario's plant truth, as `moto danger` runs it (docs/danger.md, "Event truth"): the
// realistic plant's record on runs::danger_truth_settings and event_truth on it; and a truth log's extra
// column by name; the rear's grip and its lock, read from the record. For the plant-truth tests of
// the danger scenarios; no monitor is involved.
#pragma once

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
  Truth t{runs::RealisticPlant(runs::danger_truth_settings()).run(s, {}), {}};
  t.e = danger::event_truth(t.rec, s.vehicle);
  return t;
}

/// The first sample of rec at or after t [s] (the samples are in time order; the last one if none is).
inline std::size_t sample_at(const runs::RunRecord& rec, double t) {
  std::size_t k = 0;
  while (k + 1 < rec.samples.size() && rec.samples[k].t < t - 1e-9) ++k;
  return k;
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

/// Slack below kappa = -1 of the no-wheel-turns-backwards checks [-]: -1 is a stopped wheel, the most a
/// brake can do; the slack covers a locked wheel's -0.9993..-1.0000 in the plant, while a wheel driven
/// backwards passes -1 at about 12 /s, below -1.001 within one 5 ms sample (danger_fourth_set_dangerous_test).
constexpr double kBackwardsSlack = 1e-3;

/// The wheels' longitudinal slips before t_end [s] (a run's impact; the samples with t < t_end):
/// the extremes and whether the front locks (kappa_f <= -0.9, rear_lock's threshold for the rear).
struct SlipExtremes {
  double kf_min = 0.0, kf_max = 0.0, kr_min = 0.0, kr_max = 0.0;  ///< [-] (0 when no sample counts)
  bool front_locked = false;
};
inline SlipExtremes slip_extremes(const runs::RunRecord& rec, double t_end) {
  SlipExtremes x;
  for (std::size_t k = 0; k < rec.samples.size() && rec.samples[k].t < t_end; ++k) {
    const double kf = rec.samples[k].extras(runs::icontact::kappa_f), kr = rec.samples[k].extras(runs::icontact::kappa_r);
    x.kf_min = std::min(x.kf_min, kf), x.kf_max = std::max(x.kf_max, kf);
    x.kr_min = std::min(x.kr_min, kr), x.kr_max = std::max(x.kr_max, kr);
    x.front_locked = x.front_locked || kf <= -0.9;
  }
  return x;
}

/// The rear wheel's lock before the impact: the samples with kappa_r <= -0.9 and t < e.t_impact (on a
/// safe run, t_impact < 0, every sample of the record).
struct RearLock {
  bool locked = false;     ///< some sample is locked
  bool past_peak = false;  ///< the truth has the rear past its peak (saturated_r) on some locked sample
  std::size_t k_first = 0; ///< the first locked sample
  std::size_t k_end = 0;   ///< the last locked sample
  double grip_max = 0.0;   ///< [-] the largest rear_grip on a locked sample (0 if none loaded)
};
/// rec, e: a plant record and its event truth; pdy1, c_mu: as rear_grip.
inline RearLock rear_lock(const runs::RunRecord& rec, const danger::EventTruth& e, double pdy1, int c_mu = -1) {
  RearLock l;
  for (std::size_t k = 0; k < rec.samples.size() && (e.t_impact < 0.0 || rec.samples[k].t < e.t_impact); ++k)
    if (rec.samples[k].extras(runs::icontact::kappa_r) <= -0.9) {
      if (!l.locked) l.k_first = k;
      l.locked = true;
      l.past_peak = l.past_peak || e.saturated_r[k];
      l.grip_max = std::max(l.grip_max, rear_grip(rec, k, pdy1, c_mu));
      l.k_end = k;
    }
  return l;
}

}  // namespace moto::test
