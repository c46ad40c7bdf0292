// Tuning runs of imu+aug's adaptive process noise and its input-activity trigger (docs/observer.md
// sec. 11.2, 11.3). Its runs are not part of ctest; its refusals are (tool_adaptation_tuning_*,
// tests/bridge/CMakeLists.txt).
//
// Runs the suite's imu+aug setting (the shipped weights and data/augmentation/imu_aug.toml's
// disturbances) on scenarios/tuning (straights at 60, 90 and 100 km/h, lane changes at 70 and
// 100 km/h, a slalom at 90 km/h, the rider mass +-30 % at 60 km/h; none of them a claim run of
// scenarios/paper) on both plants (matched, realistic), once with the fixed Qd (no [adaptation]) and
// once per point, each from a copy of imu_aug.toml's [augmentation] and [[disturbance]] tables with
// the point's [adaptation].
//
// Variants of the measurement stream (fixed before any run): A, the suite's seed 20241010 and
// data/sensors/imu.toml's biases; B and C, seeds 20261216 and 20261217 with new bias draws: each of
// the six IMU biases uniform in [-0.03, 0.03] m/s^2 (f_x, f_y, f_z) or [-0.003, 0.003] rad/s (w_x,
// w_y, w_z), 1.5x the largest bias of imu.toml of its kind, from std::mt19937_64 seeded with the
// variant's seed (the top 53 bits of each output as a uniform in [0, 1): portable, no
// std::uniform_real_distribution).
//
// Selection on variant A (criterion written before the runs, docs/observer.md sec. 11.3): grid of
// input_threshold x input_hold with the NIS part at imu_aug_adaptive.toml's values (floor 1e-6, window
// 0.5 s, fall_time 0.25 s), and that file without the trigger as one more point. Admissible if R2 and
// R3 (below) hold on variant A, both plants; among the admissible the smallest R4 sum; scores within 5 %
// of the best tie, broken towards the largest threshold, then the shortest hold.
//
// SHIP RULE (written before any tuning run of the trigger; docs/observer.md sec. 11.3). The chosen
// point becomes the suite's default only if on both variants B and C, both plants, against the fixed
// Qd on the same runs:
//   R1 every straight's |phi|, |F_fy|, |F_ry| static error <= the fixed Qd's + 0.01 deg / 0.25 N / 0.25 N
//      (the Cramer-Rao spread at 50 km/h, the smallest any estimator has on one 15 s run);
//   R2 each manoeuvre's lean, F_fy and F_ry RMSE <= 1.2 x the fixed Qd's;
//   R3 each rider-mass figure <= max(1.2 x the fixed Qd's, the fixed Qd's + 0.02 percentage points);
//   R4 the worst must ratio max(|phi| / 0.05 deg, |F_fy| / 2 N, |F_ry| / 2 N) summed over the straights
//      and both plants <= 0.75 x the fixed Qd's sum.
// Otherwise the trigger ships opt-in only (imu_aug_adaptive.toml).
//
// STATES STUDY (docs/observer.md sec. 11.4; exploratory, no ship decision; written before any of its
// runs): `moto_adaptation_tuning OUT_DIR --states FILE [VARIANTS]` runs, instead of the above, four
// points on the variants named in VARIANTS (letters of ABCDE, default all five; D and E are seeds
// 20261218 and 20261219 with their own bias draws, as B and C): F0 the fixed Qd of imu_aug.toml (the
// reference of R1..R4), N2 FILE's disturbances with imu_aug_adaptive.toml's NIS rule (the candidate),
// F2 FILE's disturbances with the fixed Qd, N0 imu_aug.toml's with the NIS rule (sec. 11.2's file).
// FILE is an augmentation file with the pitch-rate gyro bias and the vertical accelerometer bias
// added (data/augmentation/exploratory/imu_aug_adaptive_wy_fz.toml); its [adaptation] is ignored.
// Question: does N2 meet R1 on every straight and R2 on every manoeuvre of every variant, both
// plants, against F0 ("robust")? R3 and R4 are printed, not part of the answer.
//
// LOCK-IN STUDY AND SHIP RULE (docs/observer.md sec. 11.5; written and committed before any of its runs).
// Candidates: FILE's disturbances (the w_y and f_z states of sec. 11.4 included,
// data/augmentation/exploratory/imu_aug_adaptive_wy_fz.toml) with the NIS rule of sec. 11.2 (window
// 0.5 s) and a SLOW FALL: the fall of s from 1 to its floor takes T_f ln(1 / s_min) = T_settle,
// T_settle = 3 / 0.2255 s = 13.3 s, the e^-3 settling time of the slowest closed-loop mode the
// resistances and b_x take part in at s = 1 (sec. 11, "Longitudinal offset"; the w_y, f_z poles
// -0.5 1/s settle in 6 s, the lateral biases not at all within a run), so T_f = T_settle / ln(1 / s_min):
// meant: s may not leave the design's Q faster than the bias states it carries settle (it fixes only the
// time to the floor: s leaves 1 at the rate ln(1 / s_min) / T_settle, above the mode's; sec. 11.5). Grid (fixed now):
// s_min = 1e-6, 1e-4, 1e-3, 1e-2 (T_f 0.96, 1.44, 1.93, 2.89 s).
//   --select FILE   runs the fixed Qd F0 (imu_aug.toml) and the four candidates on the SEEN variants A..E,
//                   both plants. Admissible: R1..R4 (above) against F0 on every one of A..E. Selected: the
//                   admissible point with the smallest R4 sum over A..E; sums within 5 % of the smallest tie,
//                   broken towards the higher floor (closer to the fixed Qd). If none is admissible, the
//                   point with the fewest failing (variant, rule) pairs (ties: the smallest R4 sum) is
//                   named for the record, and it cannot ship.
//   --judge FILE S_MIN  runs F0 and the candidate of floor S_MIN on the NEW variants F, G, H (seeds
//                   20261220, 20261221, 20261222, bias draws from the generator of B..E), once. SHIP RULE:
//                   the candidate becomes imu_aug.toml only if it was admissible on A..E and R1..R4 hold
//                   against F0 on each of F, G and H, both plants.
//
// FAST-THEN-SLOW FALL AND SHIP RULE (docs/observer.md sec. 11.6; written and committed before any of its runs).
// Candidates: FILE's disturbances with the NIS rule (window 0.5 s), fall_time T_f = 0.25 s (N2's) until the
// run's first NIS alarm and alarm_fall_time T_a = T_settle / ln(1 / s_min) after it. Grid (fixed now):
// s_min = 1e-6, 1e-3, 1e-2 (T_a 0.963, 1.93, 2.89 s). Rule: R1, R2, R4 as above; R3 RESTATED (chosen after
// seeing A..E, disclosed): R3' each rider-mass figure <= F0's + sigma_0 = 0.14 percentage points (the pooled
// standard deviation of F0's own figure over A..E, 0.1411, 16 degrees of freedom).
//   --select2 FILE  F0 and the three candidates on A..E; admissible and selected as for --select (R3' for R3).
//   --judge2 FILE S_MIN  F0 and the candidate of floor S_MIN on F, G, H, once; it ships only if admissible on
//                   A..E and R1, R2, R3', R4 hold on each of F, G and H, both plants.
// CLOSED JUDGES: neither --select nor --select2 found an admissible point on A..E (sec. 11.5, 11.6), so by
// both rules F, G, H are not run; --judge and --judge2 refuse (one line, exit 2) before reading anything,
// so that no command, and no regressed test, can spend the held-out variants on a rule that cannot ship
// (kJudgeOpen). A later rule that selects an admissible point opens its own judge. Every FILE (--states,
// --select, --select2 and an opened judge) is loaded as an augmentation file and must carry the gyro_bias_y
// and accel_bias_z states before anything is printed or run (wy_fz_file; one line, exit 2), so that an opened
// judge cannot print F's bias draw or run F0 on a FILE it would then refuse.
//
// Usage (from the repository root): moto_adaptation_tuning OUT_DIR [--states FILE [VARIANTS] | --select FILE |
// --judge FILE S_MIN | --select2 FILE | --judge2 FILE S_MIN]
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "moto/estimator/observer/augmentation.hpp"
#include "moto/estimator/state.hpp"
#include "moto/estimator/units.hpp"
#include "moto/io/augmentation_loader.hpp"
#include "moto/suite/paper_suite.hpp"
#include "bias_variants.hpp"

