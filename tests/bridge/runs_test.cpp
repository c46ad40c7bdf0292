// Tests of the Simbody plants of bridge/runs (matched_plant.cpp, realistic_plant.cpp): the
// trajectory cross-check. The same
// rider (one implementation) drives the 100 km/h, 3.5 m lane change closed loop on the Jourdain
// model and on the Simbody plant from the same initial state; every state must agree within 1e-6
// of its scale over the 8 s run. Then the Simbody run's recorded inputs are replayed open loop to
// the Jourdain model over the first 2 s with the same bound.
#define BOOST_TEST_MODULE runs_test
#include <boost/test/unit_test.hpp>

#include <limits>

#include <Eigen/Geometry>

#include "check_close.hpp"
#include "moto/estimator/units.hpp"
#include "moto/runs/jourdain_plant.hpp"
#include "moto/runs/matched_plant.hpp"
#include "moto/runs/realistic_plant.hpp"
#include "moto/runs/trajectory_check.hpp"
#include "moto/simbody/plant.hpp"
#include "moto/simbody/plant_sensors.hpp"
#include "moto/rider/replay.hpp"
#include "test_paths.hpp"

using namespace moto;

namespace {
// Both integrators at tight tolerance: Odeint dopri5 at 1e-12, Simbody RK-Merson at accuracy 1e-10.
// The models agree to ~1e-13 instantaneously (crosscheck_instant), the closed loop is stable, and
// the rider samples identical states to ~1e-9, so the runs should agree to ~1e-8 of each scale;
// 1e-6 is the bound and leaves room for error growth through the weave mode.
constexpr double kBound = 1e-6;

/// The matched plant at accuracy 1e-10 (tight, see kBound).
runs::RunRecord run_matched(const rider::Scenario& s, const SensorSet* sensors = nullptr, double accuracy = 1e-10) {
  runs::MatchedSettings ms;
  ms.accuracy = accuracy;
  runs::RunOptions o;
  o.sensors = sensors;
  return runs::MatchedPlant(ms).run(s, o);
}

rider::Scenario lane_change() {
  rider::Scenario s = rider::load_scenario(test::source_path("scenarios/lane_change_100kph.toml"));
  s.rel_tol = 1e-12;
  s.abs_tol = 1e-12;
  return s;
}
}  // namespace

BOOST_AUTO_TEST_CASE(lane_change_same_on_both_engines) {
  const rider::Scenario s = lane_change();
  const runs::RunRecord jr = runs::JourdainPlant().run(s, {});
  const runs::RunRecord sr = run_matched(s);
  BOOST_REQUIRE(jr.status.status == SimStatus::completed);
  BOOST_REQUIRE_MESSAGE(sr.status.status == SimStatus::completed, sr.status.message);
  BOOST_REQUIRE_EQUAL(jr.samples.size(), sr.samples.size());
  const std::vector<double> t = runs::sample_times(sr);
  for (size_t k = 0; k < t.size(); ++k) BOOST_REQUIRE_LE(std::abs(t[k] - jr.samples[k].t), 1e-9);  // same sample grid
  const auto c = runs::compare_trajectories(t, runs::full_states(jr), runs::full_states(sr),
                                            runs::trajectory_scales(s.vehicle, s.speed));
  BOOST_TEST_MESSAGE("lane change: worst relative state difference " << c.max_rel_error << " (state " << c.worst_state
                                                                     << " at t = " << c.worst_time << " s)");
  BOOST_CHECK_LE(c.max_rel_error, kBound);
  // The manoeuvre really happened on both (3.5 m to the left).
  MOTO_CHECK_CLOSE(sr.samples.back().Z(ifull::y), 3.5, test::Tol{0.0, 0.25}, "Simbody lateral offset at the end");
}

BOOST_AUTO_TEST_CASE(replayed_simbody_inputs_drive_the_jourdain_model_alike) {
  rider::Scenario s = lane_change();
  s.duration = 2.0;
  const runs::RunRecord sr = run_matched(s);
  BOOST_REQUIRE(sr.status.status == SimStatus::completed);
  Trajectory rec;
  for (const runs::Sample& smp : sr.samples) {
    rec.t.push_back(smp.t);
    rec.Z.push_back(smp.Z);
    rec.u.push_back(smp.u);
  }
  const rider::Replay replay(rider::input_record(rec, "simbody lane change"));
  const Trajectory jr = simulate(s.vehicle, ModelConfig{}, rider::initial_state(s, ModelConfig{}),
                                 [&](double t, const FullState& Z) { return replay(t, Z); }, s.sim_options());
  BOOST_REQUIRE(jr.status == SimStatus::completed);
  BOOST_REQUIRE_EQUAL(jr.Z.size(), sr.samples.size());
  const auto c = runs::compare_trajectories(jr.t, jr.Z, runs::full_states(sr), runs::trajectory_scales(s.vehicle, s.speed));
  BOOST_TEST_MESSAGE("replay: worst relative state difference " << c.max_rel_error);
  BOOST_CHECK_LE(c.max_rel_error, kBound);
  // The inputs were not trivial: the rider steered.
  double max_tau = 0;
  for (const auto& u : rec.u) max_tau = std::max(max_tau, std::abs(u(iu::tau)));
  BOOST_CHECK_GT(max_tau, 1.0);
}

