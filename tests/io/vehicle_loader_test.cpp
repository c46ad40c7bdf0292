// moto::io::load_vehicle on the shipped data sets, and one refusal per kind of bad input.
// Bad files are the good file's text with one edit, written to a temporary directory.
#define BOOST_TEST_MODULE vehicle_loader
#include <boost/test/unit_test.hpp>

#include "check_close.hpp"
#include "text_edit.hpp"
#include "test_paths.hpp"

#include "moto/estimator/units.hpp"
#include "moto/io/input_error.hpp"
#include "moto/io/vehicle_loader.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <unistd.h>

namespace fs = std::filesystem;
using moto::test::Tol;

namespace {

const Tol kExact{1e-15, 0.0};  // values typed in the file: only parsing round-off

using moto::test::read_text;

std::string good_text() { return read_text(moto::test::source_path("data/vehicles/gsxr1000.toml")); }

using moto::test::replace_once;

// First occurrence of `from` after the unique `anchor` (a table header, say): edits one of two
// identical lines, e.g. a rear-tyre coefficient that equals the front one.
std::string replace_after(const std::string& text, const std::string& anchor, const std::string& from,
                          const std::string& to) {
  const auto a = text.find(anchor);
  BOOST_REQUIRE_MESSAGE(a != std::string::npos, "anchor not found: " << anchor);
  BOOST_REQUIRE_MESSAGE(text.find(anchor, a + 1) == std::string::npos, "anchor not unique: " << anchor);
  const auto pos = text.find(from, a);
  BOOST_REQUIRE_MESSAGE(pos != std::string::npos, "edit target not found after " << anchor << ": " << from);
  std::string out = text;
  out.replace(pos, from.size(), to);
  return out;
}

// 1-based line number of the unique `needle` in `text`.
int line_of(const std::string& text, const std::string& needle) {
  const auto pos = text.find(needle);
  BOOST_REQUIRE(pos != std::string::npos);
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(pos), '\n'));
}

// One fresh directory per test case, removed afterwards.
struct TempDir {
  fs::path dir;
  TempDir() {
    static std::atomic<int> counter{0};
    const auto stamp = std::chrono::steady_clock::now().time_since_epoch().count();
    dir = fs::temp_directory_path() /
          ("moto_vehicle_loader_" + std::to_string(::getpid()) + "_" + std::to_string(stamp) + "_" +
           std::to_string(counter++));
    fs::create_directories(dir);
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(dir, ec);
  }
  std::string write(const std::string& name, const std::string& text) const {
    const fs::path p = dir / name;
    std::ofstream out(p);
    out << text;
    out.close();
    BOOST_REQUIRE_MESSAGE(out, "cannot write " << p);
    return p.string();
  }
};

bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

// Load `text` from a temporary file and require an InputError whose message names the file and
// `key` (and `also`, e.g. the allowed range), on one line.
void expect_refusal(const std::string& text, const std::string& key, const std::string& also = "") {
  TempDir tmp;
  const std::string path = tmp.write("bad.toml", text);
  try {
    const moto::VehicleParams p = moto::io::load_vehicle(path);
    BOOST_ERROR("accepted a bad file (expected a refusal naming " << key << "), loaded " << p.name);
  } catch (const moto::InputError& e) {
    const std::string what = e.what();
    BOOST_TEST_MESSAGE("refusal: " << what);
    BOOST_CHECK_MESSAGE(contains(what, path), "message does not name the file: " << what);
    BOOST_CHECK_MESSAGE(contains(what, key), "message does not name the key " << key << ": " << what);
    BOOST_CHECK_MESSAGE(contains(what, also), "message lacks '" << also << "': " << what);
    BOOST_TEST(e.file() == path);
    BOOST_CHECK_MESSAGE(!contains(what, "\n"), "message is not one line: " << what);
  }
}

void check_common_tyres(const moto::VehicleParams& p);

