// Tests of bridge/suite (moto paper): a two-scenario suite end to end on the matched Simbody plant
// (the Jourdain plant in a build without Simbody) with every output file checked, the claims of
// the report computed from the runs, and the refusals.
#define BOOST_TEST_MODULE paper_suite_test
#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>
#include <unistd.h>

#include "moto/bridge/display_units.hpp"
#include "moto/estimator/observer/augmentation_text.hpp"
#include "moto/estimator/state.hpp"
#include "moto/io/augmentation_loader.hpp"
#include "moto/io/campaign_loader.hpp"  // io::content_hash
#include "moto/io/input_error.hpp"
#include "moto/io/input_file.hpp"
#include "moto/io/sensor_loader.hpp"
#include "moto/io/vehicle_loader.hpp"
#include "moto/runs/plant_kind.hpp"
#include "moto/suite/paper_suite.hpp"
#include "report_claims.hpp"  // bridge/suite/src: the claims on hand-built runs
#include "suite_report_checks.hpp"
#include "test_paths.hpp"

using namespace moto;
using namespace moto::test;
namespace fs = std::filesystem;

namespace {

std::string read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  BOOST_REQUIRE_MESSAGE(in, "cannot read " << p);
  std::ostringstream os;
  os << in.rdbuf();
  return os.str();
}

void write_text(const fs::path& p, const std::string& text) {
  std::ofstream out(p);
  out << text;
}

/// A claim cell's verdict is "not met": "**not met**, figure", or "**not met** (qualifier), figure"
/// when the claim landed within its bound for a reason that does not count (docs/paper_suite.md,
/// "Claims summary": met only at a rolling-resistance prior's value, or a prior outside the plant's f_r).
bool cell_not_met(const std::string& c) {
  return c.rfind("**not met**, ", 0) == 0 || c.rfind("**not met** (", 0) == 0;
}

std::string replace(std::string t, const std::string& from, const std::string& to) {
  const auto pos = t.find(from);
  BOOST_REQUIRE_MESSAGE(pos != std::string::npos, "not found: " << from);
  return t.replace(pos, from.size(), to);
}

/// A scenario directory with shortened copies (8 s, 2 s window) of two suite scenarios and the
/// vehicle path made absolute (the directory is outside the source tree); `tag` keeps the
/// directories of test cases apart.
fs::path short_suite_dir(const std::string& tag = "") {
  const fs::path dir = fs::temp_directory_path() / ("moto_suite_test_" + tag + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir / "scenarios");
  for (const char* name : {"straight_50kph", "rider_mass_plus30_50kph"}) {
    std::string t = read_text(test::source_path(std::string("scenarios/paper/") + name + ".toml"));
    t = replace(t, "\"data/vehicles/gsxr1000.toml\"", "\"" + test::source_path("data/vehicles/gsxr1000.toml") + "\"");
    t = replace(t, "duration = 15.0", "duration = 8.0");
    t = replace(t, "final_window = 3.0", "final_window = 2.0");
    write_text(dir / "scenarios" / (std::string(name) + ".toml"), t);
  }
  return dir;
}

suite::SuiteOptions options(const fs::path& dir) {
  suite::SuiteOptions o;
  o.scenario_dir = (dir / "scenarios").string();
  o.out_dir = (dir / "out").string();
  o.paper_sensors = test::source_path("data/sensors/paper.toml");
  o.imu_sensors = test::source_path("data/sensors/imu.toml");
  o.weights = test::source_path("data/weights/default.toml");
  o.kalman_weights = test::source_path("data/weights/kalman.toml");
  o.schedule_speeds_kph = {30, 40, 50, 60, 70};
  o.plants = {runs::to_string(runs::default_plant_kinds().front())};  // matched with Simbody, else jourdain
  o.jobs = 2;
  return o;
}

/// A figure of the suite: the PNG (its 8-byte signature) and the SVG beside it (XML prolog, one
/// <svg> element closed at the end), both complete, i.e. more than a header.
void check_figure(const fs::path& png) {
  const std::string p = read_text(png);
  BOOST_CHECK_MESSAGE(p.size() > 1000 && p.compare(0, 8, "\x89PNG\r\n\x1a\n") == 0, png);
  fs::path svg = png;
  svg.replace_extension(".svg");
  const std::string s = read_text(svg);
  BOOST_CHECK_MESSAGE(s.size() > 1000 && s.rfind("<?xml", 0) == 0 && s.find("<svg") != std::string::npos &&
                          s.find("</svg>") != std::string::npos && s.find("</svg>") + 8 >= s.size(),
                      svg);
}

/// The claims summary's lines: report.md's first table (header, separator, a row per plant / setting).
std::vector<std::string> summary_lines(const std::string& report) {
  std::istringstream in(report);
  std::vector<std::string> table;
  std::string line;
  while (std::getline(in, line) && line.rfind("|", 0) != 0) BOOST_REQUIRE(line.rfind("Generated", 0) != 0);
  for (; in && line.rfind("|", 0) == 0; std::getline(in, line)) table.push_back(line);
  return table;
}

/// Characters of a line on a screen: its UTF-8 code points (a note mark, a dash: one each).
std::size_t screen_width(const std::string& s) {
  return static_cast<std::size_t>(
      std::count_if(s.begin(), s.end(), [](char ch) { return (static_cast<unsigned char>(ch) & 0xC0) != 0x80; }));
}

/// The bound of the claims summary's lines [characters]: "one screen", a terminal or editor pane at full
/// width on a laptop screen, 160 columns (docs/paper_suite.md, "Claims summary"; the full suite's table
/// measured 151).
constexpr std::size_t kSummaryWidth = 160;

/// The superscript of a note number 1..9, as the report marks it.
const std::vector<std::string> kMarks{"¹", "²", "³", "⁴", "⁵", "⁶", "⁷", "⁸", "⁹"};

