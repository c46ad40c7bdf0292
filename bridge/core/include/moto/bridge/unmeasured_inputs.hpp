// What an unmeasured input costs the estimate (`moto estimate --unmeasured-inputs`, README
// "Offline estimation"): the estimator feeds the gain's u*_i for input i (offline_estimate.hpp),
// so the input's true deviation w_i acts as an unknown disturbance. Two figures per input, from the
// design's linearization (A, B, C, D; docs/observer.md sec. 2) and its continuous gain G:
//
//  1. Static error per N m. With the observer (eq. (50a)) fed du_i = 0 while the plant gets w_i,
//     the error e = x_hat - x obeys  e' = (A - G C) e - (B_i - G D_i) w_i  (the plant's own motion
//     cancels: it enters x and x_hat alike), so for a constant offset
//         e_ss = (A - G C)^-1 (B_i - G D_i) w_i
//     on the detectable states (the design's undetectable ones, propagated open loop, are removed
//     first: their error does not settle but drifts, at rate  e_u' = A_u,r e_ss,r - B_u,i w_i,
//     reported as drift per N m). A state "loses accuracy" when |e_ss| for w_i = 1 N m exceeds 1 %
//     of its nominal magnitude (obs::nominal_state_scale: 0.1 rad, 1 m/s, 100 N, ...).
//  2. Whether the input could be estimated instead: the observability report machinery
//     (obs::analyze_augmented, observability_report.hpp) on the pair augmented by the input as a
//     random-walk state, [x; w]' = [A B_i; 0 0] [x; w], dy = [C D_i] [x; w] (nominal scale
//     1 N m): detectable or not, and its scaled Gramian information [s].
#pragma once

#include <array>
#include <string>
#include <vector>

#include "moto/estimator/observer/design.hpp"
#include "moto/estimator/state.hpp"

namespace moto::bridge {

struct InputConsequence {
  int input = 0;                ///< iu index
  bool estimable = false;       ///< item 2: the augmented pair is detectable
  double information = 0.0;     ///< item 2: scaled Gramian information of the input state [s]
  State static_error = State::Zero();  ///< item 1: e_ss per 1 N m [state unit]; drifting states: 0
  State drift_rate = State::Zero();    ///< item 1: error rate of the undetectable states per 1 N m [state unit/s]
  std::vector<int> degraded;    ///< states with |static_error| > 1 % of nominal_state_scale
  std::vector<int> drifting;    ///< undetectable states with a non-zero drift rate
};

/// The two figures of the header for every flagged input of the continuous design d.
std::vector<InputConsequence> analyze_unmeasured_inputs(const VehicleParams& p, const obs::ObserverDesign& d,
                                                         const std::array<bool, iu::n>& unmeasured);

/// Markdown section ("## Unmeasured inputs") of the run report: one table per input, static error
/// per N m in display units (deg, deg/s, km/h, rad/s, N), the degraded and drifting states.
std::string unmeasured_inputs_markdown(const VehicleParams& p, const std::vector<InputConsequence>& c,
                                       const obs::ObserverDesign& d);

}  // namespace moto::bridge