// Geometry, masses, inertias, wheels and aerodynamics of Table 1, then the tyres.
void check_common_table1(const moto::VehicleParams& p) {
  MOTO_CHECK_CLOSE(p.l_f, 0.727, kExact, "l_f");
  MOTO_CHECK_CLOSE(p.l_r, 0.643, kExact, "l_r");
  MOTO_CHECK_CLOSE(p.h, 0.5712, kExact, "h");
  MOTO_CHECK_CLOSE(p.a, 0.7523, kExact, "a");
  MOTO_CHECK_CLOSE(p.c, 0.0265, kExact, "c");
  MOTO_CHECK_CLOSE(p.s, 0.0381, kExact, "s");
  MOTO_CHECK_CLOSE(p.e, 0.1548, kExact, "e");
  MOTO_CHECK_CLOSE(p.f, 0.1893, kExact, "f");
  MOTO_CHECK_CLOSE(p.eps, 24.0 * moto::units::kPi / 180.0, kExact, "eps [rad]");
  MOTO_CHECK_CLOSE(p.eps, 0.41887902047863906, kExact, "eps [rad]");

  MOTO_CHECK_CLOSE(p.rear_body.mass, 257.06, kExact, "m_r");
  MOTO_CHECK_CLOSE(p.front_assembly.mass, 24.24, kExact, "m_f");
  MOTO_CHECK_CLOSE(p.front_wheel.body.mass, 7.0, kExact, "m_Rf");
  MOTO_CHECK_CLOSE(p.rear_wheel.body.mass, 14.7, kExact, "m_Rr");
  MOTO_CHECK_CLOSE(p.total_mass(), 303.0, (Tol{1e-12, 0.0}), "total mass (docs/model.md sec. 7)");

  Eigen::Matrix3d J_Gr, J_Gf;
  J_Gr << 19.466, 0, -3.659, 0, 46.293, 0, -3.659, 0, 31.316;
  J_Gf << 1.965, 0, -0.270, 0, 2.333, 0, -0.270, 0, 0.537;
  MOTO_CHECK_CLOSE_MAT(p.rear_body.I_Bcm_B, J_Gr, kExact, "J_Gr");
  MOTO_CHECK_CLOSE_MAT(p.front_assembly.I_Bcm_B, J_Gf, kExact, "J_Gf");
  // Tensor element, not its negative (docs/model.md sec. 16).
  BOOST_TEST(p.rear_body.I_Bcm_B(0, 2) == -3.659);
  BOOST_TEST(p.front_assembly.I_Bcm_B(2, 0) == -0.270);

  MOTO_CHECK_CLOSE(p.front_wheel.radius, 0.282, kExact, "R_f");
  MOTO_CHECK_CLOSE(p.rear_wheel.radius, 0.297, kExact, "R_r");
  MOTO_CHECK_CLOSE(p.front_wheel.sigma_x, 0.025, kExact, "sigma_fx");
  MOTO_CHECK_CLOSE(p.rear_wheel.sigma_x, 0.025, kExact, "sigma_rx");
  MOTO_CHECK_CLOSE(p.front_wheel.sigma_y, 0.200, kExact, "sigma_fy");
  MOTO_CHECK_CLOSE(p.rear_wheel.sigma_y, 0.200, kExact, "sigma_ry");
  // The paper's data set has no rolling resistance (docs/model.md sec. 8.6).
  BOOST_TEST(p.front_wheel.rolling_resistance == 0.0);
  BOOST_TEST(p.rear_wheel.rolling_resistance == 0.0);

  MOTO_CHECK_CLOSE(p.C_d, 0.52, kExact, "C_d");
  MOTO_CHECK_CLOSE(p.A_v, 0.6, kExact, "A_v");
  MOTO_CHECK_CLOSE(p.rho_air, 1.206, kExact, "rho_air");
  MOTO_CHECK_CLOSE(p.K_delta, 12.6738, kExact, "K_delta");
  MOTO_CHECK_CLOSE(p.g, 9.81, kExact, "g");
  check_common_tyres(p);
}

