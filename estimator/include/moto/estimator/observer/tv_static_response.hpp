// The static response of the time-varying augmented filter (docs/observer.md sec. 11.10): the linear
// prediction of a run's final-window error from the design's own discrete pair.
//
// On a plant that is the model (straight running at X*, truth z = [0; d] constant), the error
// e_k = z_hat_k - z of AugmentedTimeVaryingObserver (sec. 11.1, current-estimate timing) obeys
//   e_0 = e_prior + K_0 (o + v_0 - C_a e_prior),   e_k = A_d e_{k-1} + K_k (o + v_k - C_a A_d e_{k-1})  (k >= 1)
// with e_prior = z_hat_{0|-1} - z (the estimated disturbances' start against their truth), o the constant
// output offsets no state explains (a bias of a channel without its bias state), v_k the sensor noise,
// and K_k the filter's gains from P_0 (the runtime's own, read from it, on the kept states; the
// decoupled psi has no gain and its error is not predicted). Linear in (e_prior, o, v): each input's
// share of a run's static error is its own term.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "moto/estimator/observer/augmentation.hpp"

namespace moto::obs {

/// The gains of the time-varying filter on the kept states over `samples` samples from P_0.
struct TimeVaryingGains {
  std::vector<Eigen::Index> keep;  ///< kept state indices (kept_states), r entries
  Eigen::MatrixXd A, C;            ///< r x r [-] kept block of A_d; m x r kept columns of C_a
  std::vector<Eigen::MatrixXd> K;  ///< samples entries, each r x m: K_k
};

/// K_0 .. K_{samples-1} of the filter on d from the prior P0 (n x n, d.states()): read from an
/// AugmentedTimeVaryingObserver on d alone, its adaptation off, stepped at the operating point (its own
/// recursion, not a copy). d's augmentation must carry prior_std (the observer's requirement). Throws
/// std::invalid_argument if P0 is not n x n, samples < 1 or the observer refuses d.
TimeVaryingGains time_varying_gains(const AugmentedDesign& d, const Eigen::MatrixXd& P0, int samples);

/// The mean of e_k over the samples with t_k >= t_end - window (t_k = k dt; the suite's final window,
/// bridge::error_metrics), n entries (decoupled states 0). e_prior: n [state units]; o: m [output
/// units]; noise: empty or one m-vector per sample. Throws std::invalid_argument on a size mismatch.
Eigen::VectorXd time_varying_window_error(const AugmentedDesign& d, const TimeVaryingGains& g, const Eigen::VectorXd& e_prior,
                                          const Eigen::VectorXd& o, const std::vector<Eigen::VectorXd>& noise, double window);

}  // namespace moto::obs
