// Danger campaigns (docs/campaigns.md, "Danger campaigns") on a tiny 2-draw campaign of the danger
// library (tests/bridge/data/tiny_danger_campaign.toml: a planned throttle-on-a-patch lowside and a
// safe lane change on the realistic plant, the `imu` and `ekf` settings, road friction drawn +-5 %):
//  - each run carries its event truth (bridge/danger's event_truth) and each setting its judged
//    warnings (judge); the lowside is a lowside and the lane change safe (the library's labels: the
//    patch of friction 0.3-ish stays far below the turn's demand at +-5 %, and the 100 km/h lane
//    change uses about a quarter of the friction 0.95 x 1.3 of the driest draw);
//  - the Kalman filter runs on the lowside although the plant's log ends between two samples;
//  - a detection's lead lies between the arming time (warnings count from 1 s) and the impact;
//  - report.md's danger table gives, per setting, the counts of the draw files (detected of the
//    dangerous runs, safe runs warned), and the report draws per scenario a CDF figure per key
//    state and the sensitivity chart to the drawn road friction, PNG and SVG.
#define BOOST_TEST_MODULE campaign_danger
#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "moto/campaign/report.hpp"
#include "moto/campaign/runner.hpp"
#include "figure_files.hpp"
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

  // Counts of the imu setting (its report row is checked below) and leads of every setting.
  int dangerous = 0, detected = 0, safe = 0, warned = 0;
  for (std::uint64_t k = 0; k < 2; ++k) {
    const nlohmann::json d = nlohmann::json::parse(slurp(moto::campaign::draw_path(dir.string(), k)));
    BOOST_REQUIRE(d["runs"].size() == 4u);  // 2 scenarios x 2 settings
    for (const nlohmann::json& r : d["runs"]) {
      BOOST_REQUIRE_MESSAGE(r.contains("detection"), r.dump());  // no error, every setting judged
      const nlohmann::json& tr = r["danger"];
      const nlohmann::json& det = r["detection"];
      BOOST_TEST(tr["label"] == tr["expect"], r["scenario"].get<std::string>());
      const bool imu = r["setting"] == "imu";
      if (tr["label"] == "safe") {
        safe += imu;
        warned += imu && det["first_warning"].get<double>() >= 0.0;
        continue;
      }
      dangerous += imu;
      if (!det["detected"].get<bool>()) continue;
      detected += imu;
      // Warnings count from the 1 s arming time (moto danger's), the impact ends the lead.
      const double lead = det["lead"], t_impact = tr["t_impact"];
      BOOST_TEST(lead > 0.0);
      BOOST_TEST(lead <= t_impact - 1.0);
    }
  }
  BOOST_TEST(dangerous == 2);  // the lowside in both draws
  BOOST_TEST(safe == 2);
  BOOST_TEST(detected > 0);    // the imu observer's warnings detect it (docs/danger_history.md, "Figures with the static-load filters")

  moto::campaign::ReportOptions o;
  o.dirs = {dir.string()};
  o.out_dir = dir.string();
  o.figures = std::system("command -v gnuplot > /dev/null 2>&1") == 0;  // figures only where gnuplot is
  const std::string md = slurp(moto::campaign::write_report(o).report);
  BOOST_TEST(md.find("## Danger warnings") != std::string::npos);
  const auto rate = [](int k, int n) { return std::to_string(k) + "/" + std::to_string(n) + " ("; };
  const std::string row = "| all | imu | " + rate(detected, dangerous);
  BOOST_TEST(md.find(row) != std::string::npos, row);
  BOOST_TEST(md.find(" | " + rate(warned, safe)) != std::string::npos);
  BOOST_TEST(md.find("| all | ekf | ") != std::string::npos);
  if (o.figures) {
    std::vector<std::string> expected;
    for (const char* sc : {"lowside_throttle_patch_50kph", "safe_lane_change_100kph"}) {
      for (const char* st : {"F_fy", "F_ry", "v_x", "v_y"})
        expected.push_back(std::string("cdf_") + sc + "_realistic_" + st);
      expected.push_back(std::string("sensitivity_") + sc + "_realistic");
    }
    std::sort(expected.begin(), expected.end());
    for (const char* ext : {".png", ".svg"}) {
      std::vector<std::string> files = moto::test::files_ending(dir, ext);
      for (std::string& f : files) {
        const std::string bytes = slurp(dir / f);
        BOOST_TEST((std::string(ext) == ".png" ? moto::test::is_png(bytes) : moto::test::is_svg(bytes)), f);
        f = fs::path(f).replace_extension().string();
      }
      BOOST_TEST(files == expected, boost::test_tools::per_element());
    }
    BOOST_TEST(md.find("](sensitivity_safe_lane_change_100kph_realistic.png)") != std::string::npos);
  }
}