// Tyre data: MF-MC coefficients and the linear-law stiffnesses.
void check_common_tyres(const moto::VehicleParams& p) {
  // docs/model.md sec. 8.4 coefficients: a sample from both ends of each table and every front/rear difference.
  const auto& mf = p.front_wheel.mfmc;
  const auto& mr = p.rear_wheel.mfmc;
  MOTO_CHECK_CLOSE(mf.Fz0, 1100.0, kExact, "front Fz0");
  MOTO_CHECK_CLOSE(mr.Fz0, 1600.0, kExact, "rear Fz0");
  MOTO_CHECK_CLOSE(mf.pcx1, 1.6064, kExact, "front pcx1");
  MOTO_CHECK_CLOSE(mf.pdx1, 1.3806, kExact, "front pdx1");
  MOTO_CHECK_CLOSE(mr.pdx1, 1.3548, kExact, "rear pdx1");
  MOTO_CHECK_CLOSE(mf.pdx2, -0.041429, kExact, "front pdx2");
  MOTO_CHECK_CLOSE(mr.pdx2, -0.060295, kExact, "rear pdx2");
  MOTO_CHECK_CLOSE(mr.pex3, -0.076882, kExact, "rear pex3");
  MOTO_CHECK_CLOSE(mr.pkx3, 0.33686, kExact, "rear pkx3");
  MOTO_CHECK_CLOSE(mf.rcx1, 1.1231, kExact, "front rcx1");
  MOTO_CHECK_CLOSE(mf.pcy1, 0.83266, kExact, "front pcy1");
  MOTO_CHECK_CLOSE(mr.pcy1, 0.9, kExact, "rear pcy1");
  MOTO_CHECK_CLOSE(mf.pey1, -1.2556, kExact, "front pey1");
  MOTO_CHECK_CLOSE(mr.pey1, -2.2227, kExact, "rear pey1");
  MOTO_CHECK_CLOSE(mf.pey2, -3.2068, kExact, "front pey2");
  MOTO_CHECK_CLOSE(mr.pey2, -1.669, kExact, "rear pey2");
  MOTO_CHECK_CLOSE(mf.pey4, -3.9975, kExact, "front pey4");
  MOTO_CHECK_CLOSE(mr.pey4, -4.288, kExact, "rear pey4");
  MOTO_CHECK_CLOSE(mf.pky1, 22.841, kExact, "front pky1");
  MOTO_CHECK_CLOSE(mr.pky1, 15.791, kExact, "rear pky1");
  MOTO_CHECK_CLOSE(mf.pky2, 2.1578, kExact, "front pky2");
  MOTO_CHECK_CLOSE(mr.pky2, 1.6935, kExact, "rear pky2");
  MOTO_CHECK_CLOSE(mf.pky3, 2.5058, kExact, "front pky3");
  MOTO_CHECK_CLOSE(mr.pky3, 1.4604, kExact, "rear pky3");
  MOTO_CHECK_CLOSE(mf.pky4, -0.08088, kExact, "front pky4");
  MOTO_CHECK_CLOSE(mr.pky4, 0.669, kExact, "rear pky4");
  MOTO_CHECK_CLOSE(mf.pky5, -0.22882, kExact, "front pky5");
  MOTO_CHECK_CLOSE(mr.pky5, 0.18708, kExact, "rear pky5");
  MOTO_CHECK_CLOSE(mf.pcy2, 0.86765, kExact, "front pcy2");
  MOTO_CHECK_CLOSE(mr.pcy2, 0.61397, kExact, "rear pcy2");
  MOTO_CHECK_CLOSE(mf.pky6, 0.69677, kExact, "front pky6");
  MOTO_CHECK_CLOSE(mr.pky6, 0.45512, kExact, "rear pky6");
  MOTO_CHECK_CLOSE(mf.pky7, -0.03077, kExact, "front pky7");
  MOTO_CHECK_CLOSE(mr.pky7, 0.013293, kExact, "rear pky7");
  MOTO_CHECK_CLOSE(mf.pey5, -15.815, kExact, "front pey5");
  MOTO_CHECK_CLOSE(mr.pey5, -19.99, kExact, "rear pey5");
  MOTO_CHECK_CLOSE(mr.rby3, -0.05914, kExact, "rear rby3");
  MOTO_CHECK_CLOSE(mr.rcy1, 1.0533, kExact, "rear rcy1");

  MOTO_CHECK_CLOSE(p.front_wheel.linear.C_kappa, 27.556, kExact, "front C_kappa");
  MOTO_CHECK_CLOSE(p.front_wheel.linear.C_beta, 14.765, kExact, "front C_beta");
  MOTO_CHECK_CLOSE(p.front_wheel.linear.C_gamma, 0.6857, kExact, "front C_gamma");
  MOTO_CHECK_CLOSE(p.rear_wheel.linear.C_kappa, 25.596, kExact, "rear C_kappa");
  MOTO_CHECK_CLOSE(p.rear_wheel.linear.C_beta, 13.955, kExact, "rear C_beta");
  MOTO_CHECK_CLOSE(p.rear_wheel.linear.C_gamma, 0.4541, kExact, "rear C_gamma");
}

