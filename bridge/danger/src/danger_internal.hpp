// Internal interfaces of the danger benchmark: per-run files, figure, summary statistics.
#pragma once

#include <string>
#include <vector>

#include "moto/bridge/sensor_noise.hpp"
#include "moto/danger/danger_bench.hpp"
#include "moto/estimator/observer/observer.hpp"

namespace moto::danger {

/// One observer over a run: the estimate at each sample and the measurements as fed.
struct EstimatePass {
  std::vector<State> X_hat;         ///< estimate at each t_k; held at its last finite value after a failure
  std::vector<Eigen::VectorXd> y;   ///< measurements with noise and bias
  double t_failure = -1.0;          ///< [s] sample at which the observer threw or went non-finite (< 0: never)
  std::string failure;              ///< what failed
  double cpu_seconds = 0.0;         ///< [s] thread CPU time of the update loop
  /// A Kalman observer's health (nis_health.hpp) at each t_k: e_k, the window sum E_k, its bound and
  /// the flag (all empty for another observer; 0 / not flagged at a held sample after a failure).
  std::vector<double> nis, nis_window, nis_bound;
  std::vector<char> unhealthy;
};
/// Feeds rec's samples (y_clean through `noise`) to `ob` from the prior X_hat_0.
EstimatePass estimate_pass(const runs::RunRecord& rec, const std::vector<Eigen::VectorXd>& y_clean, obs::Observer& ob,
                           bridge::SensorNoise& noise, const State& X_hat_0);

/// The order the parallel jobs take the runs in (danger_bench.cpp, run_danger): the indices
/// 0 .. scenarios.size() - 1 of `scenarios`, the longest duration [s] first, equal durations in index
/// order (deterministic). A long run taken last would leave the other threads idle at the end; each
/// run's outputs are its own and the results stay in index order, so the order changes no output.
std::vector<std::size_t> dispatch_order(const std::vector<rider::Scenario>& scenarios);

/// Most library scenario names an --only refusal lists; a larger library is named by its directory.
constexpr std::size_t kOnlyNamesListed = 12;

/// Throws InputError on "--only" naming, comma separated, every name of `only` that is not in
/// `names` (the [scenario] names of every *.toml in the library directory `dir`) and what is allowed:
/// those names when at most kOnlyNamesListed, else where to find them (docs/danger.md, "Scenario library").
void check_only(const std::vector<std::string>& only, const std::vector<std::string>& names, const std::string& dir);

/// Appends to r the over-bound count of pass e (EstimatePass::unhealthy) over the samples t_k in
/// [arm_time, t_stop) (t_stop: the impact, or the end), the first such t_k [s] (< 0: none) and
/// whether e has a health record; t: sample times [s] (at least e.unhealthy's length), arm_time,
/// t_stop [s] (danger_bench.hpp, DangerRun::unhealthy_samples).
void count_unhealthy(const EstimatePass& e, const std::vector<double>& t, double arm_time, double t_stop, DangerRun& r);

/// A named monitor pass (an observer's setting name, or "truth").
struct NamedPass {
  std::string name;
  const std::vector<State>* X = nullptr;  ///< the states the monitor ran on
  const MonitorTrace* trace = nullptr;
};

/// monitor.csv: time, per pass (prefix "<name>_") the utilisations, grip deficits, phi, the IMU lean,
/// phi_ss, roll imbalance, time to impact, force imbalance, the rear's kappa, the saturations, the
/// lean source and the three warnings (0/1); then, last, each pass's "<name>_speed [m/s]", the
/// speed slip_min_speed gates (DangerIndicators::slip_speed: max(|v_x|, the wheels' rim speeds) of its
/// states). Atomic.
void write_monitor_csv(const std::string& path, const std::vector<double>& t, const std::vector<NamedPass>& passes);

/// health.csv: time, per Kalman pass (prefix "<name>_") e_k, the window sum E_k, its chi-square
/// bound and the unhealthy flag (0/1) of nis_health.hpp. names/est: the passes with a health record
/// (EstimatePass::unhealthy not empty), in column order. Atomic.
void write_health_csv(const std::string& path, const std::vector<double>& t, const std::vector<std::string>& names,
                      const std::vector<const EstimatePass*>& est);

/// Whether run r gets a figure: every dangerous run, and a safe run on which any pass warned (a
/// false warning, what an engineer must look at).
bool needs_figure(const DangerRun& r);
/// danger.png and danger.svg (danger_figure.cpp, docs/danger.md "Run figures") of run r: lean [deg] and
/// lean error of each estimate, both tyres' utilisation, the warnings of every pass, the impact
/// and the first correct warnings; t: sample times [s]; passes: the estimate passes in the order
/// of r.estimated, then the truth-state pass (last); arm_time [s]: warnings before it ignored.
void plot_run(const std::string& png, const DangerRun& r, const std::vector<double>& t, const std::vector<NamedPass>& passes,
              double arm_time);

/// Statistics of one event class in one split for one pass (report and summary.json).
struct ClassStats {
  int runs = 0, detected = 0, wrong_class = 0;
  double lead_median = -1.0, lead_min = -1.0;  ///< [s] over the detected runs (< 0: none)
  /// [s] physical lead bound (DangerRun::lead_bound) over the runs that have one, detected or not (< 0: none)
  double bound_median = -1.0, bound_min = -1.0;
  int false_warnings = 0;                      ///< safe runs: warnings raised
  int runs_with_warning = 0;                   ///< safe runs: runs with at least one warning
  double hours = 0.0;                          ///< safe runs: riding time [h]
};
/// cls: EventClass; held_out: the split; pass: the estimate column (index into DangerRun::estimated)
/// or kTruthPass for the truth-state pass.
constexpr int kTruthPass = -1;
/// Median of v (the mean of the two middle values for an even count); -1 for an empty v.
double median_of(std::vector<double> v);
ClassStats class_stats(const DangerResult& r, EventClass cls, bool held_out, int pass);

void write_summary_json(const std::string& path, const DangerResult& r);

}  // namespace moto::danger
