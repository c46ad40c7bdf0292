// The plant side of a draw (moto/campaign/perturb.hpp), exact identities on the tiny campaign's
// scenario and the shipped data:
//  - total_mass scales every body (total mass x f exactly, up to one rounding per body);
//  - rider_mass absolute 95 kg adds 20 kg to the nominal 75 kg rider;
//  - speed offsets are km/h; the nominal vehicle is never touched (the observers' one);
//  - IMU mount offset, misalignment, noise factor and bias offset land on the right channels;
//  - road friction scales the scenario's [road] (base and patches) exactly;
//  - realistic-plant rolling resistance and spring rates (Simbody builds), and the drawn road
//    friction reaches the realistic plant: its road_mu_f/r columns are the drawn factor and two
//    draws of different friction give different truth.
#define BOOST_TEST_MODULE campaign_perturb
#include <boost/test/unit_test.hpp>

#include <cmath>

#include "moto/bridge/channel_sets.hpp"
#include "moto/campaign/perturb.hpp"
#include "moto/campaign/runner.hpp"
#include "moto/estimator/units.hpp"
#include "moto/io/sensor_loader.hpp"
#include "test_paths.hpp"
#ifdef MOTO_HAVE_SIMBODY
#include "moto/io/realistic_params_loader.hpp"
#endif

namespace {

using moto::io::ApplyMode;

/// A campaign with the given parameters (name, mode); distributions are irrelevant here.
moto::io::Campaign campaign(const std::vector<std::pair<std::string, ApplyMode>>& ps) {
  moto::io::Campaign c;
  for (const auto& [name, mode] : ps) c.parameters.push_back({0, name, mode, {}});
  return c;
}

// Relative round-off bound of a handful of multiplications of O(1) numbers.
constexpr double kRound = 1e-14;

}  // namespace

BOOST_AUTO_TEST_CASE(vehicle_and_speed) {
  moto::rider::Scenario s = moto::rider::load_scenario(moto::test::source_path("scenarios/paper/straight_50kph.toml"));
  const double m0 = s.vehicle.total_mass(), V0 = s.speed;
  const auto c = campaign({{"total_mass", ApplyMode::factor}, {"rider_mass", ApplyMode::absolute}, {"speed", ApplyMode::offset}});
  moto::campaign::perturb_scenario(c, {1.1, 95.0, 3.6}, s);
  // (m0 * 1.1) + (95 - 75) kg of rider on top.
  BOOST_TEST(std::abs(s.vehicle.total_mass() - (1.1 * m0 + 20.0)) < kRound * m0);
  BOOST_TEST(std::abs(s.speed - (V0 + 1.0)) < kRound * V0);  // 3.6 km/h = 1 m/s
  BOOST_TEST(s.nominal_vehicle.total_mass() == m0);          // the observers' vehicle is untouched
}

BOOST_AUTO_TEST_CASE(imu_mount_noise_bias) {
  const moto::SensorSet nominal = moto::io::load_sensor_set(moto::test::source_path("data/sensors/imu.toml"));
  moto::SensorSet set = nominal;
  const auto c = campaign({{"imu_x", ApplyMode::offset}, {"imu_yaw", ApplyMode::offset},
                           {"accel_noise", ApplyMode::factor}, {"gyro_bias_z", ApplyMode::offset}});
  moto::campaign::perturb_sensors(c, {0.01, 90.0, 2.0, 0.001}, set);
  BOOST_TEST(std::abs(set.p_GrS_Gr.x() - (nominal.p_GrS_Gr.x() + 0.01)) < kRound);
  // Yaw by 90 deg: the sensor x axis points along the nominal sensor y axis.
  const Eigen::Vector3d x_S = nominal.R_GrS.transpose() * set.R_GrS * Eigen::Vector3d::UnitX();
  BOOST_TEST((x_S - Eigen::Vector3d::UnitY()).norm() < kRound);
  for (std::size_t i = 0; i < set.channels.size(); ++i) {
    const moto::Channel ch = set.channels[i].channel;
    const bool accel = ch == moto::Channel::f_x || ch == moto::Channel::f_y || ch == moto::Channel::f_z;
    BOOST_TEST(set.channels[i].noise_density == nominal.channels[i].noise_density * (accel ? 2.0 : 1.0));
    BOOST_TEST(set.channels[i].bias == nominal.channels[i].bias + (ch == moto::Channel::w_z ? 0.001 : 0.0));
  }
}

BOOST_AUTO_TEST_CASE(road_friction_scales_the_road) {
  const moto::rider::Scenario s =
      moto::rider::load_scenario(moto::test::source_path("scenarios/danger/lowside_patch_entry_60kph.toml"));
  BOOST_REQUIRE(s.road.patches.size() == 1u);  // base 1, one patch of 0.35
  moto::io::RoadSpec r = s.road;
  moto::campaign::perturb_road(campaign({{"road_friction", ApplyMode::factor}}), {0.8}, r);
  BOOST_TEST(r.friction == s.road.friction * 0.8);
  BOOST_TEST(r.patches[0].friction == s.road.patches[0].friction * 0.8);
  BOOST_TEST(r.transition == s.road.transition);  // the geometry of the field is not drawn
  r = s.road;
  // absolute 0.5: the base becomes 0.5, the patch keeps its ratio to the base (x 0.5 / 1).
  moto::campaign::perturb_road(campaign({{"road_friction", ApplyMode::absolute}}), {0.5}, r);
  BOOST_TEST(r.friction == 0.5);
  BOOST_TEST(r.patches[0].friction == s.road.patches[0].friction * (0.5 / s.road.friction));
}

