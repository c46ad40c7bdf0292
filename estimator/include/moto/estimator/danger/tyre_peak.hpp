// The peak test of a tyre's steady-state force (docs/danger.md, "Event truth" and "Indicators"):
// whether the MF-MC combined-slip law (docs/model.md sec. 8.4) at an operating point is at or past
// its peak, i.e. more slip gives no more force. Shared by the event truth (plant truth, road
// friction applied to the wheel data) and the monitor (estimated slips, the nominal road).
#pragma once

#include "moto/estimator/tyre.hpp"
#include "moto/estimator/vehicle_params.hpp"

namespace moto::danger {

/// True when |F_ss| (friction-ellipse norm against the law's peaks D_x, D_y at Fz) does not grow
/// when each slip grows by `step` [-, rad] in the direction of its force component (kappa along
/// F_x, beta along F_y), camber fixed; never below a fifth of the peak (no MF-MC curve is flat
/// there). w: the wheel's data (its mfmc coefficients, road friction already applied); Fz [N]
/// normal load (<= 1 N: false, nothing to saturate); kappa [-], beta [rad], gamma [rad] the slips.
bool past_peak(const WheelParams& w, double Fz, double kappa, double beta, double gamma, double step);

/// As above with the law's force at the operating point already evaluated (F_ss: the MF-MC
/// combined-slip force at Fz, kappa, beta, gamma): one law evaluation instead of two.
bool past_peak(const WheelParams& w, double Fz, const TyreForce<double>& F_ss, double kappa, double beta,
               double gamma, double step);

}  // namespace moto::danger
