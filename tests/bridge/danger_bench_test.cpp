// The danger benchmark (moto/danger/danger_bench.hpp): report with the summary table first,
// summary.json keys, monitor.csv per run, one estimate column per observer (imu, ekf, ukf)
// produced and scored; a figure (PNG and SVG) per dangerous run and per safe run on which a pass
// warned, none for a safe run without a warning, each pass's verdict in its title; determinism
// (two runs with different thread counts write the same bytes, figures included); --no-figures
// writes no figure; the filters' NIS record: health.csv's columns and values, the over-bound count
// from the arm time to the stop (count_unhealthy, against health.csv on the real runs) and the
// report's "NIS over bound" cells and count line.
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
  // their peak; the imu pass warns a lowside there, docs/danger_history.md "Leads and false warnings on the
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
  // And the indicators of "Monitor rules chosen on 85 runs" (docs/danger_history.md): roll rate, roll
  // acceleration, the stopping-lean test.
  for (const char* c : {"truth_phi_imu [rad]", "truth_saturated_f [-]", "truth_saturated_r [-]", "ekf_lean_from_imu [-]",
                        "ukf_phi_dot [rad/s]", "ekf_roll_accel [rad/s^2]", "truth_stops_beyond_impact [-]"})
    BOOST_TEST(header.find(c) != std::string::npos, c);
  for (const char* c : {"imu_u_f [-]", "ekf_u_f [-]", "ukf_u_f [-]", "truth_u_f [-]"}) {
    const std::size_t p = header.find(c);
    BOOST_TEST((p != std::string::npos && p >= at), c);
    at = p == std::string::npos ? at : p;
  }
  // Last, after the four blocks, each pass's speed slip_min_speed gates [m/s]: max(|v_x|, the wheels'
  // rim speeds |theta_dot| R) of its states.
  const std::string speeds = ",imu_speed [m/s],ekf_speed [m/s],ukf_speed [m/s],truth_speed [m/s]";
  BOOST_TEST(header.size() >= speeds.size());
  BOOST_TEST(header.compare(header.size() - speeds.size(), speeds.size(), speeds) == 0);
  // The imu and ekf lean estimates differ (two estimators on the same noise): column 5 of a pass
  // block is phi; blocks are 20 columns wide after the time column. The truth pass's speed (the
  // last column) is max(|v_x|, |theta_f_dot| R_f, |theta_r_dot| R_r) of the plant's states, from
  // truth.csv's v_x, theta_f_dot, theta_r_dot (columns 4, 9, 10) of the same sample, all written with
  // 17 digits, so equal as numbers.
  // The monitor's vehicle: the scenario's (the estimator's model, whose wheel radii the gate reads).
  const moto::VehicleParams vehicle = moto::io::load_vehicle(moto::test::source_path("data/vehicles/gsxr1000.toml"));
  std::istringstream rows(csv), plant(bytes_of(dir / "a" / "safe_lane_change_100kph" / "truth.csv"));
  std::string line, plant_row;
  std::getline(rows, line);
  std::getline(plant, plant_row);
  bool differ = false;
  std::size_t n_rows = 0;
  while (std::getline(rows, line) && std::getline(plant, plant_row)) {
    std::vector<std::string> f, g;
    std::istringstream ls(line), ps(plant_row);
    for (std::string x; std::getline(ls, x, ',');) f.push_back(x);
    for (std::string x; std::getline(ps, x, ',');) g.push_back(x);
    BOOST_REQUIRE(f.size() == 1u + 4u * 20u + 4u);
    BOOST_REQUIRE(g.size() > 4u);
    differ = differ || f[1 + 4] != f[1 + 20 + 4];
    BOOST_REQUIRE(g.size() > 10u);
    const double rim = std::max({std::abs(std::stod(g[4])), std::abs(std::stod(g[9])) * vehicle.front_wheel.radius,
                                 std::abs(std::stod(g[10])) * vehicle.rear_wheel.radius});
    BOOST_TEST(std::stod(f.back()) == rim);
    ++n_rows;
  }
  BOOST_TEST(n_rows > 100u);
  BOOST_TEST(differ);
  // health.csv (the Kalman columns only, in column order) and summary.json's count read from it:
  // per run, the ekf / ukf rows flagged with t in [arm time, impact) (a safe run: to the end) are
  // unhealthy_samples, the first of them t_unhealthy_s (docs/danger.md "Filter health
  // record"); the bound column is the window's chi-square bound, > 0 at every
  // sample the filter updated on (from the first); the only sample without an update, the
  // off-grid last one at a fall's impact (estimate_pass.cpp), records zeros and no flag.
  for (const auto& x : j.at("runs")) {
    const std::string name = x.at("scenario").get<std::string>();
    std::istringstream hc(bytes_of(dir / "a" / name / "health.csv"));
    std::string row;
    std::getline(hc, row);
    BOOST_TEST(row == "time [s],ekf_nis [-],ekf_nis_window [-],ekf_nis_bound [-],ekf_unhealthy [-],ukf_nis [-],"
                      "ukf_nis_window [-],ukf_nis_bound [-],ukf_unhealthy [-]", name);
    const double t_stop = x.at("label").get<std::string>() == "safe" ? 1e300 : x.at("t_impact_s").get<double>();
    int n[2] = {0, 0}, rows_read = 0, held[2] = {0, 0};
    double t_held = -1.0, t_last = -1.0;  // [s] a sample without an update; the last sample
    double first[2] = {-1.0, -1.0};
    while (std::getline(hc, row)) {
      std::vector<double> f;
      for (std::istringstream rs(row); std::getline(rs, row, ',');) f.push_back(std::stod(row));
      BOOST_REQUIRE(f.size() == 9u);
      ++rows_read;
      t_last = f[0];
      for (int c = 0; c < 2; ++c) {
        if (f[3 + 4 * c] == 0.0) {  // no update at this sample: nothing recorded
          ++held[c];
          t_held = f[0];
          BOOST_TEST((f[1 + 4 * c] == 0.0 && f[2 + 4 * c] == 0.0 && f[4 + 4 * c] == 0.0), name << " t = " << f[0]);
        }
        if (f[4 + 4 * c] == 1.0 && f[0] >= a.arm_time && f[0] < t_stop && n[c]++ == 0) first[c] = f[0];
      }
    }
    BOOST_TEST(rows_read > 0, name);
    BOOST_TEST(held[0] == held[1], name);
    BOOST_TEST(held[0] <= 1, name);
    if (held[0] == 1) BOOST_TEST((x.at("label").get<std::string>() != "safe" && t_held == t_last), name);
    for (int c = 0; c < 2; ++c) {
      const auto& d = x.at("estimates").at(c == 0 ? "ekf" : "ukf");
      BOOST_TEST(d.at("unhealthy_samples").get<int>() == n[c], name << " " << c);
      // Exact: the csv's time (io::format_number) and the json's double both round-trip.
      BOOST_TEST(d.at("t_unhealthy_s").get<double>() == first[c], name << " " << c);
    }
    BOOST_TEST(!x.at("estimates").at("imu").contains("unhealthy_samples"), name);
  }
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