Eigen::Matrix3d diag(double a, double b, double c) { return Eigen::Vector3d(a, b, c).asDiagonal(); }

}  // namespace

// ---------------------------------------------------------------------------------------------
BOOST_AUTO_TEST_SUITE(shipped_data_sets)

BOOST_AUTO_TEST_CASE(default_set_loads_with_table1_values) {
  const std::string path = moto::test::source_path("data/vehicles/gsxr1000.toml");
  const moto::VehicleParams p = moto::io::load_vehicle(path);
  BOOST_TEST(p.source_file == path);
  BOOST_TEST(!p.name.empty());
  check_common_table1(p);
  MOTO_CHECK_CLOSE_MAT(p.front_wheel.body.I_Bcm_B, diag(0.242, 0.484, 0.242), kExact, "thin-disc J_Rf");
  MOTO_CHECK_CLOSE_MAT(p.rear_wheel.body.I_Bcm_B, diag(0.319, 0.638, 0.319), kExact, "thin-disc J_Rr");
  BOOST_TEST(p.has_rigid_body_inertias());  // the Simbody plant can take it (docs/model.md sec. 16)
}

BOOST_AUTO_TEST_CASE(paper_set_loads_with_literal_wheel_tensors) {
  const std::string path = moto::test::source_path("data/vehicles/gsxr1000_paper.toml");
  const moto::VehicleParams p = moto::io::load_vehicle(path);
  BOOST_TEST(p.source_file == path);
  check_common_table1(p);
  MOTO_CHECK_CLOSE_MAT(p.front_wheel.body.I_Bcm_B, diag(0.0, 0.484, 0.0), kExact, "Table 1 J_Rf");
  MOTO_CHECK_CLOSE_MAT(p.rear_wheel.body.I_Bcm_B, diag(0.0, 0.638, 0.0), kExact, "Table 1 J_Rr");
  BOOST_TEST(!p.has_rigid_body_inertias());  // Jourdain model only (docs/model.md sec. 16)
}

