// Internal interfaces of the danger benchmark: per-run files, figure, summary statistics.
#pragma once

#include <string>
#include <vector>

#include "moto/danger/danger_bench.hpp"

namespace moto::danger {

/// monitor.csv: time, per pass (est_, truth_) the utilisations, grip deficits, phi, phi_ss,
/// roll imbalance, time to impact and the three warnings (0/1). Atomic.
void write_monitor_csv(const std::string& path, const std::vector<double>& t, const MonitorTrace& est,
                       const MonitorTrace& ideal);

/// danger.png: lean (truth, estimate), utilisation of both tyres, warnings of both passes, impact.
void plot_run(const std::string& png, const std::string& title, const std::vector<double>& t,
              const std::vector<State>& X_true, const std::vector<State>& X_hat, const EventTruth& truth,
              const MonitorTrace& est, const MonitorTrace& ideal);

/// Statistics of one event class in one split for one pass (report and summary.json).
struct ClassStats {
  int runs = 0, detected = 0, wrong_class = 0;
  double lead_median = -1.0, lead_min = -1.0;  ///< [s] over the detected runs (< 0: none)
  int false_warnings = 0;                      ///< safe runs: warnings raised
  int runs_with_warning = 0;                   ///< safe runs: runs with at least one warning
  double hours = 0.0;                          ///< safe runs: riding time [h]
};
/// cls: EventClass; held_out: the split; ideal: the truth-state pass instead of the estimate's.
ClassStats class_stats(const DangerResult& r, EventClass cls, bool held_out, bool ideal);

void write_summary_json(const std::string& path, const DangerResult& r);

}  // namespace moto::danger
