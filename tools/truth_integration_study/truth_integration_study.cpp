// The danger truth's integration settings judged against a tight reference (docs/benchmarks.md,
// "The impact instant localized within the step"), and its settling against a long one ("The danger
// truth's settling against a settled start"): the realistic plant alone, as `moto danger`
// runs it (tests/support/plant_truth.hpp: runs::RealisticPlant, its settling, event_truth), on
// every danger scenario and the 16 suite scenarios (scenarios/paper, scenarios/tuning; 200 Hz).
// Not part of ctest.
//
// Usage:
//   moto_truth_integration_study run ACC CAP SETTLE_ACC SETTLE_CAP OUT [JOBS [SETTLE_TIME [SET [preload]]]]
//     runs every scenario at logged accuracy ACC, step cap CAP [s] (0: control period / 3, the
//     plant's rule; -1: uncapped), settling for SETTLE_TIME [s] (default: the danger truth's) at
//     SETTLE_ACC and SETTLE_CAP (0 0: the logged setting) and writes the per-run figures to OUT
//     (binary, this program's own format). SET: all (default: danger and suite), danger, or @FILE
//     (the danger scenarios named in FILE, one a line). preload: the rider's speed integral starts at
//     the drive torque the plant needs beyond the feed-forward (runs::realistic_speed_integral_start,
//     RealisticSettings::solved_speed_integral), not at 0.
//   moto_truth_integration_study compare REF OUT
//     the budget items of OUT against REF (a tight or long-settled run of the same scenarios,
//     matched by name): one summary line, the runs over the budget and the log start's share.
//   moto_truth_integration_study items REF OUT
//     as compare, with one line a run: "run NAME slip lean[deg] impact[s] F[N] label tyre lean_side
//     fall_side status" (the per-run items, for a run-by-run rule).
//   moto_truth_integration_study settle SETTLE_ACC SETTLE_CAP SETTLE_TIME [JOBS [preload]]
//     the settling's own realizations over the danger scenarios (each run with duration 0: the
//     settling and the log's first sample).
//   moto_truth_integration_study start FILE...
//     each scenario's solved speed-integral start against the one read from a 40 s settling.
//   moto_truth_integration_study trace FILE DURATION [preload]
//     the settling transient of one scenario (preload: the speed integral as for run): its straight run without [[input]] actions from the
//     realistic start (no settling), logged at the danger truth's setting for DURATION [s]; prints
//     the envelope max_{t' >= t} |y(t') - y(end)| of the budget items every 0.5 s.
//   moto_truth_integration_study probe FILE ACC CAP
//     one scenario file at ACC and CAP: its end message, last sample and realizations.
#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include <sys/resource.h>

#include "moto/danger/event_truth.hpp"
#include "moto/rider/scenario.hpp"
#include "moto/runs/realistic_drive_torque.hpp"
#include "moto/runs/realistic_plant.hpp"

namespace fs = std::filesystem;
using namespace moto;

