// Road friction of the realistic plant (moto/reference_sim/road_friction.hpp, docs/danger.md
// "Road friction"): the MF-MC peak scaling (the force at lambda_mu is lambda_mu times the dry
// force at slips / lambda_mu: peaks scale, slip stiffnesses stay), the smooth transition of a
// patch at the stated place, the scenario keys, and the factor under each tyre in the truth log.
#define BOOST_TEST_MODULE danger_road_friction_test
#include <boost/test/unit_test.hpp>

#include <cmath>

#include "moto/estimator/tyre.hpp"
#include "moto/reference_sim/road_friction.hpp"
#include "moto/rider/scenario.hpp"
#include "moto/runs/realistic_plant.hpp"
#include "test_paths.hpp"
#include "vehicles.hpp"

using namespace moto;

namespace {
// Identities evaluated with the same operations in another order: round-off of O(1e3) N forces.
constexpr double kForceTol = 1e-9;  // [N] relative to ~1e3 N: 1e-12 relative
}  // namespace

BOOST_AUTO_TEST_CASE(peak_scales_and_stiffness_stays) {
  for (const WheelParams* w0 : {&test::gsxr1000().front_wheel, &test::gsxr1000().rear_wheel})
    for (double lam : {0.3, 0.6, 1.2}) {
      const WheelParams w = sim::with_road_friction(*w0, lam);
      const double Fz = 1400.0;
      // Pure slip (the MF-MC E factors depend on the slips' signs only): F_lam(s) = lam F_1(s / lam)
      // exactly, so the peak is lam times the dry peak at lam times its slip, and dF/ds at 0 is the same.
      for (double s : {-0.4, -0.05, 0.01, 0.08, 0.3}) {
        const TyreForce<double> a = steady_state_force<double>(w, TyreLaw::mfmc, false, Fz, s, s, 0.0);
        const TyreForce<double> b = steady_state_force<double>(*w0, TyreLaw::mfmc, false, Fz, s / lam, s / lam, 0.0);
        BOOST_TEST(std::abs(a.Fx - lam * b.Fx) < kForceTol * 1e3);
        BOOST_TEST(std::abs(a.Fy - lam * b.Fy) < kForceTol * 1e3);
      }
      // Peak of a fine slip sweep: lam times the dry one (sweep step 1e-4: the peak's flatness
      // makes the sampled maxima agree to ~1e-8 relative; 1e-6 leaves room).
      double peak = 0.0, peak1 = 0.0;
      for (double s = 0.0; s < 1.0; s += 1e-4) {
        peak = std::max(peak, steady_state_force<double>(w, TyreLaw::mfmc, false, Fz, s, 0.0, 0.0).Fx);
        peak1 = std::max(peak1, steady_state_force<double>(*w0, TyreLaw::mfmc, false, Fz, s, 0.0, 0.0).Fx);
      }
      BOOST_TEST(std::abs(peak / peak1 - lam) < 1e-6 * lam);
    }
}

BOOST_AUTO_TEST_CASE(patch_transition_is_smooth_and_in_place) {
  sim::RoadFriction r;
  r.base = 1.0;
  r.transition = 2.0;
  r.patches = {{100.0, 130.0, 0.4}};
  BOOST_TEST(r.factor_at_station(99.999) == 1.0);    // before the patch: exactly the base
  BOOST_TEST(r.factor_at_station(130.001) == 1.0);   // after it
  BOOST_TEST(r.factor_at_station(102.0) == 0.4);     // transition complete: exactly the patch value
  BOOST_TEST(r.factor_at_station(128.0) == 0.4);
  BOOST_TEST(std::abs(r.factor_at_station(101.0) - 0.7) < 1e-15);  // S(1/2) = 1/2: midway at the middle
  BOOST_TEST(std::abs(r.factor_at_station(129.0) - 0.7) < 1e-15);
  // Smooth: monotone through the transition, slope at most (15/8) |f - base| / L (the quintic's
  // maximum slope), and zero slope at both ends of each transition (checked by central differences
  // of step h: O(h^2) = 1e-6 of the slope scale).
  const double h = 1e-3, slope_max = 15.0 / 8.0 * 0.6 / 2.0;
  double prev = 1.0;
  for (double s = 99.0; s <= 103.0; s += 0.01) {
    const double f = r.factor_at_station(s);
    BOOST_TEST(f <= prev + 1e-15);
    prev = f;
    const double slope = (r.factor_at_station(s + h) - r.factor_at_station(s - h)) / (2 * h);
    BOOST_TEST(std::abs(slope) <= slope_max * (1.0 + 1e-6));
  }
  for (double s : {100.0, 102.0, 128.0, 130.0})
    BOOST_TEST(std::abs(r.factor_at_station(s + h) - r.factor_at_station(s - h)) / (2 * h) < 1e-5);
  r.station = [](double x, double y) { return x + y; };  // the station function is used
  BOOST_TEST(r.factor_at(100.0, 15.0) == 0.4);
}

BOOST_AUTO_TEST_CASE(scenario_keys_and_truth_log_columns) {
  // The shipped upright-patch scenario: a 12 m patch of 0.3 from station 60 m, 1 m transitions.
  const rider::Scenario s = rider::load_scenario(test::source_path("scenarios/danger/safe_patch_upright_80kph.toml"));
  BOOST_REQUIRE(s.road.patches.size() == 1u);
  BOOST_TEST(s.road.patches[0].start == 60.0);
  BOOST_TEST(s.road.patches[0].friction == 0.3);
  rider::Scenario shortened = s;
  shortened.duration = 3.5;  // to past the patch (x = 72 m at 22.2 m/s: 3.2 s)
  const runs::RunRecord rec = runs::RealisticPlant().run(shortened, {});
  const sim::RoadFriction road = runs::road_friction_for(shortened);
  const auto& cols = rec.extra_columns;
  BOOST_REQUIRE(cols.size() >= 2u);
  BOOST_TEST(cols[cols.size() - 2].name == "road_mu_f");
  BOOST_TEST(cols.back().name == "road_mu_r");
  const VehicleParams& p = s.vehicle;
  // Front contact ~ l_f ahead of V, rear ~ l_r behind (straight and upright); the contact points
  // move by pitch, sag and carcass deformation, < 3 cm: the factor then differs by at most the
  // transition's maximum slope (15/8) 0.7 / 1 m times 3 cm = 0.04.
  const double tol = 15.0 / 8.0 * 0.7 * 0.03;
  double min_f = 1.0, min_r = 1.0;
  for (const runs::Sample& x : rec.samples) {
    const double mu_f = x.extras(cols.size() - 2), mu_r = x.extras(cols.size() - 1);
    BOOST_TEST(std::abs(mu_f - road.factor_at_station(x.Z[ifull::x] + p.l_f)) < tol);
    BOOST_TEST(std::abs(mu_r - road.factor_at_station(x.Z[ifull::x] - p.l_r)) < tol);
    min_f = std::min(min_f, mu_f);
    min_r = std::min(min_r, mu_r);
  }
  BOOST_TEST(std::abs(min_f - 0.3) < 1e-12);  // both tyres crossed the whole patch
  BOOST_TEST(std::abs(min_r - 0.3) < 1e-12);
}
