// Closed-loop rider on a turn path for the realistic-plant tests.
#pragma once

#include <memory>

#include "moto/simbody/simulator.hpp"
#include "moto/rider/path.hpp"
#include "moto/rider/rider.hpp"
#include "realistic_test_support.hpp"

namespace moto::test {

/// Rider following a left circle of radius R entered at x_entry, at speed V; `override_u` may
/// replace the rider's inputs (brakes in the large-motion tests).
inline sim::Rider turn_rider(double V, double R, double x_entry,
                             std::function<Input(double, const Input&)> override_u = {}) {
  rider::RiderTarget target{rider::make_turn_path(x_entry, R, +1), V};
  auto r = std::make_shared<rider::Rider>(gsxr1000(), ModelConfig{}, target, rider::RiderOptions{});
  return [r, override_u](double t, const FullState& Z, const Input&) {
    const Input u = (*r)(t, Z);
    return override_u ? override_u(t, u) : u;
  };
}

}  // namespace moto::test
