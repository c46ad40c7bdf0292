// The lateral offset modes of an augmented design (docs/observer.md sec. 11.8): the eigen-analysis in
// scaled states S^-1 M S (S = the nominal state scales, AugmentedModel::state_scale) of the discrete
// closed loop (I - K C_a) A_d or of the continuous A_a, on a subset of the states (the kept ones,
// psi removed: decoupled), each mode with the share of every state in it (|v_j| / max |v| of its
// scaled eigenvector); and the weight sweeps of that section (the eight lateral base weights, the
// three lateral bias weights). Used by moto_lateral_modes and augmentation_test.
#pragma once

#include <complex>
#include <vector>

#include <Eigen/Core>

#include "moto/estimator/observer/augmentation.hpp"
#include "moto/estimator/observer/weights.hpp"

namespace moto::obs {

/// One eigenpair of S^-1 M S on `keep`.
struct ScaledEigen {
  std::complex<double> value;  ///< the eigenvalue (units of M)
  Eigen::VectorXd share;       ///< r [-]: |v_j| / max |v| of the scaled eigenvector, in keep's order
};

/// Eigenpairs of S^-1 M S on the states keep (r augmented indices of d): M n x n, e.g. d.model.A
/// (continuous, [1/s]), in EigenSolver's order.
std::vector<ScaledEigen> scaled_eigen(const AugmentedDesign& d, const Eigen::MatrixXd& M,
                                      const std::vector<Eigen::Index>& keep);

/// A mode z of the discrete closed loop: it decays as |z|^(t / dt).
struct ClosedLoopMode {
  double rate = 0;        ///< [1/s] ln|z| / dt
  double frequency = 0;   ///< [rad/s] arg(z) / dt
  Eigen::VectorXd share;  ///< r [-] (ScaledEigen::share)
};

/// Modes of (I - K C_a) A_d on keep (kept_states(d): the filter form of the discrete runtimes,
/// augmented_observer.cpp), K n x m (d.L, or a time-varying K_k), sorted slowest (largest rate) first.
std::vector<ClosedLoopMode> closed_loop_modes(const AugmentedDesign& d, const Eigen::MatrixXd& K,
                                              const std::vector<Eigen::Index>& keep);

/// Slowest rate [1/s] over the modes in which one of `states` (augmented indices, each in keep) takes
/// part with a share >= share_min; -1e300 if none does. Throws std::invalid_argument for a state not in keep.
double slowest_rate(const std::vector<ClosedLoopMode>& modes, const std::vector<Eigen::Index>& keep,
                    const std::vector<int>& states, double share_min);

/// Position of augmented index `state` in keep (keep.size() if absent).
int position_in(const std::vector<Eigen::Index>& keep, int state);

/// The lateral biases: the gyro x, z and the accelerometer y biases (the lean's modes, sec. 11.8).
bool is_lateral_bias(Disturbance k);

/// phi, then the lateral biases d holds, in its augmentation's order (augmented indices).
std::vector<int> lateral_offset_states(const AugmentedDesign& d);

/// w with the eight lateral base weights (phi, delta, v_y, psi_dot, phi_dot, delta_dot, F_fy, F_ry) times s.
DesignWeights lateral_weights_scaled(DesignWeights w, double s);

/// a with the lateral bias weights (is_lateral_bias) times f.
Augmentation lateral_bias_weights_scaled(Augmentation a, double f);

}  // namespace moto::obs