/// The summary's notes: the lines "- <mark k> text" right after the table (k = 1, 2, ...), their texts.
std::vector<std::string> summary_notes(const std::string& report) {
  const std::vector<std::string> table = summary_lines(report);
  std::istringstream in(report.substr(report.find(table.back() + "\n") + table.back().size() + 1));
  std::string line;
  std::getline(in, line);
  BOOST_REQUIRE(line.empty());  // a blank line after the table
  std::vector<std::string> notes;
  while (std::getline(in, line) && line.rfind("- ", 0) == 0) {
    BOOST_REQUIRE_LT(notes.size(), kMarks.size());
    const std::string head = "- " + kMarks[notes.size()] + " ";
    BOOST_REQUIRE_MESSAGE(line.rfind(head, 0) == 0, line);
    notes.push_back(line.substr(head.size()));
  }
  return notes;
}

/// A summary cell taken apart: "met" or "**no**", the note numbers of its marks ("¹,²"), the figure.
struct SummaryCell {
  std::string verdict, figure;
  std::vector<std::size_t> notes;
};
SummaryCell summary_cell(const std::string& c) {
  SummaryCell out;
  out.verdict = c.rfind("met", 0) == 0 ? "met" : c.rfind("**no**", 0) == 0 ? "**no**" : "";
  BOOST_REQUIRE_MESSAGE(!out.verdict.empty(), c);
  const auto space = c.find(' ');
  BOOST_REQUIRE(space != std::string::npos);
  out.figure = c.substr(space + 1);
  std::istringstream marks(c.substr(out.verdict.size(), space - out.verdict.size()));
  for (std::string m; std::getline(marks, m, ',');) {
    const auto k = std::find(kMarks.begin(), kMarks.end(), m);
    BOOST_REQUIRE_MESSAGE(k != kMarks.end(), "mark '" << m << "' in " << c);
    out.notes.push_back(static_cast<std::size_t>(k - kMarks.begin()) + 1);
  }
  return out;
}

/// The summary's columns: header -> scenario, from the line "Columns ...: `<header>` = `<scenario>`: ...".
std::map<std::string, std::string> summary_columns(const std::string& report) {
  const auto at = report.find("\nColumns ");
  BOOST_REQUIRE(at != std::string::npos);
  const std::string line = report.substr(at + 1, report.find('\n', at + 1) - at - 1);
  std::map<std::string, std::string> out;
  for (auto q = line.find(": `"); q != std::string::npos; q = line.find("; `", q + 1)) {
    const auto h0 = q + 3, h1 = line.find('`', h0);
    BOOST_REQUIRE(line.compare(h1, 4, "` = ") == 0);
    const auto s0 = h1 + 5, s1 = line.find('`', s0);
    out[line.substr(h0, h1 - h0)] = line.substr(s0, s1 - s0);
  }
  return out;
}

/// The claims summary is report.md's first table: a row per plant / setting (one plant here, the
/// paper settings in order), a column per claim (the two scenarios of the test, both with a claim,
/// ordered design speed first), and each cell's verdict and figure are the claim result of that run's
/// metrics.json; each mark names a note under the table, whose words are in the scenario section's
/// claim cell of that run (nothing lost), each note written once and used. Returns the notes.
std::vector<std::string> check_claims_summary(const std::string& report, const fs::path& out, const std::string& plant) {
  const std::vector<std::string> table = summary_lines(report);
  BOOST_REQUIRE_EQUAL(table.size(), 2u + suite::paper_settings().size());  // header, separator, a row per setting
  const std::vector<std::string> head = cells(table[0]);
  BOOST_REQUIRE(head == (std::vector<std::string>{"plant", "setting", "F_x 50", "mass +30 %"}));
  const std::map<std::string, std::string> scenario_of = summary_columns(report);
  BOOST_REQUIRE(scenario_of == (std::map<std::string, std::string>{{"F_x 50", "straight_50kph"},
                                                                    {"mass +30 %", "rider_mass_plus30_50kph"}}));
  const std::vector<std::string> notes = summary_notes(report);
  BOOST_CHECK_EQUAL(std::set<std::string>(notes.begin(), notes.end()).size(), notes.size());  // each once
  std::set<std::size_t> used;
  for (std::size_t row = 2; row < table.size(); ++row) {
    const std::vector<std::string> c = cells(table[row]);
    BOOST_REQUIRE_EQUAL(c.size(), head.size());
    BOOST_CHECK_EQUAL(c[0], plant);
    BOOST_CHECK_EQUAL(c[1], suite::to_string(suite::paper_settings()[row - 2]));
    for (std::size_t k = 2; k < c.size(); ++k) {
      const std::string& scenario = scenario_of.at(head[k]);
      const nlohmann::json all = nlohmann::json::parse(read_text(out / scenario / "metrics.json"));
      const nlohmann::json& m = run_of(all, c[0], c[1]);
      const SummaryCell cell = summary_cell(c[k]);
      BOOST_CHECK_EQUAL(cell.verdict == "met", m["claim"]["met"].get<bool>());
      // The figure as before: 3 digits and the unit, or the floor (docs/paper_suite.md, "Numbers": 1e-9
      // of the longitudinal forces' smaller scale, of 100 % for a relative figure).
      const double fig = m["claim"]["figure"].get<double>();
      const std::string unit = m["claim"]["unit"].get<std::string>();
      const double floor = unit == "N" ? 1e-9 * std::min(m["states"]["F_fx"]["scale"].get<double>(),
                                                         m["states"]["F_rx"]["scale"].get<double>())
                                       : 1e-7;
      BOOST_CHECK_EQUAL(cell.figure, std::abs(fig) < floor ? std::string("< 1e-9") : g3(fig) + " " + unit);
      // The long form: the scenario section's claim cell of the run, "**not met** (reasons), ..." naming
      // every note of the marks, "**not met**, ..." without one.
      std::string long_cell;
      for (const auto& r : table_of(section(report, scenario), "| plant | setting | claim |"))
        if (r[0] == c[0] && r[1] == c[1]) long_cell = r[2];
      BOOST_REQUIRE_MESSAGE(!long_cell.empty(), scenario << ": " << c[0] << " / " << c[1]);
      if (cell.verdict == "**no**" && cell.notes.empty()) BOOST_CHECK_MESSAGE(long_cell.rfind("**not met**, ", 0) == 0, long_cell);
      for (std::size_t n : cell.notes) {
        BOOST_REQUIRE_LE(n, notes.size());
        used.insert(n);
        BOOST_CHECK_MESSAGE(long_cell.find(notes[n - 1]) != std::string::npos, long_cell << " lacks note " << n);
      }
    }
  }
  BOOST_CHECK_EQUAL(used.size(), notes.size());  // every note marks a cell
  return notes;
}

