// Danger campaigns (docs/campaigns.md, "Danger campaigns") on a tiny 2-draw campaign of the danger
// library (tests/bridge/data/tiny_danger_campaign.toml: a planned low-speed capsize and a safe
// lane change on the realistic plant, the `imu` setting, road friction drawn +-5 %):
//  - each run carries its event truth (bridge/danger's event_truth) and each setting its judged
//    warnings (judge); the capsize falls and the lane change is safe (the library's labels: a
//    hands-off 10 km/h capsize is a gravity fall whatever the friction; the 100 km/h lane change
//    uses about a quarter of the friction 0.95 x 1.3 of the driest draw);
//  - a detection's lead lies between the arming time (1 s after the log's start) and the impact;
//  - report.md's danger table gives, per setting, the counts of the draw files (detected of the
//    dangerous runs, safe runs warned), and the report draws the histogram figure.
#define BOOST_TEST_MODULE campaign_danger
#include <boost/test/included/unit_test.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "moto/campaign/report.hpp"
#include "moto/campaign/runner.hpp"
#include "test_paths.hpp"

namespace fs = std::filesystem;

namespace {

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace

BOOST_AUTO_TEST_CASE(danger_scoring_in_draws_and_report) {
  const moto::campaign::Setup su =
      moto::campaign::make_setup(moto::test::source_path("tests/bridge/data/tiny_danger_campaign.toml"));
  const fs::path dir = fs::temp_directory_path() / "moto_campaign_danger_test";
  fs::remove_all(dir);
  moto::campaign::RunOptions ro;
  ro.out_dir = dir.string();
  ro.threads = 2;
  moto::campaign::run_campaign(su, ro);

  int dangerous = 0, detected = 0, safe = 0, safe_warned = 0;
  for (std::uint64_t k = 0; k < 2; ++k) {
    const nlohmann::json d = nlohmann::json::parse(slurp(moto::campaign::draw_path(dir.string(), k)));
    BOOST_REQUIRE(d["runs"].size() == 2u);
    for (const nlohmann::json& r : d["runs"]) {
      BOOST_REQUIRE_MESSAGE(r.contains("detection"), r.dump());
      const nlohmann::json& tr = r["danger"];
      BOOST_TEST(tr["label"] == tr["expect"], r["scenario"].get<std::string>());
      const nlohmann::json& det = r["detection"];
      if (tr["label"] == "safe") {
        ++safe;
        safe_warned += det["first_warning"].get<double>() >= 0.0;
        continue;
      }
      ++dangerous;
      if (!det["detected"].get<bool>()) continue;
      ++detected;
      // The log starts at t = 0 (after the settling); warnings count from the 1 s arming time.
      const double lead = det["lead"], t_impact = tr["t_impact"];
      BOOST_TEST(lead > 0.0);
      BOOST_TEST(lead <= t_impact - 1.0);
    }
  }
  BOOST_TEST(dangerous == 2);
  BOOST_TEST(safe == 2);

  moto::campaign::ReportOptions o;
  o.dirs = {dir.string()};
  o.out_dir = dir.string();
  o.figures = std::system("command -v gnuplot > /dev/null 2>&1") == 0;  // figures only where gnuplot is
  const std::string md = slurp(moto::campaign::write_report(o).report);
  BOOST_TEST(md.find("## Danger warnings") != std::string::npos);
  const auto rate = [](int k, int n) { return std::to_string(k) + "/" + std::to_string(n) + " ("; };
  const std::string row = "| all | imu | " + rate(detected, dangerous);
  BOOST_TEST(md.find(row) != std::string::npos, row);
  BOOST_TEST(md.find(" | " + rate(safe_warned, safe)) != std::string::npos);
  if (o.figures) {
    BOOST_TEST(fs::exists(dir / "hist_fall_capsize_10kph_realistic.png"));
    BOOST_TEST(md.find("hist_safe_lane_change_100kph_realistic.png") != std::string::npos);
  }
}