BOOST_AUTO_TEST_CASE(default_set_is_consistent_with_spec_1_and_4) {
  // The file's redundant data agree: l_f equals the front wheel centre placed through a, c, s,
  // eps (Table 0, docs/model.md sec. 1), and the static loads of docs/model.md sec. 7 follow from the four bodies.
  const auto p = moto::io::load_vehicle(moto::test::source_path("data/vehicles/gsxr1000.toml"));
  const double ce = std::cos(p.eps), se = std::sin(p.eps);
  // R2(eps) [x, 0, z] = [ce x - se z, 0, se x + ce z] (docs/model.md sec. 1: z-axis (-sin eps, 0, cos eps)).
  const double x_Rf = ce * (p.a + p.c) + se * p.s, z_Rf = se * (p.a + p.c) - ce * p.s;
  const double x_Gf = ce * (p.a + p.e) - se * p.f;
  MOTO_CHECK_CLOSE(x_Rf, p.l_f, (Tol{0.0, 1e-3}), "front wheel centre x (docs/model.md sec. 1)");
  MOTO_CHECK_CLOSE(z_Rf, p.front_wheel.radius, (Tol{0.0, 1e-3}), "front wheel centre z (docs/model.md sec. 1)");
  const double m = p.total_mass();
  const double l_m = (p.front_assembly.mass * x_Gf + p.front_wheel.body.mass * x_Rf -
                      p.rear_wheel.body.mass * p.l_r) / m;
  MOTO_CHECK_CLOSE(l_m, 0.0457, (Tol{0.0, 5e-5}), "l_m (docs/model.md sec. 7)");
  const double F_fz = m * p.g * (p.l_r + l_m) / (p.l_r + p.l_f);
  const double F_rz = m * p.g * (p.l_f - l_m) / (p.l_r + p.l_f);
  MOTO_CHECK_CLOSE(F_fz, 1494.3, (Tol{0.0, 0.05}), "F_fz (docs/model.md sec. 7)");
  MOTO_CHECK_CLOSE(F_rz, 1478.1, (Tol{0.0, 0.05}), "F_rz (docs/model.md sec. 7)");
}

BOOST_AUTO_TEST_CASE(crown_radius_is_optional_per_wheel) {
  // Absent: the thin disc (0). Given: read per wheel (docs/vehicle_file.md, docs/model.md sec. 8.1).
  const auto thin = moto::io::load_vehicle_from_string(good_text(), "inline.toml");
  BOOST_TEST(thin.front_wheel.crown_radius == 0.0);
  BOOST_TEST(thin.rear_wheel.crown_radius == 0.0);
  const auto round = moto::io::load_vehicle_from_string(
      replace_once(good_text(), "radius = 0.297", "radius = 0.297\ncrown_radius = 0.09"), "inline.toml");
  BOOST_TEST(round.rear_wheel.crown_radius == 0.09);
  BOOST_TEST(round.front_wheel.crown_radius == 0.0);
}

BOOST_AUTO_TEST_CASE(string_loader_matches_file_loader) {
  const auto a = moto::io::load_vehicle(moto::test::source_path("data/vehicles/gsxr1000.toml"));
  const auto b = moto::io::load_vehicle_from_string(good_text(), "inline.toml");
  BOOST_TEST(b.source_file == "inline.toml");
  BOOST_TEST(a.total_mass() == b.total_mass());
  BOOST_TEST(a.eps == b.eps);
  BOOST_TEST((a.rear_body.I_Bcm_B == b.rear_body.I_Bcm_B));
}

BOOST_AUTO_TEST_SUITE_END()

// ---------------------------------------------------------------------------------------------
BOOST_AUTO_TEST_SUITE(refusals)

BOOST_AUTO_TEST_CASE(missing_key) {
  expect_refusal(replace_once(good_text(), "pky7 = -0.03077", "# pky7 removed"), "front_wheel.mfmc.pky7",
                 "missing");
  expect_refusal(replace_once(good_text(), "h = 0.5712", "# h removed"), "geometry.h", "missing");
}

BOOST_AUTO_TEST_CASE(missing_table) {
  expect_refusal(replace_once(good_text(), "[steering]\nK_delta = 12.6738", "[steerring]\nK_delta = 12.6738"),
                 "steering", "missing required table");
}

BOOST_AUTO_TEST_CASE(unknown_key) {
  // A typo next to the right key: refused, and the message lists what is allowed there.
  expect_refusal(replace_once(good_text(), "[front_wheel]\n", "[front_wheel]\nmas = 7.0\n"), "front_wheel.mas",
                 "allowed in [front_wheel]: mass");
  // An extra top-level table.
  expect_refusal(good_text() + "\n[aerodynamics]\nC_d = 0.5\n", "aerodynamics", "unknown key");
}