/// The per-scenario table of the paper report: rows plant / setting, a claim column whose verdict
/// is metrics.json's, and the static error and RMSE of exactly `claimed` (eq. (3e) order, the
/// union of the runs' states); each run's metrics.json `claim.states` is `per_run` of that run;
/// the section points to the scenario's metrics.json with the keys its runs have. Returns the
/// number of floored cells.
int check_claimed_table(const std::string& report, const fs::path& out, const std::string& scenario,
                        const std::vector<std::string>& claimed, const RunStates& per_run, bool change_columns) {
  const std::string sec = section(report, scenario);
  const nlohmann::json all = nlohmann::json::parse(read_text(out / scenario / "metrics.json"));
  check_metrics_pointer(sec, scenario, all);
  const auto table = table_of(sec, "| plant | setting | claim |");
  BOOST_CHECK(table_states(table.front(), {"static", "RMSE"}) == claimed);
  BOOST_CHECK_EQUAL(table.front().size(), 3 + (change_columns ? 3 : 2) * claimed.size());
  for (std::size_t row = 1; row < table.size(); ++row) {
    const nlohmann::json& claim = run_of(all, table[row][0], table[row][1])["claim"];
    BOOST_CHECK_EQUAL(table[row][2].rfind("met, ", 0) == 0, claim["met"].get<bool>());
    BOOST_CHECK_EQUAL(cell_not_met(table[row][2]), !claim["met"].get<bool>());
    std::vector<std::string> named;
    for (const auto& st : claim["states"]) named.push_back(st.get<std::string>());
    const std::string run = table[row][0] + " / " + table[row][1];
    BOOST_CHECK_MESSAGE(per_run.count(run) && named == per_run.at(run), run << ": claim.states " << claim["states"]);
  }
  return check_state_cells(table, all, {"static", "RMSE"});
}

/// A state the scenario's table does not show: none of its run cells is in the scenario's section
/// (another scenario may show the same number: the matched plant's F_fx does not depend on the
/// rider mass), and its figures are all in metrics.json. Checks every run's non-claimed speed,
/// wheel spin and force whose static error is above the floor (their cell "x (y %)" is specific
/// enough not to appear by chance; km/h: "x (y m/s, z %)"). Returns the number of cells checked.
int check_unclaimed_absent(const std::string& report, const fs::path& out, const std::string& scenario,
                           const std::vector<std::string>& claimed) {
  const std::string sec = section(report, scenario);
  const nlohmann::json all = nlohmann::json::parse(read_text(out / scenario / "metrics.json"));
  int checked = 0;
  for (const auto& m : all)
    for (int i = 0; i < ix::n; ++i) {
      const std::string name = kStateNames[i];
      if (std::find(claimed.begin(), claimed.end(), name) != claimed.end()) continue;
      const nlohmann::json& st = m["states"][name];
      for (const char* key : {"static_error", "rmse", "peak_error", "static_error_rel", "rmse_rel", "peak_error_rel",
                              "scale", "static_estimate", "static_truth"})
        BOOST_CHECK_MESSAGE(st.contains(key) && st[key].is_number(), name << "." << key);
      const bridge::DisplayUnit& u = bridge::display_unit(i);
      const double v = st["static_error"].get<double>();
      if (std::string(u.unit) == "deg" || std::string(u.unit) == "deg/s" || std::abs(v) < 1e-9 * st["scale"].get<double>())
        continue;
      const std::string rel = g3(100.0 * st["static_error_rel"].get<double>()) + " %)";
      const std::string cell = g3(v * u.factor) + (std::string(u.unit) == "km/h" ? " (" + g3(v) + " m/s, " : " (") + rel;
      BOOST_CHECK_MESSAGE(sec.find(cell) == std::string::npos, name << " " << m["setting"] << ": " << cell);
      ++checked;
    }
  return checked;
}

/// The two-scenario suite of the tests below, run once (in its own directory, removed at exit).
struct TwoScenarios {
  fs::path dir = short_suite_dir("two_");
  suite::SuiteOptions o = options(dir);
  std::string plant = o.plants.front(), progress;
  suite::SuiteResult r;
  fs::path out = o.out_dir;
  std::string report;
  TwoScenarios() {
    std::ostringstream p;
    r = suite::run_paper_suite(o, &p);
    progress = p.str();
    report = read_text(out / "report.md");
  }
  ~TwoScenarios() { fs::remove_all(dir); }
};
const TwoScenarios& two_scenarios() {
  static const TwoScenarios run;
  return run;
}

