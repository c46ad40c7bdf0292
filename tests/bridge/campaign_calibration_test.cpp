// imu+aug's standstill calibration in a campaign that draws the gyros' noise density (docs/observer.md
// sec. 11.9; tests/bridge/data/calibrated_campaign.toml: gyro_noise x 5..10, imu+aug with
// data/augmentation/imu_aug.toml's [calibration]). The calibration's samples come from the run's drawn
// sensor model and its prior std from the design's own (nominal) set:
//  - the observer the campaign builds for a drawn set starts its gyro-bias states at the mean of the
//    drawn set's standstill samples (bit for bit; not the nominal set's) and its prior at the design
//    set's sigma_0^2 = N^2 / T + q T / 3 (relative 1e-12, the square of the std against its product;
//    not the drawn set's, F^2 N^2 / T + q T / 3, 3.6x to 11.6x larger for F in [5, 10] with the imu
//    set's N = 2e-4 (rad/s)/sqrt(Hz), T = 10 s and q T / 3 = 3.3e-8 (rad/s)^2);
//  - a drawn run (run_draw) gives the estimates, bit for bit, of the same campaign without the
//    parameter whose imu set carries the drawn densities (the same noise seed: make_draw's first
//    output), so the run's samples and its calibration read the drawn set; with the nominal set for
//    the calibration's samples the two runs would differ.
#define BOOST_TEST_MODULE campaign_calibration
#include <boost/test/unit_test.hpp>

#include <cmath>
#include <memory>
#include <string>

#include "moto/bridge/standstill_calibration.hpp"
#include "moto/campaign/perturb.hpp"
#include "moto/campaign/runner.hpp"
#include "moto/campaign/sampling.hpp"
#include "moto/campaign/setup.hpp"
#include "moto/estimator/observer/augmented_tv_observer.hpp"
#include "moto/estimator/observer/design.hpp"
#include "test_paths.hpp"

using namespace moto;

namespace {
const char* const kCampaign = "tests/bridge/data/calibrated_campaign.toml";

/// The IMU set with every gyro channel's noise density times f (perturb_sensors' gyro_noise).
SensorSet gyro_noise_times(SensorSet set, double f) {
  for (ChannelSpec& c : set.channels)
    if (c.channel == Channel::w_x || c.channel == Channel::w_y || c.channel == Channel::w_z) c.noise_density *= f;
  return set;
}
}  // namespace

BOOST_AUTO_TEST_CASE(the_observer_takes_the_drawn_set_for_the_samples_and_the_design_set_for_the_prior) {
  const campaign::Setup su = campaign::make_setup(test::source_path(kCampaign));
  const campaign::Draw d = campaign::make_draw(su.campaign, 0);
  BOOST_REQUIRE_EQUAL(d.values.size(), 1u);
  const double F = d.values[0];
  BOOST_REQUIRE(F >= 5.0 && F <= 10.0);
  SensorSet drawn = su.imu_set;
  campaign::perturb_sensors(su.campaign, d.values, drawn);
  const SensorSet times_f = gyro_noise_times(su.imu_set, F);  // the second case's set: perturb_sensors' bits
  BOOST_REQUIRE_EQUAL(drawn.channels.size(), times_f.channels.size());
  for (std::size_t c = 0; c < drawn.channels.size(); ++c) BOOST_TEST(drawn.channels[c].noise_density == times_f.channels[c].noise_density);
  const rider::Scenario& s = su.scenarios.front();
  const State X0 = obs::paper_initial_estimate(s.nominal_vehicle, s.speed);
  const std::uint64_t seed = 20241010;  // any ride seed
  const bridge::RideSensors ride{&drawn, s.sample_rate, seed};
  const std::unique_ptr<obs::Observer> ob = campaign::make_observer(su, s, "imu+aug", X0, ride);
  const auto* tv = dynamic_cast<const obs::AugmentedTimeVaryingObserver*>(ob.get());
  BOOST_REQUIRE(tv != nullptr);  // prior_std given: the time-varying gain, where the calibration acts
  const obs::Augmentation& a = tv->augmentation();
  BOOST_REQUIRE(a.calibration.on());
  const bridge::StandstillCalibration want = bridge::standstill_calibration(a, su.imu_set, ride);
  const bridge::RideSensors nominal_ride{&su.imu_set, s.sample_rate, seed};
  const bridge::StandstillCalibration nominal_samples = bridge::standstill_calibration(a, su.imu_set, nominal_ride);
  const bridge::StandstillCalibration drawn_prior = bridge::standstill_calibration(a, drawn, ride);
  BOOST_REQUIRE(!want.states.empty());
  const Eigen::VectorXd dist = tv->disturbances();     // k [unit_of(kind)]
  const Eigen::MatrixXd P0 = tv->full_covariance();    // n x n [state unit^2]: P_0 before any update
  for (std::size_t i = 0; i < want.states.size(); ++i) {
    const int st = want.states[i];
    const Eigen::Index j = ix::n + st;
    BOOST_TEST_MESSAGE("  " << to_string(a.states[static_cast<std::size_t>(st)].kind) << ": mean " << dist(st)
                       << " rad/s (nominal set's samples " << nominal_samples.mean(static_cast<Eigen::Index>(i))
                       << "), prior std " << std::sqrt(P0(j, j)) << " rad/s (drawn set's "
                       << drawn_prior.std(static_cast<Eigen::Index>(i)) << "), F " << F);
    BOOST_TEST(dist(st) == want.mean(static_cast<Eigen::Index>(i)));
    BOOST_TEST(dist(st) != nominal_samples.mean(static_cast<Eigen::Index>(i)));
    const double s0 = want.std(static_cast<Eigen::Index>(i));
    BOOST_TEST(std::abs(P0(j, j) - s0 * s0) <= 1e-12 * s0 * s0);
    const double sd = drawn_prior.std(static_cast<Eigen::Index>(i));
    BOOST_TEST(P0(j, j) < 0.5 * sd * sd);  // the drawn set's variance is >= 3.6x larger (header)
  }
}

BOOST_AUTO_TEST_CASE(a_drawn_run_reads_the_drawn_set) {
  const campaign::Setup su = campaign::make_setup(test::source_path(kCampaign));
  const double F = campaign::make_draw(su.campaign, 0).values.at(0);
  campaign::Setup fixed = su;  // no parameter: the nominal draw on an imu set with the drawn densities
  fixed.campaign.parameters.clear();
  fixed.imu_set = gyro_noise_times(su.imu_set, F);
  const nlohmann::json r = campaign::run_draw(su, 0), f = campaign::run_draw(fixed, 0);
  BOOST_REQUIRE_EQUAL(r["runs"].size(), 1u);
  BOOST_REQUIRE_EQUAL(f["runs"].size(), 1u);
  BOOST_TEST(!r["runs"][0].contains("error"), r.dump());
  BOOST_TEST(r["runs"][0]["states"].dump() == f["runs"][0]["states"].dump());
  // and the parameter matters: the nominal campaign (the design's densities) gives other estimates
  campaign::Setup nominal = su;
  nominal.campaign.parameters.clear();
  BOOST_TEST(campaign::run_draw(nominal, 0)["runs"][0]["states"].dump() != r["runs"][0]["states"].dump());
}
