#include "moto/bridge/metrics.hpp"

#include <cmath>
#include <stdexcept>

#include "moto/estimator/jourdain.hpp"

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

State nominal_scales(const VehicleParams& p, double V) {
  if (!(V > 0.0)) throw std::invalid_argument("nominal_scales: the speed must be positive");
  const StaticLoads L = static_loads(p);
  State s;
  s(ix::psi) = s(ix::phi) = s(ix::delta) = 1.0;                 // 1 rad
  s(ix::v_x) = s(ix::v_y) = V;                                   // forward speed
  s(ix::psi_dot) = s(ix::phi_dot) = s(ix::delta_dot) = V / 1.0;  // speed over 1 m [1/s]
  s(ix::thf_dot) = V / p.front_wheel.radius;                     // rolling spin rates
  s(ix::thr_dot) = V / p.rear_wheel.radius;
  s(ix::F_fx) = s(ix::F_fy) = L.F_fz;                            // static loads [N]
  s(ix::F_rx) = s(ix::F_ry) = L.F_rz;
  return s;
}

}  // namespace moto::bridge