/// One scenario's metrics.json entry of the two-scenario suite: the keys, the 14 states' figures,
/// the normal loads, the setting-specific entries, and the per-run copy and estimate.csv.
void check_metrics_entry(const nlohmann::json& m, const std::string& name, const fs::path& run_dir) {
  for (const char* key : {"scenario", "plant", "observer", "states"}) BOOST_CHECK_MESSAGE(m.contains(key), key);
  BOOST_CHECK_EQUAL(m["scenario"].get<std::string>(), name);
  BOOST_REQUIRE_EQUAL(m["states"].size(), 14u);
  for (const auto& [state, v] : m["states"].items())
    for (const char* key : {"static_error", "rmse", "peak_error", "static_error_rel"})
      BOOST_CHECK_MESSAGE(v.contains(key) && v[key].is_number(), state << "." << key);
  for (const char* load : {"F_fz", "F_rz"})  // the normal loads, in metrics.json only
    for (const char* key : {"static_error", "static_truth", "static_error_rel", "rmse"})
      BOOST_CHECK_MESSAGE(m["normal_loads"][load][key].is_number(), load << "." << key);
  // The augmented Luenberger settings' disturbance estimates, in metrics.json only.
  BOOST_CHECK_EQUAL(m.contains("static_disturbances"), m["setting"] == "paper+aug" || m["setting"] == "imu+aug");
  const std::string setting = m["setting"].get<std::string>();
  // The Kalman filters report their NEES (a fraction and a positive mean); the others none.
  const bool kalman = setting == "ekf" || setting == "ukf" || setting == "ekf+aug" || setting == "ukf+aug";
  BOOST_CHECK_EQUAL(m.contains("nees_inside_95"), kalman);
  if (kalman) {
    BOOST_CHECK_GE(m["nees_inside_95"].get<double>(), 0.0);
    BOOST_CHECK_LE(m["nees_inside_95"].get<double>(), 1.0);
    BOOST_CHECK_GT(m["nees_mean"].get<double>(), 0.0);
  }
  BOOST_CHECK(nlohmann::json::parse(read_text(run_dir / "metrics.json")) == m);  // per-run copy
  const std::string est = read_text(run_dir / "estimate.csv");
  BOOST_CHECK(est.rfind("time [s],psi [rad],", 0) == 0);
  BOOST_CHECK(est.find(",e_F_ry [N]\n") != std::string::npos);
  BOOST_CHECK_EQUAL(std::count(est.begin(), est.end(), '\n'), 1602);  // 8 s at 200 Hz: header + 1601 rows
  // `corrected` against a plant without model mismatch converges. The bounds are loose on
  // purpose (the suite passes numbers through; the convergence itself is bounded by the linear
  // error theory in estimation_run_test, ||z|| 0.063 -> 2e-5 after 8 s): the paper's 5 N on
  // the longitudinal forces, and 1e-3 of V on the forward speed.
  if (setting == "corrected") {
    BOOST_CHECK_LT(std::abs(m["states"]["F_fx"]["static_error"].get<double>()), 5.0);
    BOOST_CHECK_LT(std::abs(m["states"]["F_rx"]["static_error"].get<double>()), 5.0);
    BOOST_CHECK_LT(std::abs(m["states"]["v_x"]["static_error_rel"].get<double>()), 1e-3);
    // Hence the paper's claim on straight_50kph (the same 5 N bound) is met.
    if (name == "straight_50kph") BOOST_CHECK(m["claim"]["met"].get<bool>());
  }
}

}  // namespace

BOOST_AUTO_TEST_CASE(two_scenarios_report_header) {
  const TwoScenarios& t = two_scenarios();
  BOOST_TEST_MESSAGE(t.progress);
  BOOST_REQUIRE_EQUAL(t.r.scenarios.size(), 2u);
  BOOST_CHECK(t.progress.find("straight_50kph on " + t.plant) != std::string::npos);
  const std::string& report = t.report;
  BOOST_CHECK(report.find("has no model mismatch") != std::string::npos);
  BOOST_CHECK(report.find("## straight_50kph") != std::string::npos);
  BOOST_CHECK(report.find("| " + t.plant + " | corrected | met, ") != std::string::npos);
  BOOST_CHECK(report.find("estimates change") != std::string::npos);  // the rider-mass claim, computed
  // The paper+aug observer's prior f_r0 = 0.015 (paper_aug.toml) acts on a plant with the paper's f_r = 0:
  // a model mismatch on every paper+aug cell (note 1, first in reading order), and the rider-mass figure,
  // within the bound, is the prior's (note 2).
  const std::vector<std::string> notes = check_claims_summary(report, t.out, t.plant);
  BOOST_CHECK(notes == (std::vector<std::string>{"prior f_r0 = 0.015 against the plant's f_r = 0, outside 0.01..0.02: a "
                                                 "model mismatch, docs/observer.md sec. 11.7",
                                                 "met only at the prior's value"}));
  // The claims summary (header, verdict, table, notes, columns, the "Met:" line after them) is within
  // the report's first 40 lines: the "Met:" line is line (newlines before it) + 1.
  BOOST_CHECK_LE(std::count(report.begin(), report.begin() + report.find("\nMet: ") + 1, '\n') + 1, 40);
  BOOST_CHECK(report.find("Vehicle: **") < report.find("\n| plant "));  // the vehicle name and file in the header
  BOOST_CHECK(report.find("**`< 1e-9`**: below the numerical floor") != std::string::npos);  // the floor, stated
  // The paper setting sees nothing of the rider mass on a plant without mismatch (its sensors,
  // the accelerations and rates of straight running, read zero either way): its estimate change
  // is rounding, and the summary's cell must show the floor. Beside it a met cell and a not-met cell
  // with their figures and marks as the report has them.
  std::map<std::string, std::vector<std::string>> row_of;
  for (const std::string& line : summary_lines(report)) row_of[cells(line)[1]] = cells(line);
  BOOST_CHECK_EQUAL(row_of.at("paper").at(3), "met < 1e-9");
  const nlohmann::json straight = nlohmann::json::parse(read_text(t.out / "straight_50kph" / "metrics.json"));
  BOOST_CHECK_EQUAL(row_of.at("corrected").at(2),
                    "met " + g3(run_of(straight, t.plant, "corrected")["claim"]["figure"].get<double>()) + " N");
  BOOST_CHECK_EQUAL(row_of.at("paper+aug").at(2),
                    "**no**¹ " + g3(run_of(straight, t.plant, "paper+aug")["claim"]["figure"].get<double>()) + " N");
  BOOST_CHECK_EQUAL(row_of.at("paper+aug").at(3), "**no**¹,² < 1e-9");
}