namespace {

/// The figures of one run: every logged sample's budget items, the labels, the counts.
struct RunFig {
  std::string name;
  bool suite = false;
  int status = 0, label = 0, tyre = -1, lean_side = 0, fall_side = 0;
  double t_impact = -1.0;  ///< [s]
  long realizations = 0, steps = 0;
  /// Per sample k: t, kappa_f, kappa_r, beta_f, beta_r, phi [rad], F_fx, F_rx, F_fy, F_ry, F_fz, F_rz [N].
  std::vector<std::array<double, 12>> s;
};

std::vector<rider::Scenario> scenarios(std::vector<bool>& suite, bool danger_only = false) {
  std::vector<rider::Scenario> out;
  for (const char* dir : {"scenarios/danger", "scenarios/paper", "scenarios/tuning"}) {
    if (danger_only && std::string(dir) != "scenarios/danger") continue;
    std::vector<std::string> files;
    for (const auto& e : fs::directory_iterator(std::string(MOTO_SOURCE_DIR) + "/" + dir))
      if (e.path().extension() == ".toml") files.push_back(e.path().string());
    std::sort(files.begin(), files.end());
    for (const auto& f : files) {
      out.push_back(rider::load_scenario(f));
      suite.push_back(std::string(dir) != "scenarios/danger");
    }
  }
  return out;
}

RunFig run_one(const rider::Scenario& s, bool suite, const runs::RealisticSettings& st) {
  RunFig f;
  f.name = s.name;
  f.suite = suite;
  const runs::RunRecord rec = runs::RealisticPlant(st).run(s, {});
  const danger::EventTruth e = danger::event_truth(rec, s.vehicle);
  f.status = static_cast<int>(rec.status.status);
  f.label = static_cast<int>(e.label);
  f.tyre = e.saturated_tyre;
  f.lean_side = e.lean_side;
  f.fall_side = e.fall_side;
  f.t_impact = e.t_impact;
  f.realizations = rec.realizations;
  f.steps = rec.steps_taken;
  for (const runs::Sample& m : rec.samples) {
    const Eigen::VectorXd& x = m.extras;
    f.s.push_back({m.t, x(runs::icontact::kappa_f), x(runs::icontact::kappa_r), x(runs::icontact::beta_f),
                   x(runs::icontact::beta_r), m.Z[ix::phi], m.Z[ix::F_fx], m.Z[ix::F_rx], m.Z[ix::F_fy], m.Z[ix::F_ry],
                   x(runs::icontact::F_fz), x(runs::icontact::F_rz)});
  }
  return f;
}

void write(const std::string& file, const std::vector<RunFig>& figs) {
  std::ofstream o(file, std::ios::binary);
  auto put = [&](const auto& v) { o.write(reinterpret_cast<const char*>(&v), sizeof v); };
  put(figs.size());
  for (const RunFig& f : figs) {
    put(f.name.size());
    o.write(f.name.data(), static_cast<std::streamsize>(f.name.size()));
    put(f.suite), put(f.status), put(f.label), put(f.tyre), put(f.lean_side), put(f.fall_side), put(f.t_impact);
    put(f.realizations), put(f.steps), put(f.s.size());
    o.write(reinterpret_cast<const char*>(f.s.data()), static_cast<std::streamsize>(f.s.size() * sizeof f.s[0]));
  }
}

std::vector<RunFig> read(const std::string& file) {
  std::ifstream in(file, std::ios::binary);
  auto get = [&](auto& v) { in.read(reinterpret_cast<char*>(&v), sizeof v); };
  std::size_t n = 0;
  get(n);
  std::vector<RunFig> figs(n);
  for (RunFig& f : figs) {
    std::size_t len = 0;
    get(len);
    f.name.resize(len);
    in.read(f.name.data(), static_cast<std::streamsize>(len));
    get(f.suite), get(f.status), get(f.label), get(f.tyre), get(f.lean_side), get(f.fall_side), get(f.t_impact);
    get(f.realizations), get(f.steps);
    std::size_t m = 0;
    get(m);
    f.s.resize(m);
    in.read(reinterpret_cast<char*>(f.s.data()), static_cast<std::streamsize>(m * sizeof f.s[0]));
  }
  return figs;
}

/// [s] user CPU of this process so far.
double user_cpu() {
  rusage ru{};
  getrusage(RUSAGE_SELF, &ru);
  return static_cast<double>(ru.ru_utime.tv_sec) + 1e-6 * static_cast<double>(ru.ru_utime.tv_usec);
}

/// f(sc[i], i) for every scenario on `jobs` threads, the longest first.
template <class F>
void for_each_run(const std::vector<rider::Scenario>& sc, unsigned jobs, F f) {
  std::vector<std::size_t> order(sc.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return sc[a].duration > sc[b].duration; });
  std::atomic<std::size_t> next{0};
  std::vector<std::thread> pool;
  for (unsigned j = 0; j < jobs; ++j)
    pool.emplace_back([&] {
      for (std::size_t k; (k = next++) < order.size();) f(sc[order[k]], order[k]);
    });
  for (std::thread& t : pool) t.join();
}

/// [N m] The speed PI's integral on the realistic plant's own straight-running state at the scenario's
/// speed, read from a 40 s settling (15 time constants of the speed loop's slowest mode, 2.7 s): the
/// rider's tau_D there (feed-forward + integral, the speed error ~1e-8 m/s) less its tau_D at the
/// realistic start (the feed-forward alone). A study's stand-in for the integral solved from the
/// plant's derivatives (v_x' = 0 for tau_D on the settled pose).
double speed_integral_settled(rider::Scenario s, runs::RealisticSettings st) {
  s.duration = 0.0;
  st.solved_speed_integral = false;
  st.settle_time = 0.0;
  const double ff = runs::RealisticPlant(st).run(s, {}).samples.front().u[iu::tau_D];
  st.settle_time = 40.0;
  return runs::RealisticPlant(st).run(s, {}).samples.front().u[iu::tau_D] - ff;
}