using namespace moto;
namespace fs = std::filesystem;

namespace {

const std::string kSource = MOTO_SOURCE_DIR;
constexpr double kLeanMust = 0.05, kForceMust = 2.0;             // [deg], [N] (docs/paper_suite.md)
constexpr double kTiePhi = 0.01, kTieForce = 0.25;               // R1 margins [deg], [N]
constexpr double kManoeuvreRatio = 1.2;                          // R2, R3 [-]
constexpr double kRiderMassTie = 0.02;                           // R3 [percentage points]
constexpr double kGainRatio = 0.75;                              // R4 [-]
constexpr double kScoreTie = 0.05;                               // selection tie [-], relative
// [s] T_settle of the lock-in study (header): e^-3 of the slowest mode b_x takes part in, -0.2255 1/s at
// 30 km/h (docs/observer.md sec. 11, "Longitudinal offset"; bounded by augmentation_test
// imu_aug_weights_settle_the_longitudinal_offset_within_the_run). It fixes the time to the floor, not
// the rate at which s leaves 1 (sec. 11.5).
constexpr double kSettle = 3.0 / 0.2255;
constexpr double kRiderMassSigma = 0.14;  // R3' margin [percentage points] (header, sec. 11.6; pooled sd 0.1411)
constexpr double kFastFall = 0.25;        // [s] T_f before the first alarm (sec. 11.6: N2's, sec. 11.2)
// Whether --judge (sec. 11.5) / --judge2 (sec. 11.6) may run F, G, H: only after its selection found an
// admissible point (header, "CLOSED JUDGES"). Both selections found none.
constexpr bool kJudgeOpen[2] = {false, false};

struct Point {
  double floor = 0.0, window = 0.0, fall_time = 0.0;  ///< [-], [s], [s]; floor 0: the fixed Qd
  double threshold = 0.0, hold = 0.0;                 ///< [N m], [s]; threshold 0: no input trigger
  double alarm_fall = 0.0;                            ///< [s] alarm_fall_time (sec. 11.6); 0: absent
};

using tools::Variant;
using tools::all_variants;

/// One run's figures per (plant, scenario), in the order the suite returns them.
struct Row {
  std::string plant, scenario;
  double phi = 0, F_fy = 0, F_ry = 0;           ///< static errors [deg], [N], [N]
  double phi_rms = 0, F_fy_rms = 0, F_ry_rms = 0;  ///< RMSE [deg], [N], [N]
  double claim = -1;                            ///< rider-mass figure [%] (-1: none)
  int alarms = -1;
};

bool is_straight(const std::string& n) { return n.rfind("straight_", 0) == 0; }
bool is_rider_mass(const std::string& n) { return n.rfind("rider_mass_", 0) == 0; }

/// imu.toml with the six biases replaced by the variant's draw (bias_variants.hpp), written to dir.
std::string sensor_file(const fs::path& dir, const Variant& v, std::vector<double>& biases) {
  return tools::sensor_file(kSource + "/data/sensors/imu.toml", dir, v, biases);
}

/// base (default imu_aug.toml) with its [adaptation] replaced by the point's (none for floor 0) and without its [calibration],
/// written to dir. The point's values are written to 6 significant digits (the stream's default, now
/// explicit): the runs of sec. 11.5 and 11.6 used T_f, T_a so rounded (e.g. T_a 0.962959, 1.92592,
/// 2.88888 s, 1e-6 relative from T_settle / ln(1 / s_min)), and a rerun must reproduce them.
std::string augmentation_file(const fs::path& dir, const Point& p, int index,
                              const std::string& base = kSource + "/data/augmentation/imu_aug.toml") {
  const fs::path path = dir / ("imu_aug_" + std::to_string(index) + ".toml");
  // [calibration] too (docs/observer.md sec. 11.9, shipped after these studies): F0 stays the file they ran.
  io::write_augmentation_without(base, {"adaptation", "calibration"}, path.string());
  std::ofstream out(path, std::ios::app);
  if (p.floor > 0.0) {
    out.precision(6);
    out << "[adaptation]\nfloor = " << p.floor << "\nwindow = " << p.window << "\nfall_time = " << p.fall_time << "\n";
    if (p.threshold > 0.0) out << "input_threshold = " << p.threshold << "\ninput_hold = " << p.hold << "\n";
    if (p.alarm_fall > 0.0) out << "alarm_fall_time = " << p.alarm_fall << "\n";
  }
  return path.string();
}

std::vector<Row> run(const fs::path& out, const Point& p, int index, const Variant& v, const std::string& sensors,
                     const std::string& base = kSource + "/data/augmentation/imu_aug.toml", int jobs = 1) {
  suite::SuiteOptions o;
  o.scenario_dir = kSource + "/scenarios/tuning";
  o.plants = {"matched", "realistic"};
  o.settings = {suite::Setting::imu_aug};
  o.out_dir = (out / ("run_" + v.name + "_" + std::to_string(index))).string();
  o.imu_augmentation = augmentation_file(out, p, index, base);
  o.imu_sensors = sensors;
  o.seed = v.seed;
  o.figures = false;
  o.jobs = jobs;  // the suite's jobs own their plant and files: the figures do not depend on it
  const suite::SuiteResult r = suite::run_paper_suite(o, nullptr);
  std::vector<Row> rows;
  for (const suite::ScenarioOutcome& s : r.scenarios)
    for (const suite::RunSummary& u : s.runs) {
      const auto& m = u.metrics;
      Row w{u.plant, s.scenario.name,
            m[ix::phi].static_error / units::kDeg, m[ix::F_fy].static_error, m[ix::F_ry].static_error,
            m[ix::phi].rmse / units::kDeg, m[ix::F_fy].rmse, m[ix::F_ry].rmse,
            u.claim.evaluated ? u.claim.figure : -1.0, u.adaptation.alarms};
      rows.push_back(w);
    }
  fs::remove_all(o.out_dir);
  return rows;
}

double must_ratio(const Row& r) {
  return std::max({std::abs(r.phi) / kLeanMust, std::abs(r.F_fy) / kForceMust, std::abs(r.F_ry) / kForceMust});
}

/// R4's sum over the straights and both plants.
double score(const std::vector<Row>& f) {
  double s = 0.0;
  for (const Row& r : f)
    if (is_straight(r.scenario)) s += must_ratio(r);
  return s;
}

bool r1(const Row& a, const Row& b) {
  return std::abs(a.phi) <= std::abs(b.phi) + kTiePhi && std::abs(a.F_fy) <= std::abs(b.F_fy) + kTieForce &&
         std::abs(a.F_ry) <= std::abs(b.F_ry) + kTieForce;
}
bool r2(const Row& a, const Row& b) {
  return a.phi_rms <= kManoeuvreRatio * b.phi_rms && a.F_fy_rms <= kManoeuvreRatio * b.F_fy_rms &&
         a.F_ry_rms <= kManoeuvreRatio * b.F_ry_rms;
}
/// R3 of sec. 11.3, or (restated) R3' of sec. 11.6.
bool r3(const Row& a, const Row& b, bool restated) {
  if (restated) return a.claim <= b.claim + kRiderMassSigma;
  return a.claim <= std::max(kManoeuvreRatio * b.claim, b.claim + kRiderMassTie);
}

struct Verdict {
  bool R1 = true, R2 = true, R3 = true, R4 = true;
  double score = 0.0, base_score = 0.0;
};

Verdict judge(const std::vector<Row>& f, const std::vector<Row>& base, bool restated_r3 = false) {
  Verdict v;
  for (std::size_t i = 0; i < f.size(); ++i) {
    if (is_straight(f[i].scenario)) v.R1 = v.R1 && r1(f[i], base[i]);
    else if (is_rider_mass(f[i].scenario)) v.R3 = v.R3 && r3(f[i], base[i], restated_r3);
    else v.R2 = v.R2 && r2(f[i], base[i]);
  }
  v.score = score(f);
  v.base_score = score(base);
  v.R4 = v.score <= kGainRatio * v.base_score;
  return v;
}

std::string label(const Point& p) {
  char b[128];
  if (p.floor == 0.0) return "fixed Qd";
  if (p.alarm_fall > 0.0)
    std::snprintf(b, sizeof b, "fast-then-slow (%g / %g / %g, after an alarm %.3g)", p.floor, p.window, p.fall_time,
                  p.alarm_fall);
  else if (p.threshold == 0.0) std::snprintf(b, sizeof b, "NIS only (%g / %g / %g)", p.floor, p.window, p.fall_time);
  else std::snprintf(b, sizeof b, "%g N m, hold %g s", p.threshold, p.hold);
  return b;
}

void print_table(const std::string& variant, const std::vector<Point>& pts, const std::vector<std::vector<Row>>& res) {
  std::printf("\n### variant %s\n\n| point | plant | scenario | phi [deg] | F_fy [N] | F_ry [N] | RMSE phi [deg] | F_fy | F_ry | rider mass [%%] | alarms |\n|---|---|---|---|---|---|---|---|---|---|---|\n",
              variant.c_str());
  for (std::size_t i = 0; i < pts.size(); ++i)
    for (const Row& r : res[i])
      std::printf("| %s | %s | %s | %+.3f | %+.2f | %+.2f | %.3f | %.2f | %.2f | %s | %d |\n", label(pts[i]).c_str(),
                  r.plant.c_str(), r.scenario.c_str(), r.phi, r.F_fy, r.F_ry, r.phi_rms, r.F_fy_rms, r.F_ry_rms,
                  r.claim >= 0 ? (std::to_string(r.claim).substr(0, 5)).c_str() : "-", r.alarms);
}

/// The variant's sensor file (sensor_file), its seed and bias draw printed after "variant X" + tag.
std::string variant_sensors(const fs::path& out, const Variant& v, const std::string& tag) {
  std::vector<double> bias;
  const std::string sensors = sensor_file(out, v, bias);
  std::printf("\nvariant %s%s: seed %llu, biases f_x f_y f_z [m/s^2] w_x w_y w_z [rad/s] =", v.name.c_str(), tag.c_str(),
              static_cast<unsigned long long>(v.seed));
  for (const double b : bias) std::printf(" %+.5f", b);
  std::printf("\n");
  std::fflush(stdout);
  return sensors;
}

/// Variant k (B or C) on the points pts: its sensor file (the bias draw printed), one run per point
/// (output index 100 k + i) and its table. head_tag follows "variant X" in the draw's line,
/// table_tag in the table's title.
std::vector<std::vector<Row>> run_variant(const fs::path& out, std::size_t k, const Variant& v, const std::vector<Point>& pts,
                                          const std::string& head_tag, const std::string& table_tag) {
  const std::string sensors = variant_sensors(out, v, head_tag);
  std::vector<std::vector<Row>> rs;
  for (std::size_t i = 0; i < pts.size(); ++i) rs.push_back(run(out, pts[i], static_cast<int>(100 * k + i), v, sensors));
  print_table(v.name + table_tag, pts, rs);
  return rs;
}

void print_verdict(const std::string& what, const std::string& variant, const Verdict& v) {
  std::printf("\n%s, variant %s: R1 %s, R2 %s, R3 %s, R4 %s (sum %.2f against 0.75 x %.2f)\n", what.c_str(),
              variant.c_str(), v.R1 ? "pass" : "FAIL", v.R2 ? "pass" : "FAIL", v.R3 ? "pass" : "FAIL",
              v.R4 ? "pass" : "FAIL", v.score, v.base_score);
  std::fflush(stdout);
}

/// The states study (header, docs/observer.md sec. 11.4) on the variants named in letters.
int states_study(const fs::path& out, const std::string& file, const std::string& letters, const Point& nis) {
  const std::vector<Variant>& all = all_variants();
  const std::string base0 = kSource + "/data/augmentation/imu_aug.toml";
  struct Named { std::string name; Point p; std::string base; };
  const std::vector<Named> pts{{"F0 fixed Qd, imu_aug.toml", {}, base0}, {"N2 NIS rule, + w_y, f_z", nis, file},
                               {"F2 fixed Qd, + w_y, f_z", {}, file}, {"N0 NIS rule, imu_aug.toml", nis, base0}};
  bool robust = true;
  for (const char c : letters) {
    const Variant& v = all[static_cast<std::size_t>(c - 'A')];
    const std::string sensors = variant_sensors(out, v, " (states study)");
    std::vector<std::vector<Row>> rs;
    for (std::size_t i = 0; i < pts.size(); ++i) {
      rs.push_back(run(out, pts[i].p, static_cast<int>(500 + 10 * (c - 'A') + i), v, sensors, pts[i].base));
      std::printf("\n#### %s", pts[i].name.c_str());
      print_table(v.name, {pts[i].p}, {rs.back()});
      if (i == 0) continue;
      const Verdict w = judge(rs.back(), rs[0]);
      print_verdict(pts[i].name + " against F0", v.name, w);
      if (i == 1) robust = robust && w.R1 && w.R2;
      if (i == 3) print_verdict("N2 against F2", v.name, judge(rs[1], rs[2]));
    }
  }
  std::printf("\nstates study on %s: N2 %s (R1 and R2 against F0 on every variant run)\n", letters.c_str(),
              robust ? "ROBUST" : "NOT robust");
  return 0;
}

/// The lock-in study's candidate of floor s_min [-] (header): window 0.5 s, fall T_settle / ln(1 / s_min).
Point slow_fall(double floor) { return {floor, 0.5, kSettle / std::log(1.0 / floor)}; }

/// The lock-in study's grid (header), fixed before its runs.
std::vector<Point> lockin_grid() { return {slow_fall(1e-6), slow_fall(1e-4), slow_fall(1e-3), slow_fall(1e-2)}; }

/// The fast-then-slow candidate of floor s_min [-] (header, sec. 11.6): T_f 0.25 s, T_a = T_settle / ln(1 / s_min).
Point fast_then_slow(double floor) {
  Point p = slow_fall(floor);
  p.alarm_fall = p.fall_time;
  p.fall_time = kFastFall;
  return p;
}

/// The grid of --select (sec. 11.5) or --select2 (sec. 11.6), fixed before its runs.
std::vector<Point> grid_of(bool second) {
  if (!second) return lockin_grid();
  return {fast_then_slow(1e-6), fast_then_slow(1e-3), fast_then_slow(1e-2)};
}

/// F0 and the points pts (FILE's disturbances) on variant v = all_variants()[k] (k its index there, which
/// numbers the output files 800 + 10 k + i), two suite jobs; each point's verdict against F0 (R3' of
/// sec. 11.6 when restated_r3) printed and returned.
std::vector<Verdict> lockin_variant(const fs::path& out, std::size_t k, const Variant& v, const std::string& file,
                                    const std::vector<Point>& pts, bool restated_r3) {
  const std::string sensors = variant_sensors(out, v, " (lock-in study)");
  const std::string base0 = kSource + "/data/augmentation/imu_aug.toml";
  const int index0 = 800 + 10 * static_cast<int>(k);
  const std::vector<Row> f0 = run(out, {}, index0, v, sensors, base0, 2);
  print_table(v.name + " (F0, imu_aug.toml)", {Point{}}, {f0});
  std::vector<Verdict> vs;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const std::vector<Row> r = run(out, pts[i], index0 + 1 + static_cast<int>(i), v, sensors, file, 2);
    print_table(v.name + " (" + label(pts[i]) + ", + w_y, f_z)", {pts[i]}, {r});
    vs.push_back(judge(r, f0, restated_r3));
    print_verdict(label(pts[i]) + " against F0", v.name, vs.back());
  }
  return vs;
}

