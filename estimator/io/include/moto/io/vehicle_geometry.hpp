// Vehicle geometry for authors of vehicle files: the Table 0 offsets derived from what a vehicle
// engineer measures (the `[geometry_from]` table, docs/vehicle_file.md sec. "Deriving [geometry]"),
// the inverse (measured quantities of a loaded vehicle), and the loader's geometry consistency
// checks (docs/vehicle_file.md sec. "Geometry consistency checks").
// Frames (docs/notation.md sec. 2): V on the ground below G_r, x_V forward, z up; all quantities
// at upright (phi = 0), steering straight (delta = 0), on level ground, wheels as thin discs.
#pragma once

#include <string>
#include <vector>

#include "moto/estimator/vehicle_params.hpp"

namespace moto::io {

/// What is measured on the machine at upright, steering straight (lengths [m], angle [rad]).
struct MeasuredGeometry {
  double wheelbase = 0.0;         ///< [m] rear contact P_r to front contact P_f (horizontal)
  double trail = 0.0;             ///< [m] P_f to the steering axis' ground point, > 0 when that point is ahead
  double eps = 0.0;               ///< [rad] rake (caster) angle: the steering axis leans back by eps
  double rear_com_x = 0.0;        ///< [m] G_r ahead of P_r (horizontal)
  double rear_com_height = 0.0;   ///< [m] G_r above the ground
  double front_com_x = 0.0;       ///< [m] G_f ahead of P_r (horizontal)
  double front_com_height = 0.0;  ///< [m] G_f above the ground
};

/// Trail from the fork offset d [m] (perpendicular distance of the front wheel centre ahead of the
/// steering axis): t = (R_f sin eps - d) / cos eps (docs/vehicle_file.md eq. (G2)).
/// R_f [m] front wheel radius, eps [rad] rake.
double trail_from_fork_offset(double fork_offset, double R_f, double eps);

/// Table 0 offsets of `m` (docs/vehicle_file.md eqs. (G1)-(G5)): writes l_f, l_r, h, a, c, s, e, f,
/// eps of `p`; R_f [m] is the front wheel radius. Exact inverse of measured_geometry() for a
/// self-consistent vehicle (front wheel centre at (l_f, 0, R_f)).
void derive_table0(const MeasuredGeometry& m, double R_f, VehicleParams& p);

/// The measured quantities of a loaded vehicle, from Table 0 (docs/model.md sec. 3): wheelbase and
/// trail between the contact points below the wheel centres, CoM positions from body_poses.
MeasuredGeometry measured_geometry(const VehicleParams& p);

/// Bounds of the consistency checks [m]; their reasons are in docs/vehicle_file.md.
constexpr double kGeometryWarnTol = 1e-3;     ///< beyond the rounding of data given to 0.1 mm and 0.1 deg
constexpr double kGeometryRefuseTol = 10e-3;  ///< beyond a tyre's static deflection (~9 mm)
constexpr double kMinTrail = -0.05;           ///< trail below this is refused; below 0 warned

/// Geometry consistency of a loaded vehicle: throws moto::InputError (file `file`, the key, both
/// numbers and the bound) for what is physically impossible; returns one line per warning.
/// trail_key names the trail in messages ("geometry.a", or "geometry_from.trail" when derived).
std::vector<std::string> check_geometry(const VehicleParams& p, const std::string& file,
                                        const std::string& trail_key = "geometry.a");

}  // namespace moto::io
