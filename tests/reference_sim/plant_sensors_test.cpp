// Sensor signals synthesized from the Simbody plants' own kinematics (docs/model.md sec. 12;
// reference_sim/internal/moto/simbody/plant_sensors.hpp):
//  (a) matched plant vs the independent Jourdain output map (moto::measure) at random states;
//  (b) realistic plant at rest and at straight running (gravity projection with its pitch), and
//      realistic vs matched IMU on the 100 km/h lane change, default data and the stiff-tyre
//      convergence configuration of realistic_simulator_lane_change_test.cpp.
#define BOOST_TEST_MODULE plant_sensors_test
#include <boost/test/data/test_case.hpp>
#include <boost/test/unit_test.hpp>

#include <chrono>
#include <cmath>
#include <limits>

#include <Eigen/Geometry>

#include "moto/runs/matched_plant.hpp"
#include "moto/runs/realistic_plant.hpp"
#include "moto/estimator/sensors.hpp"
#include "moto/simbody/plant.hpp"
#include "sensor_sets.hpp"
#include "moto/simbody/plant_sensors.hpp"
#include "moto/rider/scenario.hpp"
#include "random_states.hpp"
#include "realistic_test_support.hpp"

namespace ix = moto::ix;
using moto::Channel;

namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();

moto::SensorSet full_set() { return moto::test::all_channels_offset_mount(); }

/// IMU-only set with the mount at G_r in rear-body axes (for the gravity checks).
moto::SensorSet imu_at_Gr() {
  moto::SensorSet s;
  s.name = "imu at G_r";
  for (Channel c : {Channel::f_x, Channel::f_y, Channel::f_z, Channel::w_x, Channel::w_y, Channel::w_z, Channel::v_x_dot,
                    Channel::v_y_dot, Channel::psi_dot, Channel::phi_dot})
    s.channels.push_back({c, 0.0, 0.0});
  return s;
}

bool is_accel(Channel c) {
  return c == Channel::v_x_dot || c == Channel::v_y_dot || (c >= Channel::f_x && c <= Channel::f_z);
}

const moto::rider::Scenario& lane_change() {
  static const moto::rider::Scenario s =
      moto::rider::load_scenario(moto::test::source_path("scenarios/lane_change_100kph.toml"));
  return s;
}

}  // namespace

// (a) The matched plant and the Jourdain model are independent implementations of the same
// physics; their v_dot agree to ~1e-13 (crosscheck_instant, docs/reference_sim.md) with a derived
// bound of 1e-9 relative (round-off x cond(M), crosscheck.cpp). Every acceleration channel here is
// a combination of v_dot with coefficients of order 1 + |p_VS| (< 1 m lever arms) plus terms of the
// state alone computed to round-off, so it inherits that bound relative to the case's acceleration
// scale a_ref = g + max over the case's |v_dot| entries x (1 m + |p_VS|) (angular entries times a
// lever arm). Rate and copy channels involve no dynamics: the two sides form R_OS^T w from the same
// angles with a few 3x3 products, each with relative round-off <= 3 eps, so 16 eps x (sum of the
// rates' magnitudes + the channel's magnitude) bounds them. Thin discs and round tyres (crowns 0.06 /
// 0.09 m: the IMU, a rear-body point, rolls about the rear crown line on both sides, docs/model.md sec. 3).
BOOST_DATA_TEST_CASE(matched_plant_measurements_equal_jourdain_output_map, boost::unit_test::data::make({false, true}),
                     round) {
  const moto::VehicleParams& p = round ? moto::test::gsxr1000_round() : moto::test::gsxr1000();
  const moto::ModelConfig cfg;
  const moto::sim::Plant plant(p, cfg);
  const moto::SensorSet set = full_set();
  moto::test::StateSampler rng(20250505);
  const double lever = 1.0 + (Eigen::Vector3d(0, 0, p.h) + set.p_GrS_Gr).norm();
  double worst_acc = 0.0, worst_rate = 0.0;
  double wall = 0.0;
  const int n = 60;
  for (int k = 0; k < n; ++k) {
    const moto::State X = rng.state();
    const moto::Input u = rng.input();
    const moto::sim::PlantPose pose{rng.uniform(-500, 500), rng.uniform(-500, 500), rng.uniform(-3, 3), rng.uniform(-3, 3)};
    const SimTK::State s = plant.make_state(X, u, pose);
    const auto t0 = std::chrono::steady_clock::now();
    const Eigen::VectorXd y = moto::sim::measure(plant, s, set);
    wall += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const Eigen::VectorXd yj = moto::measure(p, cfg, set, X, u);
    BOOST_REQUIRE_EQUAL(y.size(), set.size());
    const moto::Vec7<double> vd = plant.v_dot(s);
    const double a_ref = p.g + lever * vd.head<5>().cwiseAbs().maxCoeff();
    const double rates = X.segment<7>(ix::v0 + 2).cwiseAbs().sum();
    for (int i = 0; i < set.size(); ++i) {
      const Channel c = set.channels[static_cast<std::size_t>(i)].channel;
      const double e = std::abs(y(i) - yj(i));
      if (is_accel(c)) {
        worst_acc = std::max(worst_acc, e / a_ref);
        BOOST_CHECK_MESSAGE(e <= 1e-9 * a_ref, "case " << k << " " << moto::to_string(c) << ": simbody " << y(i)
                                                      << " jourdain " << yj(i) << " (a_ref " << a_ref << ")");
      } else {
        const double tol = 16 * kEps * (rates + std::abs(yj(i)));
        worst_rate = std::max(worst_rate, e / (rates + std::abs(yj(i))));
        BOOST_CHECK_MESSAGE(e <= tol, "case " << k << " " << moto::to_string(c) << ": simbody " << y(i) << " jourdain "
                                             << yj(i));
      }
    }
  }
  BOOST_TEST_MESSAGE("matched vs Jourdain, " << n << " random states, offset+rotated mount: worst acceleration channel "
                     << worst_acc << " of a_ref, worst rate/copy channel " << worst_rate << " relative; measure() "
                     << 1e6 * wall / n << " us per call (13 channels, realize Acceleration)");
}