/// --select / --select2 (header): the grid on A..E and the selection.
int lockin_select(const fs::path& out, const std::string& file, bool second) {
  const std::vector<Point> pts = grid_of(second);
  std::vector<int> fails(pts.size(), 0);
  std::vector<double> sums(pts.size(), 0.0);
  for (std::size_t k = 0; k < 5; ++k) {
    const std::vector<Verdict> vs = lockin_variant(out, k, all_variants()[k], file, pts, second);
    for (std::size_t i = 0; i < pts.size(); ++i) {
      fails[i] += !vs[i].R1 + !vs[i].R2 + !vs[i].R3 + !vs[i].R4;
      sums[i] += vs[i].score;
    }
  }
  std::printf("\n| point | failing (variant, rule) pairs on A..E | R4 sum over A..E |\n|---|---|---|\n");
  for (std::size_t i = 0; i < pts.size(); ++i) std::printf("| %s | %d | %.2f |\n", label(pts[i]).c_str(), fails[i], sums[i]);
  double best = -1.0;
  for (std::size_t i = 0; i < pts.size(); ++i)
    if (fails[i] == 0 && (best < 0.0 || sums[i] < best)) best = sums[i];
  int chosen = -1;
  if (best >= 0.0) {  // ties within kScoreTie: the higher floor
    for (std::size_t i = 0; i < pts.size(); ++i)
      if (fails[i] == 0 && sums[i] <= (1.0 + kScoreTie) * best && (chosen < 0 || pts[i].floor > pts[chosen].floor))
        chosen = static_cast<int>(i);
    std::printf("\nselected (admissible): %s\n", label(pts[chosen]).c_str());
    return 0;
  }
  for (std::size_t i = 0; i < pts.size(); ++i)
    if (chosen < 0 || fails[i] < fails[chosen] || (fails[i] == fails[chosen] && sums[i] < sums[chosen]))
      chosen = static_cast<int>(i);
  std::printf("\nnone admissible; named for the record (cannot ship): %s\n", label(pts[chosen]).c_str());
  return 0;
}

