// Exact output Jacobians C = dy/dX, D = dy/du of y = g(X, h(X, u)) (sensors.hpp) from an already
// computed linearization of h: X_dot enters g as a Dual whose derivatives are the rows of [A B],
// so h is not differentiated again (docs/model.md sec. 15.3).
#pragma once

#include "moto/estimator/dynamics/model_data.hpp"
#include "moto/estimator/equilibrium.hpp"
#include "moto/estimator/sensors.hpp"

namespace moto {

/// y0, C (m x 14), D (m x 4) at X for the sensor set; `lin` (A, B, h0 at (X, u)) is read only when
/// set.needs_state_derivative(cfg).
/// The seeds of that evaluation: Xd = X with d/dX_i = e_i, hd = h0 with the derivatives the rows of
/// [A B] (when needs_rates; else zero), as LinScalar (14 + 4 directions).
void seed_state_and_rate(const State& X, const Linearization& lin, bool needs_rates, StateT<LinScalar>& Xd,
                         StateT<LinScalar>& hd);

OutputLinearization outputs_from_linearization(const VehicleParams& p, const ModelConfig& cfg, const SensorSet& set,
                                               const State& X, const Linearization& lin);

}  // namespace moto