#ifdef MOTO_HAVE_SIMBODY
BOOST_AUTO_TEST_CASE(realistic_data) {
  const moto::rider::Scenario s = moto::rider::load_scenario(moto::test::source_path("scenarios/paper/straight_50kph.toml"));
  const moto::sim::RealisticParams p0 =
      moto::sim::load_realistic_params(moto::test::source_path("data/vehicles/gsxr1000_realistic.toml"), s.vehicle);
  moto::sim::RealisticParams p = p0;
  const auto c = campaign({{"rolling_resistance", ApplyMode::factor}, {"fork_stiffness", ApplyMode::absolute},
                           {"shock_stiffness", ApplyMode::factor}});
  moto::campaign::perturb_realistic(c, {2.0, 12345.0, 0.5}, p);
  BOOST_TEST(p.front_tyre.rolling_resistance == 2.0 * p0.front_tyre.rolling_resistance);
  BOOST_TEST(p.rear_tyre.rolling_resistance == 2.0 * p0.rear_tyre.rolling_resistance);
  BOOST_TEST(p.fork.stiffness == 12345.0);
  BOOST_TEST(p.swing_arm.stiffness == 0.5 * p0.swing_arm.stiffness);
}
#endif

#ifdef MOTO_HAVE_SIMBODY
// The drawn realistic data reach the plant: one 0.5 s draw completes with metrics, and drawing
// the rolling resistance 1.5-2x changes the estimation error of v_x (the drive torque and the
// load transfer change) against the nominal draw of the same campaign without parameters.
BOOST_AUTO_TEST_CASE(realistic_draw_runs) {
  const moto::campaign::Setup su =
      moto::campaign::make_setup(moto::test::source_path("tests/bridge/data/tiny_realistic_campaign.toml"));
  const nlohmann::json d = moto::campaign::run_draw(su, 0);
  BOOST_REQUIRE(d["runs"].size() == 1u);
  const nlohmann::json& r = d["runs"][0];
  BOOST_TEST(!r.contains("error"), r.dump());
  BOOST_TEST(r["status"] == "completed");
  moto::campaign::Setup nominal = su;
  nominal.campaign.parameters.clear();
  const nlohmann::json n = moto::campaign::run_draw(nominal, 0);
  BOOST_TEST(n["runs"][0]["states"]["v_x"] != r["states"]["v_x"]);
}
#endif

#ifdef MOTO_HAVE_SIMBODY
// The drawn road friction reaches the realistic plant: on the straight 100 km/h road (no patches)
// the plant's lambda_mu under each tyre is the drawn value exactly at every sample (the field is its
// base there: docs/danger.md, "Road friction"), and a draw of 0.6 against 1.0 changes the truth
// (the MF-MC peak factors D scale with lambda_mu and B = K/(C D) with them, so every nonzero slip
// gives another force).
BOOST_AUTO_TEST_CASE(road_friction_reaches_the_plant) {
  moto::campaign::Setup su =
      moto::campaign::make_setup(moto::test::source_path("tests/bridge/data/tiny_realistic_campaign.toml"));
  su.campaign.parameters = {{0, "road_friction", ApplyMode::absolute, {}}};
  const moto::SensorSet merged = moto::bridge::merged_sensor_set(su.paper_set, su.imu_set);
  std::vector<moto::runs::RunRecord> recs;
  for (double mu : {0.6, 1.0}) {
    const moto::campaign::Draw d{0, 1, {mu}};
    recs.push_back(moto::campaign::run_drawn_plant(su, moto::runs::PlantKind::realistic, su.scenarios[0], d, merged));
    const moto::runs::RunRecord& rec = recs.back();
    BOOST_REQUIRE(rec.samples.size() > 2u);
    const std::size_t n = rec.extra_columns.size();
    BOOST_REQUIRE(rec.extra_columns[n - 2].name == "road_mu_f");
    BOOST_REQUIRE(rec.extra_columns[n - 1].name == "road_mu_r");
    for (const auto& smp : rec.samples) {
      BOOST_TEST(smp.extras(n - 2) == mu);
      BOOST_TEST(smp.extras(n - 1) == mu);
    }
  }
  BOOST_REQUIRE(recs[0].samples.size() == recs[1].samples.size());
  double diff = 0.0;  // largest truth difference over the run [state units]
  for (std::size_t k = 0; k < recs[0].samples.size(); ++k)
    diff = std::max(diff, (recs[0].samples[k].Z.head<moto::ix::n>() - recs[1].samples[k].Z.head<moto::ix::n>()).cwiseAbs().maxCoeff());
  BOOST_TEST(diff > 0.0);
}
#endif