/// --judge / --judge2 (header): F0 and the candidate of floor s_min [-] (one of the grid's) on F, G, H; the
/// ship rule's R1..R4 (R3' for --judge2).
int lockin_judge(const fs::path& out, const std::string& file, double floor, bool second) {
  const std::vector<Point> pts{second ? fast_then_slow(floor) : slow_fall(floor)};
  bool pass = true;
  for (std::size_t k = 5; k < 8; ++k) {
    const Verdict v = lockin_variant(out, k, all_variants()[k], file, pts, second).front();
    pass = pass && v.R1 && v.R2 && v.R3 && v.R4;
  }
  std::printf("\nship rule on F, G, H: R1..R4 %s (it ships only if also admissible on A..E, --select)\n",
              pass ? "PASS on all three" : "FAIL");
  return 0;
}

/// Creates OUT_DIR; false (one line naming it, the caller exits 2) when it cannot (e.g. an existing file).
bool make_out(const char* path) {
  std::error_code ec;
  fs::create_directories(path, ec);
  if (!ec) return true;
  std::fprintf(stderr, "moto_adaptation_tuning: OUT_DIR '%s': cannot be created (%s)\n", path, ec.message().c_str());
  return false;
}

/// Path given to option: a regular file that opens (a directory opens as an ifstream on Linux and
/// only fails when read). Prints one line naming the option and the path when not.
bool readable_file(const char* option, const char* path) {
  std::error_code ec;
  if (fs::is_regular_file(path, ec) && std::ifstream(path)) return true;
  std::fprintf(stderr, "moto_adaptation_tuning: %s: '%s' is not a readable file\n", option, path);
  return false;
}

