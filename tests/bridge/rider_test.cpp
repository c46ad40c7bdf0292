// moto::rider: paths, the sampled-data rider, and the rider acceptance runs on the Jourdain
// model (moto::simulate as plant): lane change at 100 km/h, speed holding, steady turn, fall.
#define BOOST_TEST_MODULE rider
#include <boost/test/unit_test.hpp>

#include "check_close.hpp"
#include "test_paths.hpp"
#include "vehicles.hpp"

#include "moto/estimator/equilibrium.hpp"
#include "moto/estimator/simulate.hpp"
#include "moto/estimator/units.hpp"
#include "moto/io/number_format.hpp"
#include "moto/rider/path.hpp"
#include "moto/rider/rider.hpp"
#include "moto/rider/scenario.hpp"
#include "moto/runs/jourdain_plant.hpp"
#include "moto/runs/truth_log.hpp"

#include <Eigen/Eigenvalues>
#include <unsupported/Eigen/MatrixFunctions>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include <unistd.h>

using namespace moto;
using namespace moto::rider;
using moto::test::Tol;
namespace fs = std::filesystem;

namespace {
/// A scenario on the Jourdain plant (moto::runs): the record, and its samples as a trajectory
/// (t, Z, u, status) for the checks below.
struct JourdainRun {
  runs::RunRecord record;
  Trajectory trajectory;
};
JourdainRun run_jourdain(const Scenario& s) {
  JourdainRun r;
  r.record = runs::JourdainPlant().run(s, {});
  for (const runs::Sample& smp : r.record.samples) {
    r.trajectory.t.push_back(smp.t);
    r.trajectory.Z.push_back(smp.Z);
    r.trajectory.u.push_back(smp.u);
  }
  r.trajectory.status = r.record.status.status;
  r.trajectory.message = r.record.status.message;
  return r;
}
}  // namespace

