// Quasi-static suspension pitch of the rear body (docs/observer.md sec. 12.2): the pitch angle a
// sprung machine takes under the longitudinal load transfer of its own state, for the IMU
// measurement model of the Kalman filters (ModelConfig::pitch_compliance, sensors.hpp). The
// Jourdain model's rear body does not pitch; a real (or the realistic plant's) rear frame dives
// under braking and squats under drive, and the IMU on it sees the pitch rate in w_y and gravity
// g sin(theta) in f_x. This file gives that pitch as a function of the state:
//
//   m a_x    = F_fx + F_rx + F_drag,   M_y = -sum_w f_r,w F_z,w^s R_w tanh(Omega_w R_w / v_s,w)
//   dF_z     = F_fz(a_x, cos(phi), D, M_y) - F_fz^s    (quasi_static_front_load, load_transfer.hpp:
//              = -(D h + m a_x h_m - M_y) cos(phi) / w, i.e. -N cos(phi) / w with the moment about the
//              rear contact point N = (F_fx + F_rx) h_m + F_drag (h_m - h) - M_y, D = -F_drag)
//   theta    = c_theta dF_z          (positive nose down, about the rear body's y axis)
//   theta'   = c_theta dF_z',  dF_z' = -(N' cos(phi) - N sin(phi) phi') / w,
//   N'       = (F_fx' + F_rx') h_m + F_drag'(v) v' (h_m - h) - M_y'(Omega) Omega'
//
// This is the Jourdain model's own transfer with ModelConfig::load_transfer (compute_tyre_forces,
// docs/observer.md sec. 12.1), evaluated by the same functions (transferred_loads, its clamp: neither
// load below 1 % of its static value, theta' = 0 on a clamp; static_rolling_couple: the
// rolling-resistance moments about the axles at the eq. (10) loads, Omega = thf_dot, thr_dot).
// F_drag = -c_d v |v| at G_r (height h), v the forward speed of V. The
// derivatives F_fx', F_rx', v', phi' are the state derivative X_dot = h(X, u) the output map gets:
// the relaxed force states' own rates (eq. (9) as corrected), so theta' is exact for this theta(X).
#pragma once

#include "moto/estimator/model_config.hpp"
#include "moto/estimator/state.hpp"
#include "moto/estimator/vehicle_params.hpp"

namespace moto {

struct StaticLoads;  // dynamics/model.hpp

template <class T> struct SuspensionPitch {
  T dF_z;       ///< [N] front load gained by the transfer (rear loses as much)
  T theta;      ///< [rad] pitch, positive nose down (rear-body y axis, left)
  T theta_dot;  ///< [rad/s] its rate along X_dot
};

/// Pitch of the header at X with the state derivative X_dot (both 14 [state units], eq. (3e)
/// order), c_theta = cfg.pitch_compliance [rad/N]; cfg.formulation says what v_x, v_y are.
template <class T>
SuspensionPitch<T> suspension_pitch(const VehicleParams& p, const ModelConfig& cfg, const StateT<T>& X,
                                    const StateT<T>& X_dot);
/// The same with the eq. (10) loads s given: s must be static_loads(p) (a Model's `loads`, computed
/// once for its p), and then the result is the one above bit for bit, without recomputing them.
template <class T>
SuspensionPitch<T> suspension_pitch(const VehicleParams& p, const StaticLoads& s, const ModelConfig& cfg,
                                    const StateT<T>& X, const StateT<T>& X_dot);

}  // namespace moto