BOOST_AUTO_TEST_CASE(claims_summary_fits_one_screen) {
  // No line of the summary table is wider than kSummaryWidth: in the two-scenario report, and in the
  // full suite's shape (7 claims x 2 plants x the 9 paper settings) built from its runs: the three
  // F_x columns from straight_50kph's, the two v_x columns and the two rider-mass columns from
  // rider_mass_plus30_50kph's (their widest cells), the second plant named `realistic` (the widest
  // plant name). The same words make the cells; only the columns are more.
  const TwoScenarios& t = two_scenarios();
  for (const std::string& line : summary_lines(t.report))
    BOOST_CHECK_MESSAGE(screen_width(line) <= kSummaryWidth, screen_width(line) << " characters: " << line);
  suite::SuiteResult full;
  full.plants = {t.plant, "realistic"};
  const auto add = [&](const suite::ScenarioOutcome& from, rider::PaperClaim claim, double kph, double mass_change) {
    suite::ScenarioOutcome so = from;
    so.scenario.name = from.scenario.name + "_" + std::to_string(full.scenarios.size());
    so.scenario.speed = kph / 3.6;
    so.scenario.estimation.claim = claim;
    so.scenario.estimation.design_speed = 80.0 / 3.6;
    so.scenario.estimation.rider_mass_change = mass_change;
    for (std::size_t k = 0, n = so.runs.size(); k < n; ++k) so.runs.push_back(so.runs[k]), so.runs.back().plant = "realistic";
    full.scenarios.push_back(so);
  };
  const suite::ScenarioOutcome& straight = t.r.scenarios[0].scenario.name == "straight_50kph" ? t.r.scenarios[0] : t.r.scenarios[1];
  const suite::ScenarioOutcome& mass = t.r.scenarios[0].scenario.name == "straight_50kph" ? t.r.scenarios[1] : t.r.scenarios[0];
  for (double kph : {50.0, 80.0, 100.0}) add(straight, rider::PaperClaim::design_speed, kph, 0.0);
  for (double kph : {50.0, 100.0}) add(mass, rider::PaperClaim::off_design, kph, 0.0);
  for (double change : {-0.3, 0.3}) add(mass, rider::PaperClaim::rider_mass, 50.0, change);
  std::ostringstream md;
  suite::claims_summary(md, full, t.o);
  const std::vector<std::string> lines = summary_lines(md.str());
  BOOST_REQUIRE_EQUAL(lines.size(), 2u + 2u * suite::paper_settings().size());
  BOOST_CHECK(cells(lines[0]) == (std::vector<std::string>{"plant", "setting", "F_x 50", "F_x 80", "F_x 100", "v_x gain80@50",
                                                            "v_x gain80@100", "mass -30 %", "mass +30 %"}));
  std::size_t widest = 0;
  for (const std::string& line : lines) {
    widest = std::max(widest, screen_width(line));
    BOOST_CHECK_MESSAGE(screen_width(line) <= kSummaryWidth, screen_width(line) << " characters: " << line);
  }
  BOOST_TEST_MESSAGE("full-shape summary table: widest line " << widest << " characters\n" << md.str());
}

BOOST_AUTO_TEST_CASE(two_scenarios_claimed_tables) {
  // Per scenario one table of the claimed states only: the design-speed claim is about F_fx and
  // F_rx in every run; the rider-mass claim about the states its sentence names, per run
  // (computed here from metrics.json), with the claim's own figure per state beside them.
  const TwoScenarios& t = two_scenarios();
  const std::vector<std::string> forces{"F_fx", "F_rx"};
  const nlohmann::json mass_runs = nlohmann::json::parse(read_text(t.out / "rider_mass_plus30_50kph" / "metrics.json"));
  const nlohmann::json refs = nlohmann::json::parse(read_text(t.out / "straight_50kph" / "metrics.json"));
  RunStates design;
  for (const auto& m : refs) design[t.plant + " / " + m["setting"].get<std::string>()] = forces;
  const RunStates per_run = rider_mass_states(mass_runs, refs);
  const std::vector<std::string> mass = union_of(per_run);
  for (const std::string& st : mass) BOOST_TEST_MESSAGE("rider-mass claim state: " << st);
  BOOST_CHECK(!mass.empty());  // the plant's steady state moves with the mass: its truth change is a result
  int floored = check_claimed_table(t.report, t.out, "straight_50kph", forces, design, false);
  floored += check_claimed_table(t.report, t.out, "rider_mass_plus30_50kph", mass, per_run, true);
  BOOST_TEST_MESSAGE("floored cells in the claimed tables: " << floored);
  BOOST_CHECK_EQUAL(check_change_columns(t.report, "rider_mass_plus30_50kph", mass_runs, refs),
                    static_cast<int>(mass.size() * per_run.size()));
  // The other states: not in the report, in metrics.json.
  BOOST_CHECK_GT(check_unclaimed_absent(t.report, t.out, "straight_50kph", forces), 0);
  BOOST_CHECK_GT(check_unclaimed_absent(t.report, t.out, "rider_mass_plus30_50kph", mass), 0);
  for (const char* name : kStateNames)  // no table with a row per state (the full tables of before)
    BOOST_CHECK_MESSAGE(t.report.find(std::string("\n| ") + name + " |") == std::string::npos, name);
}

BOOST_AUTO_TEST_CASE(two_scenarios_output_files) {
  const TwoScenarios& t = two_scenarios();
  for (const char* name : {"straight_50kph", "rider_mass_plus30_50kph"}) {
    const fs::path sd = t.out / name;
    const nlohmann::json all = nlohmann::json::parse(read_text(sd / "metrics.json"));
    BOOST_REQUIRE(all.is_array());
    BOOST_CHECK_EQUAL(all.size(), suite::paper_settings().size());  // one plant x the paper settings
    for (const auto& m : all) check_metrics_entry(m, name, sd / t.plant / m["setting"].get<std::string>());
    BOOST_CHECK(fs::exists(sd / t.plant / "truth.csv"));
    BOOST_CHECK(fs::exists(sd / t.plant / "truth.csv.status"));
    check_figure(sd / t.plant / "states.png");
  }
  // No temporary file is left anywhere in the output tree.
  for (const auto& e : fs::recursive_directory_iterator(t.out))
    BOOST_CHECK_MESSAGE(e.path().string().find(".tmp.") == std::string::npos, "left over: " << e.path());
}

BOOST_AUTO_TEST_CASE(two_scenarios_deterministic) {
  // A second run writes the same numbers (IMU noise seeded per run label).
  const TwoScenarios& t = two_scenarios();
  suite::SuiteOptions o2 = t.o;
  o2.out_dir = (t.dir / "out2").string();
  o2.figures = false;
  o2.jobs = 1;
  suite::run_paper_suite(o2, nullptr);
  BOOST_CHECK(read_text(t.out / "straight_50kph" / "metrics.json") ==
              read_text(fs::path(o2.out_dir) / "straight_50kph" / "metrics.json"));
}

