// The peak test of a tyre (tyre_peak.hpp, docs/danger.md "Event truth").
#include "moto/estimator/danger/tyre_peak.hpp"

#include <cmath>

#include "moto/estimator/tyre.hpp"

namespace moto::danger {

namespace {
double sign(double x) { return x > 0.0 ? 1.0 : (x < 0.0 ? -1.0 : 0.0); }
}  // namespace

bool past_peak(const WheelParams& w, double Fz, double kappa, double beta, double gamma, double step) {
  if (!(Fz > 1.0)) return false;  // [N] airborne or unloaded: no force to saturate
  return past_peak(w, Fz, steady_state_force<double>(w, TyreLaw::mfmc, true, Fz, kappa, beta, gamma), kappa, beta,
                   gamma, step);
}

bool past_peak(const WheelParams& w, double Fz, const TyreForce<double>& a, double kappa, double beta, double gamma,
               double step) {
  if (!(Fz > 1.0)) return false;  // [N] airborne or unloaded: no force to saturate
  const MfmcCoeffs& m = w.mfmc;
  const double dfz = (Fz - m.Fz0) / m.Fz0;
  const double Dx = (m.pdx1 + m.pdx2 * dfz) * Fz, Dy = m.pdy1 * Fz;  // [N] peaks of tyre.hpp
  // Positive slips push to +t, +n: moving each slip along its force component grows a tyre below
  // its peak; a camber-loaded tyre whose slip angle opposes its camber thrust gains force this way.
  const TyreForce<double> b = steady_state_force<double>(w, TyreLaw::mfmc, true, Fz, kappa + step * sign(a.Fx),
                                                         beta + step * sign(a.Fy), gamma);
  const double na = std::hypot(a.Fx / Dx, a.Fy / Dy);
  return na > 0.2 && std::hypot(b.Fx / Dx, b.Fy / Dy) <= na;
}

}  // namespace moto::danger