int run(int argc, char** argv) {
  if (argc < 7) return 2;
  runs::RealisticSettings st = runs::danger_truth_settings();
  st.accuracy = std::stod(argv[2]);
  const double cap = std::stod(argv[3]);
  st.max_step = cap < 0.0 ? 1.0 : cap;  // [s] 1 s: no cap (the control instants end the steps)
  st.settle_accuracy = std::stod(argv[4]);
  const double settle_cap = std::stod(argv[5]);
  st.settle_max_step = settle_cap < 0.0 ? 1.0 : settle_cap;
  const unsigned jobs = argc > 7 ? static_cast<unsigned>(std::stoi(argv[7])) : 2u;
  if (argc > 8) st.settle_time = std::stod(argv[8]);
  const std::string set = argc > 9 ? argv[9] : "all";
  if (set != "all" && set != "danger" && set.rfind('@', 0) != 0) {
    std::fprintf(stderr, "run: SET is '%s'; allowed: all, danger, @FILE (danger scenario names, one a line)\n",
                 set.c_str());
    return 2;
  }
  std::vector<bool> suite;
  std::vector<rider::Scenario> sc = scenarios(suite, set != "all");
  if (set[0] == '@') {  // the named danger runs only
    std::ifstream in(set.substr(1));
    std::vector<std::string> names;
    for (std::string line; std::getline(in, line);)
      if (!line.empty()) names.push_back(line);
    std::vector<rider::Scenario> kept;
    for (const rider::Scenario& s : sc)
      if (std::find(names.begin(), names.end(), s.name) != names.end()) kept.push_back(s);
    if (kept.size() != names.size()) {
      std::fprintf(stderr, "run: %s names %zu runs, %zu of them danger scenarios\n", set.c_str() + 1, names.size(),
                   kept.size());
      return 2;
    }
    sc = kept;
    suite.assign(sc.size(), false);
  }
  const bool preload = argc > 10 && std::string(argv[10]) == "preload";
  if (argc > 10 && !preload) {
    std::fprintf(stderr, "run: START is '%s'; allowed: preload\n", argv[10]);
    return 2;
  }
  st.solved_speed_integral = preload;
  std::vector<RunFig> figs(sc.size());
  for_each_run(sc, jobs, [&](const rider::Scenario& s, std::size_t i) { figs[i] = run_one(s, suite[i], st); });
  write(argv[6], figs);
  long real = 0, steps = 0;
  for (const RunFig& f : figs) real += f.realizations, steps += f.steps;
  std::printf("%s: %zu runs, settling %.3g s, %ld realizations, %ld steps, user CPU %.1f s\n", argv[6], figs.size(),
              st.settle_time, real, steps, user_cpu());
  return 0;
}

/// The settling's own cost over the danger scenarios: each run with duration 0 (the settling, then
/// the log's first sample), so the realizations are the settling's (and the first sample's, none
/// once the settling has run: the log starts at the settling's last instant).
int settle(int argc, char** argv) {
  if (argc < 5) return 2;
  runs::RealisticSettings st = runs::danger_truth_settings();
  st.settle_accuracy = std::stod(argv[2]);
  const double settle_cap = std::stod(argv[3]);
  st.settle_max_step = settle_cap < 0.0 ? 1.0 : settle_cap;
  st.settle_time = std::stod(argv[4]);
  const unsigned jobs = argc > 5 ? static_cast<unsigned>(std::stoi(argv[5])) : 2u;
  st.solved_speed_integral = argc > 6 && std::string(argv[6]) == "preload";
  std::vector<bool> suite;
  std::vector<rider::Scenario> sc = scenarios(suite, true);
  for (rider::Scenario& s : sc) s.duration = 0.0;
  std::vector<long> real(sc.size()), steps(sc.size());
  for_each_run(sc, jobs, [&](const rider::Scenario& s, std::size_t i) {
    const runs::RunRecord rec = runs::RealisticPlant(st).run(s, {});
    real[i] = rec.realizations, steps[i] = rec.steps_taken;
  });
  long r = 0, n = 0;
  for (std::size_t i = 0; i < sc.size(); ++i) r += real[i], n += steps[i];
  std::printf("settling %.3g s at %g, cap %g s: %zu danger runs, %ld realizations, %ld steps, user CPU %.1f s\n",
              st.settle_time, st.settle_accuracy, st.settle_max_step, sc.size(), r, n, user_cpu());
  return 0;
}