BOOST_AUTO_TEST_CASE(simbody_fall_ends_the_run_cleanly) {
  // Open loop at 30 km/h with a constant 15 N m steering torque: the machine falls over. The run
  // must stop at the first sample beyond |phi| = 60 deg with status `fall`, keeping every sample.
  rider::Scenario s = rider::load_scenario(test::source_path("scenarios/straight_80kph.toml"));
  s.speed = units::kph_to_mps(30);
  s.duration = 10.0;
  s.type = rider::ManoeuvreType::replay;
  const FullState Z0 = rider::initial_state(s, ModelConfig{});
  Input u0 = Input::Zero();
  u0(iu::tau_D) = 0.5 * s.vehicle.rho_air * s.vehicle.C_d * s.vehicle.A_v * s.speed * s.speed * s.vehicle.rear_wheel.radius;
  u0(iu::tau) = 15.0;
  s.replay.record.source = "constant steering torque";
  s.replay.record.t = {0.0};
  s.replay.record.u = {u0};
  (void)Z0;
  const runs::RunRecord r = runs::MatchedPlant().run(s, {});
  BOOST_CHECK(r.status.status == SimStatus::fall);
  BOOST_CHECK(!r.status.message.empty());
  BOOST_REQUIRE(r.samples.size() >= 2);
  BOOST_CHECK_GT(std::abs(r.samples.back().Z(ix::phi)), s.fall_roll);
  BOOST_CHECK_LE(std::abs(r.samples[r.samples.size() - 2].Z(ix::phi)), s.fall_roll);  // stopped at the first sample beyond
  BOOST_CHECK_LT(r.status.t_end, s.duration);
  BOOST_CHECK_EQUAL(r.status.samples, r.samples.size());
  // After the fall the last sample keeps the input in force (the replay's constant input).
  BOOST_CHECK(r.samples.back().u == u0);
}

// With RunOptions::sensors every sample carries the clean measurements y_k, taken at
// the sample's state with the input applied from t_k on (run_record.hpp).
BOOST_AUTO_TEST_CASE(matched_run_returns_measurements_per_sample) {
  rider::Scenario s = lane_change();
  s.duration = 2.0;
  SensorSet set;
  for (Channel c : {Channel::v_x_dot, Channel::v_y_dot, Channel::psi_dot, Channel::phi_dot, Channel::f_x, Channel::f_y,
                    Channel::f_z, Channel::w_x, Channel::w_y, Channel::w_z, Channel::wheel_speed_rear})
    set.channels.push_back({c, 0.0, 0.0});
  set.p_GrS_Gr = Eigen::Vector3d(0.3, -0.1, 0.25);
  set.R_GrS = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  const runs::RunRecord r = run_matched(s, &set, 1e-8);
  BOOST_REQUIRE(r.status.status == SimStatus::completed);
  BOOST_CHECK_EQUAL(r.sensors.size(), set.size());
  const sim::Plant plant(s.vehicle);
  // Recomputed with wheel angles 0 (the record keeps no wheel angles): the thin-disc wheels are
  // axisymmetric, so the angles change only the round-off of the wheel-body rotations, ~1e-15
  // relative per operation through a chain of a few hundred: 1e-12 of the acceleration scale
  // g + |y| (m/s^2 and rad/s channels alike, both O(1..10) here).
  double worst = 0.0, worst_prev_u = 0.0, worst_vdot = 0.0;
  std::size_t k_jump = 1;
  const auto& smp = r.samples;
  for (std::size_t k = 1; k < smp.size(); ++k)
    if ((smp[k].u - smp[k - 1].u).norm() > (smp[k_jump].u - smp[k_jump - 1].u).norm()) k_jump = k;
  for (std::size_t k = 0; k < smp.size(); ++k) {
    BOOST_REQUIRE_EQUAL(smp[k].y.size(), set.size());
    const sim::PlantPose pose{smp[k].Z(ifull::x), smp[k].Z(ifull::y), 0.0, 0.0};
    const SimTK::State st = plant.make_state(smp[k].X(), smp[k].u, pose);
    const Eigen::VectorXd y = sim::measure(plant, st, set);
    const double scale = s.vehicle.g + y.cwiseAbs().maxCoeff();
    worst = std::max(worst, (y - smp[k].y).cwiseAbs().maxCoeff() / scale);
    // The v_x_dot channel is the plant's own dv_x/dt at that state (Plant::x_dot, same bound).
    worst_vdot = std::max(worst_vdot, std::abs(plant.x_dot(st)(ix::v_x) - smp[k].y(0)) / scale);
    if (k == k_jump) {  // with the previous sample's input the accelerations differ: y uses u_k
      const Eigen::VectorXd y_prev = sim::measure(plant, plant.make_state(smp[k].X(), smp[k - 1].u, pose), set);
      worst_prev_u = (y_prev - smp[k].y).cwiseAbs().maxCoeff() / scale;
    }
  }
  BOOST_TEST_MESSAGE("y vs measure() at the samples: worst " << worst << "; v_x_dot vs x_dot: " << worst_vdot
                                                             << "; with u_{k-1} at the largest input step: " << worst_prev_u);
  BOOST_CHECK_LE(worst, 1e-12);
  BOOST_CHECK_LE(worst_vdot, 1e-12);
  BOOST_CHECK_GT(worst_prev_u, 1e3 * 1e-12);
}

