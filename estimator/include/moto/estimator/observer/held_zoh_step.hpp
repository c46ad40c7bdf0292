// The exact step of a continuous linear observer over one sample interval with its inputs held
// (docs/observer.md sec. 2): shared by LinearObserver and AugmentedLinearObserver.
#pragma once

#include <Eigen/Core>

namespace moto::obs {

/// The continuous observer of eq. (50a) in deviations, x' = F x + Bw w with
///   F = A - G C (n x n [1/s]),  Bw = [B - G D, G] (n x (4 + m)),  w = [du; dy] (4 + m),
/// stepped over [t_{k-1}, t_k] with w held at its value at t_{k-1} (zero-order hold):
///   x(t_k) = Phi x(t_{k-1}) + Gamma w,  (Phi, Gamma) = linear::zoh(F, Bw, dt),
/// exact for held w. (Phi, Gamma) are cached for the last dt, so a constant rate costs one
/// matrix exponential in all. Copyable value type; one instance per observer (not thread-safe).
class HeldZohStep {
 public:
  HeldZohStep() = default;
  /// A (n x n [1/s]), B (n x 4), C (m x n), D (m x 4), G (n x m) of the observer's design.
  HeldZohStep(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& C, const Eigen::MatrixXd& D,
              const Eigen::MatrixXd& G);

  /// Overwrites x (n, deviation from the design point, state units) with x(t_k), from
  /// du = u_{k-1} - u* (4, input units) and dy = y_{k-1} - y* (m, sensor units) held over dt [s] > 0.
  void advance(Eigen::Ref<Eigen::VectorXd> x, const Eigen::Ref<const Eigen::VectorXd>& du,
               const Eigen::Ref<const Eigen::VectorXd>& dy, double dt);

 private:
  Eigen::MatrixXd F_;   ///< n x n, A - G C
  Eigen::MatrixXd Bw_;  ///< n x (4 + m), [B - G D, G]
  double dt_cached_ = 0.0;
  Eigen::MatrixXd Phi_, Gamma_;  ///< n x n, n x (4 + m): ZOH of (F, Bw) at dt_cached_
  Eigen::VectorXd w_, next_;     ///< 4 + m, n: scratch
};

}  // namespace moto::obs
