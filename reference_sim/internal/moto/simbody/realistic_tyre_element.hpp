// Tyre contacts of the realistic plant at one state, as RealisticPlant::contacts reports them
// (the force element is private to reference_sim: src/realistic_tyre_element.hpp).
// Compliant toroidal tyre contact: contact point on the crown,
// normal force from radial penetration (no tension), dynamic loads into the MF-MC law of docs/model.md sec. 8.4,
// relaxation as docs/model.md sec. 8.5 (Z states, X order [F_fx, F_rx, F_fy, F_ry]), rolling resistance.
//
// Geometry per wheel (centre C, axle unit k_w, outer radius R, crown radius r_c, ground z = 0):
//   d = unit(z - (z.k_w) k_w)          in the wheel plane, towards the ground
//   Q = C - (R - r_c) d                 centre of the crown circle nearest to the ground
//   P = Q - r_c z                       lowest point of the torus: the contact point; it moves
//                                       sideways by r_c sin(camber) relative to the disc's lowest point
//   pen = -P_z                          radial penetration (= vertical here, the torus normal at P is z)
//   F_z = max(0, k pen + c pen_dot) if pen > 0, else 0
// The slip quantities are those of docs/model.md sec. 8.3 at P (V_c: P as a point of the carrier = lower fork or
// swing arm; Omega = wheel spin relative to the carrier) with the rolling radius
//   R_P = (R - r_c) + r_c cos(camber)   the lever of P about the axle: k_w x (P - C) = -R_P t,
// so Omega R_P - V_cx is minus the forward slip velocity of the wheel's material point at P, where the
// contact force is applied: slip and force at one point (docs/realistic_plant.md, "Tyre contact point").
// R_P = R upright. The rolling resistance is the moment -f_r F_z R_P tanh(Omega R_P / v_s) about k_w
// (docs/model.md sec. 8.6), its reaction on the ground.
#pragma once

#include "Simbody.h"

namespace moto::sim {

/// One tyre at one state, ground axes.
struct RealisticContact {
  SimTK::Vec3 p_OP_O;       ///< [m] contact point on the crown, from O in O
  SimTK::Vec3 k_w_O, t_O, n_O;  ///< [-] axle, forward, left, in O (docs/model.md sec. 8, contact frame)
  double penetration = 0;   ///< [m] -P_z
  double penetration_rate = 0;  ///< [m/s]
  double Fz = 0;            ///< [N] normal load from the penetration (dynamic)
  SimTK::Vec3 V_c_O;        ///< [m/s] P as a point of the carrier, in O
  double V_cx = 0, V_cy = 0, Omega = 0, V_ref = 0;
  double rolling_radius = 0;              ///< [m] R_P, the lever of P about the axle (kappa's radius)
  double kappa = 0, beta = 0, gamma = 0;  ///< docs/model.md sec. 8.3
  double road_factor = 1.0;               ///< [-] road friction lambda_mu under P (road_friction.hpp)
  double Fx_ss = 0, Fy_ss = 0;            ///< [N] docs/model.md sec. 8.4 at F_z
  double Fx = 0, Fy = 0;                  ///< [N] relaxed (Z states)
  double Fx_dot = 0, Fy_dot = 0;          ///< [N/s] docs/model.md sec. 8.5
  double M_roll = 0;                      ///< [N m] rolling-resistance moment on the wheel about k_w
  SimTK::Vec3 F_O;                        ///< [N] applied to the wheel's material point at P, in O
  double spring_energy = 0;               ///< [J] 0.5 k pen^2 (pen > 0)
};

}  // namespace moto::sim