/// FILE of --states, --select, --select2 and the judges (header): a readable augmentation file that
/// io::load_augmentation accepts and whose [[disturbance]] states include gyro_bias_y and accel_bias_z
/// (the w_y, f_z states of sec. 11.4). Checked before anything is printed or run; prints one line
/// naming the option, the file and what is allowed when not (the caller exits 2).
bool wy_fz_file(const char* option, const char* path) {
  if (!readable_file(option, path)) return false;
  obs::Augmentation a;
  try {
    a = io::load_augmentation(path);
  } catch (const std::exception& e) {  // the loader's one line names the file and the key
    std::fprintf(stderr, "moto_adaptation_tuning: %s: %s\n", option, e.what());
    return false;
  }
  const auto has = [&a](obs::Disturbance kind) {
    return std::any_of(a.states.begin(), a.states.end(), [kind](const obs::DisturbanceSpec& d) { return d.kind == kind; });
  };
  if (has(obs::Disturbance::gyro_bias_y) && has(obs::Disturbance::accel_bias_z)) return true;
  std::fprintf(stderr,
               "moto_adaptation_tuning: %s: '%s': [[disturbance]] kind: needs both \"gyro_bias_y\" and \"accel_bias_z\" "
               "(the w_y, f_z states of docs/observer.md sec. 11.4)\n", option, path);
  return false;
}

}  // namespace

