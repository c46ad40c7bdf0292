// The danger benchmark (moto/danger/danger_bench.hpp): report with the summary table first,
// summary.json keys, a PNG per dangerous run, monitor.csv per run, one estimate column per observer
// (imu, ekf, ukf) produced and scored, and determinism (two runs with different thread counts
// write the same bytes).
#define BOOST_TEST_MODULE danger_bench_test
#include <boost/test/unit_test.hpp>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <vector>

#include <nlohmann/json.hpp>
#include <unistd.h>

#include "moto/danger/danger_bench.hpp"
#include "moto/io/input_error.hpp"
#include "test_paths.hpp"

namespace fs = std::filesystem;

namespace {
/// The bytes of a file (empty when it cannot be read: every comparison below then fails).
std::string bytes_of(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}
moto::danger::DangerOptions options(const fs::path& out) {
  moto::danger::DangerOptions o;
  o.scenario_dir = moto::test::source_path("scenarios/danger");
  o.imu_sensors = moto::test::source_path("data/sensors/imu.toml");
  o.weights = moto::test::source_path("data/weights/default.toml");
  o.kalman_weights = moto::test::source_path("data/danger/kalman.toml");
  o.observers = {"imu", "ekf", "ukf"};
  o.thresholds = moto::test::source_path("data/danger/thresholds.toml");
  o.only = {"fall_capsize_10kph", "safe_patch_upright_80kph"};
  o.out_dir = out.string();
  return o;
}
}  // namespace

