// Vehicle geometry for authors (moto/io/vehicle_geometry.hpp, docs/vehicle_file.md): [geometry_from]
// derived into Table 0's offsets, the derivation checked against the model's own kinematics, and
// the loader's geometry consistency checks (refusals and warnings) and [realistic] resolution.
#define BOOST_TEST_MODULE vehicle_geometry
#include <boost/test/unit_test.hpp>

#include "check_close.hpp"
#include "text_edit.hpp"
#include "test_paths.hpp"

#include "moto/estimator/jourdain.hpp"
#include "moto/estimator/kinematics.hpp"
#include "moto/estimator/units.hpp"
#include "moto/io/input_error.hpp"
#include "moto/io/vehicle_geometry.hpp"
#include "moto/io/vehicle_loader.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

#include <unistd.h>

namespace fs = std::filesystem;
using moto::test::Tol;
using Row = std::tuple<double, double, const char*>;  // derived, expected, name

namespace {

// Identities through a few products and sums of O(1 m) doubles and one sin/cos: round-off
// ~1e-15 m; 1e-12 m leaves three orders of margin and still fails on any real error.
const Tol kIdentity{0.0, 1e-12};
// gsxr1000.toml states its offsets to 0.1 mm (4 decimals), so a derived offset reproduces the file
// when it rounds to the same 4th decimal: |derived - shipped| <= 5e-5 m.
const Tol kStatedPrecision{0.0, 5e-5};

using moto::test::read_text;

std::string shipped_text() { return read_text(moto::test::source_path("data/vehicles/gsxr1000.toml")); }

using moto::test::replace_once;

// gsxr1000.toml with its [geometry] table replaced by tests/io/data/gsxr1000_geometry_from.toml.
std::string derived_text() {
  const std::string t = shipped_text();
  const auto a = t.find("\n[geometry]\n") + 1, b = t.find("\n[rear_body]\n") + 1;  // the tables, not the header comment
  BOOST_REQUIRE(a != 0 && b != 0 && a < b);
  return t.substr(0, a) + read_text(moto::test::source_path("tests/io/data/gsxr1000_geometry_from.toml")) + t.substr(b);
}

// A file in a fresh directory next to a copy of the realistic companion (so [realistic] resolves).
struct TempVehicle {
  fs::path dir;
  std::string path;
  explicit TempVehicle(const std::string& text) {
    static int counter = 0;
    dir = fs::temp_directory_path() / ("moto_vehicle_geometry_" + std::to_string(::getpid()) + "_" + std::to_string(counter++));
    fs::create_directories(dir);
    path = (dir / "bike.toml").string();
    std::ofstream(path) << text;
  }
  ~TempVehicle() {
    std::error_code ec;
    fs::remove_all(dir, ec);
  }
};

moto::VehicleParams load_text(const std::string& text) {
  TempVehicle v(text);
  return moto::io::load_vehicle(v.path);
}

bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

// A refusal naming the file and `key`, with every part of `also` (numbers, bound), on one line.
void expect_refusal(const std::string& text, const std::string& key, const std::vector<std::string>& also) {
  TempVehicle v(text);
  try {
    moto::io::load_vehicle(v.path);
    BOOST_ERROR("accepted (expected a refusal naming " << key << ")");
  } catch (const moto::InputError& e) {
    const std::string what = e.what();
    BOOST_TEST_MESSAGE("refusal: " << what);
    BOOST_CHECK_MESSAGE(contains(what, v.path) && e.key() == key, "file or key not named: " << what);
    for (const std::string& part : also) BOOST_CHECK_MESSAGE(contains(what, part), "lacks '" << part << "': " << what);
    BOOST_CHECK(!contains(what, "\n"));
  }
}

}  // namespace

BOOST_AUTO_TEST_CASE(derived_gsxr_reproduces_the_shipped_offsets) {
  const moto::VehicleParams d = load_text(derived_text());
  const moto::VehicleParams s = moto::io::load_vehicle(moto::test::source_path("data/vehicles/gsxr1000.toml"));
  // l_r, h, eps are typed in both files; l_f = wheelbase - l_r is one subtraction.
  MOTO_CHECK_CLOSE(d.l_r, s.l_r, kIdentity, "l_r");
  MOTO_CHECK_CLOSE(d.h, s.h, kIdentity, "h");
  MOTO_CHECK_CLOSE(d.l_f, s.l_f, kIdentity, "l_f");
  BOOST_TEST(d.eps == s.eps);
  // The offsets agree at the file's stated precision (the shipped c, s put the front wheel centre
  // 3e-5 m from (l_f, R_f); the derivation puts it there exactly).
  MOTO_CHECK_CLOSE(d.a, s.a, kStatedPrecision, "a");
  MOTO_CHECK_CLOSE(d.c, s.c, kStatedPrecision, "c");
  MOTO_CHECK_CLOSE(d.s, s.s, kStatedPrecision, "s");
  MOTO_CHECK_CLOSE(d.e, s.e, kStatedPrecision, "e");
  MOTO_CHECK_CLOSE(d.f, s.f, kStatedPrecision, "f");
  BOOST_TEST(d.load_warnings.empty());
  BOOST_TEST(s.load_warnings.empty());
}