/// The settling transient of one scenario (its straight run from the realistic start, without its
/// [[input]] actions, at the danger truth's logged setting): the envelope of every budget item's
/// distance to its value at the end, from which the slowest settling mode's rate is read.
int trace(const std::string& file, double duration, bool preload) {
  rider::Scenario s = rider::load_scenario(file);
  if (s.type != rider::ManoeuvreType::straight) {
    std::fprintf(stderr, "trace: %s is a %s scenario; allowed: straight\n", file.c_str(), rider::to_string(s.type));
    return 2;
  }
  s.input_events.clear();
  s.duration = duration;
  runs::RealisticSettings st = runs::danger_truth_settings();
  st.solved_speed_integral = preload;
  st.settle_time = 0.0;
  const RunFig f = run_one(s, false, st);
  // The raw transient (the slow modes' shape): speed error, the distance behind x = V t (where a manoeuvre
  // placed by distance meets the run), the rear slip and drive force, the loads, the drive torque.
  const runs::RunRecord rec = runs::RealisticPlant(st).run(s, {});
  int i_pitch = -1;  // the realistic plant's own "pitch" column, found by name (not by its position)
  for (std::size_t c = 0; c < rec.extra_columns.size(); ++c)
    if (rec.extra_columns[c].name == "pitch") i_pitch = static_cast<int>(c);
  if (i_pitch < 0) {
    std::fprintf(stderr, "trace: the plant's record has no pitch column\n");
    return 1;
  }
  std::printf("   t [s]  v_x - V [m/s]  x - V t [m]  kappa_r      F_rx [N]     F_fz [N]     F_rz [N]     tau_D [N m]  pitch [rad]\n");
  for (std::size_t k = 0; k < rec.samples.size(); k += static_cast<std::size_t>(std::lround(0.5 * s.sample_rate))) {
    const runs::Sample& m = rec.samples[k];
    std::printf("%8.2f  %12.5e  %11.5e  %11.5e  %11.5e  %11.5e  %11.5e  %11.5e  %11.5e\n", m.t, m.Z[ix::v_x] - s.speed,
                m.Z[ifull::x] - s.speed * m.t, m.extras(runs::icontact::kappa_r), m.Z[ix::F_rx],
                m.extras(runs::icontact::F_fz), m.extras(runs::icontact::F_rz), m.u[iu::tau_D], m.extras(i_pitch));
  }
  const std::size_t n = f.s.size();
  if (n < 2) return 1;
  // env[k][c]: max over k' >= k of |y_c(k') - y_c(end)|; c as RunFig::s (phi in deg).
  std::vector<std::array<double, 12>> env(n);
  std::array<double, 12> m{};
  for (std::size_t k = n; k-- > 0;) {
    for (int c = 1; c < 12; ++c) {
      const double scale = c == 5 ? 180.0 / M_PI : 1.0;
      m[c] = std::max(m[c], std::abs(f.s[k][c] - f.s[n - 1][c]) * scale);
    }
    env[k] = m;
  }
  std::printf("%s, %s, %.1f km/h, straight without inputs from the realistic start: %zu samples, %ld realizations\n",
              s.name.c_str(), s.vehicle_file.c_str(), s.speed * 3.6, n, f.realizations);
  std::printf("   t [s]  kappa_f   kappa_r   beta_f    beta_r    phi[deg]  F_fx[N]   F_rx[N]   F_fy[N]   F_ry[N]   F_fz[N]   F_rz[N]\n");
  const auto every = static_cast<std::size_t>(std::lround(0.5 * s.sample_rate));
  for (std::size_t k = 0; k < n; k += every) {
    std::printf("%8.2f", f.s[k][0]);
    for (int c = 1; c < 12; ++c) std::printf("  %8.2e", env[k][c]);
    std::printf("\n");
  }
  return 0;
}