// (b1) Realistic plant at rest, settled (4 s, the settle of realistic_plant_loads_test): every body at
// rest, so a_S = 0 and f = R_OS^T (0, 0, g), with R_OGr = Rz(psi) Rx(phi) Ry(mu) built here from
// get_X and get_pose (the plant's own pitch mu, measured +1.18e-3 rad nose down: the front tyre deflects 9.3 mm, the rear 7.8 mm).
// Tolerance: the remaining transient. The slowest radial/pitch mode of the sprung mass has a
// damping rate zeta w >= c_susp / (2 m) ~ 1.5 kN s/m / (2 x 303 kg) ~ 2.5 1/s, so after 4 s
// the initial ~1e-3 m offset from the eq. (10) sag (the tyres' settled_pose is exact only at the
// static loads) leaves at most 1e-3 m x w^2 e^{-10} ~ 1e-3 x 400 x 4.5e-5 ~ 2e-5 m/s^2; 1e-3 m/s^2
// (1e-4 g) allows a 50x slower decay. The rates and the paper accelerations are bounded likewise:
// 1e-4 rad/s (1e-3 m/s^2 over the 10 m lever of... no lever: rates ~ a / w with w ~ 20 1/s, i.e.
// 5e-5 rad/s; 1e-4).
BOOST_AUTO_TEST_CASE(realistic_at_rest_measures_gravity_in_its_pitched_axes) {
  const moto::sim::RealisticPlant plant(moto::test::gsxr1000_realistic());
  const auto st = moto::sim::realistic_straight_start(plant, 0.0);
  moto::sim::RealisticSimulator sim(plant);
  sim.initialize(st.Z, st.u, st.pose);
  const auto run = sim.run(4.0);
  BOOST_REQUIRE(run.status == moto::SimStatus::completed);
  const SimTK::State& s = sim.state();
  for (const moto::SensorSet& set : {imu_at_Gr(), full_set()}) {
    const Eigen::VectorXd y = moto::sim::measure(plant, s, set);
    const moto::State X = plant.get_X(s);
    const double mu = plant.get_pose(s).pitch;
    const Eigen::Matrix3d R_OGr = (Eigen::AngleAxisd(X(ix::psi), Eigen::Vector3d::UnitZ()) *
                                   Eigen::AngleAxisd(X(ix::phi), Eigen::Vector3d::UnitX()) *
                                   Eigen::AngleAxisd(mu, Eigen::Vector3d::UnitY()))
                                      .toRotationMatrix();
    const Eigen::Vector3d f_expected = (R_OGr * set.R_GrS).transpose() * Eigen::Vector3d(0, 0, plant.params().vehicle.g);
    double ef = 0, er = 0, ea = 0;
    for (int i = 0; i < set.size(); ++i) {
      const Channel c = set.channels[static_cast<std::size_t>(i)].channel;
      if (c >= Channel::f_x && c <= Channel::f_z)
        ef = std::max(ef, std::abs(y(i) - f_expected(static_cast<int>(c) - static_cast<int>(Channel::f_x))));
      else if ((c >= Channel::w_x && c <= Channel::w_z) || c == Channel::psi_dot || c == Channel::phi_dot)
        er = std::max(er, std::abs(y(i)));
      else if (c == Channel::v_x_dot || c == Channel::v_y_dot)
        ea = std::max(ea, std::abs(y(i)));
    }
    BOOST_TEST_MESSAGE("realistic at rest (" << set.name << "): pitch " << mu << " rad, |f - R^T g z| " << ef
                       << " m/s^2, |rates| " << er << " rad/s, |v_dot| " << ea << " m/s^2");
    BOOST_TEST(ef <= 1e-3);
    BOOST_TEST(er <= 1e-4);
    BOOST_TEST(ea <= 1e-3);
    // The pitch really enters: without it f_x would be off by g sin(mu) ~ 1.2e-2 m/s^2 (>> 1e-3).
    BOOST_TEST(std::abs(plant.params().vehicle.g * std::sin(mu)) > 10 * 1e-3);
  }
}