BOOST_AUTO_TEST_CASE(nan_value) {
  expect_refusal(replace_once(good_text(), "h = 0.5712", "h = nan"), "geometry.h", "got nan");
  // Everywhere, including keys of either sign, and inside a tensor.
  expect_refusal(replace_once(good_text(), "c = 0.0265", "c = nan"), "geometry.c", "finite");
  expect_refusal(replace_once(good_text(), "[19.466, 0.0, -3.659]", "[19.466, nan, -3.659]"),
                 "rear_body.inertia[0][1]", "got nan");
}

BOOST_AUTO_TEST_CASE(inf_value) {
  expect_refusal(replace_once(good_text(), "K_delta = 12.6738", "K_delta = inf"), "steering.K_delta", "got inf");
  expect_refusal(replace_after(good_text(), "[rear_wheel.mfmc]", "pkx2 = -4.2327", "pkx2 = -inf"),
                 "rear_wheel.mfmc.pkx2", "got -inf");
}

BOOST_AUTO_TEST_CASE(non_positive_mass) {
  expect_refusal(replace_once(good_text(), "mass = 257.06", "mass = 0.0"), "rear_body.mass",
                 "allowed: a finite number in (0, inf) kg");
  expect_refusal(replace_once(good_text(), "mass = 7.0 ", "mass = -7.0 "), "front_wheel.mass", "(0, inf) kg");
}

BOOST_AUTO_TEST_CASE(non_positive_radius) {
  expect_refusal(replace_once(good_text(), "radius = 0.282", "radius = 0.0"), "front_wheel.radius",
                 "(0, inf) m");
  expect_refusal(replace_once(good_text(), "radius = 0.297", "radius = -0.297"), "rear_wheel.radius",
                 "got -0.297");
}

BOOST_AUTO_TEST_CASE(non_positive_wheelbase) {
  expect_refusal(replace_once(good_text(), "l_f = 0.727", "l_f = -0.643"), "geometry.l_f + geometry.l_r",
                 "wheelbase");
  expect_refusal(replace_once(good_text(), "l_r = 0.643", "l_r = -1.0"), "geometry.l_r", "wheelbase");
}

BOOST_AUTO_TEST_CASE(non_positive_lengths) {
  // Positive wheelbase but an axle on the wrong side of V, and the other positive lengths.
  expect_refusal(replace_once(good_text(), "l_f = 0.727", "l_f = -0.1"), "geometry.l_f", "(0, inf) m");
  expect_refusal(replace_once(good_text(), "l_r = 0.643", "l_r = 0.0"), "geometry.l_r", "(0, inf) m");
  expect_refusal(replace_once(good_text(), "h = 0.5712", "h = -0.5712"), "geometry.h", "(0, inf) m");
  expect_refusal(replace_once(good_text(), "a = 0.7523", "a = 0.0"), "geometry.a", "(0, inf) m");
}

BOOST_AUTO_TEST_CASE(signed_offsets_are_accepted) {
  // s, c, e, f may have either sign: a file with all four negated loads. a, l_f and R_f move with
  // them so that the front wheel still touches the ground below (l_f, R_f) (a + c = 0.7788 as in
  // Table 1; centre then at (0.69597, 0.35157) m), else the consistency checks refuse it.
  std::string t = good_text();
  t = replace_once(t, "a = 0.7523", "a = 0.8053");
  t = replace_once(t, "l_f = 0.727", "l_f = 0.6960");
  t = replace_once(t, "radius = 0.282", "radius = 0.3516");
  t = replace_once(t, "c = 0.0265", "c = -0.0265");
  t = replace_once(t, "s = 0.0381", "s = -0.0381");
  t = replace_once(t, "e = 0.1548", "e = -0.1548");
  t = replace_once(t, "f = 0.1893", "f = -0.1893");
  const auto p = moto::io::load_vehicle_from_string(t, "signed.toml");
  BOOST_TEST(p.c == -0.0265);
  BOOST_TEST(p.s == -0.0381);
  BOOST_TEST(p.e == -0.1548);
  BOOST_TEST(p.f == -0.1893);
}

