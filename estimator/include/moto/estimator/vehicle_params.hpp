// Vehicle model parameters: constant data, loaded and validated once (see moto/io/vehicle_loader.hpp),
// then passed by const reference to every algorithm. SI units throughout; angles in radians.
// Symbols follow the paper's Table 1 (docs/model.md sec. 16); docs/notation.md explains the frame names.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

namespace moto {

/// One rigid body of the four (paper sec. 2): mass and central inertia tensor.
struct RigidBodyParams {
  double mass = 0.0;                             ///< [kg]
  Eigen::Matrix3d I_Bcm_B = Eigen::Matrix3d::Zero();  ///< [kg m^2] inertia about own CoM, body axes (tensor elements)
};

/// MF-MC (motorcycle Magic Formula) coefficients, docs/model.md sec. 8.4 (Evangelou 2004). Dimensionless unless noted.
struct MfmcCoeffs {
  double Fz0 = 0.0;  ///< [N] nominal load
  double pcx1 = 0, pdx1 = 0, pdx2 = 0, pex1 = 0, pex2 = 0, pex3 = 0, pex4 = 0;
  double pkx1 = 0, pkx2 = 0, pkx3 = 0;
  double rbx1 = 0, rbx2 = 0, rcx1 = 0;
  double pcy1 = 0, pdy1 = 0, pey1 = 0, pey2 = 0, pey4 = 0;
  double pky1 = 0, pky2 = 0, pky3 = 0, pky4 = 0, pky5 = 0;
  double pcy2 = 0, pky6 = 0, pky7 = 0, pey5 = 0;
  double rby1 = 0, rby2 = 0, rby3 = 0, rcy1 = 0;
};

/// Linear tyre law, docs/model.md sec. 8.4 `linear`: coefficients per unit load.
struct LinearTyreCoeffs {
  double C_kappa = 0.0;  ///< [1/1]   Fx = C_kappa kappa Fz
  double C_beta = 0.0;   ///< [1/rad] Fy = (C_beta beta + C_gamma gamma) Fz
  double C_gamma = 0.0;  ///< [1/rad]
};

/// One wheel with its tyre.
struct WheelParams {
  RigidBodyParams body;      ///< wheel as a rigid body (spin axis = body y)
  double radius = 0.0;       ///< [m] R_f or R_r (Table 1): the wheel centre's height above the ground upright
  /// [m] r_c, crown radius of a toroidal tyre (docs/model.md sec. 3, 8.1), 0 <= r_c < radius; 0: the
  /// paper's thin disc. The tread is the circle of radius r_c about the crown-centre circle of radius
  /// radius - r_c in the wheel plane.
  double crown_radius = 0.0;
  double sigma_x = 0.0;      ///< [m] longitudinal relaxation length (Table 1)
  double sigma_y = 0.0;      ///< [m] lateral relaxation length (Table 1)
  double rolling_resistance = 0.0;   ///< [-] f_r: moment -f_r F_z R tanh(Omega R / v_s) on the wheel about its axle (docs/model.md sec. 8.6)
  double rolling_sign_speed = 0.1;   ///< [m/s] v_s, rim-speed (Omega R) scale of that smooth sign (the realistic plant's value)
  MfmcCoeffs mfmc;           ///< docs/model.md sec. 8.4
  LinearTyreCoeffs linear;   ///< docs/model.md sec. 8.4 `linear`
};

struct VehicleParams {
  std::string name;         ///< human-readable name
  std::string source_file;  ///< file it was loaded from (empty if built in code)
  /// Realistic-plant companion file ([realistic] file, resolved against the vehicle file's
  /// directory; docs/vehicle_file.md); empty when the vehicle file names none.
  std::string realistic_file;
  /// Geometry consistency warnings of the loader, one line each (also printed on stderr).
  std::vector<std::string> load_warnings;

  // Geometry, Table 1 / Table 0 [m]; offsets s, c, e, f may have either sign.
  double l_f = 0.0;  ///< [m] front wheel centre ahead of V
  double l_r = 0.0;  ///< [m] rear wheel centre behind V
  double h = 0.0;    ///< [m] height of G_r above V
  double a = 0.0;    ///< [m] steering-axis point distance from V along the raked x-axis
  double c = 0.0;    ///< [m] front wheel centre offset along the raked x-axis (Table 0)
  double s = 0.0;    ///< [m] front wheel centre offset along the steering axis, downwards
  double e = 0.0;    ///< [m] G_f offset along the raked x-axis
  double f = 0.0;    ///< [m] G_f offset along the steering axis
  double eps = 0.0;  ///< [rad] rake angle epsilon

  RigidBodyParams rear_body;       ///< G_r: frame, engine, rider
  RigidBodyParams front_assembly;  ///< G_f: steering assembly
  WheelParams front_wheel;         ///< R_f
  WheelParams rear_wheel;          ///< R_r

  double C_d = 0.0;      ///< [-] drag coefficient
  double A_v = 0.0;      ///< [m^2] frontal area
  double rho_air = 0.0;  ///< [kg/m^3] air density
  double K_delta = 0.0;  ///< [N m s/rad] steering damper
  double g = 9.81;       ///< [m/s^2] gravity, along -z of O (docs/model.md sec. 1)

  /// Total mass [kg].
  double total_mass() const {
    return rear_body.mass + front_assembly.mass + front_wheel.body.mass + rear_wheel.body.mass;
  }
  /// True when all four inertia tensors satisfy the rigid-body triangle inequalities (docs/model.md sec. 16, docs/simbody.md).
  bool has_rigid_body_inertias() const;
};

/// True when I (tensor elements, about the CoM) is a physically realisable rigid-body inertia:
/// symmetric, principal moments >= 0 and satisfying the triangle inequalities (docs/simbody.md).
bool is_rigid_body_inertia(const Eigen::Matrix3d& I, double rel_tol = 1e-12);

/// The rider is part of the rear body G_r (paper sec. 2). A rider-mass change (paper sec. 5:
/// +-30 %) is modelled as a point mass delta_mass [kg] added (or removed) at rider_height [m]
/// directly above G_r: the rear body's mass, CoM height h and central inertia (parallel-axis
/// theorem) change; V stays below G_r, so l_f, l_r and the steering geometry are unchanged.
/// The rider CoM is assumed above G_r, not ahead or behind it (documented limitation).
/// Throws std::invalid_argument if the rear body mass would become non-positive.
VehicleParams with_rider_mass_change(const VehicleParams& p, double delta_mass, double rider_height);

}  // namespace moto