// (b2) Paper channels of the realistic plant are the exact derivatives of get_X's v_x, v_y: check
// against central differences of get_X along a free run with frozen inputs (roll and yaw motion,
// steering torque and front brake, so both derivatives are non-trivial). With h = 1e-3 s the
// central-difference truncation error is h^2/6 |d3v/dt3|; the fastest mode excited is the tyre
// radial bounce (w ~ sqrt(k / m_unsprung) ~ sqrt(1.6e5 / 15) ~ 100 1/s) with an acceleration
// amplitude <~ 1 m/s^2 here, so |d3v/dt3| <~ a w^2 ~ 1e4 m/s^4 and the error <~ 2e-3 m/s^2 at the
// start, decaying with the tyre damping; the smooth part (~1 m/s^2 at ~10 1/s) adds ~2e-5. The
// integrator (accuracy 1e-10) adds ~1e-10 m/s / 2h ~ 5e-8. Checked after the first 0.05 s
// (bounce decayed by e^{-zeta w t}, zeta w ~ c / (2 m_unsprung) ~ 10 1/s: factor 0.6) with a
// bound of 5e-3 m/s^2.
BOOST_AUTO_TEST_CASE(realistic_paper_channels_are_derivatives_of_get_X) {
  const moto::sim::RealisticPlant plant(moto::test::gsxr1000_realistic());
  auto st = moto::sim::realistic_straight_start(plant, 25.0);
  st.Z(ix::phi_dot) = 0.3;
  st.Z(ix::psi_dot) = 0.2;
  st.u(moto::iu::tau) = 8.0;
  st.u(moto::iu::tau_Bf) = 60.0;
  moto::sim::SimulatorOptions o;
  o.accuracy = 1e-10;
  const double h = 1e-3;
  o.sample_period = h;
  moto::sim::RealisticSimulator sim(plant, o);
  sim.initialize(st.Z, st.u, st.pose);
  moto::SensorSet set;
  set.channels = {{Channel::v_x_dot}, {Channel::v_y_dot}};
  std::vector<moto::State> X;
  std::vector<Eigen::VectorXd> y;
  for (int k = 0; k <= 200; ++k) {
    BOOST_REQUIRE(sim.run(k * h).status == moto::SimStatus::completed);
    X.push_back(plant.get_X(sim.state()));
    y.push_back(moto::sim::measure(plant, sim.state(), set));
  }
  double worst = 0, scale = 0;
  for (std::size_t k = 50; k + 1 < X.size(); ++k) {
    const double fd_x = (X[k + 1](ix::v_x) - X[k - 1](ix::v_x)) / (2 * h);
    const double fd_y = (X[k + 1](ix::v_y) - X[k - 1](ix::v_y)) / (2 * h);
    worst = std::max({worst, std::abs(y[k](0) - fd_x), std::abs(y[k](1) - fd_y)});
    scale = std::max({scale, std::abs(y[k](0)), std::abs(y[k](1))});
  }
  BOOST_TEST_MESSAGE("realistic paper channels vs central differences of get_X (h = 1 ms, 0.05..0.2 s): worst "
                     << worst << " m/s^2 (derivatives up to " << scale << " m/s^2)");
  BOOST_TEST(scale > 0.1);
  BOOST_TEST(worst <= 5e-3);
}

