// The lateral offset modes' eigen-analysis and weight sweeps (lateral_modes.hpp; docs/observer.md sec. 11.8).
#include "moto/estimator/observer/lateral_modes.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include <Eigen/Eigenvalues>

namespace moto::obs {

std::vector<ScaledEigen> scaled_eigen(const AugmentedDesign& d, const Eigen::MatrixXd& M,
                                      const std::vector<Eigen::Index>& keep) {
  const int r = static_cast<int>(keep.size());
  Eigen::MatrixXd Ms(r, r);  // r x r: S^-1 M S on keep
  for (int i = 0; i < r; ++i)
    for (int j = 0; j < r; ++j) Ms(i, j) = M(keep[i], keep[j]) * d.model.state_scale(keep[j]) / d.model.state_scale(keep[i]);
  const Eigen::EigenSolver<Eigen::MatrixXd> es(Ms);
  std::vector<ScaledEigen> out;
  for (int k = 0; k < r; ++k) {
    const Eigen::VectorXd mag = es.eigenvectors().col(k).cwiseAbs();
    out.push_back({es.eigenvalues()(k), mag / mag.maxCoeff()});
  }
  return out;
}

std::vector<ClosedLoopMode> closed_loop_modes(const AugmentedDesign& d, const Eigen::MatrixXd& K,
                                              const std::vector<Eigen::Index>& keep) {
  const int n = d.states();
  const Eigen::MatrixXd M = (Eigen::MatrixXd::Identity(n, n) - K * d.model.C) * d.Ad;  // n x n [-]
  std::vector<ClosedLoopMode> out;
  for (const ScaledEigen& e : scaled_eigen(d, M, keep))
    out.push_back({std::log(std::abs(e.value)) / d.dt, std::arg(e.value) / d.dt, e.share});
  std::sort(out.begin(), out.end(), [](const ClosedLoopMode& a, const ClosedLoopMode& b) { return a.rate > b.rate; });
  return out;
}

int position_in(const std::vector<Eigen::Index>& keep, int state) {
  return static_cast<int>(std::find(keep.begin(), keep.end(), state) - keep.begin());
}

double slowest_rate(const std::vector<ClosedLoopMode>& modes, const std::vector<Eigen::Index>& keep,
                    const std::vector<int>& states, double share_min) {
  double s = -1e300;
  for (int st : states) {
    const int j = position_in(keep, st);
    if (j == static_cast<int>(keep.size()))
      throw std::invalid_argument("slowest_rate: state " + std::to_string(st) + " is not among the kept states");
    for (const ClosedLoopMode& m : modes)
      if (m.share(j) >= share_min) s = std::max(s, m.rate);
  }
  return s;
}

bool is_lateral_bias(Disturbance k) {
  return k == Disturbance::gyro_bias_x || k == Disturbance::gyro_bias_z || k == Disturbance::accel_bias_y;
}

std::vector<int> lateral_offset_states(const AugmentedDesign& d) {
  std::vector<int> s{ix::phi};
  for (int i = 0; i < d.augmentation.size(); ++i)
    if (is_lateral_bias(d.augmentation.states[static_cast<std::size_t>(i)].kind)) s.push_back(ix::n + i);
  return s;
}

DesignWeights lateral_weights_scaled(DesignWeights w, double s) {
  for (int i : {ix::phi, ix::delta, ix::v_y, ix::psi_dot, ix::phi_dot, ix::delta_dot, ix::F_fy, ix::F_ry}) w.q(i) *= s;
  return w;
}

Augmentation lateral_bias_weights_scaled(Augmentation a, double f) {
  for (DisturbanceSpec& st : a.states)
    if (is_lateral_bias(st.kind)) st.process_weight *= f;
  return a;
}

}  // namespace moto::obs