BOOST_AUTO_TEST_CASE(rider_mass_claim_names_the_truth_state_below_the_floor) {
  // Two runs built by hand (report_claims.cpp on its own): the estimate changes by 1e-12 of the
  // scale (below the 1e-9 floor) at theta_r_dot, the truth by 1e-3 at theta_r_dot too. The claim
  // names no estimate state (rounding's choice) but must name the truth's: claim.states =
  // {theta_r_dot}, and the figure is the estimate change, 1e-10 %.
  suite::SuiteResult res;
  for (const char* name : {"ref", "heavy"}) {
    suite::ScenarioOutcome so;
    so.scenario.name = name;
    suite::RunSummary r;
    r.plant = "matched";
    r.setting = suite::Setting::corrected;
    so.runs.push_back(r);
    res.scenarios.push_back(so);
  }
  rider::EstimationSpec& e = res.scenarios[1].scenario.estimation;
  e.claim = rider::PaperClaim::rider_mass;
  e.claim_value = 1e-3;
  e.reference = "ref";
  suite::RunSummary& heavy = res.scenarios[1].runs[0];
  heavy.static_estimate(ix::thr_dot) = 1e-12;  // scales 1
  heavy.static_truth(ix::thr_dot) = 1e-3;
  suite::evaluate_claims(res);
  BOOST_REQUIRE(heavy.claim.evaluated);
  BOOST_CHECK(heavy.claim.states == std::vector<int>{ix::thr_dot});
  BOOST_CHECK_CLOSE_FRACTION(heavy.claim.figure, 1e-10, 1e-12);
  BOOST_CHECK(heavy.claim.met);
  BOOST_TEST_MESSAGE(heavy.claim.detail);
  BOOST_CHECK(heavy.claim.detail.find("plant truth changes 0.1 % (theta_r_dot)") != std::string::npos);
  // Both above the floor at the same state: named once.
  heavy.static_estimate(ix::thr_dot) = 1e-4;
  suite::evaluate_claims(res);
  BOOST_CHECK(heavy.claim.states == std::vector<int>{ix::thr_dot});
  // Above the floor at different states: both, ascending.
  heavy.static_truth(ix::thr_dot) = 0.0;
  heavy.static_truth(ix::v_x) = 1e-3;
  suite::evaluate_claims(res);
  BOOST_CHECK(heavy.claim.states == (std::vector<int>{ix::v_x, ix::thr_dot}));
}

BOOST_AUTO_TEST_CASE(observer_benchmark_report) {
  // `moto observers`: the same machinery with the observer settings and its own report: the
  // summary table first, one row per plant and observer, NEES cells for the Kalman filters only,
  // and one figure per scenario and plant.
  const fs::path dir = short_suite_dir();
  suite::SuiteOptions o = options(dir);
  o.only = {"straight_50kph"};
  o.settings = suite::observer_settings();
  o.report = suite::Report::observers;
  const suite::SuiteResult r = suite::run_paper_suite(o, nullptr);
  BOOST_REQUIRE_EQUAL(r.scenarios.size(), 1u);
  BOOST_REQUIRE_EQUAL(r.scenarios[0].runs.size(), suite::observer_settings().size());
  const std::string report = read_text(fs::path(o.out_dir) / "report.md");
  const auto summary = report.find("## Summary"), first = report.find("## straight_50kph");
  BOOST_REQUIRE(summary != std::string::npos && first != std::string::npos);
  BOOST_CHECK_LT(summary, report.find("## How to read"));
  BOOST_CHECK_LT(report.find("## How to read"), first);
  const std::string plant = o.plants.front();
  for (const char* name : {"fixed", "imu", "extended", "ekf", "ukf"})
    BOOST_CHECK_MESSAGE(report.find("| " + plant + " | " + name + " |") != std::string::npos, name);
  // ekf+aug, ukf+aug are described by obs::describe of the bias file their model loaded (the default,
  // kalman_imu_bias_calibrated.toml): the same words as describing that file, loaded here on its own,
  // on the IMU set, its states and its standstill calibration; the report and each run's observer
  // string carry them.
  const moto::obs::AugmentationText bias_text = moto::obs::describe(
      moto::io::load_augmentation(moto::test::source_path("data/augmentation/kalman_imu_bias_calibrated.toml")),
      moto::io::load_sensor_set(moto::test::source_path("data/sensors/imu.toml")));
  const std::string bias_states = bias_text.states + bias_text.calibration;
  BOOST_TEST(r.kalman_aug_states == bias_states);
  for (const char* ch : {"w_x", "w_y", "w_z", "f_y", "f_z", "f_x", "10 s standstill calibration"})
    BOOST_TEST(bias_states.find(ch) != std::string::npos, ch);
  BOOST_TEST(report.find("`ekf+aug`, `ukf+aug`: those filters with random-walk states for " + bias_states + " (") !=
             std::string::npos);
  for (const auto& run : r.scenarios[0].runs)
    if (run.setting == suite::Setting::ekf_aug || run.setting == suite::Setting::ukf_aug)
      BOOST_TEST(run.observer.find("random-walk states for " + bias_states + " (") != std::string::npos, run.observer);
  for (const auto& run : r.scenarios[0].runs) {
    BOOST_CHECK_EQUAL(run.has_nees, run.setting == suite::Setting::ekf || run.setting == suite::Setting::ukf ||
                                        run.setting == suite::Setting::ekf_aug || run.setting == suite::Setting::ukf_aug);
    BOOST_CHECK_GT(run.cpu_per_update, 0.0);
  }
  // Per scenario one table: a row per run, NEES, CPU, and static error, RMSE and peak of exactly
  // the plotted states v_x, phi, F_fy, F_ry; no other state in the report, all in metrics.json.
  const std::string sec = section(report, "straight_50kph");
  const nlohmann::json all = nlohmann::json::parse(read_text(fs::path(o.out_dir) / "straight_50kph" / "metrics.json"));
  check_metrics_pointer(sec, "straight_50kph", all);
  const auto table = table_of(sec, "| plant | observer |");
  BOOST_CHECK(table_states(table.front(), {"static", "RMSE", "peak"}) ==
              std::vector<std::string>({"v_x", "phi", "F_fy", "F_ry"}));
  BOOST_CHECK_EQUAL(table.front().size(), 2u + 3u + 4u * 3u);
  check_state_cells(table, all, {"static"});
  BOOST_CHECK_GT(check_unclaimed_absent(report, o.out_dir, "straight_50kph", {"v_x", "phi", "F_fy", "F_ry"}), 0);
  // One figure per scenario (every plant of the run in it), linked from the report.
  check_figure(fs::path(o.out_dir) / "straight_50kph" / "observers.png");
  BOOST_CHECK(!fs::exists(fs::path(o.out_dir) / "straight_50kph" / plant / "states.png"));
  BOOST_CHECK(report.find("](straight_50kph/observers.png)") != std::string::npos);
  fs::remove_all(dir);
}