BOOST_AUTO_TEST_CASE(derived_gsxr_has_the_shipped_mass_matrix_to_the_stated_precision) {
  // `moto vehicle` of the two files agrees line for line but in the upright mass matrix
  // (cli_vehicle_derived). Its entries are sums of m_i r_i r_j over the front bodies (G_f, R_f:
  // 31.24 kg) with lever arms below L = 1.5 m; offsets moved by at most d = 5e-5 m (stated
  // precision) move an entry by at most 2 (m_f + m_Rf) L d = 4.7e-3 (kg, kg m, kg m^2).
  const moto::VehicleParams d = load_text(derived_text());
  const moto::VehicleParams s = moto::io::load_vehicle(moto::test::source_path("data/vehicles/gsxr1000.toml"));
  const moto::Vec7<double> zero = moto::Vec7<double>::Zero();
  const Eigen::Matrix<double, 4, 1> F = Eigen::Matrix<double, 4, 1>::Zero();
  const moto::ModelConfig cfg;
  const auto M = [&](const moto::VehicleParams& p) {
    return moto::evaluate_model<double>(p, cfg, zero, zero, F, moto::Input::Zero().eval()).M;
  };
  const double bound = 2.0 * (s.front_assembly.mass + s.front_wheel.body.mass) * 1.5 * 5e-5;
  BOOST_TEST((M(d) - M(s)).cwiseAbs().maxCoeff() <= bound);
}

BOOST_AUTO_TEST_CASE(derivation_places_the_bodies_where_measured) {
  // The derived offsets, put through the model's own Table 0 kinematics (body_poses), give back
  // every measured quantity: front wheel centre at (l_f, 0, R_f), the trail, G_f.
  const moto::VehicleParams p = load_text(derived_text());
  const moto::UprightGeometry g = moto::upright_geometry(p);
  MOTO_CHECK_CLOSE(g.p_VCf_V.x(), p.l_f, kIdentity, "front wheel centre x");
  MOTO_CHECK_CLOSE(g.p_VCf_V.z(), p.front_wheel.radius, kIdentity, "front wheel centre height = R_f");
  MOTO_CHECK_CLOSE(g.wheelbase, 1.370, kIdentity, "wheelbase");
  MOTO_CHECK_CLOSE(g.trail, 0.0965, kIdentity, "trail");
  const moto::BodyPoses<double> P = moto::body_poses<double>(p, moto::Vec7<double>::Zero().eval());
  MOTO_CHECK_CLOSE(P.p_OBcm_O[moto::kFrontAssembly].x() + p.l_r, 1.394682, kIdentity, "G_f ahead of the rear contact");
  MOTO_CHECK_CLOSE(P.p_OBcm_O[moto::kFrontAssembly].z(), 0.541885, kIdentity, "G_f height");
  MOTO_CHECK_CLOSE(P.p_OBcm_O[moto::kRearBody].z(), 0.5712, kIdentity, "G_r height");
}

BOOST_AUTO_TEST_CASE(derive_inverts_measured_geometry) {
  // A self-consistent vehicle (front wheel centre exactly at (l_f, 0, R_f)): measured -> Table 0
  // gives back all nine offsets.
  moto::VehicleParams p = moto::io::load_vehicle(moto::test::source_path("data/vehicles/gsxr1000.toml"));
  const moto::UprightGeometry g = moto::upright_geometry(p);
  p.l_f = g.p_VCf_V.x();
  p.front_wheel.radius = g.p_VCf_V.z();
  moto::VehicleParams q = p;
  moto::io::derive_table0(moto::io::measured_geometry(p), p.front_wheel.radius, q);
  for (const auto& [x, y, name] : std::initializer_list<Row>{{p.l_f, q.l_f, "l_f"}, {p.l_r, q.l_r, "l_r"}, {p.h, q.h, "h"},
                                                           {p.a, q.a, "a"}, {p.c, q.c, "c"}, {p.s, q.s, "s"},
                                                           {p.e, q.e, "e"}, {p.f, q.f, "f"}, {p.eps, q.eps, "eps"}})
    MOTO_CHECK_CLOSE(y, x, kIdentity, name);
}

BOOST_AUTO_TEST_CASE(fork_offset_is_the_same_as_its_trail) {
  // c is the fork offset (eq. (G4)); giving fork_offset = c instead of the trail derives the same.
  const moto::VehicleParams t = load_text(derived_text());
  std::ostringstream offset;
  offset.precision(17);
  offset << "fork_offset = " << t.c;
  const moto::VehicleParams f = load_text(replace_once(derived_text(), "trail = 0.0965", offset.str()));
  for (const auto& [x, y, name] :
       std::initializer_list<Row>{{t.a, f.a, "a"}, {t.c, f.c, "c"}, {t.s, f.s, "s"}, {t.e, f.e, "e"}, {t.f, f.f, "f"}})
    MOTO_CHECK_CLOSE(y, x, kIdentity, name);
}

