// The sample record every runtime observer consumes (observer.hpp): one entry of a sampled sensor
// stream, in the timing convention of the plants' run records (moto/runs/run_record.hpp) and of
// the Kalman filters' model (kalman_model.hpp). docs/observer.md sec. 5.
//
//   t_k   sample instant [s], strictly increasing along a stream
//   u_k   the input [N m] applied over [t_k, t_k+1) (zero-order hold): it is known at t_k, when
//         the rider (or controller) sets it
//   y_k   the measurement read at t_k, in the observer's channel order and units:
//             y_k = g(X(t_k), h(X(t_k), u_k)) + noise
//         i.e. the RIGHT limit at t_k: the feed-through D u of the acceleration channels (v_x_dot,
//         f_x, ...) sees u_k, the input recorded in the same sample. This is how every plant
//         samples its sensors (RunRecord: y_k at (X_k, u_k)) and how a log row (t_k, y_k, u_k)
//         reads when y and u are recorded at the same instant. A stream sampled just before the
//         input switches (left limit) differs by D (u_k - u_{k-1}), zero while u is held.
//
// Copy semantics: a plain value.
#pragma once

#include <Eigen/Core>

#include "moto/estimator/state.hpp"

namespace moto::obs {

struct SensorSample {
  double t = 0.0;            ///< [s] t_k
  Input u = Input::Zero();   ///< [N m] applied over [t_k, t_k+1)
  Eigen::VectorXd y;         ///< m, read at t_k with u_k in force (right limit), observer channel order
};

}  // namespace moto::obs
