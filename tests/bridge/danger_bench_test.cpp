// The danger benchmark (moto/danger/danger_bench.hpp): report with the summary table first,
// summary.json keys, monitor.csv per run, one estimate column per observer (imu, ekf, ukf)
// produced and scored; a figure (PNG and SVG) per dangerous run and per safe run on which a pass
// warned, none for a safe run without a warning, each pass's verdict in its title; determinism
// (two runs with different thread counts write the same bytes, figures included); --no-figures
// writes no figure.
#define BOOST_TEST_MODULE danger_bench_test
#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <vector>

#include <nlohmann/json.hpp>
#include <unistd.h>

#include "danger_internal.hpp"  // write_summary_json (bridge/danger/src)
#include "danger_options.hpp"
#include "moto/danger/danger_bench.hpp"
#include "figure_files.hpp"
#include "moto/io/campaign_loader.hpp"  // io::content_hash
#include "moto/io/input_error.hpp"
#include "moto/io/input_file.hpp"
#include "moto/io/vehicle_loader.hpp"
#include "test_paths.hpp"

namespace fs = std::filesystem;

namespace {
using moto::test::file_bytes;
std::string bytes_of(const fs::path& p) { return file_bytes(p); }
moto::danger::DangerOptions options(const fs::path& out) {
  moto::danger::DangerOptions o = moto::test::shipped_danger_options(out.string());
  o.observers = {"imu", "ekf", "ukf"};
  // A fall, a safe run a pass warns on (the 2 m patch with the rear brake: both plant tyres past
  // their peak; the imu pass warns a lowside there, docs/danger.md "Leads and false warnings on the
  // 35 tuning runs", where every run is a tuning run; the 35 deg turn no longer warns) and a safe run
  // without any warning: every branch of the figure set.
  o.only = {"fall_capsize_10kph", "safe_patch_rear_brake_65kph", "safe_lane_change_100kph"};
  return o;
}
/// "<name>: <class>, lead <ms> ms" of a detection, as the figure's title states it (summary.json's lead_s).
std::string lead_text(const std::string& name, const nlohmann::json& d, const std::string& label) {
  return name + ": " + label + ", lead " + std::to_string(std::lround(d.at("lead_s").get<double>() * 1000.0)) + " ms";
}

/// The figure set of run directory `out`: danger.png and danger.svg (valid signatures) exactly for
/// the dangerous runs and the safe runs on which a pass warned, named in the report; the title of
/// each states every detecting pass's lead, a safe run's title its false warnings.
void check_figures(const fs::path& out, const moto::danger::DangerResult& r, const nlohmann::json& j, const std::string& md) {
  std::vector<std::string> expected;
  int warned_safe = 0, quiet_safe = 0;
  for (std::size_t i = 0; i < r.runs.size(); ++i) {
    const nlohmann::json& x = j.at("runs")[i];
    const std::string name = x.at("scenario"), label = x.at("label");
    std::vector<std::pair<std::string, nlohmann::json>> passes{{"truth states", x.at("truth_states")}};
    for (const auto& [o, d] : x.at("estimates").items()) passes.emplace_back(o, d);
    bool warned = false;
    for (const auto& p : passes) warned = warned || p.second.at("first_class").get<int>() >= 0;
    if (label == "safe") (warned ? warned_safe : quiet_safe) += 1;
    const bool figure = label != "safe" || warned;
    BOOST_TEST(r.runs[i].figure == (figure ? name + "/danger.png" : std::string()), name);
    BOOST_TEST((md.find("](" + name + "/danger.png)") != std::string::npos) == figure, name);
    if (!figure) continue;
    expected.push_back(name + "/danger");
    const std::string svg = bytes_of(out / name / "danger.svg");
    BOOST_TEST(moto::test::is_png(bytes_of(out / name / "danger.png")), name);
    BOOST_TEST(moto::test::is_svg(svg), name);
    for (const auto& [pass, d] : passes) {
      if (d.at("detected").get<bool>()) BOOST_TEST(svg.find(lead_text(pass, d, label)) != std::string::npos, name + " " + pass);
      if (label == "safe" && d.at("first_class").get<int>() >= 0) BOOST_TEST(svg.find(pass + ": FALSE ") != std::string::npos, pass);
    }
  }
  // Both kinds of safe run are in the sample (else choose other scenarios in options()).
  BOOST_TEST(warned_safe >= 1);
  BOOST_TEST(quiet_safe >= 1);
  std::vector<std::string> png = moto::test::files_ending(out, ".png"), svg = moto::test::files_ending(out, ".svg");
  for (std::vector<std::string>* v : {&png, &svg})
    for (std::string& f : *v) f = fs::path(f).replace_extension().generic_string();
  std::sort(expected.begin(), expected.end());
  BOOST_TEST(png == expected, boost::test_tools::per_element());
  BOOST_TEST(svg == expected, boost::test_tools::per_element());
}

}  // namespace