int compare(const std::string& ref_file, const std::string& file, bool per_run) {
  const std::vector<RunFig> ref_all = read(ref_file), run_all = read(file);
  std::vector<RunFig> ref, run;  // the runs of both files, matched by name (a subset run: its names)
  for (const RunFig& b : run_all) {
    const auto it = std::find_if(ref_all.begin(), ref_all.end(), [&](const RunFig& a) { return a.name == b.name; });
    if (it != ref_all.end()) ref.push_back(*it), run.push_back(b);
  }
  if (run.empty()) {
    std::fprintf(stderr, "compare: %s and %s share no run\n", ref_file.c_str(), file.c_str());
    return 2;
  }
  if (run.size() != run_all.size() || run.size() != ref_all.size())
    std::printf("  %zu runs in both (%zu in %s, %zu in %s)\n", run.size(), ref_all.size(), ref_file.c_str(),
                run_all.size(), file.c_str());
  // Budget (moto/reference_sim/realistic_integration.hpp): slips 1e-5, lean 1e-4 deg, impact 1.5 ms.
  constexpr double kSlip = 1e-5, kLeanDeg = 1e-4, kImpact = 1.5e-3, kWindow = 0.5;  // [-], [deg], [s], [s]
  double slip = 0, lean = 0, imp = 0, fd = 0, fs_ = 0, slip0 = 0, f0 = 0, t_slip = 0;
  std::string w_slip, w_lean, w_imp, w_fd, w_fs, w_slip0, w_f0;
  long real = 0, steps = 0;
  int over = 0, changed = 0;
  for (std::size_t i = 0; i < ref.size(); ++i) {
    const RunFig &a = ref[i], &b = run[i];
    real += b.realizations, steps += b.steps;
    if (a.label != b.label || a.tyre != b.tyre || a.lean_side != b.lean_side || a.fall_side != b.fall_side ||
        a.status != b.status) {
      ++changed;
      std::printf("  changed: %s label %d->%d tyre %d->%d lean %d->%d fall %d->%d status %d->%d\n", a.name.c_str(),
                  a.label, b.label, a.tyre, b.tyre, a.lean_side, b.lean_side, a.fall_side, b.fall_side, a.status,
                  b.status);
    }
    // A fall up to kWindow before the earlier of the two impacts.
    double t_max = 1e9;
    if (a.t_impact >= 0) t_max = a.t_impact - kWindow;
    if (b.t_impact >= 0) t_max = std::min(t_max, b.t_impact - kWindow);
    double r_slip = 0, r_lean = 0, r_f = 0, r_t = 0, r_slip0 = 0, r_f0 = 0;
    const std::size_t n = std::min(a.s.size(), b.s.size());
    for (std::size_t k = 0; k < n && a.s[k][0] <= t_max; ++k) {
      for (int c = 1; c <= 4; ++c) {
        const double d = std::abs(a.s[k][c] - b.s[k][c]);
        if (d > r_slip) r_slip = d, r_t = a.s[k][0];
        if (k == 0) r_slip0 = std::max(r_slip0, d);  // the log's start: the settling's share
      }
      if (k == 0)
        for (int c = 6; c < 12; ++c) r_f0 = std::max(r_f0, std::abs(a.s[k][c] - b.s[k][c]));
      r_lean = std::max(r_lean, std::abs(a.s[k][5] - b.s[k][5]) * 180.0 / M_PI);
      for (int c = 6; c < 12; ++c) r_f = std::max(r_f, std::abs(a.s[k][c] - b.s[k][c]));
    }
    const double r_imp = (a.t_impact >= 0) != (b.t_impact >= 0) ? 1e9 : std::abs(a.t_impact - b.t_impact);
    if (per_run)  // one line a run: name, slip, lean [deg], impact [s], F [N], labels as in the files
      std::printf("run %s %.17g %.17g %.17g %.17g %d %d %d %d %d\n", a.name.c_str(), r_slip, r_lean, r_imp, r_f, b.label,
                  b.tyre, b.lean_side, b.fall_side, b.status);
    if (r_slip > kSlip || r_lean > kLeanDeg || r_imp > kImpact) {
      ++over;
      std::printf("  over: %s slip %.2g lean %.2g deg impact %.3g ms\n", a.name.c_str(), r_slip, r_lean, r_imp * 1e3);
    }
    auto worst = [&](double v, double& m, std::string& who) {
      if (v > m) m = v, who = a.name;
    };
    if (r_slip > slip) t_slip = r_t;
    worst(r_slip, slip, w_slip);
    worst(r_slip0, slip0, w_slip0);
    worst(r_f0, f0, w_f0);
    worst(r_lean, lean, w_lean);
    worst(r_imp, imp, w_imp);
    worst(r_f, b.suite ? fs_ : fd, b.suite ? w_fs : w_fd);
  }
  std::printf("%s: realizations %ld steps %ld | slip %.2g (%s) lean %.2g deg (%s) impact %.3g ms (%s) | over %d "
              "changed %d | danger F %.3g N (%s) suite F %.3g N (%s)\n",
              file.c_str(), real, steps, slip, w_slip.c_str(), lean, w_lean.c_str(), imp * 1e3, w_imp.c_str(), over,
              changed, fd, w_fd.c_str(), fs_, w_fs.c_str());
  std::printf("  worst slip at t = %.3f s; at the log's start: slip %.2g (%s), F %.3g N (%s)\n", t_slip, slip0,
              w_slip0.c_str(), f0, w_f0.c_str());
  return 0;
}