// summary.json's health record (docs/danger.md "Filter health record"): a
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

// dispatch_order: every index once (complete), the longest duration first, equal durations in
// index order (deterministic: the same order on every call); the outputs do not depend on it
// (report_files_and_determinism: the same bytes on 2 threads and on 1).
BOOST_AUTO_TEST_CASE(dispatch_order_is_longest_first_complete_and_deterministic) {
  std::vector<moto::rider::Scenario> s(6);
  const double durations[] = {2.0, 8.0, 2.0, 60.0, 8.0, 0.25};  // [s]
  for (std::size_t i = 0; i < s.size(); ++i) s[i].duration = durations[i];
  const std::vector<std::size_t> order = moto::danger::dispatch_order(s);
  BOOST_TEST((order == std::vector<std::size_t>{3, 1, 4, 0, 2, 5}), boost::test_tools::per_element());
  BOOST_TEST((moto::danger::dispatch_order(s) == order));
  BOOST_TEST(moto::danger::dispatch_order({}).empty());
}

// count_unhealthy (danger_internal.hpp): the flagged samples of a pass from the arm time (included)
// to the stop (the impact, excluded; a safe run: the end) and the first one. Times 0.25 k s, exact
// in binary, so every comparison with the arm time 0.75 s and the stop 1.75 s is exact: flags at
// 0.25 (before the arm time), 0.75 (the arm time), 1.25, 1.75 (the stop), 2.25 (after).
BOOST_AUTO_TEST_CASE(count_unhealthy_counts_from_the_arm_time_to_the_stop) {
  std::vector<double> t;
  for (int k = 0; k < 10; ++k) t.push_back(0.25 * k);
  moto::danger::EstimatePass e;
  e.unhealthy.assign(10, 0);
  for (int k : {1, 3, 5, 7, 9}) e.unhealthy[static_cast<std::size_t>(k)] = 1;
  moto::danger::EstimatePass late = e, none;  // late: flagged only outside the window; none: no health record
  late.unhealthy.assign(10, 0);
  late.unhealthy[1] = late.unhealthy[7] = 1;
  moto::danger::DangerRun r;
  moto::danger::count_unhealthy(e, t, 0.75, 1.75, r);     // a dangerous run: to its impact
  moto::danger::count_unhealthy(e, t, 0.75, 1e300, r);    // a safe run: to the end
  moto::danger::count_unhealthy(late, t, 0.75, 1.75, r);
  moto::danger::count_unhealthy(none, t, 0.75, 1.75, r);
  BOOST_REQUIRE(r.unhealthy_samples.size() == 4u);
  BOOST_TEST(r.unhealthy_samples[0] == 2);  // 0.75 and 1.25
  BOOST_TEST(r.t_unhealthy[0] == 0.75);
  BOOST_TEST(r.unhealthy_samples[1] == 4);  // 0.75, 1.25, 1.75, 2.25
  BOOST_TEST(r.t_unhealthy[1] == 0.75);
  BOOST_TEST(r.unhealthy_samples[2] == 0);
  BOOST_TEST(r.t_unhealthy[2] == -1.0);
  BOOST_TEST(r.unhealthy_samples[3] == 0);
  BOOST_TEST(r.t_unhealthy[3] == -1.0);
  BOOST_TEST((r.has_health == std::vector<bool>{true, true, true, false}), boost::test_tools::per_element());
}

