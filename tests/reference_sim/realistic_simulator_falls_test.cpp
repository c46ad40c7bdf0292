// Realistic plant, large motions: a lowside (hard front braking while leaning, the front
// tyre saturates) and a highside (rear brake lock while leaning, then release) run until the
// fall, which ends the run with status `fall`; the log is kept up to the fall.
#define BOOST_TEST_MODULE realistic_simulator_falls_test
#include <boost/test/unit_test.hpp>

#include <cmath>
#include <filesystem>

#include "moto/runs/realistic_plant.hpp"
#include "moto/runs/truth_log.hpp"
#include "realistic_rider_test_support.hpp"

namespace ix = moto::ix;
namespace iu = moto::iu;
using moto::sim::RealisticPlant;
using moto::sim::RealisticSimulator;

namespace {
// Steady left turn at 0.5 g (V = 20 m/s, R = 81.5 m, lean ~ 29 deg) reached by t = 6 s.
constexpr double kV = 20.0, kEvent = 6.0;
// Rear locked this long (s), then released. The outcome depends on it (measured, docs): 0.2 s the
// rider recovers, 0.25 s highside (thrown to the outside 0.94 s after the release), >= 0.3 s the
// rear slides out far enough that the machine lowsides to the inside within 0.2 s of the release.
constexpr double kLock = 0.25;  // s: rear locked this long, then released while the rear still slides
double radius() { return kV * kV / (0.5 * 9.81); }

moto::sim::RealisticRun run_with(std::function<moto::Input(double, const moto::Input&)> override_u,
                                 const std::string& log_name) {
  RealisticPlant plant(moto::test::gsxr1000_realistic());
  const auto st = moto::sim::realistic_straight_start(plant, kV);
  RealisticSimulator sim(plant);
  sim.initialize(st.Z, st.u, st.pose);
  auto run = sim.run(kEvent + 6.0, moto::test::turn_rider(kV, radius(), kV * 1.0, override_u));
  if (run.status == moto::SimStatus::fall) {
    // After a fall the simulator's time and state are the localized final sample's (a pose or a
    // measurement read from state() belongs to that sample), and a further run reports that end.
    BOOST_TEST(sim.time() == run.t_end);
    BOOST_TEST(sim.state().getTime() == run.samples.back().t);
    const moto::State X = plant.get_X(sim.state());
    BOOST_TEST(X[ix::phi] == run.samples.back().Z[ix::phi]);
    BOOST_TEST(X[ix::v_x] == run.samples.back().Z[ix::v_x]);
    BOOST_TEST(sim.run(kEvent + 7.0).t_end == run.t_end);
  }
  const std::string log = (std::filesystem::temp_directory_path() / log_name).string();
  moto::runs::write_truth_log(log, moto::runs::realistic_record(run));
  BOOST_TEST(std::filesystem::exists(log));
  BOOST_TEST(std::filesystem::exists(log + ".status"));
  return run;
}

double lean_at(const moto::sim::RealisticRun& r, double t) {
  for (const auto& s : r.samples)
    if (s.t >= t - 1e-9) return s.Z[ix::phi];
  return NAN;
}
}  // namespace

BOOST_AUTO_TEST_CASE(lowside_on_hard_front_braking_in_a_turn) {
  auto u_of = [](double t, const moto::Input& u) {
    moto::Input w = u;
    if (t >= kEvent) {
      w[iu::tau_Bf] = 1500.0;  // N m: far beyond the front grip (~1.3 x 1.5 kN x 0.28 m = 550 N m)
      w[iu::tau_D] = 0.0;
      w[iu::tau_Br] = 0.0;
    }
    return w;
  };
  const auto run = run_with(u_of, "moto_realistic_lowside.csv");
  const double lean0 = lean_at(run, kEvent);
  BOOST_TEST_MESSAGE("lowside: lean at braking " << lean0 / moto::units::kDeg << " deg; " << run.message << "; t_end "
                                                 << run.t_end << " s, final lean "
                                                 << run.samples.back().Z[ix::phi] / moto::units::kDeg << " deg, "
                                                 << run.samples.size() << " samples");
  BOOST_TEST(lean0 < -0.3);  // leaning left in the turn when the brake is applied
  BOOST_REQUIRE(run.status == moto::SimStatus::fall);
  BOOST_TEST(run.t_end > kEvent);
  BOOST_TEST(run.samples.back().Z[ix::phi] < 0.0);  // a lowside falls to the inside of the turn
  BOOST_TEST(run.samples.back().t == run.t_end);
}

BOOST_AUTO_TEST_CASE(highside_after_rear_lock_and_release) {
  auto u_of = [](double t, const moto::Input& u) {
    moto::Input w = u;
    if (t >= kEvent && t < kEvent + kLock) {
      w[iu::tau_Br] = 1000.0;  // N m: locks the rear wheel
      w[iu::tau_D] = 0.0;
    }
    return w;
  };
  const auto run = run_with(u_of, "moto_realistic_highside.csv");
  const double lean0 = lean_at(run, kEvent);
  BOOST_TEST_MESSAGE("highside: lean at lock " << lean0 / moto::units::kDeg << " deg; " << run.message << "; t_end "
                                               << run.t_end << " s, final lean "
                                               << run.samples.back().Z[ix::phi] / moto::units::kDeg << " deg, "
                                               << run.samples.size() << " samples");
  BOOST_REQUIRE(run.status == moto::SimStatus::fall);
  BOOST_TEST(run.t_end > kEvent + kLock);  // falls after the release
  BOOST_TEST(run.samples.back().Z[ix::phi] > 0.0);  // a highside throws the machine to the outside
  BOOST_TEST(run.samples.back().t == run.t_end);
}