/// The solved speed-integral start (runs::realistic_speed_integral_start) of each scenario file
/// against the value read from its 40 s settling (speed_integral_settled).
int start(int argc, char** argv) {
  runs::RealisticSettings st = runs::danger_truth_settings();
  std::printf("%-44s %9s %14s %14s %11s\n", "scenario", "V [km/h]", "solved [N m]", "40 s [N m]", "diff [N m]");
  for (int i = 2; i < argc; ++i) {
    const rider::Scenario s = rider::load_scenario(argv[i]);
    const double solved = runs::realistic_speed_integral_start(s, runs::realistic_params_for(s, st), st.config);
    const double settled = speed_integral_settled(s, st);
    std::printf("%-44s %9.3f %14.8f %14.8f %11.3e\n", s.name.c_str(), s.speed * 3.6, solved, settled, solved - settled);
  }
  return 0;
}

/// One scenario file at accuracy acc and cap cap [s]: its end, for choosing test scenarios.
int probe(const std::string& file, double acc, double cap) {
  runs::RealisticSettings st = runs::danger_truth_settings();
  st.accuracy = acc;
  st.max_step = cap < 0.0 ? 1.0 : cap;
  const rider::Scenario s = rider::load_scenario(file);
  const runs::RunRecord rec = runs::RealisticPlant(st).run(s, {});
  const runs::Sample& z = rec.samples.back();
  std::printf("%s: %s | t_end %.9f s, phi %.6f deg, phi_dot %.4f rad/s, %zu samples, %ld realizations\n",
              s.name.c_str(), rec.status.message.c_str(), z.t, z.Z[ix::phi] * 180.0 / M_PI, z.Z[ix::phi_dot],
              rec.samples.size(), rec.realizations);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string what = argc > 1 ? argv[1] : "";
  if (what == "probe" && argc == 5) return probe(argv[2], std::stod(argv[3]), std::stod(argv[4]));
  if (what == "run") return run(argc, argv);
  if (what == "settle") return settle(argc, argv);
  if (what == "start" && argc > 2) return start(argc, argv);
  if (what == "trace" && (argc == 4 || (argc == 5 && std::string(argv[4]) == "preload")))
    return trace(argv[2], std::stod(argv[3]), argc == 5);
  if (what == "compare" && argc == 4) return compare(argv[2], argv[3], false);
  if (what == "items" && argc == 4) return compare(argv[2], argv[3], true);
  std::fprintf(stderr,
               "usage: moto_truth_integration_study run ACC CAP SETTLE_ACC SETTLE_CAP OUT [JOBS [SETTLE_TIME [SET [preload]]]] | compare REF OUT | items REF OUT | "
               "probe FILE ACC CAP | settle SETTLE_ACC SETTLE_CAP SETTLE_TIME [JOBS [preload]] | trace FILE DURATION [preload] | "
               "start FILE...\n");
  return 2;
}
