// The danger library's path shapes (moto/rider/path.hpp; docs/danger.md "Scenario keys"): the
// clothoid turn entry and the slalom, checked against their closed forms, and their scenario keys.
#define BOOST_TEST_MODULE danger_path_shapes_test
#include <boost/test/unit_test.hpp>

#include <cmath>
#include <string>

#include "moto/estimator/units.hpp"
#include "moto/io/input_error.hpp"
#include "moto/rider/path.hpp"
#include "moto/rider/scenario.hpp"
#include "test_paths.hpp"

using namespace moto;
using namespace moto::rider;

namespace {
// Round-off bound of the geometry: positions ~1e2 m and Gauss-Legendre quadrature of an entire
// integrand (error far below 1e-12 m per metre, clothoid_turn_path.cpp), so 1e-9 m / 1e-9 1/m
// is round-off with a margin of 1e3.
constexpr double kGeomTol = 1e-9;

std::string scenario(const std::string& manoeuvre) {
  return "[scenario]\nname = \"t\"\nvehicle = \"data/vehicles/gsxr1000.toml\"\nspeed_kph = 72.0\nduration = 4.0\n"
         "sample_rate = 200.0\n[manoeuvre]\n" +
         manoeuvre;
}
}  // namespace

BOOST_AUTO_TEST_CASE(clothoid_curvature_ramps_then_holds) {
  const double xe = 40.0, R = 50.0, L = 30.0;
  for (int dir : {1, -1}) {
    const auto p = make_clothoid_turn_path(xe, R, dir, L);
    BOOST_TEST(std::abs(evaluate(*p, xe - 1.0).curvature) < kGeomTol);  // straight before the entry
    for (double u : {0.0, 7.5, 15.0, 29.999}) {  // kappa = dir u / (R L) along the clothoid
      const PathPoint q = evaluate(*p, xe + u);
      BOOST_TEST(std::abs(q.curvature - dir * u / (R * L)) < kGeomTol);
      BOOST_TEST(std::abs(q.heading - dir * u * u / (2.0 * R * L)) < kGeomTol);  // h = int kappa
      BOOST_TEST(std::abs(q.speed - 1.0) < kGeomTol);  // station = path length
    }
    // The circle: constant curvature, continuous position and heading at the clothoid's end.
    const PathPoint a = evaluate(*p, xe + L - 1e-7), b = evaluate(*p, xe + L + 1e-7);
    BOOST_TEST((a.c - b.c).norm() < 1e-6);  // 2e-7 m of path apart
    BOOST_TEST(std::abs(a.heading - b.heading) < 1e-8);
    BOOST_TEST(std::abs(evaluate(*p, xe + L + 40.0).curvature - dir / R) < kGeomTol);
    // A point of the circle is R from its centre, c_end + dir R n_end.
    const PathPoint e = evaluate(*p, xe + L);
    const Eigen::Vector2d centre = e.c + dir * R * Eigen::Vector2d(-std::sin(e.heading), std::cos(e.heading));
    for (double s : {10.0, 100.0, 300.0}) BOOST_TEST(std::abs((evaluate(*p, xe + L + s).c - centre).norm() - R) < kGeomTol);
  }
  // The clothoid's end point against its Fresnel series, t = L / (2 R) = 0.3 the end heading:
  // x = L (1 - t^2/10 + t^4/216 - t^6/9360), y = L (t/3 - t^3/42 + t^5/1320 - t^7/75600); the first
  // terms left out, L t^8/685440 = 3e-9 m and L t^9/6894720 = 1e-11 m, are below the 1e-7 m asked.
  const auto p = make_clothoid_turn_path(0.0, R, 1, L);
  const double th = L / (2.0 * R);
  const Eigen::Vector2d c = evaluate(*p, L).c;
  BOOST_TEST(std::abs(c.x() - L * (1.0 - th * th / 10.0 + std::pow(th, 4) / 216.0 - std::pow(th, 6) / 9360.0)) < 1e-7);
  BOOST_TEST(std::abs(c.y() - L * (th / 3.0 - std::pow(th, 3) / 42.0 + std::pow(th, 5) / 1320.0 -
                                   std::pow(th, 7) / 75600.0)) < 1e-7);
  // Entry length 0 is the curvature step of make_turn_path.
  BOOST_TEST(std::abs(evaluate(*make_clothoid_turn_path(0.0, R, 1, 0.0), 1e-6).curvature - 1.0 / R) < kGeomTol);
}

