// A campaign's observers are the paper suite's settings table (moto/campaign/setup.hpp,
// bridge/suite/src/settings.hpp):
//  - every setting of the table runs in a campaign draw (one 1 s jourdain draw): one result per
//    setting, in the file's order, with finite metrics, and distinct observers give distinct errors;
//  - the shipped paper_robustness campaign names every setting of the table;
//  - a name that is not in the table, an IMU parameter without an IMU setting, and a paper-set
//    setting on a danger scenario are refused with one line naming the file and the key.
#define BOOST_TEST_MODULE campaign_settings
#include <boost/test/unit_test.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "moto/campaign/runner.hpp"
#include "moto/io/input_error.hpp"
#include "settings.hpp"  // the suite's table (bridge/suite/src)
#include "test_paths.hpp"

namespace fs = std::filesystem;

namespace {

/// make_setup(path) throws an InputError of `path` at `key` whose one-line message contains `needle`.
void refused(const std::string& path, const std::string& key, const std::string& needle) {
  try {
    moto::campaign::make_setup(path);
  } catch (const moto::InputError& e) {
    BOOST_TEST(e.file() == path);
    BOOST_TEST(e.key() == key, "key '" << e.key() << "' != '" << key << "': " << e.what());
    BOOST_TEST(e.message().find(needle) != std::string::npos, e.what());
    BOOST_TEST(std::string(e.what()).find('\n') == std::string::npos);
    return;
  }
  BOOST_FAIL("not refused: " + key);
}

/// A campaign file in the temporary directory (its scenarios are looked up from the working
/// directory upwards: ctest runs inside the build tree of the source tree).
std::string temp_campaign(const std::string& name, const std::string& text) {
  const fs::path p = fs::temp_directory_path() / ("moto_campaign_settings_" + name + ".toml");
  std::ofstream(p) << text;
  return p.string();
}

}  // namespace

BOOST_AUTO_TEST_CASE(every_table_setting_runs) {
  const moto::campaign::Setup su =
      moto::campaign::make_setup(moto::test::source_path("tests/bridge/data/tiny_settings_campaign.toml"));
  BOOST_TEST(su.campaign.settings == moto::suite::setting_names());  // the file names the whole table
  const nlohmann::json d = moto::campaign::run_draw(su, 0);
  BOOST_REQUIRE(d["runs"].size() == su.campaign.settings.size());
  std::vector<double> rmse_vx;
  for (std::size_t k = 0; k < su.campaign.settings.size(); ++k) {
    const nlohmann::json& r = d["runs"][k];
    BOOST_TEST(!r.contains("error"), r.dump());
    BOOST_TEST(r["setting"] == su.campaign.settings[k]);
    for (const auto& [state, m] : r["states"].items())
      for (const auto& x : m) BOOST_TEST(std::isfinite(x.get<double>()), state);
    rmse_vx.push_back(r["states"]["v_x"][1]);
  }
  // paper (fixed gain, paper profile) and corrected (schedule) are different observers on the
  // same noise-free record, imu and ekf on the same noisy IMU record: the same observer would give
  // the same bits (deterministic code and inputs), so any difference shows two observers; the
  // forward-speed error differs physically (the force profiles, the filters' gains).
  BOOST_TEST(rmse_vx[0] != rmse_vx[1]);
  BOOST_TEST(rmse_vx[2] != rmse_vx[3]);
}

BOOST_AUTO_TEST_CASE(paper_robustness_names_every_setting) {
  const moto::io::Campaign c = moto::io::load_campaign(moto::test::source_path("campaigns/paper_robustness.toml"));
  BOOST_TEST(c.settings == moto::suite::setting_names());
}

BOOST_AUTO_TEST_CASE(refusals) {
  refused(moto::test::source_path("tests/bridge/data/bad_setting_campaign.toml"), "campaign.settings",
          "'ekff' is not a setting of the suite; allowed: paper, corrected, imu, ekf, ukf, fixed, extended, paper+aug, imu+aug, "
          "ekf+aug, ukf+aug");
  // The jourdain plant: these refusals come before any plant check (and in builds without Simbody).
  const std::string head = "[campaign]\nname = \"t\"\nplants = \"jourdain\"\ndraws = 1\nseed = 1\n";
  refused(temp_campaign("noimu", head + "scenarios = \"straight_50kph\"\nsettings = \"paper, paper+aug\"\n"
                                        "[parameters.accel_noise]\napply = \"factor\"\ndistribution = \"uniform\"\n"
                                        "min = 0.9\nmax = 1.1\n"),
          "parameters.accel_noise.apply", "acts on the IMU sensors only");
  refused(temp_campaign("danger_paper", head + "scenarios = \"fall_capsize_10kph\"\nscenario_dir = \"scenarios/danger\"\n"
                                               "settings = \"imu, corrected\"\n"),
          "campaign.settings", "'corrected' observes the paper set");
}
