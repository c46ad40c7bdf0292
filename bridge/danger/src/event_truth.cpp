// Event truth from plant truth (event_truth.hpp, docs/danger.md "Event truth").
#include "moto/danger/event_truth.hpp"

#include <cmath>
#include <stdexcept>

#include "moto/estimator/danger/tyre_peak.hpp"
#include "moto/estimator/tyre.hpp"
#include "moto/reference_sim/road_friction.hpp"
#include "record_column.hpp"

namespace moto::danger {

const char* to_string(EventClass c) {
  switch (c) {
    case EventClass::lowside: return "lowside";
    case EventClass::highside: return "highside";
    case EventClass::fall: return "fall";
    default: return "safe";
  }
}

EventClass parse_event_class(const std::string& name) {
  for (EventClass c : {EventClass::safe, EventClass::lowside, EventClass::highside, EventClass::fall})
    if (name == to_string(c)) return c;
  throw std::invalid_argument("event class '" + name + "'; allowed: safe, lowside, highside, fall");
}

namespace {

int column(const runs::RunRecord& rec, const std::string& name) { return record_column(rec, name, "event truth"); }

double sign(double x) { return x > 0.0 ? 1.0 : (x < 0.0 ? -1.0 : 0.0); }

/// One tyre at one sample: utilisation of the relaxed force against the peak of the law at the
/// road's lambda_mu, and whether the law is at or past its peak along the slip direction.
struct TyreCheck {
  double utilisation = 0.0;
  bool saturated = false;
};
TyreCheck check_tyre(const WheelParams& w0, double mu, double Fz, double kappa, double beta, double gamma, double Fx,
                     double Fy, double step) {
  TyreCheck c;
  if (!(Fz > 1.0)) return c;  // [N] airborne or unloaded: no force to saturate
  const WheelParams w = sim::with_road_friction(w0, mu);
  const MfmcCoeffs& m = w.mfmc;
  const double dfz = (Fz - m.Fz0) / m.Fz0;
  const double Dx = (m.pdx1 + m.pdx2 * dfz) * Fz, Dy = m.pdy1 * Fz;  // peaks of tyre.hpp
  c.utilisation = std::hypot(Fx / Dx, Fy / Dy);                      // friction ellipse
  c.saturated = past_peak(w, Fz, kappa, beta, gamma, step);  // docs/danger.md, "Event truth"
  return c;
}

}  // namespace

EventTruth event_truth(const runs::RunRecord& rec, const VehicleParams& p, const EventTruthOptions& opt) {
  const int c_mu_f = column(rec, "road_mu_f"), c_mu_r = column(rec, "road_mu_r");
  EventTruth e;
  const std::size_t n = rec.samples.size();
  std::size_t k_imp = n;
  for (std::size_t k = 0; k < n; ++k) {
    const runs::Sample& s = rec.samples[k];
    const Eigen::VectorXd& x = s.extras;
    for (int w = 0; w < 2; ++w) {
      const TyreCheck c = check_tyre(w == 0 ? p.front_wheel : p.rear_wheel, x(w == 0 ? c_mu_f : c_mu_r),
                                     x(runs::icontact::F_fz + w), x(runs::icontact::kappa_f + w),
                                     x(runs::icontact::beta_f + w), x(runs::icontact::gamma_f + w),
                                     s.Z[ix::F_fx + w], s.Z[ix::F_fy + w], opt.slip_step);
      (w == 0 ? e.utilisation_f : e.utilisation_r).push_back(c.utilisation);
      (w == 0 ? e.saturated_f : e.saturated_r).push_back(c.saturated);
    }
    if (k_imp == n && std::abs(s.Z[ix::phi]) >= opt.impact_roll) k_imp = k;
  }
  if (k_imp == n && rec.status.status == SimStatus::fall && n > 0) k_imp = n - 1;  // ground touch before 60 deg
  if (k_imp == n) return e;  // safe
  e.t_impact = rec.samples[k_imp].t;
  e.fall_side = static_cast<int>(sign(rec.samples[k_imp].Z[ix::phi]));
  // The first saturation onset within the window before the impact (the cause, not the tyres
  // sliding during the fall itself).
  for (std::size_t k = 0; k < k_imp && e.saturated_tyre < 0; ++k) {
    if (rec.samples[k].t < e.t_impact - opt.saturation_window || std::abs(rec.samples[k].Z[ix::phi]) > opt.max_cause_roll)
      continue;
    for (int w = 0; w < 2 && e.saturated_tyre < 0; ++w)
      if ((w == 0 ? e.saturated_f : e.saturated_r)[k]) {
        e.saturated_tyre = w;
        e.t_saturation = rec.samples[k].t;
        e.lean_side = static_cast<int>(sign(rec.samples[k].Z[ix::phi]));
      }
  }
  if (e.saturated_tyre < 0)
    e.label = EventClass::fall;
  else  // upright at the onset (lean_side 0): the machine falls to the side it goes, a lowside
    e.label = (e.lean_side == 0 || e.lean_side == e.fall_side) ? EventClass::lowside : EventClass::highside;
  return e;
}

}  // namespace moto::danger
