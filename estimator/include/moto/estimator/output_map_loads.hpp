// The output map y = g(X, X_dot) of sensors.hpp with the vehicle's eq. (10) loads given instead of
// derived per call: the Kalman models evaluate g at every sigma point of every sample, and the
// suspension pitch's load transfer (suspension_pitch.hpp, cfg.pitch_compliance != 0) reads the static
// loads, which static_loads(p) recomputes from the upright poses each time. Given the loads of p
// (a Model's `loads`, built once from the same p), the result is output_map's bit for bit.
#pragma once

#include "moto/estimator/dynamics/model.hpp"
#include "moto/estimator/sensors.hpp"

namespace moto {

/// output_map(p, cfg, set, X, X_dot) (sensors.hpp) with loads = static_loads(p) given: X, X_dot 14
/// [state units], the result set.size() [channel units].
template <class T>
VecX<T> output_map(const VehicleParams& p, const StaticLoads& loads, const ModelConfig& cfg, const SensorSet& set,
                   const StateT<T>& X, const StateT<T>& X_dot);

}  // namespace moto