BOOST_AUTO_TEST_CASE(slalom_is_c2_and_periodic) {
  const double xs = 20.0, lambda = 40.0, d = 2.0;
  const auto p = make_slalom_path(xs, lambda, d);
  BOOST_TEST(std::abs(evaluate(*p, xs).c.y()) < kGeomTol);
  // Gates: y = d at odd half-waves, 0 at even ones; slope and curvature zero there (C2).
  for (int n = 0; n <= 6; ++n) {
    const PathSample s = p->sample(xs + n * lambda / 2.0);
    BOOST_TEST(std::abs(s.c.y() - (n % 2 ? d : 0.0)) < kGeomTol);
    BOOST_TEST(std::abs(s.dc.y()) < kGeomTol);
    BOOST_TEST(std::abs(s.ddc.y()) < kGeomTol);
  }
  // Periodic in lambda; y'' peaks at d (10/sqrt 3) / (lambda/2)^2 at f = 1/2 -+ 1/(2 sqrt 3).
  BOOST_TEST(std::abs(p->sample(xs + 7.3).c.y() - p->sample(xs + 7.3 + lambda).c.y()) < kGeomTol);
  const double f = 0.5 - 0.5 / std::sqrt(3.0);
  BOOST_TEST(std::abs(p->sample(xs + f * lambda / 2.0).ddc.y() - d * (10.0 / std::sqrt(3.0)) / std::pow(lambda / 2.0, 2)) <
             kGeomTol);
  BOOST_TEST(std::abs(p->sample(xs + lambda / 2.0 + f * lambda / 2.0).ddc.y() +
                      d * (10.0 / std::sqrt(3.0)) / std::pow(lambda / 2.0, 2)) < kGeomTol);
}

BOOST_AUTO_TEST_CASE(scenario_keys_build_the_shapes_and_refuse_bad_values) {
  const std::string base = test::source_path("scenarios");
  const Scenario a = load_scenario_from_string(
      scenario("type = \"turn\"\nentry_time = 1.0\nentry_duration = 1.5\nradius = 60.0\ndirection = \"left\"\n"), "a.toml",
      base);
  BOOST_TEST(a.turn.entry_duration == 1.5);
  // v0 = 20 m/s: the clothoid is 30 m long from x = 20 m.
  BOOST_TEST(std::abs(evaluate(*rider_target(a).path, 35.0).curvature - 15.0 / (60.0 * 30.0)) < kGeomTol);
  const Scenario b =
      load_scenario_from_string(scenario("type = \"slalom\"\nstart_time = 1.0\noffset = 2.0\nperiod = 3.0\n"), "b.toml", base);
  BOOST_TEST((b.type == ManoeuvreType::slalom));
  BOOST_TEST(std::string(io::to_string(b.type)) == "slalom");
  BOOST_TEST(std::abs(rider_target(b).path->sample(20.0 + 30.0).c.y() - 2.0) < kGeomTol);  // first gate, half of 60 m on
  // A clothoid longer than 2 radius, a slalom past 45 deg of lean, a zero offset: one InputError naming the key.
  auto refused = [&](const std::string& m, const std::string& key) {
    try {
      load_scenario_from_string(scenario(m), "x.toml", base);
    } catch (const InputError& e) {
      return std::string(e.what()).find(key) != std::string::npos;
    }
    return false;
  };
  BOOST_TEST(refused("type = \"turn\"\nentry_time = 1.0\nentry_duration = 7.0\nradius = 60.0\ndirection = \"left\"\n",
                     "entry_duration"));
  BOOST_TEST(refused("type = \"slalom\"\nstart_time = 1.0\noffset = 2.0\nperiod = 1.0\n", "period"));
  BOOST_TEST(refused("type = \"slalom\"\nstart_time = 1.0\noffset = 0.0\nperiod = 3.0\n", "offset"));
}
