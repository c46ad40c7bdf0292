// The rider's side of a scenario (moto/rider/scenario.hpp): the [rider] keys over RiderOptions'
// defaults, the scenario's sample rate, and the target path of a manoeuvre. The file format
// itself is tests/io/scenario_test.
#define BOOST_TEST_MODULE scenario_rider
#include <boost/test/unit_test.hpp>

#include "check_close.hpp"
#include "test_paths.hpp"

#include "moto/estimator/units.hpp"
#include "moto/rider/scenario.hpp"

#include <fstream>
#include <sstream>
#include <string>

using namespace moto;
using namespace moto::rider;
using moto::test::Tol;

namespace {

const Tol kExact{1e-15, 0.0};  // typed values: parsing round-off only

std::string lane_change_text() {
  std::ifstream in(test::source_path("scenarios/lane_change_100kph.toml"));
  BOOST_REQUIRE(in);
  std::ostringstream os;
  os << in.rdbuf();
  return os.str();
}

Scenario load_text(const std::string& text) {
  return load_scenario_from_string(text, "edited.toml", test::source_path("scenarios"));
}

}  // namespace

BOOST_AUTO_TEST_CASE(lane_change_target) {
  const Scenario s = load_scenario(test::source_path("scenarios/lane_change_100kph.toml"));
  MOTO_CHECK_CLOSE(s.rider.sample_rate, 100.0, kExact, "rider sample rate follows the scenario");
  // Path: the offset starts at x = v0 * 1 s and is complete at x = v0 * 4 s.
  const RiderTarget t = rider_target(s);
  MOTO_CHECK_CLOSE(evaluate(*t.path, s.speed * 1.0).c.y(), 0.0, (Tol{0, 1e-15}), "start of lane change");
  MOTO_CHECK_CLOSE(evaluate(*t.path, s.speed * 4.0).c.y(), 3.5, (Tol{0, 1e-12}), "end of lane change");
}

BOOST_AUTO_TEST_CASE(turn_target) {
  const Scenario b = load_scenario(test::source_path("scenarios/turn_50m.toml"));
  MOTO_CHECK_CLOSE(evaluate(*rider_target(b).path, b.speed * 2.0).curvature, 1.0 / 50.0, (Tol{1e-12, 0}),
                   "left turn: curvature > 0 after the entry");
}

BOOST_AUTO_TEST_CASE(rider_table_over_defaults) {
  const RiderOptions d;  // the defaults
  // No [rider] table: the defaults untouched, bitwise.
  const Scenario n = load_text(lane_change_text());
  BOOST_CHECK(n.rider.heading_error_scale == d.heading_error_scale);
  BOOST_CHECK(n.rider.roll_error_scale == d.roll_error_scale);
  BOOST_CHECK(n.rider.preview_time == d.preview_time);
  // A [rider] table: given keys (deg at the edge, rad inside); absent angle keys take the default
  // through the same deg round trip as the file's values.
  const Scenario s = load_text(lane_change_text() + "\n[rider]\npreview_time = 0.25\nheading_error_scale_deg = 10.0\n");
  MOTO_CHECK_CLOSE(s.rider.preview_time, 0.25, kExact, "preview");
  MOTO_CHECK_CLOSE(s.rider.heading_error_scale, 10.0 * units::kPi / 180.0, kExact, "deg at the edge, rad inside");
  BOOST_CHECK(s.rider.roll_error_scale == d.roll_error_scale / units::kDeg * units::kDeg);
  BOOST_CHECK(s.rider.steer_torque_limit == d.steer_torque_limit);
  BOOST_CHECK(s.rider.sample_rate == 100.0);
}