BOOST_AUTO_TEST_CASE(realistic_run_settles_before_the_log) {
  // run_realistic with settle_time: the log starts at the plant's own straight-running steady
  // state. Without settling the matched equilibrium on the settled pose moves ~70 N of load from
  // front to rear within the first second (drag and drive pitch moments); with 3 s of settling
  // the front load must stay within 1 N over the first logged second: 5x below the resolution of
  // the paper's 5 N claim, which the suite checks against this plant.
  rider::Scenario s = rider::load_scenario(test::source_path("scenarios/straight_80kph.toml"));
  s.duration = 1.0;
  auto range_F_fz = [](const runs::RunRecord& r) {
    double lo = 1e300, hi = -1e300;
    for (const auto& smp : r.samples)
      lo = std::min(lo, smp.extras(runs::icontact::F_fz)), hi = std::max(hi, smp.extras(runs::icontact::F_fz));
    return hi - lo;
  };
  const runs::RunRecord raw = runs::RealisticPlant().run(s, {});
  runs::RealisticSettings o;
  o.settle_time = 3.0;
  const runs::RunRecord settled = runs::RealisticPlant(o).run(s, {});
  BOOST_REQUIRE(settled.status.status == SimStatus::completed);
  BOOST_TEST_MESSAGE("front load range over the first second: " << range_F_fz(raw) << " N from the start, "
                                                                << range_F_fz(settled) << " N after settling");
  BOOST_CHECK_GT(range_F_fz(raw), 50.0);
  BOOST_CHECK_LT(range_F_fz(settled), 1.0);
  // The log's clock and position start at the end of the settling.
  BOOST_REQUIRE_EQUAL(settled.samples.size(), raw.samples.size());
  BOOST_CHECK_EQUAL(settled.samples.front().t, 0.0);
  MOTO_CHECK_CLOSE(settled.samples.back().t, 1.0, (test::Tol{1e-12, 1e-12}), "last sample time");
  // x starts near 0: the settling covered V * 3 s from x = -V * 3 s; the speed stays within the
  // rider's regulation (< 1 % of V over 3 s: < 0.03 V * 1 s of position).
  MOTO_CHECK_CLOSE(settled.samples.front().Z(ifull::x), 0.0, (test::Tol{0.0, 0.03 * s.speed}), "x at t = 0");
  // Refused for a negative time (a replay scenario is refused too: it is time-indexed).
  o.settle_time = -1.0;
  BOOST_CHECK_THROW(runs::RealisticPlant(o).run(s, {}), std::invalid_argument);
  rider::Scenario replay = s;
  replay.type = rider::ManoeuvreType::replay;
  o.settle_time = 3.0;
  BOOST_CHECK_THROW(runs::RealisticPlant(o).run(replay, {}), std::invalid_argument);
}

// RunOptions::integrator is the jourdain plant's choice: the Simbody plants refuse another one
// before they run (std::invalid_argument naming the integrator).
BOOST_AUTO_TEST_CASE(simbody_plants_refuse_an_integrator_choice) {
  const rider::Scenario s = lane_change();
  runs::RunOptions o;
  o.integrator = Integrator::rosenbrock;
  for (runs::PlantKind k : {runs::PlantKind::matched, runs::PlantKind::realistic})
    BOOST_CHECK_EXCEPTION(runs::run_plant(k, s, o), std::invalid_argument, [](const std::invalid_argument& e) {
      return std::string(e.what()).find("integrator rosenbrock") != std::string::npos;
    });
}