BOOST_AUTO_TEST_CASE(non_positive_relaxation_length) {
  expect_refusal(replace_once(good_text(), "sigma_y = 0.200  # m — Table 1 (sigma_ry)",
                              "sigma_y = -0.2  # m — Table 1 (sigma_ry)"),
                 "rear_wheel.sigma_y", "(0, inf) m");
  expect_refusal(replace_once(good_text(), "sigma_x = 0.025  # m — Table 1 (sigma_fx)",
                              "sigma_x = 0  # m — Table 1 (sigma_fx)"),
                 "front_wheel.sigma_x", "(0, inf) m");
}

BOOST_AUTO_TEST_CASE(rolling_resistance_key) {
  // Optional per wheel (docs/model.md sec. 8.6): read when present, refused outside [0, 0.2].
  const std::string key = "rolling_resistance = 0.0  # — f_r, as the front";
  const auto p = moto::io::load_vehicle_from_string(replace_once(good_text(), key, "rolling_resistance = 0.015\nrolling_sign_speed = 0.2"), "rr.toml");
  BOOST_TEST(p.rear_wheel.rolling_resistance == 0.015);
  BOOST_TEST(p.rear_wheel.rolling_sign_speed == 0.2);
  BOOST_TEST(p.front_wheel.rolling_sign_speed == 0.1);  // absent: the realistic plant's 0.1 m/s
  const auto q = moto::io::load_vehicle_from_string(replace_once(good_text(), key, ""), "absent.toml");
  BOOST_TEST(q.rear_wheel.rolling_resistance == 0.0);
  expect_refusal(replace_once(good_text(), key, "rolling_resistance = -0.01"), "rear_wheel.rolling_resistance", "[0, 0.2]");
  expect_refusal(replace_once(good_text(), key, "rolling_sign_speed = 0"), "rear_wheel.rolling_sign_speed", "(0, inf) m/s");
}

BOOST_AUTO_TEST_CASE(negative_coefficients) {
  expect_refusal(replace_once(good_text(), "C_d = 0.52", "C_d = -0.52"), "aero.C_d", "[0, inf)");
  expect_refusal(replace_once(good_text(), "A_v = 0.6", "A_v = -0.6"), "aero.A_v", "[0, inf) m^2");
  expect_refusal(replace_once(good_text(), "rho_air = 1.206", "rho_air = -1.206"), "aero.rho_air", "[0, inf)");
  expect_refusal(replace_once(good_text(), "K_delta = 12.6738", "K_delta = -12.6738"), "steering.K_delta",
                 "[0, inf) N m s/rad");
}

BOOST_AUTO_TEST_CASE(non_symmetric_inertia) {
  expect_refusal(replace_once(good_text(), "[-3.659, 0.0, 31.316]", "[-3.0, 0.0, 31.316]"), "rear_body.inertia",
                 "not symmetric");
}

BOOST_AUTO_TEST_CASE(indefinite_inertia) {
  // Positive diagonal but det of the x-z block 1.965 * 0.537 - 1.5^2 < 0: only the eigenvalue
  // check catches it.
  std::string t = good_text();
  t = replace_once(t, "[1.965, 0.0, -0.270]", "[1.965, 0.0, -1.5]");
  t = replace_once(t, "[-0.270, 0.0, 0.537]", "[-1.5, 0.0, 0.537]");
  expect_refusal(t, "front_assembly.inertia", "not positive semi-definite");
  // A negative moment of a wheel.
  expect_refusal(replace_once(good_text(), "[0.0, 0.638, 0.0]", "[0.0, -0.638, 0.0]"), "rear_wheel.inertia",
                 "principal moments >= 0");
}