BOOST_AUTO_TEST_CASE(reported_path_is_relative_only_below_the_working_directory) {
  // Below the working directory: relative to it, also when a component's name starts with ".."
  // (a name, not the parent); outside it (a parent, a sibling): the resolved path as is.
  const fs::path cwd = fs::current_path();
  BOOST_TEST(suite::reported_path((cwd / "data" / "v.toml").string()) == (fs::path("data") / "v.toml").string());
  BOOST_TEST(suite::reported_path((cwd / "..data" / "v.toml").string()) == (fs::path("..data") / "v.toml").string());
  const std::string sibling = (cwd.parent_path() / "other" / "v.toml").string();
  BOOST_TEST(suite::reported_path(sibling) == sibling);
  const std::string parent = (cwd.parent_path() / "v.toml").string();
  BOOST_TEST(suite::reported_path(parent) == parent);
  // A path that climbs out through ".." after a component below: outside, so as given, not "a/../../x".
  const std::string climbs = (cwd / "a" / ".." / ".." / "x.toml").string();
  BOOST_TEST(suite::reported_path(climbs) == climbs);
}

BOOST_AUTO_TEST_CASE(kalman_aug_text_names_the_kalman_model_options) {
  // ekf+aug, ukf+aug run the Kalman model of ekf, ukf (same weights file, same [model] options)
  // with bias states added: their description is ekf's / ukf's, then the bias states. The danger
  // benchmark's weights file turns on the model options (load transfer, IMU on the suspension
  // pitch, toroidal tyres), so the shared text names them; the plain text would not.
  const fs::path dir = short_suite_dir();
  suite::SuiteOptions o = options(dir);
  o.only = {"straight_50kph"};
  o.plants = {"jourdain"};
  o.kalman_weights = test::source_path("data/danger/kalman.toml");
  o.settings = {suite::Setting::ekf, suite::Setting::ukf, suite::Setting::ekf_aug, suite::Setting::ukf_aug};
  o.report = suite::Report::observers;
  o.figures = false;
  const suite::SuiteResult r = suite::run_paper_suite(o, nullptr);
  BOOST_REQUIRE_EQUAL(r.scenarios.size(), 1u);
  const auto& runs = r.scenarios[0].runs;
  BOOST_REQUIRE_EQUAL(runs.size(), 4u);
  for (int k = 0; k < 2; ++k) {
    const std::string& base = runs[k].observer;
    const std::string& aug = runs[k + 2].observer;
    for (const char* option : {"quasi-static load transfer", "IMU on the quasi-static suspension pitch",
                               "toroidal tyres of crown radius"})
      BOOST_TEST(base.find(option) != std::string::npos, option << " in " << base);
    BOOST_TEST(aug.rfind(base, 0) == 0, aug << " does not start with " << base);
    BOOST_TEST(aug.find(", plus random-walk states for ", base.size()) == base.size(), aug);
  }
  fs::remove_all(dir);
}

BOOST_AUTO_TEST_CASE(kalman_bias_augmentation_option_reaches_the_filters) {
  // The opt-in bias file of ekf+aug, ukf+aug (SuiteOptions::kalman_bias_augmentation, moto paper
  // --kalman-bias-augmentation; docs/observer.md sec. 10.8): the runs' observer strings and
  // kalman_aug_states name its six biases and the standstill calibration, their inputs record names the
  // file; the calibration acts: the same file without [calibration] gives another static lean estimate in
  // both filters (deterministic runs: a calibration that did not start the gyro states would leave them
  // equal bit for bit). The bias model refuses what the filters do not run: a file with [adaptation].
  const fs::path dir = short_suite_dir("kba");
  const std::string six = test::source_path("data/augmentation/kalman_imu_bias_calibrated.toml");
  suite::SuiteOptions o = options(dir);
  o.only = {"straight_50kph"};
  o.plants = {"jourdain"};
  o.settings = {suite::Setting::ekf_aug, suite::Setting::ukf_aug};
  o.report = suite::Report::observers;
  o.figures = false;
  o.kalman_bias_augmentation = six;
  const suite::SuiteResult with = suite::run_paper_suite(o, nullptr);
  BOOST_REQUIRE_EQUAL(with.scenarios.size(), 1u);
  for (const char* ch : {"w_x", "w_y", "w_z", "f_x", "f_y", "f_z", "10 s standstill calibration"})
    BOOST_TEST(with.kalman_aug_states.find(ch) != std::string::npos, ch << " in " << with.kalman_aug_states);
  for (const auto& run : with.scenarios[0].runs) {
    BOOST_TEST(run.observer.find("standstill calibration before the ride") != std::string::npos, run.observer);
    const auto in = std::find_if(run.inputs.begin(), run.inputs.end(),
                                 [](const suite::InputFile& f) { return f.key == "kalman_bias_augmentation"; });
    BOOST_REQUIRE(in != run.inputs.end());
    BOOST_TEST(in->file == six);
  }
  o.kalman_bias_augmentation = io::write_augmentation_without(six, {"calibration"}, (dir / "six_uncalibrated.toml").string());
  o.out_dir = (dir / "out_uncalibrated").string();
  const suite::SuiteResult without = suite::run_paper_suite(o, nullptr);
  BOOST_REQUIRE_EQUAL(without.scenarios.size(), 1u);
  BOOST_TEST(without.kalman_aug_states.find("standstill") == std::string::npos);
  for (std::size_t k = 0; k < 2; ++k) {
    const double a = with.scenarios[0].runs[k].static_estimate(ix::phi), b = without.scenarios[0].runs[k].static_estimate(ix::phi);
    BOOST_TEST_MESSAGE(suite::to_string(with.scenarios[0].runs[k].setting) << ": static lean estimate " << a << " (calibrated), " << b
                                                                           << " (not) rad");
    BOOST_TEST(a != b);
  }
  write_text(dir / "adaptive.toml", read_text(six) + "\n[adaptation]\nfloor = 0.1\nwindow = 1.0\nfall_time = 1.0\n");
  BOOST_CHECK_EXCEPTION(suite::load_kalman_bias_augmentation((dir / "adaptive.toml").string()), InputError,
                        [&](const InputError& e) {
                          BOOST_TEST_MESSAGE(e.what());
                          return e.file() == (dir / "adaptive.toml").string() && e.key() == "adaptation";
                        });
  fs::remove_all(dir);
}