// health.csv (write_health_csv): the time column, then per Kalman pass e_k, the window sum, its
// bound and the flag (0/1), in the given order; each value the double written (17 significant
// digits, io::format_number, read back exactly).
BOOST_AUTO_TEST_CASE(health_csv_columns_and_values) {
  const fs::path path = fs::temp_directory_path() / ("moto_danger_health_" + std::to_string(::getpid()) + ".csv");
  moto::danger::EstimatePass a, b;
  a.nis = {1.5, 0.1};
  a.nis_window = {1.5, 1.6};
  a.nis_bound = {13.815510557964274, 18.467};
  a.unhealthy = {0, 0};
  b.nis = {30.25, 2.0 / 3.0};
  b.nis_window = {30.25, 30.25 + 2.0 / 3.0};
  b.nis_bound = {13.815510557964274, 18.467};
  b.unhealthy = {1, 1};
  const std::vector<double> t{1.0, 1.005};
  moto::danger::write_health_csv(path.string(), t, {"ekf", "ukf"}, {&a, &b});
  std::istringstream in(bytes_of(path));
  std::string line;
  std::getline(in, line);
  BOOST_TEST(line == "time [s],ekf_nis [-],ekf_nis_window [-],ekf_nis_bound [-],ekf_unhealthy [-],ukf_nis [-],"
                     "ukf_nis_window [-],ukf_nis_bound [-],ukf_unhealthy [-]");
  for (std::size_t k = 0; k < t.size(); ++k) {
    BOOST_REQUIRE(std::getline(in, line));
    std::vector<double> f;
    for (std::istringstream ls(line); std::getline(ls, line, ',');) f.push_back(std::stod(line));
    BOOST_REQUIRE(f.size() == 9u);
    const std::vector<double> want{t[k], a.nis[k], a.nis_window[k], a.nis_bound[k], 0.0,
                                   b.nis[k], b.nis_window[k], b.nis_bound[k], 1.0};
    BOOST_TEST(f == want, boost::test_tools::per_element());
  }
  BOOST_TEST(!std::getline(in, line));  // one row per sample, nothing after
  fs::remove(path);
}