BOOST_AUTO_TEST_CASE(report_files_and_determinism) {
  const fs::path dir = fs::temp_directory_path() / ("moto_danger_bench_test_" + std::to_string(::getpid()));
  moto::danger::DangerOptions a = options(dir / "a");
  a.jobs = 2;
  const moto::danger::DangerResult r = moto::danger::run_danger(a, nullptr);
  BOOST_REQUIRE(r.runs.size() == 3u);
  const std::string md = bytes_of(dir / "a" / "report.md");
  BOOST_TEST(md.rfind("# moto danger\n\n## Summary\n", 0) == 0u);  // summary table first
  BOOST_TEST(md.find("## Musts") != std::string::npos);
  for (const char* row : {"| imu | fall | tuning |", "| ekf | fall | tuning |", "| ukf | fall | tuning |",
                          "| truth states | fall | tuning |", "- **ekf**: held-out", "- **ukf**: held-out"})
    BOOST_TEST(md.find(row) != std::string::npos, row);
  const nlohmann::json j = nlohmann::json::parse(bytes_of(dir / "a" / "summary.json"));
  BOOST_REQUIRE(j.at("runs").size() == 3u);
  BOOST_REQUIRE(j.at("observers").size() == 3u);
  // Each column is the estimator it names (the suite's table row), not a copy of another.
  BOOST_TEST(j.at("observers")[0].at("description").get<std::string>().find("linear scheduled observer") !=
             std::string::npos);
  BOOST_TEST(j.at("observers")[1].at("name").get<std::string>() == "ekf");
  BOOST_TEST(j.at("observers")[1].at("description").get<std::string>().rfind("extended Kalman filter", 0) == 0u);
  BOOST_TEST(j.at("observers")[2].at("description").get<std::string>().rfind("square-root unscented", 0) == 0u);
  // data/danger/kalman.toml sets [model] load_transfer = true, pitch_compliance > 0 and the crown
  // radii 0.06 / 0.09 m: both filters must run with them, and their descriptions say so.
  for (int k : {1, 2}) {
    const std::string d = j.at("observers")[k].at("description").get<std::string>();
    BOOST_TEST(d.find("quasi-static load transfer") != std::string::npos);
    BOOST_TEST(d.find("quasi-static suspension pitch") != std::string::npos);
    BOOST_TEST(d.find("toroidal tyres of crown radius 0.06 / 0.09 m") != std::string::npos, d);
  }
  for (const auto& x : j.at("runs")) {
    for (const char* k : {"scenario", "expect", "split", "label", "t_impact_s", "estimates", "truth_states", "inputs"})
      BOOST_TEST(x.contains(k), k);
    // The run's own files (suite::scenario_inputs on the realistic plant): exactly the scenario, its
    // vehicle and that vehicle's [realistic] companion, each with the hash of the bytes at the path named.
    const auto& in = x.at("inputs");
    BOOST_TEST(in.size() == 3u);
    for (const char* k : {"scenario", "vehicle", "vehicle_realistic"}) {
      BOOST_REQUIRE(in.contains(k));
      const std::string f = in.at(k).at("file").get<std::string>();
      BOOST_TEST(in.at(k).at("fnv1a64").get<std::string>() == moto::io::content_hash(moto::io::read_input_file(f)), f);
    }
    BOOST_TEST(fs::path(in.at("scenario").at("file").get<std::string>()).stem().string() == x.at("scenario").get<std::string>());
    // The companion is the file the vehicle loader resolves from the recorded vehicle's [realistic]
    // key (the rule the realistic plant loads by), not a name built from the vehicle's.
    BOOST_TEST(fs::equivalent(moto::io::load_vehicle(in.at("vehicle").at("file").get<std::string>()).realistic_file,
                              in.at("vehicle_realistic").at("file").get<std::string>()));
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
  // The physical lead bound (docs/danger.md, "Physical lead bound"): the capsize's cause is its
  // hands-off push (tau set to 2 N m, no ramp) at the road station v0 * 1.0 s; t_cause_s must be the
  // first sample of truth.csv at which the applied tau is the push's (the settling run is slower
  // than v0, so that is 1.125 s, not 1.0 s); the bound is impact minus that instant; the safe runs
  // have none (null). No pass beats the bound of any run that has one (a warning before the cause
  // onset is a false warning, not a detection). The summary table carries the bound's column.
  BOOST_TEST(md.find("| physical bound med / min [ms] |") != std::string::npos);
  for (const auto& x : j.at("runs")) {
    const std::string name = x.at("scenario").get<std::string>();
    BOOST_TEST(x.at("cause_after_impact").get<bool>() == false, name);
    // The event truth's cause saturation (docs/danger.md, "Event truth"): a capsize and a safe run
    // have none (null, tyre -1).
    BOOST_TEST(x.at("t_saturation_s").is_null(), name);
    BOOST_TEST(x.at("saturated_tyre").get<int>() == -1, name);
    if (!x.at("lead_bound_s").is_null()) {
      const double bound = x.at("lead_bound_s").get<double>();
      for (const char* o : {"imu", "ekf", "ukf"})
        if (x.at("estimates").at(o).at("detected").get<bool>())
          BOOST_TEST(x.at("estimates").at(o).at("lead_s").get<double>() <= bound, name << " " << o);
      if (x.at("truth_states").at("detected").get<bool>())
        BOOST_TEST(x.at("truth_states").at("lead_s").get<double>() <= bound, name);
    }
    if (name != "fall_capsize_10kph") {
      BOOST_TEST(x.at("lead_bound_s").is_null(), name);  // safe runs
      continue;
    }
    BOOST_REQUIRE(!x.at("lead_bound_s").is_null());
    const double t_c = x.at("t_cause_s").get<double>(), bound = x.at("lead_bound_s").get<double>();
    BOOST_TEST(bound == x.at("t_impact_s").get<double>() - t_c);
    std::istringstream truth(bytes_of(dir / "a" / "fall_capsize_10kph" / "truth.csv"));
    std::string row;
    std::getline(truth, row);
    std::vector<std::string> head;
    for (std::istringstream hs(row); std::getline(hs, row, ',');) head.push_back(row);
    const std::size_t c_tau = std::find(head.begin(), head.end(), "tau [N m]") - head.begin();
    BOOST_REQUIRE(c_tau < head.size());
    double first_push = -1.0;  // [s] first sample with the push's tau
    while (first_push < 0.0 && std::getline(truth, row)) {
      std::vector<double> f;
      for (std::istringstream rs(row); std::getline(rs, row, ',');) f.push_back(std::stod(row));
      if (f.at(c_tau) == 2.0) first_push = f.at(0);
    }
    BOOST_TEST(t_c == first_push, boost::test_tools::tolerance(1e-9));  // the log's time column, 17 digits
  }
  // monitor.csv carries one block of columns per pass, the truth states last.
  const std::string csv = bytes_of(dir / "a" / "safe_lane_change_100kph" / "monitor.csv");
  const std::string header = csv.substr(0, csv.find('\n'));
  std::size_t at = 0;
  // Every pass writes the monitor's own IMU lean, each tyre's saturation and the lean source.
  // And the indicators of "Monitor rules chosen on 85 runs" (docs/danger.md): roll rate, roll
  // acceleration, the stopping-lean test.
  for (const char* c : {"truth_phi_imu [rad]", "truth_saturated_f [-]", "truth_saturated_r [-]", "ekf_lean_from_imu [-]",
                        "ukf_phi_dot [rad/s]", "ekf_roll_accel [rad/s^2]", "truth_stops_beyond_impact [-]"})
    BOOST_TEST(header.find(c) != std::string::npos, c);
  for (const char* c : {"imu_u_f [-]", "ekf_u_f [-]", "ukf_u_f [-]", "truth_u_f [-]"}) {
    const std::size_t p = header.find(c);
    BOOST_TEST((p != std::string::npos && p >= at), c);
    at = p == std::string::npos ? at : p;
  }
  // The imu and ekf lean estimates differ (two estimators on the same noise): column 5 of a pass
  // block is phi; blocks are 20 columns wide after the time column.
  std::istringstream rows(csv);
  std::string line;
  std::getline(rows, line);
  bool differ = false;
  while (std::getline(rows, line) && !differ) {
    std::vector<std::string> f;
    std::istringstream ls(line);
    for (std::string x; std::getline(ls, x, ',');) f.push_back(x);
    BOOST_REQUIRE(f.size() == 1u + 4u * 20u);
    differ = f[1 + 4] != f[1 + 20 + 4];
  }
  BOOST_TEST(differ);
  check_figures(dir / "a", r, j, md);
  // Determinism: one thread instead of two; the same numbers and figures, byte for byte.
  moto::danger::DangerOptions b = options(dir / "b");
  b.jobs = 1;
  b.only = {"fall_capsize_10kph", "safe_patch_rear_brake_65kph"};
  moto::danger::run_danger(b, nullptr);
  for (const char* f : {"fall_capsize_10kph/monitor.csv", "safe_patch_rear_brake_65kph/monitor.csv", "fall_capsize_10kph/danger.png",
                        "fall_capsize_10kph/danger.svg", "safe_patch_rear_brake_65kph/danger.png", "safe_patch_rear_brake_65kph/danger.svg"})
    BOOST_TEST(bytes_of(dir / "a" / f) == bytes_of(dir / "b" / f), f);
  // --no-figures: the same run, no figure file and none in the report.
  moto::danger::DangerOptions c = options(dir / "c");
  c.only = {"fall_capsize_10kph"};
  c.observers = {"imu"};
  c.figures = false;
  const moto::danger::DangerResult rc = moto::danger::run_danger(c, nullptr);
  BOOST_TEST(moto::test::files_ending(dir / "c", ".png").empty());
  BOOST_TEST(moto::test::files_ending(dir / "c", ".svg").empty());
  BOOST_TEST(rc.runs.at(0).figure.empty());
  BOOST_TEST(bytes_of(dir / "c" / "report.md").find("](") == std::string::npos);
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

// summary.json's event-truth saturation (docs/danger.md, "Event truth"): a run whose truth saturated
// a tyre carries its time and tyre, not null. A constructed result (a front saturating at 5.1 s of a
// lowside whose impact is at 5.5 s; no pass detected), written by write_summary_json: the field is
// the truth's time, the tyre 0 (front), the saturation before the impact; then the rear (tyre 1).
BOOST_AUTO_TEST_CASE(summary_json_carries_the_truths_saturation) {
  namespace fs = std::filesystem;
  const fs::path path = fs::temp_directory_path() / ("moto_danger_summary_" + std::to_string(::getpid()) + ".json");
  for (int tyre : {0, 1}) {
    moto::danger::DangerResult r;
    r.observer_names = {"ekf"};
    r.observers = {"ekf: constructed"};
    moto::danger::DangerRun x;
    x.scenario.name = "lowside_constructed";
    x.scenario.danger.expect = "lowside";
    x.truth.label = moto::danger::EventClass::lowside;
    x.truth.t_impact = 5.5;
    x.truth.t_saturation = 5.1;
    x.truth.saturated_tyre = tyre;
    x.estimated = {moto::danger::Detection{}};
    x.t_failure = {-1.0};
    x.lean_error_max = {0.0};
    r.runs.push_back(x);
    moto::danger::write_summary_json(path.string(), r);
    std::ifstream in(path);
    const nlohmann::json j = nlohmann::json::parse(in);
    const auto& run = j.at("runs").at(0);
    BOOST_REQUIRE(!run.at("t_saturation_s").is_null());
    BOOST_TEST(run.at("t_saturation_s").get<double>() == 5.1);  // written as the double it is (JSON round trip)
    BOOST_TEST(run.at("saturated_tyre").get<int>() == tyre);
    BOOST_TEST(run.at("t_saturation_s").get<double>() <= run.at("t_impact_s").get<double>());
  }
  fs::remove(path);
}

// summary.json's health record (docs/danger.md "Filter health and the roll-reversal divergence"): a
// Kalman column carries its flagged-sample count and first flagged time; a column without a health
// record (has_health false, or a constructed run without one) carries neither key.
BOOST_AUTO_TEST_CASE(summary_json_carries_the_filters_health) {
  namespace fs = std::filesystem;
  const fs::path path = fs::temp_directory_path() / ("moto_danger_health_" + std::to_string(::getpid()) + ".json");
  moto::danger::DangerResult r;
  r.observer_names = {"ekf", "imu"};
  r.observers = {"ekf: constructed", "imu: constructed"};
  moto::danger::DangerRun x;
  x.scenario.name = "safe_constructed";
  x.scenario.danger.expect = "safe";
  x.truth.label = moto::danger::EventClass::safe;
  x.estimated = {moto::danger::Detection{}, moto::danger::Detection{}};
  x.t_failure = {-1.0, -1.0};
  x.lean_error_max = {0.0, 0.0};
  x.unhealthy_samples = {7, 0};
  x.t_unhealthy = {2.5, -1.0};
  x.has_health = {true, false};
  r.runs.push_back(x);
  moto::danger::write_summary_json(path.string(), r);
  std::ifstream in(path);
  const nlohmann::json j = nlohmann::json::parse(in);
  const auto& est = j.at("runs").at(0).at("estimates");
  BOOST_TEST(est.at("ekf").at("unhealthy_samples").get<int>() == 7);
  BOOST_TEST(est.at("ekf").at("t_unhealthy_s").get<double>() == 2.5);
  BOOST_TEST(!est.at("imu").contains("unhealthy_samples"));
  fs::remove(path);
}