BOOST_AUTO_TEST_CASE(realistic_truth_log_has_the_extra_columns) {
  // The realistic plant's truth log in the suite: the 29 standard columns plus pitch, heave and
  // suspension travel. A build without Simbody must refuse the plant instead.
  const fs::path dir = short_suite_dir();
  suite::SuiteOptions o = options(dir);
  o.plants = {"realistic"};
  o.only = {"straight_50kph"};
  o.figures = false;
  const auto avail = runs::available_plant_kinds();
  if (std::find(avail.begin(), avail.end(), runs::PlantKind::realistic) == avail.end()) {
    BOOST_CHECK_THROW(suite::run_paper_suite(o, nullptr), std::invalid_argument);
    BOOST_TEST_MESSAGE("no Simbody in this build: the realistic plant is refused");
  } else {
    suite::run_paper_suite(o, nullptr);
    std::ifstream in(fs::path(o.out_dir) / "straight_50kph" / "realistic" / "truth.csv");
    std::string header;
    std::getline(in, header);
    BOOST_CHECK_EQUAL(std::count(header.begin(), header.end(), ',') + 1, 36);  // + road_mu_f, road_mu_r
    BOOST_CHECK(header.find("pitch [rad]") != std::string::npos);
    BOOST_CHECK(fs::exists(fs::path(o.out_dir) / "straight_50kph" / "realistic" / "truth.csv.status"));
    // A realistic run records the vehicle's [realistic] companion beside the scenario and the
    // vehicle: each named file is the one loaded (the companion as the vehicle loader resolves it)
    // and its hash is FNV-1a 64 of that file's bytes; report.md lists the same three.
    const std::string vehicle = test::source_path("data/vehicles/gsxr1000.toml");
    const std::string scenario = (dir / "scenarios" / "straight_50kph.toml").string();
    const std::string companion = moto::io::load_vehicle(vehicle).realistic_file;
    const fs::path out = o.out_dir;
    const nlohmann::json all = nlohmann::json::parse(read_text(out / "straight_50kph" / "metrics.json"));
    const std::string report = read_text(out / "report.md");
    BOOST_REQUIRE(!all.empty());
    for (const auto& m : all) {
      const auto& in = m.at("inputs");
      for (const auto& [key, file] : {std::pair<const char*, std::string>{"scenario", scenario}, {"vehicle", vehicle},
                                      {"vehicle_realistic", companion}}) {
        BOOST_REQUIRE_MESSAGE(in.contains(key), key);
        const std::string recorded = in.at(key).at("file").get<std::string>();
        const std::string hash = in.at(key).at("fnv1a64").get<std::string>();
        BOOST_TEST(fs::equivalent(recorded, file), key << ": " << recorded);
        BOOST_TEST(hash == moto::io::content_hash(moto::io::read_input_file(file)), key);
        BOOST_TEST(report.find(std::string(key) + " `" + recorded + "` (" + hash + ")") != std::string::npos, key);
      }
    }
  }
  fs::remove_all(dir);
}

BOOST_AUTO_TEST_CASE(refusals) {
  const fs::path dir = short_suite_dir();
  suite::SuiteOptions o = options(dir);
  o.figures = false;
  auto refused = [&](const suite::SuiteOptions& opt, const std::string& needle) {
    try {
      suite::run_paper_suite(opt, nullptr);
      BOOST_ERROR("accepted; expected a refusal mentioning " << needle);
    } catch (const std::exception& e) {
      BOOST_TEST_MESSAGE("refused: " << e.what());
      BOOST_CHECK_MESSAGE(std::string(e.what()).find(needle) != std::string::npos, e.what());
    }
    BOOST_CHECK(!fs::exists(fs::path(opt.out_dir) / "report.md"));
  };
  suite::SuiteOptions a = o;
  a.scenario_dir = (dir / "nowhere").string();
  refused(a, "not found");
  suite::SuiteOptions b = o;
  b.plants = {"bikesim"};
  refused(b, "allowed:");
  suite::SuiteOptions c = o;
  c.only = {"no_such_scenario"};
  refused(c, "no_such_scenario");
  // A scenario sampled off the sensors' rate.
  {
    const fs::path f = dir / "scenarios" / "straight_50kph.toml";
    const std::string good = read_text(f);
    write_text(f, replace(good, "sample_rate = 200.0", "sample_rate = 100.0"));
    refused(o, "straight_50kph.toml: scenario.sample_rate: 100");
    write_text(f, good);
  }
  // A scenario without [estimation] in the suite directory: named with its file and key.
  write_text(dir / "scenarios" / "plain.toml",
             replace(read_text(test::source_path("scenarios/straight_80kph.toml")), "\"data/vehicles/gsxr1000.toml\"",
                     "\"" + test::source_path("data/vehicles/gsxr1000.toml") + "\""));
  refused(o, "plain.toml: estimation: missing");
  fs::remove_all(dir);
}