// (b3) Realistic vs matched IMU on the 100 km/h lane change, same rider and sensor set (mount
// offset and rotated). The realistic plant pitches, heaves and has suspension and compliant
// tyres, so the signals differ; the figure is measured and reported. With the convergence
// configuration (suspension locked, crown radius 0, static loads in the law, no lift or rolling
// resistance, drag at G_r, tyres 16x stiffer: realistic_simulator_lane_change_test.cpp) the plants converge
// (the trajectory distance falls from 0.078 to 0.055), so the IMU difference must shrink too.
BOOST_AUTO_TEST_CASE(realistic_imu_approaches_matched_as_the_plant_is_made_rigid) {
  const moto::rider::Scenario& sc = lane_change();
  const moto::SensorSet set = full_set();
  moto::runs::MatchedSettings mo;
  mo.accuracy = 1e-8;
  moto::runs::RunOptions with_set;
  with_set.sensors = &set;
  const auto m = moto::runs::MatchedPlant(mo).run(sc, with_set);
  BOOST_REQUIRE(m.status.status == moto::SimStatus::completed);

  // Over the manoeuvre only (t >= 1 s, where the path starts to bend): the realistic start is the
  // matched equilibrium on the settled pose, not an equilibrium of the realistic plant (the drag
  // and drive-torque pitch moments, which matched's planar joint absorbs, move ~50 N of load
  // between the tyres), so the first ~0.5 s hold a tyre-bounce/pitch transient whose
  // accelerations ~ dF / m do not shrink with the stiffness (they get faster, not smaller). Its
  // peak is printed separately.
  const double t_manoeuvre = sc.lane_change.start_time;
  auto compare = [&](const moto::runs::RunRecord& r, const char* what) {
    BOOST_REQUIRE_MESSAGE(r.status.status == moto::SimStatus::completed, r.status.message);
    BOOST_REQUIRE_EQUAL(r.samples.size(), m.samples.size());
    Eigen::VectorXd dmax = Eigen::VectorXd::Zero(set.size() + 2), amax = Eigen::VectorXd::Zero(set.size());
    double f_start = 0.0;
    for (std::size_t k = 0; k < r.samples.size(); ++k) {
      const Eigen::VectorXd d = r.samples[k].y - m.samples[k].y;
      if (r.samples[k].t < t_manoeuvre - 1e-9) {
        f_start = std::max(f_start, d.segment<3>(4).norm());
        continue;
      }
      dmax.head(set.size()) = dmax.head(set.size()).cwiseMax(d.cwiseAbs());
      dmax(set.size()) = std::max(dmax(set.size()), d.segment<3>(4).norm());         // |delta f| (f_x..f_z)
      dmax(set.size() + 1) = std::max(dmax(set.size() + 1), d.segment<3>(7).norm());  // |delta w|
      amax = amax.cwiseMax(m.samples[k].y.cwiseAbs());
    }
    BOOST_TEST_MESSAGE("realistic (" << what << ") vs matched on the lane change, t >= " << t_manoeuvre
                       << " s, max |diff| (max |matched|); start transient (t < " << t_manoeuvre
                       << " s) max |delta f| " << f_start << " m/s^2:");
    for (int i = 0; i < set.size(); ++i)
      BOOST_TEST_MESSAGE("  " << moto::to_string(set.channels[static_cast<std::size_t>(i)].channel) << " " << dmax(i)
                              << " (" << amax(i) << ") "
                              << moto::unit_of(set.channels[static_cast<std::size_t>(i)].channel));
    BOOST_TEST_MESSAGE("  |delta f| " << dmax(set.size()) << " m/s^2, |delta w| " << dmax(set.size() + 1)
                                      << " rad/s (vector norms, max over the run)");
    return dmax;
  };
  moto::runs::RealisticSettings ro;
  ro.accuracy = 1e-7;
  const Eigen::VectorXd d_default = compare(moto::runs::RealisticPlant(ro).run(sc, with_set), "default data");

  moto::sim::RealisticParams p = moto::runs::realistic_params_for(sc, ro);
  p.front_tyre.crown_radius = p.rear_tyre.crown_radius = 0.0;
  p.C_L = 0.0;
  p.p_GroCp_Gr = Eigen::Vector3d(0, 0, p.vehicle.h);
  p.front_tyre.radial_stiffness *= 16;
  p.rear_tyre.radial_stiffness *= 16;
  p.front_tyre.radial_damping *= 4;
  p.rear_tyre.radial_damping *= 4;
  ro.params = &p;
  ro.config.suspension = false;
  ro.config.rolling_resistance = false;
  ro.config.static_law_loads = true;
  const Eigen::VectorXd d_rigid = compare(moto::runs::RealisticPlant(ro).run(sc, with_set), "convergence configuration, k x 16");
  // The lateral and yaw channels are those the manoeuvre excites and the convergence check is
  // about (y, phi, psi), and the IMU vectors: their differences must shrink.
  for (int i = 0; i < set.size(); ++i) {
    const Channel c = set.channels[static_cast<std::size_t>(i)].channel;
    if (c == Channel::v_y_dot || c == Channel::psi_dot || c == Channel::phi_dot)
      BOOST_TEST(d_rigid(i) < d_default(i), moto::to_string(c) << ": " << d_rigid(i) << " vs " << d_default(i));
  }
  BOOST_TEST(d_rigid(set.size()) < d_default(set.size()));          // specific force
  BOOST_TEST(d_rigid(set.size() + 1) < d_default(set.size() + 1));  // angular rate
}