// report.md's health text (danger_report): a Kalman column's cell in the runs table states "NIS
// over bound <n> samples from <t> s" when n > 0 and nothing when 0; its estimate-columns line counts
// the runs with n > 0 and the safe ones among them; a column without a health record has neither.
// Three constructed runs, ekf and imu: a safe run flagged 7 samples from 2.5 s, a safe run never
// flagged, a lowside flagged 3 samples from 4.125 s: "2 of 3 runs (1 of 2 safe runs)".
BOOST_AUTO_TEST_CASE(report_states_the_nis_over_bound_counts) {
  moto::danger::DangerResult r;
  r.observer_names = {"ekf", "imu"};
  r.observers = {"ekf: constructed", "imu: constructed"};
  const struct {
    const char* name;
    moto::danger::EventClass label;
    int n;
    double first;
  } cases[] = {{"safe_flagged", moto::danger::EventClass::safe, 7, 2.5},
               {"safe_quiet", moto::danger::EventClass::safe, 0, -1.0},
               {"lowside_flagged", moto::danger::EventClass::lowside, 3, 4.125}};
  for (const auto& c : cases) {
    moto::danger::DangerRun x;
    x.scenario.name = c.name;
    x.scenario.danger.expect = moto::danger::to_string(c.label);
    x.truth.label = c.label;
    x.truth.t_impact = c.label == moto::danger::EventClass::safe ? -1.0 : 5.5;
    x.riding_time = 5.0;
    x.estimated = {moto::danger::Detection{}, moto::danger::Detection{}};
    x.t_failure = {-1.0, -1.0};
    x.lean_error_max = {0.0, 0.0};
    x.cpu_seconds = {0.0, 0.0};
    x.unhealthy_samples = {c.n, 0};
    x.t_unhealthy = {c.first, -1.0};
    x.has_health = {true, false};
    r.runs.push_back(x);
  }
  const std::string md = moto::danger::danger_report(r, moto::danger::DangerOptions{});
  // The line of md that begins with `start` (a runs-table row, an estimate-columns line; empty: none).
  const auto line_from = [&](const std::string& start) {
    const std::size_t p = md.find(start);
    return p == std::string::npos ? std::string() : md.substr(p, md.find('\n', p) - p);
  };
  const std::string flagged = line_from("| safe_flagged |"), quiet = line_from("| safe_quiet |"),
                    lowside = line_from("| lowside_flagged |");
  BOOST_TEST(flagged.find("; NIS over bound 7 samples from 2.5 s |") != std::string::npos, flagged);
  BOOST_TEST(lowside.find("; NIS over bound 3 samples from 4.125 s |") != std::string::npos, lowside);
  BOOST_TEST(quiet.find("NIS over bound") == std::string::npos, quiet);
  std::size_t cells = 0;  // one cell per flagged run (the ekf column's), none for imu
  for (std::size_t p = md.find("; NIS over bound "); p != std::string::npos; p = md.find("; NIS over bound ", p + 1)) ++cells;
  BOOST_TEST(cells == 2u);
  const std::string ekf = line_from("- ekf: ekf: constructed;"), imu = line_from("- imu: imu: constructed;");
  BOOST_TEST(ekf.size() > 0u);
  BOOST_TEST(ekf.find("; NIS over its bound (windowed, a diagnostic") != std::string::npos, ekf);
  BOOST_TEST(ekf.find("after the arm time in 2 of 3 runs (1 of 2 safe runs)") != std::string::npos, ekf);
  BOOST_TEST(imu.size() > 0u);
  BOOST_TEST(imu.find("NIS") == std::string::npos, imu);
}

