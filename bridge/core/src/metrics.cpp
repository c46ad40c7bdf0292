#include "moto/bridge/metrics.hpp"

#include <cmath>
#include <stdexcept>


namespace moto::bridge {

ErrorMetrics error_metrics(const std::vector<double>& t, const std::vector<double>& truth,
                           const std::vector<double>& estimate, double final_window, double scale) {
  if (t.empty() || t.size() != truth.size() || t.size() != estimate.size())
    throw std::invalid_argument("error_metrics: time, truth and estimate must be non-empty and of equal length");
  if (!(scale > 0.0)) throw std::invalid_argument("error_metrics: the nominal scale must be positive");
  if (!(final_window >= 0.0)) throw std::invalid_argument("error_metrics: the final window must be >= 0 s");
  ErrorMetrics m;
  m.scale = scale;
  double sq = 0.0, win_sum = 0.0;
  long win_n = 0;
  const double t_win = t.back() - final_window;
  for (size_t k = 0; k < t.size(); ++k) {
    const double e = estimate[k] - truth[k];
    sq += e * e;
    m.peak_error = std::max(m.peak_error, std::abs(e));
    if (t[k] >= t_win - 1e-12 * std::max(1.0, std::abs(t_win))) {
      win_sum += e;
      ++win_n;
    }
  }
  if (win_n == 0) throw std::invalid_argument("error_metrics: the final window contains no sample");
  m.rmse = std::sqrt(sq / static_cast<double>(t.size()));
  m.static_error = win_sum / static_cast<double>(win_n);
  m.static_error_rel = m.static_error / scale;
  m.rmse_rel = m.rmse / scale;
  m.peak_error_rel = m.peak_error / scale;
  return m;
}

}  // namespace moto::bridge
