// The realistic plant's straight-running drive torque in closed form (runs::realistic_straight_drive_torque,
// docs/realistic_plant.md "Use") against the plant's own long settling, and the settling it gives:
// the danger truth's rider starts with its speed integral at the solved value.
#define BOOST_TEST_MODULE realistic_drive_torque_test
#include <boost/test/unit_test.hpp>

#include <cmath>

#include "moto/rider/rider.hpp"
#include "moto/rider/scenario.hpp"
#include "moto/runs/realistic_drive_torque.hpp"
#include "moto/runs/realistic_plant.hpp"
#include "test_paths.hpp"

using namespace moto;

namespace {

/// A danger scenario's straight run without its [[input]] actions, duration 0 (the log's first sample).
rider::Scenario straight(const char* file) {
  rider::Scenario s = rider::load_scenario(test::source_path(file));
  BOOST_REQUIRE(s.type == rider::ManoeuvreType::straight);
  s.input_events.clear();
  s.duration = 0.0;
  return s;
}

}  // namespace

// The closed form against the drive torque the rider applies after settling 60 s from the realistic
// start with its integral at 0, at the library's slowest and fastest straight speeds (10, 145 km/h).
// What the bound has to resolve: a start off by d moves the rear slip by d / (R_r C_kappa F_rz)
// (0.297 m, 25.6, ~1,500 N), so the slip item of the truth's budget (1e-5) is d = 0.11 N m; the bound
// 1e-5 N m is 1e-4 of that, and a law the closed form missed fails it (the lift, 0.015 x 88 N x 0.297 m
// = 0.39 N m at 145 km/h; the front's rolling resistance, ~5 N m). The settled torque's own remainder:
// the speed loop's slowest mode (time constant <= 2.73 s, docs/benchmarks.md) from ~13 N m leaves
// 13 e^{-60/2.73} = 4e-9 N m; measured, 7e-11 N m at 10 km/h and 4.6e-7 N m at 145 km/h, where a slower
// remainder decays (5.0e-6 N m after 40 s: a time constant of ~8 s), 20 times below the bound.
BOOST_AUTO_TEST_CASE(the_closed_form_is_the_settled_plants_drive_torque) {
  for (const char* file : {"scenarios/danger/fall_capsize_10kph.toml", "scenarios/danger/safe_brake_09g_145kph.toml"}) {
    const rider::Scenario s = straight(file);
    runs::RealisticSettings st = runs::danger_truth_settings();
    st.solved_speed_integral = false;  // the integral from 0: the plant finds its own torque
    st.settle_time = 60.0;
    const runs::RunRecord rec = runs::RealisticPlant(st).run(s, {});
    BOOST_REQUIRE(rec.status.status == SimStatus::completed);
    const double settled = rec.samples.front().u[iu::tau_D];  // [N m] the rider's at the end of the settling
    const sim::RealisticParams p = runs::realistic_params_for(s, st);
    const double solved = runs::realistic_straight_drive_torque(p, st.config, s.speed);
    BOOST_TEST_MESSAGE(s.name << ": solved " << solved << " N m, settled 60 s " << settled << " N m, diff "
                              << solved - settled);
    BOOST_TEST(std::abs(solved - settled) < 1e-5);
    // The integral start is that torque beyond the rider's feed-forward (13.24 N m at 10 km/h: the rolling
    // resistance f_r m g R_r the design model does not carry, docs/rider.md "Start").
    const double ff = rider::drive_feed_forward(s.vehicle, ModelConfig{}, s.speed);
    BOOST_TEST(runs::realistic_speed_integral_start(s, p, st.config) == solved - ff);
    BOOST_TEST(solved - ff > 12.0);
  }
}

// With the solved start the plant's straight running is settled from its first instant: after 1 s of
// settling the speed is within 5e-3 m/s of V at 10 and 145 km/h. The remainder is the start's load
// transfer (70-80 N moving the pitch and the suspension within the first second), which the solved
// start does not remove: 6.6e-5 m/s at 10 km/h, 2.3e-3 m/s at 145 km/h (docs/benchmarks.md); the bound
// is twice the latter. The integral from 0 leaves the speed 0.085 / 0.084 m/s low after 1 s, 17 times it.
BOOST_AUTO_TEST_CASE(the_solved_start_holds_the_speed_from_the_start) {
  for (const char* file : {"scenarios/danger/fall_capsize_10kph.toml", "scenarios/danger/safe_brake_09g_145kph.toml"}) {
    const rider::Scenario s = straight(file);
    runs::RealisticSettings st = runs::danger_truth_settings();
    BOOST_TEST(!st.solved_speed_integral);  // not the danger truth's start (docs/benchmarks.md)
    st.solved_speed_integral = true;
    st.settle_time = 1.0;
    const runs::RunRecord rec = runs::RealisticPlant(st).run(s, {});
    BOOST_REQUIRE(rec.status.status == SimStatus::completed);
    const double dv = rec.samples.front().Z[ix::v_x] - s.speed;  // [m/s]
    BOOST_TEST_MESSAGE(s.name << ": v_x - V after 1 s of settling " << dv << " m/s");
    BOOST_TEST(std::abs(dv) < 5e-3);
  }
}
