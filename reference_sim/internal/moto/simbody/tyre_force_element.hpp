// Tyre contacts of the matched Simbody plant at one state (docs/model.md sec. 8, profile `corrected`, contact
// `exact`) as Plant::contacts reports them, the eq. (10) loads measured on the Simbody model and
// the mobilized bodies of the plant. The force element computing them from the Simbody body states
// alone (never from the Jourdain kinematics, so the cross-check of docs/reference_sim.md compares two
// derivations) is private to reference_sim (src/tyre_force_element.hpp).
#pragma once

#include "Simbody.h"

namespace moto::sim {

/// Eq. (10) loads measured on the Simbody model at upright (docs/model.md sec. 7).
struct PlantStaticLoads {
  double m = 0.0;     ///< [kg] total mass (Simbody calcSystemMass)
  double l_m = 0.0;   ///< [m] x in V of the machine's CoM at phi = delta = 0
  double h_m = 0.0;   ///< [m] height of that CoM
  double F_fz = 0.0;  ///< [N] m g (l_r + l_m)/(l_r + l_f)
  double F_rz = 0.0;  ///< [N] m g (l_f - l_m)/(l_r + l_f)
};

/// Contact kinematics and forces of one tyre at one state, ground axes (docs/model.md sec. 8.1-8.5).
struct ContactSample {
  SimTK::Vec3 p_OP_O;     ///< [m] contact point P = C - R d (thin disc) or C - (R - r_c) d - r_c z (crown radius
                          ///< r_c > 0), from O in O (docs/model.md sec. 8.1)
  double R_P = 0;         ///< [m] lever of P about the axle, the slip's rolling radius: R, or (R - r_c) + r_c cos(gamma)
  SimTK::Vec3 k_w_O;      ///< [-] wheel axle unit vector, in O (points left when upright)
  SimTK::Vec3 t_O, n_O;   ///< [-] contact frame in O: t = unit(k_w x z) forward, n = z x t left (docs/model.md sec. 8)
  SimTK::Vec3 V_c_O;      ///< [m/s] velocity of P as a point fixed in the wheel's carrier, in O (docs/model.md sec. 8)
  double V_cx = 0, V_cy = 0;  ///< [m/s] V_c.t, V_c.n
  double Omega = 0;       ///< [rad/s] wheel spin relative to its carrier
  double V_ref = 0;       ///< [m/s] max(|V_cx|, v_min)
  double kappa = 0;       ///< [-] (Omega R_P - V_cx)/V_ref
  double beta = 0;        ///< [rad] -V_cy/V_ref
  double gamma = 0;       ///< [rad] -asin(k_w.z)
  double Fz = 0;          ///< [N] static vertical load, eq. (10)
  double Fx_ss = 0, Fy_ss = 0;    ///< [N] steady-state forces (docs/model.md sec. 8.4)
  double Fx = 0, Fy = 0;          ///< [N] relaxed forces (Z states)
  double Fx_dot = 0, Fy_dot = 0;  ///< [N/s] (V_ref/sigma)(F_ss - F) (docs/model.md sec. 8.5)
  SimTK::Vec3 F_O;        ///< [N] Fx t + Fy n + Fz z, applied to the wheel at P, in O
  double M_roll = 0;      ///< [N m] rolling-resistance moment on the wheel about k_w, reaction on the ground:
                          ///< -f_r Fz R tanh(Omega R / v_s) (docs/model.md sec. 8.6, rolling resistance)
};

/// Mobilized-body indices the force elements act on.
struct PlantBodies {
  SimTK::MobilizedBodyIndex carriage;        ///< frame V (massless, Planar on Ground)
  SimTK::MobilizedBodyIndex rear_body;       ///< G_r (Pin roll on V)
  SimTK::MobilizedBodyIndex rear_wheel;      ///< R_r (Pin about rear axle)
  SimTK::MobilizedBodyIndex front_assembly;  ///< G_f (Pin about the steering axis)
  SimTK::MobilizedBodyIndex front_wheel;     ///< R_f (Pin about front axle)
};

}  // namespace moto::sim