int main(int argc, char** argv) {
  const Point nis{1e-6, 0.5, 0.25};  // imu_aug_adaptive.toml's NIS part (sec. 11.2)
  if (argc >= 4 && argc <= 5 && std::string(argv[2]) == "--states") {
    const std::string letters = argc == 5 ? argv[4] : "ABCDE";
    if (letters.empty() || letters.find_first_not_of("ABCDE") != std::string::npos) {
      std::fprintf(stderr, "moto_adaptation_tuning: VARIANTS '%s': letters of ABCDE only\n", letters.c_str());
      return 2;
    }
    if (!wy_fz_file("--states", argv[3]) || !make_out(argv[1])) return 2;
    return states_study(argv[1], fs::absolute(argv[3]).string(), letters, nis);
  }
  const std::string mode = argc >= 3 ? argv[2] : "";
  if (argc == 4 && (mode == "--select" || mode == "--select2")) {
    if (!wy_fz_file(mode.c_str(), argv[3]) || !make_out(argv[1])) return 2;
    return lockin_select(argv[1], fs::absolute(argv[3]).string(), mode == "--select2");
  }
  if (argc == 5 && (mode == "--judge" || mode == "--judge2")) {
    const bool second = mode == "--judge2";
    if (!kJudgeOpen[second]) {  // header, "CLOSED JUDGES": before anything is read or printed
      std::fprintf(stderr, "moto_adaptation_tuning: %s: no point of its grid was admissible on A..E (docs/observer.md sec. %s); "
                           "F, G, H stay unseen\n", mode.c_str(), second ? "11.6" : "11.5");
      return 2;
    }
    if (!wy_fz_file(mode.c_str(), argv[3])) return 2;  // FILE parsed before F's bias draw is printed or run
    const std::vector<Point> grid = grid_of(second);
    char* end = nullptr;
    const double floor = std::strtod(argv[4], &end);
    if (end == argv[4] || *end != '\0' ||
        std::none_of(grid.begin(), grid.end(), [&](const Point& p) { return p.floor == floor; })) {
      std::fprintf(stderr, "moto_adaptation_tuning: %s: S_MIN '%s': one of the grid's floors %s\n", mode.c_str(), argv[4],
                   second ? "1e-6, 1e-3, 1e-2" : "1e-6, 1e-4, 1e-3, 1e-2");
      return 2;
    }
    if (!make_out(argv[1])) return 2;
    return lockin_judge(argv[1], fs::absolute(argv[3]).string(), floor, second);
  }
  if (argc != 2) {
    std::fprintf(stderr, "usage: moto_adaptation_tuning OUT_DIR [--states FILE [VARIANTS] | --select FILE | --judge FILE S_MIN"
                         " | --select2 FILE | --judge2 FILE S_MIN]\n");
    return 2;
  }
  const fs::path out = argv[1];
  if (!make_out(argv[1])) return 2;
  std::vector<Point> grid{{}, nis};  // the fixed Qd first, then the NIS rule alone
  // The grid, fixed before any run: thresholds whose model lean response to a steering-torque step,
  // T_w = 0.5 s after it at 100 km/h (0.53 deg per N m; docs/observer.md sec. 11.3), is about 1, 3
  // and 10 times the lean must; holds of 0.5, 2 and 4 s after the last trigger.
  for (const double th : {0.1, 0.3, 1.0})
    for (const double hold : {0.5, 2.0, 4.0}) grid.push_back({nis.floor, nis.window, nis.fall_time, th, hold});
  const std::vector<Variant> variants(all_variants().begin(), all_variants().begin() + 3);  // A, B, C (sec. 11.3)
  // Variant A: every point; the selection.
  std::vector<double> bias;
  const std::string sensors_a = sensor_file(out, variants[0], bias);
  std::vector<std::vector<Row>> res;
  for (std::size_t i = 0; i < grid.size(); ++i) res.push_back(run(out, grid[i], static_cast<int>(i), variants[0], sensors_a));
  print_table("A (selection)", grid, res);
  std::printf("\n| point | R2 | R3 | R4 sum (fixed Qd %.2f) | admissible |\n|---|---|---|---|---|\n", score(res[0]));
  double best = -1.0;
  for (std::size_t i = 1; i < grid.size(); ++i) {
    const Verdict v = judge(res[i], res[0]);
    std::printf("| %s | %s | %s | %.2f | %s |\n", label(grid[i]).c_str(), v.R2 ? "yes" : "no", v.R3 ? "yes" : "no",
                v.score, v.R2 && v.R3 ? "yes" : "no");
    if (v.R2 && v.R3 && (best < 0.0 || v.score < best)) best = v.score;
  }
  if (best < 0.0) {
    std::printf("\nselected: none admissible; the ship rule is not applied (the trigger stays opt-in)\n");
    // Added after variant A had run with nothing admissible (docs/observer.md sec. 11.3; exploratory,
    // no ship decision): variants B and C on the fixed Qd, the NIS rule alone and the grid's middle
    // point, to see whether the straights' gain and the manoeuvres' loss hold on new seeds and biases.
    for (std::size_t k = 1; k < variants.size(); ++k) {
      const std::vector<Point> pts{grid[0], grid[1], grid[6]};
      const std::vector<std::vector<Row>> rs = run_variant(out, k, variants[k], pts, " (exploratory)", " (exploratory)");
      for (std::size_t i = 1; i < pts.size(); ++i) {
        const Verdict v = judge(rs[i], rs[0]);
        print_verdict(label(pts[i]), variants[k].name, v);
      }
    }
    return 0;
  }
  // Ties within kScoreTie of the best: the largest threshold, then the shortest hold (the NIS-only
  // point counts as an infinite threshold: no departure from sec. 11.2 at all).
  int chosen = -1;
  for (std::size_t i = 1; i < grid.size(); ++i) {
    const Verdict v = judge(res[i], res[0]);
    if (!(v.R2 && v.R3) || v.score > (1.0 + kScoreTie) * best) continue;
    auto key = [](const Point& p) { return p.threshold == 0.0 ? 1e300 : p.threshold; };
    if (chosen < 0 || key(grid[i]) > key(grid[chosen]) ||
        (key(grid[i]) == key(grid[chosen]) && grid[i].hold < grid[chosen].hold))
      chosen = static_cast<int>(i);
  }
  std::printf("\nselected: %s (R4 sum %.2f)\n", label(grid[chosen]).c_str(), judge(res[chosen], res[0]).score);
  // Variants B and C: the fixed Qd and the chosen point; the ship rule.
  bool ship = true;
  for (std::size_t k = 1; k < variants.size(); ++k) {
    const std::vector<Point> pts{grid[0], grid[static_cast<std::size_t>(chosen)]};
    const std::vector<std::vector<Row>> r2s = run_variant(out, k, variants[k], pts, "", " (ship rule)");
    const Verdict v = judge(r2s[1], r2s[0]);
    std::printf("\nship rule, variant %s: R1 %s, R2 %s, R3 %s, R4 %s (sum %.2f against 0.75 x %.2f = %.2f)\n",
                variants[k].name.c_str(), v.R1 ? "pass" : "FAIL", v.R2 ? "pass" : "FAIL", v.R3 ? "pass" : "FAIL",
                v.R4 ? "pass" : "FAIL", v.score, v.base_score, kGainRatio * v.base_score);
    ship = ship && v.R1 && v.R2 && v.R3 && v.R4;
  }
  std::printf("\nship rule: %s\n", ship ? "PASSED (make it the default)" : "FAILED (opt-in only)");
  return 0;
}
