// docs/model.md sec. 16, docs/simbody.md: the `paper` data set (Table 1's wheels diag(0, J, 0)) is refused by the plant with one
// clear message naming the body and the reason, before Simbody sees it.
#define BOOST_TEST_MODULE inertia_check_test
#include <boost/test/unit_test.hpp>

#include <cmath>
#include <stdexcept>
#include <string>

#include "moto/io/realistic_params_loader.hpp"
#include "moto/reference_sim/inertia_check.hpp"
#include "moto/simbody/plant.hpp"
#include "moto/simbody/realistic_plant.hpp"
#include "vehicles.hpp"

namespace {
std::string message_of(const moto::VehicleParams& p) {
  try {
    moto::sim::Plant plant(p);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return {};
}
bool contains(const std::string& s, const char* part) { return s.find(part) != std::string::npos; }
}  // namespace

BOOST_AUTO_TEST_CASE(paper_data_set_refused_with_body_and_reason) {
  const moto::VehicleParams& p = moto::test::gsxr1000_paper();
  BOOST_TEST(!p.has_rigid_body_inertias());
  const std::string msg = message_of(p);
  BOOST_TEST_MESSAGE("message: " << msg);
  BOOST_REQUIRE(!msg.empty());
  // The first offending body in the order G_r, R_r, G_f, R_f is the rear wheel.
  BOOST_TEST(contains(msg, "R_r (rear wheel)"));
  BOOST_TEST(contains(msg, "not a rigid-body inertia"));
  BOOST_TEST(contains(msg, "triangle inequality"));
  BOOST_TEST(contains(msg, "gsxr1000_paper.toml"));  // says which file
  BOOST_TEST(contains(msg, "diag(J/2, J, J/2)"));    // and the remedy
  BOOST_TEST(msg.find('\n') == std::string::npos);   // one line
}

BOOST_AUTO_TEST_CASE(each_wheel_named_when_it_alone_is_wrong) {
  moto::VehicleParams p = moto::test::gsxr1000();
  p.front_wheel.body.I_Bcm_B = Eigen::Vector3d(0.0, 0.484, 0.0).asDiagonal();
  const std::string msg = message_of(p);
  BOOST_TEST(contains(msg, "R_f (front wheel)"));
  BOOST_TEST(contains(msg, "0.484"));
}

BOOST_AUTO_TEST_CASE(negative_moment_and_asymmetry_explained) {
  Eigen::Matrix3d I = Eigen::Vector3d(1.0, 1.0, 1.0).asDiagonal();
  BOOST_TEST(moto::sim::explain_inertia_defect(I).empty());
  I(0, 2) = 0.1;  // not symmetric
  BOOST_TEST(contains(moto::sim::explain_inertia_defect(I), "not symmetric"));
  moto::VehicleParams p = moto::test::gsxr1000();
  p.front_assembly.I_Bcm_B(2, 2) = -0.5;
  BOOST_TEST(contains(message_of(p), "G_f (front assembly)"));
}

BOOST_AUTO_TEST_CASE(default_data_set_accepted) {
  BOOST_CHECK_NO_THROW(moto::sim::Plant{moto::test::gsxr1000()});
}

// The matched plant honours a crown radius (docs/reference_sim.md, "Round tyres") and refuses one
// outside [0, R) naming the key. The realistic plant takes its tyres from its own file: a crown on its
// vehicle would be silently dropped, so each wheel's key is refused by name, in one line.
BOOST_AUTO_TEST_CASE(crown_radius_matched_honours_realistic_refuses_naming_the_wheel) {
  BOOST_CHECK_NO_THROW(moto::sim::Plant{moto::test::gsxr1000_round()});
  for (const bool front : {true, false}) {
    moto::VehicleParams p = moto::test::gsxr1000();
    (front ? p.front_wheel : p.rear_wheel).crown_radius = 0.06;
    std::string msg;
    try {
      moto::sim::require_no_vehicle_crown(p);
    } catch (const std::runtime_error& e) {
      msg = e.what();
    }
    BOOST_TEST_MESSAGE("message: " << msg);
    BOOST_TEST(contains(msg, front ? "front_wheel.crown_radius = 0.06 m" : "rear_wheel.crown_radius = 0.06 m"));
    BOOST_TEST(contains(msg, "realistic plant"));
    BOOST_TEST(msg.find('\n') == std::string::npos);
    // Outside [0, R): not below the wheel's radius, negative, NaN. One line naming the vehicle, the key,
    // the value and the allowed range.
    for (const double r_c : {0.3, -0.01, std::nan("")}) {
      (front ? p.front_wheel : p.rear_wheel).crown_radius = r_c;
      const std::string key = front ? "front_wheel.crown_radius = " : "rear_wheel.crown_radius = ";
      try {
        moto::sim::Plant plant(p);
        BOOST_FAIL("crown radius " << r_c << " m accepted");
      } catch (const std::invalid_argument& e) {
        const std::string m = e.what();
        BOOST_TEST_MESSAGE("message: " << m);
        BOOST_TEST(contains(m, (key + (r_c == 0.3 ? "0.3 m" : r_c < 0.0 ? "-0.01 m" : "nan m")).c_str()));
        BOOST_TEST(contains(m, "; allowed: [0, radius = "));
        BOOST_TEST(contains(m, ("vehicle '" + p.name + "'").c_str()));
        BOOST_TEST(m.find('\n') == std::string::npos);
      }
    }
  }
  BOOST_CHECK_NO_THROW(moto::sim::require_no_vehicle_crown(moto::test::gsxr1000()));
}

// Where the refusal is wired: a RealisticPlant built from a crowned vehicle (its companion file loaded
// as the realistic runs load it) refuses in one line naming the wheel's key and value; the same vehicle
// without crowns builds.
BOOST_AUTO_TEST_CASE(realistic_plant_refuses_a_crowned_vehicle) {
  const std::string companion = moto::test::source_path("data/vehicles/gsxr1000_realistic.toml");
  BOOST_CHECK_NO_THROW(moto::sim::RealisticPlant{moto::sim::load_realistic_params(companion, moto::test::gsxr1000())});
  std::string msg;
  try {
    moto::sim::RealisticPlant plant(moto::sim::load_realistic_params(companion, moto::test::gsxr1000_round()));
  } catch (const std::runtime_error& e) {
    msg = e.what();
  }
  BOOST_TEST_MESSAGE("message: " << msg);
  BOOST_TEST(contains(msg, "front_wheel.crown_radius = 0.06 m"));
  BOOST_TEST(msg.find('\n') == std::string::npos);
}

BOOST_AUTO_TEST_CASE(unsupported_profiles_refused) {
  BOOST_CHECK_THROW(moto::sim::Plant(moto::test::gsxr1000(), moto::ModelConfig::paper()), std::invalid_argument);
}