BOOST_AUTO_TEST_CASE(geometry_from_refusals) {
  expect_refusal(replace_once(derived_text(), "wheelbase = 1.370", "fork_offset = 0.03\nwheelbase = 1.370"), "geometry_from.trail",
                 {"fork_offset", "exactly one"});
  expect_refusal(replace_once(derived_text(), "trail = 0.0965", ""), "geometry_from.trail", {"missing"});
  expect_refusal(replace_once(derived_text(), "trail = 0.0965", "trail = -0.06"), "geometry_from.trail", {"-0.06", "-0.05"});
  expect_refusal(replace_once(derived_text(), "rear_body_com_x = 0.643", "rear_body_com_x = 1.5"),
                 "geometry_from.rear_body_com_x", {"1.5", "(0, 1.37)"});
  expect_refusal(derived_text() + "\n[geometry]\nl_f = 0.727\n", "geometry", {"exactly one"});
  const std::string t = shipped_text();
  const auto a = t.find("\n[geometry]\n"), b = t.find("\n[rear_body]\n");
  expect_refusal(t.substr(0, a) + t.substr(b), "geometry", {"[geometry_from]"});
}

BOOST_AUTO_TEST_CASE(consistency_refusals_name_both_numbers_and_the_bound) {
  // Front wheel centre of gsxr1000.toml: (0.726966, 0, 0.28196) m.
  expect_refusal(replace_once(shipped_text(), "radius = 0.282", "radius = 0.300"), "front_wheel.radius",
                 {"0.3 m", "0.28196", "0.01 m"});
  expect_refusal(replace_once(shipped_text(), "l_f = 0.727", "l_f = 0.75"), "geometry.l_f", {"0.75 m", "0.726966", "0.01 m"});
  // a + c kept at 0.7788 (the wheel stays put) while a moves the steering axis back: trail -0.08 m.
  std::string back = replace_once(shipped_text(), "a = 0.7523", "a = 0.59104");
  expect_refusal(replace_once(back, "c = 0.0265", "c = 0.18776"), "geometry.a", {"trail -0.0799", "-0.05 m"});
  expect_refusal(replace_once(shipped_text(), "f = 0.1893", "f = -0.7"), "geometry.f", {"height -0."});
}

BOOST_AUTO_TEST_CASE(consistency_warnings_load_and_say_why) {
  const moto::VehicleParams r = load_text(replace_once(shipped_text(), "radius = 0.282", "radius = 0.285"));
  BOOST_REQUIRE_EQUAL(r.load_warnings.size(), 1u);
  BOOST_TEST(contains(r.load_warnings[0], "warning: "));
  BOOST_TEST(contains(r.load_warnings[0], "front_wheel.radius: front wheel radius 0.285 m"));
  BOOST_TEST(contains(r.load_warnings[0], "warned beyond 0.001 m"));
  const moto::VehicleParams l = load_text(replace_once(shipped_text(), "l_f = 0.727", "l_f = 0.73"));
  BOOST_REQUIRE_EQUAL(l.load_warnings.size(), 1u);
  BOOST_TEST(contains(l.load_warnings[0], "geometry.l_f: l_f 0.73 m"));
  std::string back = replace_once(shipped_text(), "a = 0.7523", "a = 0.64585");
  const moto::VehicleParams t = load_text(replace_once(back, "c = 0.0265", "c = 0.13295"));
  BOOST_REQUIRE_EQUAL(t.load_warnings.size(), 1u);
  BOOST_TEST(contains(t.load_warnings[0], "geometry.a: trail -0.0199"));
}

BOOST_AUTO_TEST_CASE(shipped_vehicles_pass_silently) {
  for (const char* f : {"data/vehicles/gsxr1000.toml", "data/vehicles/gsxr1000_paper.toml"})
    BOOST_TEST(moto::io::load_vehicle(moto::test::source_path(f)).load_warnings.empty(), f);
}

BOOST_AUTO_TEST_CASE(realistic_companion_resolves_against_the_vehicle_file) {
  const moto::VehicleParams p = moto::io::load_vehicle(moto::test::source_path("data/vehicles/gsxr1000.toml"));
  BOOST_TEST(fs::equivalent(p.realistic_file, moto::test::source_path("data/vehicles/gsxr1000_realistic.toml")));
  BOOST_TEST(moto::io::load_vehicle(moto::test::source_path("data/vehicles/gsxr1000_paper.toml")).realistic_file.empty());
  // Relative to the vehicle file's directory, whatever the working directory.
  TempVehicle v(shipped_text());
  BOOST_TEST(fs::path(moto::io::load_vehicle(v.path).realistic_file) == v.dir / "gsxr1000_realistic.toml");
  expect_refusal(replace_once(shipped_text(), "file = \"gsxr1000_realistic.toml\"", "file = 3"), "realistic.file", {});
}