BOOST_AUTO_TEST_CASE(report_files_and_determinism) {
  const fs::path dir = fs::temp_directory_path() / ("moto_danger_bench_test_" + std::to_string(::getpid()));
  moto::danger::DangerOptions a = options(dir / "a");
  a.jobs = 2;
  const moto::danger::DangerResult r = moto::danger::run_danger(a, nullptr);
  BOOST_REQUIRE(r.runs.size() == 2u);
  const std::string md = bytes_of(dir / "a" / "report.md");
  BOOST_TEST(md.rfind("# moto danger\n\n## Summary\n", 0) == 0u);  // summary table first
  BOOST_TEST(md.find("## Musts") != std::string::npos);
  for (const char* row : {"| imu | fall | tuning |", "| ekf | fall | tuning |", "| ukf | fall | tuning |",
                          "| truth states | fall | tuning |", "- **ekf**: held-out", "- **ukf**: held-out"})
    BOOST_TEST(md.find(row) != std::string::npos, row);
  const nlohmann::json j = nlohmann::json::parse(bytes_of(dir / "a" / "summary.json"));
  BOOST_REQUIRE(j.at("runs").size() == 2u);
  BOOST_REQUIRE(j.at("observers").size() == 3u);
  // Each column is the estimator it names (the suite's table row), not a copy of another.
  BOOST_TEST(j.at("observers")[0].at("description").get<std::string>().find("linear scheduled observer") !=
             std::string::npos);
  BOOST_TEST(j.at("observers")[1].at("name").get<std::string>() == "ekf");
  BOOST_TEST(j.at("observers")[1].at("description").get<std::string>().rfind("extended Kalman filter", 0) == 0u);
  BOOST_TEST(j.at("observers")[2].at("description").get<std::string>().rfind("square-root unscented", 0) == 0u);
  for (const auto& x : j.at("runs")) {
    for (const char* k : {"scenario", "expect", "split", "label", "t_impact_s", "estimates", "truth_states"})
      BOOST_TEST(x.contains(k), k);
    // Every estimate column is scored: a detection record per observer, judged against the truth
    // (a detection has a lead in (0, t_impact]; a safe run has no lead).
    for (const char* o : {"imu", "ekf", "ukf"}) {
      BOOST_REQUIRE(x.at("estimates").contains(o));
      const auto& d = x.at("estimates").at(o);
      for (const char* k :
           {"detected", "lead_s", "first_warning_s", "first_class", "onsets", "t_failure_s", "lean_error_max_deg"})
        BOOST_TEST(d.contains(k), k);
      BOOST_TEST(d.at("lean_error_max_deg").get<double>() >= 0.0);
      if (d.at("detected").get<bool>()) {
        BOOST_TEST(d.at("lead_s").get<double>() > 0.0);
        BOOST_TEST(d.at("lead_s").get<double>() <= x.at("t_impact_s").get<double>());
      }
    }
  }
  // monitor.csv carries one block of columns per pass, the truth states last.
  const std::string csv = bytes_of(dir / "a" / "safe_patch_upright_80kph" / "monitor.csv");
  const std::string header = csv.substr(0, csv.find('\n'));
  std::size_t at = 0;
  // Every pass writes the monitor's own IMU lean, each tyre's saturation and the lean source.
  for (const char* c : {"truth_phi_imu [rad]", "truth_saturated_f [-]", "truth_saturated_r [-]", "ekf_lean_from_imu [-]"})
    BOOST_TEST(header.find(c) != std::string::npos, c);
  for (const char* c : {"imu_u_f [-]", "ekf_u_f [-]", "ukf_u_f [-]", "truth_u_f [-]"}) {
    const std::size_t p = header.find(c);
    BOOST_TEST((p != std::string::npos && p >= at), c);
    at = p == std::string::npos ? at : p;
  }
  // The imu and ekf lean estimates differ (two estimators on the same noise): column 5 of a pass
  // block is phi; blocks are 15 columns wide after the time column.
  std::istringstream rows(csv);
  std::string line;
  std::getline(rows, line);
  bool differ = false;
  while (std::getline(rows, line) && !differ) {
    std::vector<std::string> f;
    std::istringstream ls(line);
    for (std::string x; std::getline(ls, x, ',');) f.push_back(x);
    BOOST_REQUIRE(f.size() == 1u + 4u * 15u);
    differ = f[1 + 4] != f[1 + 15 + 4];
  }
  BOOST_TEST(differ);
  // The dangerous run has its figure (PNG signature), the safe one none.
  const std::string png = bytes_of(dir / "a" / "fall_capsize_10kph" / "danger.png");
  BOOST_TEST(png.substr(0, 8) == std::string("\x89PNG\r\n\x1a\n", 8));
  BOOST_TEST(!fs::exists(dir / "a" / "safe_patch_upright_80kph" / "danger.png"));
  BOOST_TEST(fs::exists(dir / "a" / "safe_patch_upright_80kph" / "monitor.csv"));
  // Determinism: one thread, no figures; the same numbers.
  moto::danger::DangerOptions b = options(dir / "b");
  b.jobs = 1;
  b.figures = false;
  moto::danger::run_danger(b, nullptr);
  for (const char* f : {"fall_capsize_10kph/monitor.csv", "safe_patch_upright_80kph/monitor.csv", "summary.json"})
    BOOST_TEST(bytes_of(dir / "a" / f) == bytes_of(dir / "b" / f), f);
  fs::remove_all(dir);
}

BOOST_AUTO_TEST_CASE(observer_names_are_checked_before_any_run) {
  // A setting the danger benchmark cannot build (paper sensors) and an unknown name: one-line
  // InputError naming the option, before any plant run or file.
  const fs::path dir = fs::temp_directory_path() / ("moto_danger_bench_bad_" + std::to_string(::getpid()));
  for (const char* bad : {"paper", "nonsense"}) {
    moto::danger::DangerOptions o = options(dir);
    o.observers = {"imu", bad};
    BOOST_CHECK_EXCEPTION(moto::danger::run_danger(o, nullptr), moto::InputError, [](const moto::InputError& e) {
      return std::string(e.what()).find("--observers") != std::string::npos;
    });
  }
  BOOST_TEST(!fs::exists(dir / "report.md"));
  fs::remove_all(dir);
}
