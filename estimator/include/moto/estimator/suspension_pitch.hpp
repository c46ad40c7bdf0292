// Quasi-static suspension pitch of the rear body (docs/observer.md sec. 12.2): the pitch angle a
// sprung machine takes under the longitudinal load transfer of its own state, for the IMU
// measurement model of the Kalman filters (ModelConfig::pitch_compliance, sensors.hpp). The
// Jourdain model's rear body does not pitch; a real (or the realistic plant's) rear frame dives
// under braking and squats under drive, and the IMU on it sees the pitch rate in w_y and gravity
// g sin(theta) in f_x. This file gives that pitch as a function of the state:
//
//   N        = (F_fx + F_rx + F_roll) h_m + F_drag (h_m - h)                        [N m]
//   dF_z     = -N cos(phi) / w       (= -(D h + m a_x h_m) cos(phi) / w, load_transfer.hpp, with
//                                      m a_x = F_fx + F_rx + F_roll + F_drag and D = -F_drag)
//   theta    = c_theta dF_z          (positive nose down, about the rear body's y axis)
//   theta'   = c_theta dF_z',  dF_z' = -(N' cos(phi) - N sin(phi) phi') / w,
//   N'       = (F_fx' + F_rx' + F_roll'(v) v') h_m + F_drag'(v) v' (h_m - h)
//
// F_roll = -sum_w f_r,w F_z,w^s tanh(v / v_s,w) the rolling resistance at the eq. (10) loads (as
// the load transfer's a_x), with the forward speed v of V standing for each contact point's V_cx;
// F_drag = -c_d v |v| at G_r (height h). The transfer is clamped as the model's loads are
// (transferred_loads: neither load below 1 % of its static value), theta' = 0 on a clamp. The
// derivatives F_fx', F_rx', v', phi' are the state derivative X_dot = h(X, u) the output map gets:
// the relaxed force states' own rates (eq. (9) as corrected), so theta' is exact for this theta(X).
#pragma once

#include "moto/estimator/model_config.hpp"
#include "moto/estimator/state.hpp"
#include "moto/estimator/vehicle_params.hpp"

namespace moto {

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

}  // namespace moto