BOOST_AUTO_TEST_CASE(malformed_inertia) {
  expect_refusal(replace_once(good_text(), "[0.0, 46.293, 0.0],", "[0.0, 46.293],"), "rear_body.inertia[1]",
                 "3x3");
  expect_refusal(replace_once(good_text(), "  [0.0, 0.0, 0.242],\n]", "]"), "front_wheel.inertia", "3x3");
}

BOOST_AUTO_TEST_CASE(wrong_type) {
  expect_refusal(replace_once(good_text(), "mass = 257.06", "mass = \"257.06\""), "rear_body.mass",
                 "got a string");
  expect_refusal(replace_once(good_text(), "name = \"Suzuki GSX-R1000 (Table 1, thin-disc wheels)\"", "name = 1000"),
                 "vehicle.name", "got an integer");
  expect_refusal(replace_once(good_text(), "g = 9.81", "g = true"), "environment.g", "got a boolean");
  // A value where a table is wanted (top-level keys come before the first table header).
  expect_refusal("aero = 1.0\n" + replace_once(good_text(), "[aero]\n", "[aero_unused]\n"), "aero",
                 "allowed: a table");
}

BOOST_AUTO_TEST_CASE(eps_out_of_range) {
  expect_refusal(replace_once(good_text(), "eps_deg = 24.0", "eps_deg = 90.0"), "geometry.eps_deg",
                 "(0, 90) deg");
  expect_refusal(replace_once(good_text(), "eps_deg = 24.0", "eps_deg = 0"), "geometry.eps_deg", "(0, 90) deg");
  expect_refusal(replace_once(good_text(), "eps_deg = 24.0", "eps_deg = -24.0"), "geometry.eps_deg",
                 "got -24");
}

BOOST_AUTO_TEST_CASE(integers_are_numbers) {
  // `mass = 7` is a TOML integer: accepted where a number is wanted.
  const auto p = moto::io::load_vehicle_from_string(replace_once(good_text(), "mass = 7.0 ", "mass = 7 "), "int.toml");
  BOOST_TEST(p.front_wheel.body.mass == 7.0);
}

BOOST_AUTO_TEST_CASE(unreadable_or_invalid_file) {
  TempDir tmp;
  const std::string missing = (tmp.dir / "does_not_exist.toml").string();
  try {
    moto::io::load_vehicle(missing);
    BOOST_ERROR("loaded a missing file");
  } catch (const moto::InputError& e) {
    BOOST_TEST(contains(e.what(), missing));
    BOOST_TEST(contains(e.what(), "no such file"));
  }
  // Duplicate key: a TOML error, reported with its line.
  const std::string dup = replace_once(good_text(), "h = 0.5712", "h = 0.5712\nh = 0.6");
  expect_refusal(dup, "line " + std::to_string(line_of(good_text(), "h = 0.5712") + 1), "syntax error");
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_CASE(non_axisymmetric_wheel) {
  // h(X, u) carries no wheel angles: only wheels symmetric about their spin axis are exact.
  expect_refusal(replace_once(good_text(), "[0.0, 0.0, 0.242]", "[0.0, 0.0, 0.300]"), "front_wheel.inertia",
                 "axisymmetric");
  std::string t = good_text();
  t = replace_once(t, "[0.242, 0.0, 0.0],", "[0.242, 0.0, 0.01],");
  t = replace_once(t, "[0.0, 0.0, 0.242]", "[0.01, 0.0, 0.242]");
  expect_refusal(t, "front_wheel.inertia", "products of inertia");
}

BOOST_AUTO_TEST_CASE(crown_radius_out_of_range) {
  // 0 <= r_c < R (docs/model.md sec. 8.1): negative and not below the wheel radius are refused.
  expect_refusal(replace_once(good_text(), "radius = 0.297", "radius = 0.297\ncrown_radius = -0.01"),
                 "rear_wheel.crown_radius");
  expect_refusal(replace_once(good_text(), "radius = 0.297", "radius = 0.297\ncrown_radius = 0.297"),
                 "rear_wheel.crown_radius", "smaller than the wheel radius");
}