namespace {

constexpr double kG = 9.81;

FullState equilibrium_state(double V) {
  FullState Z = FullState::Zero();
  Z.head<ix::n>() = straight_running_equilibrium(test::gsxr1000(), ModelConfig{}, V).X;
  return Z;
}

fs::path temp_dir(const std::string& tag) {
  const fs::path d = fs::temp_directory_path() / ("moto_rider_test_" + tag + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

}  // namespace

// ---------------------------------------------------------------------------------------------
BOOST_AUTO_TEST_SUITE(paths)

BOOST_AUTO_TEST_CASE(wrap_angle_range) {
  MOTO_CHECK_CLOSE(wrap_angle(3 * units::kPi / 2), -units::kPi / 2, (Tol{0, 1e-15}), "3pi/2");
  MOTO_CHECK_CLOSE(wrap_angle(-units::kPi), units::kPi, (Tol{0, 1e-15}), "-pi maps to pi");
  MOTO_CHECK_CLOSE(wrap_angle(0.3 + 8 * units::kPi), 0.3, (Tol{0, 1e-14}), "many turns");
}

BOOST_AUTO_TEST_CASE(lane_change_geometry) {
  // Quintic y(x) = d S(u): ends at d with zero slope and curvature, peak curvature d 10/sqrt(3) / L^2
  // (slope there is small, so the graph's curvature differs from y'' by (1 + y'^2)^-1.5 only).
  const double xs = 10.0, L = 80.0, d = 3.5;
  const auto p = make_lane_change_path(xs, L, d);
  const PathPoint a = evaluate(*p, xs + L + 5.0), b = evaluate(*p, xs - 1.0);
  MOTO_CHECK_CLOSE(a.c.y(), d, (Tol{0, 1e-15}), "offset reached");
  MOTO_CHECK_CLOSE(b.c.y(), 0.0, (Tol{0, 1e-15}), "before start");
  MOTO_CHECK_CLOSE(a.curvature, 0.0, (Tol{0, 1e-15}), "straight after");
  const double u = 0.5 - 0.5 / std::sqrt(3.0);  // S'' maximum
  const PathPoint m = evaluate(*p, xs + u * L);
  const double slope = d * 30 * u * u * (1 - u) * (1 - u) / L;
  MOTO_CHECK_CLOSE(m.curvature, d * 10 / std::sqrt(3.0) / (L * L) / std::pow(1 + slope * slope, 1.5), (Tol{1e-12, 0}),
                   "peak curvature, positive = turning left");
  MOTO_CHECK_CLOSE(evaluate(*p, xs + L / 2).heading, std::atan(d * 1.875 / L), (Tol{1e-12, 0}), "mid heading");
}

BOOST_AUTO_TEST_CASE(turn_projection) {
  // Left circle of R = 50 m entered at x = 20: centre (20, 50). A point 0.3 m outside the circle at
  // 90 deg of turn is right of the path (e_y = -0.3), with heading +90 deg.
  const double R = 50.0, xe = 20.0;
  const auto p = make_turn_path(xe, R, +1);
  const double r = R + 0.3;
  const PathError e = project(*p, xe + r, R, units::kPi / 2, xe + 1.4);
  MOTO_CHECK_CLOSE(e.lateral, -0.3, (Tol{0, 1e-9}), "e_y outside a left turn");
  MOTO_CHECK_CLOSE(e.point.station, xe + R * units::kPi / 2, (Tol{0, 1e-7}), "station = arc length");
  MOTO_CHECK_CLOSE(e.point.curvature, 1.0 / R, (Tol{1e-12, 0}), "curvature");
  MOTO_CHECK_CLOSE(e.heading, 0.0, (Tol{0, 1e-9}), "heading error");
  // Right turn: centre (20, -50); a point inside the circle (towards the centre) is right of the path.
  const auto q = make_turn_path(xe, R, -1);
  const PathError f = project(*q, xe, -0.2, 0.0, xe);
  MOTO_CHECK_CLOSE(f.lateral, -0.2, (Tol{0, 1e-9}), "e_y inside a right turn");
  MOTO_CHECK_CLOSE(evaluate(*q, xe + 1.0).curvature, -1.0 / R, (Tol{1e-12, 0}), "right turn curvature < 0");
  // A full lap: projection started from the previous station follows the circle past 360 deg.
  double s = 0.0;
  for (int k = 0; k <= 400; ++k) {
    const double th = 2.5 * units::kPi * k / 400.0;  // 1.25 laps
    const PathError g = project(*p, xe + R * std::sin(th), R - R * std::cos(th), th, s);
    s = g.point.station;
    BOOST_REQUIRE_SMALL(g.lateral, 1e-9);
  }
  MOTO_CHECK_CLOSE(s, xe + 2.5 * units::kPi * R, (Tol{1e-9, 0}), "station after 1.25 laps");
}

BOOST_AUTO_TEST_SUITE_END()

// ---------------------------------------------------------------------------------------------
BOOST_AUTO_TEST_SUITE(design)

// The LQR gains, interpolated between grid speeds, must stabilize the sampled-data loop (ZOH at
// the rider's 100 Hz) of the lateral linearization at the in-between speed, over the whole range.
BOOST_AUTO_TEST_CASE(sampled_closed_loop_stable_over_schedule) {
  const VehicleParams& p = test::gsxr1000();
  RiderOptions o;
  const SteeringSchedule sched(p, ModelConfig{}, o);
  BOOST_REQUIRE_GE(sched.grid().size(), 40u);
  const double dt = 1.0 / o.sample_rate;
  double worst = 0.0;
  for (std::size_t i = 0; i + 1 < sched.grid().size(); ++i) {
    const SteeringDesign& g = sched.grid()[i];
    BOOST_CHECK_LT(g.riccati_residual, 1e-9);
    BOOST_CHECK_LT(g.closed_loop_eigenvalues.real().maxCoeff(), 0.0);
    const double V = 0.5 * (g.speed + sched.grid()[i + 1].speed);
    const LateralModel m = lateral_model(p, ModelConfig{}, V);
    Eigen::Matrix<double, ilat::n + 1, ilat::n + 1> H = Eigen::Matrix<double, ilat::n + 1, ilat::n + 1>::Zero();
    H.topLeftCorner<ilat::n, ilat::n>() = m.A * dt;
    H.topRightCorner<ilat::n, 1>() = m.B * dt;
    const Eigen::MatrixXd E = Eigen::MatrixXd(H).exp();
    const Eigen::MatrixXd Phi = E.topLeftCorner(ilat::n, ilat::n), Gam = E.topRightCorner(ilat::n, 1);
    const Eigen::MatrixXd Acl = Phi - Gam * sched.at(V).K;
    const double rho = Acl.eigenvalues().cwiseAbs().maxCoeff();
    worst = std::max(worst, rho);
    BOOST_CHECK_MESSAGE(rho < 1.0, "sampled closed loop unstable at " << units::mps_to_kph(V) << " km/h: rho = " << rho);
  }
  BOOST_TEST_MESSAGE("largest sampled closed-loop spectral radius over 10..250 km/h: " << worst);
}

namespace {
/// Whether two schedules are the same bit for bit: grid speeds, gains, steady turn, residuals, eigenvalues.
bool same_bits(const SteeringSchedule& x, const SteeringSchedule& y) {
  if (x.grid().size() != y.grid().size()) return false;
  for (std::size_t i = 0; i < x.grid().size(); ++i) {
    const SteeringDesign &a = x.grid()[i], &b = y.grid()[i];
    if (!(b.speed == a.speed && (b.K.array() == a.K.array()).all() &&
          (b.x_per_kappa.array() == a.x_per_kappa.array()).all() && b.tau_per_kappa == a.tau_per_kappa &&
          b.riccati_residual == a.riccati_residual &&
          b.closed_loop_eigenvalues.size() == a.closed_loop_eigenvalues.size() &&
          (b.closed_loop_eigenvalues.array() == a.closed_loop_eigenvalues.array()).all()))
      return false;
  }
  return true;
}
}  // namespace

// A ScheduleCache hands a second rider with the same inputs the first one's schedule (the same
// object, reused), which is what designing anew gives, bit for bit.
BOOST_AUTO_TEST_CASE(schedule_cache_reuses_the_same_inputs_bit_for_bit) {
  const VehicleParams& p = test::gsxr1000();
  const RiderTarget tg{make_straight_path(), units::kph_to_mps(60.0)};
  const RiderOptions o;
  ScheduleCache cache;
  const Rider first(p, ModelConfig{}, tg, o, &cache);
  const Rider second(p, ModelConfig{}, tg, o, &cache);
  BOOST_TEST(&second.schedule() == &first.schedule());
  BOOST_TEST(cache.size() == 1u);
  BOOST_TEST(cache.hits() == 1);
  BOOST_TEST(same_bits(first.schedule(), SteeringSchedule(p, ModelConfig{}, o)));
}

// Two threads asking one cache for the same inputs at once (moto danger --jobs 2) get the same
// schedule object, stored once, bit for bit the fresh design: whether both missed or one hit.
BOOST_AUTO_TEST_CASE(schedule_cache_shared_by_two_threads) {
  const VehicleParams& p = test::gsxr1000();
  const RiderOptions o;
  ScheduleCache cache;
  std::shared_ptr<const SteeringSchedule> got[2];
  std::thread a([&] { got[0] = cache.get(p, ModelConfig{}, o); });
  std::thread b([&] { got[1] = cache.get(p, ModelConfig{}, o); });
  a.join();
  b.join();
  BOOST_REQUIRE(got[0] && got[1]);
  BOOST_TEST(got[0] == got[1]);
  BOOST_TEST(cache.size() == 1u);
  BOOST_TEST(same_bits(*got[0], SteeringSchedule(p, ModelConfig{}, o)));
}

// Each input of the designs changed alone gives a schedule designed anew: another A (twice the
// steering damper K_delta), each of Q's four weights, R (steer_torque_scale) and the speed grid
// (its step, its top speed). A key missing any of them would hand back the first schedule, which
// differs bit for bit from the fresh design checked here (same_bits below fails, and the count).
BOOST_AUTO_TEST_CASE(schedule_cache_designs_anew_for_each_changed_input) {
  const VehicleParams& p = test::gsxr1000();
  const RiderTarget tg{make_straight_path(), units::kph_to_mps(60.0)};
  const RiderOptions o;
  ScheduleCache cache;
  const Rider base(p, ModelConfig{}, tg, o, &cache);
  VehicleParams damped = p;
  damped.K_delta *= 2.0;
  std::vector<std::pair<std::string, RiderOptions>> changed;
  auto with = [&o, &changed](const std::string& name, double RiderOptions::*field, double factor) {
    RiderOptions c = o;
    c.*field *= factor;
    changed.emplace_back(name, c);
  };
  with("heading_error_scale", &RiderOptions::heading_error_scale, 2.0);
  with("roll_error_scale", &RiderOptions::roll_error_scale, 2.0);
  with("lateral_error_scale", &RiderOptions::lateral_error_scale, 2.0);
  with("lateral_integral_scale", &RiderOptions::lateral_integral_scale, 2.0);
  with("steer_torque_scale", &RiderOptions::steer_torque_scale, 2.0);
  with("schedule_step", &RiderOptions::schedule_step, 2.0);
  with("schedule_max_speed", &RiderOptions::schedule_max_speed, 0.8);
  std::size_t stored = 1;
  {
    const Rider r(damped, ModelConfig{}, tg, o, &cache);
    BOOST_TEST(&r.schedule() != &base.schedule());
    BOOST_TEST(cache.size() == ++stored);
    BOOST_TEST(same_bits(r.schedule(), SteeringSchedule(damped, ModelConfig{}, o)));
    BOOST_TEST(!same_bits(r.schedule(), base.schedule()));
  }
  for (const auto& [name, c] : changed) {
    BOOST_TEST_CONTEXT(name) {
      const Rider r(p, ModelConfig{}, tg, c, &cache);
      BOOST_TEST(&r.schedule() != &base.schedule());
      BOOST_TEST(cache.size() == ++stored);
      BOOST_TEST(same_bits(r.schedule(), SteeringSchedule(p, ModelConfig{}, c)));
      BOOST_TEST(!same_bits(r.schedule(), base.schedule()));
    }
  }
  BOOST_TEST(cache.hits() == 0);
}

// Without a cache every rider designs its own schedule, as before the cache; the loaders give a
// scenario none, and make_policy's rider takes the scenario's when it has one.
BOOST_AUTO_TEST_CASE(no_schedule_cache_designs_anew) {
  const VehicleParams& p = test::gsxr1000();
  const RiderTarget tg{make_straight_path(), units::kph_to_mps(60.0)};
  const Rider a(p, ModelConfig{}, tg), b(p, ModelConfig{}, tg);
  BOOST_TEST(&a.schedule() != &b.schedule());
  BOOST_TEST(same_bits(a.schedule(), b.schedule()));
  Scenario s = load_scenario(test::source_path("scenarios/danger/fall_capsize_10kph.toml"));
  BOOST_TEST(!s.schedule_cache);
  s.schedule_cache = std::make_shared<ScheduleCache>();
  (void)make_policy(s);
  (void)make_policy(s);
  BOOST_TEST(s.schedule_cache->size() == 1u);
  BOOST_TEST(s.schedule_cache->hits() == 1);
}

// Steady-turn feed-forward of the linear model: psi_dot = V kappa exactly, and the lean is close to
// the point-mass -V^2 kappa / g (sign: a left turn, kappa > 0, needs phi < 0). The 10 % band covers
// the multi-body corrections (steered front assembly, CoM heights); a sign or factor error fails.
BOOST_AUTO_TEST_CASE(steady_turn_feedforward) {
  const SteeringSchedule sched(test::gsxr1000(), ModelConfig{}, RiderOptions{});
  for (double kph : {30.0, 50.0, 100.0, 150.0}) {
    const double V = units::kph_to_mps(kph);
    const SteeringDesign d = sched.at(V);
    MOTO_CHECK_CLOSE(d.x_per_kappa(ilat::psi_dot), V, (Tol{1e-9, 0}), "psi_dot per kappa");
    MOTO_CHECK_CLOSE(d.x_per_kappa(ilat::phi), -V * V / kG, (Tol{0.10, 0}), "phi per kappa");
  }
}

BOOST_AUTO_TEST_SUITE_END()

// ---------------------------------------------------------------------------------------------
BOOST_AUTO_TEST_SUITE(sampled_data)

BOOST_AUTO_TEST_CASE(hold_between_samples_and_determinism) {
  const double V = units::kph_to_mps(80);
  Rider r(test::gsxr1000(), ModelConfig{}, {make_lane_change_path(5.0, 60.0, 2.0), V});
  FullState Z = equilibrium_state(V);
  Z(ifull::x) = 20.0;
  Z(ifull::y) = 0.1;
  Z(ix::phi) = 0.02;
  const Input u0 = r(0.0, Z);
  FullState Z2 = Z;
  Z2(ix::phi) = -0.3;  // a very different state between samples must not change the held input
  const Input u_mid = r(0.005, Z2);
  BOOST_CHECK(u_mid == u0);
  const Input u1 = r(0.01, Z2);
  BOOST_CHECK(u1 != u0);
  BOOST_CHECK_THROW(r(0.0, Z), std::logic_error);
  r.reset();
  BOOST_CHECK(r(0.0, Z) == u0);  // bitwise: a pure function of (t, Z) and the reset state
  BOOST_CHECK(r(0.01, Z2) == u1);
}

// A plant that calls only every third sample: the e_y integral advances over the whole hold, so
// with the same (constant) state the input at sample 3 equals that of a rider called at every
// sample, to round-off (3 dt vs dt + dt + dt). (At the target speed the speed loop is idle: its
// prefiltered reference would otherwise evolve between the samples the second rider never sees.)
BOOST_AUTO_TEST_CASE(skipped_samples_integrate_the_hold) {
  const double V = units::kph_to_mps(80);
  FullState Z = equilibrium_state(V);
  Z(ifull::y) = 0.4;  // lateral error: the e_y integral grows
  const RiderTarget tg{make_straight_path(), V};
  Rider every(test::gsxr1000(), ModelConfig{}, tg), third(test::gsxr1000(), ModelConfig{}, tg);
  for (int k = 0; k < 3; ++k) every(k * 0.01, Z);
  third(0.0, Z);
  const Input a = every(0.03, Z), b = third(0.03, Z);
  MOTO_CHECK_CLOSE_MAT(b, a, (Tol{1e-12, 1e-12}), "u after a 3-sample hold");
  // The integral matters: a rider that did not integrate over the hold would differ by
  // K_int * 0.4 m * 0.02 s = 0.08 N m.
  Rider fresh(test::gsxr1000(), ModelConfig{}, tg);
  fresh(0.0, Z);
  const Input c = fresh(0.01, Z);
  BOOST_CHECK_GT(std::abs(b(iu::tau) - c(iu::tau)), 0.05);
}

BOOST_AUTO_TEST_CASE(inertial_state_convention) {
  // The same physical state given in the `inertial` convention (v_x, v_y = x_dot, y_dot) gives the
  // same input as in `body`.
  const double V = units::kph_to_mps(60);
  FullState Zb = equilibrium_state(V);
  Zb(ix::psi) = 0.4;
  Zb(ix::v_y) = 0.3;
  Zb(ix::phi) = 0.05;
  FullState Zi = Zb;
  const double c = std::cos(0.4), s = std::sin(0.4);
  Zi(ix::v_x) = c * Zb(ix::v_x) - s * Zb(ix::v_y);
  Zi(ix::v_y) = s * Zb(ix::v_x) + c * Zb(ix::v_y);
  RiderOptions ob, oi;
  oi.state_formulation = Formulation::inertial;
  Rider rb(test::gsxr1000(), ModelConfig{}, {make_straight_path(), V}, ob);
  Rider ri(test::gsxr1000(), ModelConfig{}, {make_straight_path(), V}, oi);
  MOTO_CHECK_CLOSE_MAT(ri(0.0, Zi), rb(0.0, Zb), (Tol{1e-12, 1e-12}), "u");
}

BOOST_AUTO_TEST_SUITE_END()

// ---------------------------------------------------------------------------------------------
BOOST_AUTO_TEST_SUITE(acceptance)

// Acceptance: 3.5 m over 3 s at 100 km/h, 8 s, RMS lateral error < 0.25 m, no fall. The error is
// measured here independently of the rider's projection: y - y_ref(x) with the quintic written out.
BOOST_AUTO_TEST_CASE(lane_change_100kph) {
  const Scenario s = load_scenario(test::source_path("scenarios/lane_change_100kph.toml"));
  const JourdainRun run = run_jourdain(s);
  BOOST_REQUIRE_MESSAGE(run.trajectory.status == SimStatus::completed, run.trajectory.message);
  BOOST_REQUIRE_EQUAL(run.trajectory.t.size(), 801u);
  const double V = s.speed, xs = V * 1.0, L = V * 3.0;
  double se = 0, peak_phi = 0, peak_tau = 0, peak_dv = 0;
  for (std::size_t i = 0; i < run.trajectory.t.size(); ++i) {
    const FullState& Z = run.trajectory.Z[i];
    const double u = std::clamp((Z(ifull::x) - xs) / L, 0.0, 1.0);
    const double y_ref = 3.5 * u * u * u * (10 - 15 * u + 6 * u * u);
    se += (Z(ifull::y) - y_ref) * (Z(ifull::y) - y_ref);
    peak_phi = std::max(peak_phi, std::abs(Z(ix::phi)));
    peak_tau = std::max(peak_tau, std::abs(run.trajectory.u[i](iu::tau)));
    peak_dv = std::max(peak_dv, std::abs(Z(ix::v_x) - V));
  }
  const double rms = std::sqrt(se / run.trajectory.t.size());
  BOOST_TEST_MESSAGE("lane change 100 km/h: RMS lateral error " << rms << " m, peak roll " << peak_phi / units::kDeg
                                                                 << " deg, peak steer torque " << peak_tau
                                                                 << " N m, peak speed error " << peak_dv << " m/s");
  BOOST_CHECK_LT(rms, 0.25);
  // Point-mass lean at the quintic's peak lateral acceleration 3.5 * 5.774 / 3^2 = 2.245 m/s^2 is
  // 12.9 deg; the rider must lean about that much (no bang-bang), and not wildly more.
  BOOST_CHECK_GT(peak_phi, 9.0 * units::kDeg);
  BOOST_CHECK_LT(peak_phi, 20.0 * units::kDeg);
  BOOST_CHECK_LT(peak_tau, s.rider.steer_torque_limit);  // never saturated
  // End: on the new lane, upright.
  const FullState& Zf = run.trajectory.Z.back();
  BOOST_CHECK_SMALL(Zf(ifull::y) - 3.5, 0.05);
  BOOST_CHECK_SMALL(Zf(ix::phi), 1.0 * units::kDeg);
  BOOST_CHECK_SMALL(peak_dv, 0.1);  // speed held within 0.36 km/h through the manoeuvre
}

// Straight running from the 80 km/h equilibrium: the feed-forward alone holds it (no drift beyond
// integration noise), the run stays on y = 0 and upright.
BOOST_AUTO_TEST_CASE(straight_80kph_holds) {
  const Scenario s = load_scenario(test::source_path("scenarios/straight_80kph.toml"));
  const JourdainRun run = run_jourdain(s);
  BOOST_REQUIRE(run.trajectory.status == SimStatus::completed);
  double dv = 0, dy = 0;
  for (const FullState& Z : run.trajectory.Z) {
    dv = std::max(dv, std::abs(Z(ix::v_x) - s.speed));
    dy = std::max(dy, std::abs(Z(ifull::y)));
  }
  BOOST_CHECK_SMALL(dv, 1e-6);
  BOOST_CHECK_SMALL(dy, 1e-6);
}

// Speed steps: +5 km/h (drive) and -10 km/h (rear brake) from 80 km/h. With Kp = m_eff R_r w and
// Ki = Kp w r (w = 1 rad/s, r = 1/4) on the plant v' = tau_D / (m_eff R_r) the loop has a double pole
// at -w/2 and the prefilter cancels the PI zero, so v - v_t = -(v_t - v_0)(1 + t/2) e^{-t/2}: no
// overshoot (without the prefilter the zero gives 13.5 %), and after 16 s the error is 9 e^-8 = 3.0e-3
// of the step, 8.4e-3 m/s for 10 km/h; 0.02 m/s leaves room for drag and tyre-slip dynamics.
// tau_D never negative, tau_Bf never used, overshoot below 2 % of the step.
BOOST_AUTO_TEST_CASE(speed_steps) {
  const VehicleParams& p = test::gsxr1000();
  const double V0 = units::kph_to_mps(80);
  for (double target_kph : {85.0, 70.0}) {
    const double Vt = units::kph_to_mps(target_kph);
    auto r = std::make_shared<Rider>(p, ModelConfig{}, RiderTarget{make_straight_path(), Vt});
    SimOptions so;
    so.duration = 16.0;
    const Trajectory tr = simulate(p, ModelConfig{}, equilibrium_state(V0), as_policy(r), so);
    BOOST_REQUIRE(tr.status == SimStatus::completed);
    double min_tau_D = 1e9, max_brake = 0, max_front_brake = 0, overshoot = 0;
    for (std::size_t i = 0; i < tr.t.size(); ++i) {
      const Input& u = tr.u[i];
      min_tau_D = std::min(min_tau_D, u(iu::tau_D));
      max_brake = std::max(max_brake, u(iu::tau_Br));
      max_front_brake = std::max(max_front_brake, u(iu::tau_Bf));
      overshoot = std::max(overshoot, (tr.Z[i](ix::v_x) - Vt) / (Vt - V0));
    }
    BOOST_CHECK_GE(min_tau_D, 0.0);
    BOOST_CHECK_EQUAL(max_front_brake, 0.0);
    if (target_kph < 80) BOOST_CHECK_GT(max_brake, 10.0);  // deceleration by the rear brake
    else BOOST_CHECK_EQUAL(max_brake, 0.0);
    const double err = tr.Z.back()(ix::v_x) - Vt;
    BOOST_TEST_MESSAGE("speed step to " << target_kph << " km/h: error after 16 s " << err << " m/s, overshoot "
                                        << 100 * overshoot << " % of the step");
    BOOST_CHECK_SMALL(err, 0.02);
    BOOST_CHECK_LT(overshoot, 0.02);
  }
}

// speed_integral_start: the speed PI's integral starts there (a start on a plant that needs more drive
// torque than the feed-forward), so on the equilibrium state at the target speed (speed error 0) the
// first tau_D is the feed-forward (the equilibrium's) plus it, to the round-off of the sum; the
// default is 0.
BOOST_AUTO_TEST_CASE(speed_integral_starts_at_its_option) {
  const VehicleParams& p = test::gsxr1000();
  const double V = units::kph_to_mps(80);
  const FullState Z = equilibrium_state(V);
  const double ff = straight_running_equilibrium(p, ModelConfig{}, V).u(iu::tau_D);  // [N m]
  BOOST_CHECK_EQUAL(RiderOptions{}.speed_integral_start, 0.0);
  for (double start : {0.0, 13.2, -5.0}) {  // [N m]; 13.2: the realistic plant's need at 10 km/h
    RiderOptions o;
    o.speed_integral_start = start;
    Rider r(p, ModelConfig{}, RiderTarget{make_straight_path(), V}, o);
    const Input u = r(0.0, Z);
    // [N m] the sum's rounding (eps |ff + start| ~ 1e-14) plus Kp times the speed's rounding
    // (Kp = m_eff R_r speed_bandwidth ~ 1e2 N m s/m, eps V ~ 5e-15 m/s: ~5e-13).
    MOTO_CHECK_CLOSE(u(iu::tau_D), ff + start, (Tol{0.0, 1e-12}), "first tau_D with the integral at its start");
  }
  RiderOptions bad;
  bad.speed_integral_start = std::nan("");
  BOOST_CHECK_THROW(Rider(p, ModelConfig{}, RiderTarget{make_straight_path(), V}, bad), std::invalid_argument);
}

// A roll disturbance (0.3 rad/s roll rate at 100 km/h) is recovered: back upright on y = 0.
BOOST_AUTO_TEST_CASE(roll_disturbance_recovered) {
  const VehicleParams& p = test::gsxr1000();
  const double V = units::kph_to_mps(100);
  auto r = std::make_shared<Rider>(p, ModelConfig{}, RiderTarget{make_straight_path(), V});
  FullState Z0 = equilibrium_state(V);
  Z0(ix::phi_dot) = 0.3;
  SimOptions so;
  so.duration = 8.0;
  const Trajectory tr = simulate(p, ModelConfig{}, Z0, as_policy(r), so);
  BOOST_REQUIRE(tr.status == SimStatus::completed);
  BOOST_CHECK_SMALL(tr.Z.back()(ix::phi), 0.2 * units::kDeg);
  BOOST_CHECK_SMALL(tr.Z.back()(ifull::y), 0.02);
}

// The 50 m left turn at 50 km/h settles: over the last 5 s the distance to the circle, the roll and
// the yaw rate are steady. Lean: point mass atan(V^2 / (g R)) = 21.5 deg; the multibody machine
// (rider CoM above the roll axis, steered front) leans within 1.5 deg of it.
BOOST_AUTO_TEST_CASE(steady_turn_settles) {
  const Scenario s = load_scenario(test::source_path("scenarios/turn_50m.toml"));
  const JourdainRun run = run_jourdain(s);
  BOOST_REQUIRE_MESSAGE(run.trajectory.status == SimStatus::completed, run.trajectory.message);
  const double V = s.speed, R = 50.0, xe = V * 1.0;
  double max_e = 0, phi_min = 1e9, phi_max = -1e9, max_dpsi = 0, max_e_all = 0;
  const auto& T = run.trajectory;
  for (std::size_t i = 0; i < T.t.size(); ++i) {
    const FullState& Z = T.Z[i];
    // Independent error: outside the circle centred (xe, R) is right of the path (< 0).
    // (the circle from the entry time on; the run covers 0.84 laps, so no ambiguity at the entry).
    const double e = T.t[i] >= 1.0 ? R - std::hypot(Z(ifull::x) - xe, Z(ifull::y) - R) : Z(ifull::y);
    max_e_all = std::max(max_e_all, std::abs(e));
    if (T.t[i] < s.duration - 5.0) continue;
    max_e = std::max(max_e, std::abs(e));
    phi_min = std::min(phi_min, Z(ix::phi));
    phi_max = std::max(phi_max, Z(ix::phi));
    max_dpsi = std::max(max_dpsi, std::abs(Z(ix::psi_dot) - V / R));
  }
  const double lean = std::atan(V * V / (kG * R));
  BOOST_TEST_MESSAGE("turn 50 m at 50 km/h: final roll " << T.Z.back()(ix::phi) / units::kDeg << " deg (point mass "
                                                         << -lean / units::kDeg << "), steady |e| < " << max_e
                                                         << " m, transient |e| < " << max_e_all << " m");
  BOOST_CHECK_LT(max_e, 0.02);
  BOOST_CHECK_LT(max_e_all, 1.0);
  BOOST_CHECK_LT(phi_max - phi_min, 0.1 * units::kDeg);
  MOTO_CHECK_CLOSE(T.Z.back()(ix::phi), -lean, (Tol{0, 1.5 * units::kDeg}), "steady lean (left turn: phi < 0)");
  BOOST_CHECK_LT(max_dpsi, 0.02 * V / R);
}

// A fall ends the run cleanly: an open-loop replay of a constant 15 N m steering torque at 50 km/h
// capsizes the machine; the status says fall, the log keeps every sample up to the fall and the
// sidecar reports it.
BOOST_AUTO_TEST_CASE(fall_is_logged_with_status) {
  const fs::path dir = temp_dir("fall");
  const Input u_eq = straight_running_equilibrium(test::gsxr1000(), ModelConfig{}, units::kph_to_mps(50)).u;
  {
    std::ofstream rec(dir / "inputs.csv");
    rec << "time [s],tau [N m],tau_D [N m],tau_Bf [N m],tau_Br [N m]\n";
    for (int k = 0; k <= 1000; ++k) rec << k / 100.0 << ",15," << io::format_number(u_eq(iu::tau_D)) << ",0,0\n";
  }
  std::ofstream(dir / "fall.toml") << "[scenario]\nvehicle = \"" << test::source_path("data/vehicles/gsxr1000.toml")
                                   << "\"\nspeed_kph = 50.0\nduration = 10.0\nsample_rate = 100.0\n"
                                      "[manoeuvre]\ntype = \"replay\"\nfile = \"inputs.csv\"\n";
  const Scenario s = load_scenario((dir / "fall.toml").string());
  const JourdainRun run = run_jourdain(s);
  BOOST_REQUIRE(run.trajectory.status == SimStatus::fall);
  BOOST_CHECK_LT(run.trajectory.t.back(), 10.0);
  BOOST_CHECK_GT(std::abs(run.trajectory.Z.back()(ix::phi)), 60.0 * units::kDeg);
  BOOST_CHECK_EQUAL(run.record.samples.size(), run.trajectory.t.size());
  const std::string log = (dir / "fall.csv").string();
  runs::write_truth_log(log, run.record);
  std::ifstream in(log);
  std::size_t lines = 0;
  for (std::string l; std::getline(in, l);) ++lines;
  BOOST_CHECK_EQUAL(lines, run.record.samples.size() + 1);  // header + every sample up to the fall
  std::ifstream st(runs::status_path(log));
  std::stringstream ss;
  ss << st.rdbuf();
  BOOST_CHECK(ss.str().find("status = \"fall\"") != std::string::npos);
  BOOST_CHECK(ss.str().find("engine = \"jourdain\"") != std::string::npos);
  fs::remove_all(dir);
}

BOOST_AUTO_TEST_SUITE_END()
