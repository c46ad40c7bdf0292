// Comparison of an offline estimate with the truth of a simulated run (`moto estimate --truth`,
// README "Offline estimation"). The truth file is read by column name: `time [s]` and the 14
// states `name [unit]` (the estimate schema, e.g. data/logs/example_straight_80kph_imu_truth.csv,
// or the truth log `moto simulate --scenario` writes, whose extra columns are ignored); units are
// converted as in any log (io::log_unit_factor).
//
// Alignment: the truth is interpolated linearly onto each estimate time t_k (exactly the truth
// sample when t_k is one of its times, as for a log simulated with `moto simulate --sensors`); an
// estimate time outside the truth's time range (by more than 1e-9 of the truth's median period)
// is refused. Metrics: bridge::error_metrics per state (static error = mean of estimate - truth
// over the final window [t_end - W, t_end], RMSE and peak over the whole run), W clamped to the
// run length like the paper suite's; relative figures against nominal_scales(p, V) (V the initial
// speed, the suite's scenario speed).
#pragma once

#include <array>
#include <string>
#include <vector>

#include "moto/bridge/metrics.hpp"
#include "moto/bridge/offline_estimate.hpp"

namespace moto::bridge {

struct TruthSeries {
  std::vector<double> t;   ///< [s]
  std::vector<State> X;    ///< kStateUnits
};
/// Reads the truth file of the header; moto::InputError naming file and column on any problem.
TruthSeries read_truth_csv(const std::string& path);

struct TruthComparison {
  std::vector<double> t;                    ///< [s] estimate times
  std::vector<State> error;                 ///< X_hat - truth at t_k [kStateUnits]
  std::array<ErrorMetrics, ix::n> metrics;  ///< per state, SI units
  double final_window = 0.0;                ///< [s] W used
};

/// The alignment and metrics of the header. `truth_path` names the truth file in refusals.
TruthComparison compare_with_truth(const std::string& truth_path, const TruthSeries& truth, const EstimateSeries& s,
                                   double final_window, const State& scales);

/// Metrics JSON: format "moto.estimate_metrics", final_window_s, and per state the static error,
/// RMSE and peak error in display units (display_units.hpp: deg, deg/s, km/h, rad/s, N) with
/// "unit", the same in SI with the suffix "_si" and "si_unit", and the relative figures.
std::string truth_metrics_json(const TruthComparison& c, const std::string& estimate_file, const std::string& truth_file);

/// Error figure (PNG, bridge::draw_png): estimate - truth over time in display units, four
/// panels (roll, steer, yaw-rate angles; speeds; body rates; tyre forces).
void draw_error_figure(const std::string& png, const TruthComparison& c, const std::string& title);

}  // namespace moto::bridge
