// Campaign files (moto/io/campaign_loader.hpp): a valid file reads back as written; every kind of
// bad input is refused with one InputError naming the file and the dotted key.
#define BOOST_TEST_MODULE campaign_loader
#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <string>

#include "moto/io/campaign_loader.hpp"
#include "moto/io/input_error.hpp"

namespace {

const std::string kHead =
    "[campaign]\nname = \"t\"\nscenarios = \"straight_50kph\"\nplants = \"jourdain\"\n"
    "settings = \"paper, imu\"\ndraws = 10\nseed = 7\n";

const std::string kUniform = "apply = \"factor\"\ndistribution = \"uniform\"\nmin = 0.9\nmax = 1.1\n";

/// Loading `text` throws an InputError at `key` whose message contains `needle`.
void refused(const std::string& text, const std::string& key, const std::string& needle) {
  try {
    moto::io::load_campaign_from_string(text, "c.toml");
  } catch (const moto::InputError& e) {
    BOOST_TEST(e.file() == "c.toml");
    BOOST_TEST(e.key() == key, "key '" << e.key() << "' != '" << key << "': " << e.what());
    BOOST_TEST(e.message().find(needle) != std::string::npos, e.what());
    BOOST_TEST(std::string(e.what()).find('\n') == std::string::npos);
    return;
  }
  BOOST_FAIL("not refused: " + key);
}

}  // namespace

BOOST_AUTO_TEST_CASE(valid_file_reads_back) {
  const auto c = moto::io::load_campaign_from_string(
      kHead + "duration = 2.0\n[parameters.speed]\napply = \"offset\"\ndistribution = \"normal\"\nmean = 0.0\nsd = 2.0\n"
              "[parameters.rider_mass]\n" + kUniform + "[parameters.imu_yaw]\napply = \"offset\"\n"
              "distribution = \"truncated_normal\"\nmean = 0.0\nsd = 1.0\nmin = -2.0\nmax = 2.0\n",
      "c.toml");
  BOOST_TEST(c.name == "t");
  BOOST_TEST(c.draws == 10);
  BOOST_TEST(c.seed == 7u);
  BOOST_TEST(c.duration == 2.0);
  BOOST_TEST(c.settings.size() == 2u);
  BOOST_TEST(c.settings[1] == "imu");
  BOOST_REQUIRE(c.parameters.size() == 3u);
  // Catalogue order, whatever the file order: rider_mass, imu_yaw, speed.
  BOOST_TEST(c.parameters[0].name == "rider_mass");
  BOOST_TEST(c.parameters[1].name == "imu_yaw");
  BOOST_TEST(c.parameters[1].dist.lo == -2.0);
  BOOST_TEST(c.parameters[2].name == "speed");
  BOOST_TEST((c.parameters[2].mode == moto::io::ApplyMode::offset));
  BOOST_TEST(c.hash.size() == 16u);
  // The hash is of the bytes: a comment changes it (another file version is another campaign).
  BOOST_TEST(moto::io::load_campaign_from_string(kHead + "# x\n", "c.toml").hash !=
             moto::io::load_campaign_from_string(kHead, "c.toml").hash);
}

BOOST_AUTO_TEST_CASE(refusals) {
  refused(kHead + "bogus = 1\n", "campaign.bogus", "unknown");
  refused(kHead + "[parameters.rider_mas]\n" + kUniform, "parameters.rider_mas", "unknown");
  refused(kHead + "[parameters.rider_mass]\n" + kUniform + "sd = 1.0\n", "parameters.rider_mass.sd", "unknown");
  refused(kHead + "[parameters.rider_mass]\napply = \"factor\"\ndistribution = \"normal\"\nmean = 1.0\nsd = 0.1\n",
          "parameters.rider_mass.distribution", "<= 0");
  refused(kHead + "[parameters.rider_mass]\napply = \"factor\"\ndistribution = \"gamma\"\n",
          "parameters.rider_mass.distribution", "gamma");
  refused(kHead + "[parameters.rider_mass]\napply = \"factor\"\ndistribution = \"uniform\"\nmin = 1.1\nmax = 0.9\n",
          "parameters.rider_mass.max", "greater than min");
  refused(kHead + "[parameters.gr_x]\n" + kUniform, "parameters.gr_x.apply", "offset");
  // 1 % acceptance floor of the rejection sampler: [3, 4] sigma keeps 0.13 %.
  refused(kHead + "[parameters.speed]\napply = \"offset\"\ndistribution = \"truncated_normal\"\nmean = 0.0\nsd = 1.0\n"
                  "min = 3.0\nmax = 4.0\n",
          "parameters.speed.min", "at least 1 %");
  refused(kHead + "[parameters.rolling_resistance]\n" + kUniform, "parameters.rolling_resistance.apply",
          "plant 'jourdain' does not apply");
  // Road friction is the realistic plant's only (docs/danger.md): the jourdain plant refuses it.
  refused(kHead + "[parameters.road_friction]\n" + kUniform, "parameters.road_friction.apply",
          "plant 'jourdain' does not apply");
}

BOOST_AUTO_TEST_CASE(header_refusals) {
  // Setting names and the IMU parameters' need of an IMU setting are checked against the suite's
  // settings table by moto::campaign::make_setup (tests/bridge/campaign_settings_test.cpp).
  std::string plant = kHead;
  plant.replace(plant.find("\"jourdain\""), 10, "\"simbody\"");
  refused(plant, "campaign.plants", "allowed: jourdain, matched, realistic");
  std::string twice = kHead;
  twice.replace(twice.find("paper, imu"), 10, "imu, imu");
  refused(twice, "campaign.settings", "twice");
  std::string zero = kHead;
  zero.replace(zero.find("draws = 10"), 10, "draws = 0");
  refused(zero, "campaign.draws", "");
  refused("[campaign]\nname = \"t\"\n", "campaign.scenarios", "");
}

BOOST_AUTO_TEST_CASE(shipped_campaigns_load) {
  const auto load = [](const char* f) { return moto::io::load_campaign(std::string(MOTO_SOURCE_DIR) + "/" + f); };
  // The paper-robustness campaign: the paper suite on the realistic plant, every setting of the
  // suite's table (names checked in campaign_settings_test), >= 500 draws.
  const auto p = load("campaigns/paper_robustness.toml");
  BOOST_TEST(p.draws >= 500);
  BOOST_TEST(p.plants == std::vector<std::string>{"realistic"});
  BOOST_TEST(p.settings.size() == 11u);  // the whole table: 9 + ekf+aug, ukf+aug
  BOOST_TEST(p.parameters.size() >= 20u);
  BOOST_TEST(p.scenarios.size() == 8u);
  // The timing campaign: 500 draws of an 8 s realistic run with one observer.
  const auto o = load("campaigns/overtaking_8s.toml");
  BOOST_TEST(o.draws == 500);
  BOOST_TEST(o.plants == std::vector<std::string>{"realistic"});
  BOOST_TEST(o.settings == std::vector<std::string>{"imu"});
  BOOST_TEST(o.duration == 8.0);
  BOOST_TEST(o.scenarios == std::vector<std::string>{"overtaking_100kph"});
  // The danger campaign: the 15 scenarios of the danger library on the realistic plant, road friction drawn.
  const auto d = load("campaigns/danger_robustness.toml");
  BOOST_TEST(d.scenario_dir == "scenarios/danger");
  BOOST_TEST(d.scenarios.size() == 15u);
  BOOST_TEST(d.plants == std::vector<std::string>{"realistic"});
  BOOST_TEST(std::any_of(d.parameters.begin(), d.parameters.end(), [](const auto& p) { return p.name == "road_friction"; }));
}
