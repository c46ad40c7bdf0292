// The constant half of the Model/Data split (Pinocchio's `(const Model&, Data&, ...)`): everything
// the evaluation of eq. (5) needs that depends only on VehicleParams and ModelConfig, derived once.
// docs/model.md sec. 15 describes the pipeline that reads it.
#pragma once

#include <array>

#include <Eigen/Core>

#include "moto/estimator/kinematics.hpp"
#include "moto/estimator/model_config.hpp"
#include "moto/estimator/vehicle_params.hpp"

namespace moto {

/// Static vertical tyre loads, eq. (10) with l_m computed from the four bodies (docs/model.md sec. 7).
struct StaticLoads {
  double m = 0.0;     ///< [kg] total mass
  double l_m = 0.0;   ///< [m] x of the machine's CoM in V at upright
  double h_m = 0.0;   ///< [m] height of the machine's CoM at upright
  double F_fz = 0.0;  ///< [N] front static load
  double F_rz = 0.0;  ///< [N] rear static load
};
StaticLoads static_loads(const VehicleParams& p);

/// Tyre order in arrays: front then rear (as F_fx before F_rx in X).
enum TyreIndex : int { kFront = 0, kRear = 1 };

/// Table 0 offsets, each a constant vector in the frame it is fixed in (docs/model.md sec. 3).
struct ModelGeometry {
  Eigen::Matrix3d R_VH0 = Eigen::Matrix3d::Identity();  ///< [-] R2(eps): steering-head axes in rear-body axes
  double a = 0.0;          ///< [m] head point H = p_OV + R_OH (a, 0, 0)
  double h = 0.0;          ///< [m] G_r = p_OK + R_Or (0, 0, h - z_K)
  double x_Cr = 0.0;       ///< [m] rear wheel centre = p_OK + R_Or (x_Cr, 0, z_Cr - z_K): x_Cr = -l_r
  double z_Cr = 0.0;       ///< [m] z_Cr = R_r
  /// [m] height of the rear body's roll line (the rear crown-centre line) above the ground:
  /// z_K = r_c,r, the rear crown radius; K = p_OV + z_K z_O, and every rear-body point r (in V at
  /// upright) is at p_OK + R_Or (r - z_K e_z) (docs/model.md sec. 3). 0: the thin disc, K = V.
  double z_K = 0.0;
  double e = 0.0, f = 0.0;  ///< [m] G_f = H + R_Of (e, 0, f)
  double c = 0.0, s = 0.0;  ///< [m] front wheel centre = H + R_Of (c, 0, -s)
};

/// One tyre: its wheel data (radius, relaxation lengths, tyre law) and the static load of eq. (10).
struct TyreConstants {
  WheelParams wheel;  ///< radius [m], sigma_x, sigma_y [m], MF-MC and linear coefficients
  double Fz = 0.0;    ///< [N] static vertical load, eq. (10)
  int wheel_body = 0;    ///< BodyIndex of the wheel
  int carrier_body = 0;  ///< BodyIndex of the body that carries the axle (front assembly or rear body)
  int spin = 0;          ///< iq index of the wheel's spin rate
};

/// Everything constant of one model run.
struct Model {
  ModelConfig cfg;                                  ///< switches (formulation, profile, contact, tyre law)
  ModelGeometry geometry;                           ///< Table 0
  std::array<double, kNumBodies> mass{};            ///< [kg] body table, BodyIndex order
  std::array<Eigen::Matrix3d, kNumBodies> I_Bcm_B;  ///< [kg m^2] central inertias in body axes
  std::array<TyreConstants, 2> tyre;                ///< TyreIndex order
  StaticLoads loads;                                ///< eq. (10)
  double g = 0.0;                                   ///< [m/s^2] gravity along -z_O
  double K_delta = 0.0;                             ///< [N m s/rad] steering damper
  double drag_coefficient = 0.0;                    ///< [kg/m] 0.5 rho C_d A_v: drag = -this v|v|
  double l_r = 0.0;                                 ///< [m] rear contact point to V (load transfer, load_transfer.hpp)
  double wheelbase = 0.0;                           ///< [m] l_f + l_r (load transfer)

  /// Derive the constants from the vehicle data and the configuration (one pose evaluation).
  Model(const VehicleParams& p, const ModelConfig& cfg);
};

}  // namespace moto
