// Measured geometry <-> Table 0 offsets and the geometry consistency checks (vehicle_geometry.hpp;
// equations (G1)-(G5) and the bounds are derived in docs/vehicle_file.md).
#include "moto/io/vehicle_geometry.hpp"

#include <cmath>

#include "moto/estimator/kinematics.hpp"
#include "moto/io/input_error.hpp"
#include "moto/io/number_format.hpp"

namespace moto::io {

namespace {
std::string fmt(double x) { return format_short(x, 6); }  // a value quoted in a message [m]

/// "found X m, expected Y m (difference D m; refused beyond R m, warned beyond W m)".
std::string compare(const std::string& what, double found, const std::string& other, double expected) {
  return what + " " + fmt(found) + " m but " + other + " " + fmt(expected) + " m (difference " +
         fmt(found - expected) + " m; refused beyond " + fmt(kGeometryRefuseTol) + " m, warned beyond " +
         fmt(kGeometryWarnTol) + " m, docs/vehicle_file.md)";
}

/// One two-tier check of two numbers that describe the same length: refuse or warn.
void check_same(double found, double expected, const std::string& file, const std::string& key, const std::string& msg,
                std::vector<std::string>& warnings) {
  const double d = std::abs(found - expected);
  if (d > kGeometryRefuseTol) throw InputError(file, key, msg);
  if (d > kGeometryWarnTol) warnings.push_back("warning: " + file + ": " + key + ": " + msg);
}
}  // namespace

double trail_from_fork_offset(double fork_offset, double R_f, double eps) {
  return (R_f * std::sin(eps) - fork_offset) / std::cos(eps);  // eq. (G2)
}

void derive_table0(const MeasuredGeometry& m, double R_f, VehicleParams& p) {
  const double ce = std::cos(m.eps), se = std::sin(m.eps);
  // eq. (G1): V below G_r, the rear contact below the rear wheel centre.
  p.l_r = m.rear_com_x;
  p.l_f = m.wheelbase - m.rear_com_x;
  p.h = m.rear_com_height;
  p.eps = m.eps;
  // eq. (G3): the steering axis meets the ground at (l_f + t, 0, 0); its point a i' (i' = R2 x =
  // (cos eps, 0, sin eps), k = R2 z = (-sin eps, 0, cos eps), i' . k = 0) has a = (l_f + t) cos eps.
  p.a = (p.l_f + m.trail) * ce;
  // eq. (G4): front wheel centre p_VCf_V = (l_f, 0, R_f) = (a + c) i' - s k.
  p.c = R_f * se - m.trail * ce;
  p.s = p.l_f * se - R_f * ce;
  // eq. (G5): p_VGf_V = (x_f - l_r, 0, z_f) = (a + e) i' + f k.
  const double x_Gf = m.front_com_x - m.rear_com_x, z_Gf = m.front_com_height;
  p.e = x_Gf * ce + z_Gf * se - p.a;
  p.f = -x_Gf * se + z_Gf * ce;
}

MeasuredGeometry measured_geometry(const VehicleParams& p) {
  const UprightGeometry g = upright_geometry(p);
  // G_f at upright, delta = 0: R2 ([a, 0, 0] + [e, 0, f]) (docs/model.md sec. 3).
  const double ce = std::cos(p.eps), se = std::sin(p.eps);
  MeasuredGeometry m;
  m.wheelbase = g.wheelbase;
  m.trail = g.trail;
  m.eps = p.eps;
  m.rear_com_x = p.l_r;
  m.rear_com_height = p.h;
  m.front_com_x = p.l_r + (p.a + p.e) * ce - p.f * se;
  m.front_com_height = (p.a + p.e) * se + p.f * ce;
  return m;
}

std::vector<std::string> check_geometry(const VehicleParams& p, const std::string& file, const std::string& trail_key) {
  std::vector<std::string> warnings;
  const UprightGeometry g = upright_geometry(p);
  const double x_Cf = g.p_VCf_V.x(), z_Cf = g.p_VCf_V.z();
  // The thin-disc front wheel touches the ground only if its centre is R_f high (docs/model.md sec. 1).
  check_same(p.front_wheel.radius, z_Cf, file, "front_wheel.radius",
             compare("front wheel radius", p.front_wheel.radius, "the wheel centre placed by geometry.a, c, s, eps_deg is",
                     z_Cf),
             warnings);
  // l_f (eq. (10), static loads) and Table 0's front wheel centre are the same distance.
  check_same(p.l_f, x_Cf, file, "geometry.l_f",
             compare("l_f", p.l_f, "the front wheel centre placed by geometry.a, c, s, eps_deg is", x_Cf), warnings);
  const std::string trail = "trail " + fmt(g.trail) + " m (steering axis ground point minus front contact)";
  if (g.trail < kMinTrail)
    throw InputError(file, trail_key, trail + "; refused below " + fmt(kMinTrail) + " m, warned below 0 (docs/vehicle_file.md)");
  if (g.trail < 0.0) warnings.push_back("warning: " + file + ": " + trail_key + ": " + trail + " is negative (warned below 0, refused below " +
                                        fmt(kMinTrail) + " m, docs/vehicle_file.md)");
  const double z_Gf = measured_geometry(p).front_com_height;
  if (!(z_Gf > 0.0))
    throw InputError(file, "geometry.f", "front assembly centre of mass at height " + fmt(z_Gf) +
                                             " m (placed by geometry.a, e, f, eps_deg); allowed: above the ground, > 0 m");
  return warnings;
}

}  // namespace moto::io
