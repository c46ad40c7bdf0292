// Tests of the observer export/import (estimator/io/src/gain_io.cpp, gain_header.cpp,
// json_reader.cpp): JSON round trip bit for bit, schedule round trip, C header contents, loader
// refusals.
#define BOOST_TEST_MODULE gain_io_test
#include <boost/test/unit_test.hpp>

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <regex>
#include <sstream>

#include "check_close.hpp"
#include "moto/estimator/observer/observer.hpp"
#include "moto/estimator/units.hpp"
#include "moto/io/gain_io.hpp"
#include "moto/io/sensor_loader.hpp"
#include "moto/io/vehicle_hash.hpp"
#include "vehicles.hpp"

using namespace moto;
using moto::test::Tol;
namespace fs = std::filesystem;

namespace {
constexpr double kV80 = units::kph_to_mps(80.0);

const obs::ObserverDesign& imu80() {
  static const obs::ObserverDesign d = obs::design_observer(
      test::gsxr1000(), ModelConfig{}, io::load_sensor_set(test::source_path("data/sensors/imu.toml")), kV80);
  return d;
}

fs::path temp_dir() {
  const fs::path d = fs::temp_directory_path() / ("moto_gain_io_test_" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::ostringstream os;
  os << in.rdbuf();
  return os.str();
}

void check_same(const obs::ObserverDesign& a, const obs::ObserverDesign& b) {
  // Shortest round-trip decimal form: every double comes back identical (== on matrices).
  BOOST_CHECK_EQUAL(a.speed, b.speed);
  BOOST_CHECK(a.X_star == b.X_star);
  BOOST_CHECK(a.u_star == b.u_star);
  BOOST_CHECK(a.y_star == b.y_star);
  BOOST_CHECK(a.A == b.A);
  BOOST_CHECK(a.B == b.B);
  BOOST_CHECK(a.C == b.C);
  BOOST_CHECK(a.D == b.D);
  BOOST_CHECK(a.Q == b.Q);
  BOOST_CHECK(a.R == b.R);
  BOOST_CHECK(a.G == b.G);
  BOOST_CHECK(a.P == b.P);
  BOOST_CHECK_EQUAL(a.riccati_residual, b.riccati_residual);
  BOOST_CHECK(a.observer_eigenvalues == b.observer_eigenvalues);
  BOOST_CHECK(a.undetectable_states == b.undetectable_states);
  BOOST_CHECK(a.undetectable_eigenvalues == b.undetectable_eigenvalues);
  BOOST_CHECK_EQUAL(a.sensors.name, b.sensors.name);
  BOOST_REQUIRE_EQUAL(a.sensors.size(), b.sensors.size());
  for (int i = 0; i < a.sensors.size(); ++i) {
    BOOST_CHECK(a.sensors.channels[i].channel == b.sensors.channels[i].channel);
    BOOST_CHECK_EQUAL(a.sensors.channels[i].noise_density, b.sensors.channels[i].noise_density);
  }
  BOOST_CHECK(a.sensors.p_GrS_Gr == b.sensors.p_GrS_Gr);
  BOOST_CHECK(a.cfg.formulation == b.cfg.formulation);
  BOOST_CHECK(a.cfg.profile == b.cfg.profile);
  BOOST_CHECK_EQUAL(a.vehicle_name, b.vehicle_name);
  BOOST_REQUIRE_EQUAL(a.discrete.has_value(), b.discrete.has_value());
  if (a.discrete) {
    BOOST_CHECK_EQUAL(a.discrete->dt, b.discrete->dt);
    BOOST_CHECK(a.discrete->Ad == b.discrete->Ad);
    BOOST_CHECK(a.discrete->Bd == b.discrete->Bd);
    BOOST_CHECK(a.discrete->L == b.discrete->L);
    BOOST_CHECK(a.discrete->L_predictor == b.discrete->L_predictor);
    BOOST_CHECK(a.discrete->eigenvalues == b.discrete->eigenvalues);
    BOOST_CHECK_EQUAL(a.discrete->riccati_residual, b.discrete->riccati_residual);
    BOOST_CHECK_EQUAL(a.discrete->detectable, b.discrete->detectable);
    BOOST_CHECK_EQUAL(a.discrete->detectable_reduced, b.discrete->detectable_reduced);
  }
}
}  // namespace

BOOST_AUTO_TEST_CASE(json_round_trip_is_exact) {
  const fs::path f = temp_dir() / "gain.json";
  io::write_gain_json(f.string(), imu80());
  const obs::ObserverDesign back = io::load_gain_json(f.string());
  check_same(imu80(), back);
  // Required keys are present with the documented shapes.
  const std::string text = slurp(f);
  for (const char* key : {"\"riccati_residual\"", "\"observer_eigenvalues\"", "\"undetectable_states\"", "\"G\"",
                          "\"X_star\"", "\"u_star\"", "\"y_star\"", "\"Ad\"", "\"Bd\"", "\"L\""})
    BOOST_CHECK_MESSAGE(text.find(key) != std::string::npos, "missing key " << key);
  BOOST_CHECK(text.find("\"psi\"") != std::string::npos);
  // A discrete observer built from the loaded file behaves like one from the original design.
  auto o1 = obs::make_discrete_observer(imu80());
  auto o2 = obs::make_discrete_observer(back);
  const Eigen::VectorXd y = imu80().y_star + Eigen::VectorXd::Constant(imu80().outputs(), 0.01);
  for (int k = 0; k < 10; ++k) {
    o1->update({k * imu80().discrete->dt, imu80().u_star, y});
    o2->update({k * imu80().discrete->dt, imu80().u_star, y});
  }
  BOOST_CHECK(o1->estimate() == o2->estimate());
  fs::remove_all(f.parent_path());
}

BOOST_AUTO_TEST_CASE(schedule_round_trip) {
  obs::DesignOptions o;
  o.rate_hz = 0.0;
  const obs::GainSchedule s = obs::design_schedule(test::gsxr1000(), ModelConfig{},
                                                   io::load_sensor_set(test::source_path("data/sensors/paper.toml")),
                                                   {units::kph_to_mps(50.0), units::kph_to_mps(100.0)}, {}, o);
  const fs::path f = temp_dir() / "schedule.json";
  io::write_schedule_json(f.string(), s);
  const obs::GainSchedule back = io::load_schedule_json(f.string());
  BOOST_REQUIRE_EQUAL(back.designs.size(), 2u);
  for (std::size_t k = 0; k < 2; ++k) check_same(s.designs[k], back.designs[k]);
  fs::remove_all(f.parent_path());
}

BOOST_AUTO_TEST_CASE(loader_refuses_bad_files_naming_the_key) {
  const std::string good = io::gain_json(imu80());
  auto refuse = [](const std::string& text, const std::string& needle) {
    bool thrown = false;
    try {
      io::parse_gain_json(text, "g.json");
    } catch (const InputError& e) {
      thrown = true;
      BOOST_CHECK_MESSAGE(std::string(e.what()).find(needle) != std::string::npos, e.what());
      BOOST_CHECK_EQUAL(e.file(), "g.json");
    }
    BOOST_CHECK_MESSAGE(thrown, "not refused: " << needle);
  };
  refuse("{ not json", "JSON syntax error");
  refuse(std::regex_replace(good, std::regex("\"moto.observer_gain\""), "\"other\""), "format");
  // G with a row dropped: wrong shape.
  const std::string no_g = std::regex_replace(good, std::regex("\"G\":"), "\"G_renamed\":");
  refuse(no_g, "G: missing required key");
  refuse(std::regex_replace(good, std::regex("\"wheel_speed_rear\""), "\"wheel_speed_middle\""),
         "unknown sensor channel");
}

// Range checks of the numbers read (rates, counts, speeds) and JSON number overflow: each refusal
// names the file and the key; 1e300 iterations is refused as a non-integer, never cast to int.
BOOST_AUTO_TEST_CASE(loader_refuses_out_of_range_numbers) {
  const std::string good = io::gain_json(imu80());
  auto refuse = [](const std::string& text, const std::string& needle) {
    try {
      io::parse_gain_json(text, "g.json");
      BOOST_ERROR("not refused: " << needle);
    } catch (const InputError& e) {
      BOOST_CHECK_MESSAGE(std::string(e.what()).find(needle) != std::string::npos, e.what());
      BOOST_CHECK_EQUAL(e.file(), "g.json");
    }
  };
  const auto set = [&](const std::string& key, const std::string& value) {
    return std::regex_replace(good, std::regex("\"" + key + "\": [^,\n]+"), "\"" + key + "\": " + value);
  };
  refuse(set("equilibrium_iterations", "1e300"), "equilibrium_iterations");
  refuse(set("equilibrium_iterations", "2.0"), "equilibrium_iterations");
  refuse(set("equilibrium_iterations", "-1"), "equilibrium_iterations");
  refuse(set("rate_hz", "0"), "rate_hz");
  refuse(set("rate_hz", "-200"), "rate_hz");
  refuse(set("speed", "1e9"), "speed");
  refuse(set("riccati_residual", "1e400"), "JSON number out of range");
  // A gain entry of 1e308 parses (finite) but is refused by every writer's finite check once
  // it overflows a result; a NaN in a design is refused before writing, naming the key.
  obs::ObserverDesign d = imu80();
  d.G(3, 1) = std::numeric_limits<double>::quiet_NaN();
  try {
    io::require_finite_design("out.json", d);
    BOOST_ERROR("NaN in G accepted");
  } catch (const InputError& e) {
    BOOST_CHECK_MESSAGE(std::string(e.what()).find("G[3][1]") != std::string::npos, e.what());
  }
}

BOOST_AUTO_TEST_CASE(c_header_holds_the_arrays_with_units) {
  const obs::ObserverDesign& d = imu80();
  const std::string h = io::gain_header(d, "BIKE");
  for (const char* s : {"#ifndef BIKE_GAIN_H", "#define BIKE_NX 14", "#define BIKE_NU 4", "#define BIKE_NY 8",
                        "static const double BIKE_G[14][8]", "static const double BIKE_X_STAR[14]",
                        "static const double BIKE_AD[14][14]", "static const double BIKE_L[14][8]",
                        "static const double BIKE_PHI[14][14]", "static const double BIKE_DT", "/* psi [rad] */",
                        "F_ry [N]", "wheel_speed_rear [rad/s]", "#endif"})
    BOOST_CHECK_MESSAGE(h.find(s) != std::string::npos, "header lacks '" << s << "'");
  // Parse the G block back: %.17g round-trips doubles exactly.
  const std::size_t at = h.find("static const double BIKE_G[14][8] = {");
  BOOST_REQUIRE(at != std::string::npos);
  std::istringstream is(h.substr(at));
  std::string line;
  std::getline(is, line);  // declaration
  for (int i = 0; i < 14; ++i) {
    std::getline(is, line);
    const std::string body = line.substr(line.find('{') + 1, line.find('}') - line.find('{') - 1);
    std::istringstream nums(body);
    std::string tok;
    int j = 0;
    while (std::getline(nums, tok, ',')) {
      BOOST_REQUIRE_LT(j, 8);
      BOOST_CHECK_EQUAL(std::strtod(tok.c_str(), nullptr), d.G(i, j));
      ++j;
    }
    BOOST_CHECK_EQUAL(j, 8);
  }
  BOOST_CHECK_THROW(io::gain_header(d, "BAD PREFIX"), std::invalid_argument);
  // Written atomically to a file.
  const fs::path f = temp_dir() / "gain.h";
  io::write_gain_header(f.string(), d);
  BOOST_CHECK(slurp(f).find("MOTO_OBS_G[14][8]") != std::string::npos);
  fs::remove_all(f.parent_path());
}

// ------------------------------------------------------------------ vehicle hash (vehicle_hash.hpp)

// CRC-64/XZ's published check value (the catalogue's "check" for the ASCII string "123456789"):
// the Boost.CRC parameters are those of the header, not a neighbour (CRC-64/ECMA-182 gives 0x6C40DF5F0B497347).
BOOST_AUTO_TEST_CASE(crc64_xz_check_value) {
  BOOST_CHECK_EQUAL(io::crc64_xz("123456789"), 0x995DC9BBDF1939FAULL);
}

// One line per numeric field: 9 geometry + 2 bodies x 10 + 2 wheels x (10 + 5 + 32 + 3) + 5 =
// 134 (the static_asserts of vehicle_hash.cpp tie this count to sizeof(VehicleParams)).
BOOST_AUTO_TEST_CASE(canonical_text_lists_every_field) {
  const std::string t = io::vehicle_canonical_text(test::gsxr1000());
  BOOST_CHECK_EQUAL(std::count(t.begin(), t.end(), '\n'), 134);
  BOOST_CHECK(t.find("rear_body.mass = 257.06\n") != std::string::npos);
  BOOST_CHECK(t.find("rear_wheel.mfmc.rcy1 = ") != std::string::npos);
  BOOST_CHECK(t.find("K_delta = ") != std::string::npos);
}

// The content decides: another mass (or one ulp of an MF-MC coefficient) changes the hash; the
// name and the file path do not.
BOOST_AUTO_TEST_CASE(hash_follows_content_not_name) {
  const VehicleParams p = test::gsxr1000();
  const std::string h = io::vehicle_hash(p);
  BOOST_CHECK(std::regex_match(h, std::regex("crc64-xz:[0-9a-f]{16}")));
  VehicleParams q = p;
  q.rear_body.mass = 400.0;
  BOOST_CHECK(io::vehicle_hash(q) != h);
  q = p;
  q.front_wheel.mfmc.pky3 = std::nextafter(p.front_wheel.mfmc.pky3, 1e300);
  BOOST_CHECK(io::vehicle_hash(q) != h);
  q = p;
  q.name = "another name";
  q.source_file = "/elsewhere/vehicle.toml";
  BOOST_CHECK_EQUAL(io::vehicle_hash(q), h);
}

// Written by all three writers as the top-level key, read back by read_gain_file_header; a file
// written without it reads "" (an older file).
BOOST_AUTO_TEST_CASE(hash_in_every_gains_format) {
  const fs::path dir = temp_dir();
  const std::string h = io::vehicle_hash(test::gsxr1000());
  io::write_gain_json((dir / "h_gain.json").string(), imu80(), h);
  obs::GainSchedule s;
  s.designs.push_back(imu80());
  io::write_schedule_json((dir / "h_schedule.json").string(), s, h);
  io::write_gain_json((dir / "h_old.json").string(), imu80());
  const io::GainFileHeader g = io::read_gain_file_header((dir / "h_gain.json").string());
  BOOST_CHECK_EQUAL(g.format, "moto.observer_gain");
  BOOST_CHECK_EQUAL(g.vehicle_hash, h);
  const io::GainFileHeader sc = io::read_gain_file_header((dir / "h_schedule.json").string());
  BOOST_CHECK_EQUAL(sc.format, "moto.gain_schedule");
  BOOST_CHECK_EQUAL(sc.vehicle_hash, h);
  BOOST_CHECK_EQUAL(io::read_gain_file_header((dir / "h_old.json").string()).vehicle_hash, "");
  // The hash does not disturb the design: the file with it loads to the same matrices.
  check_same(io::load_gain_json((dir / "h_gain.json").string()), imu80());
}