// The musts line of report.md judges the unrounded leads and prints them truncated to 0.01 ms with a
// verdict: a held-out median of 299.96 ms (which whole milliseconds would print as "300") reads
// "299.96 ms (must >= 300: NOT met", 299.996 ms "299.99 ms (... NOT met" (rounding would print
// 300.00), and a lead of 60 samples formed as a difference of sample times (5.5 - 5.2, a few 1e-16 s
// short of 0.3) "300.00 ms (... met"; the minimum and the false warnings likewise. Constructed: three
// held-out lowsides detected with the leads below, one safe run with `fw` warning onsets; ekf only.
BOOST_AUTO_TEST_CASE(report_musts_line_judges_the_unrounded_leads) {
  const struct {
    double leads[3];  // [s]
    int fw;
    const char* expect;
  } cases[] = {
      {{0.1499, 0.29996, 0.9}, 1,
       "held-out lead time minimum 149.90 ms (must >= 150: NOT met), median 299.96 ms (must >= 300: NOT met;"},
      {{0.15, 0.3, 0.9}, 0, "held-out lead time minimum 150.00 ms (must >= 150: met), median 300.00 ms (must >= 300: met;"},
      {{0.1, 0.299996, 0.9}, 0, "minimum 100.00 ms (must >= 150: NOT met), median 299.99 ms (must >= 300: NOT met;"},
      {{5.5 - 5.35, 5.5 - 5.2, 0.9}, 0,
       "minimum 150.00 ms (must >= 150: met), median 300.00 ms (must >= 300: met;"},
  };
  for (const auto& c : cases) {
    moto::danger::DangerResult r;
    r.observer_names = {"ekf"};
    r.observers = {"ekf: constructed"};
    auto run = [&](const std::string& name, moto::danger::EventClass label, double lead, int onsets) {
      moto::danger::DangerRun x;
      x.scenario.name = name;
      x.scenario.danger.expect = moto::danger::to_string(label);
      x.scenario.danger.held_out = true;
      x.truth.label = label;
      x.truth.t_impact = label == moto::danger::EventClass::safe ? -1.0 : 5.5;
      x.riding_time = 5.0;
      moto::danger::Detection d;
      d.detected = lead > 0.0;
      d.lead = lead;
      d.onsets = onsets;
      x.estimated = {d};
      x.t_failure = {-1.0};
      x.lean_error_max = {0.0};
      x.cpu_seconds = {0.0};
      x.unhealthy_samples = {0};
      x.t_unhealthy = {-1.0};
      x.has_health = {false};
      r.runs.push_back(x);
    };
    for (int i = 0; i < 3; ++i) run("lowside_" + std::to_string(i), moto::danger::EventClass::lowside, c.leads[i], 1);
    run("safe_0", moto::danger::EventClass::safe, -1.0, c.fw);
    const std::string md = moto::danger::danger_report(r, moto::danger::DangerOptions{});
    const std::size_t p = md.find("- **ekf**: ");
    BOOST_REQUIRE(p != std::string::npos);
    const std::string line = md.substr(p, md.find('\n', p) - p);
    BOOST_TEST(line.find(c.expect) != std::string::npos, line);
    BOOST_TEST(line.find(c.fw == 0 ? "false warnings on all safe runs: 0 (must 0: met)"
                                   : "false warnings on all safe runs: 1 (must 0: NOT met)") != std::string::npos,
               line);
  }
}
