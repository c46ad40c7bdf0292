// Data of the `realistic` plant beyond the paper's Table 1: suspension, tyre carcass, rolling
// resistance, aerodynamic lift and centre of pressure, ground-touch points. Read from a separate
// file (data/vehicles/gsxr1000_realistic.toml, format in docs/realistic_plant.md) by
// moto/io/realistic_params_loader.hpp (moto::estimator_io), so that this library reads no file
// format. SI units; angles in radians once loaded.
//
// Frames: positions are in the rear-body frame Gr of docs/realistic_plant.md (x forward, y left,
// z up at the nominal attitude, origin Gro on the ground below G_r; docs/notation.md sec. 7), or in
// the steering frame (R2(eps), origin at
// the steering-axis point) for the lower fork.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "moto/estimator/vehicle_params.hpp"

namespace moto::sim {

/// Telescopic fork: slider along the steering axis carrying the unsprung lower fork (and the front
/// wheel). The spring acts along the axis; travel x is compression from full extension (top-out).
struct ForkParams {
  double stiffness = 0.0;   ///< [N/m] both legs together, along the steering axis
  double preload = 0.0;     ///< [N] spring force at full extension (x = 0)
  double damping = 0.0;     ///< [N s/m] both legs, along the axis (linear)
  double travel = 0.0;      ///< [m] usable stroke; stops at x = 0 and x = travel
  double stop_stiffness = 0.0;  ///< [N/m] of the top-out and bottoming stops beyond the stroke
  RigidBodyParams lower;    ///< unsprung lower fork (sliders, caliper, axle); taken out of the front assembly
  Eigen::Vector3d p_GfLcm_Gf = Eigen::Vector3d::Zero();  ///< [m] its CoM relative to the front axle, steering frame
};

/// Rear swing arm: Pin on the rear body, rear wheel axle at its end. The spring is given at the
/// wheel: force F = preload + stiffness w at wheel travel w = length (alpha - alpha_topout), acting
/// as a torque F * length about the pivot (a linear rate at the wheel, linkage not modelled).
struct SwingArmParams {
  double length = 0.0;          ///< [m] pivot to rear axle
  double static_angle = 0.0;    ///< [rad] arm below horizontal at the nominal (Table 0) wheel position
  double stiffness = 0.0;       ///< [N/m] equivalent rate at the wheel
  double preload = 0.0;         ///< [N] equivalent force at the wheel at full extension
  double damping = 0.0;         ///< [N s/m] equivalent at the wheel
  double travel = 0.0;          ///< [m] wheel travel between the stops
  double stop_stiffness = 0.0;  ///< [N/m] at the wheel, beyond the stroke
  RigidBodyParams arm;          ///< swing arm body; taken out of the rear body
  double com_fraction = 0.5;    ///< [-] CoM position along the arm from the pivot (0..1)
};

/// Toroidal tyre carcass: crown (cross-section) radius, radial stiffness and damping, rolling resistance.
struct TyreCarcassParams {
  double crown_radius = 0.0;     ///< [m] r_c; the carcass centre circle has radius R - r_c
  double radial_stiffness = 0.0; ///< [N/m]
  double radial_damping = 0.0;   ///< [N s/m]
  double rolling_resistance = 0.0;  ///< [-] f_r: moment -f_r F_z R_P tanh(Omega R_P / v_s) on the wheel about its axle (docs/model.md sec. 8.6)
};

/// A point of the rear body that ends the run ("fall") when it reaches the ground.
struct GroundTouchPoint {
  std::string name;
  Eigen::Vector3d p_GroP_Gr = Eigen::Vector3d::Zero();  ///< [m] rear-body frame
};

struct RealisticParams {
  VehicleParams vehicle;       ///< Table 1 data set (loaded by moto::io::load_vehicle)
  std::string source_file;     ///< the realistic data file
  ForkParams fork;
  SwingArmParams swing_arm;
  TyreCarcassParams front_tyre, rear_tyre;
  double C_L = 0.0;            ///< [-] lift coefficient on the frontal area A_v (+ = up)
  Eigen::Vector3d p_GroCp_Gr = Eigen::Vector3d::Zero();  ///< [m] centre of pressure (drag and lift)
  double rolling_sign_speed = 0.1;  ///< [m/s] rim-speed (Omega R_P) scale of the rolling resistance's smooth sign
  double fall_roll = 60.0 * 3.14159265358979323846 / 180.0;  ///< [rad] |phi| beyond this is a fall
  std::vector<GroundTouchPoint> touch_points;
};

}  // namespace moto::sim
