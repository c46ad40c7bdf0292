// Vehicle file -> VehicleParams (format: docs/vehicle_file.md; data: Table 1, docs/model.md sec. 8.4 and 16).
// Everything is read into a local and returned only when the whole file has passed, so a caller
// never sees a half-loaded vehicle.
#include "moto/estimator/units.hpp"
#include "moto/io/number_format.hpp"
#include "moto/io/vehicle_loader.hpp"

#include "moto/io/toml_reader.hpp"
#include "moto/io/vehicle_geometry.hpp"

#include <Eigen/Eigenvalues>

#include <cmath>
#include <filesystem>
#include <iostream>
#include <optional>

namespace moto::io {

namespace {

// Inertia checks are relative to the tensor's largest entry; typed data is symmetric exactly.
constexpr double kInertiaRelTol = 1e-12;

std::string fmt(double x) { return format_short(x, 10); }  // a value quoted in a message

// Symmetric and positive semi-definite (docs/model.md sec. 16: diag(0, J, 0) passes; the triangle inequality is
// the plant's business). Returns the tensor symmetrised so that downstream code sees I = I^T exactly.
Eigen::Matrix3d read_inertia(const TomlReader& t, const char* key) {
  const Eigen::Matrix3d I = t.matrix3(key, Range::any(), "kg m^2");
  const double scale = I.cwiseAbs().maxCoeff();
  const double tol = kInertiaRelTol * scale;
  for (int i = 0; i < 3; ++i)
    for (int j = i + 1; j < 3; ++j)
      if (std::abs(I(i, j) - I(j, i)) > tol)
        t.fail(key, "not symmetric: [" + std::to_string(i) + "][" + std::to_string(j) + "] = " + fmt(I(i, j)) +
                        " but [" + std::to_string(j) + "][" + std::to_string(i) + "] = " + fmt(I(j, i)) +
                        "; allowed: a symmetric 3x3 tensor of tensor elements (I_ij = I_ji) in kg m^2");
  const Eigen::Matrix3d sym = 0.5 * (I + I.transpose());
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(sym, Eigen::EigenvaluesOnly);
  const Eigen::Vector3d p = eig.eigenvalues();
  if (eig.info() != Eigen::Success || p(0) < -tol)
    t.fail(key, "not positive semi-definite: principal moments " + fmt(p(0)) + ", " + fmt(p(1)) + ", " +
                    fmt(p(2)) + " kg m^2; allowed: a symmetric tensor with all principal moments >= 0");
  return sym;
}

RigidBodyParams read_body(const TomlReader& t) {
  RigidBodyParams b;
  b.mass = t.number("mass", Range::positive(), "kg");
  b.I_Bcm_B = read_inertia(t, "inertia");
  return b;
}

MfmcCoeffs read_mfmc(const TomlReader& t) {
  // Shape and peak factors divide the stiffness (B = K/(C D), docs/model.md sec. 8.4): they must be > 0.
  // The other coefficients are fit parameters of either sign.
  const Range pos = Range::positive(), any = Range::any();
  MfmcCoeffs m;
  m.Fz0 = t.number("Fz0", pos, "N");
  m.pcx1 = t.number("pcx1", pos);
  m.pdx1 = t.number("pdx1", pos);
  m.pdx2 = t.number("pdx2", any);
  m.pex1 = t.number("pex1", any);
  m.pex2 = t.number("pex2", any);
  m.pex3 = t.number("pex3", any);
  m.pex4 = t.number("pex4", any);
  m.pkx1 = t.number("pkx1", any);
  m.pkx2 = t.number("pkx2", any);
  m.pkx3 = t.number("pkx3", any);
  m.rbx1 = t.number("rbx1", any);
  m.rbx2 = t.number("rbx2", any);
  m.rcx1 = t.number("rcx1", any);
  m.pcy1 = t.number("pcy1", pos);
  m.pdy1 = t.number("pdy1", pos);
  m.pey1 = t.number("pey1", any);
  m.pey2 = t.number("pey2", any);
  m.pey4 = t.number("pey4", any);
  m.pky1 = t.number("pky1", any);
  m.pky2 = t.number("pky2", any);
  m.pky3 = t.number("pky3", any);
  m.pky4 = t.number("pky4", any);
  m.pky5 = t.number("pky5", any);
  m.pcy2 = t.number("pcy2", pos);
  m.pky6 = t.number("pky6", any);
  m.pky7 = t.number("pky7", any);
  m.pey5 = t.number("pey5", any);
  m.rby1 = t.number("rby1", any);
  m.rby2 = t.number("rby2", any);
  m.rby3 = t.number("rby3", any);
  m.rcy1 = t.number("rcy1", any);
  return m;
}

LinearTyreCoeffs read_linear(const TomlReader& t) {
  // Signs of docs/model.md sec. 8.3: positive kappa drives, positive beta and gamma push to +n. A negative
  // coefficient would be a sign-convention mistake, not a tyre.
  LinearTyreCoeffs c;
  c.C_kappa = t.number("C_kappa", Range::positive(), "1/1 (per unit load)");
  c.C_beta = t.number("C_beta", Range::positive(), "1/rad (per unit load)");
  c.C_gamma = t.number("C_gamma", Range::non_negative(), "1/rad (per unit load)");
  return c;
}

WheelParams read_wheel(const TomlReader& t) {
  WheelParams w;
  w.body = read_body(t);
  // h(X, u) has no wheel angles (X of eq. (3e)): that is exact only for wheels symmetric about
  // their spin axis y (I_xx = I_zz, no products of inertia). Refuse anything else.
  const Eigen::Matrix3d& I = w.body.I_Bcm_B;
  const double tol = kInertiaRelTol * I.cwiseAbs().maxCoeff();
  if (std::abs(I(0, 1)) > tol || std::abs(I(0, 2)) > tol || std::abs(I(1, 2)) > tol || std::abs(I(0, 0) - I(2, 2)) > tol)
    t.fail("inertia", "a wheel must be axisymmetric about its spin axis y: diag(I_xx, I_yy, I_xx) with no products of "
                      "inertia (got I_xx = " + fmt(I(0, 0)) + ", I_zz = " + fmt(I(2, 2)) + ", I_xy = " + fmt(I(0, 1)) +
                      ", I_xz = " + fmt(I(0, 2)) + ", I_yz = " + fmt(I(1, 2)) + " kg m^2)");
  w.radius = t.number("radius", Range::positive(), "m");
  // Toroidal tyre (docs/model.md sec. 3, 8.1): optional, absent = the paper's thin disc.
  w.crown_radius = t.optional_number("crown_radius", Range::non_negative(), "m").value_or(0.0);
  if (!(w.crown_radius < w.radius))
    t.fail("crown_radius", "must be smaller than the wheel radius " + fmt(w.radius) + " m (got " + fmt(w.crown_radius) + " m)");
  w.sigma_x = t.number("sigma_x", Range::positive(), "m");
  w.sigma_y = t.number("sigma_y", Range::positive(), "m");
  // Rolling resistance (docs/model.md sec. 8.6): optional, absent = none (the paper has none).
  w.rolling_resistance = t.optional_number("rolling_resistance", Range::closed(0.0, 0.2)).value_or(0.0);
  w.rolling_sign_speed = t.optional_number("rolling_sign_speed", Range::positive(), "m/s").value_or(w.rolling_sign_speed);
  w.mfmc = read_mfmc(t.table("mfmc"));
  w.linear = read_linear(t.table("linear"));
  return w;
}

/// [geometry]: the Table 0 offsets as given (docs/vehicle_file.md).
void read_table0(const TomlReader& geo, VehicleParams& p) {
  // l_f and l_r are first read as any finite number so that a non-positive wheelbase gets its
  // own message; each is then required > 0 (V lies between the axles, Table 0).
  p.l_f = geo.number("l_f", Range::any(), "m");
  p.l_r = geo.number("l_r", Range::any(), "m");
  if (!(p.l_f + p.l_r > 0.0))
    throw InputError(geo.file(), geo.key_path("l_f") + " + " + geo.key_path("l_r"),
                     "wheelbase l_f + l_r = " + fmt(p.l_f + p.l_r) + " m; allowed: a finite number in (0, inf) m");
  if (!(p.l_f > 0.0)) geo.fail("l_f", "got " + fmt(p.l_f) + "; allowed: " + Range::positive().describe("m"));
  if (!(p.l_r > 0.0)) geo.fail("l_r", "got " + fmt(p.l_r) + "; allowed: " + Range::positive().describe("m"));
  p.h = geo.number("h", Range::positive(), "m");
  p.a = geo.number("a", Range::positive(), "m");
  p.c = geo.number("c", Range::any(), "m");
  p.s = geo.number("s", Range::any(), "m");
  p.e = geo.number("e", Range::any(), "m");
  p.f = geo.number("f", Range::any(), "m");
  p.eps = geo.number("eps_deg", Range::open(0.0, 90.0), "deg") * units::kPi / 180.0;  // as written since the first loader (bit-identical eps)
}

/// [geometry_from]: measured quantities (docs/vehicle_file.md, "Deriving [geometry]"); the trail is
/// given directly or as the fork offset (then converted with the front radius R_f [m], eq. (G2)).
MeasuredGeometry read_measured(const TomlReader& t, double R_f) {
  MeasuredGeometry m;
  m.wheelbase = t.number("wheelbase", Range::positive(), "m");
  m.eps = t.number("rake_deg", Range::open(0.0, 90.0), "deg") * units::kPi / 180.0;  // as written since the first loader (bit-identical eps)
  // V lies between the contacts (l_r > 0, l_f > 0).
  m.rear_com_x = t.number("rear_body_com_x", Range::open(0.0, m.wheelbase), "m");
  m.rear_com_height = t.number("rear_body_com_height", Range::positive(), "m");
  m.front_com_x = t.number("front_assembly_com_x", Range::any(), "m");
  m.front_com_height = t.number("front_assembly_com_height", Range::positive(), "m");
  if (t.has("trail") == t.has("fork_offset"))
    throw InputError(t.file(), t.key_path("trail"),
                     std::string(t.has("trail") ? "given together with fork_offset" : "missing") +
                         "; allowed: exactly one of trail, fork_offset (m)");
  const Range trail_range{kMinTrail, Range{}.hi, true, false};  // refused below kMinTrail (check_geometry)
  m.trail = t.has("trail") ? t.number("trail", trail_range, "m")
                           : trail_from_fork_offset(t.number("fork_offset", Range::any(), "m"), R_f, m.eps);
  if (m.trail < kMinTrail)
    t.fail("fork_offset", "gives trail " + fmt(m.trail) + " m; allowed: a fork offset giving trail >= " + fmt(kMinTrail) + " m");
  return m;
}

/// [realistic] file = "...": the realistic-plant companion, resolved against the vehicle file's
/// directory (never the working directory); "" when the table is absent.
std::string read_realistic(const TomlReader& root) {
  const std::optional<TomlReader> t = root.optional_table("realistic");
  if (!t) return "";
  const std::filesystem::path f = t->string("file");
  return f.is_absolute() ? f.string() : (std::filesystem::path(root.file()).parent_path() / f).lexically_normal().string();
}

VehicleParams read_vehicle(const TomlReader& root) {
  VehicleParams p;
  p.name = root.table("vehicle").string("name");
  p.source_file = root.file();

  // Exactly one of [geometry] (Table 0) and [geometry_from] (measured; derived once R_f is read).
  const bool from_measured = root.has("geometry_from");
  if (from_measured == root.has("geometry"))
    throw InputError(root.file(), "geometry",
                     from_measured ? "given together with [geometry_from]; allowed: exactly one of the two tables"
                                   : "missing required table; allowed: [geometry] (Table 0 offsets) or [geometry_from] "
                                     "(measured wheelbase, trail, rake, centres of mass; docs/vehicle_file.md)");
  if (!from_measured) read_table0(root.table("geometry"), p);

  p.rear_body = read_body(root.table("rear_body"));
  p.front_assembly = read_body(root.table("front_assembly"));
  p.front_wheel = read_wheel(root.table("front_wheel"));
  p.rear_wheel = read_wheel(root.table("rear_wheel"));

  const TomlReader aero = root.table("aero");
  p.C_d = aero.number("C_d", Range::non_negative());
  p.A_v = aero.number("A_v", Range::non_negative(), "m^2");
  p.rho_air = aero.number("rho_air", Range::non_negative(), "kg/m^3");

  p.K_delta = root.table("steering").number("K_delta", Range::non_negative(), "N m s/rad");
  p.g = root.table("environment").number("g", Range::positive(), "m/s^2");
  if (from_measured) derive_table0(read_measured(root.table("geometry_from"), p.front_wheel.radius), p.front_wheel.radius, p);
  p.realistic_file = read_realistic(root);

  root.reject_unknown_keys();
  // Consistency of the placed geometry (docs/vehicle_file.md): refusals throw, warnings go to stderr.
  p.load_warnings = check_geometry(p, root.file(), from_measured ? "geometry_from.trail" : "geometry.a");
  for (const std::string& w : p.load_warnings) std::cerr << w << "\n";
  return p;
}

}  // namespace

VehicleParams load_vehicle(const std::string& path) { return read_vehicle(TomlReader::from_file(path)); }

VehicleParams load_vehicle_from_string(const std::string& text, const std::string& source_name) {
  return read_vehicle(TomlReader::from_string(text, source_name));
}

}  // namespace moto::io
